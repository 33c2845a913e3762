// SPDX-License-Identifier: MIT
// Curves that summarise many runs at once: Dolan–Moré performance profiles (Dolan & Moré 2002,
// "Benchmarking optimization software with performance profiles", Math. Program. 91:201–213)
// and empirical cumulative distribution functions.
#pragma once

#include <span>
#include <vector>

namespace auvplan::stats {

/// A right-continuous step function: y[i] holds on [x[i], x[i + 1]), x ascending; before x[0]
/// the value is `start`.
struct StepCurve {
  std::vector<double> x;
  std::vector<double> y;
  double start = 0.0;
  /// The value at `t`.
  double at(double t) const;
};

/// Performance ratios r[p][s] = t[p][s] / min_s t[p][s] of `costs` (costs[p][s]: solver s on
/// problem p, > 0, +inf for a failure). A problem every solver failed gives +inf for all.
/// Throws std::invalid_argument for rows of different lengths, no solvers, or a cost that is not
/// > 0 (NaN included).
std::vector<std::vector<double>> performance_ratios(const std::vector<std::vector<double>>& costs);

/// The Dolan–Moré performance profile of every solver: ρ_s(τ) = |{p : r[p][s] ≤ τ}| / n_p for
/// τ >= 1, as a step curve per solver that starts at 0 and rises at each of its finite ratios
/// (ρ_s(1) is the share of problems it solved best, ties included; its limit for large τ is the
/// share it solved at all). Throws as performance_ratios(), or for no problems.
std::vector<StepCurve> performance_profiles(const std::vector<std::vector<double>>& costs);

/// The empirical CDF of `values` over all of them: F(t) = |{i : v_i ≤ t}| / n, as a step curve
/// rising at each distinct finite value; +inf values (failures) count in n but never in the
/// numerator, so the curve ends at the share of finite values. Throws std::invalid_argument for
/// no values or a NaN.
StepCurve ecdf(std::span<const double> values);

}  // namespace auvplan::stats
