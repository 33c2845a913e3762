// SPDX-License-Identifier: MIT
#include "scenario/scenario_request.h"

#include <gtest/gtest.h>

#include "scenario/scenario_loader.h"

namespace auvplan::scenario {
namespace {

TEST(ScenarioRequest, CarriesEveryPlannerSetting) {
  const Scenario s = load_scenario("tests/data/scenarios/valid/every-key.yaml");
  const planning::PlanRequest q = plan_request(s, 3);
  EXPECT_EQ(q.start.depth_m, s.start.depth_m);
  EXPECT_EQ(q.goal.lat_deg, s.goal.lat_deg);
  EXPECT_EQ(q.path.route_points, s.path.route_points);
  EXPECT_EQ(q.path.cost.samples_per_segment, 4);
  EXPECT_FALSE(q.path.operators.excluding);
  EXPECT_EQ(q.algorithms, s.planner.algorithms);  // OMPL ids included
  EXPECT_EQ(q.algorithm_options.population, 25);
  EXPECT_EQ(q.algorithm_options.ga.mutation, optim::GaMutation::kPerBit);
  EXPECT_EQ(q.max_evaluations, 50000u);
  EXPECT_EQ(q.runs, 30);
  EXPECT_EQ(q.seed, 2015u);
  EXPECT_FALSE(q.use_improve);
  EXPECT_EQ(q.threads, 3u);
  EXPECT_EQ(q.check_step, 0.0);
}

}  // namespace
}  // namespace auvplan::scenario
