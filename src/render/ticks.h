// SPDX-License-Identifier: MIT
#pragma once

#include <span>
#include <string>
#include <utility>
#include <vector>

namespace auvplan::render {

enum class AxisScale { kLinear, kLog10 };

/// A tick on an axis: its data value, its label (empty = unlabelled) and whether it is major.
struct Tick {
  double value = 0.0;
  std::string label{};
  bool major = true;
};

/// The smallest "nice" number 1, 2 or 5 × 10^k that is >= raw. Precondition: raw > 0, finite.
double nice_step(double raw);

/// Step of about `target_count` nice ticks over [lo, hi].
double linear_tick_step(double lo, double hi, int target_count);

/// [lo, hi] widened to multiples of linear_tick_step (a degenerate range is widened first).
std::pair<double, double> nice_bounds(double lo, double hi, int target_count);

/// Major ticks k·step inside [lo, hi] (inclusive, with a small tolerance), labelled with
/// format_number(value, step). Precondition: lo < hi.
std::vector<Tick> linear_ticks(double lo, double hi, int target_count);

/// Ticks of a log10 axis over [lo, hi] (0 < lo < hi): majors at powers of ten (every n-th decade
/// so there are at most `max_major`), labelled "10ⁿ"; minors at 2…9 × 10ⁿ when there are fewer than
/// 6 decades. Spans under two decades also label 2× and 5× with plain numbers.
std::vector<Tick> log_ticks(double lo, double hi, int max_major);

/// A tick label: as many decimals as `step` needs, U+2212 for minus, "0" for values within
/// step·1e-9 of zero; values of magnitude >= 1e6 as "1.5×10⁶".
std::string format_number(double value, double step);

/// "10" followed by the exponent in superscript digits, e.g. "10⁻³".
std::string format_power_of_ten(int exponent);

/// Indices of labels to keep so that no two kept labels overlap: `extents` are the labels'
/// [start, end] along the axis in pixels, in axis order; labels are kept at a regular stride
/// (every 1st, 2nd, 3rd …) and kept ones are at least `min_gap_px` apart.
std::vector<std::size_t> thin_labels(std::span<const std::pair<double, double>> extents,
                                     double min_gap_px);

}  // namespace auvplan::render
