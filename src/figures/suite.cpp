// SPDX-License-Identifier: MIT
#include "figures/suite.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "core/version.h"
#include "figures/common.h"
#include "figures/furniture.h"
#include "figures/style.h"
#include "render/image.h"
#include "render/ticks.h"

namespace auvplan::figures {
namespace {

using render::Color;
using render::Rect;

constexpr double kMinExcessPct = 0.1;  // the ECDF's log axis starts here

void check_size(int v, const char* figure, const char* name, int lo, int hi) {
  if (v < lo || v > hi) {
    throw std::invalid_argument(
        fmt::format("{}.{} must be in [{}, {}], got {}", figure, name, lo, hi, v));
  }
}

render::LineStyle curve_style(Color c, double s) {
  return {.color = c, .width_px = 2.5 * s, .cap = render::LineCap::kRound};
}

// A right-continuous step curve as polyline points from x_lo to x_hi: horizontal runs with
// vertical rises at each step.
render::LineSeries step_series(const stats::StepCurve& c, double x_lo, double x_hi) {
  render::LineSeries l;
  double y = c.at(x_lo);
  l.x.push_back(x_lo);
  l.y.push_back(y);
  for (std::size_t k = 0; k < c.x.size(); ++k) {
    if (c.x[k] <= x_lo || c.x[k] > x_hi) continue;
    l.x.push_back(c.x[k]);
    l.y.push_back(y);
    y = c.y[k];
    l.x.push_back(c.x[k]);
    l.y.push_back(y);
  }
  l.x.push_back(x_hi);
  l.y.push_back(y);
  return l;
}

// The chart area below a title, subtitle and legend row; returns the chart's layout.
SuiteChartFigure draw_step_chart(const results::SweepAnalysis& a,
                                 const std::vector<stats::StepCurve>& curves, double x_lo,
                                 double x_hi, render::AxisOptions x_axis,
                                 const std::string& y_label, const std::string& title,
                                 const std::string& subtitle, const SuiteChartOptions& options) {
  const double s = figure_scale(options.width_px, options.height_px);
  SuiteChartFigure fig{render::Canvas(options.width_px, options.height_px), {}};
  const double header_bottom = draw_header(fig.canvas, title, subtitle, FigureStyle{}.scaled(s));
  render::ChartOptions co;
  co.tick_font_px = 13.0 * s;
  co.label_font_px = 14.0 * s;
  co.x = std::move(x_axis);
  // A little headroom, so a curve at 1 is not hidden under the plot frame.
  co.y = {.label = y_label, .min = 0.0, .max = 1.04, .nice = false};
  co.legend = render::LegendPlacement::kNone;
  render::Chart chart(co);
  std::vector<LegendItem> legend;
  for (std::size_t i = 0; i < curves.size() && i < a.algorithms.size(); ++i) {
    const Color c = algorithm_color(a.algorithms[i], i);
    render::LineSeries l = step_series(curves[i], x_lo, x_hi);
    l.style = curve_style(c, s);
    chart.add_line(std::move(l));
    legend.push_back({.label = algorithm_label(a.algorithms[i]), .line = curve_style(c, s)});
  }
  const double legend_h =
      draw_legend_row(fig.canvas, {14.0 * s, header_bottom + 2.0 * s}, options.width_px - 28.0 * s,
                      legend, FigureStyle{}.scaled(s))
          .height;
  const double top = header_bottom + legend_h + 4.0 * s;
  fig.layout = chart.draw(
      fig.canvas, {10.0 * s, top, options.width_px - 20.0 * s, options.height_px - top - 10.0 * s});
  return fig;
}

std::string joined(const std::string& a, const std::string& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return a + "; " + b;
}

Color shade(Color c, double f) {
  auto ch = [&](float v) { return static_cast<float>(std::clamp(v * f, 0.0, 1.0)); };
  return {ch(c.r), ch(c.g), ch(c.b), 1.0f};
}

// One map of the overview into `area`.
void draw_map(render::Canvas& canvas, const Rect& area, const SuiteMap& m,
              const render::Colormap& cmap, double s) {
  const terrain::Terrain& terrain = *m.terrain;
  const GeoBox& geo = terrain.frame().box();
  const SeabedRaster seabed = resample_seabed(terrain, 160);
  const terrain::ElevationGrid& grid = seabed.grid;
  auto raster = std::make_shared<render::Image>(grid.nx, grid.ny);
  const Color obstacle = Color::hex(0x8C8C8C);
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      const double depth = -grid.at(i, j);
      // Land darker than shallow water the vehicle cannot use: both are obstacles.
      const Color c = depth < 0.0 ? shade(obstacle, 0.8)
                      : depth < m.obstacle_depth_m
                          ? obstacle
                          : cmap.map(depth, std::max(0.0, seabed.shoalest_m), seabed.deepest_m);
      raster->set(i, grid.ny - 1 - j, c);
    }
  }
  // Title lines, then the map.
  const render::TextStyle title_style{.size_px = 14.0 * s, .color = Color::hex(0x1D2329)};
  const render::TextStyle sub_style{.size_px = 11.5 * s, .color = Color::hex(0x5C6670)};
  canvas.text(
      {area.left() + 4.0 * s, area.top() + 3.0 * s}, m.title,
      {.size_px = title_style.size_px, .color = title_style.color, .valign = render::VAlign::kTop});
  canvas.text(
      {area.left() + 4.0 * s, area.top() + 21.0 * s}, m.subtitle,
      {.size_px = sub_style.size_px, .color = sub_style.color, .valign = render::VAlign::kTop});
  const double lat_mid = 0.5 * (geo.lat_min_deg + geo.lat_max_deg);
  render::ChartOptions co;
  co.tick_font_px = 10.0 * s;
  co.label_font_px = 10.0 * s;
  co.aspect = 1.0 / std::cos(lat_mid * std::numbers::pi / 180.0);
  co.legend = render::LegendPlacement::kNone;
  co.x = {.min = geo.lon_min_deg,
          .max = geo.lon_max_deg,
          .nice = false,
          .target_ticks = 3,
          .step_format = [](double v, double step) { return format_longitude(v, step); },
          .grid = false};
  co.y = {.min = geo.lat_min_deg,
          .max = geo.lat_max_deg,
          .nice = false,
          .target_ticks = 3,
          .step_format = [](double v, double step) { return format_latitude(v, step); },
          .grid = false};
  render::Chart chart(co);
  chart.add_raster({.image = raster,
                    .x_min = geo.lon_min_deg,
                    .x_max = geo.lon_max_deg,
                    .y_min = geo.lat_min_deg,
                    .y_max = geo.lat_max_deg});
  render::LineSeries straight;
  straight.x = {m.start.lon_deg, m.goal.lon_deg};
  straight.y = {m.start.lat_deg, m.goal.lat_deg};
  straight.style = {.color = Color::hex(0x222222), .width_px = 1.4 * s, .dash = {6.0 * s, 4.0 * s}};
  chart.add_line(std::move(straight));
  if (m.path.size() >= 2) {
    render::LineSeries casing, path;
    for (const GeoPoint& p : m.path) {
      casing.x.push_back(p.lon_deg);
      casing.y.push_back(p.lat_deg);
    }
    path.x = casing.x;
    path.y = casing.y;
    casing.style = {
        .color = render::colors::kWhite, .width_px = 5.0 * s, .cap = render::LineCap::kRound};
    path.style = {.color = m.path_color, .width_px = 2.6 * s, .cap = render::LineCap::kRound};
    chart.add_line(std::move(casing));
    chart.add_line(std::move(path));
  }
  for (const auto& [p, c] :
       {std::pair{m.start, Color::hex(0x000000)}, std::pair{m.goal, Color::hex(0xD62728)}}) {
    chart.add_scatter({.x = {p.lon_deg},
                       .y = {p.lat_deg},
                       .style = {.size_px = 9.0 * s,
                                 .fill = c,
                                 .edge = render::colors::kWhite,
                                 .edge_width_px = 1.2 * s}});
  }
  const double top = area.top() + 38.0 * s;
  chart.draw(canvas, {area.left(), top, area.width, area.bottom() - top});
}

}  // namespace

