// SPDX-License-Identifier: MIT
#include "stats/friedman.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "stats/descriptive.h"
#include "stats/distributions.h"

namespace auvplan::stats {

FriedmanResult friedman(const std::vector<std::vector<double>>& scores, bool correct_ties) {
  if (scores.empty()) throw std::invalid_argument("friedman: no problems");
  const std::size_t k = scores.front().size();
  if (k < 2) {
    throw std::invalid_argument(fmt::format("friedman: needs at least 2 algorithms, got {}", k));
  }
  FriedmanResult r;
  r.blocks = static_cast<int>(scores.size());
  r.treatments = static_cast<int>(k);
  std::vector<double> rank_sums(k, 0.0);
  double ties = 0.0;
  for (std::size_t b = 0; b < scores.size(); ++b) {
    if (scores[b].size() != k) {
      throw std::invalid_argument(fmt::format(
          "friedman: problem {} has {} scores, problem 0 has {}", b, scores[b].size(), k));
    }
    const std::vector<double> ranks = average_ranks(scores[b]);
    for (std::size_t j = 0; j < k; ++j) rank_sums[j] += ranks[j];
    ties += tie_term(scores[b]);
  }
  const auto n = static_cast<double>(scores.size()), kk = static_cast<double>(k);
  for (const double s : rank_sums) r.mean_ranks.push_back(s / n);
  const double sum_sq =
      std::inner_product(rank_sums.begin(), rank_sums.end(), rank_sums.begin(), 0.0);
  const double numerator = 12.0 / (n * kk * (kk + 1.0)) * sum_sq - 3.0 * n * (kk + 1.0);
  double denominator = 1.0 - ties / (n * kk * (kk * kk - 1.0));
  if (!(denominator > 0.0)) return r;  // every problem ties every algorithm: nothing to test
  if (!correct_ties) denominator = 1.0;
  // Rounding can leave a tiny negative statistic for identical mean ranks.
  r.chi_square = std::max(0.0, numerator / denominator);
  r.p_value = chi_square_sf(r.chi_square, kk - 1.0);
  const double f_denominator = n * (kk - 1.0) - r.chi_square;
  if (n < 2.0) {
    r.iman_davenport_f = 0.0;  // (N − 1) = 0 degrees of freedom: no F test
    r.f_p_value = 1.0;
  } else if (f_denominator <= 0.0) {
    r.iman_davenport_f = std::numeric_limits<double>::infinity();
    r.f_p_value = 0.0;
  } else {
    r.iman_davenport_f = (n - 1.0) * r.chi_square / f_denominator;
    r.f_p_value = f_sf(r.iman_davenport_f, kk - 1.0, (kk - 1.0) * (n - 1.0));
  }
  return r;
}

double nemenyi_critical_difference(int k, int n, double alpha) {
  // Demšar 2006, Table 5(a): q_α for k = 2..10 (Studentized range statistic / √2).
  static constexpr double kQ05[] = {1.960, 2.343, 2.569, 2.728, 2.850, 2.949, 3.031, 3.102, 3.164};
  static constexpr double kQ10[] = {1.645, 2.052, 2.291, 2.459, 2.589, 2.693, 2.780, 2.855, 2.920};
  if (k < 2 || k > 10) {
    throw std::invalid_argument(fmt::format(
        "nemenyi_critical_difference: k must be in [2, 10] (Demšar's table), got {}", k));
  }
  if (n < 1) {
    throw std::invalid_argument(
        fmt::format("nemenyi_critical_difference: N must be >= 1, got {}", n));
  }
  const double* q = nullptr;
  if (alpha == 0.05) {
    q = kQ05;
  } else if (alpha == 0.10) {
    q = kQ10;
  } else {
    throw std::invalid_argument(
        fmt::format("nemenyi_critical_difference: alpha must be 0.05 or 0.10, got {}", alpha));
  }
  const double kk = k;
  return q[k - 2] * std::sqrt(kk * (kk + 1.0) / (6.0 * n));
}

std::vector<std::vector<int>> critical_difference_groups(const std::vector<double>& mean_ranks,
                                                         double cd) {
  std::vector<int> order(mean_ranks.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return mean_ranks[a] < mean_ranks[b]; });
  std::vector<std::vector<int>> groups;
  std::size_t last_end = 0;  // a group must reach beyond the previous one to be maximal
  for (std::size_t i = 0; i < order.size(); ++i) {
    std::size_t j = i;
    while (j + 1 < order.size() && mean_ranks[order[j + 1]] - mean_ranks[order[i]] < cd) ++j;
    if (j > i && j + 1 > last_end) {
      groups.emplace_back(order.begin() + static_cast<long>(i),
                          order.begin() + static_cast<long>(j + 1));
      last_end = j + 1;
    }
  }
  return groups;
}

}  // namespace auvplan::stats
