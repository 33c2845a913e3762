// SPDX-License-Identifier: MIT
// Binary genetic algorithm, the paper's baseline (section 5.1).
#pragma once

#include <string_view>

#include "optim/algorithm_options.h"
#include "optim/optimizer.h"

namespace auvplan::optim {

/// Generational binary GA: each variable is a `bits_per_variable`-bit unsigned integer mapped
/// linearly onto [lower, upper]; roulette-wheel selection on weights from GaOptions::fitness
/// (minimisation needs a transform); single-point crossover over the whole bit string with
/// probability pc; mutation with probability pm (1/D by default) per bit, or per variable (one
/// random bit of a mutated variable flips; GaOptions::mutation); optional elitism
/// (the best individual is copied unchanged and not re-evaluated). When the problem's improve()
/// hook changes a point, the repaired point is re-encoded into the genome (Lamarckian).
class GaOptimizer final : public Optimizer {
 public:
  /// `options` must be valid (make_optimizer validates); population >= 2.
  GaOptimizer(const GaOptions& options, int population)
      : options_(options), population_(population) {}
  std::string_view id() const override { return "ga"; }
  RunResult minimize(const Problem& problem, const RunSettings& settings, Rng& rng) const override;

 private:
  GaOptions options_;
  int population_;
};

}  // namespace auvplan::optim
