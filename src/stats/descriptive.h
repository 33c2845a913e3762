// SPDX-License-Identifier: MIT
// Ranks, ties and quantiles: the building blocks of the rank tests and summaries in this module.
// Values may be +inf (a failed run counts as worse than any finite result); NaN is rejected.
#pragma once

#include <span>
#include <vector>

namespace auvplan::stats {

/// Ranks 1..n of `values` in ascending order, tied values sharing the mean of the ranks they
/// span (fractional ranking, as scipy.stats.rankdata(method="average")): {3, 1, 3} gives
/// {2.5, 1, 2.5}. +inf values tie with each other. Throws std::invalid_argument for a NaN.
std::vector<double> average_ranks(std::span<const double> values);

/// Σ (t³ − t) over the groups of t tied values (0 without ties): the tie term of the Mann–Whitney
/// and Friedman variance corrections. Throws std::invalid_argument for a NaN.
double tie_term(std::span<const double> values);

/// The q-quantile of `values` by linear interpolation between order statistics (Hyndman & Fan
/// type 7, numpy's and R's default): position q·(n − 1) of the sorted values. +inf values are
/// allowed: a quantile that falls on or interpolates towards one is +inf. Precondition:
/// q in [0, 1]. Throws std::invalid_argument for no values, a NaN or q outside [0, 1].
double quantile(std::span<const double> values, double q);

/// quantile(values, 0.5).
double median_of(std::span<const double> values);

}  // namespace auvplan::stats
