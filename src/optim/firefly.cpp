// SPDX-License-Identifier: MIT
#include "optim/firefly.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "optim/population.h"

namespace auvplan::optim {
namespace {

using detail::Population;

// Everything FA and AMFA differ in; FA is the special case of constant schedules, the fixed step,
// no AFS and no separate rule for the brightest firefly.
struct FireflyParams {
  double beta0;
  double gamma_begin, gamma_end;
  double alpha_begin, alpha_end;
  AmfaStep step;
  AttractionSign attraction;
  DistanceMetric distance;
  bool autonomous_flight;
  BrightestMove brightest;
  FireflyEvaluation evaluation;
  bool keep_repaired;  // RepairMemory::kLamarckian
  bool jacobi;         // AmfaUpdate::kJacobi: attract to the generation's snapshot
  bool step_by_range;  // FaStep::kRange: the fixed step in fractions of each coordinate's range
};

class FireflyRun {
 public:
  FireflyRun(const FireflyParams& p, const Problem& problem, Evaluator& ev, Rng& rng)
      : p_(p), bounds_(problem.bounds()), ev_(ev), rng_(rng), dim_(bounds_.dimension()) {
    inv_width2_.resize(dim_);
    width_.resize(dim_);
    for (std::size_t d = 0; d < dim_; ++d) {
      const double w = bounds_.upper[d] - bounds_.lower[d];
      width_[d] = w;
      // A zero-width dimension contributes nothing to the normalised distance.
      inv_width2_[d] = w > 0.0 ? 1.0 / (w * w) / static_cast<double>(dim_) : 0.0;
    }
    diff_.resize(dim_);
    eps_.resize(dim_);
    cand_.resize(dim_);
    start_.resize(dim_);
    scale_.resize(dim_);
  }

  void run(std::size_t m) {
    if (detail::initialize(pop_, m, ev_, rng_, p_.keep_repaired) < m) return;
    const std::uint64_t init_used = ev_.used();
    const std::uint64_t after_init = ev_.budget() - init_used;
    while (!ev_.exhausted()) {
      sort_by_value();
      // t/N of eq. (4) as the fraction of the post-initialisation budget already spent: equal to
      // generation/total-generations when every generation costs the same, exact otherwise.
      const double progress = after_init == 0 ? 1.0
                                              : static_cast<double>(ev_.used() - init_used) /
                                                    static_cast<double>(after_init);
      gamma_ = p_.gamma_begin + progress * (p_.gamma_end - p_.gamma_begin);
      alpha_ = p_.alpha_begin + progress * (p_.alpha_end - p_.alpha_begin);
      if (p_.jacobi) {
        snapshot_x_ = pop_.x;
        snapshot_value_ = pop_.value;
      }
      for (std::size_t i = 0; i < m; ++i) {
        if (!update_firefly(i)) return;
      }
    }
  }

 private:
  // Orders fireflies by cost (ties by previous position), so index 0 is the brightest and the
  // sweep visits fireflies from brightest to dimmest.
  void sort_by_value() {
    const std::size_t m = pop_.size;
    order_.resize(m);
    std::iota(order_.begin(), order_.end(), std::size_t{0});
    std::stable_sort(order_.begin(), order_.end(),
                     [&](std::size_t a, std::size_t b) { return pop_.value[a] < pop_.value[b]; });
    sorted_x_.resize(pop_.x.size());
    sorted_value_.resize(m);
    for (std::size_t k = 0; k < m; ++k) {
      std::copy_n(pop_.row(order_[k]), dim_, sorted_x_.data() + k * dim_);
      sorted_value_[k] = pop_.value[order_[k]];
    }
    pop_.x.swap(sorted_x_);
    pop_.value.swap(sorted_value_);
  }

  // Firefly j as the others see it: as already moved in this generation (Gauss–Seidel) or as it
  // was when the generation started (Jacobi).
  const double* other(std::size_t j) const {
    return p_.jacobi ? snapshot_x_.data() + j * dim_ : pop_.row(j);
  }
  double other_value(std::size_t j) const { return p_.jacobi ? snapshot_value_[j] : pop_.value[j]; }