void SuiteChartOptions::validate() const {
  check_size(width_px, "suite_chart", "width_px", 16, 16384);
  check_size(height_px, "suite_chart", "height_px", 16, 16384);
}

void SuiteOverviewOptions::validate() const {
  check_size(columns, "suite_overview", "columns", 1, 16);
  check_size(tile_width_px, "suite_overview", "tile_width_px", 120, 4096);
  check_size(tile_height_px, "suite_overview", "tile_height_px", 120, 4096);
  depth_colormap(colormap);
}

SuiteChartFigure performance_profile_figure(const results::SweepAnalysis& a,
                                            const SuiteChartOptions& options) {
  options.validate();
  if (a.profiles.empty()) throw std::invalid_argument("performance profile: no scenarios");
  double tau_max = 1.0;
  for (const auto& c : a.profiles) {
    for (const double x : c.x) tau_max = std::max(tau_max, x);
  }
  // A little room beyond the last rise, and at least a 10 % span so a suite of ties still draws.
  const double x_hi = std::max(1.1, 1.0 + 1.08 * (tau_max - 1.0));
  render::AxisOptions x{
      .label =
          "\u03C4: median length within this factor of the best "
          "algorithm's median (log scale)",
      .scale = render::AxisScale::kLog10,
      .min = 1.0,
      .max = x_hi,
      .nice = false,
      .step_format = [](double v, double step) { return render::format_number(v, step); }};
  const std::string title =
      options.title.empty() ? "Performance profiles (Dolan\u2013Mor\u00E9)" : options.title;
  const std::string subtitle = joined(
      fmt::format("share of the {} scenarios on which each algorithm's median run is within a "
                  "factor \u03C4 of the best median; failed medians never count",
                  a.scenarios.size()),
      options.subtitle);
  return draw_step_chart(a, a.profiles, 1.0, x_hi, std::move(x), "Share of scenarios", title,
                         subtitle, options);
}

