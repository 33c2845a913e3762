// SPDX-License-Identifier: MIT
#pragma once

#include "core/geo.h"
#include "terrain/bathymetry_source.h"
#include "terrain/geo_grid.h"
#include "terrain/terrain.h"

namespace auvplan::terrain {

/// A longitude/latitude grid in a region's planning frame.
///
/// Equirectangular frame: the regular lon/lat grid is a regular x/y grid, so its nodes and values
/// are the frame grid's (nothing is resampled). Projected frame (azimuthal equidistant): the seabed
/// is carried once, at set-up, onto a regular x/y grid spanning LocalFrame::region_rect() plus one
/// node of margin; its spacing is the source's finest ground spacing inside the region (east: a
/// longitude step at the latitude farthest from the equator; north: a latitude step), and each
/// node's value is the source's bicubic surface at the node's longitude and latitude. Planning then
/// never projects: every evaluation samples a plain x/y grid. Beyond the source grid the surface
/// continues flat, as everywhere. Throws std::invalid_argument for a malformed grid.
Terrain terrain_from_geo_grid(const GeoGrid& grid, const LocalFrame& frame);

/// The seabed of the frame's region from any bathymetry source, in `frame`: ETOPO5 and grid files
/// through read_grid (a margin of one node beyond what the frame needs where the data have it),
/// synthetic seabeds through synthetic_grid. `info`, if given, receives the provenance (for a
/// synthetic source only `description`) and, in `warnings`, the frame's scale-error warning
/// (core/frame_check.h). Throws InputError for unreadable or unsuitable data (see read_grid) and
/// for a region too large for one frame (the refusal of check_frame), std::invalid_argument for a
/// malformed region or synthetic source.
Terrain load_terrain(const BathymetrySource& source, const LocalFrame& frame,
                     GridInfo* info = nullptr);

/// load_terrain in the paper mode's equirectangular frame LocalFrame(region,
/// horizontal_compression) (benchmarks and tests of the paper's region).
Terrain load_terrain(const BathymetrySource& source, const GeoBox& region,
                     double horizontal_compression, GridInfo* info = nullptr);

}  // namespace auvplan::terrain
