// SPDX-License-Identifier: MIT
// Geographic positions, regions and the planning frame (docs/planning.md, "The planning frame").
#pragma once

#include <memory>
#include <span>
#include <string_view>
#include <vector>

namespace auvplan {

/// A position on the chart: longitude and latitude in degrees (WGS84, east and north positive),
/// depth in metres below the sea surface (positive down).
struct GeoPoint {
  double lon_deg = 0.0;
  double lat_deg = 0.0;
  double depth_m = 0.0;
};

/// A longitude/latitude box, lon_min < lon_max, lat_min < lat_max, at most 360° of longitude. A box
/// across the antimeridian is written with lon_max > 180 (170 to 190) or lon_min < -180; the
/// region's own convention is the turn of longitudes centred on the box, [centre − 180,
/// centre + 180), which holds the box and any margin around it.
struct GeoBox {
  double lon_min_deg = 0.0;
  double lon_max_deg = 0.0;
  double lat_min_deg = 0.0;
  double lat_max_deg = 0.0;

  /// `lon_deg` moved by whole turns into the box's convention [centre − 180, centre + 180);
  /// unchanged (bit for bit) when it is already there.
  double wrap_lon(double lon_deg) const;
  /// Whether (lon, lat) lies in the box, the longitude in either convention (−175 and 185 alike).
  bool contains(double lon_deg, double lat_deg) const {
    const double lon = wrap_lon(lon_deg);
    return lon >= lon_min_deg && lon <= lon_max_deg && lat_deg >= lat_min_deg &&
           lat_deg <= lat_max_deg;
  }
  double center_lon_deg() const { return 0.5 * (lon_min_deg + lon_max_deg); }
  double center_lat_deg() const { return 0.5 * (lat_min_deg + lat_max_deg); }
};

/// The box a user wrote: lon_max < lon_min means "eastward across the antimeridian" (170 to −170
/// is 170 to 190); lon_min is then brought into [−180, 180). Other boxes are returned unchanged.
GeoBox region_from_user(double lon_min_deg, double lon_max_deg, double lat_min_deg,
                        double lat_max_deg);

/// `lon_deg` moved by whole turns into [−180, 180] (180 stays 180; −180 stays −180); unchanged,
/// bit for bit, when already there.
double normalized_lon(double lon_deg);

/// A path's points with longitudes in [−180, 180], cut where a leg crosses the antimeridian (RFC
/// 7946 section 3.1.9): the piece before ends at ±180 and the next begins at ∓180, at the point of
/// the leg (latitude and depth interpolated linearly in the leg's continuous longitude). Legs are
/// taken the short way round (|Δlon| < 180 after unwrapping). Always at least one piece (empty for
/// an empty path).
std::vector<std::vector<GeoPoint>> split_at_antimeridian(std::span<const GeoPoint> path);

/// A point in a local metric frame: x east, y north, z up, metres; depth = -z.
struct LocalPoint {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

/// An axis-aligned rectangle of the planning frame, x east, y north (planning-frame units).
struct PlaneRect {
  double x_min = 0.0, x_max = 0.0;
  double y_min = 0.0, y_max = 0.0;
};

/// How the planning frame maps longitude and latitude to x and y (docs/planning.md).
enum class Projection {
  /// Azimuthal equidistant on the WGS84 ellipsoid centred on the region (PROJ's aeqd): distances
  /// and bearings from the centre are exact, the scale error grows as (c/sin c − 1) ≈ c²/6 at
  /// angular distance c, a third of transverse Mercator's c²/2. The default of scenarios.
  kAzimuthalEquidistant,
  /// The paper mode's legacy frame: equirectangular about the box centre on a sphere of radius
  /// 6,371,008.8 m. A regular lon/lat grid stays a regular x/y grid; the scale error is 1/cos φ
  /// away from the centre latitude (0.63 % over the paper's 2° × 2°).
  kEquirectangular,
};

/// Stable lowercase id: "azimuthal_equidistant", "equirectangular".
std::string_view to_string(Projection projection);

/// Worst scale error of a frame over its region: the largest |k − 1| of both principal scale
/// factors k (frame metres per metre on the WGS84 ellipsoid, before compression), and where.
struct ScaleError {
  double worst = 0.0;  // relative, 0.01 = 1 %
  double lon_deg = 0.0, lat_deg = 0.0;
};

/// Scale error above which a frame is reported (a warning) and above which a region is refused
/// (split it): docs/planning.md says why 5 % admits a 5,000 km ocean-basin transit.
inline constexpr double kScaleErrorWarn = 0.005;
inline constexpr double kScaleErrorLimit = 0.05;

/// The planning frame of a region: x east, y north, z up (metres; depth = −z), x and y divided by
/// `horizontal_compression` > 0 (the paper shrinks horizontal lengths 111.12× so that reefs become
/// obstacles at the scale of depth; 1 keeps true metres). Longitudes are accepted in either
/// convention; geo_from_local() answers in the region's own (GeoBox::wrap_lon). Copies share the
/// projection; every member is thread-safe (PROJ calls are serialised inside).
class LocalFrame {
 public:
  static constexpr double kEarthRadiusM = 6371008.8;  // sphere of the equirectangular frame

  /// The default projection is the legacy equirectangular frame, for tests and tools that build
  /// small frames by hand; scenarios choose azimuthal equidistant unless they say otherwise.
  /// Throws std::invalid_argument for a compression that is not a positive finite number, and for
  /// a projection PROJ cannot set up (a message naming PROJ's reason).
  LocalFrame(const GeoBox& box, double horizontal_compression = 1.0,
             Projection projection = Projection::kEquirectangular);

  LocalPoint local_from_geo(const GeoPoint& p) const;
  GeoPoint geo_from_local(const LocalPoint& p) const;
  /// geo_from_local() of many points with one PROJ call (terrain set-up, output paths).
  std::vector<GeoPoint> geo_from_local(std::span<const LocalPoint> points) const;
  /// local_from_geo() of many points with one PROJ call (map rasters).
  std::vector<LocalPoint> local_from_geo(std::span<const GeoPoint> points) const;

  /// Metres on the ground per unit of planning-frame x or y (= horizontal_compression).
  double horizontal_compression() const { return compression_; }
  Projection projection() const { return projection_; }
  const GeoBox& box() const { return box_; }
  /// Whether x depends on longitude only and y on latitude only, so a regular lon/lat grid is a
  /// regular x/y grid (the equirectangular frame).
  bool axis_aligned() const { return projection_ == Projection::kEquirectangular; }
  /// The smallest rectangle of the frame that holds the whole region (its edges sampled densely;
  /// for the equirectangular frame exactly the images of the south-west and north-east corners).
  PlaneRect region_rect() const { return region_rect_; }
  /// The smallest longitude/latitude box (longitudes continuous about the region's centre) that
  /// holds the frame rectangle `rect` (planning units): what a grid must cover to fill it.
  GeoBox geo_bounds(const PlaneRect& rect) const;
  /// Worst scale error over the region: equirectangular at 33 latitudes (it depends on latitude
  /// only), azimuthal equidistant at 33 points along each edge (it grows with the distance from
  /// the centre). ~130 PROJ calls, a few milliseconds.
  ScaleError scale_error() const;

 private:
  struct Proj;  // the PROJ objects (geo.cpp), shared by copies

  GeoBox box_;
  double compression_;
  Projection projection_;
  double metres_per_deg_lon_ = 0.0;  // equirectangular only
  double metres_per_deg_lat_ = 0.0;
  std::shared_ptr<Proj> proj_;  // azimuthal equidistant only
  PlaneRect region_rect_;
};

}  // namespace auvplan
