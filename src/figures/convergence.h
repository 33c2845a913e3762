// SPDX-License-Identifier: MIT
// Convergence figures: best cost against evaluations on a log axis, one line per algorithm (the
// median over runs with the interquartile band), for the path planner and the benchmark functions
// (the paper's Figures 5–16).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "figures/spec.h"
#include "optim/evaluator.h"
#include "render/canvas.h"
#include "render/chart.h"

namespace auvplan::figures {

/// The runs of one algorithm.
struct ConvergenceSeries {
  std::string label;  // legend text ("AMFA")
  render::Color color;
  /// One best-so-far trace per run: (evaluations, best) with evaluations increasing. A trace is a
  /// step function: its value holds until the next point.
  std::vector<std::vector<optim::TracePoint>> runs;
  /// Evaluations each run used (the line is extended to the largest); 0 = the last trace point.
  std::uint64_t end_evaluations = 0;
  std::vector<double> dash{};  // the series' dash pattern (theme units); empty = solid
};

/// Median and quartiles of several step-function traces at the evaluation counts where any of
/// them changes (all of them when there are at most `max_points`, else `max_points` counts spread
/// evenly from the first to the last). A run counts from its first trace point on.
struct ConvergenceStatistics {
  std::vector<double> evaluations{};
  std::vector<double> median{};
  std::vector<double> lower_quartile{};  // 25th percentile (linear interpolation between ranks)
  std::vector<double> upper_quartile{};  // 75th percentile
  std::size_t runs = 0;
};

/// Computes ConvergenceStatistics of `series` (see there). Empty runs are ignored.
ConvergenceStatistics convergence_statistics(const ConvergenceSeries& series,
                                             std::size_t max_points = 1000);

/// What a convergence figure says: its texts and how its traces are joined.
struct ConvergenceContent {
  std::string title{};                // e.g. "Figure 5: Sphere, small range"
  std::string subtitle{};             // smaller second line, e.g. "D = 30, 30 runs; median and IQR"
  std::string y_label = "Best cost";  // with units where there are any
  std::string y_short_label{};        // said instead on a plot too short for y_label; "" = none
  bool stairs = true;                 // traces list every improvement (exact step functions,
                                      // drawn as stairs); false: they are checkpoint samples,
                                      // joined by straight lines
  /// The evaluations axis: linear, log10, or automatic — log10 when some median loses more than
  /// half of its decades within the first 2 % of the evaluations (Zakharov's first 500), which a
  /// linear axis crushes against the frame.
  enum class XAxis { kAuto, kLinear, kLog } x_axis = XAxis::kAuto;
  std::optional<double> ceiling{};  // values above it are drawn on a dashed line at it
  std::string ceiling_label{};      // its legend entry ("includes a collision penalty")
  std::string what{};  // what the values are, for the caption ("the path's excess length")
};

/// A built convergence figure: the canvas and the chart layout.
struct ConvergenceFigure {
  render::Canvas canvas;
  render::ChartLayout layout;
  std::string caption{};  // what the figure draws (for reports)
};

/// Best value against evaluations, log10 y axis with ticks at powers of ten, linear x axis; one
/// line per series (a stair line through the median when a series has several runs, with its
/// interquartile range shaded), a legend row above the plot. Values <= 0 (exact optima) cannot
/// sit on a log axis: they are drawn on a dashed line one decade below the smallest positive
/// value, named in the legend, with half a decade of axis below it (a band reaching 0 ends on
/// that line, not at the frame). Throws std::invalid_argument for a bad spec, no series, or no
/// trace points at all.
ConvergenceFigure convergence_figure(const std::vector<ConvergenceSeries>& series,
                                     const ConvergenceContent& content = {},
                                     const FigureSpec& spec = FigureSpec{}.sized(1600, 900));

}  // namespace auvplan::figures
