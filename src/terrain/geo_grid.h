// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/geo.h"
#include "terrain/bathymetry_source.h"

namespace auvplan::terrain {

/// Largest |elevation| a grid file may hold, metres: deeper than the Challenger Deep (10,935 m) and
/// higher than Everest (8,849 m). Anything beyond is a nodata value the file does not declare or a
/// value in another unit, and is rejected.
inline constexpr double kMaxAbsElevationM = 12000.0;

/// A regular longitude/latitude grid of seabed elevations, as cut from a raster: node (i, j) lies
/// at (lon0_deg + i·dlon_deg, lat0_deg + j·dlat_deg), row j = 0 is the southernmost. Node positions
/// are the raster's own value positions (pixel centres), not rounded to a nominal spacing.
struct GeoGrid {
  int nx = 0, ny = 0;       // nodes along longitude (east) and latitude (north)
  double lon0_deg = 0.0;    // longitude of the western nodes, in the request's convention
  double lat0_deg = 0.0;    // latitude of the southern nodes
  double dlon_deg = 0.0;    // node spacing east, degrees, > 0
  double dlat_deg = 0.0;    // node spacing north, degrees, > 0
  std::vector<double> z{};  // elevation at node (i, j) = z[j * nx + i], metres, up positive

  double at(int i, int j) const { return z[static_cast<std::size_t>(j) * nx + i]; }
  double lon_deg(int i) const { return lon0_deg + dlon_deg * i; }
  double lat_deg(int j) const { return lat0_deg + dlat_deg * j; }
};

/// What a reader found, for provenance in results and reports.
struct GridInfo {
  std::string description;  // "ETOPO5 (NOAA NGDC 1988) …/etopo5.cdf, variable ROSE"
  std::string gdal_name;    // what was passed to GDALOpen (NETCDF:"…":ROSE for a variable)
  int raster_nx = 0, raster_ny = 0;  // size of the whole raster, pixels
  int first_column = 0;              // raster column of the cut's western node (before any wrap)
  int first_row = 0;                 // raster row of the cut's northern node (GDAL row order)
  bool south_up = false;             // the raster's rows run south to north (positive pixel height)
  bool wrapped = false;              // the cut crosses the raster's longitude seam
  int filled_nodes = 0;              // nodata nodes filled (NodataPolicy::kFill)
  std::vector<std::string> warnings{};  // "PATH: warning: …" lines for the user (filled holes)
};

/// Path of the ETOPO5 netCDF file (the AUVPLAN_ETOPO5_FILE CMake cache variable, by default
/// /usr/share/ferret-vis/data/etopo5.cdf from Debian's ferret-datasets package).
std::filesystem::path etopo5_path();

/// Cuts `region` from a raster with a margin of one node beyond each edge where the raster has it
/// (so interpolation near the region's edge uses real data), handling longitude wrap (a 0–360
/// raster and a −180–180 request or back, a box across a global raster's seam or the
/// antimeridian), rasters stored north-up or south-up, and the value sign. Coverage is the
/// raster's pixel-corner extent: a region may reach half a cell beyond the outermost value
/// positions (the surface is flat there). Across a global raster's seam the nodes keep the
/// raster's spacing, so the cut stays regular. `cover`, if given (in the region's convention), is
/// a box the cut should also span where the raster has data: the geographic bounds of a projected
/// frame's rectangle, which reach beyond the region's corners.
/// Throws InputError "PATH: error: …" when the file is missing or unreadable, the variable is
/// unknown, the raster is rotated or projected, the region is not inside the raster's coverage
/// (the message names both ranges in the region's convention and how far each side misses), or
/// the cut holds nodata and `source.nodata` is kReject. Throws std::invalid_argument for a
/// malformed region (empty, not finite, wider than 360°).
GeoGrid read_grid(const GridFileSource& source, const GeoBox& region, GridInfo* info = nullptr,
                  const GeoBox* cover = nullptr);

/// read_grid of ETOPO5 (variable ROSE, elevation) at `path`, its nodes placed as `georeferencing`
/// says; a missing file is an InputError telling the user to install Debian's ferret-datasets
/// package. On the true grid the nodes are exactly k/12° (a file whose axis is not within half a
/// cell of that grid is an InputError).
GeoGrid read_etopo5(const GeoBox& region, GridInfo* info = nullptr,
                    const std::filesystem::path& path = etopo5_path(),
                    Etopo5Georeferencing georeferencing = Etopo5Georeferencing::kTrueGrid,
                    const GeoBox* cover = nullptr);

/// The grid as an ESRI ASCII grid that GDAL reads back to the same node positions and values:
/// xllcorner/yllcorner half a node outside the outer nodes (values are cell centres), and GDAL's
/// `dx`/`dy` header lines when the spacing is not square (ETOPO5's is not), values with 9
/// significant digits (exact for float32 rasters). Pair it with geographic_prj() as NAME.prj.
std::string format_esri_ascii(const GeoGrid& grid);

/// WKT of WGS 84 geographic coordinates, for the .prj beside an ESRI ASCII grid.
std::string geographic_prj();

}  // namespace auvplan::terrain