  // Candidate `out` = move of `xi` towards (or, literal sign, away from) `xj`, clamped.
  void move_towards(const double* xi, const double* xj, double* out) {
    double r2 = 0.0, r2_norm = 0.0;
    for (std::size_t d = 0; d < dim_; ++d) {
      const double diff = xj[d] - xi[d];
      diff_[d] = diff;
      r2 += diff * diff;
    }
    if (p_.distance == DistanceMetric::kNormalized) {
      for (std::size_t d = 0; d < dim_; ++d) r2_norm += diff_[d] * diff_[d] * inv_width2_[d];
    }
    const double beta =
        p_.beta0 * std::exp(-gamma_ * (p_.distance == DistanceMetric::kRaw ? r2 : r2_norm));
    const double sign = p_.attraction == AttractionSign::kTowards ? 1.0 : -1.0;
    detail::fill_centered_noise(rng_, eps_.data(), dim_);
    if (p_.step == AmfaStep::kPerCoordinate) {
      for (std::size_t d = 0; d < dim_; ++d) {
        out[d] = xi[d] + beta * (sign * diff_[d]) + alpha_ * std::fabs(diff_[d]) * eps_[d];
      }
    } else if (p_.step_by_range) {
      for (std::size_t d = 0; d < dim_; ++d) {
        out[d] = xi[d] + beta * (sign * diff_[d]) + alpha_ * width_[d] * eps_[d];
      }
    } else {
      const double s = scalar_scale(std::sqrt(r2));
      for (std::size_t d = 0; d < dim_; ++d) {
        out[d] = xi[d] + beta * (sign * diff_[d]) + (alpha_ * s) * eps_[d];
      }
    }
    detail::clamp_to_bounds(out, bounds_);
  }

  // s of the step for the scalar variants, from a (mean) Euclidean distance r.
  double scalar_scale(double r) const {
    switch (p_.step) {
      case AmfaStep::kLiteral:
        return r;
      case AmfaStep::kRootD:
        return r / std::sqrt(static_cast<double>(dim_));
      case AmfaStep::kFixed:
        return 1.0;
      case AmfaStep::kPerCoordinate:
        break;
    }
    return 1.0;
  }

  // Candidate `out` = random walk of firefly i (nobody brighter): α(t)·s·ε with s the mean, over
  // the other fireflies, of the distance the step variant uses (per coordinate, or Euclidean).
  void random_walk(std::size_t i, const double* xi, double* out) {
    const std::size_t m = pop_.size;
    const double inv_others = 1.0 / static_cast<double>(m - 1);
    if (p_.step == AmfaStep::kPerCoordinate) {
      std::fill(scale_.begin(), scale_.end(), 0.0);
      for (std::size_t k = 0; k < m; ++k) {
        if (k == i) continue;
        const double* xk = other(k);
        for (std::size_t d = 0; d < dim_; ++d) scale_[d] += std::fabs(xk[d] - xi[d]);
      }
      for (std::size_t d = 0; d < dim_; ++d) scale_[d] *= inv_others;
    } else if (p_.step_by_range) {
      scale_ = width_;
    } else {
      double s = 1.0;
      if (p_.step != AmfaStep::kFixed) {
        double mean_r = 0.0;
        for (std::size_t k = 0; k < m; ++k) {
          if (k == i) continue;
          const double* xk = other(k);
          double r2 = 0.0;
          for (std::size_t d = 0; d < dim_; ++d) r2 += (xk[d] - xi[d]) * (xk[d] - xi[d]);
          mean_r += std::sqrt(r2);
        }
        s = scalar_scale(mean_r * inv_others);
      }
      std::fill(scale_.begin(), scale_.end(), s);
    }
    detail::fill_centered_noise(rng_, eps_.data(), dim_);
    for (std::size_t d = 0; d < dim_; ++d) out[d] = xi[d] + alpha_ * scale_[d] * eps_[d];
    detail::clamp_to_bounds(out, bounds_);
  }

  // Evaluates the candidate in cand_ for firefly i against cost `reference`; keeps it under the
  // acceptance rule. Returns false when the budget is spent.
  bool try_candidate(std::size_t i, double reference) {
    if (ev_.exhausted()) return false;
    const double f = detail::evaluate_point(ev_, cand_.data(), dim_, p_.keep_repaired, scratch_);
    if (!p_.autonomous_flight || f < reference) {
      std::copy_n(cand_.data(), dim_, pop_.row(i));
      pop_.value[i] = f;
    }
    return true;
  }

