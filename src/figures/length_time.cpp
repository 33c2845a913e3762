// SPDX-License-Identifier: MIT
#include "figures/length_time.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "planning/path_geo.h"
#include "render/ticks.h"
#include "figures/common.h"

namespace auvplan::figures {
namespace {

using render::Color;

// result.json keeps seconds to the microsecond: shorter runs read as 0, which a log axis
// cannot show.
constexpr double kMinSeconds = 1e-6;

void check_size(int v, const char* name) {
  if (v < 16 || v > 16384) {
    throw std::invalid_argument(
        fmt::format("length_time.{} must be in [16, 16384], got {}", name, v));
  }
}

render::MarkerStyle marker_style(const LengthTimeSeries& s, bool feasible, double scale) {
  // Infeasible runs are hollow: the same shape and colour, so they stay with their algorithm,
  // but clearly not a usable path. A white edge keeps filled markers apart where they overlap.
  if (feasible) {
    return {.shape = s.shape,
            .size_px = 11.0 * scale,
            .fill = s.color,
            .edge = render::colors::kWhite,
            .edge_width_px = 1.0 * scale};
  }
  return {.shape = s.shape,
          .size_px = 11.0 * scale,
          .fill = render::colors::kTransparent,
          .edge = s.color,
          .edge_width_px = 2.0 * scale};
}

// A time tick in the unit that keeps it a plain number: "200 µs", "5 ms", "0.5 s" → "500 ms",
// "2 s"; `step` (the tick's decade on a log axis) sets the decimals.
std::string format_seconds(double v, double step) {
  if (v < 1e-3 * (1.0 - 1e-9)) return render::format_number(v * 1e6, step * 1e6) + " \u00B5s";
  if (v < 1.0 * (1.0 - 1e-9)) return render::format_number(v * 1e3, step * 1e3) + " ms";
  return render::format_number(v, step) + " s";
}

}  // namespace

void LengthTimeOptions::validate() const {
  check_size(width_px, "width_px");
  check_size(height_px, "height_px");
}

LengthTimeFigure length_time_figure(const std::vector<LengthTimeSeries>& series, double straight_km,
                                    const LengthTimeOptions& options) {
  options.validate();
  if (!std::isfinite(straight_km) || straight_km < 0.0) {
    throw std::invalid_argument(
        fmt::format("length_time: straight_km must be finite and >= 0, got {}", straight_km));
  }
  double t_lo = 1e300, t_hi = -1e300, l_lo = straight_km, l_hi = straight_km;
  std::size_t count = 0, clamped = 0, infeasible = 0;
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
      if (t < kMinSeconds) ++clamped;
      if (!s.feasible[i]) ++infeasible;
      t_lo = std::min(t_lo, std::max(t, kMinSeconds));
      t_hi = std::max(t_hi, std::max(t, kMinSeconds));
      l_lo = std::min(l_lo, l);
      l_hi = std::max(l_hi, l);
      ++count;
    }
  }
  if (count == 0) throw std::invalid_argument("length_time: no runs to draw");
  const double s = figure_scale(options.width_px, options.height_px);

  LengthTimeFigure fig{render::Canvas(options.width_px, options.height_px), {}, {}};
  render::Canvas& canvas = fig.canvas;
  std::string subtitle = options.subtitle;
  auto note = [&](const std::string& text) { subtitle += (subtitle.empty() ? "" : "; ") + text; };
  note("wall-clock seconds of this machine");
  if (clamped > 0)
    note(fmt::format("{} run{} under 1 \u00B5s drawn at 1 \u00B5s", clamped,
                     clamped == 1 ? "" : "s"));
  const double header_bottom = draw_header(canvas, options.title, subtitle, s);

  // A factor of two of room on either side (whole decades can leave most of the axis empty),
  // and at least one decade, so there is a labelled power of ten.
  double x_lo = t_lo / 2.0, x_hi = t_hi * 2.0;
  if (x_hi < x_lo * 10.0) {
    const double mid = std::sqrt(x_lo * x_hi);
    x_lo = mid / std::sqrt(10.0);
    x_hi = mid * std::sqrt(10.0);
  }

  render::ChartOptions co;
  co.tick_font_px = 13.0 * s;
  co.label_font_px = 14.0 * s;
  co.legend_font_px = 13.0 * s;
  co.x = {.label = "Wall time per run (log scale)",
          .scale = render::AxisScale::kLog10,
          .min = x_lo,
          .max = x_hi,
          .nice = false,
          .step_format = format_seconds};
  // Linear length axis from the data and the straight line, padded so no marker sits on the frame.
  const auto [y_lo, y_hi] = render::nice_bounds(std::max(0.0, l_lo - 0.06 * (l_hi - l_lo + 1e-9)),
                                                l_hi + 0.06 * (l_hi - l_lo + 1e-9), 6);
  co.y = {.label = "Real path length (km)", .min = y_lo, .max = y_hi, .nice = false};
  co.legend = render::LegendPlacement::kNone;  // a row above the plot
  render::Chart chart(co);

  std::vector<LegendItem> legend;
  for (const LengthTimeSeries& se : series) {
    if (se.seconds.empty()) continue;
    legend.push_back({.label = se.label, .marker = marker_style(se, true, s)});
  }
  if (infeasible > 0) {
    legend.push_back({.label = "hollow: infeasible run (fails the final check)",
                      .marker = render::MarkerStyle{.shape = render::MarkerShape::kCircle,
                                                    .size_px = 11.0 * s,
                                                    .fill = render::colors::kTransparent,
                                                    .edge = Color::hex(0x444444),
                                                    .edge_width_px = 2.0 * s}});
  }
  const render::LineStyle straight_style{
      .color = Color::hex(0x444444), .width_px = 1.5 * s, .dash = {7.0 * s, 5.0 * s}};
  legend.push_back({.label = "straight line start\u2013goal", .line = straight_style});

  render::LineSeries straight;
  straight.x = {x_lo, x_hi};
  straight.y = {straight_km, straight_km};
  straight.style = straight_style;
  chart.add_line(std::move(straight));
  // Infeasible (hollow) markers first, so a filled one on top of them stays whole.
  for (const bool feasible_pass : {false, true}) {
    for (const LengthTimeSeries& se : series) {
      render::ScatterSeries sc;
      sc.style = marker_style(se, feasible_pass, s);
      for (std::size_t i = 0; i < se.seconds.size(); ++i) {
        if (se.feasible[i] != feasible_pass) continue;
        sc.x.push_back(std::max(se.seconds[i], kMinSeconds));
        sc.y.push_back(se.length_km[i]);
      }
      if (!sc.x.empty()) chart.add_scatter(std::move(sc));
    }
  }

  const double legend_h = draw_legend_row(canvas, {14.0 * s, header_bottom + 2.0 * s},
                                          options.width_px - 28.0 * s, legend, s)
                              .height;
  const double chart_top = header_bottom + legend_h + 4.0 * s;
  fig.layout = chart.draw(canvas, {10.0 * s, chart_top, options.width_px - 20.0 * s,
                                   options.height_px - chart_top - 10.0 * s});
  for (std::size_t k = 0; k < series.size(); ++k) {
    const LengthTimeSeries& se = series[k];
    for (std::size_t i = 0; i < se.seconds.size(); ++i) {
      fig.points.push_back(
          {.series = k,
           .run = i,
           .px = fig.layout.to_px(std::max(se.seconds[i], kMinSeconds), se.length_km[i]),
           .style = marker_style(se, se.feasible[i], s)});
    }
  }
  // The straight line's value beside it, at whichever end (above, else below) no marker is.
  const std::string text =
      fmt::format("straight line {} km", render::format_number(straight_km, 0.1));
  const render::Rect plot = fig.layout.plot;
  const double line_y = fig.layout.y_to_px(straight_km);
  const double pad = 6.0 * s;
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
                          spot.v == render::VAlign::kBottom ? line_y - 3.0 * s : line_y + 3.0 * s};
    const render::TextStyle ts{
        .size_px = 12.0 * s, .color = Color::hex(0x333333), .halign = spot.h, .valign = spot.v};
    const render::Rect box = canvas.text_bounds(at, text, ts).inset(-2.0 * s);
    const bool inside = box.top() >= plot.top() && box.bottom() <= plot.bottom();
    const bool clear = std::none_of(
        fig.points.begin(), fig.points.end(),
        [&](const LengthTimePoint& p) { return box.inset(-0.5 * p.style.size_px).contains(p.px); });
    if ((inside && clear) || &spot == &spots[std::size(spots) - 1]) {
      canvas.text(at, text, ts);
      break;
    }
  }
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
