// SPDX-License-Identifier: MIT
#include "peers/peer_planner.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "peers_test_terrain.h"

namespace auvplan::peers {
namespace {

using planning::PlanStatus;

planning::PlanRequest mixed_request(const terrain::Terrain& t) {
  planning::PlanRequest q;
  q.start = t.frame().geo_from_local({-4000, -1000, 0});
  q.start.depth_m = 500;
  q.goal = t.frame().geo_from_local({4000, 1500, 0});
  q.goal.depth_m = 500;
  q.path.route_points = 6;
  q.algorithms = {"ompl-rrtconnect", "amfa", "ompl-bitstar"};
  q.algorithm_options.population = 10;
  q.max_evaluations = 600;
  q.runs = 2;
  q.seed = 9;
  q.threads = 1;
  return q;
}

PeerPlanOptions peer_options() {
  PeerPlanOptions o;
  o.ompl.time_limit_s = 30.0;
  o.ompl.max_states_checked = 8000;
  return o;
}

TEST(PlanWithPeers, MergesRunsAndSummariesInRequestOrder) {
  const terrain::Terrain t = testing::ridge_terrain(200.0);
  const planning::PlanRequest q = mixed_request(t);
  std::size_t calls = 0, last_total = 0;
  const PeerPlanResult out = plan_with_peers(
      t, q, peer_options(), [&](const planning::RunPlan&, std::size_t done, std::size_t total) {
        ++calls;
        EXPECT_EQ(done, calls);
        last_total = total;
      });
  const planning::PlanResult& r = out.result;
  EXPECT_EQ(calls, 6u);
  EXPECT_EQ(last_total, 6u);
  ASSERT_EQ(r.runs.size(), 6u);
  const char* order[] = {"ompl-rrtconnect", "ompl-rrtconnect", "amfa", "amfa",
                         "ompl-bitstar",    "ompl-bitstar"};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(r.runs[i].algorithm, order[i]);
    EXPECT_EQ(r.runs[i].run, static_cast<int>(i % 2));
    EXPECT_EQ(r.runs[i].status == PlanStatus::kFeasible, r.runs[i].check.collision_free);
  }
  ASSERT_EQ(r.summaries.size(), 3u);
  EXPECT_EQ(r.summaries[0].algorithm, "ompl-rrtconnect");
  EXPECT_EQ(r.summaries[1].algorithm, "amfa");
  EXPECT_EQ(r.summaries[2].algorithm, "ompl-bitstar");
  EXPECT_EQ(r.summaries[0].feasible_runs, 2);
  EXPECT_EQ(r.summaries[2].feasible_runs, 2);
  // The OMPL reports point at the OMPL runs.
  ASSERT_EQ(out.ompl_runs.size(), 4u);
  EXPECT_EQ(out.ompl_runs[0].run_index, 0u);
  EXPECT_EQ(out.ompl_runs[3].run_index, 5u);
  EXPECT_EQ(out.ompl_runs[0].info.time_budget_s, 30.0);
  // The endpoints are the request's, exactly.
  EXPECT_EQ(r.runs[0].geo_path.front().lon_deg, q.start.lon_deg);
  EXPECT_EQ(r.runs[5].geo_path.back().depth_m, q.goal.depth_m);
  // The best run is feasible (the OMPL planners found paths) and the status follows it.
  ASSERT_TRUE(r.best.has_value());
  EXPECT_EQ(r.runs[*r.best].status, PlanStatus::kFeasible);
  EXPECT_EQ(r.status, PlanStatus::kFeasible);
  EXPECT_GT(r.collision_cost, 0.0);
}

TEST(PlanWithPeers, MatchedBudgetIsTheOptimizersWallTime) {
  const terrain::Terrain t = testing::ridge_terrain(200.0);
  planning::PlanRequest q = mixed_request(t);
  q.algorithms = {"amfa", "ompl-rrtstar"};
  PeerPlanOptions o = peer_options();
  o.match_time_of = "amfa";
  const PeerPlanResult out = plan_with_peers(t, q, o);
  const auto& runs = out.result.runs;
  ASSERT_EQ(runs.size(), 4u);
  ASSERT_EQ(out.ompl_runs.size(), 2u);
  EXPECT_EQ(out.ompl_runs[0].info.time_budget_s, runs[0].seconds);
  EXPECT_EQ(out.ompl_runs[1].info.time_budget_s, runs[1].seconds);
}

TEST(PlanWithPeers, OnlyPeersAndInvalidEndpoints) {
  const terrain::Terrain t = testing::ridge_terrain(200.0);
  planning::PlanRequest q = mixed_request(t);
  q.algorithms = {"ompl-rrtconnect"};
  q.runs = 1;
  PeerPlanResult out = plan_with_peers(t, q, peer_options());
  EXPECT_EQ(out.result.runs.size(), 1u);
  EXPECT_EQ(out.result.status, PlanStatus::kFeasible);
  EXPECT_TRUE(out.result.start.valid);

  q.start.depth_m = 5000;  // below the seabed
  out = plan_with_peers(t, q, peer_options());
  EXPECT_EQ(out.result.status, PlanStatus::kInvalidStart);
  EXPECT_TRUE(out.result.runs.empty());
  q.algorithms = {"amfa", "ompl-rrtconnect"};
  out = plan_with_peers(t, q, peer_options());
  EXPECT_EQ(out.result.status, PlanStatus::kInvalidStart);
  EXPECT_TRUE(out.result.runs.empty());
  EXPECT_TRUE(out.ompl_runs.empty());
}

TEST(ValidatePeerRequest, NamesTheProblem) {
  const terrain::Terrain t = testing::ridge_terrain(200.0);
  auto message = [&](planning::PlanRequest q, PeerPlanOptions o) {
    try {
      validate_peer_request(q, o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  planning::PlanRequest q = mixed_request(t);
  EXPECT_EQ(message(q, peer_options()), "no exception");
  q.algorithms = {"ompl-rrtstar", "amfa", "ompl-rrtstar"};
  EXPECT_EQ(message(q, peer_options()), "algorithms lists 'ompl-rrtstar' twice");
  q.algorithms = {"ompl-rrtstar"};
  PeerPlanOptions o = peer_options();
  o.match_time_of = "amfa";
  EXPECT_EQ(message(q, o), "match_time_of must name an optimizer of the request, got 'amfa'");
  o.match_time_of = "ompl-rrtstar";
  EXPECT_EQ(message(q, o),
            "match_time_of must name an optimizer of the request, got 'ompl-rrtstar'");
  q.algorithms = {"ompl-rrtstar", "amfa"};
  q.runs = 0;
  EXPECT_EQ(message(q, peer_options()), "runs must be >= 1, got 0");
  q = mixed_request(t);
  q.algorithms = {};
  EXPECT_EQ(message(q, peer_options()), "algorithms must name at least one optimizer or planner");
  o = peer_options();
  o.ompl.time_limit_s = 0.0;
  EXPECT_EQ(message(mixed_request(t), o), "ompl.time_limit_s must be > 0, got 0");
  q.algorithms = {"ompl-foo"};
  EXPECT_NE(message(q, peer_options()).find("unknown optimizer 'ompl-foo'"), std::string::npos);
}

}  // namespace
}  // namespace auvplan::peers
