// SPDX-License-Identifier: MIT
#include "core/geo.h"

#include <fmt/format.h>
#include <proj.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numbers>
#include <stdexcept>

namespace auvplan {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;
constexpr double kWgs84A = 6378137.0;
constexpr double kWgs84F = 1.0 / 298.257223563;
constexpr int kEdgeSamples = 257;  // per edge, for the region's rectangle
constexpr int kScaleSamples = 33;  // per side, for the scale error

}  // namespace

double GeoBox::wrap_lon(double lon_deg) const {
  const double west = center_lon_deg() - 180.0;
  if (lon_deg >= west && lon_deg < west + 360.0) return lon_deg;
  if (!std::isfinite(lon_deg)) return lon_deg;
  return lon_deg - 360.0 * std::floor((lon_deg - west) / 360.0);
}

GeoBox region_from_user(double lon_min_deg, double lon_max_deg, double lat_min_deg,
                        double lat_max_deg) {
  if (lon_max_deg < lon_min_deg) lon_max_deg += 360.0;
  return {lon_min_deg, lon_max_deg, lat_min_deg, lat_max_deg};
}

double normalized_lon(double lon_deg) {
  if (lon_deg >= -180.0 && lon_deg <= 180.0) return lon_deg;
  if (!std::isfinite(lon_deg)) return lon_deg;
  double lon = std::fmod(lon_deg, 360.0);
  if (lon > 180.0) lon -= 360.0;
  if (lon < -180.0) lon += 360.0;
  return lon;
}

std::vector<std::vector<GeoPoint>> split_at_antimeridian(std::span<const GeoPoint> path) {
  std::vector<std::vector<GeoPoint>> pieces(1);
  for (std::size_t k = 0; k < path.size(); ++k) {
    const GeoPoint p{normalized_lon(path[k].lon_deg), path[k].lat_deg, path[k].depth_m};
    if (k > 0) {
      const GeoPoint& a = pieces.back().back();
      const double step = p.lon_deg - a.lon_deg;  // both in [−180, 180]
      if (std::fabs(step) > 180.0) {
        // Across the antimeridian: unwrap the leg eastward or westward, cut it at ±180.
        const double east = step < 0.0 ? 180.0 : -180.0;  // the side of `a`
        const double b_lon = p.lon_deg + (step < 0.0 ? 360.0 : -360.0);
        const double t = (east - a.lon_deg) / (b_lon - a.lon_deg);
        const double lat = a.lat_deg + t * (p.lat_deg - a.lat_deg);
        const double depth = a.depth_m + t * (p.depth_m - a.depth_m);
        if (a.lon_deg != east) pieces.back().push_back({east, lat, depth});
        pieces.emplace_back();
        if (p.lon_deg != -east) pieces.back().push_back({-east, lat, depth});
      }
    }
    pieces.back().push_back(p);
  }
  return pieces;
}

std::string_view to_string(Projection projection) {
  switch (projection) {
    case Projection::kAzimuthalEquidistant:
      return "azimuthal_equidistant";
    case Projection::kEquirectangular:
      return "equirectangular";
  }
  return "unknown";
}

// One PROJ context and operation per frame (PROJ objects are not safe to share between threads
// unguarded); the frame's callers are few (set-up and output), so a mutex costs nothing.
struct LocalFrame::Proj {
  std::mutex mutex;
  PJ_CONTEXT* ctx = nullptr;
  PJ* pj = nullptr;

  explicit Proj(const std::string& definition) {
    ctx = proj_context_create();
    if (ctx == nullptr) throw std::invalid_argument("PROJ: cannot create a context");
    proj_log_level(ctx, PJ_LOG_NONE);
    pj = proj_create(ctx, definition.c_str());
    if (pj == nullptr) {
      const std::string why = proj_context_errno_string(ctx, proj_context_errno(ctx));
      proj_context_destroy(ctx);
      throw std::invalid_argument(fmt::format("PROJ cannot set up '{}': {}", definition, why));
    }
  }
  ~Proj() {
    proj_destroy(pj);
    proj_context_destroy(ctx);
  }
  // proj_trans_generic over two coordinate arrays in place (radians or metres, as `dir` says).
  void trans(PJ_DIRECTION dir, std::vector<double>& a, std::vector<double>& b) {
    std::lock_guard lock(mutex);
    proj_trans_generic(pj, dir, a.data(), sizeof(double), a.size(), b.data(), sizeof(double),
                       b.size(), nullptr, 0, 0, nullptr, 0, 0);
  }
  Proj(const Proj&) = delete;
  Proj& operator=(const Proj&) = delete;
};

