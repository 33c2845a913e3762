// SPDX-License-Identifier: MIT
#include "planning/planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "planning/path_geo.h"
#include "terrain/load_terrain.h"
#include "test_terrains.h"

namespace auvplan::planning {
namespace {

using testing::flat_terrain;
using testing::ridge_terrain;

// Small and quick: 8 route points, 20 fireflies, 4,000 evaluations.
PlanRequest small_request(const terrain::Terrain& terrain, LocalPoint start, LocalPoint goal) {
  PlanRequest r;
  r.start = terrain.frame().geo_from_local(start);
  r.goal = terrain.frame().geo_from_local(goal);
  r.path.route_points = 8;
  r.path.cost.samples_per_segment = 8;
  r.path.vehicle.min_clearance_m = 20.0;
  r.algorithm_options.population = 20;
  r.max_evaluations = 4000;
  r.seed = 42;
  return r;
}

double straight_distance(LocalPoint a, LocalPoint b) {
  return std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) +
                   (b.z - a.z) * (b.z - a.z));
}

TEST(Planner, FlatSeabedGivesANearlyStraightPath) {
  const auto terrain = flat_terrain(1000.0);
  const LocalPoint s{-4000, -1000, -300}, g{4000, 1500, -300};
  const PlanResult r = plan_path(terrain, small_request(terrain, s, g));
  ASSERT_EQ(r.status, PlanStatus::kFeasible) << r.message;
  ASSERT_EQ(r.runs.size(), 1u);
  const RunPlan& run = r.runs[0];
  EXPECT_EQ(run.cost.route_points_inside + run.cost.evaluating_points_inside, 0);
  EXPECT_LT(run.length_planning, 1.01 * straight_distance(s, g));
  // Compression 1: the frame's length is the real (geodesic) one within its scale error.
  EXPECT_NEAR(run.length_km / (run.length_planning / 1000.0), 1.0, r.scale_error);
  EXPECT_NEAR(run.length_km, real_length_km(run.geo_path), 1e-12);
  EXPECT_TRUE(run.check.collision_free);
  EXPECT_EQ(run.evaluations, 4000u);
  ASSERT_FALSE(run.trace.empty());
  EXPECT_DOUBLE_EQ(run.trace.back().best, run.cost.total);  // the reported path is the traced best
  EXPECT_EQ(run.path.size(), 10u);
  EXPECT_EQ(run.geo_path.size(), 10u);
  EXPECT_DOUBLE_EQ(run.geo_path.front().depth_m, 300.0);
}

TEST(Planner, ClearsARidgeHigherThanTheEndpoints) {
  // Endpoints at 300 m on both sides of a ridge whose crest is at 100 m: the straight line runs
  // through rock. The path must climb over (it cannot go round: the ridge spans the region).
  const auto terrain = ridge_terrain(100.0);
  const LocalPoint s{-4500, 0, -300}, g{4500, 500, -300};
  for (const bool operators : {true, false}) {
    PlanRequest request = small_request(terrain, s, g);
    request.path.operators.excluding = operators;
    request.path.operators.contracting = operators;
    request.max_evaluations = operators ? 4000 : 20000;
    const PlanResult r = plan_path(terrain, request);
    ASSERT_EQ(r.status, PlanStatus::kFeasible) << "operators " << operators << ": " << r.message;
    const RunPlan& run = r.runs[0];
    EXPECT_GE(run.check.min_clearance_m, 20.0);
    EXPECT_FALSE(run.check.hits_seabed);
    // It crosses x = 0 above the crest plus clearance.
    bool crossed_high = false;
    for (std::size_t i = 1; i < run.path.size(); ++i) {
      const LocalPoint a = run.path[i - 1], b = run.path[i];
      if ((a.x <= 0.0) != (b.x <= 0.0)) {
        const double t = -a.x / (b.x - a.x);
        crossed_high = a.z + t * (b.z - a.z) >= -80.0;
      }
    }
    EXPECT_TRUE(crossed_high);
    EXPECT_GT(run.length_planning, straight_distance(s, g));
  }
}

