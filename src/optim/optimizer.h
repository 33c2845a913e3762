// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/rng.h"
#include "optim/algorithm_options.h"
#include "optim/evaluator.h"
#include "optim/problem.h"

namespace auvplan::optim {

/// Why a run stopped.
enum class Termination { kMaxEvaluations };

/// What one optimizer run produced.
struct RunResult {
  std::vector<double> best_point;
  double best_value = 0.0;
  std::uint64_t evaluations = 0;
  Termination termination = Termination::kMaxEvaluations;
  /// Every improvement of the best-so-far value (see Evaluator::improvements()).
  std::vector<TracePoint> improvements;
};

/// Budget and switches of one run.
struct RunSettings {
  std::uint64_t max_evaluations = 60000;  // objective evaluations, all included
  bool use_improve = true;                // apply the problem's improve() hook to every candidate
};

/// A population-based minimiser. Closed set chosen at run time by id ("amfa", "fa", "pso", "ga").
/// minimize() keeps all run state in locals and takes the RNG, so one instance serves many threads
/// and the same seed gives the same result.
class Optimizer {
 public:
  virtual ~Optimizer() = default;
  virtual std::string_view id() const = 0;
  virtual RunResult minimize(const Problem& problem, const RunSettings& settings,
                             Rng& rng) const = 0;
};

/// Stable ids of every optimizer, in report order.
const std::vector<std::string>& optimizer_ids();
/// Human-readable name for legends ("AMFA", "Basic FA", "PSO", "GA").
std::string optimizer_display_name(std::string_view id);
/// Builds the optimizer `id` with `options` (validated first). Throws std::invalid_argument naming
/// the field for bad options and listing the valid ids for an unknown one.
std::unique_ptr<Optimizer> make_optimizer(std::string_view id, const AlgorithmOptions& options);

}  // namespace auvplan::optim
