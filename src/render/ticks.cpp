// SPDX-License-Identifier: MIT
#include "render/ticks.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace auvplan::render {
namespace {

constexpr const char* kMinus = "\u2212";

std::string superscript(int n) {
  static const char* const kDigits[] = {"\u2070", "\u00B9", "\u00B2", "\u00B3", "\u2074",
                                        "\u2075", "\u2076", "\u2077", "\u2078", "\u2079"};
  std::string out = n < 0 ? "\u207B" : "";
  const std::string digits = std::to_string(std::abs(n));
  for (char c : digits) out += kDigits[c - '0'];
  return out;
}

}  // namespace

double nice_step(double raw) {
  if (!(raw > 0.0) || !std::isfinite(raw)) {
    throw std::invalid_argument(
        fmt::format("nice_step needs a positive finite value, got {}", raw));
  }
  const double exponent = std::floor(std::log10(raw));
  const double base = std::pow(10.0, exponent);
  const double f = raw / base;
  // Tolerance so that exact 1, 2, 5 are not bumped by rounding in log10/pow.
  const double nice = f <= 1.0 + 1e-9 ? 1.0 : f <= 2.0 + 1e-9 ? 2.0 : f <= 5.0 + 1e-9 ? 5.0 : 10.0;
  return nice * base;
}

double linear_tick_step(double lo, double hi, int target_count) {
  double span = std::abs(hi - lo);
  if (!(span > 0.0)) span = std::max(std::abs(lo), 1.0);
  const double n = std::max(1, target_count - 1);
  // The smaller of the two nice steps around span / n unless it gives more than n + 3
  // intervals, so axes do not end up with only three ticks (label fitting thins later).
  const double up = nice_step(span / n);
  const double mant = up / std::pow(10.0, std::floor(std::log10(up) + 1e-12));
  const double down = mant < 1.5 ? up * 0.5 : mant < 3.0 ? up * 0.5 : up * 0.4;
  return span / down <= n + 3.0 + 1e-9 ? down : up;
}

std::pair<double, double> nice_bounds(double lo, double hi, int target_count) {
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo <= std::abs(hi) * 1e-12 || hi == lo) {
    const double pad = lo == 0.0 ? 1.0 : std::abs(lo) * 0.1;
    lo -= pad;
    hi += pad;
  }
  const double step = linear_tick_step(lo, hi, target_count);
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
}

std::string format_power_of_ten(int exponent) { return "10" + superscript(exponent); }

std::string format_number(double value, double step) {
  if (std::abs(value) <= std::abs(step) * 1e-9) return "0";
  if (std::abs(value) >= 1e6) {
    const int e = static_cast<int>(std::floor(std::log10(std::abs(value)) + 1e-12));
    const double mant = value / std::pow(10.0, e);
    const double mstep = step / std::pow(10.0, e);
    const int dec = std::clamp(static_cast<int>(-std::floor(std::log10(mstep) + 1e-9)), 0, 6);
    std::string m = fmt::format("{:.{}f}", std::abs(mant), dec);
    if (m == "1") return std::string(value < 0 ? kMinus : "") + format_power_of_ten(e);
    return std::string(value < 0 ? kMinus : "") + m + "\u00D7" + format_power_of_ten(e);
  }
  const int decimals =
      std::clamp(static_cast<int>(-std::floor(std::log10(std::abs(step)) + 1e-9)), 0, 12);
  std::string s = fmt::format("{:.{}f}", std::abs(value), decimals);
  return value < 0 ? kMinus + s : s;
}

std::vector<Tick> linear_ticks(double lo, double hi, int target_count) {
  if (!(lo < hi))
    throw std::invalid_argument(fmt::format("linear_ticks needs lo < hi, got [{}, {}]", lo, hi));
  const double step = linear_tick_step(lo, hi, target_count);
  const double tol = step * 1e-6;
  std::vector<Tick> ticks;
  const double k0 = std::ceil((lo - tol) / step);
  for (double k = k0;; k += 1.0) {
    const double v = k * step;
    if (v > hi + tol) break;
    ticks.push_back({v, format_number(v, step), true});
    if (ticks.size() > 1000) break;
  }
  return ticks;
}

std::vector<Tick> log_ticks(double lo, double hi, int max_major) {
  if (!(lo > 0.0 && lo < hi)) {
    throw std::invalid_argument(fmt::format("log_ticks needs 0 < lo < hi, got [{}, {}]", lo, hi));
  }
  const double llo = std::log10(lo), lhi = std::log10(hi);
  const int e0 = static_cast<int>(std::ceil(llo - 1e-9));
  const int e1 = static_cast<int>(std::floor(lhi + 1e-9));
  const int decades = std::max(1, e1 - e0);
  const int stride = std::max(
      1, static_cast<int>(std::ceil(static_cast<double>(decades) / std::max(1, max_major - 1))));
  std::vector<Tick> ticks;
  const bool few = lhi - llo < 2.0 + 1e-9;
  const int first = static_cast<int>(std::floor(llo));
  for (int e = first; e <= e1 + 1; ++e) {
    const double p = std::pow(10.0, e);
    if (p >= lo * (1 - 1e-9) && p <= hi * (1 + 1e-9)) {
      // Strides count from 10⁰ so the labelled decades do not shift with the range.
      const bool labelled = ((e % stride) + stride) % stride == 0;
      ticks.push_back({p, labelled ? format_power_of_ten(e) : std::string(), labelled});
    }
    if (lhi - llo < 6.0) {
      for (int m = 2; m <= 9; ++m) {
        const double v = m * p;
        if (v < lo * (1 - 1e-9) || v > hi * (1 + 1e-9)) continue;
        std::string label;
        if (few && (m == 2 || m == 5)) label = format_number(v, p);
        ticks.push_back({v, label, false});
      }
    }
  }
  std::sort(ticks.begin(), ticks.end(),
            [](const Tick& a, const Tick& b) { return a.value < b.value; });
  return ticks;
}

std::vector<std::size_t> thin_labels(std::span<const std::pair<double, double>> extents,
                                     double min_gap_px) {
  const std::size_t n = extents.size();
  for (std::size_t stride = 1; stride <= std::max<std::size_t>(n, 1); ++stride) {
    // Try each phase; prefer the one that keeps the first label.
    for (std::size_t phase = 0; phase < stride; ++phase) {
      std::vector<std::size_t> kept;
      for (std::size_t i = phase; i < n; i += stride) kept.push_back(i);
      bool ok = true;
      for (std::size_t k = 1; k < kept.size() && ok; ++k) {
        const auto& a = extents[kept[k - 1]];
        const auto& b = extents[kept[k]];
        const double lo_a = std::min(a.first, a.second), hi_a = std::max(a.first, a.second);
        const double lo_b = std::min(b.first, b.second), hi_b = std::max(b.first, b.second);
        const double separation = lo_b >= lo_a ? lo_b - hi_a : lo_a - hi_b;
        ok = separation >= min_gap_px;
      }
      if (ok) return kept;
    }
  }
  return n > 0 ? std::vector<std::size_t>{0} : std::vector<std::size_t>{};
}

}  // namespace auvplan::render
