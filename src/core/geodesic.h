// SPDX-License-Identifier: MIT
// Real lengths on the WGS84 ellipsoid: Karney's geodesic algorithms as PROJ ships them
// (geodesic.h, C. F. F. Karney, "Algorithms for geodesics", J. Geodesy 87, 2013), accurate to
// ~15 nanometres.
#pragma once

#include <span>
#include <vector>

#include "core/geo.h"

namespace auvplan {

/// The inverse geodesic problem between two positions (depth ignored), WGS84.
struct GeodesicInverse {
  double distance_m = 0.0;    // length of the shortest geodesic, metres
  double azimuth1_deg = 0.0;  // its bearing at the first point, clockwise from north
  double azimuth2_deg = 0.0;  // its bearing at the second point (forward direction)
};

/// Solves the inverse problem from (lat1, lon1) to (lat2, lon2), degrees; longitudes in any
/// convention. Thread-safe.
GeodesicInverse geodesic_inverse(double lat1_deg, double lon1_deg, double lat2_deg,
                                 double lon2_deg);

/// Geodesic distance between two positions on the ellipsoid (depth ignored), metres.
double geodesic_distance_m(const GeoPoint& a, const GeoPoint& b);

/// Length of a 3-D path through geographic points, metres: every leg is √(s² + Δdepth²) with s
/// the geodesic distance between its ends (the horizontal leg is a geodesic, the depth changes
/// uniformly along it). 0 for fewer than two points.
double geodesic_path_length_m(std::span<const GeoPoint> path);

/// Distance along the path (as geodesic_path_length_m) at each point, metres: 0 at the first,
/// the path's length at the last.
std::vector<double> geodesic_along_m(std::span<const GeoPoint> path);

}  // namespace auvplan
