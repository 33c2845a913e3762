// SPDX-License-Identifier: MIT
// From route points to what the vehicle flies: the trajectory stage after the optimizer, and the
// final check of a trajectory limit by limit (docs/planning.md, "Trajectory").
#pragma once

#include <limits>
#include <span>
#include <vector>

#include "core/geo.h"
#include "planning/path_check.h"
#include "planning/path_options.h"
#include "planning/path_problem.h"
#include "terrain/terrain.h"

namespace auvplan::planning {

/// One sample of a trajectory and what the vehicle does there. Angles and lengths are real (the
/// frame's horizontal compression undone), whatever the planning frame.
struct TrajectorySample {
  LocalPoint p;              // position, planning frame
  GeoPoint geo;              // the same position as (lon, lat, depth)
  double along_km = 0.0;     // real 3D distance flown from the start, kilometres
  double heading_deg = 0.0;  // compass heading of the horizontal motion towards the next sample,
                             // clockwise from north, [0, 360); the last sample keeps the one before
  double pitch_deg = 0.0;  // climb angle towards the next sample, degrees, positive up, [−90, 90];
                           // the last sample keeps the one before
  /// Horizontal radius of the circle through the previous, this and the next sample (their
  /// circumradius), real metres; +inf where the three are collinear (a radius above 1e9 m, which
  /// is rounding on a straight stretch), at the two ends, and where a neighbour lies vertically
  /// above or below (no horizontal direction to turn).
  double turn_radius_m = std::numeric_limits<double>::infinity();
  double clearance_m = 0.0;  // z − seabed elevation, metres
};

/// What the vehicle flies.
struct Trajectory {
  /// false: the vehicle limits that shape a trajectory are all off (VehicleLimits::
  /// shapes_trajectory()), and the trajectory is the route polyline itself, sampled as the final
  /// check samples it. true: built by the stage of build_trajectory().
  bool shaped = false;
  std::vector<LocalPoint> waypoints;  // the route after shortcutting: start, kept points, goal
  std::vector<std::size_t> waypoint_index;  // index in the route of each waypoint
  /// Radius of the arc filleted at each waypoint, real metres (0 at start and goal, where the
  /// route does not turn, and where the turn radius is not limited).
  std::vector<double> fillet_radius_m;
  std::vector<TrajectorySample> samples;  // start … goal
  double horizontal_compression = 1.0;    // of the frame the points are in
  /// Real length, kilometres (0 without samples).
  double length_km() const { return samples.empty() ? 0.0 : samples.back().along_km; }
  /// The samples' positions, in order.
  std::vector<LocalPoint> points() const;
};

/// The samples of a polyline with what the vehicle does at each (TrajectorySample): position as
/// (lon, lat, depth) in the terrain's frame, along, heading and pitch from each point to the next,
/// turn radius from each point and its two neighbours, clearance over `terrain`. These are the
/// formulas the final check judges by.
std::vector<TrajectorySample> describe_polyline(const terrain::Terrain& terrain,
                                                std::span<const LocalPoint> points);

/// The spacing of a shaped trajectory's samples, planning-frame metres: the final check's `step`
/// (0 = default_check_step), but no more than a quarter of the smaller grid spacing or a quarter
/// of the turn radius (in the frame) when it is limited.
double trajectory_step(const terrain::Terrain& terrain, const VehicleLimits& limits,
                       double step = 0.0);

/// The trajectory stage: turns a route (start, route points, goal; planning frame, >= 2 points)
/// into a trajectory that respects `limits` where the seabed and the endpoints allow.
/// Limits off (!limits.shapes_trajectory()): the route itself, sampled as check_path() samples it
/// at `step`. Limits on, in three steps (docs/planning.md explains why this design):
///  1. shortcut: from each kept point, the farthest later route point reachable by a straight
///     segment that stays outside every obstacle (Obstacles, at the check's spacing) and is no
///     steeper than max_pitch_deg; scanning stops at the first segment that fails;
///  2. fillet: each corner of the shortcut polyline becomes a horizontal circular arc of radius
///     min_turn_radius_m, tangent to both segments; where the segments are too short for the
///     tangents, the arcs share them in proportion and their radius shrinks (the check reports it);
///  3. depth: along the filleted track, sampled every trajectory_step(), the depth profile is the
///     lowest one that is no deeper than the route, keeps the clearance above the seabed (at the
///     check's spacing between samples) and climbs or dives no steeper than max_pitch_deg (the
///     smallest slope-limited upper envelope); then capped at min_depth_m and pinned to the start
///     and goal depths by slope-limited cones, which is where a limit can still be broken.
/// `obstacles` must have been built from `limits` (PathProblem::obstacles() of the problem that
/// planned the route); its terrain is the seabed. Deterministic; throws std::invalid_argument for
/// fewer than 2 points, invalid limits or a negative step.
Trajectory build_trajectory(const Obstacles& obstacles, std::span<const LocalPoint> route,
                            const VehicleLimits& limits, double step = 0.0);

/// Indices of the samples that keep `trajectory` within `tolerance_m` (real metres, 3D, the
/// frame's compression undone; > 0): Ramer–Douglas–Peucker over the samples, first and last always
/// kept. A vehicle flying straight between the kept samples stays within `tolerance_m` of the
/// checked trajectory (what a mission file with few waypoints needs). Ascending.
std::vector<std::size_t> simplify_samples(const Trajectory& trajectory, double tolerance_m);

/// The worst value of one limit along a trajectory, and where it occurs.
struct LimitExtreme {
  double value = 0.0;     // the extreme (units of the limit)
  double along_km = 0.0;  // real distance from the start to it, kilometres
  LocalPoint at;          // its position, planning frame
  bool limited = false;   // whether the vehicle has this limit
  bool holds = true;      // whether the extreme respects it (true when not limited)
};

/// The final check of a trajectory, limit by limit.
struct TrajectoryCheck {
  PathCheck path;           // dense check at the check's spacing (clearance, depth, collisions)
  LimitExtreme pitch;       // steepest |pitch|, degrees (max_pitch_deg)
  LimitExtreme turn;        // tightest turn radius, real metres (min_turn_radius_m); +inf if none
  LimitExtreme shallowest;  // least depth, metres (min_depth_m, or the surface)
  LimitExtreme deepest;     // greatest depth, metres (max_depth_m)
  LimitExtreme clearance;   // least height above the seabed, metres (min_clearance_m)
  bool feasible = false;    // every limit holds at every sample and every check point
};

/// Checks `trajectory` against `limits`: the dense path check (check_path at `step`) of its
/// samples, and pitch and turn radius at every sample. Limits off, pitch and turn are reported
/// but not limited, so `feasible` equals path.collision_free, as before these limits.
TrajectoryCheck check_trajectory(const terrain::Terrain& terrain, const Trajectory& trajectory,
                                 const VehicleLimits& limits, double step = 0.0);

}  // namespace auvplan::planning
