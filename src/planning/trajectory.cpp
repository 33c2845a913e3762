// SPDX-License-Identifier: MIT
#include "planning/trajectory.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "planning/path_problem.h"

namespace auvplan::planning {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// The profile keeps this much (metres) above seabed + clearance, so that rounding in the check's
// own evaluation of the same points cannot put them back inside the clearance band.
constexpr double kLiftMarginM = 1e-3;
// Fillets are built this much (relative) wider than the limit and slopes this much shallower, so
// that the check's recomputation from the samples, which rounds differently, still finds them
// within the limit (the rounding is ~1e-12 relative; docs/planning.md).
constexpr double kRadiusSlack = 1e-7;
constexpr double kSlopeSlack = 1e-9;
// Passes of "lift the samples where the check would find the clearance broken between them".
constexpr int kLiftPasses = 4;
// Three samples of a straight stretch are collinear only up to rounding: their circumradius comes
// out at 1e12–1e14 m. Anything above a million kilometres is straight.
constexpr double kStraightRadiusM = 1e9;

// Subdivision of a segment as check_path() does it: pieces = max(1, ceil(len / step)).
std::size_t pieces_of(double len, double step) {
  return static_cast<std::size_t>(std::max(1.0, std::ceil(len / step)));
}

double horizontal(const LocalPoint& a, const LocalPoint& b) {
  return std::hypot(b.x - a.x, b.y - a.y);
}

double length3(const LocalPoint& a, const LocalPoint& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, dz = b.z - a.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// The route polyline sampled exactly as check_path() samples it.
std::vector<LocalPoint> sample_like_check(std::span<const LocalPoint> route, double step) {
  std::vector<LocalPoint> out{route[0]};
  for (std::size_t i = 1; i < route.size(); ++i) {
    const LocalPoint& a = route[i - 1];
    const LocalPoint& b = route[i];
    const double dx = b.x - a.x, dy = b.y - a.y, dz = b.z - a.z;
    const std::size_t pieces = pieces_of(std::sqrt(dx * dx + dy * dy + dz * dz), step);
    for (std::size_t j = 1; j < pieces; ++j) {
      const double t = static_cast<double>(j) / static_cast<double>(pieces);
      out.push_back({a.x + t * dx, a.y + t * dy, a.z + t * dz});
    }
    out.push_back(b);
  }
  return out;
}

// Step 1. A segment is usable when it is no steeper than the pitch limit and every point of it,
// at the check's spacing, is outside every obstacle.
bool segment_clear(const Obstacles& obstacles, const LocalPoint& a, const LocalPoint& b,
                   double slope, double step) {
  const double dx = b.x - a.x, dy = b.y - a.y, dz = b.z - a.z;
  if (slope > 0.0 && std::fabs(dz) > slope * std::hypot(dx, dy)) return false;
  const std::size_t pieces = pieces_of(std::sqrt(dx * dx + dy * dy + dz * dz), step);
  for (std::size_t j = 0; j <= pieces; ++j) {
    const double t = static_cast<double>(j) / static_cast<double>(pieces);
    if (obstacles.inside(a.x + t * dx, a.y + t * dy, a.z + t * dz)) return false;
  }
  return true;
}

// Indices of the route points kept.
std::vector<std::size_t> shortcut(const Obstacles& obstacles, std::span<const LocalPoint> route,
                                  double slope, double step) {
  std::vector<std::size_t> kept{0};
  std::size_t a = 0;
  const std::size_t last = route.size() - 1;
  while (a < last) {
    std::size_t reach = a + 1;  // the next route point, usable or not, is always kept
    for (std::size_t j = a + 2; j <= last; ++j) {
      if (!segment_clear(obstacles, route[a], route[j], slope, step)) break;
      reach = j;
    }
    kept.push_back(reach);
    a = reach;
  }
  return kept;
}

// Step 1, continued: a shortcut can leave a corner its segments are too short to fillet (a
// cramped segment, as the cost counts them) where the route had none. The route points the
// shortcut skipped around every cramped segment (from the waypoint before it to the one after)
// are put back, until no segment is cramped or the route is whole again: a route the cost found
// free of cramped segments then gives a trajectory whose every arc has the full radius.
void restore_cramped(const LimitCounter& counter, std::span<const LocalPoint> route,
                     std::vector<std::size_t>& kept) {
  while (true) {
    std::vector<std::size_t> cramped;
    counter.visit(
        kept.size(), [&](std::size_t i) { return route[kept[i]]; }, [](std::size_t) {},
        [&](std::size_t s) { cramped.push_back(s); });
    std::vector<bool> keep(route.size(), false);
    for (const std::size_t i : kept) keep[i] = true;
    bool changed = false;
    for (const std::size_t s : cramped) {
      const std::size_t from = kept[s > 0 ? s - 1 : 0];
      const std::size_t to = kept[std::min(s + 2, kept.size() - 1)];
      for (std::size_t i = from; i <= to; ++i) {
        if (!keep[i]) keep[i] = changed = true;
      }
    }
    if (!changed) return;
    kept.clear();
    for (std::size_t i = 0; i < keep.size(); ++i) {
      if (keep[i]) kept.push_back(i);
    }
  }
}

// Step 2. One piece of the horizontal track with the route's depth along it: a straight line, or
// a horizontal circular arc (centre c, radius r, from angle phi0 through the signed sweep).
struct Piece {
  bool arc = false;
  LocalPoint a, b;  // ends (z: the route's depth there)
  double cx = 0.0, cy = 0.0, r = 0.0, phi0 = 0.0, sweep = 0.0;
  double horizontal_length() const { return arc ? r * std::fabs(sweep) : horizontal(a, b); }
  LocalPoint at(double t) const {
    const double z = a.z + t * (b.z - a.z);
    if (!arc) return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), z};
    const double phi = phi0 + t * sweep;
    return {cx + r * std::cos(phi), cy + r * std::sin(phi), z};
  }
};

