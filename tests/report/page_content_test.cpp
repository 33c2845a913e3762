// SPDX-License-Identifier: MIT
// Table cells that must not mislead (issue 15): clearances on the right side of the limit, one
// run's cost beside that run's length, GA's "0 = 1/n", microsecond times.
#include "report/page_content.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace auvplan::report {
namespace {

TEST(FormatClearance, NeverRoundsAFailingClearanceUpToTheLimit) {
  // As few decimals as keep the printed value below the limit.
  EXPECT_EQ(format_clearance(19.993, 20.0), "19.99");
  EXPECT_EQ(format_clearance(19.96, 20.0), "19.96");
  EXPECT_EQ(format_clearance(19.9996, 20.0), "19.9996");
  EXPECT_EQ(format_clearance(19.9999996, 20.0), "19.999999");  // fallback: 6 decimals, cut
  // Just above a limit with two decimals: not shown below it.
  EXPECT_EQ(format_clearance(19.94, 19.93), "19.94");
  // Values clear of the limit keep one decimal, on either side of it.
  EXPECT_EQ(format_clearance(63.84, 20.0), "63.8");
  EXPECT_EQ(format_clearance(20.04, 20.0), "20.0");
  EXPECT_EQ(format_clearance(-3.27, 20.0), "-3.3");
}

TEST(FormatSeconds, SubMillisecondTimesAreMicroseconds) {
  EXPECT_EQ(format_seconds(0.000042), "42 µs");
  EXPECT_EQ(format_seconds(0.0), "0 µs");
  EXPECT_EQ(format_seconds(0.0034), "3.4 ms");
  EXPECT_EQ(format_seconds(2.3456), "2.346 s");
}

TEST(ParameterText, ZeroMutationRateIsOneOverN) {
  EXPECT_EQ(parameter_text("mutation_rate", "0"), "1/n (n = the dimension)");
  EXPECT_EQ(parameter_text("mutation_rate", "0.0"), "1/n (n = the dimension)");
  EXPECT_EQ(parameter_text("mutation_rate", "0.02"), "0.02");
  EXPECT_EQ(parameter_text("crossover_rate", "0"), "0");
}

planning::RunPlan run(int index, double cost, double km, bool feasible, double clearance_m) {
  planning::RunPlan r;
  r.algorithm = "amfa";
  r.run = index;
  r.cost.total = cost;
  r.length_km = km;
  r.status = feasible ? planning::PlanStatus::kFeasible : planning::PlanStatus::kInfeasible;
  r.check.min_clearance_m = clearance_m;
  return r;
}

ScenarioReport scenario_with_an_infeasible_cheapest_run() {
  ScenarioReport s;
  s.id = std::string("sc-x");
  s.title = std::string("Experiment x");
  s.record.request.path.vehicle.min_clearance_m = 20.0;
  // Run 0 is cheapest but collides; run 1 is the best (feasible first).
  s.record.result.runs = {run(0, 100.0, 4.0, false, 19.993), run(1, 150.0, 6.0, true, 25.0)};
  s.record.result.summaries = {planning::summarize_runs("amfa", s.record.result.runs)};
  s.record.result.best = 1;
  s.record.result.status = planning::PlanStatus::kFeasible;
  return s;
}

// The cell of `table`'s body row `row` under the heading `heading`.
std::string cell(const PageTable& table, std::size_t row, const std::string& heading) {
  for (std::size_t c = 0; c < table.head.front().size(); ++c) {
    if (table.head.front()[c].text == heading) return table.body.at(row).at(c).text;
  }
  ADD_FAILURE() << "no column " << heading;
  return {};
}

TEST(AlgorithmStatisticsTable, BestCostAndLengthAreOfTheSameRun) {
  const ScenarioReport s = scenario_with_an_infeasible_cheapest_run();
  ASSERT_EQ(s.record.result.summaries[0].best_cost, 100.0);  // the summary's minimum over runs
  const PageTable t = algorithm_statistics_table(s);
  EXPECT_EQ(cell(t, 0, "Best run"), "1 (feasible)");
  EXPECT_EQ(cell(t, 0, "Best run cost"), "150");
  EXPECT_EQ(cell(t, 0, "Best run length (km)"), "6.000");
}

TEST(RunsTable, AFailingClearanceShowsItsDecimals) {
  const PageTable t = runs_table(scenario_with_an_infeasible_cheapest_run());
  EXPECT_EQ(cell(t, 0, "Status"), "infeasible");
  EXPECT_EQ(cell(t, 0, "Min clearance (m)"), "19.99");
  EXPECT_EQ(cell(t, 1, "Min clearance (m)"), "25.0");
}

}  // namespace
}  // namespace auvplan::report
