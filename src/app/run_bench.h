// SPDX-License-Identifier: MIT
// The benchmark pipeline (the paper's section 5.1), written once for `auvplan bench` and the paper
// report: settings become an experiment, the experiment runs, pagmo2's columns are appended.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "optim/experiment.h"
#include "results/bench_results.h"

namespace auvplan::app {

/// One benchmark experiment. The defaults are the paper's protocol: AMFA, FA, PSO and GA on the six
/// functions in the small then the wide ranges, D = 30, population 40, 60,000 evaluations, 30 runs,
/// seed 1 — what `auvplan bench` runs without options and Tables 2 and 4 show.
struct BenchSettings {
  std::vector<std::string> functions{};              // test function ids; empty = all six
  std::vector<std::string> ranges{"small", "wide"};  // range sets, in this order
  std::vector<std::string> algorithms{};  // optimizer ids; empty = optim::optimizer_ids()
  bool ablation = false;                  // AMFA and its variants instead of `algorithms`
  std::vector<std::string> pagmo{};       // pagmo2 ids appended as extra columns (peers)
  int runs = 30;                          // runs per algorithm and function, >= 1
  std::uint64_t evaluations = 60000;      // objective evaluations per run, >= 1
  std::size_t dimension = 30;             // dimension of the functions, >= 2
  int population = 40;                    // fireflies / particles / individuals, >= 2
  std::uint64_t seed = 1;                 // base seed; run r uses derive_seed(seed, r)
  bool shifted = false;                   // move every optimum inside the range (CEC style)
  unsigned threads = 0;                   // worker threads, 0 = all cores; never changes results
};

/// A benchmark ready to run, then run.
struct BenchJob {
  results::BenchData data;         // the experiment; records empty until run_bench()
  std::vector<std::string> pagmo;  // pagmo2 columns to append after ours
  int population = 40;             // population of the pagmo2 columns
};

/// The experiment of `settings`, ready to run. Throws UsageError ("--pagmo: …") for a pagmo2 id
/// that cannot run with these settings; function, range and algorithm ids must be valid ones.
BenchJob make_bench(const BenchSettings& settings);

/// Every setting of `job` that changes its results, as canonical text (a reuse key's input).
std::string bench_settings_text(const BenchJob& job);

/// Runs the experiment (`on_run` after every run, as optim::run_experiment calls it), then appends
/// the pagmo2 columns, labelled as pagmo2's so nobody reads them as our PSO or GA. Deterministic
/// for any thread count.
void run_bench(BenchJob& job, const optim::ExperimentProgress& on_run = {});

}  // namespace auvplan::app
