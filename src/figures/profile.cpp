// SPDX-License-Identifier: MIT
#include "figures/profile.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

#include "core/geodesic.h"
#include "figures/furniture.h"
#include "render/chart.h"
#include "render/ticks.h"

namespace auvplan::figures {
namespace {

// Layout: along-track distance on x (a little room at both ends so the start and goal markers are
// not cut by the frame), depth growing downwards on y, with room below the deepest seabed so the
// fill reads as rock, rounded to a whole tick. The legend goes outside the plot: inside, every
// corner holds the seabed fill, the path or an endpoint marker on some profile.
render::ChartOptions profile_chart_options(const DepthProfile& p, const FigureStyle& style) {
  render::ChartOptions co = style.chart_options();
  co.x.label = "Along-track distance (km)";
  co.x.nice = false;
  co.x.min = -0.012 * std::max(p.length_km, 1e-6);
  co.x.max = 1.012 * std::max(p.length_km, 1e-6);
  co.x.grid = true;
  co.y.label = "Depth (m)";
  co.y.reversed = true;
  double deepest = 0.0, highest = 0.0;
  for (std::size_t i = 0; i < p.along_km.size(); ++i) {
    deepest = std::max({deepest, p.seabed_depth_m[i], p.path_depth_m[i]});
    highest = std::min({highest, p.seabed_depth_m[i], p.path_depth_m[i]});
  }
  // Land and anything above the sea surface stay inside the axis, not cut off at 0 m.
  co.y.min = highest < 0.0 ? -render::nice_bounds(0.0, -highest * 1.08 + 1.0, 6).second : 0.0;
  co.y.max = render::nice_bounds(0.0, deepest * 1.08 + 1.0, 6).second;
  co.legend = render::LegendPlacement::kNone;
  return co;
}

// Data layers, bottom to top: the seabed (the profile closed along the bottom of the axis), the
// band closer than the required clearance, the path, its route points (where the optimizer's
// decision variables are), start and goal. Returns the legend entries.
std::vector<LegendItem> add_profile_layers(render::Chart& chart, const DepthProfile& p,
                                           const PathFigureData& data, double floor_depth,
                                           const FigureStyle& style) {
  const FigurePath& primary = data.paths.front();
  std::vector<LegendItem> legend;
  render::PolygonSeries seabed{.label = "Seabed", .color = style.chart.seabed};
  chunk_fill_to(p.along_km, p.seabed_depth_m, floor_depth, 32, &seabed.x, &seabed.y);
  legend.push_back({.label = seabed.label, .fill = seabed.color});
  chart.add_polygon(std::move(seabed));
  if (data.min_clearance_m > 0.0) {
    render::BandSeries band;
    band.label = fmt::format(
        "Within {} m of the seabed",
        render::format_number(data.min_clearance_m, data.min_clearance_m < 10 ? 0.1 : 1.0));
    band.color = style.chart.clearance_band;
    std::vector<double> lower;
    lower.reserve(p.seabed_depth_m.size());
    for (double d : p.seabed_depth_m) lower.push_back(std::max(0.0, d - data.min_clearance_m));
    chunk_band(p.along_km, lower, p.seabed_depth_m, 32, &band.x, &band.lower, &band.upper);
    legend.push_back({.label = band.label, .fill = band.color});
    chart.add_band(std::move(band));
  }
  render::LineSeries line{
      .label = primary.label.empty() ? "Path" : fmt::format("Path ({})", primary.label),
      .x = p.along_km,
      .y = p.path_depth_m,
      .style = {.color = primary.color,
                .width_px = style.px(style.chart.profile_line),
                .cap = render::LineCap::kRound}};
  legend.push_back({.label = line.label, .line = line.style});
  chart.add_line(std::move(line));
  // Route points as small markers on the line: where the optimizer's decision variables are. On
  // a trajectory each sits at the along-track distance of the trajectory sample nearest to it
  // (horizontally), at its own depth, so a route point the trajectory stage left shows as such.
  render::ScatterSeries vertices{.label = "Route points",
                                 .style = style.route_point_marker(primary.color)};
  if (primary.route.empty()) {
    for (std::size_t k = 1; k + 1 < primary.points.size(); ++k) {
      vertices.x.push_back(p.vertex_along_km[k]);
      vertices.y.push_back(-primary.points[k].z);
    }
  } else {
    for (std::size_t k = 1; k + 1 < primary.route.size(); ++k) {
      const LocalPoint& r = primary.route[k];
      std::size_t nearest = 0;
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < primary.points.size(); ++i) {
        const double d = std::hypot(primary.points[i].x - r.x, primary.points[i].y - r.y);
        if (d < best) best = d, nearest = i;
      }
      vertices.x.push_back(p.vertex_along_km[nearest]);
      vertices.y.push_back(-r.z);
    }
  }
  if (!vertices.x.empty()) {
    legend.push_back({.label = vertices.label, .marker = vertices.style});
    chart.add_scatter(std::move(vertices));
  }
  for (const auto& [label, end, x, y] :
       {std::tuple{"Start", Endpoint::kStart, 0.0, -primary.points.front().z},
        std::tuple{"Goal", Endpoint::kGoal, p.length_km, -primary.points.back().z}}) {
    render::ScatterSeries m{.label = label,
                            .x = {x},
                            .y = {y},
                            .style = style.endpoint_marker(end, MarkerPlace::kChart)};
    legend.push_back({.label = m.label, .marker = m.style});
    chart.add_scatter(std::move(m));
  }
  return legend;
}

// Annotation: the minimum clearance as a bracket from the path down to the seabed, and its value
// in a callout at the first spot, searching outwards from the bracket, that touches neither the
// path nor the seabed line nor the legend (left out when there is none: the subtitle says it).
void draw_clearance_callout(render::Canvas& canvas, const render::ChartLayout& layout,
                            const DepthProfile& p, double required, const FigureStyle& style) {
  const double x = p.min_clearance_along_km;
  const render::Vec2 top = layout.to_px(x, p.min_clearance_depth_m);
  const render::Vec2 bottom = layout.to_px(x, p.min_clearance_depth_m + p.min_clearance_m);
  const render::LineStyle bracket{.color = style.callout.bracket,
                                  .width_px = style.px(style.callout.bracket_width)};
  canvas.push_clip(layout.plot);
  canvas.line(top, bottom, bracket);
  const double tick = style.px(style.callout.bracket_tick);
  canvas.line({top.x - tick, top.y}, {top.x + tick, top.y}, bracket);
  canvas.line({bottom.x - tick, bottom.y}, {bottom.x + tick, bottom.y}, bracket);
  canvas.pop_clip();
  std::string text =
      fmt::format("Minimum clearance {} m", format_clearance(p.min_clearance_m, required));
  if (p.min_clearance_m < 0.0) {
    text += " (below the seabed)";
  } else if (p.min_clearance_m < required) {
    text += fmt::format(" (< {} m required)", render::format_number(required, 0.1));
  }
  std::vector<render::Vec2> curve;
  for (std::size_t i = 0; i < p.along_km.size(); ++i) {
    curve.push_back(layout.to_px(p.along_km[i], p.path_depth_m[i]));
    curve.push_back(layout.to_px(p.along_km[i], p.seabed_depth_m[i]));
  }
  const render::Vec2 mid{top.x, 0.5 * (top.y + bottom.y)};
  const render::Rect inner = layout.plot.inset(style.px(style.callout.clearance));
  auto clear = [&](const render::Rect& box) {
    if (box.left() < inner.left() || box.right() > inner.right() || box.top() < inner.top() ||
        box.bottom() > inner.bottom()) {
      return false;
    }
    if (layout.legend_box && layout.legend_box->overlaps(box)) return false;
    return std::none_of(curve.begin(), curve.end(),
                        [&](const render::Vec2& q) { return box.contains(q); });
  };
  for (int ring = 1; ring <= 24; ++ring) {
    const double r = ring * style.callout.ring_step * style.scale;
    // Above first (water), then the sides, then below.
    static constexpr double kAngles[] = {90,  60, 120, 30,  150, 0,   180, 45,
                                         135, 15, 165, 300, 240, 270, 330, 210};
    for (const double deg : kAngles) {
      const double a = deg * std::numbers::pi / 180.0;
      const render::Vec2 c{mid.x + 1.6 * r * std::cos(a), mid.y - r * std::sin(a)};
      if (clear(callout_box(canvas, c, text, style))) {
        draw_callout(canvas, c, mid, text, style);
        return;
      }
    }
  }
}

std::string profile_caption(const PathFigureData& data, const DepthProfile& p, bool above_sea) {
  const FigurePath& f = data.paths.front();
  std::string c = fmt::format(
      "Depth profile along the featured path ({}, {}): its depth against along-track "
      "distance, the seabed under it filled",
      f.label.empty() ? "path" : f.label, data.featured_note);
  if (data.min_clearance_m > 0.0) {
    c += fmt::format(", the band within {} m of the seabed shaded",
                     render::format_number(data.min_clearance_m, 0.1));
  }
  c += ", route points as small circles";
  if (p.min_clearance_m < data.min_clearance_m) {
    c += fmt::format("; red where it is closer than {} m to the seabed",
                     render::format_number(data.min_clearance_m, 0.1));
  }
  if (above_sea) c += "; the sea surface at 0 m";
  c += fmt::format("; the minimum clearance, {} m at {:.1f} km, bracketed.",
                   format_clearance(p.min_clearance_m, data.min_clearance_m),
                   p.min_clearance_along_km);
  return c;
}

}  // namespace