struct Track {
  std::vector<Piece> pieces;
  std::vector<double> radius;  // per waypoint, planning frame (0: none)
};

// Where a point at horizontal distance `d` from `to` back along the segment from → to lies.
LocalPoint back_from(const LocalPoint& from, const LocalPoint& to, double d, double h) {
  const double f = h > 0.0 ? d / h : 0.0;
  return {to.x + f * (from.x - to.x), to.y + f * (from.y - to.y), to.z + f * (from.z - to.z)};
}

Track fillet(const std::vector<LocalPoint>& w, double radius) {
  const std::size_t m = w.size();
  std::vector<double> h(m - 1), ux(m - 1, 0.0), uy(m - 1, 0.0);
  for (std::size_t k = 0; k + 1 < m; ++k) {
    h[k] = horizontal(w[k], w[k + 1]);
    if (h[k] > 0.0) ux[k] = (w[k + 1].x - w[k].x) / h[k], uy[k] = (w[k + 1].y - w[k].y) / h[k];
  }
  // Tangent length wanted at each corner: d = r·tan(θ/2), tan(θ/2) = |u×v| / (1 + u·v).
  std::vector<double> tan_half(m, 0.0), d(m, 0.0), sign(m, 0.0);
  if (radius > 0.0) {
    for (std::size_t i = 1; i + 1 < m; ++i) {
      if (!(h[i - 1] > 0.0) || !(h[i] > 0.0)) continue;  // a vertical leg: no heading to turn
      const double cross = ux[i - 1] * uy[i] - uy[i - 1] * ux[i];
      const double dot = ux[i - 1] * ux[i] + uy[i - 1] * uy[i];
      // A full reversal has no fillet: the corner stays, and the check reports the turn.
      if (!(1.0 + dot > 0.0)) continue;
      sign[i] = cross >= 0.0 ? 1.0 : -1.0;
      tan_half[i] = std::fabs(cross) / (1.0 + dot);
      // No tangent can be longer than either of its segments.
      d[i] = std::min({radius * tan_half[i], h[i - 1], h[i]});
    }
  }
  // Where the two tangents of a segment overlap, they share it in proportion.
  std::vector<double> scale(m - 1, 1.0);
  for (std::size_t k = 0; k + 1 < m; ++k) {
    const double need = d[k] + d[k + 1];
    if (need > h[k]) scale[k] = h[k] / need;
  }
  Track track;
  track.radius.assign(m, 0.0);
  std::vector<LocalPoint> in(m), out(m);
  for (std::size_t i = 0; i < m; ++i) {
    in[i] = out[i] = w[i];
    if (i == 0 || i + 1 == m || !(d[i] > 0.0)) continue;
    const double di = d[i] * std::min(scale[i - 1], scale[i]);
    if (!(di > 0.0) || !(tan_half[i] > 0.0)) continue;
    in[i] = back_from(w[i - 1], w[i], di, h[i - 1]);
    out[i] = back_from(w[i + 1], w[i], di, h[i]);
    track.radius[i] = di / tan_half[i];
  }
  for (std::size_t k = 0; k + 1 < m; ++k) {
    if (k > 0 && track.radius[k] > 0.0) {
      const double r = track.radius[k];
      // Centre: from the arc's start, a radius to the left (left turn) or right of the incoming
      // direction.
      Piece arc;
      arc.arc = true;
      arc.a = in[k];
      arc.b = out[k];
      arc.r = r;
      arc.cx = in[k].x - sign[k] * r * uy[k - 1];
      arc.cy = in[k].y + sign[k] * r * ux[k - 1];
      arc.phi0 = std::atan2(in[k].y - arc.cy, in[k].x - arc.cx);
      arc.sweep = sign[k] * 2.0 * std::atan(tan_half[k]);
      track.pieces.push_back(arc);
    }
    Piece line;
    line.a = out[k];
    line.b = in[k + 1];
    if (length3(line.a, line.b) > 0.0) track.pieces.push_back(line);
  }
  return track;
}