TEST(Planner, InvalidStartAndGoalAreStatusesNotExceptions) {
  const auto terrain = flat_terrain(1000.0);
  auto status_of = [&](GeoPoint start, GeoPoint goal, double max_depth = 0.0) {
    PlanRequest request = small_request(terrain, {-4000, 0, -300}, {4000, 0, -300});
    request.start = start;
    request.goal = goal;
    request.path.vehicle.max_depth_m = max_depth;
    const PlanResult r = plan_path(terrain, request);
    EXPECT_TRUE(r.runs.empty());
    EXPECT_TRUE(r.summaries.empty());
    EXPECT_FALSE(r.best.has_value());
    return std::make_pair(r.status, r.message);
  };
  const GeoPoint ok_start{0.01, 0.05, 300.0}, ok_goal{0.09, 0.05, 300.0};
  EXPECT_EQ(status_of({0.01, 0.05, 1001.0}, ok_goal).first, PlanStatus::kInvalidStart);
  EXPECT_EQ(status_of({0.01, 0.05, 1001.0}, ok_goal).second,
            "invalid start: depth 1001 m is below the seabed, which is 1000.0 m deep there");
  EXPECT_EQ(status_of({0.01, 0.05, 990.0}, ok_goal).second,
            "invalid start: depth 990 m is 10.0 m above the seabed (1000.0 m deep there), less "
            "than the required clearance 20 m");
  EXPECT_EQ(status_of({0.01, 0.05, -1.0}, ok_goal).second,
            "invalid start: depth -1 m is above the sea surface");
  EXPECT_EQ(status_of({-0.01, 0.05, 300.0}, ok_goal).second,
            "invalid start: (0.0100°W, 0.0500°N) is outside the region 0° to 0.1°E, 0° to 0.1°N");
  EXPECT_EQ(status_of(ok_start, {0.09, 0.05, 300.0}, 250.0).first, PlanStatus::kInvalidStart);
  EXPECT_EQ(status_of(ok_start, {0.09, 0.05, 995.0}).first, PlanStatus::kInvalidGoal);
  EXPECT_EQ(status_of(ok_start, {0.09, 0.15, 300.0}).first, PlanStatus::kInvalidGoal);
  EXPECT_EQ(status_of(ok_start, {0.09, 0.05, 500.0}, 400.0).second,
            "invalid goal: depth 500 m is deeper than the vehicle's max depth 400 m");
  PlanRequest shallow = small_request(terrain, {-4000, 0, -300}, {4000, 0, -300});
  shallow.path.vehicle.min_depth_m = 30.0;
  shallow.start.depth_m = 10.0;
  EXPECT_EQ(plan_path(terrain, shallow).message,
            "invalid start: depth 10 m is shallower than the vehicle's min depth 30 m");
}

TEST(Planner, WithVehicleLimitsEveryRunEndsInATrajectoryThatKeepsThem) {
  // Over the ridge, with a 15° pitch limit, 1 km turns and 30 m minimum depth: the route climbs
  // (the cost counts steep segments), the trajectory keeps every limit and the check says so.
  const auto terrain = ridge_terrain(100.0);
  PlanRequest request = small_request(terrain, {-4500, 0, -300}, {4500, 500, -300});
  request.path.vehicle.max_pitch_deg = 15.0;
  request.path.vehicle.min_turn_radius_m = 1000.0;
  request.path.vehicle.min_depth_m = 30.0;
  request.path.operators.contracting_sweeps = 5;
  request.runs = 2;
  const PlanResult r = plan_path(terrain, request);
  ASSERT_EQ(r.status, PlanStatus::kFeasible) << r.message;
  EXPECT_EQ(r.message.rfind("feasible trajectory found", 0), 0u) << r.message;
  for (const RunPlan& run : r.runs) {
    ASSERT_TRUE(run.trajectory.shaped);
    const TrajectoryCheck& c = run.trajectory_check;
    EXPECT_EQ(run.status == PlanStatus::kFeasible, c.feasible);
    EXPECT_TRUE(c.pitch.limited);
    EXPECT_EQ(c.pitch.holds, c.pitch.value <= 15.0);
    EXPECT_EQ(c.turn.holds, c.turn.value >= 1000.0);
    EXPECT_GE(c.shallowest.value, 0.0);
    // The run's lengths and dense check are the trajectory's.
    EXPECT_DOUBLE_EQ(run.length_km, run.trajectory.length_km());
    EXPECT_EQ(run.check.samples, c.path.samples);
    EXPECT_EQ(run.trajectory.samples.front().geo.depth_m, 300.0);
    // The route points it was built from are kept, and the shortcut keeps the ends.
    EXPECT_EQ(run.path.size(), 10u);
    EXPECT_EQ(run.trajectory.waypoint_index.front(), 0u);
    EXPECT_EQ(run.trajectory.waypoint_index.back(), 9u);
  }
}

