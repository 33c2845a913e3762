// SPDX-License-Identifier: MIT
#pragma once

#include <span>
#include <string>
#include <vector>

namespace auvplan::optim {

/// Box bounds of a search space: lower[d] <= x[d] <= upper[d] for every dimension d.
struct Bounds {
  std::vector<double> lower;
  std::vector<double> upper;

  std::size_t dimension() const { return lower.size(); }
  /// Same interval [lo, hi] in all `dimension` dimensions.
  static Bounds uniform(std::size_t dimension, double lo, double hi) {
    return {std::vector<double>(dimension, lo), std::vector<double>(dimension, hi)};
  }
};

/// A minimisation problem. Open set: the six benchmark functions, the AUV path cost, anything a
/// user adds. Implementations are immutable after construction and safe to share between threads.
class Problem {
 public:
  virtual ~Problem() = default;

  /// Stable lowercase id for files and logs ("sphere", "path").
  virtual std::string name() const = 0;
  virtual const Bounds& bounds() const = 0;
  /// Objective value at x; x.size() == bounds().dimension() and x lies inside the bounds.
  virtual double evaluate(std::span<const double> x) const = 0;

  /// Problem-specific repair/improvement of a candidate before it is evaluated (the path planner's
  /// excluding and contracting operators). Modifies x in place and keeps it inside the bounds.
  /// The Evaluator calls it for every candidate when the run enables it, so every optimizer honours
  /// it the same way, and the optimizer keeps the repaired x (Lamarckian). Default: no change.
  virtual void improve(std::span<double> x) const { (void)x; }
  /// Whether improve() does anything (so an optimizer run can report it and skip the call).
  virtual bool has_improve() const { return false; }
};

}  // namespace auvplan::optim
