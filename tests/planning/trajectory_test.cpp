// SPDX-License-Identifier: MIT
// The trajectory stage and the final check limit by limit, on tiny synthetic seabeds.
#include "planning/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/rng.h"
#include "planning/path_problem.h"
#include "test_terrains.h"

namespace auvplan::planning {
namespace {

using testing::flat_terrain;
using testing::make_terrain;
using testing::ridge_terrain;

VehicleLimits vehicle(double pitch_deg, double radius_m, double min_depth_m = 0.0) {
  VehicleLimits v;
  v.min_clearance_m = 20.0;
  v.max_pitch_deg = pitch_deg;
  v.min_turn_radius_m = radius_m;
  v.min_depth_m = min_depth_m;
  return v;
}

// Flat 1000 m seabed with a seamount at the origin rising to 50 m (Gaussian, σ = 800 m).
terrain::Terrain seamount_terrain() {
  return make_terrain(
      [](double x, double y) { return -1000.0 + 950.0 * std::exp(-(x * x + y * y) / 1.28e6); }, 41);
}

TEST(Trajectory, LimitsOffTheTrajectoryIsTheRouteAndItsCheckIsTheRoutesCheck) {
  const auto terrain = ridge_terrain(300.0);
  const VehicleLimits limits;  // defaults: no pitch, turn or depth limit
  ASSERT_FALSE(limits.shapes_trajectory());
  const Obstacles obstacles(terrain, limits);
  const std::vector<LocalPoint> route = {
      {-4000, 0, -900}, {-1000, 500, -250}, {1000, -500, -250}, {4000, 0, -900}};
  const Trajectory t = build_trajectory(obstacles, route, limits, 5.0);
  EXPECT_FALSE(t.shaped);
  ASSERT_EQ(t.waypoints.size(), route.size());
  for (std::size_t i = 0; i < route.size(); ++i) {
    EXPECT_EQ(t.waypoints[i].x, route[i].x);
    EXPECT_EQ(t.waypoints[i].z, route[i].z);
  }
  const TrajectoryCheck tc = check_trajectory(terrain, t, limits, 5.0);
  const PathCheck pc = check_path(terrain, route, limits, 5.0);
  EXPECT_EQ(tc.path.samples, pc.samples);
  EXPECT_EQ(tc.path.violating_samples, pc.violating_samples);
  EXPECT_EQ(tc.path.min_clearance_m, pc.min_clearance_m);
  EXPECT_EQ(tc.path.mean_clearance_m, pc.mean_clearance_m);
  EXPECT_EQ(tc.feasible, pc.collision_free);
  // The samples are the check's own points: as many, starting and ending on the route.
  EXPECT_EQ(t.samples.size(), pc.samples);
  EXPECT_EQ(t.samples.back().p.x, route.back().x);
  EXPECT_FALSE(tc.pitch.limited);
  EXPECT_TRUE(tc.pitch.holds);
  EXPECT_TRUE(tc.turn.holds);
}

TEST(Trajectory, ShortcutsAZigZagOverAFlatSeabedToTheStraightLine) {
  const auto terrain = flat_terrain(1000.0);
  const VehicleLimits limits = vehicle(20.0, 500.0);
  const Obstacles obstacles(terrain, limits);
  std::vector<LocalPoint> route = {{-4000, -1000, -500}};
  for (int i = 1; i < 10; ++i) route.push_back({-4000.0 + 800.0 * i, i % 2 ? 300.0 : -300.0, -500});
  route.push_back({4000, 1000, -500});
  const Trajectory t = build_trajectory(obstacles, route, limits);
  ASSERT_TRUE(t.shaped);
  ASSERT_EQ(t.waypoints.size(), 2u);
  const double straight = std::hypot(8000.0, 2000.0);
  EXPECT_NEAR(t.length_km(), straight / 1000.0, 1e-9);
  const TrajectoryCheck c = check_trajectory(terrain, t, limits);
  EXPECT_TRUE(c.feasible);
  EXPECT_TRUE(std::isinf(c.turn.value));
  EXPECT_NEAR(c.pitch.value, 0.0, 1e-9);
  EXPECT_NEAR(c.clearance.value, 500.0, 1e-6);
}

TEST(Trajectory, FilletsACornerWithAnArcOfTheTurnRadius) {
  const auto terrain = seamount_terrain();
  const VehicleLimits limits = vehicle(20.0, 1000.0);
  const Obstacles obstacles(terrain, limits);
  // The straight line start → goal crosses the seamount, so the corner at (0, 3000) stays; the
  // heading turns by 2·atan(3/4) = 73.7° there, which needs tangents of 1000·tan(36.9°) = 750 m.
  const std::vector<LocalPoint> route = {{-4000, 0, -500}, {0, 3000, -500}, {4000, 0, -500}};
  const Trajectory t = build_trajectory(obstacles, route, limits);
  ASSERT_EQ(t.waypoints.size(), 3u);
  EXPECT_NEAR(t.fillet_radius_m[1], 1000.0, 1e-3);
  const TrajectoryCheck c = check_trajectory(terrain, t, limits);
  EXPECT_TRUE(c.turn.holds) << c.turn.value;
  EXPECT_TRUE(c.feasible);
  // The tightest turn is the arc itself, measured from the samples alone.
  EXPECT_NEAR(c.turn.value, 1000.0, 1e-3);
  // It lies on the arc, near the corner: along the first leg's 5000 m less the 750 m tangent.
  EXPECT_GT(c.turn.along_km, 4.2);
  EXPECT_LT(c.turn.along_km, 5.0);
  // The arc cuts the corner: 2·750 m of legs become r·θ of arc.
  const double theta = 2.0 * std::atan(0.75);
  EXPECT_NEAR(t.length_km(), (10000.0 - 1500.0 + 1000.0 * theta) / 1000.0, 1e-6);
  // Heading turns from 53.1° to 126.9° (compass), monotonically.
  EXPECT_NEAR(t.samples.front().heading_deg, 53.13, 0.01);
  EXPECT_NEAR(t.samples.back().heading_deg, 126.87, 0.01);
  for (std::size_t k = 1; k < t.samples.size(); ++k) {
    EXPECT_GE(t.samples[k].heading_deg, t.samples[k - 1].heading_deg - 1e-9) << k;
  }
}

TEST(Trajectory, CornersTooCloseForTheRadiusAreReportedWithWhereTheyAre) {
  const auto terrain = seamount_terrain();
  const VehicleLimits limits = vehicle(0.0, 4000.0);
  const Obstacles obstacles(terrain, limits);
  // Round the seamount's north side: whichever corners the shortcut keeps, a 4 km radius needs
  // tangents longer than the legs.
  const std::vector<LocalPoint> route = {
      {-3000, 0, -500}, {-1500, 2500, -500}, {1500, 2500, -500}, {3000, 0, -500}};
  const Trajectory t = build_trajectory(obstacles, route, limits);
  const TrajectoryCheck c = check_trajectory(terrain, t, limits);
  EXPECT_TRUE(c.turn.limited);
  EXPECT_FALSE(c.turn.holds);
  EXPECT_LT(c.turn.value, 4000.0);
  EXPECT_FALSE(c.feasible);
  EXPECT_TRUE(c.path.collision_free);  // only the turn is broken
  EXPECT_TRUE(c.pitch.holds);
  EXPECT_GT(c.turn.along_km, 0.0);
  EXPECT_LT(c.turn.along_km, t.length_km());
}

// The shortcut must not undo what the cost asked for: a route whose corners all have room for
// their fillets (no cramped segment) keeps the full turn radius everywhere on its trajectory,
// even where skipping route points would have made a corner too sharp for its segments.
TEST(Trajectory, ARouteWithRoomForEveryFilletKeepsTheTurnRadius) {
  const auto terrain = seamount_terrain();
  Rng rng(17);
  int tried = 0, checked = 0;
  while (checked < 80 && tried < 8000) {
    ++tried;
    const double radius = rng.uniform(300.0, 3000.0);
    VehicleLimits limits = vehicle(0.0, radius);
    const LimitCounter counter(limits, 1.0);
    const Obstacles obstacles(terrain, limits);
    // Round the seamount at a random distance, with random wobbles.
    const double r0 = rng.uniform(1200.0, 4500.0), a0 = rng.uniform(0.0, 6.28);
    const double sweep = rng.uniform(1.5, 4.5);
    const int n = 6 + static_cast<int>(rng.below(12));
    std::vector<LocalPoint> route;
    for (int i = 0; i <= n; ++i) {
      const double a = a0 + sweep * i / n, r = r0 + rng.uniform(-300.0, 300.0);
      route.push_back({r * std::cos(a), r * std::sin(a), -500.0 + rng.uniform(-50.0, 50.0)});
    }
    CostTerms t;
    counter.count(
        route.size(), [&](std::size_t i) { return route[i]; }, t);
    bool clear = true;
    for (const auto& p : route) clear = clear && !obstacles.inside(p.x, p.y, p.z);
    if (t.cramped_segments > 0 || !clear) continue;
    ++checked;
    const Trajectory traj = build_trajectory(obstacles, route, limits);
    const TrajectoryCheck c = check_trajectory(terrain, traj, limits);
    EXPECT_TRUE(c.turn.holds) << "radius " << radius << ", tightest " << c.turn.value << " of "
                              << traj.waypoints.size() << " waypoints, try " << tried;
  }
  EXPECT_EQ(checked, 80);
}

TEST(Trajectory, SpreadsAClimbOverARidgeToThePitchLimit) {
  const auto terrain = ridge_terrain(100.0);  // crest at 100 m, the plain at 1000 m
  const VehicleLimits limits = vehicle(15.0, 0.0);
  const Obstacles obstacles(terrain, limits);
  // The route climbs 840 m over 700 m of horizontal distance (50°) on either side of the crest.
  const std::vector<LocalPoint> route = {
      {-4000, 0, -900}, {-700, 0, -900}, {0, 0, -60}, {700, 0, -900}, {4000, 0, -900}};
  const Trajectory t = build_trajectory(obstacles, route, limits);
  const TrajectoryCheck c = check_trajectory(terrain, t, limits);
  EXPECT_TRUE(c.pitch.holds) << c.pitch.value;
  EXPECT_LE(c.pitch.value, 15.0);
  EXPECT_TRUE(c.clearance.holds) << c.clearance.value;
  // The route itself climbs at 50° (and dips into the ridge's flank): the stage made it flyable.
  Trajectory raw;
  raw.shaped = true;
  raw.samples = describe_polyline(terrain, route);
  const TrajectoryCheck rc = check_trajectory(terrain, raw, limits);
  EXPECT_GT(rc.pitch.value, 45.0);
  EXPECT_FALSE(rc.pitch.holds);
  EXPECT_TRUE(c.feasible);
  // Endpoints exactly, and never deeper than the route at the same place.
  EXPECT_EQ(t.samples.front().p.z, -900.0);
  EXPECT_EQ(t.samples.back().p.z, -900.0);
  for (const auto& s : t.samples) EXPECT_GE(s.p.z, -900.0);
}

TEST(Trajectory, APitchLimitTheEndpointsCannotMeetBreaksTheClearanceAndSaysWhere) {
  const auto terrain = ridge_terrain(100.0);
  const VehicleLimits limits = vehicle(5.0, 0.0);  // 840 m at 5° needs 9.6 km each way
  const Obstacles obstacles(terrain, limits);
  const std::vector<LocalPoint> route = {
      {-4000, 0, -900}, {-700, 0, -900}, {0, 0, -60}, {700, 0, -900}, {4000, 0, -900}};
  const Trajectory t = build_trajectory(obstacles, route, limits);
  const TrajectoryCheck c = check_trajectory(terrain, t, limits);
  EXPECT_TRUE(c.pitch.holds);       // the profile never climbs steeper than allowed …
  EXPECT_FALSE(c.clearance.holds);  // … so it cannot get over the crest
  EXPECT_FALSE(c.feasible);
  EXPECT_NEAR(c.clearance.at.x, 0.0, 400.0);
  EXPECT_NEAR(c.clearance.along_km, 4.0, 0.5);
}

TEST(Trajectory, KeepsBelowTheMinimumDepth) {
  // A hill rising to 60 m: the straight line at 100 m hits it, so the route's climb to 5 m over
  // the top stays, and the stage caps it at the minimum depth, 30 m (still 10 m above the
  // 20 m clearance over the hill).
  const auto terrain = make_terrain(
      [](double x, double y) { return -1000.0 + 940.0 * std::exp(-(x * x + y * y) / 1.28e6); }, 41);
  const VehicleLimits limits = vehicle(20.0, 0.0, 30.0);
  const Obstacles obstacles(terrain, limits);
  const std::vector<LocalPoint> route = {{-4000, 0, -100}, {0, 0, -5}, {4000, 0, -100}};
  const Trajectory t = build_trajectory(obstacles, route, limits);
  EXPECT_EQ(t.waypoints.size(), 3u);
  const TrajectoryCheck c = check_trajectory(terrain, t, limits);
  EXPECT_TRUE(c.shallowest.limited);
  EXPECT_TRUE(c.shallowest.holds) << c.shallowest.value;
  EXPECT_NEAR(c.shallowest.value, 30.0, 1e-9);
  EXPECT_LE(std::fabs(c.shallowest.at.x), 1100.0);  // on the capped stretch
  EXPECT_TRUE(c.feasible);
  // The same route checked without the stage breaks the limit, and the check says where.
  Trajectory raw;
  raw.shaped = true;
  raw.samples = describe_polyline(terrain, route);
  const TrajectoryCheck rc = check_trajectory(terrain, raw, limits);
  EXPECT_FALSE(rc.shallowest.holds);
  EXPECT_NEAR(rc.shallowest.value, 5.0, 1e-9);
  EXPECT_NEAR(rc.shallowest.along_km, std::hypot(4000.0, 95.0) / 1000.0, 1e-9);
  EXPECT_FALSE(rc.feasible);
}

TEST(Trajectory, DescribesPitchHeadingAndRadiusFromThePointsAlone) {
  const auto terrain = flat_terrain(1000.0);
  // A circle of radius 400 sampled every 5°, climbing 1 m per 10 m of horizontal distance.
  std::vector<LocalPoint> pts;
  const double r = 400.0, step = std::numbers::pi / 36.0;
  for (int k = 0; k <= 36; ++k) {
    const double a = k * step;
    pts.push_back({r * std::cos(a), r * std::sin(a), -500.0 + 0.1 * r * a});
  }
  const auto s = describe_polyline(terrain, pts);
  for (std::size_t k = 1; k + 1 < s.size(); ++k) EXPECT_NEAR(s[k].turn_radius_m, r, 1e-6) << k;
  EXPECT_TRUE(std::isinf(s.front().turn_radius_m));
  // Pitch of the chord: 0.1·r·Δa up over 2r·sin(Δa/2) across.
  EXPECT_NEAR(s[0].pitch_deg,
              std::atan2(0.1 * r * step, 2.0 * r * std::sin(step / 2.0)) * 180.0 / std::numbers::pi,
              1e-9);
  // Counter-clockwise from (r, 0): heading north first, then turning west.
  EXPECT_NEAR(s[0].heading_deg, 360.0 - 2.5, 1e-9);
  EXPECT_NEAR(s[0].clearance_m, 500.0, 1e-9);
}

TEST(LimitCounter, CountsSteepAndCrampedSegmentsOnly) {
  VehicleLimits v = vehicle(10.0, 1000.0);
  const LimitCounter counter(v, 1.0);
  auto count = [&](const std::vector<LocalPoint>& p) {
    CostTerms t;
    counter.count(
        p.size(), [&](std::size_t i) { return p[i]; }, t);
    return std::pair{t.steep_segments, t.cramped_segments};
  };
  EXPECT_EQ(count({{0, 0, 0}, {1000, 0, -100}, {2000, 0, -100}}), std::pair(0, 0));
  EXPECT_EQ(count({{0, 0, 0}, {1000, 0, -200}, {2000, 0, -100}}), std::pair(1, 0));  // 11.3°
  // A right-angle turn needs tangents of 1000 m: a 3000 m leg fits it, a 900 m one does not.
  EXPECT_EQ(count({{0, 0, 0}, {3000, 0, 0}, {3000, 3000, 0}}), std::pair(0, 0));
  EXPECT_EQ(count({{0, 0, 0}, {900, 0, 0}, {900, 3000, 0}}), std::pair(0, 1));
  // Two right angles 1500 m apart need 2000 m of the middle leg.
  EXPECT_EQ(count({{0, 0, 0}, {3000, 0, 0}, {3000, 1500, 0}, {0, 1500, 0}}), std::pair(0, 1));
  // A vertical segment has no heading: the turn is measured between its neighbours, and it is
  // steep.
  EXPECT_EQ(count({{0, 0, 0}, {3000, 0, 0}, {3000, 0, -50}, {6000, 0, -50}}), std::pair(1, 0));
  // Limits off: nothing counts.
  const LimitCounter off(VehicleLimits{}, 1.0);
  EXPECT_FALSE(off.active());
  // In a compressed frame the limits are real: 100 m over 1 km real is 10 planning units.
  const LimitCounter compressed(v, 100.0);
  CostTerms t;
  const std::vector<LocalPoint> p = {{0, 0, 0}, {10, 0, -150}};  // 8.5° real
  compressed.count(
      p.size(), [&](std::size_t i) { return p[i]; }, t);
  EXPECT_EQ(t.steep_segments, 0);
}

TEST(LimitCounter, AnyPathKeepingTheLimitsCostsLessThanAnyPathBreakingOne) {
  const auto terrain = flat_terrain(1000.0);
  PathOptions options;
  options.route_points = 3;
  options.vehicle = vehicle(20.0, 800.0);
  const PathProblem problem(terrain, {-4000, 0, -500}, {4000, 0, -500}, options);
  // The longest compliant detour the box allows against the straight line with one kink.
  const std::vector<double> detour = {-4000, 5000, -500, 0, 5000, -500, 4000, 5000, -500};
  const std::vector<double> kinked = {-100, 0, -500, 0, 300, -500, 100, 0, -500};
  const CostTerms d = problem.cost_terms(detour);
  const CostTerms k = problem.cost_terms(kinked);
  EXPECT_EQ(d.steep_segments + d.cramped_segments, 0);
  EXPECT_GT(k.cramped_segments, 0);
  EXPECT_GT(d.length, k.length);
  EXPECT_LT(d.total, k.total);
}

}  // namespace
}  // namespace auvplan::planning
