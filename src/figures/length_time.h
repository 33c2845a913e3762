// SPDX-License-Identifier: MIT
// The timing figure of a plan: every run of every algorithm as a point of (wall time, real path
// length). Wall time is machine-dependent, so this figure is kept apart from the deterministic,
// golden-compared plan figures (see timing_figure_names() in figure_writers.h).
#pragma once

#include <string>
#include <vector>

#include "figures/spec.h"
#include "render/canvas.h"
#include "render/chart.h"
#include "results/plan_results.h"

namespace auvplan::figures {

/// The runs of one algorithm.
struct LengthTimeSeries {
  std::string label;    // legend text ("AMFA")
  render::Color color;  // marker colour
  render::MarkerShape shape = render::MarkerShape::kCircle;
  std::vector<double> seconds{};    // wall time of each run, seconds
  std::vector<double> length_km{};  // real path length of each run, kilometres
  std::vector<bool> feasible{};     // whether each run passed the final check
};

/// What the length–time figure says besides its data.
struct LengthTimeContent {
  std::string title{};     // e.g. "tiny-ridge: path length against run time"
  std::string subtitle{};  // smaller second line
};

/// One drawn marker, for tests and callers: where it is and how it looks.
struct LengthTimePoint {
  std::size_t series = 0;     // index into the series given
  std::size_t run = 0;        // index into that series' arrays
  render::Vec2 px{};          // marker centre, pixels
  render::MarkerStyle style;  // feasible runs filled, infeasible ones hollow
};

/// A built length–time figure.
struct LengthTimeFigure {
  render::Canvas canvas;
  render::ChartLayout layout;           // x = seconds (log10), y = excess length, % (log10)
  std::vector<LengthTimePoint> points;  // every drawn marker, in series and run order
  std::string caption{};                // what the figure draws (for reports)
};

/// Wall time per run (log10 x axis, ticks labelled in µs, ms or s) against real path length (y,
/// km): one colour and marker shape per series, feasible runs filled, infeasible runs hollow (the
/// legend says so), the straight-line distance `straight_km` as a labelled dashed horizontal line,
/// the legend in a row above the plot. Run times below 1 µs (the resolution of result.json) are
/// drawn at 1 µs and the subtitle says how many. Throws std::invalid_argument for a bad spec, no
/// runs at all, arrays of different lengths, or a non-finite or negative length, time or
/// `straight_km`.
LengthTimeFigure length_time_figure(const std::vector<LengthTimeSeries>& series, double straight_km,
                                    const LengthTimeContent& content = {},
                                    const FigureSpec& spec = FigureSpec{}.sized(1600, 900));

/// One series per algorithm of `record` (request order, colours as the other plan figures,
/// shapes cycling circle, square, diamond, triangle up, triangle down), with every run that has
/// a path (>= 2 points).
std::vector<LengthTimeSeries> plan_length_time_series(const results::PlanRecord& record);

/// Straight-line distance from the start to the goal of `record`, real kilometres (3D: the depth
/// difference counts; the horizontal compression undone).
double straight_line_km(const results::PlanRecord& record);

/// Title of the figure for `record` ("tiny-ridge: path length against run time").
std::string length_time_title(const results::PlanRecord& record);

/// A caption for reports: what the figure shows and that wall times are machine-dependent.
std::string length_time_caption(const results::PlanRecord& record);

}  // namespace auvplan::figures
