// SPDX-License-Identifier: MIT
#include "peers/ompl_planners.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "peers/metrics.h"
#include "peers/peer_ids.h"
#include "peers_test_terrain.h"
#include "planning/path_check.h"
#include "planning/path_geo.h"

namespace auvplan::peers {
namespace {

using planning::PlanStatus;

// West and east of the ridge at 500 m; the crest is at 200 m, so every path climbs to 180 m.
constexpr LocalPoint kStart{-4000, -1000, -500};
constexpr LocalPoint kGoal{4000, 1500, -500};

planning::PathOptions ridge_options() {
  planning::PathOptions o;
  o.vehicle.min_clearance_m = 20.0;
  return o;
}

// Generous for these planners here (they solve it in a few thousand checks), and it stops the
// run on a fixed amount of work rather than on the clock.
OmplOptions budgeted() {
  OmplOptions o;
  o.time_limit_s = 30.0;
  o.max_states_checked = 15000;
  return o;
}

class EveryOmplPlanner : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryOmplPlanner, CrossesTheRidgeAndPassesOurFinalCheck) {
  const terrain::Terrain t = testing::ridge_terrain(200.0);
  const planning::PathProblem problem(t, kStart, kGoal, ridge_options());
  const OmplRun r = run_ompl_planner(problem, GetParam(), 3, 30.0, budgeted(), 42);
  const planning::RunPlan& p = r.plan;
  EXPECT_EQ(p.algorithm, GetParam());
  EXPECT_EQ(p.run, 3);
  ASSERT_GE(p.path.size(), 2u);
  EXPECT_EQ(p.path.front().x, kStart.x);
  EXPECT_EQ(p.path.front().z, kStart.z);
  EXPECT_EQ(p.path.back().x, kGoal.x);
  EXPECT_EQ(p.path.back().y, kGoal.y);
  EXPECT_TRUE(r.info.exact_solution) << r.info.ompl_status;
  // The status is our final check's verdict, re-checked here independently.
  const planning::PathCheck check = planning::check_path(t, p.path, ridge_options().vehicle);
  EXPECT_EQ(p.status == PlanStatus::kFeasible, check.collision_free);
  EXPECT_EQ(p.status, PlanStatus::kFeasible) << "min clearance " << p.check.min_clearance_m << ", "
                                             << p.check.violating_samples << " violating samples";
  EXPECT_GE(p.check.min_clearance_m, 20.0 - 1e-9);
  // It went over the ridge: somewhere near x = 0 the path is above the crest plus clearance.
  EXPECT_GT(p.check.max_depth_m, 400.0);
  EXPECT_LT(p.check.min_depth_m, 180.0 + 1e-6);
  // Evaluations are the states checked (planner + motion checks), within the budget's reach.
  EXPECT_EQ(p.evaluations, r.info.states_checked);
  EXPECT_GT(p.evaluations, 0u);
  EXPECT_LT(p.evaluations, 15000u + 5000u);  // a check in progress may finish its edge
  EXPECT_NEAR(p.length_planning, planning::planning_length(p.path), 1e-9);
  // The real length is the geodesic one of the geographic path; with compression 1 the frame's
  // own length is within the frame's scale error of it.
  EXPECT_DOUBLE_EQ(p.length_km, planning::real_length_km(p.geo_path));
  EXPECT_NEAR(p.length_km / (p.length_planning / 1000.0), 1.0, t.frame().scale_error().worst);
  EXPECT_GT(p.length_planning, 8000.0);
  EXPECT_EQ(p.cost.total, polyline_cost(problem, p.path).total);
  EXPECT_EQ(p.cost.route_points_inside + p.cost.evaluating_points_inside, 0);
  ASSERT_FALSE(p.trace.empty());
  for (std::size_t i = 1; i < p.trace.size(); ++i) {
    EXPECT_LT(p.trace[i].best, p.trace[i - 1].best);
    EXPECT_GE(p.trace[i].evaluations, p.trace[i - 1].evaluations);
  }
  EXPECT_EQ(p.trace.back().best, p.cost.total);
  ASSERT_EQ(p.geo_path.size(), p.path.size());
  EXPECT_GT(r.info.margin_m, 0.0);
  EXPECT_GT(r.info.motion_step_m, 0.0);
  EXPECT_GE(p.seconds, 0.0);
}

TEST_P(EveryOmplPlanner, SimplifiedPathIsNoLongerAndStillChecked) {
  const terrain::Terrain t = testing::ridge_terrain(200.0);
  const planning::PathProblem problem(t, kStart, kGoal, ridge_options());
  OmplOptions o = budgeted();
  o.simplify = true;
  const OmplRun r = run_ompl_planner(problem, GetParam(), 0, 30.0, o, 42);
  EXPECT_EQ(r.plan.status == PlanStatus::kFeasible, r.plan.check.collision_free);
  EXPECT_EQ(r.plan.status, PlanStatus::kFeasible);
  // The straight line is the lower bound of any path between the endpoints.
  EXPECT_GT(r.plan.length_planning,
            planning::planning_length(std::vector<LocalPoint>{kStart, kGoal}));
}

INSTANTIATE_TEST_SUITE_P(Planners, EveryOmplPlanner, ::testing::ValuesIn(ompl_planner_ids()),
                         [](const auto& param_info) {
                           std::string name = param_info.param;
                           for (char& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

TEST(OmplPlanner, AWallToTheSurfaceIsHonestlyInfeasible) {
  // Crest 10 m deep with 20 m clearance: no valid state over the ridge, so no path exists.
  const terrain::Terrain t = testing::ridge_terrain(10.0);
  const planning::PathProblem problem(t, kStart, kGoal, ridge_options());
  OmplOptions o;
  o.time_limit_s = 30.0;
  o.max_states_checked = 5000;
  for (const auto& id : ompl_planner_ids()) {
    const OmplRun r = run_ompl_planner(problem, id, 0, 30.0, o, 42);
    EXPECT_FALSE(r.info.exact_solution) << id;
    EXPECT_EQ(r.plan.status, PlanStatus::kInfeasible) << id;
    EXPECT_FALSE(r.plan.check.collision_free) << id;
    EXPECT_GT(r.plan.check.violating_samples, 0u) << id;
    EXPECT_GT(r.plan.cost.danger, 0.0) << id;
    EXPECT_EQ(r.plan.path.front().x, kStart.x) << id;
    EXPECT_EQ(r.plan.path.back().x, kGoal.x) << id;
  }
}

TEST(OmplPlanner, MarginIsCappedByTheEndpointsSpareClearance) {
  const terrain::Terrain t = testing::ridge_terrain(200.0);
  const double seabed = t.elevation(kStart.x, kStart.y);
  const LocalPoint low_start{kStart.x, kStart.y, seabed + 20.3};  // 0.3 m to spare
  const planning::PathProblem problem(t, low_start, kGoal, ridge_options());
  OmplOptions o = budgeted();
  o.safety_margin_m = 5.0;
  const OmplRun r = run_ompl_planner(problem, "ompl-rrtconnect", 0, 30.0, o, 42);
  EXPECT_NEAR(r.info.margin_m, 0.3, 1e-6);
  EXPECT_TRUE(r.info.exact_solution) << r.info.ompl_status;
}

TEST(OmplPlanner, SeedIsSetOncePerProcess) {
  const std::uint32_t first = seed_ompl(42);
  EXPECT_EQ(seed_ompl(7), first);
  EXPECT_NE(first, 0u);
}

TEST(OmplPlanner, BadInputThrowsNamingTheField) {
  const terrain::Terrain t = testing::ridge_terrain(200.0);
  const planning::PathProblem problem(t, kStart, kGoal, ridge_options());
  auto message = [&](const std::string& id, double budget, const OmplOptions& o) {
    try {
      (void)run_ompl_planner(problem, id, 0, budget, o, 1);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_EQ(message("ompl-prm", 1.0, {}),
            "unknown OMPL planner 'ompl-prm' (expected one of: ompl-rrtconnect, ompl-rrtstar, "
            "ompl-informedrrtstar, ompl-bitstar)");
  EXPECT_EQ(message("ompl-rrtstar", 0.0, {}), "OMPL time budget must be > 0 seconds, got 0");
  OmplOptions o;
  o.time_limit_s = -1.0;
  EXPECT_EQ(message("ompl-rrtstar", 1.0, o), "ompl.time_limit_s must be > 0, got -1");
  o = {};
  o.simplify_share = 1.0;
  EXPECT_EQ(message("ompl-rrtstar", 1.0, o), "ompl.simplify_share must be in (0, 1), got 1");
  o = {};
  o.motion_step_m = -2.0;
  EXPECT_EQ(message("ompl-rrtstar", 1.0, o), "ompl.motion_step_m must be >= 0, got -2");
  o = {};
  o.safety_margin_m = -0.5;
  EXPECT_EQ(message("ompl-rrtstar", 1.0, o), "ompl.safety_margin_m must be >= 0, got -0.5");
  o = {};
  o.range_m = -3.0;
  EXPECT_EQ(message("ompl-rrtstar", 1.0, o), "ompl.range_m must be >= 0, got -3");
}

}  // namespace
}  // namespace auvplan::peers
