// SPDX-License-Identifier: MIT
// Small terrains and paths for the figure tests.
#pragma once

#include <cmath>
#include <functional>
#include <vector>

#include "figures/common.h"
#include "render/renderer.h"
#include "terrain/terrain.h"

namespace auvplan::figures::testing {

/// A terrain over lon 10–10.2°E, lat 40–40.2°N in true metres, z(x, y) from `elevation` on a
/// 41 × 41 grid covering the region with one node of margin.
inline terrain::Terrain make_terrain(const std::function<double(double, double)>& elevation,
                                     double compression = 1.0) {
  const GeoBox box{10.0, 10.2, 40.0, 40.2};
  const LocalFrame frame(box, compression);
  const LocalPoint sw = frame.local_from_geo({box.lon_min_deg, box.lat_min_deg, 0.0});
  const LocalPoint ne = frame.local_from_geo({box.lon_max_deg, box.lat_max_deg, 0.0});
  terrain::ElevationGrid g;
  g.nx = 41;
  g.ny = 41;
  g.dx = (ne.x - sw.x) / 38.0;
  g.dy = (ne.y - sw.y) / 38.0;
  g.x0 = sw.x - g.dx;
  g.y0 = sw.y - g.dy;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) g.z.push_back(elevation(g.x0 + i * g.dx, g.y0 + j * g.dy));
  }
  return terrain::Terrain(frame, std::move(g));
}

/// A flat seabed `depth_m` deep.
inline terrain::Terrain flat_terrain(double depth_m) {
  return make_terrain([=](double, double) { return -depth_m; });
}

/// A path from `a` to `b` (planning frame) with `n` evenly spaced route points between them.
inline std::vector<LocalPoint> straight_path(LocalPoint a, LocalPoint b, int n) {
  std::vector<LocalPoint> out;
  for (int k = 0; k <= n + 1; ++k) {
    const double t = static_cast<double>(k) / (n + 1);
    out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)});
  }
  return out;
}

/// One renderer for the whole test process.
inline render::Renderer& renderer() {
  static render::Renderer r;
  return r;
}

}  // namespace auvplan::figures::testing
