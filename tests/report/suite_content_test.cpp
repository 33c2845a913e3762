// SPDX-License-Identifier: MIT
// The suite section's tables from a made-up sweep in which GA is clearly shorter than AMFA on one
// scenario and the two tie on the other.
#include "report/suite_content.h"

#include <gtest/gtest.h>

#include <limits>

namespace auvplan::report {
namespace {

SuiteReport made_up_suite() {
  SuiteReport s;
  results::SweepManifest& m = s.manifest;
  m.algorithms = {"amfa", "ga"};
  m.runs = 10;
  m.scenarios = {{.name = "strait",
                  .description = "A strait closed by an island.",
                  .straight_km = 100.0,
                  .best_known_km = 110.0,
                  .best_known_by = "bitstar 60 s"},
                 {.name = "maze", .straight_km = 10.0}};
  std::vector<results::SweepJobResult> jobs;
  for (int r = 0; r < 10; ++r) {
    // strait: AMFA 130–139 km, GA 111–120 km; maze: both 11 km, GA's run 9 fails.
    jobs.push_back({.scenario = "strait",
                    .algorithm = "amfa",
                    .run = r,
                    .status = planning::PlanStatus::kFeasible,
                    .length_km = 130.0 + r});
    jobs.push_back({.scenario = "strait",
                    .algorithm = "ga",
                    .run = r,
                    .status = planning::PlanStatus::kFeasible,
                    .length_km = 111.0 + r});
    jobs.push_back({.scenario = "maze",
                    .algorithm = "amfa",
                    .run = r,
                    .status = planning::PlanStatus::kFeasible,
                    .length_km = 11.0});
    jobs.push_back(
        {.scenario = "maze",
         .algorithm = "ga",
         .run = r,
         .status = r == 9 ? planning::PlanStatus::kInfeasible : planning::PlanStatus::kFeasible,
         .length_km = 11.0});
  }
  s.analysis = results::analyze_sweep(m, jobs, "amfa");
  return s;
}

TEST(SuiteContent, StatsTableGivesAVerdictOnlyWhenSignificant) {
  const SuiteReport s = made_up_suite();
  const PageTable t = suite_stats_table(s);
  ASSERT_EQ(t.body.size(), 4u);
  EXPECT_EQ(t.body[0][0].text, "strait");
  EXPECT_EQ(t.body[0][0].rowspan, 2);
  EXPECT_EQ(t.body[0].back().text, "baseline");
  EXPECT_EQ(t.body[1].back().text, "better");  // every GA run beats every AMFA run
  EXPECT_EQ(t.body[1].back().css, "ok");
  EXPECT_EQ(t.body[1][t.body[1].size() - 2].text, "1.00");  // A12
  EXPECT_EQ(t.body[3].back().text, "—");  // ties with one failure: not significant
  EXPECT_EQ(t.body[3][1].text, "90 %");
}

TEST(SuiteContent, ScenariosAndRanks) {
  const SuiteReport s = made_up_suite();
  const PageTable sc = suite_scenarios_table(s);
  ASSERT_EQ(sc.body.size(), 2u);
  EXPECT_EQ(sc.body[0][2].text, "110.000");
  EXPECT_EQ(sc.body[0][3].text, "10.0");  // 110 km is 10 % over the straight 100 km
  EXPECT_EQ(sc.body[1][2].text, "—");     // no best known: the sweep's best is the reference
  EXPECT_EQ(sc.body[1][4].text, "(none: the sweep's best)");
  const PageTable r = suite_ranks_table(s);
  ASSERT_EQ(r.body.size(), 2u);
  // strait: GA 1, AMFA 2; maze: a tie at 0 % (1.5 each): GA 1.25, AMFA 1.75.
  EXPECT_EQ(r.body[0][0].text, "GA");
  EXPECT_EQ(r.body[0][1].text, "1.25");
  EXPECT_EQ(r.body[0][2].text, "1.50");  // one win and half of the tie
  EXPECT_EQ(r.body[1][2].text, "0.50");
  EXPECT_NE(r.note.find("Friedman χ²"), std::string::npos);
  EXPECT_EQ(suite_descriptions(s)[0].second, "A strait closed by an island.");
  EXPECT_EQ(suite_descriptions(s)[1].second, "—");
  EXPECT_EQ(format_excess(std::numeric_limits<double>::infinity()), "∞");
  EXPECT_EQ(format_excess(3.14159), "3.14");
}

}  // namespace
}  // namespace auvplan::report
