// SPDX-License-Identifier: MIT
#include "figures/convergence.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "render/chart.h"
#include "figures/common.h"

namespace auvplan::figures {
namespace {

using render::Color;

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

void check_size(int v, const char* name) {
  if (v < 16 || v > 16384) {
    throw std::invalid_argument(fmt::format("convergence.{} must be in [16, 16384], got {}", name, v));
  }
}

}  // namespace

void ConvergenceFigureOptions::validate() const {
  check_size(width_px, "width_px");
  check_size(height_px, "height_px");
}

ConvergenceStatistics convergence_statistics(const ConvergenceSeries& series, std::size_t max_points) {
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
      grid[i] = std::round(first + (last - first) * static_cast<double>(i) / static_cast<double>(n - 1));
    }
  }
  std::vector<std::size_t> cursor(runs.size(), 0);
  std::vector<double> values;
  for (double x : grid) {
    values.clear();
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const auto& trace = *runs[r];
      while (cursor[r] + 1 < trace.size() && static_cast<double>(trace[cursor[r] + 1].evaluations) <= x) {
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
                                  const ConvergenceFigureOptions& options) {
  options.validate();
  if (series.empty()) throw std::invalid_argument("convergence figure: no series");
  const double s = figure_scale(options.width_px, options.height_px);

  std::vector<ConvergenceStatistics> stats;
  double min_positive = std::numeric_limits<double>::infinity();
  double max_x = 0.0;
  bool any = false, any_nonpositive = false;
  std::size_t max_runs = 0;
  for (const auto& se : series) {
    stats.push_back(convergence_statistics(se));
    const auto& st = stats.back();
    max_runs = std::max(max_runs, st.runs);
    for (std::size_t i = 0; i < st.evaluations.size(); ++i) {
      any = true;
      max_x = std::max(max_x, st.evaluations[i]);
      for (double v : {st.median[i], st.lower_quartile[i], st.upper_quartile[i]}) {
        if (v > 0.0 && std::isfinite(v)) min_positive = std::min(min_positive, v);
        if (v <= 0.0) any_nonpositive = true;
      }
    }
  }
  if (!any) throw std::invalid_argument("convergence figure: the series have no trace points");
  if (!std::isfinite(min_positive)) min_positive = 1.0;  // every value is 0: one decade shown
  const double floor_value = std::pow(10.0, std::floor(std::log10(min_positive)) - 1.0);
  auto clamp_floor = [&](double v) { return v <= 0.0 ? floor_value : v; };

  render::Canvas canvas(options.width_px, options.height_px);
  std::string subtitle = options.subtitle;
  if (max_runs > 1) {
    const std::string note = fmt::format("lines: median of {} runs; shaded: interquartile range", max_runs);
    subtitle = subtitle.empty() ? note : subtitle + "; " + note;
  }
  const std::string floor_text =
      render::format_power_of_ten(static_cast<int>(std::lround(std::log10(floor_value))));
  const double top = draw_header(canvas, options.title, subtitle, s);

  render::ChartOptions co;
  co.tick_font_px = 13.0 * s;
  co.label_font_px = 14.0 * s;
  co.title_font_px = 17.0 * s;
  co.legend_font_px = 13.0 * s;
  co.x.label = "Evaluations";
  co.x.min = 0.0;
  co.x.max = std::max(max_x, 1.0);
  co.x.nice = false;
  co.y.label = options.y_label;
  co.y.scale = render::AxisScale::kLog10;
  // Half a decade of room under the zero line, so a band that reaches it visibly ends there
  // instead of running into the frame.
  if (any_nonpositive) co.y.min = floor_value / std::pow(10.0, 0.5);
  // Labelled decades at a 1-2-5 stride (10⁰, 10⁻⁵, 10⁻¹⁰ …): log_ticks labels every
  // ceil(decades / (target − 1))-th decade, so the target is picked to give that stride.
  {
    double max_value = min_positive;
    for (const auto& st : stats) {
      for (double v : st.upper_quartile) {
        if (std::isfinite(v)) max_value = std::max(max_value, v);
      }
    }
    const double lo = any_nonpositive ? floor_value : min_positive;
    const int decades = std::max(1, static_cast<int>(std::ceil(std::log10(max_value) - 1e-9) -
                                                     std::floor(std::log10(lo) + 1e-9)));
    int stride = 1;
    for (int k = 0; decades > 8 * stride; ++k) stride = (k % 3 == 1) ? stride * 5 / 2 : stride * 2;
    co.y.target_ticks = (decades + stride - 1) / stride + 1;
  }
  // The legend goes in a row above the plot: the bands fill most of a convergence plot, and
  // the zero line runs along its floor.
  co.legend = render::LegendPlacement::kNone;
  std::vector<LegendItem> legend;
  render::Chart chart(co);

  for (std::size_t k = 0; k < series.size(); ++k) {
    const ConvergenceStatistics& st = stats[k];
    if (st.evaluations.empty()) continue;
    std::vector<double> lo, hi;
    for (std::size_t i = 0; i < st.evaluations.size(); ++i) {
      lo.push_back(clamp_floor(st.lower_quartile[i]));
      hi.push_back(clamp_floor(st.upper_quartile[i]));
    }
    if (st.runs > 1) {
      render::BandSeries band;
      std::vector<double> sx;
      std::vector<double> bx, blo, bhi;
      if (options.stairs) {
        stairs(st.evaluations, lo, &sx, &blo);
        stairs(st.evaluations, hi, &bx, &bhi);
      } else {
        bx = st.evaluations;
        blo = lo;
        bhi = hi;
      }
      chunk_band(bx, blo, bhi, 24, &band.x, &band.lower, &band.upper);
      band.color = series[k].color.with_alpha(0.22f);
      chart.add_band(std::move(band));
    }
  }
  for (std::size_t k = 0; k < series.size(); ++k) {
    const ConvergenceStatistics& st = stats[k];
    if (st.evaluations.empty()) continue;
    std::vector<double> med;
    for (double v : st.median) med.push_back(clamp_floor(v));
    render::LineSeries line;
    line.label = series[k].label;
    if (options.stairs) {
      stairs(st.evaluations, med, &line.x, &line.y);
    } else {
      line.x = st.evaluations;
      line.y = med;
    }
    line.style = {.color = series[k].color, .width_px = 2.2 * s};
    legend.push_back({.label = line.label, .line = line.style});
    chart.add_line(std::move(line));
  }
  if (any_nonpositive) {
    // Zeros cannot sit on a log axis: the line they are drawn on is marked and named.
    render::LineSeries zero;
    zero.label = fmt::format("value 0 (exact optimum), drawn at {}", floor_text);
    zero.x = {0.0, std::max(max_x, 1.0)};
    zero.y = {floor_value, floor_value};
    zero.style = {.color = Color::hex(0x555555), .width_px = 1.2 * s, .dash = {6.0 * s, 4.0 * s}};
    legend.push_back({.label = zero.label, .line = zero.style});
    chart.add_line(std::move(zero));
  }
  const double chart_top =
      top + draw_legend_row(canvas, {14.0 * s, top + 2.0 * s}, options.width_px - 28.0 * s, legend, s).height +
      4.0 * s;
  render::ChartLayout layout = chart.draw(
      canvas, {10.0 * s, chart_top, options.width_px - 20.0 * s, options.height_px - chart_top - 10.0 * s});
  return {std::move(canvas), std::move(layout)};
}

}  // namespace auvplan::figures