// Step 3, sampling: every piece at a spacing of at most `step` of its (route-depth) 3D length.
std::vector<LocalPoint> sample_track(const Track& track, const LocalPoint& start, double step) {
  std::vector<LocalPoint> out{start};
  for (const Piece& p : track.pieces) {
    const double hl = p.horizontal_length(), dz = p.b.z - p.a.z;
    const std::size_t n = pieces_of(std::sqrt(hl * hl + dz * dz), step);
    for (std::size_t j = 1; j <= n; ++j) {
      out.push_back(j == n ? p.b : p.at(static_cast<double>(j) / static_cast<double>(n)));
    }
  }
  return out;
}

// The smallest function >= floor (at the samples) whose slope against horizontal distance s is at
// most `slope` (+inf: none): two passes of z_k = max(z_k, z_{k∓1} − slope·Δs).
void slope_limited_envelope(std::vector<double>& z, const std::vector<double>& s, double slope) {
  if (!std::isfinite(slope)) return;
  for (std::size_t k = 1; k < z.size(); ++k)
    z[k] = std::max(z[k], z[k - 1] - slope * (s[k] - s[k - 1]));
  for (std::size_t k = z.size() - 1; k-- > 0;) {
    z[k] = std::max(z[k], z[k + 1] - slope * (s[k + 1] - s[k]));
  }
}

}  // namespace

std::vector<LocalPoint> Trajectory::points() const {
  std::vector<LocalPoint> pts;
  pts.reserve(samples.size());
  for (const auto& s : samples) pts.push_back(s.p);
  return pts;
}