LocalFrame::LocalFrame(const GeoBox& box, double horizontal_compression, Projection projection)
    : box_(box), compression_(horizontal_compression), projection_(projection) {
  if (!(horizontal_compression > 0.0) || !std::isfinite(horizontal_compression)) {
    throw std::invalid_argument("horizontal compression must be a positive number");
  }
  if (projection_ == Projection::kEquirectangular) {
    metres_per_deg_lat_ = kEarthRadiusM * kRad;
    metres_per_deg_lon_ = metres_per_deg_lat_ * std::cos(box.center_lat_deg() * kRad);
    const LocalPoint sw = local_from_geo({box_.lon_min_deg, box_.lat_min_deg, 0.0});
    const LocalPoint ne = local_from_geo({box_.lon_max_deg, box_.lat_max_deg, 0.0});
    region_rect_ = {sw.x, ne.x, sw.y, ne.y};
    return;
  }
  proj_ =
      std::make_shared<Proj>(fmt::format("+proj=aeqd +lat_0={:.17g} +lon_0={:.17g} +x_0=0 "
                                         "+y_0=0 +ellps=WGS84 +units=m",
                                         box_.center_lat_deg(), box_.center_lon_deg()));
  // The image of the box's boundary bounds the image of the box (the map is one to one).
  double x_min = HUGE_VAL, x_max = -HUGE_VAL, y_min = HUGE_VAL, y_max = -HUGE_VAL;
  for (int k = 0; k < kEdgeSamples; ++k) {
    const double t = static_cast<double>(k) / (kEdgeSamples - 1);
    const double lon = box_.lon_min_deg + t * (box_.lon_max_deg - box_.lon_min_deg);
    const double lat = box_.lat_min_deg + t * (box_.lat_max_deg - box_.lat_min_deg);
    for (const GeoPoint g : {GeoPoint{lon, box_.lat_min_deg}, GeoPoint{lon, box_.lat_max_deg},
                             GeoPoint{box_.lon_min_deg, lat}, GeoPoint{box_.lon_max_deg, lat}}) {
      const LocalPoint p = local_from_geo(g);
      x_min = std::min(x_min, p.x), x_max = std::max(x_max, p.x);
      y_min = std::min(y_min, p.y), y_max = std::max(y_max, p.y);
    }
  }
  region_rect_ = {x_min, x_max, y_min, y_max};
}

LocalPoint LocalFrame::local_from_geo(const GeoPoint& p) const {
  const double lon = box_.wrap_lon(p.lon_deg);
  if (projection_ == Projection::kEquirectangular) {
    return {(lon - box_.center_lon_deg()) * metres_per_deg_lon_ / compression_,
            (p.lat_deg - box_.center_lat_deg()) * metres_per_deg_lat_ / compression_, -p.depth_m};
  }
  PJ_COORD c = proj_coord(lon * kRad, p.lat_deg * kRad, 0.0, 0.0);
  {
    std::lock_guard lock(proj_->mutex);
    c = proj_trans(proj_->pj, PJ_FWD, c);
  }
  return {c.xy.x / compression_, c.xy.y / compression_, -p.depth_m};
}

GeoPoint LocalFrame::geo_from_local(const LocalPoint& p) const {
  if (projection_ == Projection::kEquirectangular) {
    return {box_.wrap_lon(box_.center_lon_deg() + p.x * compression_ / metres_per_deg_lon_),
            box_.center_lat_deg() + p.y * compression_ / metres_per_deg_lat_, -p.z};
  }
  PJ_COORD c = proj_coord(p.x * compression_, p.y * compression_, 0.0, 0.0);
  {
    std::lock_guard lock(proj_->mutex);
    c = proj_trans(proj_->pj, PJ_INV, c);
  }
  return {box_.wrap_lon(c.lp.lam / kRad), c.lp.phi / kRad, -p.z};
}

std::vector<GeoPoint> LocalFrame::geo_from_local(std::span<const LocalPoint> points) const {
  std::vector<GeoPoint> out(points.size());
  if (projection_ == Projection::kEquirectangular) {
    for (std::size_t k = 0; k < points.size(); ++k) out[k] = geo_from_local(points[k]);
    return out;
  }
  std::vector<double> x(points.size()), y(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    x[k] = points[k].x * compression_;
    y[k] = points[k].y * compression_;
  }
  proj_->trans(PJ_INV, x, y);
  for (std::size_t k = 0; k < points.size(); ++k) {
    out[k] = {box_.wrap_lon(x[k] / kRad), y[k] / kRad, -points[k].z};
  }
  return out;
}

