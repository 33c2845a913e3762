// SPDX-License-Identifier: MIT
// Basic firefly algorithm (FA) and the modified firefly algorithm (AMFA) of Liu et al. 2015.
#pragma once

#include <string_view>

#include "optim/algorithm_options.h"
#include "optim/optimizer.h"

namespace auvplan::optim {

/// Basic FA, eqs. (1)–(2): firefly i moves towards every brighter (lower-cost) firefly j,
///   x_i ← x_i + β0·e^(−γ r_ij²)·(x_j − x_i) + α·(rand − 0.5)  (rand uniform per dimension),
/// with constant γ and α; a firefly with nobody brighter takes the random step alone. No AFS: every
/// move is kept. Candidates are clamped to the bounds. See docs/algorithms.md for the choices.
class FaOptimizer final : public Optimizer {
 public:
  /// `options` must be valid (make_optimizer validates); population >= 2.
  FaOptimizer(const FaOptions& options, int population)
      : options_(options), population_(population) {}
  std::string_view id() const override { return "fa"; }
  RunResult minimize(const Problem& problem, const RunSettings& settings, Rng& rng) const override;

 private:
  FaOptions options_;
  int population_;
};

/// AMFA, eqs. (3)–(4): firefly i moves towards every brighter firefly j,
///   x_i ← x_i + β0·e^(−γ(t) r_ij²)·(x_j − x_i) + α(t)·s_ij·ε_i,  ε_i,d uniform in [−0.5, 0.5],
/// γ(t) = γ_b + (t/N)(γ_e − γ_b), α(t) = α_b + (t/N)(α_e − α_b), with t/N the fraction of the
/// budget (after the initial population) spent when generation t starts. The step scale s_ij is
/// AmfaOptions::step (the default, |x_i,d − x_j,d| per coordinate, is our reading; kLiteral is eq.
/// (3) as printed). Autonomous flight (AFS): a candidate is evaluated and kept only if it lowers
/// that firefly's cost. The brightest firefly walks randomly by α(t)·(mean distance to the
/// others)·ε under AFS. Attraction sign and distance metric are options (ablation). With the
/// problem's improve() hook, an accepted candidate is kept repaired (Lamarckian, default) or as
/// proposed (AmfaOptions::repair = kBaldwinian). Fireflies are sorted brightest-first each
/// generation and, by default, attracted to the others as already moved in it (Gauss–Seidel);
/// AmfaOptions::update = kJacobi attracts them to the generation's snapshot instead (a synchronous
/// generation).
class AmfaOptimizer final : public Optimizer {
 public:
  /// `options` must be valid (make_optimizer validates); population >= 2.
  AmfaOptimizer(const AmfaOptions& options, int population)
      : options_(options), population_(population) {}
  std::string_view id() const override { return "amfa"; }
  RunResult minimize(const Problem& problem, const RunSettings& settings, Rng& rng) const override;

 private:
  AmfaOptions options_;
  int population_;
};

}  // namespace auvplan::optim