SuiteChartFigure excess_ecdf_figure(const results::SweepAnalysis& a,
                                    const SuiteChartOptions& options) {
  options.validate();
  if (a.ecdfs.empty()) throw std::invalid_argument("excess ECDF: no runs");
  double hi = kMinExcessPct * 10.0;
  std::size_t clamped = 0, runs = 0;
  std::vector<stats::StepCurve> curves;
  for (const auto& c : a.ecdfs) {
    stats::StepCurve clipped;
    for (std::size_t k = 0; k < c.x.size(); ++k) {
      hi = std::max(hi, c.x[k]);
      // Steps at or below the axis start merge into one step there.
      const double x = std::max(c.x[k], kMinExcessPct);
      if (!clipped.x.empty() && clipped.x.back() == x) {
        clipped.y.back() = c.y[k];
      } else {
        clipped.x.push_back(x);
        clipped.y.push_back(c.y[k]);
      }
    }
    curves.push_back(std::move(clipped));
  }
  for (const auto& r : a.stats) runs += static_cast<std::size_t>(r.runs);
  // Runs at or below the axis start, from the ECDFs: the share there times the runs per curve.
  for (std::size_t i = 0; i < a.ecdfs.size(); ++i) {
    const double share = a.ecdfs[i].at(kMinExcessPct);
    std::size_t per_algorithm = 0;
    for (const auto& r : a.stats) {
      if (r.algorithm == a.algorithms[i]) per_algorithm += static_cast<std::size_t>(r.runs);
    }
    clamped += static_cast<std::size_t>(std::llround(share * static_cast<double>(per_algorithm)));
  }
  const double x_hi = std::pow(10.0, std::ceil(std::log10(hi * 1.05)));
  render::AxisOptions x{.label = "Excess length over the scenario's best known (%, log scale)",
                        .scale = render::AxisScale::kLog10,
                        .min = kMinExcessPct,
                        .max = x_hi,
                        .nice = false};
  const std::string title =
      options.title.empty() ? "Excess length of every run (empirical CDF)" : options.title;
  std::string sub = fmt::format(
      "{} runs over {} scenarios; a curve ends at the algorithm's success rate (failed runs never "
      "count)",
      runs, a.scenarios.size());
  if (clamped > 0) {
    sub += fmt::format("; {} run{} within {} % of the best known drawn at {} %", clamped,
                       clamped == 1 ? "" : "s", kMinExcessPct, kMinExcessPct);
  }
  return draw_step_chart(a, curves, kMinExcessPct, x_hi, std::move(x), "Share of runs", title,
                         joined(sub, options.subtitle), options);
}

