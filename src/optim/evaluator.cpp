// SPDX-License-Identifier: MIT
#include "optim/evaluator.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace auvplan::optim {
namespace {

// Index of the first coordinate outside the bounds (NaN counts as outside), or x.size().
std::size_t first_outside(const Bounds& bounds, std::span<const double> x) {
  for (std::size_t d = 0; d < x.size(); ++d) {
    if (!(x[d] >= bounds.lower[d] && x[d] <= bounds.upper[d])) return d;
  }
  return x.size();
}

}  // namespace

Evaluator::Evaluator(const Problem& problem, std::uint64_t budget, bool use_improve)
    : problem_(problem), budget_(budget), use_improve_(use_improve && problem.has_improve()) {
  const Bounds& b = problem.bounds();
  if (b.upper.size() != b.lower.size() || b.lower.empty()) {
    throw std::invalid_argument(fmt::format(
        "problem '{}': bounds must have the same non-zero size, got {} lower and {} upper",
        problem.name(), b.lower.size(), b.upper.size()));
  }
  for (std::size_t d = 0; d < b.lower.size(); ++d) {
    if (!(std::isfinite(b.lower[d]) && std::isfinite(b.upper[d]) && b.lower[d] <= b.upper[d])) {
      throw std::invalid_argument(
          fmt::format("problem '{}': bounds of dimension {} must be finite "
                      "with lower <= upper, got [{}, {}]",
                      problem.name(), d, b.lower[d], b.upper[d]));
    }
  }
  best_point_.assign(b.lower.size(), 0.0);
}

double Evaluator::evaluate(std::span<double> x) {
  const Bounds& bounds = problem_.bounds();
  if (x.size() != bounds.dimension()) {
    throw std::logic_error(
        fmt::format("optimizer evaluated a point of dimension {} on '{}' (dimension {})", x.size(),
                    problem_.name(), bounds.dimension()));
  }
  if (used_ >= budget_) {
    throw std::logic_error(fmt::format("optimizer exceeded its budget of {} evaluations on '{}'",
                                       budget_, problem_.name()));
  }
  if (const std::size_t d = first_outside(bounds, x); d < x.size()) {
    throw std::logic_error(fmt::format("optimizer evaluated x[{}] = {} outside [{}, {}] on '{}'", d,
                                       x[d], bounds.lower[d], bounds.upper[d], problem_.name()));
  }
  if (use_improve_) {
    problem_.improve(x);
    if (const std::size_t d = first_outside(bounds, x); d < x.size()) {
      throw std::logic_error(fmt::format("improve() of '{}' moved x[{}] to {}, outside [{}, {}]",
                                         problem_.name(), d, x[d], bounds.lower[d],
                                         bounds.upper[d]));
    }
  }
  double value = problem_.evaluate(std::span<const double>(x.data(), x.size()));
  // NaN would poison every comparison in the optimizers; treat it as the worst possible cost.
  if (std::isnan(value)) value = std::numeric_limits<double>::infinity();
  ++used_;
  if (value < best_value_ || improvements_.empty()) {
    best_value_ = value;
    std::copy(x.begin(), x.end(), best_point_.begin());
    improvements_.push_back({used_, value});
  }
  return value;
}

std::vector<TracePoint> sample_trace(const std::vector<TracePoint>& improvements,
                                     std::span<const std::uint64_t> checkpoints) {
  std::vector<TracePoint> out;
  out.reserve(checkpoints.size());
  std::size_t k = 0;
  double best = std::numeric_limits<double>::infinity();
  std::uint64_t previous = 0;
  for (const std::uint64_t c : checkpoints) {
    if (c < previous) throw std::invalid_argument("sample_trace: checkpoints must be ascending");
    previous = c;
    while (k < improvements.size() && improvements[k].evaluations <= c)
      best = improvements[k++].best;
    out.push_back({c, best});
  }
  return out;
}

}  // namespace auvplan::optim