DepthProfile depth_profile(const terrain::Terrain& terrain, std::span<const LocalPoint> path,
                           int samples) {
  if (path.size() < 2) {
    throw std::invalid_argument(
        fmt::format("depth profile: the path needs >= 2 points, got {}", path.size()));
  }
  if (samples < 2)
    throw std::invalid_argument(
        fmt::format("depth profile: samples must be >= 2, got {}", samples));
  // Distances are real: each leg's geodesic between its ends (core/geodesic.h), the same
  // geometry as length_km; samples within a leg are spread by the leg's fraction.
  const std::vector<GeoPoint> geo = terrain.frame().geo_from_local(path);
  std::vector<double> seg_len(path.size() - 1);  // kilometres
  double total = 0.0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    seg_len[k] = geodesic_distance_m(geo[k], geo[k + 1]) / 1000.0;
    total += seg_len[k];
  }
  DepthProfile p;
  p.length_km = total;
  const double step = total > 0.0 ? total / (samples - 1) : 1.0;
  auto add = [&](double along, const LocalPoint& q) {
    p.along_km.push_back(along);
    p.path_depth_m.push_back(-q.z);
    p.seabed_depth_m.push_back(-terrain.elevation(q.x, q.y));
  };
  double along = 0.0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const LocalPoint& a = path[k];
    const LocalPoint& b = path[k + 1];
    p.vertex_along_km.push_back(along);
    add(along, a);
    // Interior samples at the even spacing; every vertex is a sample too, so kinks are exact.
    const int n = static_cast<int>(std::ceil(seg_len[k] / step - 1e-9));
    for (int s = 1; s < n; ++s) {
      const double t = static_cast<double>(s) / n;
      add(along + t * seg_len[k],
          {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)});
    }
    along += seg_len[k];
  }
  p.vertex_along_km.push_back(along);
  add(along, path.back());

  std::size_t best = 0;
  for (std::size_t i = 1; i < p.along_km.size(); ++i) {
    if (p.seabed_depth_m[i] - p.path_depth_m[i] < p.seabed_depth_m[best] - p.path_depth_m[best])
      best = i;
  }
  p.min_clearance_m = p.seabed_depth_m[best] - p.path_depth_m[best];
  p.min_clearance_along_km = p.along_km[best];
  p.min_clearance_depth_m = p.path_depth_m[best];
  return p;
}