  bool update_firefly(std::size_t i) {
    const std::size_t m = pop_.size;
    double* xi = pop_.row(i);
    if (p_.evaluation == FireflyEvaluation::kEachMove) {
      bool has_brighter = false;
      for (std::size_t j = 0; j < m; ++j) {
        if (j == i || !(other_value(j) < pop_.value[i])) continue;
        has_brighter = true;
        move_towards(xi, other(j), cand_.data());
        if (!try_candidate(i, pop_.value[i])) return false;
      }
      if (has_brighter || (i == 0 && p_.brightest == BrightestMove::kStay)) return true;
      random_walk(i, xi, cand_.data());
      return try_candidate(i, pop_.value[i]);
    }
    // kEachSweep: chain the moves, evaluate once, compare with the cost before the sweep.
    const double before = pop_.value[i];
    std::copy_n(xi, dim_, start_.data());
    bool has_brighter = false;
    std::copy_n(xi, dim_, cand_.data());
    for (std::size_t j = 0; j < m; ++j) {
      if (j == i || !(other_value(j) < before)) continue;
      has_brighter = true;
      move_towards(cand_.data(), other(j), cand_.data());
    }
    if (!has_brighter) {
      if (i == 0 && p_.brightest == BrightestMove::kStay) return true;
      random_walk(i, start_.data(), cand_.data());
    }
    return try_candidate(i, before);
  }

  const FireflyParams& p_;
  const Bounds& bounds_;
  Evaluator& ev_;
  Rng& rng_;
  std::size_t dim_;
  Population pop_;
  double gamma_ = 0.0, alpha_ = 0.0;
  std::vector<double> inv_width2_, width_, diff_, eps_, cand_, start_, scale_, sorted_x_,
      sorted_value_, scratch_, snapshot_x_, snapshot_value_;
  std::vector<std::size_t> order_;
};

RunResult run_firefly(const FireflyParams& p, int population, const Problem& problem,
                      const RunSettings& settings, Rng& rng) {
  detail::check_settings(settings);
  Evaluator ev(problem, settings.max_evaluations, settings.use_improve);
  FireflyRun run(p, problem, ev, rng);
  run.run(static_cast<std::size_t>(population));
  return detail::make_result(ev);
}

}  // namespace

RunResult FaOptimizer::minimize(const Problem& problem, const RunSettings& settings,
                                Rng& rng) const {
  const FireflyParams p{.beta0 = options_.beta0,
                        .gamma_begin = options_.gamma,
                        .gamma_end = options_.gamma,
                        .alpha_begin = options_.alpha,
                        .alpha_end = options_.alpha,
                        .step = AmfaStep::kFixed,
                        .attraction = AttractionSign::kTowards,
                        .distance = options_.distance,
                        .autonomous_flight = false,
                        .brightest = BrightestMove::kRandomWalk,
                        .evaluation = options_.evaluation,
                        .keep_repaired = true,
                        .jacobi = false,
                        .step_by_range = options_.step == FaStep::kRange};
  return run_firefly(p, population_, problem, settings, rng);
}

RunResult AmfaOptimizer::minimize(const Problem& problem, const RunSettings& settings,
                                  Rng& rng) const {
  const FireflyParams p{.beta0 = options_.beta0,
                        .gamma_begin = options_.gamma_begin,
                        .gamma_end = options_.gamma_end,
                        .alpha_begin = options_.alpha_begin,
                        .alpha_end = options_.alpha_end,
                        .step = options_.step,
                        .attraction = options_.attraction,
                        .distance = options_.distance,
                        .autonomous_flight = options_.autonomous_flight,
                        .brightest = options_.brightest,
                        .evaluation = options_.evaluation,
                        .keep_repaired = options_.repair == RepairMemory::kLamarckian,
                        .jacobi = options_.update == AmfaUpdate::kJacobi,
                        .step_by_range = false};
  return run_firefly(p, population_, problem, settings, rng);
}

}  // namespace auvplan::optim
