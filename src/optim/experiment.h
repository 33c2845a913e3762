// SPDX-License-Identifier: MIT
// Runs (algorithm × problem × run) jobs over threads, reproducibly; used by `auvplan bench` and the
// path planner's comparisons.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "optim/algorithm_options.h"
#include "optim/optimizer.h"
#include "optim/problem.h"

namespace auvplan::optim {

/// One column of an experiment: an optimizer id with its options, under a label ("amfa",
/// "amfa-no-afs"). Labels must be unique within an experiment.
struct AlgorithmEntry {
  std::string label;
  std::string id;  // one of optimizer_ids()
  AlgorithmOptions options;
};

/// The AMFA ablation (docs/algorithms.md): the default AMFA of `base`, labelled "amfa", then one
/// variant per ingredient the paper leaves open, each changing only that ingredient
/// ("amfa-no-afs", "amfa-literal-sign", …). `auvplan bench --ablation` and the paper report both
/// run this list, so their tables agree.
std::vector<AlgorithmEntry> amfa_ablation_variants(const AlgorithmOptions& base);

/// One problem of an experiment. `key` names its random streams ("sphere/small"): run r on it uses
/// Rng(stream_seed(seed, key, r)) for every algorithm, so all algorithms start run r from the same
/// initial population (common random numbers), and a result does not depend on which other problems
/// or algorithms were selected.
struct ProblemEntry {
  std::string key;
  std::shared_ptr<const Problem> problem;
};

/// What to run.
struct ExperimentSpec {
  std::vector<AlgorithmEntry> algorithms;
  std::vector<ProblemEntry> problems;
  int runs = 30;                           // independent runs per (algorithm, problem), >= 1
  std::uint64_t seed = 1;                  // base seed
  RunSettings settings;                    // budget and improve switch of every run
  std::vector<std::uint64_t> checkpoints;  // evaluation counts to sample traces at (ascending)
  bool keep_improvements = false;          // keep each run's full improvement list (memory!)
  bool keep_best_points = true;            // keep each run's best point
  unsigned threads = 0;                    // worker threads, 0 = all cores
};

/// One finished run.
struct RunRecord {
  std::size_t algorithm = 0;  // index into ExperimentSpec::algorithms
  std::size_t problem = 0;    // index into ExperimentSpec::problems
  int run = 0;
  std::uint64_t seed = 0;  // the run's RNG seed
  double best_value = 0.0;
  std::uint64_t evaluations = 0;
  std::vector<double> best_point;        // empty unless keep_best_points
  std::vector<TracePoint> trace;         // best-so-far at each checkpoint
  std::vector<TracePoint> improvements;  // empty unless keep_improvements
};

/// Called after each run finishes (from a worker thread, serialised by a lock): the record and how
/// many runs are done out of the total. Must not throw.
using ExperimentProgress =
    std::function<void(const RunRecord& record, std::size_t done, std::size_t total)>;

/// Runs every (algorithm, problem, run) job on spec.threads threads. Records come back in a fixed
/// order (algorithm-major, then problem, then run) and are byte-identical for any thread count.
/// Throws std::invalid_argument for an empty or inconsistent spec (naming the field) and whatever
/// an optimizer or problem throws.
std::vector<RunRecord> run_experiment(const ExperimentSpec& spec,
                                      const ExperimentProgress& progress = {});

/// Index of the record of (algorithm, problem, run) in run_experiment's result.
inline std::size_t record_index(const ExperimentSpec& spec, std::size_t algorithm,
                                std::size_t problem, int run) {
  return (algorithm * spec.problems.size() + problem) * static_cast<std::size_t>(spec.runs) +
         static_cast<std::size_t>(run);
}

/// Checkpoints for convergence traces up to `budget`: `per_decade` log-spaced counts per decade
/// from 1, plus `linear` evenly spaced counts, plus the budget itself; ascending, unique.
std::vector<std::uint64_t> trace_checkpoints(std::uint64_t budget, int per_decade = 10,
                                             int linear = 50);

/// Summary of a set of final values, as in the paper's Tables 2 and 4.
struct RunStatistics {
  std::size_t runs = 0;
  double best = 0.0;
  double worst = 0.0;
  double mean = 0.0;
  double median = 0.0;
  double std = 0.0;                 // sample standard deviation (n − 1); 0 for one run
  std::size_t exact_zeros = 0;      // runs whose best is exactly 0.0
  std::size_t below_threshold = 0;  // runs whose best is < threshold
};

/// Statistics of `values` (non-empty); `threshold` is the success threshold (1e-8 by default).
RunStatistics summarize(std::span<const double> values, double threshold = 1e-8);

}  // namespace auvplan::optim
