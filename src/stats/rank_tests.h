// SPDX-License-Identifier: MIT
// Comparing two samples of run results without assuming a distribution: the Mann–Whitney U test,
// the Vargha–Delaney A effect size, and Holm's correction for testing many pairs at once. The
// conventions follow scipy.stats.mannwhitneyu (two-sided) and statsmodels' multipletests("holm"),
// so a user can check any value in either.
#pragma once

#include <span>
#include <string_view>
#include <vector>

namespace auvplan::stats {

/// How mann_whitney_u() computes the p-value.
enum class MwuMethod {
  kAuto,        // kExact when the smaller sample has at most 8 values and there are no ties,
                // else kAsymptotic (scipy's rule)
  kExact,       // the exact null distribution of U (ties are not accounted for)
  kAsymptotic,  // normal approximation with tie correction and continuity correction
};

/// Stable lowercase id: "auto", "exact", "asymptotic".
std::string_view to_string(MwuMethod method);

/// Result of mann_whitney_u().
struct MannWhitneyResult {
  double u1 = 0.0;       // U of x: pairs (x_i, y_j) with x_i > y_j, a tie counting ½
  double u2 = 0.0;       // U of y: n_x·n_y − u1
  double z = 0.0;        // the normal deviate (kAsymptotic; 0 for kExact)
  double p_value = 1.0;  // two-sided, in [0, 1]
  MwuMethod method = MwuMethod::kAsymptotic;  // the method used (never kAuto)
};

/// The two-sided Mann–Whitney U test (Wilcoxon rank-sum) of H0: x and y come from the same
/// distribution, against a shift either way. U is computed from average ranks (ties share
/// ranks; +inf values tie with each other). kExact: p = min(1, 2·P(U ≥ max(u1, u2))) under the
/// exact null distribution (Mann & Whitney 1947). kAsymptotic: z = (max(u1, u2) − n_x·n_y/2 − ½)
/// / σ with σ² = n_x·n_y/12 · ((n + 1) − Σ(t³ − t)/(n(n − 1))), p = min(1, 2·P(Z > z)); when σ is
/// 0 (every value tied) p = 1. Throws std::invalid_argument for an empty sample or a NaN.
MannWhitneyResult mann_whitney_u(std::span<const double> x, std::span<const double> y,
                                 MwuMethod method = MwuMethod::kAuto);

/// P(U ≥ u) under the exact null distribution of the Mann–Whitney U of samples of sizes n1 and
/// n2 without ties (the number of partitions of U into at most n1 parts of at most n2, over
/// C(n1 + n2, n1)). Exact for counts below 2^53 (n1 + n2 up to about 55), correct to double
/// rounding beyond. Preconditions: n1, n2 >= 1.
double mann_whitney_exact_sf(int n1, int n2, double u);

/// The Vargha–Delaney A measure of stochastic superiority (Vargha & Delaney 2000): the
/// probability that a value drawn from x is larger than one drawn from y, a tie counting ½,
/// i.e. u1/(n_x·n_y). 0.5 = no difference; Vargha and Delaney call |A − 0.5| of 0.06, 0.14 and
/// 0.21 small, medium and large. Throws std::invalid_argument for an empty sample or a NaN.
double vargha_delaney_a(std::span<const double> x, std::span<const double> y);

/// Holm's step-down adjustment (Holm 1979) of `p` (each in [0, 1]), returned in the input order:
/// with p sorted ascending, p_(i) becomes max_{j ≤ i} min(1, (m − j + 1)·p_(j)). Rejecting where
/// the adjusted value is below α controls the family-wise error rate at α. Throws
/// std::invalid_argument for a value outside [0, 1] or NaN.
std::vector<double> holm_adjust(std::span<const double> p);

}  // namespace auvplan::stats
