// SPDX-License-Identifier: MIT
#pragma once

#include "core/geo.h"
#include "terrain/bathymetry_source.h"
#include "terrain/geo_grid.h"
#include "terrain/terrain.h"

namespace auvplan::terrain {

/// A longitude/latitude grid in a region's planning frame. The frame is equirectangular about the
/// box centre, so the regular lon/lat grid stays a regular x/y grid; depth is not compressed.
/// Throws std::invalid_argument for a malformed grid.
Terrain terrain_from_geo_grid(const GeoGrid& grid, const LocalFrame& frame);

/// The seabed of `region` from any bathymetry source, in the planning frame
/// LocalFrame(region, horizontal_compression): ETOPO5 and grid files through read_grid (a margin of
/// one node beyond the region where the data have it), synthetic seabeds through synthetic_grid.
/// `info`, if given, receives the provenance (for a synthetic source only `description`).
/// Throws InputError for unreadable or unsuitable data (see read_grid), std::invalid_argument for a
/// malformed region, compression or synthetic source.
Terrain load_terrain(const BathymetrySource& source, const GeoBox& region,
                     double horizontal_compression, GridInfo* info = nullptr);

}  // namespace auvplan::terrain
