// SPDX-License-Identifier: MIT
#include "planning/path_geo.h"

#include <cmath>

#include "core/geodesic.h"

namespace auvplan::planning {

std::vector<GeoPoint> geo_path(const LocalFrame& frame, std::span<const LocalPoint> path,
                               const GeoPoint& start, const GeoPoint& goal) {
  std::vector<GeoPoint> out = frame.geo_from_local(path);
  if (out.empty()) return out;
  const GeoBox& box = frame.box();
  out.front() = {box.wrap_lon(start.lon_deg), start.lat_deg, start.depth_m};
  out.back() = {box.wrap_lon(goal.lon_deg), goal.lat_deg, goal.depth_m};
  return out;
}

double real_length_km(std::span<const GeoPoint> geo_path) {
  return geodesic_path_length_m(geo_path) / 1000.0;
}

std::vector<double> real_along_km(std::span<const GeoPoint> geo_path) {
  std::vector<double> along = geodesic_along_m(geo_path);
  for (double& a : along) a /= 1000.0;
  return along;
}

double frame_length_km(std::span<const LocalPoint> path, double horizontal_compression) {
  double total = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double dx = (path[i].x - path[i - 1].x) * horizontal_compression;
    const double dy = (path[i].y - path[i - 1].y) * horizontal_compression;
    const double dz = path[i].z - path[i - 1].z;
    total += std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  return total / 1000.0;
}

}  // namespace auvplan::planning
