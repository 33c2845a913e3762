// SPDX-License-Identifier: MIT
// Output files of `auvplan bench`: per-run values, convergence traces, the paper's Tables 2 and 4
// with our numbers beside the paper's, an ablation table and a JSON summary of the settings.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "optim/benchmark_functions.h"
#include "optim/experiment.h"

namespace auvplan::results {

/// One benchmark problem of the experiment (parallel to ExperimentSpec::problems).
struct BenchCase {
  optim::TestFunction function = optim::TestFunction::kSphere;
  optim::RangeSet range = optim::RangeSet::kSmall;
  optim::FunctionRange bounds;
  std::vector<double> shift;  // empty when unshifted
};

/// A finished benchmark experiment: what was run and every run's record.
struct BenchData {
  optim::ExperimentSpec spec;
  std::vector<BenchCase> cases;
  std::vector<optim::RunRecord> records;  // as returned by run_experiment(spec)
  std::size_t dimension = 30;
  bool shifted = false;
  bool ablation = false;
};

/// A value as the tables print it: "0" for exactly zero, otherwise two decimals and a full
/// exponent ("3.20e-11", "1.50e+04"), never rounded to 0; "inf" / "nan" as such.
std::string format_table_value(double v);

/// One row of the paper's Tables 2 and 4 (values as printed; see data/liu2015-tables-2-4.csv).
struct PaperRow {
  int table = 0;          // 2 or 4
  std::string range_set;  // "small" | "wide"
  std::string function;   // "sphere" …
  std::string term;       // "best" | "mean" | "std" | "zero_runs"
  std::string amfa, fa, pso, ga;
};

/// The paper's values, embedded in the binary (a copy of data/liu2015-tables-2-4.csv).
const std::vector<PaperRow>& paper_rows();
/// The embedded CSV text itself (a test checks it equals the repository's data file).
std::string_view paper_csv_text();
/// The paper's printed value for (range set, function, term, algorithm id), or nullopt when the
/// paper has none (an algorithm id other than amfa, fa, pso, ga).
std::optional<std::string> paper_value(std::string_view range_set, std::string_view function,
                                       std::string_view term, std::string_view algorithm_id);

/// runs.csv: algorithm,function,range,shifted,run,seed,evaluations,best (best with 17 digits).
std::string bench_runs_csv(const BenchData& data);
/// traces.csv: algorithm,function,range,run,evaluations,best at every checkpoint.
std::string bench_traces_csv(const BenchData& data);
/// tables.csv: one row per (range, function, algorithm) with our statistics and the paper's values.
std::string bench_tables_csv(const BenchData& data);
/// table2.md (small ranges) or table4.md (wide ranges) as Markdown, our values beside the paper's.
std::string bench_table_markdown(const BenchData& data, optim::RangeSet range);
/// ablation.md: mean and success count of every algorithm label per (function, range).
std::string bench_ablation_markdown(const BenchData& data);
/// summary.json: settings, algorithms with their options, cases, files. Deterministic (no timings).
std::string bench_summary_json(const BenchData& data, const std::vector<std::string>& files);

/// Writes every output file into `dir` (atomically, one by one) and returns their names.
std::vector<std::string> write_bench_outputs(const std::filesystem::path& dir,
                                             const BenchData& data);

}  // namespace auvplan::results