GeoBox LocalFrame::geo_bounds(const PlaneRect& rect) const {
  std::vector<LocalPoint> edge;
  edge.reserve(4 * static_cast<std::size_t>(kEdgeSamples));
  for (int k = 0; k < kEdgeSamples; ++k) {
    const double t = static_cast<double>(k) / (kEdgeSamples - 1);
    const double x = rect.x_min + t * (rect.x_max - rect.x_min);
    const double y = rect.y_min + t * (rect.y_max - rect.y_min);
    edge.insert(
        edge.end(),
        {{x, rect.y_min, 0.0}, {x, rect.y_max, 0.0}, {rect.x_min, y, 0.0}, {rect.x_max, y, 0.0}});
  }
  const double centre = box_.center_lon_deg();
  GeoBox b{HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL};
  for (const GeoPoint& g : geo_from_local(edge)) {
    const double lon = g.lon_deg + 360.0 * std::round((centre - g.lon_deg) / 360.0);
    b.lon_min_deg = std::min(b.lon_min_deg, lon), b.lon_max_deg = std::max(b.lon_max_deg, lon);
    b.lat_min_deg = std::min(b.lat_min_deg, g.lat_deg);
    b.lat_max_deg = std::max(b.lat_max_deg, g.lat_deg);
  }
  // A rectangle around a pole holds every longitude; its boundary alone does not show that.
  for (const double pole : {-90.0, 90.0}) {
    if (projection_ == Projection::kEquirectangular) break;
    const LocalPoint p = local_from_geo({centre, pole, 0.0});
    if (p.x >= rect.x_min && p.x <= rect.x_max && p.y >= rect.y_min && p.y <= rect.y_max) {
      b = {centre - 180.0, centre + 180.0, std::min(b.lat_min_deg, pole),
           std::max(b.lat_max_deg, pole)};
    }
  }
  return b;
}

std::vector<LocalPoint> LocalFrame::local_from_geo(std::span<const GeoPoint> points) const {
  std::vector<LocalPoint> out(points.size());
  if (projection_ == Projection::kEquirectangular) {
    for (std::size_t k = 0; k < points.size(); ++k) out[k] = local_from_geo(points[k]);
    return out;
  }
  std::vector<double> lam(points.size()), phi(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    lam[k] = box_.wrap_lon(points[k].lon_deg) * kRad;
    phi[k] = points[k].lat_deg * kRad;
  }
  proj_->trans(PJ_FWD, lam, phi);
  for (std::size_t k = 0; k < points.size(); ++k) {
    out[k] = {lam[k] / compression_, phi[k] / compression_, -points[k].depth_m};
  }
  return out;
}

ScaleError LocalFrame::scale_error() const {
  ScaleError worst{.worst = -1.0};
  auto consider = [&](double error, double lon, double lat) {
    if (error > worst.worst) worst = {error, lon, lat};
  };
  const double e2 = kWgs84F * (2.0 - kWgs84F);
  for (int j = 0; j < kScaleSamples; ++j) {
    const double lat =
        box_.lat_min_deg + (box_.lat_max_deg - box_.lat_min_deg) * j / (kScaleSamples - 1.0);
    if (projection_ == Projection::kEquirectangular) {
      // h = R / M(φ) along the meridian, k = R cos φ0 / (N(φ) cos φ) along the parallel, against
      // the ellipsoid's radii of curvature M and N; both depend on latitude only.
      const double s = std::sin(lat * kRad), w = std::sqrt(1.0 - e2 * s * s);
      const double m = kWgs84A * (1.0 - e2) / (w * w * w), n = kWgs84A / w;
      const double h = kEarthRadiusM / m;
      const double k =
          kEarthRadiusM * std::cos(box_.center_lat_deg() * kRad) / (n * std::cos(lat * kRad));
      consider(std::max(std::fabs(h - 1.0), std::fabs(k - 1.0)), box_.center_lon_deg(), lat);
      continue;
    }
    // The azimuthal frame's error grows with the distance from the centre, so the worst is on
    // the boundary: the first and last rows in full, the west and east ends of the others.
    const bool edge_row = j == 0 || j == kScaleSamples - 1;
    for (int i = 0; i < kScaleSamples; i += edge_row ? 1 : kScaleSamples - 1) {
      const double lon =
          box_.lon_min_deg + (box_.lon_max_deg - box_.lon_min_deg) * i / (kScaleSamples - 1.0);
      PJ_FACTORS f;
      {
        std::lock_guard lock(proj_->mutex);
        f = proj_factors(proj_->pj, proj_coord(lon * kRad, lat * kRad, 0.0, 0.0));
      }
      consider(std::max(std::fabs(f.tissot_semimajor - 1.0), std::fabs(f.tissot_semiminor - 1.0)),
               lon, lat);
    }
  }
  return worst;
}

}  // namespace auvplan
