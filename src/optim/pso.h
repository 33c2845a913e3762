// SPDX-License-Identifier: MIT
// Particle swarm optimisation, the paper's baseline (section 5.1; parameters of its reference
// [10]).
#pragma once

#include <string_view>

#include "optim/algorithm_options.h"
#include "optim/optimizer.h"

namespace auvplan::optim {

/// Global-best PSO with inertia weight:
///   v ← ω·v + c1·r1·(p_i − x) + c2·r2·(g − x),  |v_d| <= Vmax_d,  x ← x + v,
/// r1, r2 uniform per dimension; the global best g is updated as soon as a particle finds a better
/// point (asynchronous). Positions are clamped to the bounds and a clamped coordinate's velocity is
/// set to 0 ("absorbing walls"). Velocities start at 0. Vmax_d = max_velocity_fraction times
/// max(|lower_d|, |upper_d|) or (upper_d − lower_d)/2 (PsoOptions::velocity_limit). With the
/// problem's improve() hook, a particle moves to the repaired point (Lamarckian, default) or keeps
/// its own coordinates (PsoOptions::repair = kBaldwinian).
class PsoOptimizer final : public Optimizer {
 public:
  /// `options` must be valid (make_optimizer validates); population >= 2.
  PsoOptimizer(const PsoOptions& options, int population)
      : options_(options), population_(population) {}
  std::string_view id() const override { return "pso"; }
  RunResult minimize(const Problem& problem, const RunSettings& settings, Rng& rng) const override;

 private:
  PsoOptions options_;
  int population_;
};

}  // namespace auvplan::optim