ProfileFigure profile_figure(const terrain::Terrain& terrain, const PathFigureData& data,
                             const FigureSpec& spec) {
  spec.validate("profile");
  if (data.paths.empty()) throw std::invalid_argument("profile figure: no path to draw");
  ProfileFigure fig{render::Canvas(spec.width_px, spec.height_px),
                    {},
                    depth_profile(terrain, data.paths.front().points, spec.profile_samples)};
  const DepthProfile& p = fig.profile;
  render::Canvas& canvas = fig.canvas;
  const FigureStyle style = spec.scaled_style();

  const std::string title = data.title.empty()
                                ? "Depth profile along the path"
                                : fmt::format("{}: depth profile along the path", data.title);
  std::string subtitle =
      fmt::format("Path length {:.1f} km (true horizontal distance)", p.length_km);
  if (data.min_clearance_m > 0.0) {
    subtitle +=
        fmt::format("; required clearance {} m", render::format_number(data.min_clearance_m, 0.1));
  }
  // Said here as well as at its bracket: on a small plot there may be no clear spot for the
  // label, which then is left out rather than drawn over the data.
  subtitle += fmt::format("; minimum clearance {} m at {:.1f} km",
                          format_clearance(p.min_clearance_m, data.min_clearance_m),
                          p.min_clearance_along_km);
  const double header_bottom = draw_header(canvas, title, subtitle, style);
  render::Chart chart(profile_chart_options(p, style));
  const std::vector<LegendItem> legend =
      add_profile_layers(chart, p, data, *chart.options().y.max, style);

  // A legend column beside the plot (profiles are wide), or a row above it when the column would
  // be taller than the plot area (small images).
  const double margin = style.px(style.page.chart_margin),
               gap = style.px(style.chart.legend_column_gap);
  const render::Rect column = draw_legend_row(canvas, {0.0, 0.0}, 0.0, legend, style, false);
  const double full_h = spec.height_px - header_bottom - margin;
  const bool as_column = column.height <= full_h - style.px(style.chart.legend_column_slack) &&
                         column.width < style.chart.legend_column_max_fraction * spec.width_px;
  double chart_top = header_bottom;
  double chart_w = spec.width_px - 2.0 * margin;
  if (as_column) {
    chart_w -= column.width + gap;
  } else {
    fig.legend_box = draw_page_legend(canvas, header_bottom, legend, style);
    chart_top += fig.legend_box.height + style.px(style.page.below_legend);
  }
  const render::Rect area{margin, chart_top, chart_w, spec.height_px - chart_top - margin};
  fig.layout = chart.draw(canvas, area);
  if (as_column) {
    fig.legend_box =
        draw_legend_row(canvas, {area.right() + gap, fig.layout.plot.top()}, 0.0, legend, style);
  }
  draw_clearance_callout(canvas, fig.layout, p, data.min_clearance_m, style);
  fig.caption = profile_caption(data, p, *chart.options().y.min < 0.0);
  return fig;
}

}  // namespace auvplan::figures