TEST(Planner, AStartOnLandSaysSo) {
  const auto island = testing::make_terrain(
      [](double x, double y) { return 255.0 - 1000.0 * (x * x + y * y) / 4e7; });
  PlanRequest request = small_request(island, {-4000, 0, -300}, {4000, 0, -300});
  request.start = {0.05, 0.05, 10.0};
  const PlanResult r = plan_path(island, request);
  EXPECT_EQ(r.status, PlanStatus::kInvalidStart);
  EXPECT_EQ(r.message, "invalid start: (0.0500°E, 0.0500°N) is on land, 255 m above sea level");
}

TEST(Planner, AcrossTheAntimeridianEitherConventionPlansTheSame) {
  // 0.1° square across 180° on a flat synthetic seabed in the azimuthal frame.
  const LocalFrame frame(region_from_user(179.95, -179.95, 0.0, 0.1), 1.0,
                         Projection::kAzimuthalEquidistant);
  const terrain::Terrain t = terrain::load_terrain(
      terrain::SyntheticSource{.seed = 3, .base_depth_m = 800.0, .roughness_m = 0.0}, frame);
  PlanRequest request = small_request(t, {}, {});
  request.start = {179.96, 0.02, 300.0};
  request.goal = {-179.96, 0.08, 300.0};
  const PlanResult west = plan_path(t, request);
  ASSERT_EQ(west.status, PlanStatus::kFeasible) << west.message;
  request.goal.lon_deg = 180.04;
  const PlanResult east = plan_path(t, request);
  ASSERT_EQ(east.status, PlanStatus::kFeasible);
  EXPECT_EQ(west.runs[0].cost.total, east.runs[0].cost.total);
  EXPECT_NEAR(west.runs[0].geo_path.back().lon_deg, 180.04, 1e-12);
  // About the geodesic between the ends (11.1 km), not 359.9° the long way round.
  const GeoPoint ends[] = {request.start, request.goal};
  EXPECT_GE(west.runs[0].length_km, real_length_km(ends));
  EXPECT_LT(west.runs[0].length_km, 1.05 * real_length_km(ends));
  EXPECT_EQ(west.projection, Projection::kAzimuthalEquidistant);
  // A start outside the region names it in hemisphere letters.
  request.start = {-179.9, 0.02, 300.0};
  EXPECT_EQ(plan_path(t, request).message,
            "invalid start: (179.9000°W, 0.0200°N) is outside the region 179.95°E to 179.95°W, 0° "
            "to 0.1°N");
}

TEST(Planner, SameResultsForAnyThreadCount) {
  const auto terrain = ridge_terrain(150.0);
  PlanRequest request = small_request(terrain, {-4500, -2000, -400}, {4500, 2000, -250});
  request.algorithms = {"amfa", "pso"};
  request.runs = 3;
  request.max_evaluations = 1500;
  request.threads = 1;
  const PlanResult one = plan_path(terrain, request);
  request.threads = 3;
  const PlanResult three = plan_path(terrain, request);
  ASSERT_EQ(one.runs.size(), 6u);
  ASSERT_EQ(three.runs.size(), 6u);
  for (std::size_t i = 0; i < one.runs.size(); ++i) {
    EXPECT_EQ(one.runs[i].algorithm, three.runs[i].algorithm);
    EXPECT_EQ(one.runs[i].run, three.runs[i].run);
    EXPECT_EQ(one.runs[i].seed, three.runs[i].seed);
    EXPECT_EQ(one.runs[i].cost.total, three.runs[i].cost.total);
    ASSERT_EQ(one.runs[i].path.size(), three.runs[i].path.size());
    for (std::size_t k = 0; k < one.runs[i].path.size(); ++k) {
      EXPECT_EQ(one.runs[i].path[k].x, three.runs[i].path[k].x);
      EXPECT_EQ(one.runs[i].path[k].y, three.runs[i].path[k].y);
      EXPECT_EQ(one.runs[i].path[k].z, three.runs[i].path[k].z);
    }
    EXPECT_EQ(one.runs[i].trace.size(), three.runs[i].trace.size());
  }
  EXPECT_EQ(one.best, three.best);
  // Runs with the same index share their seed across algorithms; different runs differ.
  EXPECT_EQ(one.runs[0].seed, one.runs[3].seed);
  EXPECT_NE(one.runs[0].seed, one.runs[1].seed);
  EXPECT_NE(one.runs[0].cost.total, one.runs[1].cost.total);
}

