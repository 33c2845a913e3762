// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "optim/problem.h"

namespace auvplan::optim {

/// One point of a convergence trace: the best value seen after `evaluations` evaluations.
struct TracePoint {
  std::uint64_t evaluations = 0;
  double best = std::numeric_limits<double>::infinity();
};

/// Sits between an optimizer and a problem: checks dimensions and bounds, applies the problem's
/// improve() hook when enabled, counts evaluations, enforces the budget and records the best-so-far
/// trace. Optimizers never count for themselves, so every algorithm gets exactly the same budget.
class Evaluator {
 public:
  /// `budget` evaluations at most; `use_improve` enables the problem's repair hook.
  Evaluator(const Problem& problem, std::uint64_t budget, bool use_improve);

  /// Evaluates x (after repairing it in place when the hook is enabled). Precondition:
  /// !exhausted(); x inside the bounds (clamped values are the optimizer's job). Throws
  /// std::logic_error when the budget is exceeded or the dimension is wrong: both are bugs in the
  /// optimizer.
  double evaluate(std::span<double> x);

  bool exhausted() const { return used_ >= budget_; }
  std::uint64_t used() const { return used_; }
  std::uint64_t budget() const { return budget_; }
  std::uint64_t remaining() const { return budget_ - used_; }
  const Problem& problem() const { return problem_; }
  /// Whether evaluate() applies the problem's improve() hook (enabled and the problem has one),
  /// i.e. whether it may change the point it is given. GA uses it to know when to re-encode.
  bool improves() const { return use_improve_; }
  std::size_t dimension() const { return problem_.bounds().dimension(); }

  double best_value() const { return best_value_; }
  const std::vector<double>& best_point() const { return best_point_; }
  /// Every improvement of the best value, in order (first point at evaluation 1).
  const std::vector<TracePoint>& improvements() const { return improvements_; }

 private:
  const Problem& problem_;
  std::uint64_t budget_;
  bool use_improve_;
  std::uint64_t used_ = 0;
  double best_value_ = std::numeric_limits<double>::infinity();
  std::vector<double> best_point_;
  std::vector<TracePoint> improvements_;
};

/// Best-so-far value at each checkpoint evaluation count, from an improvements list (step
/// function).
std::vector<TracePoint> sample_trace(const std::vector<TracePoint>& improvements,
                                     std::span<const std::uint64_t> checkpoints);

}  // namespace auvplan::optim