std::vector<TrajectorySample> describe_polyline(const terrain::Terrain& terrain,
                                                std::span<const LocalPoint> points) {
  const double c = terrain.frame().horizontal_compression();
  std::vector<TrajectorySample> out(points.size());
  double along = 0.0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    TrajectorySample& s = out[k];
    s.p = points[k];
    s.geo = terrain.frame().geo_from_local(s.p);
    s.clearance_m = s.p.z - terrain.elevation(s.p.x, s.p.y);
    if (k > 0) {
      const LocalPoint& a = points[k - 1];
      const double dx = c * (s.p.x - a.x), dy = c * (s.p.y - a.y), dz = s.p.z - a.z;
      along += std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    s.along_km = along / 1000.0;
  }
  // Heading and pitch of the motion towards the next sample; the last keeps the one before.
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const LocalPoint& a = points[k];
    const LocalPoint& b = points[k + 1];
    const double dx = c * (b.x - a.x), dy = c * (b.y - a.y), dz = b.z - a.z;
    const double h = std::hypot(dx, dy);
    double heading = k > 0 ? out[k - 1].heading_deg : 0.0;
    if (h > 0.0) {
      heading = std::atan2(dx, dy) * kDegPerRad;
      if (heading < 0.0) heading += 360.0;
    }
    out[k].heading_deg = heading;
    out[k].pitch_deg = std::atan2(dz, h) * kDegPerRad;
  }
  if (points.size() >= 2) {
    out.back().heading_deg = out[out.size() - 2].heading_deg;
    out.back().pitch_deg = out[out.size() - 2].pitch_deg;
  }
  // Turn radius: circumradius abc / (4·area) of the horizontal triangle of three samples.
  for (std::size_t k = 1; k + 1 < points.size(); ++k) {
    const LocalPoint& p = points[k - 1];
    const LocalPoint& q = points[k];
    const LocalPoint& r = points[k + 1];
    const double ax = c * (q.x - p.x), ay = c * (q.y - p.y);
    const double bx = c * (r.x - q.x), by = c * (r.y - q.y);
    const double la = std::hypot(ax, ay), lb = std::hypot(bx, by);
    const double lc = std::hypot(ax + bx, ay + by);
    const double twice_area = std::fabs(ax * by - ay * bx);
    if (la > 0.0 && lb > 0.0 && twice_area > 0.0) {
      const double radius = la * lb * lc / (2.0 * twice_area);
      if (radius <= kStraightRadiusM) out[k].turn_radius_m = radius;
    }
  }
  return out;
}

double trajectory_step(const terrain::Terrain& terrain, const VehicleLimits& limits, double step) {
  if (!(step >= 0.0) || !std::isfinite(step)) {
    throw std::invalid_argument("trajectory step must be >= 0 (0 = default)");
  }
  if (step == 0.0) step = default_check_step(terrain);
  const auto& g = terrain.grid();
  step = std::min(step, 0.25 * std::min(g.dx, g.dy));
  if (limits.min_turn_radius_m > 0.0) {
    step =
        std::min(step, 0.25 * limits.min_turn_radius_m / terrain.frame().horizontal_compression());
  }
  return step;
}

