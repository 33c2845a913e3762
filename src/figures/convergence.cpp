// SPDX-License-Identifier: MIT
#include "figures/convergence.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/ranges.h>

#include <fmt/format.h>

#include "figures/common.h"
#include "figures/furniture.h"
#include "render/chart.h"

namespace auvplan::figures {
namespace {

// Quantile q of sorted values by linear interpolation between order statistics (R's type 7,
// numpy's default), so two runs give their mean as the median.
double quantile(const std::vector<double>& sorted, double q) {
  const double h = (static_cast<double>(sorted.size()) - 1.0) * q;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

// A step function drawn as a stair: each value holds until the next x.
void stairs(const std::vector<double>& x, const std::vector<double>& y, std::vector<double>* sx,
            std::vector<double>* sy) {
  sx->clear();
  sy->clear();
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (i > 0) {
      sx->push_back(x[i]);
      sy->push_back(y[i - 1]);
    }
    sx->push_back(x[i]);
    sy->push_back(y[i]);
  }
}

// What the series' statistics span: the value the zeros are drawn at (a decade below the
// smallest positive value, which a log axis cannot show otherwise), the x range and the runs.
struct ValueRange {
  double min_positive = std::numeric_limits<double>::infinity();
  double floor_value = 1.0;
  double max_x = 0.0;
  bool any_nonpositive = false;
  std::size_t max_runs = 0;
  bool hit_ceiling = false;  // some value sits on the ceiling (set by the caller)
};

ValueRange value_range(const std::vector<ConvergenceStatistics>& stats) {
  ValueRange v;
  bool any = false;
  for (const auto& st : stats) {
    v.max_runs = std::max(v.max_runs, st.runs);
    for (std::size_t i = 0; i < st.evaluations.size(); ++i) {
      any = true;
      v.max_x = std::max(v.max_x, st.evaluations[i]);
      for (double x : {st.median[i], st.lower_quartile[i], st.upper_quartile[i]}) {
        if (x > 0.0 && std::isfinite(x)) v.min_positive = std::min(v.min_positive, x);
        if (x <= 0.0) v.any_nonpositive = true;
      }
    }
  }
  if (!any) throw std::invalid_argument("convergence figure: the series have no trace points");
  if (!std::isfinite(v.min_positive)) v.min_positive = 1.0;  // every value is 0: one decade shown
  v.floor_value = std::pow(10.0, std::floor(std::log10(v.min_positive)) - 1.0);
  return v;
}

// Values above `ceiling` (collision penalties) drawn on the ceiling line.
void clamp_to_ceiling(std::vector<ConvergenceStatistics>& stats, double ceiling) {
  for (auto& st : stats) {
    for (auto* v : {&st.median, &st.lower_quartile, &st.upper_quartile}) {
      for (double& x : *v) x = std::min(x, ceiling);
    }
  }
}

// Whether some median loses more than half of its decades within the first 2 % of the x range.
bool early_drop(const std::vector<ConvergenceStatistics>& stats, double max_x) {
  for (const auto& st : stats) {
    if (st.median.size() < 2 || !(st.median.front() > 0.0) || !(st.median.back() > 0.0)) continue;
    const double total = std::log10(st.median.front()) - std::log10(st.median.back());
    if (total < 1.0) continue;
    for (std::size_t i = 0; i < st.evaluations.size() && st.evaluations[i] <= 0.02 * max_x; ++i) {
      if (st.median[i] > 0.0 &&
          std::log10(st.median.front()) - std::log10(st.median[i]) > 0.5 * total)
        return true;
    }
  }
  return false;
}

// Layout: evaluations on a linear x axis; the best value on a log10 y axis with labelled decades
// at a 1-2-5 stride (10⁰, 10⁻⁵, 10⁻¹⁰ …) and, when there are zeros, half a decade of room under
// their line, so a band that reaches it visibly ends there instead of running into the frame.
// The legend goes in a row above the plot: the bands fill most of a convergence plot, and the
// zero line runs along its floor.
render::ChartOptions convergence_chart_options(const std::vector<ConvergenceStatistics>& stats,
                                               const ValueRange& v,
                                               const ConvergenceContent& content, bool log_x,
                                               const FigureStyle& style) {
  render::ChartOptions co = style.chart_options();
  co.x.label = log_x ? "Evaluations (log scale)" : "Evaluations";
  co.x.scale = log_x ? render::AxisScale::kLog10 : render::AxisScale::kLinear;
  co.x.min = log_x ? 1.0 : 0.0;
  co.x.max = std::max(v.max_x, 10.0);
  co.x.nice = false;
  co.y.label = content.y_label;
  co.y.short_label = content.y_short_label;
  co.y.scale = render::AxisScale::kLog10;
  if (v.any_nonpositive) co.y.min = v.floor_value / std::pow(10.0, 0.5);
  // log_ticks labels every ceil(decades / (target − 1))-th decade, so the target is picked to
  // give the stride.
  double max_value = v.min_positive;
  for (const auto& st : stats) {
    for (double x : st.upper_quartile) {
      if (std::isfinite(x)) max_value = std::max(max_value, x);
    }
  }
  const double lo = v.any_nonpositive ? v.floor_value : v.min_positive;
  const int decades = std::max(1, static_cast<int>(std::ceil(std::log10(max_value) - 1e-9) -
                                                   std::floor(std::log10(lo) + 1e-9)));
  int stride = 1;
  for (int k = 0; decades > 8 * stride; ++k) stride = (k % 3 == 1) ? stride * 5 / 2 : stride * 2;
  co.y.target_ticks = (decades + stride - 1) / stride + 1;
  co.legend = render::LegendPlacement::kNone;
  return co;
}

// Data layer: the interquartile band of every series with several runs (zeros on the floor line).
void add_band_layers(render::Chart& chart, const std::vector<ConvergenceSeries>& series,
                     const std::vector<ConvergenceStatistics>& stats, double floor_value,
                     bool stairs_drawn, const FigureStyle& style) {
  for (std::size_t k = 0; k < series.size(); ++k) {
    const ConvergenceStatistics& st = stats[k];
    if (st.evaluations.empty() || st.runs <= 1) continue;
    std::vector<double> lo, hi;
    for (std::size_t i = 0; i < st.evaluations.size(); ++i) {
      lo.push_back(st.lower_quartile[i] <= 0.0 ? floor_value : st.lower_quartile[i]);
      hi.push_back(st.upper_quartile[i] <= 0.0 ? floor_value : st.upper_quartile[i]);
    }
    render::BandSeries band;
    std::vector<double> sx, bx, blo, bhi;
    if (stairs_drawn) {
      stairs(st.evaluations, lo, &sx, &blo);
      stairs(st.evaluations, hi, &bx, &bhi);
    } else {
      bx = st.evaluations;
      blo = lo;
      bhi = hi;
    }
    chunk_band(bx, blo, bhi, 24, &band.x, &band.lower, &band.upper);
    band.color = series[k].color.with_alpha(style.chart.band_alpha);
    chart.add_band(std::move(band));
  }
}

// Data layer: the median of every series; returns their legend entries.
std::vector<LegendItem> add_median_layers(render::Chart& chart,
                                          const std::vector<ConvergenceSeries>& series,
                                          const std::vector<ConvergenceStatistics>& stats,
                                          double floor_value, bool stairs_drawn,
                                          const FigureStyle& style) {
  std::vector<LegendItem> legend;
  for (std::size_t k = 0; k < series.size(); ++k) {
    const ConvergenceStatistics& st = stats[k];
    if (st.evaluations.empty()) continue;
    std::vector<double> med;
    for (double v : st.median) med.push_back(v <= 0.0 ? floor_value : v);
    render::LineSeries line;
    line.label = series[k].label;
    if (stairs_drawn) {
      stairs(st.evaluations, med, &line.x, &line.y);
    } else {
      line.x = st.evaluations;
      line.y = med;
    }
    line.style = {.color = series[k].color,
                  .width_px = style.px(style.chart.series_line),
                  .dash = style.dash_px(series[k].dash)};
    legend.push_back({.label = line.label, .line = line.style});
    chart.add_line(std::move(line));
  }
  return legend;
}

// Annotation: zeros cannot sit on a log axis, so the line they are drawn on is marked and named.
LegendItem add_zero_line(render::Chart& chart, const ValueRange& v, bool log_x,
                         const FigureStyle& style) {
  const std::string floor_text =
      render::format_power_of_ten(static_cast<int>(std::lround(std::log10(v.floor_value))));
  render::LineSeries zero;
  zero.label = fmt::format("value 0 (exact optimum), drawn at {}", floor_text);
  zero.x = {log_x ? 1.0 : 0.0, std::max(v.max_x, 10.0)};
  zero.y = {v.floor_value, v.floor_value};
  std::vector<double> dash;
  for (double d : style.chart.zero_line_dash) dash.push_back(style.px(d));
  zero.style = {.color = style.ink.zero_line,
                .width_px = style.px(style.chart.zero_line_width),
                .dash = dash};
  LegendItem item{.label = zero.label, .line = zero.style};
  chart.add_line(std::move(zero));
  return item;
}

}  // namespace

ConvergenceStatistics convergence_statistics(const ConvergenceSeries& series,
                                             std::size_t max_points) {
  ConvergenceStatistics st;
  std::vector<const std::vector<optim::TracePoint>*> runs;
  for (const auto& r : series.runs) {
    if (!r.empty()) runs.push_back(&r);
  }
  st.runs = runs.size();
  if (runs.empty()) return st;
  std::vector<double> grid;
  for (const auto* r : runs) {
    for (const auto& t : *r) grid.push_back(static_cast<double>(t.evaluations));
  }
  if (series.end_evaluations > 0) grid.push_back(static_cast<double>(series.end_evaluations));
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  if (grid.size() > std::max<std::size_t>(max_points, 2)) {
    const double first = grid.front(), last = grid.back();
    const std::size_t n = std::max<std::size_t>(max_points, 2);
    grid.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      grid[i] =
          std::round(first + (last - first) * static_cast<double>(i) / static_cast<double>(n - 1));
    }
  }
  std::vector<std::size_t> cursor(runs.size(), 0);
  std::vector<double> values;
  for (double x : grid) {
    values.clear();
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const auto& trace = *runs[r];
      while (cursor[r] + 1 < trace.size() &&
             static_cast<double>(trace[cursor[r] + 1].evaluations) <= x) {
        ++cursor[r];
      }
      if (static_cast<double>(trace[cursor[r]].evaluations) > x) continue;  // not started yet
      const double v = trace[cursor[r]].best;
      if (!std::isnan(v)) values.push_back(v);
    }
    if (values.empty()) continue;
    std::sort(values.begin(), values.end());
    st.evaluations.push_back(x);
    st.median.push_back(quantile(values, 0.5));
    st.lower_quartile.push_back(quantile(values, 0.25));
    st.upper_quartile.push_back(quantile(values, 0.75));
  }
  return st;
}

