// SPDX-License-Identifier: MIT
// Reuse keys of result folders and the bench file readers.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "results/bench_readers.h"
#include "results/result_inputs.h"

namespace auvplan::results {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& tag) {
  const fs::path dir =
      fs::temp_directory_path() / ("auvplan-results-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

ResultInputs sample_inputs() {
  return {.kind = "plan",
          .source_file = "s.yaml",
          .source_sha256 = "abc",
          .settings = "runs=1\n",
          .tool_version = "0.1.0",
          .git_commit = "deadbeef"};
}

TEST(ResultInputs, KeyChangesWithEveryHashedFieldButNotTheFileName) {
  const ResultInputs a = sample_inputs();
  ResultInputs b = a;
  b.source_file = "elsewhere/s.yaml";
  EXPECT_EQ(a.key(), b.key());
  for (std::string ResultInputs::*field :
       {&ResultInputs::kind, &ResultInputs::source_sha256, &ResultInputs::settings,
        &ResultInputs::tool_version, &ResultInputs::git_commit}) {
    ResultInputs c = a;
    c.*field += "x";
    EXPECT_NE(a.key(), c.key());
  }
  // Moving text between fields must change the key too.
  ResultInputs d = a, e = a;
  d.kind = "pla";
  d.source_sha256 = "nabc";
  EXPECT_NE(d.key(), e.key());
  EXPECT_EQ(a.key().size(), 64u);
}

TEST(ResultInputs, RoundTripAndReuseDecisions) {
  const fs::path dir = fresh_dir("inputs");
  const ResultInputs in = sample_inputs();
  EXPECT_EQ(reuse_blocker(dir, in, {}), "no earlier results");
  write_result_inputs(dir, in);
  const auto back = read_result_inputs(dir);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->key(), in.key());
  EXPECT_EQ(back->source_file, "s.yaml");
  EXPECT_EQ(reuse_blocker(dir, in, {}), "");
  EXPECT_EQ(reuse_blocker(dir, in, {"result.json"}), "missing result.json");
  ResultInputs changed = in;
  changed.source_sha256 = "other";
  EXPECT_EQ(reuse_blocker(dir, changed, {}), "inputs changed (scenario file)");
  changed = in;
  changed.git_commit = "other";
  EXPECT_EQ(reuse_blocker(dir, changed, {}), "inputs changed (tool version)");
  changed = in;
  changed.settings = "runs=2\n";
  EXPECT_EQ(reuse_blocker(dir, changed, {}), "inputs changed (settings)");

  // A record whose stored key does not match its fields (edited by hand) is not trusted.
  std::string text = read_file(dir / kInputsFileName);
  text.replace(text.find("runs=1"), 6, "runs=9");
  write_file_atomically(dir / kInputsFileName, text);
  EXPECT_FALSE(read_result_inputs(dir));
  EXPECT_EQ(reuse_blocker(dir, in, {}), "unreadable report-inputs.json");
  fs::remove_all(dir);
}

constexpr const char* kTablesHeader =
    "table,range,function,lower,upper,shifted,algorithm,runs,best,mean,median,std,worst,exact_"
    "zeros,"
    "below_1e-8,paper_best,paper_mean,paper_std,paper_zero_runs\n";

TEST(ReadBenchTables, ReadsRowsWithFullPrecisionAndPaperStrings) {
  const fs::path dir = fresh_dir("tables");
  write_file_atomically(
      dir / "tables.csv",
      std::string(kTablesHeader) +
          "2,small,sphere,-5.12,5.12,0,amfa,30,0,5.58e-13,1e-13,1.73e-12,2.5e-12,22,30,0,5.58E-13,"
          "1.73E-12,22\n"
          "4,wide,ackley,-23.768,23.768,0,amfa-no-afs,10,inf,nan,1,2,3,0,0,,,,\n");
  const auto rows = read_bench_tables(dir / "tables.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].table, 2);
  EXPECT_EQ(rows[0].function, "sphere");
  EXPECT_DOUBLE_EQ(rows[0].mean, 5.58e-13);
  EXPECT_EQ(rows[0].exact_zeros, 22);
  EXPECT_EQ(rows[0].below_threshold, 30);
  EXPECT_EQ(rows[0].paper_mean, "5.58E-13");
  EXPECT_EQ(rows[1].algorithm, "amfa-no-afs");
  EXPECT_TRUE(std::isinf(rows[1].best));
  EXPECT_EQ(rows[1].paper_best, "");
  fs::remove_all(dir);
}

TEST(ReadBenchTables, NamesTheFileAndLineOfABadRow) {
  const fs::path dir = fresh_dir("badtables");
  const fs::path file = dir / "tables.csv";
  write_file_atomically(file, std::string(kTablesHeader) +
                                  "2,small,sphere,-5.12,5.12,0,amfa,thirty,0,0,0,0,0,0,0,,,,\n");
  try {
    read_bench_tables(file);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              file.string() + ":2: error: runs: expected an integer, got 'thirty'");
  }
  write_file_atomically(file, "a,b\n");
  EXPECT_THROW(read_bench_tables(file), InputError);
  EXPECT_THROW(read_bench_tables(dir / "missing.csv"), InputError);
  fs::remove_all(dir);
}

TEST(ReadBenchSummary, KeepsTheOptionOrderAndNamesAMissingKey) {
  const fs::path dir = fresh_dir("summary");
  const fs::path file = dir / "summary.json";
  write_file_atomically(file, R"({"version": "0.1.0", "commit": "abc",
    "settings": {"dimension": 30, "population": 40, "evaluations": 60000, "runs": 30, "seed": 1,
                 "shifted": false, "ablation": true},
    "algorithms": [{"label": "amfa", "id": "amfa", "name": "AMFA",
                    "options": {"population": 40, "step": "per_coordinate", "autonomous_flight": true}},
                   {"label": "amfa-no-afs", "id": "amfa", "name": "amfa-no-afs",
                    "options": {"population": 40, "step": "per_coordinate", "autonomous_flight": false}}]})");
  const auto s = read_bench_summary(file);
  EXPECT_EQ(s.runs, 30);
  EXPECT_TRUE(s.ablation);
  ASSERT_EQ(s.algorithms.size(), 2u);
  ASSERT_EQ(s.algorithms[0].options.size(), 3u);
  EXPECT_EQ(s.algorithms[0].options[1].first, "step");  // file order, not sorted

  write_file_atomically(file,
                        R"({"version": "0.1.0", "commit": "abc", "settings": {"dimension": 30}})");
  try {
    read_bench_summary(file);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(std::string(e.what()).starts_with(file.string() + ": error: settings.population: "))
        << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace auvplan::results
