// SPDX-License-Identifier: MIT
#include "results/bench_results.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "core/atomic_file.h"

namespace auvplan::results {
namespace {

namespace fs = std::filesystem;

// A tiny two-algorithm, two-case experiment with hand-made records (no optimizer runs).
BenchData tiny() {
  BenchData d;
  d.dimension = 3;
  optim::AlgorithmOptions o;
  o.population = 5;
  d.spec.algorithms = {{"amfa", "amfa", o}, {"amfa-no-afs", "amfa", o}};
  using optim::RangeSet;
  using optim::TestFunction;
  for (const auto r : {RangeSet::kSmall, RangeSet::kWide}) {
    const auto f = TestFunction::kSphere;
    d.cases.push_back({f, r, optim::paper_range(f, r), {}});
    d.spec.problems.push_back({std::string("sphere/") + std::string(optim::range_set_id(r)),
                               std::make_shared<optim::BenchmarkFunction>(
                                   optim::BenchmarkFunction::paper(f, r, 3, false, 1))});
  }
  d.spec.runs = 2;
  d.spec.seed = 5;
  d.spec.settings.max_evaluations = 100;
  d.spec.checkpoints = {1, 100};
  const double values[2][2][2] = {{{0.0, 3.2e-11}, {1.0, 3.0}}, {{2.0, 2.0}, {1e-9, 0.0}}};
  for (std::size_t a = 0; a < 2; ++a) {
    for (std::size_t p = 0; p < 2; ++p) {
      for (int r = 0; r < 2; ++r) {
        optim::RunRecord rec;
        rec.algorithm = a;
        rec.problem = p;
        rec.run = r;
        rec.seed = 1000 + static_cast<std::uint64_t>(r);
        rec.evaluations = 100;
        rec.best_value = values[a][p][r];
        rec.trace = {{1, 50.0}, {100, rec.best_value}};
        d.records.push_back(rec);
      }
    }
  }
  return d;
}

TEST(BenchResults, FormatsWithFullExponentNeverRoundingToZero) {
  EXPECT_EQ(format_table_value(0.0), "0");
  EXPECT_EQ(format_table_value(3.2e-11), "3.20e-11");
  EXPECT_EQ(format_table_value(1.5e-322), "1.48e-322");  // denormal, still not 0
  EXPECT_EQ(format_table_value(15000.0), "1.50e+04");
  EXPECT_EQ(format_table_value(1.0 / 0.0), "inf");
}

TEST(BenchResults, EmbeddedPaperTableEqualsTheRepositoryFile) {
  const std::string file = read_file(fs::path(AUVPLAN_SOURCE_DIR) / "data/liu2015-tables-2-4.csv");
  EXPECT_EQ(std::string(paper_csv_text()), file);
  EXPECT_EQ(paper_rows().size(), 48u);
  EXPECT_EQ(paper_value("small", "sphere", "zero_runs", "amfa"), "22");
  EXPECT_EQ(paper_value("wide", "zakharov", "mean", "amfa"), "1.5E-322");
  EXPECT_EQ(paper_value("small", "griewank", "mean", "pso"), "5.6E-03");
  EXPECT_EQ(paper_value("small", "sphere", "best", "amfa-no-afs"), std::nullopt);
}

TEST(BenchResults, RunsAndTracesCsv) {
  const BenchData d = tiny();
  const std::string runs = bench_runs_csv(d);
  EXPECT_EQ(runs.substr(0, runs.find('\n')),
            "algorithm,function,range,shifted,run,seed,evaluations,best");
  EXPECT_NE(runs.find("amfa,sphere,small,0,1,1001,100,3.1999999999999999e-11\n"), std::string::npos)
      << runs;
  const std::string traces = bench_traces_csv(d);
  EXPECT_EQ(traces.substr(0, traces.find('\n')), "algorithm,function,range,run,evaluations,best");
  EXPECT_NE(traces.find("amfa-no-afs,sphere,wide,0,1,50\n"), std::string::npos);
  EXPECT_NE(traces.find("amfa-no-afs,sphere,wide,0,100,1.0000000000000001e-09\n"),
            std::string::npos);
}

TEST(BenchResults, TablesCsvHasOurStatisticsAndThePapersValues) {
  const std::string t = bench_tables_csv(tiny());
  // amfa, small: values 0 and 3.2e-11 → one exact zero, two below 1e-8, paper columns present.
  EXPECT_NE(t.find("2,small,sphere,-5.1200000000000001,5.1200000000000001,0,amfa,2,0,1.6e-11,"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find(",1,2,0,5.58E-13,1.73E-12,22\n"), std::string::npos) << t;
  // A variant has no paper values.
  EXPECT_NE(t.find("4,wide,sphere,-100,100,0,amfa-no-afs,2,0,5.0000000000000003e-10,"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find(",1,2,,,,\n"), std::string::npos) << t;
}

TEST(BenchResults, MarkdownTablePutsThePaperBesideOurs) {
  const std::string md = bench_table_markdown(tiny(), optim::RangeSet::kSmall);
  EXPECT_NE(md.find("# Table 2: results in the small ranges (Table 1)"), std::string::npos);
  EXPECT_NE(md.find("| Function | Term | AMFA | paper | amfa-no-afs |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Sphere [-5.12, 5.12] | Best | 0 | 0 | 2.00e+00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| | Mean | 1.60e-11 | 5.58E-13 | 2.00e+00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| | \"0\" times | 1 | 22 | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| | < 1e-8 | 2 | — | 0 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("[-100, 100]"), std::string::npos);  // wide cases belong to Table 4
}

TEST(BenchResults, AblationTableAndSummaryJson) {
  BenchData d = tiny();
  d.ablation = true;
  const std::string ab = bench_ablation_markdown(d);
  EXPECT_NE(ab.find("| Sphere | wide | 2.00e+00 (0) | 5.00e-10 (2) |"), std::string::npos) << ab;
  const auto j = nlohmann::json::parse(bench_summary_json(d, {"runs.csv"}));
  EXPECT_EQ(j["settings"]["dimension"], 3);
  EXPECT_EQ(j["settings"]["runs"], 2);
  EXPECT_EQ(j["settings"]["evaluations"], 100);
  EXPECT_EQ(j["algorithms"][1]["label"], "amfa-no-afs");
  EXPECT_EQ(j["algorithms"][0]["options"]["step"], "per_coordinate");
  // Every option field, so summary.json alone lets a reader re-run the bench exactly.
  EXPECT_EQ(j["algorithms"][0]["options"]["repair"], "lamarckian");
  EXPECT_EQ(j["algorithms"][0]["options"]["evaluation"], "each_move");
  EXPECT_EQ(j["algorithms"][0]["options"].size(), 13u);  // population + 12 AMFA fields
  EXPECT_EQ(j["cases"][1]["upper"], 100.0);
  EXPECT_EQ(j["files"][0], "runs.csv");
}

TEST(BenchResults, WritesEveryFile) {
  const fs::path dir = fs::temp_directory_path() / "auvplan-bench-results-test";
  fs::remove_all(dir);
  BenchData d = tiny();
  d.ablation = true;
  const auto files = write_bench_outputs(dir, d);
  EXPECT_EQ(files, (std::vector<std::string>{"runs.csv", "traces.csv", "tables.csv", "table2.md",
                                             "table4.md", "ablation.md", "summary.json"}));
  for (const auto& f : files) EXPECT_TRUE(fs::exists(dir / f)) << f;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace auvplan::results