ConvergenceFigure convergence_figure(const std::vector<ConvergenceSeries>& series,
                                     const ConvergenceContent& content, const FigureSpec& spec) {
  spec.validate("convergence");
  if (series.empty()) throw std::invalid_argument("convergence figure: no series");
  const FigureStyle style = spec.scaled_style();
  std::vector<ConvergenceStatistics> stats;
  stats.reserve(series.size());
  for (const auto& se : series) stats.push_back(convergence_statistics(se));
  if (content.ceiling) clamp_to_ceiling(stats, *content.ceiling);
  ValueRange range = value_range(stats);
  for (const auto& st : stats) {
    for (double x : st.upper_quartile)
      range.hit_ceiling = range.hit_ceiling || (content.ceiling && x >= *content.ceiling);
  }
  const bool log_x =
      content.x_axis == ConvergenceContent::XAxis::kLog ||
      (content.x_axis == ConvergenceContent::XAxis::kAuto && early_drop(stats, range.max_x));

  render::Canvas canvas(spec.width_px, spec.height_px);
  std::string subtitle = content.subtitle;
  if (range.max_runs > 1) {
    const std::string note =
        fmt::format("lines: median of {} runs; shaded: interquartile range", range.max_runs);
    subtitle = subtitle.empty() ? note : subtitle + "; " + note;
  }
  const double top = draw_header(canvas, content.title, subtitle, style);
  render::Chart chart(convergence_chart_options(stats, range, content, log_x, style));
  add_band_layers(chart, series, stats, range.floor_value, content.stairs, style);
  std::vector<LegendItem> legend =
      add_median_layers(chart, series, stats, range.floor_value, content.stairs, style);
  if (range.any_nonpositive) legend.push_back(add_zero_line(chart, range, log_x, style));
  if (content.ceiling && range.hit_ceiling) {
    render::LineSeries top_line{.x = {log_x ? 1.0 : 0.0, std::max(range.max_x, 10.0)},
                                .y = {*content.ceiling, *content.ceiling},
                                .style = {.color = style.ink.zero_line,
                                          .width_px = style.px(style.chart.zero_line_width),
                                          .dash = style.dash_px(style.chart.zero_line_dash)}};
    legend.push_back({.label = content.ceiling_label, .line = top_line.style});
    chart.add_line(std::move(top_line));
  }
  const double chart_top =
      top + draw_page_legend(canvas, top, legend, style).height + style.px(style.page.below_legend);
  const double margin = style.px(style.page.chart_margin);
  render::ChartLayout layout = chart.draw(canvas, {margin, chart_top, spec.width_px - 2.0 * margin,
                                                   spec.height_px - chart_top - margin});
  std::string caption = fmt::format(
      "{} against evaluations{}, log scale", content.what.empty() ? "Best value" : content.what,
      log_x ? " (both axes log scale: most of the progress comes in the first evaluations)" : "");
  caption +=
      range.max_runs > 1
          ? fmt::format("; lines: median of {} runs per algorithm, shaded: interquartile range",
                        range.max_runs)
          : "; one run per algorithm";
  std::vector<std::string> names;
  names.reserve(series.size());
  for (const auto& se : series) names.push_back(se.label);
  caption += fmt::format("; {} series ({}) in colour and dash pattern", series.size(),
                         fmt::join(names, ", "));
  if (range.any_nonpositive)
    caption += "; exact zeros on the dashed line a decade below the smallest value";
  if (content.ceiling && range.hit_ceiling)
    caption += fmt::format("; values {} on the dashed line at the top", content.ceiling_label);
  return {std::move(canvas), std::move(layout), caption + "."};
}

}  // namespace auvplan::figures
