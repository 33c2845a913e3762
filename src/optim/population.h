// SPDX-License-Identifier: MIT
// Helpers shared by the optimizers (internal to optim; not part of the contract).
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <vector>

#include "core/rng.h"
#include "optim/evaluator.h"
#include "optim/optimizer.h"

namespace auvplan::optim::detail {

/// m points of dimension D stored row-major, with their costs.
struct Population {
  std::size_t size = 0;
  std::size_t dimension = 0;
  std::vector<double> x;      // size × dimension
  std::vector<double> value;  // size
  double* row(std::size_t i) { return x.data() + i * dimension; }
  const double* row(std::size_t i) const { return x.data() + i * dimension; }
};

/// Throws std::invalid_argument for a zero budget (a run must evaluate at least one point).
inline void check_settings(const RunSettings& settings) {
  if (settings.max_evaluations == 0) {
    throw std::invalid_argument("max_evaluations must be >= 1, got 0");
  }
}

/// Draws `size` points uniformly in the bounds, coordinate by coordinate, point by point. Every
/// algorithm draws its initial population this way first, so all of them start from the same
/// points for the same seed (common random numbers).
inline void draw_initial(Population& pop, std::size_t size, const Bounds& b, Rng& rng) {
  pop.size = size;
  pop.dimension = b.dimension();
  pop.x.assign(size * pop.dimension, 0.0);
  pop.value.assign(size, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < size; ++i) {
    double* xi = pop.row(i);
    for (std::size_t d = 0; d < pop.dimension; ++d) {
      xi[d] = std::clamp(rng.uniform(b.lower[d], b.upper[d]), b.lower[d], b.upper[d]);
    }
  }
}

/// Evaluates x; with `keep_repaired` false the evaluator repairs a copy (in `scratch`, resized as
/// needed) and x keeps its own coordinates (RepairMemory::kBaldwinian).
inline double evaluate_point(Evaluator& ev, double* x, std::size_t dim, bool keep_repaired,
                             std::vector<double>& scratch) {
  if (keep_repaired || !ev.improves()) return ev.evaluate(std::span<double>(x, dim));
  scratch.assign(x, x + dim);
  return ev.evaluate(std::span<double>(scratch.data(), dim));
}

/// draw_initial, then evaluates the points in order (keeping repaired points unless
/// `keep_repaired` is false). Stops early when the budget runs out; returns how many were
/// evaluated.
inline std::size_t initialize(Population& pop, std::size_t size, Evaluator& ev, Rng& rng,
                              bool keep_repaired = true) {
  draw_initial(pop, size, ev.problem().bounds(), rng);
  std::vector<double> scratch;
  for (std::size_t i = 0; i < size; ++i) {
    if (ev.exhausted()) return i;
    pop.value[i] = evaluate_point(ev, pop.row(i), pop.dimension, keep_repaired, scratch);
  }
  return size;
}

/// Clamps x into the bounds, coordinate by coordinate.
inline void clamp_to_bounds(double* x, const Bounds& b) {
  for (std::size_t d = 0; d < b.lower.size(); ++d) x[d] = std::clamp(x[d], b.lower[d], b.upper[d]);
}

/// Two uniforms in [0, 1) with 32-bit resolution from one 64-bit draw: the inner loops' noise,
/// at half the cost of two 53-bit draws.
struct UniformPair {
  double hi;
  double lo;
};
inline UniformPair uniform_pair(Rng& rng) {
  const std::uint64_t u = rng.next_u64();
  return {static_cast<double>(u >> 32) * 0x1.0p-32,
          static_cast<double>(u & 0xffffffffULL) * 0x1.0p-32};
}

/// eps[d] uniform in [-0.5, 0.5), 32-bit resolution, two coordinates per 64-bit draw.
inline void fill_centered_noise(Rng& rng, double* eps, std::size_t n) {
  std::size_t d = 0;
  for (; d + 2 <= n; d += 2) {
    const UniformPair u = uniform_pair(rng);
    eps[d] = u.hi - 0.5;
    eps[d + 1] = u.lo - 0.5;
  }
  if (d < n) eps[d] = uniform_pair(rng).hi - 0.5;
}

/// The run's result from the evaluator's bookkeeping.
inline RunResult make_result(const Evaluator& ev) {
  RunResult r;
  r.best_point = ev.best_point();
  r.best_value = ev.best_value();
  r.evaluations = ev.used();
  r.termination = Termination::kMaxEvaluations;
  r.improvements = ev.improvements();
  return r;
}

}  // namespace auvplan::optim::detail