render::Canvas suite_overview_figure(const std::vector<SuiteMap>& maps,
                                     const SuiteOverviewOptions& options) {
  options.validate();
  if (maps.empty()) throw std::invalid_argument("suite overview: no maps");
  for (const SuiteMap& m : maps) {
    if (m.terrain == nullptr) {
      throw std::invalid_argument(fmt::format("suite overview: map '{}' has no terrain", m.title));
    }
  }
  const int cols = std::min<int>(options.columns, static_cast<int>(maps.size()));
  const int rows = static_cast<int>((maps.size() + static_cast<std::size_t>(cols) - 1) /
                                    static_cast<std::size_t>(cols));
  const int width = cols * options.tile_width_px;
  const double s = figure_scale(options.tile_width_px * 2, options.tile_height_px * 2) * 0.75;
  // Header and legend first, measured, so the grid starts below them.
  render::Canvas probe(width, 100);
  const double header_h = draw_header(
      probe, options.title,
      "grey: obstacles (land, or seabed too shallow for the vehicle's clearance and depth "
      "limits); dashed: the straight line; colour: the shortest feasible run of the sweep",
      FigureStyle{}.scaled(s * 1.3));
  const std::vector<LegendItem> legend = {
      {.label = "obstacle", .fill = Color::hex(0x8C8C8C)},
      {.label = "straight line",
       .line =
           render::LineStyle{
               .color = Color::hex(0x222222), .width_px = 1.4 * s, .dash = {6.0 * s, 4.0 * s}}},
      {.label = "start",
       .marker = render::MarkerStyle{.size_px = 9.0 * s, .fill = Color::hex(0x000000)}},
      {.label = "goal",
       .marker = render::MarkerStyle{.size_px = 9.0 * s, .fill = Color::hex(0xD62728)}}};
  const double legend_h = draw_legend_row(probe, {14.0 * s, header_h}, width - 28.0 * s, legend,
                                          FigureStyle{}.scaled(s), false)
                              .height;
  const double grid_top = header_h + legend_h + 8.0 * s;
  const int height = static_cast<int>(std::ceil(grid_top)) + rows * options.tile_height_px;
  render::Canvas canvas(width, height);
  draw_header(canvas, options.title,
              "grey: obstacles (land, or seabed too shallow for the vehicle's clearance and depth "
              "limits); dashed: the straight line; colour: the shortest feasible run of the sweep",
              FigureStyle{}.scaled(s * 1.3));
  draw_legend_row(canvas, {14.0 * s, header_h}, width - 28.0 * s, legend, FigureStyle{}.scaled(s));
  const render::Colormap cmap = depth_colormap(options.colormap);
  for (std::size_t k = 0; k < maps.size(); ++k) {
    const int c = static_cast<int>(k % static_cast<std::size_t>(cols));
    const int r = static_cast<int>(k / static_cast<std::size_t>(cols));
    const Rect tile{static_cast<double>(c * options.tile_width_px) + 6.0 * s,
                    grid_top + r * options.tile_height_px + 4.0 * s,
                    options.tile_width_px - 12.0 * s, options.tile_height_px - 10.0 * s};
    draw_map(canvas, tile, maps[k], cmap, s);
  }
  return canvas;
}

const std::vector<std::string>& suite_figure_names() {
  static const std::vector<std::string> kNames = {"performance_profile", "excess_ecdf",
                                                  "suite_overview"};
  return kNames;
}

std::vector<std::string> write_suite_figures(const std::filesystem::path& dir,
                                             const results::SweepAnalysis& analysis,
                                             const std::vector<SuiteMap>& maps,
                                             const std::string& sweep_id,
                                             render::Renderer* renderer) {
  std::optional<render::Renderer> own;
  if (renderer == nullptr) renderer = &own.emplace();
  struct Pending {
    std::string name, title;
    render::Image image;
  };
  std::vector<Pending> pending;
  const SuiteChartFigure profile = performance_profile_figure(analysis);
  pending.push_back(
      {"performance_profile.png", "Performance profiles", renderer->render(profile.canvas)});
  const SuiteChartFigure ecdf = excess_ecdf_figure(analysis);
  pending.push_back({"excess_ecdf.png", "Excess length ECDF", renderer->render(ecdf.canvas)});
  pending.push_back(
      {"suite_overview.png", "Suite overview", renderer->render(suite_overview_figure(maps))});
  std::vector<std::string> names;
  for (Pending& p : pending) {
    render::PngOptions png;
    png.text = {{"Title", p.title},
                {"Software", fmt::format("auvplan {} ({})", version(), git_commit())},
                {"auvplan:sweep_id", sweep_id}};
    render::write_png(dir / p.name, p.image, png);
    names.push_back(p.name);
  }
  return names;
}

}  // namespace auvplan::figures
