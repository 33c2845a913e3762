// SPDX-License-Identifier: MIT
#include "terrain/load_terrain.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>

#include "core/error.h"
#include "core/frame_check.h"
#include "core/geo_format.h"
#include "core/memory_budget.h"
#include "terrain/synthetic.h"

namespace auvplan::terrain {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

// Ground metres per degree of latitude and of longitude at `lat_deg` (sphere of the frame's mean
// radius: the spacing only needs to match the source's to a few percent).
double metres_per_deg_lat() { return LocalFrame::kEarthRadiusM * kRad; }
double metres_per_deg_lon(double lat_deg) {
  return metres_per_deg_lat() * std::cos(std::min(std::fabs(lat_deg), 89.0) * kRad);
}

// `count` nodes with spacing <= `spacing` spanning [lo, hi] exactly, plus one of margin each side.
void axis_nodes(double lo, double hi, double spacing, int* n, double* origin, double* step) {
  const int inner = std::max(2, static_cast<int>(std::ceil((hi - lo) / spacing - 1e-9)) + 1);
  *step = (hi - lo) / (inner - 1);
  *origin = lo - *step;
  *n = inner + 2;
}

Terrain projected_terrain(const GeoGrid& grid, const LocalFrame& frame) {
  // The source surface in its own units (degrees), exactly as an equirectangular frame samples it.
  ElevationGrid lonlat;
  lonlat.nx = grid.nx;
  lonlat.ny = grid.ny;
  lonlat.x0 = grid.lon0_deg;
  lonlat.y0 = grid.lat0_deg;
  lonlat.dx = grid.dlon_deg;
  lonlat.dy = grid.dlat_deg;
  lonlat.z = grid.z;
  const BicubicSurface source(std::move(lonlat));

  const GeoBox& box = frame.box();
  const double far_lat = std::max(std::fabs(box.lat_min_deg), std::fabs(box.lat_max_deg));
  const double c = frame.horizontal_compression();
  const PlaneRect r = frame.region_rect();
  ElevationGrid g;
  axis_nodes(r.x_min, r.x_max, grid.dlon_deg * metres_per_deg_lon(far_lat) / c, &g.nx, &g.x0,
             &g.dx);
  axis_nodes(r.y_min, r.y_max, grid.dlat_deg * metres_per_deg_lat() / c, &g.ny, &g.y0, &g.dy);
  std::vector<LocalPoint> nodes(static_cast<std::size_t>(g.nx) * g.ny);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      nodes[static_cast<std::size_t>(j) * g.nx + i] = {g.x0 + i * g.dx, g.y0 + j * g.dy, 0.0};
    }
  }
  const std::vector<GeoPoint> geo = frame.geo_from_local(nodes);
  // The representative of each longitude nearest the source grid's middle (the grid may begin
  // west of the region's own convention by its margin).
  const double mid = grid.lon0_deg + 0.5 * grid.dlon_deg * (grid.nx - 1);
  g.z.resize(nodes.size());
  for (std::size_t k = 0; k < geo.size(); ++k) {
    const double lon = geo[k].lon_deg + 360.0 * std::round((mid - geo[k].lon_deg) / 360.0);
    g.z[k] = source.elevation(lon, geo[k].lat_deg);
  }
  return Terrain(frame, std::move(g));
}

// The lon/lat box a source must cover for the frame: the region, and for a projected frame the
// geographic bounds of its grid (region_rect() plus a margin of about a cell).
GeoBox wanted_cover(const LocalFrame& frame, double cell_deg) {
  const GeoBox& box = frame.box();
  if (frame.axis_aligned()) return box;
  const PlaneRect r = frame.region_rect();
  const double pad = cell_deg * metres_per_deg_lat() / frame.horizontal_compression();
  return frame.geo_bounds({r.x_min - pad, r.x_max + pad, r.y_min - pad, r.y_max + pad});
}

}  // namespace

Terrain terrain_from_geo_grid(const GeoGrid& grid, const LocalFrame& frame) {
  if (!frame.axis_aligned()) return projected_terrain(grid, frame);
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

Terrain load_terrain(const BathymetrySource& source, const LocalFrame& frame, GridInfo* info) {
  const FrameCheck check = check_frame(frame);
  if (!check.refusal.empty()) {
    throw InputError("error: region " + format_box(frame.box()) + " is " + check.refusal);
  }
  const GeoBox& region = frame.box();
  Terrain t = std::visit(
      [&](const auto& s) -> Terrain {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Etopo5Source>) {
          const GeoBox cover = wanted_cover(frame, 1.0 / 12.0);
          return terrain_from_geo_grid(
              read_etopo5(region, info, etopo5_path(), s.georeferencing, &cover), frame);
        } else if constexpr (std::is_same_v<S, GridFileSource>) {
          // The cell size is not known before reading: a generous 0.1° margin, clamped by the
          // reader to the raster's coverage.
          const GeoBox cover = wanted_cover(frame, 0.1);
          return terrain_from_geo_grid(read_grid(s, region, info, &cover), frame);
        } else {
          // The generator adds one node of margin beyond each edge.
          const auto side = static_cast<std::uint64_t>(s.resolution) + 2;
          require_memory("bathymetry",
                         fmt::format("a synthetic seabed of {} x {} nodes", side, side),
                         saturating_product(side, side, kTerrainBytesPerNode));
          Terrain synthetic(frame, synthetic_grid(s, frame));
          if (info != nullptr) {
            *info = GridInfo{};
            info->description = fmt::format(
                "synthetic seabed (seed {}, base depth {:g} m, roughness {:g} m, {} "
                "features, {} random seamounts, {} x {} nodes)",
                s.seed, s.base_depth_m, s.roughness_m, s.features.size(), s.random_seamounts,
                s.resolution, s.resolution);
          }
          return synthetic;
        }
      },
      source);
  if (info != nullptr && !check.warning.empty())
    info->warnings.push_back("warning: " + check.warning);
  return t;
}

Terrain load_terrain(const BathymetrySource& source, const GeoBox& region,
                     double horizontal_compression, GridInfo* info) {
  return load_terrain(source, LocalFrame(region, horizontal_compression), info);
}

}  // namespace auvplan::terrain
