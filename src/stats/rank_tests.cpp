// SPDX-License-Identifier: MIT
#include "stats/rank_tests.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "stats/descriptive.h"
#include "stats/distributions.h"

namespace auvplan::stats {
namespace {

void require_samples(std::span<const double> x, std::span<const double> y, const char* what) {
  if (x.empty() || y.empty()) {
    throw std::invalid_argument(fmt::format(
        "{}: both samples need at least one value, got {} and {}", what, x.size(), y.size()));
  }
}

// u1 of x against y from the average ranks of the pooled sample.
double u_statistic(std::span<const double> x, std::span<const double> y) {
  std::vector<double> pooled(x.begin(), x.end());
  pooled.insert(pooled.end(), y.begin(), y.end());
  const std::vector<double> ranks = average_ranks(pooled);
  const double r1 =
      std::accumulate(ranks.begin(), ranks.begin() + static_cast<long>(x.size()), 0.0);
  const auto n1 = static_cast<double>(x.size());
  return r1 - n1 * (n1 + 1.0) / 2.0;
}

}  // namespace

std::string_view to_string(MwuMethod method) {
  switch (method) {
    case MwuMethod::kAuto:
      return "auto";
    case MwuMethod::kExact:
      return "exact";
    case MwuMethod::kAsymptotic:
      return "asymptotic";
  }
  return "unknown";
}

double mann_whitney_exact_sf(int n1, int n2, double u) {
  if (n1 < 1 || n2 < 1) {
    throw std::invalid_argument(
        fmt::format("mann_whitney_exact_sf needs n1, n2 >= 1, got {} and {}", n1, n2));
  }
  // Coefficients of the Gaussian binomial [n1 + n2 choose n1](q) = Π_{i=1..n1} (1 − q^{n2+i}) /
  // (1 − q^i): c[k] counts the arrangements with U = k.
  const auto m = static_cast<std::size_t>(n1) * static_cast<std::size_t>(n2);
  std::vector<double> c(m + 1, 0.0);
  c[0] = 1.0;
  // Every partial product is itself a polynomial (a Gaussian binomial), and both steps below
  // read only lower coefficients, so cutting the array at degree m loses nothing.
  for (int i = 1; i <= n1; ++i) {
    const auto up = static_cast<std::size_t>(n2) + static_cast<std::size_t>(i);
    const auto down = static_cast<std::size_t>(i);
    // Multiply by (1 − q^up), highest coefficients first.
    for (std::size_t k = m; k >= up && k <= m; --k) c[k] -= c[k - up];
    // Divide by (1 − q^down): a running sum with stride `down`.
    for (std::size_t k = down; k <= m; ++k) c[k] += c[k - down];
  }
  const double total = std::accumulate(c.begin(), c.end(), 0.0);
  if (u <= 0.0) return 1.0;
  const auto from = static_cast<std::size_t>(std::ceil(u));
  if (from > m) return 0.0;
  const double tail = std::accumulate(c.begin() + static_cast<long>(from), c.end(), 0.0);
  return tail / total;
}

MannWhitneyResult mann_whitney_u(std::span<const double> x, std::span<const double> y,
                                 MwuMethod method) {
  require_samples(x, y, "mann_whitney_u");
  MannWhitneyResult r;
  const auto n1 = static_cast<double>(x.size()), n2 = static_cast<double>(y.size());
  r.u1 = u_statistic(x, y);
  r.u2 = n1 * n2 - r.u1;
  std::vector<double> pooled(x.begin(), x.end());
  pooled.insert(pooled.end(), y.begin(), y.end());
  const double ties = tie_term(pooled);
  if (method == MwuMethod::kAuto) {
    method = std::min(x.size(), y.size()) <= 8 && ties == 0.0 ? MwuMethod::kExact
                                                              : MwuMethod::kAsymptotic;
  }
  r.method = method;
  const double u = std::max(r.u1, r.u2);
  if (method == MwuMethod::kExact) {
    r.p_value = std::min(1.0, 2.0 * mann_whitney_exact_sf(static_cast<int>(x.size()),
                                                          static_cast<int>(y.size()), u));
    return r;
  }
  const double n = n1 + n2;
  const double variance = n1 * n2 / 12.0 * ((n + 1.0) - ties / (n * (n - 1.0)));
  if (!(variance > 0.0)) {
    r.p_value = 1.0;
    return r;
  }
  r.z = (u - n1 * n2 / 2.0 - 0.5) / std::sqrt(variance);
  r.p_value = std::min(1.0, 2.0 * normal_sf(r.z));
  return r;
}

double vargha_delaney_a(std::span<const double> x, std::span<const double> y) {
  require_samples(x, y, "vargha_delaney_a");
  return u_statistic(x, y) / (static_cast<double>(x.size()) * static_cast<double>(y.size()));
}

std::vector<double> holm_adjust(std::span<const double> p) {
  for (const double v : p) {
    if (!(v >= 0.0 && v <= 1.0)) {
      throw std::invalid_argument(
          fmt::format("holm_adjust: p-values must be in [0, 1], got {}", v));
    }
  }
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> out(m);
  double running = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    const double adjusted = std::min(1.0, static_cast<double>(m - i) * p[order[i]]);
    running = std::max(running, adjusted);
    out[order[i]] = running;
  }
  return out;
}

}  // namespace auvplan::stats
