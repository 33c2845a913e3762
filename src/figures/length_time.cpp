// SPDX-License-Identifier: MIT
#include "figures/length_time.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "figures/common.h"
#include "figures/furniture.h"
#include "planning/path_problem.h"
#include "render/ticks.h"

namespace auvplan::figures {
namespace {

// result.json keeps seconds to the microsecond: shorter runs read as 0, which a log axis
// cannot show.
constexpr double kMinSeconds = 1e-6;

render::MarkerStyle marker_style(render::MarkerShape shape, render::Color color, bool feasible,
                                 const FigureStyle& style) {
  // Infeasible runs are hollow: the same shape and colour, so they stay with their algorithm,
  // but clearly not a usable path. A white edge keeps filled markers apart where they overlap.
  if (feasible) {
    return {.shape = shape,
            .size_px = style.px(style.chart.scatter_size),
            .fill = color,
            .edge = render::colors::kWhite,
            .edge_width_px = style.px(style.chart.scatter_edge)};
  }
  return {.shape = shape,
          .size_px = style.px(style.chart.scatter_size),
          .fill = render::colors::kTransparent,
          .edge = color,
          .edge_width_px = style.px(style.chart.hollow_edge)};
}

// A time tick in the unit that keeps it a plain number: "200 µs", "5 ms", "0.5 s" → "500 ms",
// "2 s"; `step` (the tick's decade on a log axis) sets the decimals.
std::string format_seconds(double v, double step) {
  if (v < 1e-3 * (1.0 - 1e-9)) return render::format_number(v * 1e6, step * 1e6) + " \u00B5s";
  if (v < 1.0 * (1.0 - 1e-9)) return render::format_number(v * 1e3, step * 1e3) + " ms";
  return render::format_number(v, step) + " s";
}

// What the runs span, checked: time and length ranges, how many runs, how many were drawn at
// the 1 µs floor and how many are infeasible.
struct RunRange {
  double t_lo = 1e300, t_hi = -1e300, l_lo = 0.0, l_hi = 0.0;
  std::size_t count = 0, clamped = 0, infeasible = 0;
};

RunRange run_range(const std::vector<LengthTimeSeries>& series, double straight_km) {
  if (!std::isfinite(straight_km) || straight_km < 0.0) {
    throw std::invalid_argument(
        fmt::format("length_time: straight_km must be finite and >= 0, got {}", straight_km));
  }
  RunRange r;
  r.l_lo = r.l_hi = straight_km;
  for (const LengthTimeSeries& s : series) {
    if (s.seconds.size() != s.length_km.size() || s.seconds.size() != s.feasible.size()) {
      throw std::invalid_argument(
          fmt::format("length_time: series '{}' has {} times, {} lengths and {} flags", s.label,
                      s.seconds.size(), s.length_km.size(), s.feasible.size()));
    }
    for (std::size_t i = 0; i < s.seconds.size(); ++i) {
      const double t = s.seconds[i], l = s.length_km[i];
      if (!std::isfinite(t) || t < 0.0 || !std::isfinite(l) || l < 0.0) {
        throw std::invalid_argument(fmt::format(
            "length_time: series '{}' run {}: time {} s and length {} km must be finite and >= 0",
            s.label, i, t, l));
      }
      if (t < kMinSeconds) ++r.clamped;
      if (!s.feasible[i]) ++r.infeasible;
      r.t_lo = std::min(r.t_lo, std::max(t, kMinSeconds));
      r.t_hi = std::max(r.t_hi, std::max(t, kMinSeconds));
      r.l_lo = std::min(r.l_lo, l);
      r.l_hi = std::max(r.l_hi, l);
      ++r.count;
    }
  }
  if (r.count == 0) throw std::invalid_argument("length_time: no runs to draw");
  return r;
}

// Layout: a log10 time axis with a factor of two of room on either side (whole decades can leave
// most of the axis empty) and at least one decade, so there is a labelled power of ten; a linear
// length axis from the data and the straight line, padded so no marker sits on the frame.
render::ChartOptions length_time_chart_options(const RunRange& r, const FigureStyle& style) {
  double x_lo = r.t_lo / 2.0, x_hi = r.t_hi * 2.0;
  if (x_hi < x_lo * 10.0) {
    const double mid = std::sqrt(x_lo * x_hi);
    x_lo = mid / std::sqrt(10.0);
    x_hi = mid * std::sqrt(10.0);
  }
  render::ChartOptions co = style.chart_options();
  co.x = {.label = "Wall time per run (log scale)",
          .scale = render::AxisScale::kLog10,
          .min = x_lo,
          .max = x_hi,
          .nice = false,
          .step_format = format_seconds};
  const auto [y_lo, y_hi] =
      render::nice_bounds(std::max(0.0, r.l_lo - 0.06 * (r.l_hi - r.l_lo + 1e-9)),
                          r.l_hi + 0.06 * (r.l_hi - r.l_lo + 1e-9), 6);
  co.y = {.label = "Real path length (km)", .min = y_lo, .max = y_hi, .nice = false};
  co.legend = render::LegendPlacement::kNone;  // a row above the plot
  return co;
}

render::LineStyle straight_line_style(const FigureStyle& style) {
  std::vector<double> dash;
  for (double d : style.chart.reference_dash) dash.push_back(style.px(d));
  return {.color = style.ink.reference,
          .width_px = style.px(style.chart.reference_width),
          .dash = dash};
}

// Data layers: the straight line, then the runs, infeasible (hollow) markers first so a filled
// one on top of them stays whole. Returns the legend entries.
std::vector<LegendItem> add_run_layers(render::Chart& chart,
                                       const std::vector<LengthTimeSeries>& series,
                                       double straight_km, const RunRange& r,
                                       const FigureStyle& style) {
  std::vector<LegendItem> legend;
  for (const LengthTimeSeries& se : series) {
    if (se.seconds.empty()) continue;
    legend.push_back({.label = se.label, .marker = marker_style(se.shape, se.color, true, style)});
  }
  if (r.infeasible > 0) {
    legend.push_back(
        {.label = "hollow: infeasible run (fails the final check)",
         .marker = marker_style(render::MarkerShape::kCircle, style.ink.reference, false, style)});
  }
  legend.push_back({.label = "straight line start\u2013goal", .line = straight_line_style(style)});
  const render::ChartOptions& co = chart.options();
  chart.add_line({.x = {*co.x.min, *co.x.max},
                  .y = {straight_km, straight_km},
                  .style = straight_line_style(style)});
  for (const bool feasible_pass : {false, true}) {
    for (const LengthTimeSeries& se : series) {
      render::ScatterSeries sc;
      sc.style = marker_style(se.shape, se.color, feasible_pass, style);
      for (std::size_t i = 0; i < se.seconds.size(); ++i) {
        if (se.feasible[i] != feasible_pass) continue;
        sc.x.push_back(std::max(se.seconds[i], kMinSeconds));
        sc.y.push_back(se.length_km[i]);
      }
      if (!sc.x.empty()) chart.add_scatter(std::move(sc));
    }
  }
  return legend;
}

// Annotation: the straight line's value beside it, at whichever end (above, else below) no
// marker is.
void draw_straight_line_label(render::Canvas& canvas, const LengthTimeFigure& fig,
                              double straight_km, const FigureStyle& style) {
  const std::string text =
      fmt::format("straight line {} km", render::format_number(straight_km, 0.1));
  const render::Rect plot = fig.layout.plot;
  const double line_y = fig.layout.y_to_px(straight_km);
  const double pad = style.px(style.chart.line_label_pad),
               rise = style.px(style.chart.line_label_rise);
  struct Spot {
    double x;
    render::HAlign h;
    render::VAlign v;
  };
  const Spot spots[] = {{plot.right() - pad, render::HAlign::kRight, render::VAlign::kBottom},
                        {plot.left() + pad, render::HAlign::kLeft, render::VAlign::kBottom},
                        {plot.right() - pad, render::HAlign::kRight, render::VAlign::kTop},
                        {plot.left() + pad, render::HAlign::kLeft, render::VAlign::kTop}};
  for (const Spot& spot : spots) {
    const render::Vec2 at{spot.x,
                          spot.v == render::VAlign::kBottom ? line_y - rise : line_y + rise};
    const render::TextStyle ts = style.text(TextRole::kLineLabel, spot.h, spot.v);
    const render::Rect box =
        canvas.text_bounds(at, text, ts).inset(-style.px(style.chart.line_label_clearance));
    const bool inside = box.top() >= plot.top() && box.bottom() <= plot.bottom();
    const bool clear = std::none_of(
        fig.points.begin(), fig.points.end(),
        [&](const LengthTimePoint& p) { return box.inset(-0.5 * p.style.size_px).contains(p.px); });
    if ((inside && clear) || &spot == &spots[std::size(spots) - 1]) {
      canvas.text(at, text, ts);
      break;
    }
  }
}

}  // namespace

LengthTimeFigure length_time_figure(const std::vector<LengthTimeSeries>& series, double straight_km,
                                    const LengthTimeContent& content, const FigureSpec& spec) {
  spec.validate("length_time");
  const RunRange range = run_range(series, straight_km);
  const FigureStyle style = spec.scaled_style();

  LengthTimeFigure fig{render::Canvas(spec.width_px, spec.height_px), {}, {}};
  render::Canvas& canvas = fig.canvas;
  std::string subtitle = content.subtitle;
  auto note = [&](const std::string& text) { subtitle += (subtitle.empty() ? "" : "; ") + text; };
  note("wall-clock seconds of this machine");
  if (range.clamped > 0) {
    note(fmt::format("{} run{} under 1 \u00B5s drawn at 1 \u00B5s", range.clamped,
                     range.clamped == 1 ? "" : "s"));
  }
  const double header_bottom = draw_header(canvas, content.title, subtitle, style);
  render::Chart chart(length_time_chart_options(range, style));
  const std::vector<LegendItem> legend = add_run_layers(chart, series, straight_km, range, style);
  const double chart_top = header_bottom +
                           draw_page_legend(canvas, header_bottom, legend, style).height +
                           style.px(style.page.below_legend);
  const double margin = style.px(style.page.chart_margin);
  fig.layout = chart.draw(canvas, {margin, chart_top, spec.width_px - 2.0 * margin,
                                   spec.height_px - chart_top - margin});
  for (std::size_t k = 0; k < series.size(); ++k) {
    const LengthTimeSeries& se = series[k];
    for (std::size_t i = 0; i < se.seconds.size(); ++i) {
      fig.points.push_back(
          {.series = k,
           .run = i,
           .px = fig.layout.to_px(std::max(se.seconds[i], kMinSeconds), se.length_km[i]),
           .style = marker_style(se.shape, se.color, se.feasible[i], style)});
    }
  }
  draw_straight_line_label(canvas, fig, straight_km, style);
  return fig;
}

std::vector<LengthTimeSeries> plan_length_time_series(const results::PlanRecord& record) {
  static constexpr render::MarkerShape kShapes[] = {
      render::MarkerShape::kCircle, render::MarkerShape::kSquare, render::MarkerShape::kDiamond,
      render::MarkerShape::kTriangleUp, render::MarkerShape::kTriangleDown};
  std::vector<LengthTimeSeries> out;
  for (const AlgorithmRuns& g : runs_by_algorithm(record.request.algorithms, record.result)) {
    LengthTimeSeries s{
        .label = g.label, .color = g.color, .shape = kShapes[out.size() % std::size(kShapes)]};
    for (const planning::RunPlan* run : g.runs) {
      if (run->path.size() < 2) continue;
      s.seconds.push_back(run->seconds);
      s.length_km.push_back(run->length_km);
      s.feasible.push_back(run->status == planning::PlanStatus::kFeasible);
    }
    out.push_back(std::move(s));
  }
  return out;
}

double straight_line_km(const results::PlanRecord& record) {
  const LocalPoint ends[] = {record.result.start.local, record.result.goal.local};
  return planning::real_length_km(ends, record.result.horizontal_compression);
}

std::string length_time_title(const results::PlanRecord& record) {
  const std::string& name = record.provenance.scenario_name;
  return name.empty() ? "Path length against run time"
                      : fmt::format("{}: path length against run time", name);
}

std::string length_time_caption(const results::PlanRecord& record) {
  return fmt::format(
      "Real path length against wall time of every run ({} per algorithm, {} evaluations each, "
      "seed {}); "
      "hollow markers are runs whose path fails the final check, the dashed line is the "
      "straight-line "
      "distance from start to goal ({} km). Wall times depend on the machine and its load, so this "
      "figure is not part of the golden-image comparison.",
      record.request.runs, record.request.max_evaluations, record.request.seed,
      render::format_number(straight_line_km(record), 0.1));
}

}  // namespace auvplan::figures