TEST(Planner, SummaryStatisticsAndBestRun) {
  const auto terrain = ridge_terrain(150.0);
  PlanRequest request = small_request(terrain, {-4500, -2000, -400}, {4500, 2000, -250});
  request.runs = 4;
  request.max_evaluations = 1000;
  request.threads = 2;
  int progress_calls = 0;
  const PlanResult r =
      plan_path(terrain, request, [&](const RunPlan&, std::size_t done, std::size_t total) {
        ++progress_calls;
        EXPECT_LE(done, total);
        EXPECT_EQ(total, 4u);
      });
  EXPECT_EQ(progress_calls, 4);
  ASSERT_EQ(r.summaries.size(), 1u);
  const AlgorithmSummary& s = r.summaries[0];
  EXPECT_EQ(s.runs, 4);
  std::vector<double> costs;
  int feasible = 0;
  for (const auto& run : r.runs) {
    costs.push_back(run.cost.total);
    feasible += run.status == PlanStatus::kFeasible;
  }
  EXPECT_EQ(s.feasible_runs, feasible);
  EXPECT_DOUBLE_EQ(s.success_rate, feasible / 4.0);
  std::sort(costs.begin(), costs.end());
  EXPECT_DOUBLE_EQ(s.best_cost, costs[0]);
  EXPECT_DOUBLE_EQ(s.worst_cost, costs[3]);
  EXPECT_DOUBLE_EQ(s.median_cost, 0.5 * (costs[1] + costs[2]));
  ASSERT_TRUE(r.best.has_value());
  EXPECT_EQ(r.status, r.runs[*r.best].status);
}

TEST(Planner, SummarizeRunsPutsFeasibleRunsFirst) {
  auto run = [](int index, bool feasible, double cost, double km) {
    RunPlan r;
    r.run = index;
    r.status = feasible ? PlanStatus::kFeasible : PlanStatus::kInfeasible;
    r.cost.total = cost;
    r.length_km = km;
    r.check.min_clearance_m = 10.0 * index;
    r.seconds = 1.0;
    return r;
  };
  // The cheapest run is infeasible: the best run is the cheapest feasible one.
  const std::vector<RunPlan> runs = {run(0, true, 5.0, 50.0), run(1, false, 1.0, 10.0),
                                     run(2, true, 3.0, 30.0), run(3, true, 3.0, 31.0)};
  const AlgorithmSummary s = summarize_runs("pso", runs);
  EXPECT_EQ(s.algorithm, "pso");
  EXPECT_EQ(s.runs, 4);
  EXPECT_EQ(s.feasible_runs, 3);
  EXPECT_DOUBLE_EQ(s.success_rate, 0.75);
  EXPECT_EQ(s.best_run, 2);  // ties keep the earlier run
  EXPECT_DOUBLE_EQ(s.best_length_km, 30.0);
  EXPECT_DOUBLE_EQ(s.best_cost, 1.0);
  EXPECT_DOUBLE_EQ(s.worst_cost, 5.0);
  EXPECT_DOUBLE_EQ(s.median_cost, 3.0);
  EXPECT_DOUBLE_EQ(s.mean_cost, 3.0);
  EXPECT_DOUBLE_EQ(s.median_length_km, 30.5);
  EXPECT_DOUBLE_EQ(s.median_min_clearance_m, 15.0);
  EXPECT_DOUBLE_EQ(s.mean_seconds, 1.0);
  EXPECT_TRUE(better_run(runs[2], runs[1]));
  EXPECT_FALSE(better_run(runs[3], runs[2]));
  EXPECT_EQ(summarize_runs("amfa", {}).runs, 0);
}

TEST(Planner, MedianOfOddEvenAndEmpty) {
  EXPECT_DOUBLE_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_DOUBLE_EQ(median({}), 0.0);
}

TEST(Planner, StatusIdsRoundTrip) {
  for (const PlanStatus s : {PlanStatus::kFeasible, PlanStatus::kInfeasible,
                             PlanStatus::kInvalidStart, PlanStatus::kInvalidGoal}) {
    EXPECT_EQ(plan_status_from_string(to_string(s)), s);
  }
  EXPECT_THROW((void)plan_status_from_string("ok"), std::invalid_argument);
}

TEST(Planner, BadRequestsThrowNamingTheField) {
  const auto terrain = flat_terrain();
  PlanRequest request = small_request(terrain, {-4000, 0, -300}, {4000, 0, -300});
  request.runs = 0;
  try {
    (void)plan_path(terrain, request);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "runs must be >= 1, got 0");
  }
  request.runs = 1;
  request.algorithms = {"amfa", "amfa"};
  EXPECT_THROW((void)plan_path(terrain, request), std::invalid_argument);
  request.algorithms = {"nope"};
  EXPECT_THROW((void)plan_path(terrain, request), std::invalid_argument);
}

}  // namespace
}  // namespace auvplan::planning
