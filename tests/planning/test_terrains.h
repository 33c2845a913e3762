// SPDX-License-Identifier: MIT
// Tiny synthetic seabeds built directly as ElevationGrids, for ground-truth planning tests.
#pragma once

#include <cmath>
#include <functional>

#include "core/geo.h"
#include "terrain/terrain.h"

namespace auvplan::planning::testing {

/// Region lon [0, 0.1]°, lat [0, 0.1]° (about 11.1 km square), true metres (compression 1) unless
/// given: the planning frame spans x, y ∈ [−5.56, 5.56] km / compression.
inline GeoBox test_region() { return {0.0, 0.1, 0.0, 0.1}; }

/// A grid covering the region with one node of margin, `nodes` nodes a side, z = f(x, y).
inline terrain::Terrain make_terrain(const std::function<double(double, double)>& f, int nodes = 25,
                                     double compression = 1.0) {
  const LocalFrame frame(test_region(), compression);
  const LocalPoint ne = frame.local_from_geo({0.1, 0.1, 0.0});
  const double half = ne.x > ne.y ? ne.x : ne.y;
  terrain::ElevationGrid g;
  g.nx = g.ny = nodes;
  g.dx = g.dy = 2.0 * half * 1.1 / (nodes - 1);
  g.x0 = g.y0 = -half * 1.1;
  g.z.resize(static_cast<std::size_t>(nodes) * nodes);
  for (int j = 0; j < nodes; ++j) {
    for (int i = 0; i < nodes; ++i) {
      g.z[static_cast<std::size_t>(j) * nodes + i] = f(g.x0 + i * g.dx, g.y0 + j * g.dy);
    }
  }
  return terrain::Terrain(frame, std::move(g));
}

/// Flat seabed at `depth_m`.
inline terrain::Terrain flat_terrain(double depth_m = 1000.0) {
  return make_terrain([depth_m](double, double) { return -depth_m; });
}

/// A north-south ridge along x = 0 rising from 1000 m to `crest_depth_m` (Gaussian, 800 m wide).
inline terrain::Terrain ridge_terrain(double crest_depth_m = 100.0) {
  return make_terrain(
      [crest_depth_m](double x, double) {
        return -1000.0 + (1000.0 - crest_depth_m) * std::exp(-(x * x) / (2.0 * 800.0 * 800.0));
      },
      41);
}

/// A bumpy seabed: a few seamounts and a canyon, everything between 1500 m and 200 m deep.
inline terrain::Terrain bumpy_terrain() {
  return make_terrain(
      [](double x, double y) {
        auto bump = [](double x0, double y0, double w, double dx, double dy) {
          return std::exp(-((dx - x0) * (dx - x0) + (dy - y0) * (dy - y0)) / (2.0 * w * w));
        };
        return -1500.0 + 1200.0 * bump(-2000, 1000, 900, x, y) +
               800.0 * bump(2500, -1500, 600, x, y) + 600.0 * bump(0, 0, 1500, x, y) -
               200.0 * std::exp(-(y + 3000) * (y + 3000) / 2e5) +
               40.0 * std::sin(x / 700.0) * std::cos(y / 500.0);
      },
      33);
}

}  // namespace auvplan::planning::testing
