// SPDX-License-Identifier: MIT
// A planned path in geography: its points as (lon, lat, depth) and its real, geodesic length.
#pragma once

#include <span>
#include <vector>

#include "core/geo.h"

namespace auvplan::planning {

/// A planning-frame path as geographic points in the region's longitude convention (continuous
/// across the antimeridian: 179.5 is followed by 180.5), the first and last replaced by exactly
/// `start` and `goal` with their longitudes wrapped into that convention, so the endpoints read
/// back as the user wrote them rather than as a round trip through the frame.
std::vector<GeoPoint> geo_path(const LocalFrame& frame, std::span<const LocalPoint> path,
                               const GeoPoint& start, const GeoPoint& goal);

/// Real length of a path, kilometres: geodesic legs on the WGS84 ellipsoid with their depth
/// change (core/geodesic.h, geodesic_path_length_m). The one rule for every length_km.
double real_length_km(std::span<const GeoPoint> geo_path);

/// Distance along the path at each point, kilometres (as real_length_km; 0 at the first point).
std::vector<double> real_along_km(std::span<const GeoPoint> geo_path);

/// Planning-frame length with the compression undone, kilometres: the length the optimizers
/// compare, within the frame's scale error of the real length.
double frame_length_km(std::span<const LocalPoint> path, double horizontal_compression);

}  // namespace auvplan::planning