Trajectory build_trajectory(const Obstacles& obstacles, std::span<const LocalPoint> route,
                            const VehicleLimits& limits, double step) {
  const terrain::Terrain& terrain = obstacles.terrain();
  if (route.size() < 2) {
    throw std::invalid_argument("build_trajectory: a route needs at least 2 points");
  }
  limits.validate();
  Trajectory t;
  t.horizontal_compression = terrain.frame().horizontal_compression();
  if (!limits.shapes_trajectory()) {
    if (!(step >= 0.0) || !std::isfinite(step)) {
      throw std::invalid_argument("trajectory step must be >= 0 (0 = default)");
    }
    t.waypoints.assign(route.begin(), route.end());
    t.waypoint_index.resize(route.size());
    for (std::size_t i = 0; i < route.size(); ++i) t.waypoint_index[i] = i;
    t.fillet_radius_m.assign(route.size(), 0.0);
    t.samples = describe_polyline(
        terrain, sample_like_check(route, step == 0.0 ? default_check_step(terrain) : step));
    return t;
  }
  t.shaped = true;
  const double c = terrain.frame().horizontal_compression();
  const double h = trajectory_step(terrain, limits, step);
  const double check_step = step == 0.0 ? default_check_step(terrain) : step;
  // Slope in the planning frame: real tan(pitch) times the compression (Δz over Δs/c).
  const double slope = limits.max_pitch_deg > 0.0
                           ? std::tan(limits.max_pitch_deg / kDegPerRad) * c * (1.0 - kSlopeSlack)
                           : std::numeric_limits<double>::infinity();

  // 1. Shortcut.
  t.waypoint_index = shortcut(obstacles, route, std::isfinite(slope) ? slope : 0.0, check_step);
  // The turn limit only: a steep segment is not the shortcut's doing (it keeps none).
  VehicleLimits turns_only;
  turns_only.min_turn_radius_m = limits.min_turn_radius_m;
  restore_cramped(LimitCounter(turns_only, c), route, t.waypoint_index);
  for (const std::size_t i : t.waypoint_index) t.waypoints.push_back(route[i]);
  // 2. Fillet.
  const double radius = limits.min_turn_radius_m / c * (1.0 + kRadiusSlack);
  const Track track = fillet(t.waypoints, radius);
  t.fillet_radius_m.resize(track.radius.size());
  for (std::size_t i = 0; i < track.radius.size(); ++i) t.fillet_radius_m[i] = track.radius[i] * c;
  // 3. Depth profile along the track.
  std::vector<LocalPoint> pts = sample_track(track, t.waypoints.front(), h);
  const std::size_t n = pts.size();
  std::vector<double> s(n, 0.0), floor_z(n);
  for (std::size_t k = 1; k < n; ++k) s[k] = s[k - 1] + horizontal(pts[k - 1], pts[k]);
  const double lift = limits.min_clearance_m + kLiftMarginM;
  for (std::size_t k = 0; k < n; ++k) {
    floor_z[k] = std::max(pts[k].z, terrain.elevation(pts[k].x, pts[k].y) + lift);
  }
  const double ceiling = -limits.min_depth_m;
  const LocalPoint start = route.front(), goal = route.back();
  const double total = s.back();
  std::vector<double> z;
  for (int pass = 0; pass < kLiftPasses; ++pass) {
    z = floor_z;
    slope_limited_envelope(z, s, slope);
    for (std::size_t k = 0; k < n; ++k) {
      z[k] = std::min(z[k], ceiling);
      if (std::isfinite(slope)) {
        z[k] = std::min({z[k], start.z + slope * s[k], goal.z + slope * (total - s[k])});
      }
    }
    z.front() = start.z;
    z.back() = goal.z;
    // Between two samples the check looks at its own points (at check_step along the segment):
    // where the seabed bulges above the chord there, raise both ends by the shortfall.
    bool raised = false;
    for (std::size_t k = 0; k + 1 < n; ++k) {
      const LocalPoint a{pts[k].x, pts[k].y, z[k]}, b{pts[k + 1].x, pts[k + 1].y, z[k + 1]};
      const double dx = b.x - a.x, dy = b.y - a.y, dz = b.z - a.z;
      const std::size_t pieces = pieces_of(std::sqrt(dx * dx + dy * dy + dz * dz), check_step);
      double shortfall = 0.0;
      for (std::size_t j = 1; j < pieces; ++j) {
        const double u = static_cast<double>(j) / static_cast<double>(pieces);
        const double need =
            terrain.elevation(a.x + u * dx, a.y + u * dy) + limits.min_clearance_m - (a.z + u * dz);
        shortfall = std::max(shortfall, need);
      }
      if (shortfall > 0.0) {
        floor_z[k] = std::max(floor_z[k], z[k] + shortfall + kLiftMarginM);
        floor_z[k + 1] = std::max(floor_z[k + 1], z[k + 1] + shortfall + kLiftMarginM);
        raised = true;
      }
    }
    if (!raised) break;
  }
  for (std::size_t k = 0; k < n; ++k) pts[k].z = z[k];
  pts.front() = start;
  pts.back() = goal;
  t.samples = describe_polyline(terrain, pts);
  return t;
}

