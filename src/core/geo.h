// SPDX-License-Identifier: MIT
#pragma once

namespace auvplan {

/// A position on the chart: longitude and latitude in degrees (WGS84, east and north positive), depth
/// in metres below the sea surface (positive down).
struct GeoPoint {
  double lon_deg = 0.0;
  double lat_deg = 0.0;
  double depth_m = 0.0;
};

/// A longitude/latitude box, lon_min < lon_max, lat_min < lat_max; longitudes in [-180, 360].
struct GeoBox {
  double lon_min_deg = 0.0;
  double lon_max_deg = 0.0;
  double lat_min_deg = 0.0;
  double lat_max_deg = 0.0;

  bool contains(double lon_deg, double lat_deg) const {
    return lon_deg >= lon_min_deg && lon_deg <= lon_max_deg && lat_deg >= lat_min_deg &&
           lat_deg <= lat_max_deg;
  }
  double center_lon_deg() const { return 0.5 * (lon_min_deg + lon_max_deg); }
  double center_lat_deg() const { return 0.5 * (lat_min_deg + lat_max_deg); }
};

/// A point in a local metric frame: x east, y north, z up, metres; depth = -z.
struct LocalPoint {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

/// Local tangent-plane frame of a region (equirectangular about the box centre, spherical Earth of
/// mean radius 6,371,008.8 m; at 2° × 2° the distortion is below 0.1 %). `horizontal_compression` > 0
/// divides x and y: the paper shrinks horizontal lengths 111.12× so that reefs become obstacles at
/// the scale of depth; 1 keeps true metres.
class LocalFrame {
 public:
  static constexpr double kEarthRadiusM = 6371008.8;

  LocalFrame(const GeoBox& box, double horizontal_compression = 1.0);

  LocalPoint local_from_geo(const GeoPoint& p) const;
  GeoPoint geo_from_local(const LocalPoint& p) const;
  /// Metres on the ground per unit of planning-frame x or y (= horizontal_compression).
  double horizontal_compression() const { return compression_; }
  const GeoBox& box() const { return box_; }

 private:
  GeoBox box_;
  double compression_;
  double metres_per_deg_lon_;
  double metres_per_deg_lat_;
};

}  // namespace auvplan
