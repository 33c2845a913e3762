// SPDX-License-Identifier: MIT
#include "stats/profiles.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace auvplan::stats {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The step curve of F(t) = |{v ≤ t}| / n over the finite values of `values` (n = all values).
StepCurve cumulative_steps(std::vector<double> values) {
  const auto n = static_cast<double>(values.size());
  std::sort(values.begin(), values.end());
  StepCurve c;
  for (std::size_t i = 0; i < values.size() && std::isfinite(values[i]);) {
    std::size_t j = i + 1;
    while (j < values.size() && values[j] == values[i]) ++j;
    c.x.push_back(values[i]);
    c.y.push_back(static_cast<double>(j) / n);
    i = j;
  }
  return c;
}

}  // namespace

double StepCurve::at(double t) const {
  const auto it = std::upper_bound(x.begin(), x.end(), t);
  if (it == x.begin()) return start;
  return y[static_cast<std::size_t>(it - x.begin()) - 1];
}

std::vector<std::vector<double>> performance_ratios(const std::vector<std::vector<double>>& costs) {
  std::vector<std::vector<double>> ratios;
  if (costs.empty()) return ratios;
  const std::size_t solvers = costs.front().size();
  if (solvers == 0) throw std::invalid_argument("performance_ratios: no solvers");
  for (std::size_t p = 0; p < costs.size(); ++p) {
    const std::vector<double>& row = costs[p];
    if (row.size() != solvers) {
      throw std::invalid_argument(fmt::format(
          "performance_ratios: problem {} has {} costs, problem 0 has {}", p, row.size(), solvers));
    }
    for (const double c : row) {
      if (!(c > 0.0)) {
        throw std::invalid_argument(fmt::format(
            "performance_ratios: costs must be > 0 (+inf for a failure), got {} on problem {}", c,
            p));
      }
    }
    const double best = *std::min_element(row.begin(), row.end());
    std::vector<double> r;
    r.reserve(row.size());
    for (const double c : row) r.push_back(std::isinf(best) ? kInf : c / best);
    ratios.push_back(std::move(r));
  }
  return ratios;
}

std::vector<StepCurve> performance_profiles(const std::vector<std::vector<double>>& costs) {
  if (costs.empty()) throw std::invalid_argument("performance_profiles: no problems");
  const auto ratios = performance_ratios(costs);
  std::vector<StepCurve> out;
  for (std::size_t s = 0; s < ratios.front().size(); ++s) {
    std::vector<double> column;
    column.reserve(ratios.size());
    for (const auto& row : ratios) column.push_back(row[s]);
    out.push_back(cumulative_steps(std::move(column)));
  }
  return out;
}

StepCurve ecdf(std::span<const double> values) {
  if (values.empty()) throw std::invalid_argument("ecdf: no values");
  for (const double v : values) {
    if (std::isnan(v)) throw std::invalid_argument("ecdf: NaN among the values");
  }
  return cumulative_steps(std::vector<double>(values.begin(), values.end()));
}

}  // namespace auvplan::stats
