// SPDX-License-Identifier: MIT
// Tiny synthetic seabeds for the peers tests, built directly as ElevationGrids.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/geo.h"
#include "terrain/terrain.h"

namespace auvplan::peers::testing {

/// Region lon [0, 0.1]°, lat [0, 0.1]° in true metres (compression 1): x, y ∈ about ±5.56 km.
inline GeoBox test_region() { return {0.0, 0.1, 0.0, 0.1}; }

/// A grid covering the region with one node of margin, `nodes` a side, z = f(x, y).
inline terrain::Terrain make_terrain(const std::function<double(double, double)>& f,
                                     int nodes = 31) {
  const LocalFrame frame(test_region(), 1.0);
  const LocalPoint ne = frame.local_from_geo({0.1, 0.1, 0.0});
  const double half = std::max(ne.x, ne.y) * 1.1;
  terrain::ElevationGrid g;
  g.nx = g.ny = nodes;
  g.dx = g.dy = 2.0 * half / (nodes - 1);
  g.x0 = g.y0 = -half;
  g.z.resize(static_cast<std::size_t>(nodes) * nodes);
  for (int j = 0; j < nodes; ++j) {
    for (int i = 0; i < nodes; ++i) {
      g.z[static_cast<std::size_t>(j) * nodes + i] = f(g.x0 + i * g.dx, g.y0 + j * g.dy);
    }
  }
  return terrain::Terrain(frame, std::move(g));
}

/// A north-south ridge along x = 0 from 1000 m deep up to `crest_depth_m` (Gaussian, 800 m wide):
/// every path from the west to the east side must climb over it.
inline terrain::Terrain ridge_terrain(double crest_depth_m = 200.0) {
  return make_terrain([crest_depth_m](double x, double) {
    return -1000.0 + (1000.0 - crest_depth_m) * std::exp(-(x * x) / (2.0 * 800.0 * 800.0));
  });
}

/// Seabed elevation of ridge_terrain(crest_depth_m) at x (the model's nodes sample this).
inline double ridge_elevation(double x, double crest_depth_m = 200.0) {
  return -1000.0 + (1000.0 - crest_depth_m) * std::exp(-(x * x) / (2.0 * 800.0 * 800.0));
}

}  // namespace auvplan::peers::testing
