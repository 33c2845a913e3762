// SPDX-License-Identifier: MIT
#include "core/geodesic.h"

#include <geodesic.h>

#include <cmath>

namespace auvplan {
namespace {

// geod_init fills a table of series coefficients once; afterwards the struct is only read, which
// is what makes the solvers thread-safe.
const geod_geodesic& wgs84() {
  static const geod_geodesic g = [] {
    geod_geodesic e;
    geod_init(&e, 6378137.0, 1.0 / 298.257223563);
    return e;
  }();
  return g;
}

}  // namespace

GeodesicInverse geodesic_inverse(double lat1_deg, double lon1_deg, double lat2_deg,
                                 double lon2_deg) {
  GeodesicInverse r;
  geod_inverse(&wgs84(), lat1_deg, lon1_deg, lat2_deg, lon2_deg, &r.distance_m, &r.azimuth1_deg,
               &r.azimuth2_deg);
  return r;
}

double geodesic_distance_m(const GeoPoint& a, const GeoPoint& b) {
  double s = 0.0;
  geod_inverse(&wgs84(), a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, &s, nullptr, nullptr);
  return s;
}

std::vector<double> geodesic_along_m(std::span<const GeoPoint> path) {
  std::vector<double> along(path.size(), 0.0);
  for (std::size_t k = 1; k < path.size(); ++k) {
    along[k] = along[k - 1] + std::hypot(geodesic_distance_m(path[k - 1], path[k]),
                                         path[k].depth_m - path[k - 1].depth_m);
  }
  return along;
}

double geodesic_path_length_m(std::span<const GeoPoint> path) {
  return path.size() < 2 ? 0.0 : geodesic_along_m(path).back();
}

}  // namespace auvplan