std::vector<std::size_t> simplify_samples(const Trajectory& trajectory, double tolerance_m) {
  if (!(tolerance_m > 0.0)) {
    throw std::invalid_argument("simplify_samples: the tolerance must be > 0");
  }
  const auto& s = trajectory.samples;
  if (s.size() <= 2) {
    std::vector<std::size_t> all(s.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    return all;
  }
  const double c = trajectory.horizontal_compression;
  auto real = [&](std::size_t i) {
    return std::array<double, 3>{c * s[i].p.x, c * s[i].p.y, s[i].p.z};
  };
  // Distance from point p to the segment a–b, real metres.
  auto distance = [&](std::size_t i, std::size_t a, std::size_t b) {
    const auto p = real(i), pa = real(a), pb = real(b);
    double ab[3], ap[3], len2 = 0.0, t = 0.0;
    for (int d = 0; d < 3; ++d) ab[d] = pb[d] - pa[d], ap[d] = p[d] - pa[d], len2 += ab[d] * ab[d];
    if (len2 > 0.0)
      t = std::clamp((ap[0] * ab[0] + ap[1] * ab[1] + ap[2] * ab[2]) / len2, 0.0, 1.0);
    double d2 = 0.0;
    for (int d = 0; d < 3; ++d) d2 += (ap[d] - t * ab[d]) * (ap[d] - t * ab[d]);
    return std::sqrt(d2);
  };
  std::vector<bool> keep(s.size(), false);
  keep.front() = keep.back() = true;
  // An explicit stack: a trajectory has thousands of samples.
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, s.size() - 1}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    double worst = 0.0;
    std::size_t at = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const double d = distance(i, a, b);
      if (d > worst) worst = d, at = i;
    }
    if (worst > tolerance_m) {
      keep[at] = true;
      stack.push_back({a, at});
      stack.push_back({at, b});
    }
  }
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < keep.size(); ++i) {
    if (keep[i]) out.push_back(i);
  }
  return out;
}

TrajectoryCheck check_trajectory(const terrain::Terrain& terrain, const Trajectory& trajectory,
                                 const VehicleLimits& limits, double step) {
  if (trajectory.samples.empty()) {
    throw std::invalid_argument("check_trajectory: the trajectory has no samples");
  }
  TrajectoryCheck check;
  // Limits off, the trajectory is the route: checked as the route always was (its samples are
  // the check's own points, and re-sampling them could add a point where rounding lengthens a
  // piece by an ulp).
  check.path = trajectory.shaped ? check_path(terrain, trajectory.points(), limits, step)
                                 : check_path(terrain, trajectory.waypoints, limits, step);
  const auto& samples = trajectory.samples;

  check.pitch.limited = limits.max_pitch_deg > 0.0;
  check.turn.limited = limits.min_turn_radius_m > 0.0;
  check.turn.value = std::numeric_limits<double>::infinity();
  check.pitch.at = check.turn.at = samples.front().p;
  for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
    const double pitch = std::fabs(samples[k].pitch_deg);
    if (pitch > check.pitch.value) {
      check.pitch.value = pitch;
      // The steepest stretch runs from sample k to k+1: report its middle.
      check.pitch.along_km = 0.5 * (samples[k].along_km + samples[k + 1].along_km);
      const LocalPoint &a = samples[k].p, &b = samples[k + 1].p;
      check.pitch.at = {0.5 * (a.x + b.x), 0.5 * (a.y + b.y), 0.5 * (a.z + b.z)};
    }
  }
  for (const auto& s : samples) {
    if (s.turn_radius_m < check.turn.value) {
      check.turn.value = s.turn_radius_m;
      check.turn.along_km = s.along_km;
      check.turn.at = s.p;
    }
  }
  check.pitch.holds = !check.pitch.limited || check.pitch.value <= limits.max_pitch_deg;
  check.turn.holds = !check.turn.limited || check.turn.value >= limits.min_turn_radius_m;

  const PathCheck& p = check.path;
  check.shallowest = {.value = p.min_depth_m,
                      .along_km = p.min_depth_along_km,
                      .at = p.min_depth_at,
                      .limited = limits.min_depth_m > 0.0,
                      .holds = p.min_depth_m >= limits.min_depth_m};
  // Deepest: from the samples (the dense check records only the value; the deepest point of a
  // polyline is one of its vertices).
  check.deepest.value = p.max_depth_m;
  check.deepest.limited = limits.max_depth_m > 0.0;
  check.deepest.holds = !check.deepest.limited || p.max_depth_m <= limits.max_depth_m;
  for (const auto& s : samples) {
    if (-s.p.z == p.max_depth_m) {
      check.deepest.at = s.p;
      check.deepest.along_km = s.along_km;
      break;
    }
  }
  check.clearance = {.value = p.min_clearance_m,
                     .along_km = p.min_clearance_along_km,
                     .at = p.min_clearance_at,
                     .limited = true,
                     .holds = p.min_clearance_m >= limits.min_clearance_m};
  check.feasible = p.collision_free && check.pitch.holds && check.turn.holds;
  return check;
}

}  // namespace auvplan::planning
