// SPDX-License-Identifier: MIT
// The "what reproduces and what does not" list is computed from the model it is given: a
// hand-made model with known counts must give those counts, and missing data drop their line.
#include "report/reproduction.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "report/page_html.h"
#include "report/page_markdown.h"

namespace auvplan::report {
namespace {

results::BenchTableRow row(std::string range, std::string function, std::string algorithm,
                           double mean, int zeros, std::string paper_mean,
                           std::string paper_zeros) {
  results::BenchTableRow r;
  r.range = std::move(range);
  r.function = std::move(function);
  r.algorithm = std::move(algorithm);
  r.runs = 5;
  r.mean = mean;
  r.exact_zeros = zeros;
  r.paper_mean = std::move(paper_mean);
  r.paper_zero_runs = std::move(paper_zeros);
  return r;
}

// Three (function, range) cells: AMFA's mean is worse than PSO's on two of ours and on one of the
// paper's ("1.5E-322" is a subnormal the paper prints); the paper's zeros are 22, 4 and 30.
BenchReport bench() {
  BenchReport b;
  b.rows = {row("small", "sphere", "amfa", 0.5, 0, "5.58E-13", "22"),
            row("small", "sphere", "pso", 1e-30, 0, "1.75E-36", "0"),
            row("small", "zakharov", "amfa", 2.0, 1, "1.6E-06", "4"),
            row("small", "zakharov", "pso", 3.0, 0, "6.7E-05", "0"),
            row("wide", "zakharov", "amfa", 7.0, 2, "1.5E-322", "30"),
            row("wide", "zakharov", "pso", 1.0, 0, "2.0E-03", "0")};
  return b;
}

planning::RunPlan run(std::string algorithm, double km, bool feasible) {
  planning::RunPlan r;
  r.algorithm = std::move(algorithm);
  r.length_km = km;
  r.status = feasible ? planning::PlanStatus::kFeasible : planning::PlanStatus::kInfeasible;
  return r;
}

ScenarioReport scenario(std::string title, std::vector<planning::RunPlan> runs) {
  ScenarioReport s;
  s.id = title;
  s.title = std::move(title);
  s.record.result.runs = std::move(runs);
  return s;
}

TEST(Reproduction, CountsComeFromTheModel) {
  ReportModel m;
  m.paper = true;
  m.bench = bench();
  // AMFA's shortest feasible 110 km (the infeasible 90 km run does not count); the best OMPL
  // planner is the one with the shortest feasible path (BIT* 100 km), not the first.
  m.scenarios.push_back(scenario(
      "Experiment 1",
      {run("amfa", 110.0, true), run("amfa", 90.0, false), run("ompl-rrtstar", 105.0, true),
       run("ompl-bitstar", 100.0, true), run("ompl-bitstar", 80.0, false)}));
  m.scenarios.push_back(
      scenario("Experiment 2", {run("amfa", 50.0, false), run("ompl-rrtconnect", 60.0, true)}));
  m.scenarios.push_back(scenario("No peers", {run("amfa", 50.0, true)}));
  const auto points = reproduction_points(m);
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[0].topic, "Exact zeros");
  EXPECT_EQ(points[0].text,
            "AMFA ended exactly at 0 in 3 of its 15 runs over 3 (function, range) cells; the paper "
            "reports 4–30 per cell (56 in all).");
  EXPECT_EQ(points[1].topic, "AMFA against PSO");
  EXPECT_EQ(points[1].text,
            "AMFA's mean final value is worse than PSO's on 2 of 3 (function, range) cells; in the "
            "paper on 1 of 3.");
  EXPECT_EQ(points[2].text,
            "Experiment 1: AMFA's shortest feasible path is 110.000 km, OMPL BIT*'s 100.000 km "
            "(AMFA 10.0 % longer).");
  EXPECT_EQ(points[3].text,
            "Experiment 2: AMFA found no feasible path in 1 run; OMPL RRT-Connect's shortest is "
            "60.000 km.");
}

TEST(Reproduction, LinesWithoutDataAreLeftOut) {
  ReportModel m;
  EXPECT_TRUE(reproduction_points(m).empty());
  // Without the paper's values (a benchmark of other settings) the paper's half is left out.
  BenchReport b = bench();
  for (auto& r : b.rows) r.paper_mean = r.paper_zero_runs = "";
  m.bench = b;
  auto points = reproduction_points(m);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].text,
            "AMFA ended exactly at 0 in 3 of its 15 runs over 3 (function, range) cells.");
  EXPECT_EQ(points[1].text,
            "AMFA's mean final value is worse than PSO's on 2 of 3 (function, range) cells.");
  // Without PSO the comparison goes; without AMFA both go.
  std::erase_if(m.bench->rows,
                [](const results::BenchTableRow& r) { return r.algorithm == "pso"; });
  ASSERT_EQ(reproduction_points(m).size(), 1u);
  std::erase_if(m.bench->rows,
                [](const results::BenchTableRow& r) { return r.algorithm == "amfa"; });
  EXPECT_TRUE(reproduction_points(m).empty());
  // A scenario whose OMPL planners never found a feasible path has no comparison.
  m.scenarios.push_back(scenario("x", {run("amfa", 5.0, true), run("ompl-rrtstar", 4.0, false)}));
  EXPECT_TRUE(reproduction_points(m).empty());
}

TEST(Reproduction, ThePagesShowTheListFirstAndLinkTheResultsDoc) {
  ReportModel m;
  m.paper = true;
  m.title = "t";
  m.bench = bench();
  m.results_doc_href = "../../docs/results.md";
  const std::string html = render_html_page(m);
  const auto list = html.find("<h2>What reproduces and what does not</h2>");
  ASSERT_NE(list, std::string::npos);
  EXPECT_LT(list, html.find("<h2>Summary</h2>"));
  EXPECT_NE(html.find("<li><strong>Exact zeros</strong>: AMFA ended exactly at 0 in 3 of its 15"),
            std::string::npos);
  EXPECT_NE(html.find("<a href=\"../../docs/results.md\">docs/results.md</a> discusses"),
            std::string::npos);
  const std::string md = render_markdown_summary(m);
  EXPECT_NE(md.find("## What reproduces and what does not\n\n- **Exact zeros**: AMFA ended"),
            std::string::npos);
  EXPECT_NE(md.find("[docs/results.md](../../docs/results.md) discusses"), std::string::npos);
  // Not found beside the scenarios: named, not linked.
  m.results_doc_href.clear();
  EXPECT_EQ(render_html_page(m).find("href=\"docs/results.md\""), std::string::npos);
  EXPECT_NE(render_html_page(m).find("docs/results.md discusses"), std::string::npos);
  // Outside the paper's report the list is a comparison, not a reproduction claim.
  m.paper = false;
  m.bench.reset();
  m.scenarios.push_back(scenario("s", {run("amfa", 5.0, true), run("ompl-rrtstar", 4.0, true)}));
  EXPECT_NE(render_html_page(m).find("<h2>How AMFA compares</h2>"), std::string::npos);
  EXPECT_EQ(render_html_page(m).find("reproduces"), std::string::npos);
}

}  // namespace
}  // namespace auvplan::report
