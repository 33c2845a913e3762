// SPDX-License-Identifier: MIT
#include "peers/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/rng.h"
#include "peers/peer_ids.h"
#include "peers_test_terrain.h"
#include "planning/path_problem.h"

namespace auvplan::peers {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(TurningAngleSum, StraightLineIsZero) {
  const std::vector<LocalPoint> p{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {5, 5, 5}};
  EXPECT_NEAR(turning_angle_sum(p), 0.0, 1e-12);
}

TEST(TurningAngleSum, ByHand) {
  // Directions east (1,0,0), north (0,1,0), up (0,0,1), then west-down (−1,0,−1)/√2: turns of
  // π/2, π/2 and, with cos = −1/√2, 3π/4.
  const std::vector<LocalPoint> p{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 0}};
  EXPECT_NEAR(turning_angle_sum(p), kPi / 2 + kPi / 2 + 3 * kPi / 4, 1e-12);
}

TEST(TurningAngleSum, ReversalIsPiAndRepeatedVerticesAreSkipped) {
  const std::vector<LocalPoint> back{{0, 0, 0}, {2, 0, 0}, {1, 0, 0}};
  EXPECT_NEAR(turning_angle_sum(back), kPi, 1e-12);
  const std::vector<LocalPoint> repeated{{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  EXPECT_NEAR(turning_angle_sum(repeated), kPi / 2, 1e-12);
  EXPECT_EQ(turning_angle_sum(std::vector<LocalPoint>{{0, 0, 0}, {1, 0, 0}}), 0.0);
  EXPECT_EQ(turning_angle_sum(std::vector<LocalPoint>{}), 0.0);
}

TEST(TurningAngleSum, HorizontalScaleFlattensClimbs) {
  // Up 1 over 1 horizontal, then level: 45° in the planning frame; with the horizontal stretched
  // 100×, atan(1/100).
  const std::vector<LocalPoint> p{{0, 0, 0}, {1, 0, 1}, {2, 0, 1}};
  EXPECT_NEAR(turning_angle_sum(p), kPi / 4, 1e-12);
  EXPECT_NEAR(turning_angle_sum(p, 100.0), std::atan(0.01), 1e-12);
}

TEST(PathMetrics, TakesTheRunsValues) {
  planning::RunPlan run;
  run.path = {{0, 0, -100}, {100, 0, -100}, {100, 100, -100}};
  run.length_planning = 200.0;
  run.length_km = 3.5;
  run.check.min_clearance_m = 12.5;
  run.check.mean_clearance_m = 40.0;
  run.evaluations = 777;
  run.seconds = 0.25;
  run.status = planning::PlanStatus::kFeasible;
  const PathMetrics m = path_metrics(run);
  EXPECT_EQ(m.length_planning_m, 200.0);
  EXPECT_EQ(m.length_km, 3.5);
  EXPECT_EQ(m.min_clearance_m, 12.5);
  EXPECT_EQ(m.mean_clearance_m, 40.0);
  EXPECT_NEAR(m.turning_rad, kPi / 2, 1e-12);
  EXPECT_EQ(m.evaluations, 777u);
  EXPECT_EQ(m.seconds, 0.25);
  EXPECT_TRUE(m.feasible);
}

TEST(PolylineCost, EqualsThePathProblemsCostOnOurEncoding) {
  const terrain::Terrain t = testing::ridge_terrain(200.0);
  planning::PathOptions o;
  o.route_points = 8;
  const planning::PathProblem problem(t, {-4000, 0, -500}, {4000, 500, -400}, o);
  Rng rng(5);
  const auto& b = problem.bounds();
  int with_collisions = 0;
  for (int k = 0; k < 50; ++k) {
    std::vector<double> x(b.dimension());
    for (std::size_t d = 0; d < x.size(); ++d) x[d] = rng.uniform(b.lower[d], b.upper[d]);
    const planning::CostTerms want = problem.cost_terms(x);
    const planning::CostTerms got = polyline_cost(problem, problem.decode(x));
    EXPECT_EQ(got.total, want.total);
    EXPECT_EQ(got.length, want.length);
    EXPECT_EQ(got.danger, want.danger);
    EXPECT_EQ(got.route_points_inside, want.route_points_inside);
    EXPECT_EQ(got.evaluating_points_inside, want.evaluating_points_inside);
    if (want.route_points_inside + want.evaluating_points_inside > 0) ++with_collisions;
  }
  EXPECT_GT(with_collisions, 10);  // the comparison covered the danger term, not only lengths
}

TEST(PolylineCost, CountsEveryInteriorVertexAndSample) {
  const terrain::Terrain t = testing::ridge_terrain(200.0);
  planning::PathOptions o;
  o.cost.samples_per_segment = 3;
  const planning::PathProblem problem(t, {-4000, 0, -500}, {4000, 0, -500}, o);
  // Straight at 500 m deep through the ridge (crest 200 m): the samples at t = 1/4, 2/4, 3/4 of
  // the one segment are at x = -2000, 0, 2000; only x = 0 is in the ridge (seabed −200 m there,
  // −965 m at ±2000 m).
  const std::vector<LocalPoint> straight{{-4000, 0, -500}, {4000, 0, -500}};
  planning::CostTerms c = polyline_cost(problem, straight);
  EXPECT_EQ(c.route_points_inside, 0);
  EXPECT_EQ(c.evaluating_points_inside, 1);
  EXPECT_DOUBLE_EQ(c.length, 8000.0);
  EXPECT_DOUBLE_EQ(c.total, 0.5 * 8000.0 + 0.5 * problem.collision_cost());
  // A vertex on the ridge's crest, inside the rock: counted as k1; the endpoints never are.
  const std::vector<LocalPoint> via{{-4000, 0, -500}, {0, 0, -500}, {4000, 0, -500}};
  c = polyline_cost(problem, via);
  EXPECT_EQ(c.route_points_inside, 1);
}

TEST(MetricsCsv, OneRowPerRun) {
  planning::PlanResult r;
  planning::RunPlan a;
  a.algorithm = "amfa";
  a.path = {{0, 0, 0}, {1, 0, 0}};
  a.length_planning = 1.0;
  a.length_km = 0.5;
  a.evaluations = 10;
  a.seconds = 0.125;
  a.status = planning::PlanStatus::kFeasible;
  planning::RunPlan b = a;
  b.algorithm = "ompl-rrtstar";
  b.run = 0;
  b.status = planning::PlanStatus::kInfeasible;
  r.runs = {a, b};
  EXPECT_EQ(metrics_csv(r),
            "algorithm,run,status,length_planning_m,length_km,min_clearance_m,mean_clearance_m,"
            "turning_rad,evaluations,seconds\n"
            "amfa,0,feasible,1,0.5,0,0,0,10,0.125000\n"
            "ompl-rrtstar,0,infeasible,1,0.5,0,0,0,10,0.125000\n");
  const std::string md = metrics_markdown(r);
  EXPECT_NE(md.find("| AMFA | 1 | 1 | 0.500 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| OMPL RRT* | 1 | 0 | – |"), std::string::npos) << md;
}

TEST(PeerIds, NamesAndMembership) {
  EXPECT_EQ(ompl_planner_ids().size(), 4u);
  EXPECT_TRUE(is_peer_planner("ompl-bitstar"));
  EXPECT_FALSE(is_peer_planner("amfa"));
  EXPECT_FALSE(is_peer_planner("pagmo-pso"));
  EXPECT_TRUE(is_pagmo_algorithm("pagmo-cmaes"));
  EXPECT_FALSE(is_pagmo_algorithm("pso"));
  EXPECT_EQ(algorithm_display_name("ompl-informedrrtstar"), "OMPL Informed RRT*");
  EXPECT_EQ(algorithm_display_name("pagmo-pso"), "pagmo2 PSO (different implementation)");
  EXPECT_EQ(algorithm_display_name("amfa"), "AMFA");
}

}  // namespace
}  // namespace auvplan::peers
