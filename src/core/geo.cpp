// SPDX-License-Identifier: MIT
#include "core/geo.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace auvplan {

LocalFrame::LocalFrame(const GeoBox& box, double horizontal_compression)
    : box_(box), compression_(horizontal_compression) {
  if (!(horizontal_compression > 0.0) || !std::isfinite(horizontal_compression)) {
    throw std::invalid_argument("horizontal compression must be a positive number");
  }
  const double rad = std::numbers::pi / 180.0;
  metres_per_deg_lat_ = kEarthRadiusM * rad;
  metres_per_deg_lon_ = metres_per_deg_lat_ * std::cos(box.center_lat_deg() * rad);
}

LocalPoint LocalFrame::local_from_geo(const GeoPoint& p) const {
  return {(p.lon_deg - box_.center_lon_deg()) * metres_per_deg_lon_ / compression_,
          (p.lat_deg - box_.center_lat_deg()) * metres_per_deg_lat_ / compression_, -p.depth_m};
}

GeoPoint LocalFrame::geo_from_local(const LocalPoint& p) const {
  return {box_.center_lon_deg() + p.x * compression_ / metres_per_deg_lon_,
          box_.center_lat_deg() + p.y * compression_ / metres_per_deg_lat_, -p.z};
}

}  // namespace auvplan
