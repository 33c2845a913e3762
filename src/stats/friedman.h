// SPDX-License-Identifier: MIT
// Comparing several algorithms over a set of problems (Demšar 2006, "Statistical comparisons of
// classifiers over multiple data sets", JMLR 7:1–30): the Friedman test on ranks within each
// problem, the Iman–Davenport F form of it, and the Nemenyi critical difference for the mean
// ranks — the numbers behind a critical-difference diagram.
#pragma once

#include <vector>

namespace auvplan::stats {

/// Result of friedman().
struct FriedmanResult {
  int blocks = 0;                  // N: problems (rows of the score table)
  int treatments = 0;              // k: algorithms (columns)
  std::vector<double> mean_ranks;  // R̄_j per algorithm, rank 1 = lowest score in a problem
  double chi_square = 0.0;         // Friedman's χ²_F, tie-corrected
  double p_value = 1.0;            // P(χ²_{k−1} > χ²_F)
  double iman_davenport_f = 0.0;  // F_F = (N − 1)χ²_F / (N(k − 1) − χ²_F); +inf when every
                                  // problem ranks the algorithms the same way
  double f_p_value = 1.0;  // P(F_{k−1, (k−1)(N−1)} > F_F)
};

/// The Friedman test of `scores` (scores[b][j]: algorithm j on problem b, lower = better; +inf
/// allowed, NaN not): ranks within each problem with ties averaged, the mean ranks, and
/// χ²_F = (12/(N k (k+1)) Σ R_j² − 3N(k + 1)) / (1 − Σ_b Σ(t³ − t)/(N k (k² − 1))) with R_j the
/// rank sums (as scipy.stats.friedmanchisquare); with `correct_ties` false the denominator is 1,
/// which is Demšar's 12N/(k(k+1)) [Σ R̄_j² − k(k+1)²/4]. When every score of every problem ties,
/// χ²_F is 0 and both p-values 1. Throws std::invalid_argument for fewer than 2 algorithms, no
/// problems, rows of different lengths, or a NaN.
FriedmanResult friedman(const std::vector<std::vector<double>>& scores, bool correct_ties = true);

/// The Nemenyi critical difference CD = q_α·√(k(k + 1)/(6N)) for k algorithms (2..10) over N
/// problems (>= 1) at α = 0.05 or 0.10, with q_α the Studentized range statistic divided by √2
/// (Demšar 2006, Table 5(a)). Two algorithms whose mean ranks differ by at least CD perform
/// differently at level α. Throws std::invalid_argument for k outside [2, 10], N < 1 or another
/// α.
double nemenyi_critical_difference(int k, int n, double alpha = 0.05);

/// The groups a critical-difference diagram joins with a bar: maximal sets of algorithms (as
/// indices into `mean_ranks`, sorted by mean rank) whose mean ranks all lie within `cd` of each
/// other (strictly less than cd apart), each a run of consecutive algorithms in rank order;
/// groups of one are left out. Ordered by their best mean rank. Precondition: cd >= 0.
std::vector<std::vector<int>> critical_difference_groups(const std::vector<double>& mean_ranks,
                                                         double cd);

}  // namespace auvplan::stats
