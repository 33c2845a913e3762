// SPDX-License-Identifier: MIT
// Reads back what `auvplan bench` wrote (tables.csv and summary.json, see report/bench_results.h),
// so a report page can be built from a benchmark folder without re-running it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "optim/evaluator.h"

namespace auvplan::results {

/// One row of tables.csv: our statistics of one algorithm label on one (function, range), and the
/// paper's printed values (empty strings when the paper has none, e.g. for ablation labels).
struct BenchTableRow {
  int table = 0;         // 2 (small ranges) or 4 (wide ranges)
  std::string range;     // "small" | "wide"
  std::string function;  // "sphere" …
  double lower = 0.0;    // search range of every coordinate
  double upper = 0.0;
  bool shifted = false;   // optimum moved away from the origin
  std::string algorithm;  // label ("amfa", "amfa-no-afs", …)
  int runs = 0;
  double best = 0.0, mean = 0.0, median = 0.0, std = 0.0, worst = 0.0;
  int exact_zeros = 0;                                             // runs ending exactly at 0.0
  int below_threshold = 0;                                         // runs ending below 1e-8
  std::string paper_best, paper_mean, paper_std, paper_zero_runs;  // as printed in the paper
};

/// One algorithm column of a benchmark (summary.json "algorithms").
struct BenchAlgorithmInfo {
  std::string label;  // column label ("amfa", "amfa-no-afs")
  std::string id;     // optimizer id
  std::string name;   // display name ("AMFA", "Basic FA", or the label)
  std::vector<std::pair<std::string, std::string>> options;  // parameter name → value, file order
};

/// summary.json of a benchmark folder: settings and algorithms.
struct BenchSummaryInfo {
  std::string version;  // tool version that wrote it
  std::string commit;   // git commit that wrote it
  int dimension = 0;
  int population = 0;
  std::uint64_t evaluations = 0;
  int runs = 0;
  std::uint64_t seed = 0;
  bool shifted = false;
  bool ablation = false;
  std::vector<BenchAlgorithmInfo> algorithms;
};

/// Reads tables.csv. Throws InputError "PATH:LINE: error: …" for a missing file, a wrong header
/// or a malformed row.
std::vector<BenchTableRow> read_bench_tables(const std::filesystem::path& tables_csv);

/// One (function, range) group of traces.csv: every run's best-so-far trace per algorithm label.
struct BenchTraces {
  std::string function;  // "sphere" …
  std::string range;     // "small" | "wide"
  /// Algorithm labels in order of first appearance, each with its runs in run order.
  std::vector<std::pair<std::string, std::vector<std::vector<optim::TracePoint>>>> labels;
};

/// Reads traces.csv (algorithm,function,range,run,evaluations,best) into one group per (function,
/// range), small ranges first, functions in the paper's order. Throws InputError "PATH:LINE: error:
/// …" for a missing file, a wrong header, a malformed row, an unknown function or range, or the
/// rows of a run out of order.
std::vector<BenchTraces> read_bench_traces(const std::filesystem::path& traces_csv);

/// Reads summary.json. Throws InputError "PATH: error: KEY: …" for a missing file or key.
BenchSummaryInfo read_bench_summary(const std::filesystem::path& summary_json);

}  // namespace auvplan::results
