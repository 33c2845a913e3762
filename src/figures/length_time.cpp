// SPDX-License-Identifier: MIT
#include "figures/length_time.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/ranges.h>

#include <fmt/format.h>

#include "figures/common.h"
#include "figures/furniture.h"
#include "planning/path_geo.h"
#include "render/ticks.h"

namespace auvplan::figures {
namespace {

// Excess of a length over the straight line, %, floored at 0.01 % (a log axis has no 0).
double excess_of(double length_km, double straight_km) {
  if (!(straight_km > 0.0)) return 0.01;
  return std::max(0.01, (length_km / straight_km - 1.0) * 100.0);
}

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
  double t_lo = 1e300, t_hi = -1e300, l_lo = 1e300, l_hi = 0.0, straight = 0.0;
  std::size_t count = 0, clamped = 0, infeasible = 0;
};

RunRange run_range(const std::vector<LengthTimeSeries>& series, double straight_km) {
  if (!std::isfinite(straight_km) || straight_km < 0.0) {
    throw std::invalid_argument(
        fmt::format("length_time: straight_km must be finite and >= 0, got {}", straight_km));
  }
  RunRange r;
  r.straight = straight_km;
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
  // Excess length over the straight line on a log axis: 0.5 % and PSO's 1,000 % runaways both
  // readable; exactly straight paths sit on the axis floor (0.01 %).
  co.y = {.label = "Excess length over the straight line (%, log scale)",
          .short_label = "Excess length (%)",
          .scale = render::AxisScale::kLog10,
          .min = std::pow(10.0, std::floor(std::log10(excess_of(r.l_lo, r.straight)))),
          .max = std::pow(10.0, std::ceil(std::log10(excess_of(r.l_hi, r.straight)) + 1e-9)),
          .nice = false};
  co.legend = render::LegendPlacement::kNone;  // a row above the plot
  return co;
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

  for (const bool feasible_pass : {false, true}) {
    for (const LengthTimeSeries& se : series) {
      render::ScatterSeries sc;
      sc.style = marker_style(se.shape, se.color, feasible_pass, style);
      for (std::size_t i = 0; i < se.seconds.size(); ++i) {
        if (se.feasible[i] != feasible_pass) continue;
        sc.x.push_back(std::max(se.seconds[i], kMinSeconds));
        sc.y.push_back(excess_of(se.length_km[i], straight_km));
      }
      if (!sc.x.empty()) chart.add_scatter(std::move(sc));
    }
  }
  return legend;
}

std::string length_time_figure_caption(const std::vector<LengthTimeSeries>& series,
                                       double straight_km, const RunRange& r) {
  std::vector<std::string> names;
  for (const auto& s : series) {
    if (!s.seconds.empty()) names.push_back(s.label);
  }
  std::string c = fmt::format(
      "Every run's excess path length over the straight start\u2013goal line ({} km), in %, "
      "against its wall time, both on log axes; one colour and marker shape per algorithm ({})",
      render::format_number(straight_km, 0.1), fmt::join(names, ", "));
  if (r.infeasible > 0)
    c += fmt::format("; {} infeasible run{} hollow", r.infeasible, r.infeasible == 1 ? "" : "s");
  if (r.clamped > 0)
    c += fmt::format("; {} run{} under 1 \u00B5s drawn at 1 \u00B5s", r.clamped,
                     r.clamped == 1 ? "" : "s");
  return c + ". Wall times depend on the machine and its load.";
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
      fig.points.push_back({.series = k,
                            .run = i,
                            .px = fig.layout.to_px(std::max(se.seconds[i], kMinSeconds),
                                                   excess_of(se.length_km[i], straight_km)),
                            .style = marker_style(se.shape, se.color, se.feasible[i], style)});
    }
  }
  fig.caption = length_time_figure_caption(series, straight_km, range);
  return fig;
}

std::vector<LengthTimeSeries> plan_length_time_series(const results::PlanRecord& record) {
  std::vector<LengthTimeSeries> out;
  for (const AlgorithmRuns& g : runs_by_algorithm(record.request.algorithms, record.result)) {
    LengthTimeSeries s{.label = g.label, .color = g.color, .shape = g.marker};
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
  const GeoPoint ends[] = {record.request.start, record.request.goal};
  return planning::real_length_km(ends);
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
