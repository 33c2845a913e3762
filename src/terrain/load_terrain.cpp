// SPDX-License-Identifier: MIT
#include "terrain/load_terrain.h"

#include <fmt/format.h>

#include <type_traits>

#include "core/memory_budget.h"
#include "terrain/synthetic.h"

namespace auvplan::terrain {

Terrain terrain_from_geo_grid(const GeoGrid& grid, const LocalFrame& frame) {
  const LocalPoint first = frame.local_from_geo({grid.lon0_deg, grid.lat0_deg, 0.0});
  const LocalPoint next =
      frame.local_from_geo({grid.lon0_deg + grid.dlon_deg, grid.lat0_deg + grid.dlat_deg, 0.0});
  ElevationGrid g;
  g.nx = grid.nx;
  g.ny = grid.ny;
  g.x0 = first.x;
  g.y0 = first.y;
  g.dx = next.x - first.x;
  g.dy = next.y - first.y;
  g.z = grid.z;
  return Terrain(frame, std::move(g));
}

Terrain load_terrain(const BathymetrySource& source, const GeoBox& region,
                     double horizontal_compression, GridInfo* info) {
  const LocalFrame frame(region, horizontal_compression);
  return std::visit(
      [&](const auto& s) -> Terrain {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Etopo5Source>) {
          return terrain_from_geo_grid(read_etopo5(region, info), frame);
        } else if constexpr (std::is_same_v<S, GridFileSource>) {
          return terrain_from_geo_grid(read_grid(s, region, info), frame);
        } else {
          // The generator adds one node of margin beyond each edge.
          const auto side = static_cast<std::uint64_t>(s.resolution) + 2;
          require_memory("bathymetry",
                         fmt::format("a synthetic seabed of {} x {} nodes", side, side),
                         saturating_product(side, side, kTerrainBytesPerNode));
          Terrain t(frame, synthetic_grid(s, frame));
          if (info != nullptr) {
            *info = GridInfo{};
            info->description =
                fmt::format("synthetic seabed (seed {}, base depth {:g} m, roughness {:g} m, {} "
                            "features, {} random seamounts, {} x {} nodes)",
                            s.seed, s.base_depth_m, s.roughness_m, s.features.size(),
                            s.random_seamounts, s.resolution, s.resolution);
          }
          return t;
        }
      },
      source);
}

}  // namespace auvplan::terrain
