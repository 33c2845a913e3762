// SPDX-License-Identifier: MIT
#include "figures/profile.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "core/geodesic.h"
#include "render/chart.h"
#include "render/ticks.h"

namespace auvplan::figures {
namespace {

using render::Color;

void check_size(int v, const char* name) {
  if (v < 16 || v > 16384) {
    throw std::invalid_argument(fmt::format("profile.{} must be in [16, 16384], got {}", name, v));
  }
}

}  // namespace

void ProfileFigureOptions::validate() const {
  check_size(width_px, "width_px");
  check_size(height_px, "height_px");
  if (samples < 2) throw std::invalid_argument(fmt::format("profile.samples must be >= 2, got {}", samples));
}

DepthProfile depth_profile(const terrain::Terrain& terrain, std::span<const LocalPoint> path,
                           int samples) {
  if (path.size() < 2) {
    throw std::invalid_argument(fmt::format("depth profile: the path needs >= 2 points, got {}", path.size()));
  }
  if (samples < 2) throw std::invalid_argument(fmt::format("depth profile: samples must be >= 2, got {}", samples));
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
      add(along + t * seg_len[k], {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)});
    }
    along += seg_len[k];
  }
  p.vertex_along_km.push_back(along);
  add(along, path.back());

  std::size_t best = 0;
  for (std::size_t i = 1; i < p.along_km.size(); ++i) {
    if (p.seabed_depth_m[i] - p.path_depth_m[i] < p.seabed_depth_m[best] - p.path_depth_m[best]) best = i;
  }
  p.min_clearance_m = p.seabed_depth_m[best] - p.path_depth_m[best];
  p.min_clearance_along_km = p.along_km[best];
  p.min_clearance_depth_m = p.path_depth_m[best];
  return p;
}

ProfileFigure profile_figure(const terrain::Terrain& terrain, const PathFigureData& data,
                              const ProfileFigureOptions& options) {
  options.validate();
  if (data.paths.empty()) throw std::invalid_argument("profile figure: no path to draw");
  const FigurePath& primary = data.paths.front();
  ProfileFigure fig{render::Canvas(options.width_px, options.height_px), {},
                    depth_profile(terrain, primary.points, options.samples)};
  const DepthProfile& p = fig.profile;
  render::Canvas& canvas = fig.canvas;
  const double s = figure_scale(options.width_px, options.height_px);

  const std::string title = data.title.empty() ? "Depth profile along the path"
                                               : fmt::format("{}: depth profile along the path", data.title);
  std::string subtitle = fmt::format("Path length {:.1f} km (true horizontal distance)", p.length_km);
  if (data.min_clearance_m > 0.0) {
    subtitle += fmt::format("; required clearance {} m", render::format_number(data.min_clearance_m, 0.1));
  }
  // Said here as well as at its bracket: on a small plot there may be no clear spot for the
  // label, which then is left out rather than drawn over the data.
  subtitle += fmt::format("; minimum clearance {:.1f} m at {:.1f} km", p.min_clearance_m, p.min_clearance_along_km);
  const double header_bottom = draw_header(canvas, title, subtitle, s);
  render::ChartOptions co;
  co.tick_font_px = 13.0 * s;
  co.label_font_px = 14.0 * s;
  co.title_font_px = 17.0 * s;
  co.legend_font_px = 13.0 * s;
  co.x.label = "Along-track distance (km)";
  co.x.nice = false;
  // A little room at both ends so the start and goal markers are not cut by the frame.
  co.x.min = -0.012 * std::max(p.length_km, 1e-6);
  co.x.max = 1.012 * std::max(p.length_km, 1e-6);
  co.x.grid = true;
  co.y.label = "Depth (m)";
  co.y.reversed = true;  // depth grows downwards
  co.y.min = 0.0;
  double deepest = 0.0;
  for (std::size_t i = 0; i < p.along_km.size(); ++i) {
    deepest = std::max({deepest, p.seabed_depth_m[i], p.path_depth_m[i]});
  }
  // Room below the deepest seabed so the fill reads as rock, rounded to a whole tick.
  co.y.max = render::nice_bounds(0.0, deepest * 1.08 + 1.0, 6).second;
  // The legend goes in a row above the plot: inside, every corner holds the seabed fill, the
  // path or an endpoint marker on some profile.
  co.legend = render::LegendPlacement::kNone;
  std::vector<LegendItem> legend;
  render::Chart chart(co);

  // Seabed: the profile closed along the bottom of the axis.
  render::PolygonSeries seabed;
  seabed.label = "Seabed";
  seabed.color = Color::hex(0x9C8A6E);
  chunk_fill_to(p.along_km, p.seabed_depth_m, *co.y.max, 32, &seabed.x, &seabed.y);
  legend.push_back({.label = seabed.label, .fill = seabed.color});
  chart.add_polygon(std::move(seabed));

  if (data.min_clearance_m > 0.0) {
    render::BandSeries band;
    band.label = fmt::format("Within {} m of the seabed",
                             render::format_number(data.min_clearance_m, data.min_clearance_m < 10 ? 0.1 : 1.0));
    band.color = Color::hex(0xE69F00, 0.45f);
    std::vector<double> lower;
    lower.reserve(p.seabed_depth_m.size());
    for (double d : p.seabed_depth_m) lower.push_back(std::max(0.0, d - data.min_clearance_m));
    chunk_band(p.along_km, lower, p.seabed_depth_m, 32, &band.x, &band.lower, &band.upper);
    legend.push_back({.label = band.label, .fill = band.color});
    chart.add_band(std::move(band));
  }

  render::LineSeries line;
  line.label = primary.label.empty() ? "Path" : fmt::format("Path ({})", primary.label);
  line.x = p.along_km;
  line.y = p.path_depth_m;
  line.style = {.color = primary.color, .width_px = 2.4 * s, .cap = render::LineCap::kRound};
  legend.push_back({.label = line.label, .line = line.style});
  chart.add_line(std::move(line));

  // Route points as small markers on the line: where the optimizer's decision variables are. On
  // a trajectory each sits at the along-track distance of the trajectory sample nearest to it
  // (horizontally), at its own depth, so a route point the trajectory stage left shows as such.
  render::ScatterSeries vertices;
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
  vertices.label = "Route points";
  vertices.style = route_marker_style(primary.color, s);
  if (!vertices.x.empty()) {
    legend.push_back({.label = vertices.label, .marker = vertices.style});
    chart.add_scatter(std::move(vertices));
  }

  render::ScatterSeries start;
  start.label = "Start";
  start.x = {0.0};
  start.y = {-primary.points.front().z};
  start.style = {.shape = render::MarkerShape::kCircle, .size_px = 11.0 * s, .fill = render::colors::kBlack,
                 .edge = render::colors::kWhite, .edge_width_px = 1.2 * s};
  legend.push_back({.label = start.label, .marker = start.style});
  chart.add_scatter(std::move(start));
  render::ScatterSeries goal;
  goal.label = "Goal";
  goal.x = {p.length_km};
  goal.y = {-primary.points.back().z};
  goal.style = {.shape = render::MarkerShape::kCircle, .size_px = 11.0 * s, .fill = render::colors::kRed,
                .edge = render::colors::kWhite, .edge_width_px = 1.2 * s};
  legend.push_back({.label = goal.label, .marker = goal.style});
  chart.add_scatter(std::move(goal));

  // A column beside the plot (profiles are wide), or a row above it when the column would be
  // taller than the plot area (small images).
  const render::Rect column = draw_legend_row(canvas, {0.0, 0.0}, 0.0, legend, s, false);
  const double full_h = options.height_px - header_bottom - 10.0 * s;
  const bool as_column = column.height <= full_h - 40.0 * s && column.width < 0.35 * options.width_px;
  double chart_top = header_bottom;
  double chart_w = options.width_px - 20.0 * s;
  if (as_column) {
    chart_w -= column.width + 14.0 * s;
  } else {
    fig.legend_box = draw_legend_row(canvas, {14.0 * s, header_bottom + 2.0 * s}, options.width_px - 28.0 * s,
                                     legend, s);
    chart_top += fig.legend_box.height + 4.0 * s;
  }
  const render::Rect area{10.0 * s, chart_top, chart_w, options.height_px - chart_top - 10.0 * s};
  fig.layout = chart.draw(canvas, area);
  const render::ChartLayout& layout = fig.layout;
  if (as_column) {
    fig.legend_box = draw_legend_row(canvas, {area.right() + 14.0 * s, layout.plot.top()}, 0.0, legend, s);
  }

  // Minimum clearance: a bracket from the path down to the seabed and its value beside it.
  const double x = p.min_clearance_along_km;
  const render::Vec2 top = layout.to_px(x, p.min_clearance_depth_m);
  const render::Vec2 bottom = layout.to_px(x, p.min_clearance_depth_m + p.min_clearance_m);
  const render::LineStyle bracket{.color = Color::hex(0x222222), .width_px = 1.4 * s};
  canvas.push_clip(layout.plot);
  canvas.line(top, bottom, bracket);
  const double tick = 5.0 * s;
  canvas.line({top.x - tick, top.y}, {top.x + tick, top.y}, bracket);
  canvas.line({bottom.x - tick, bottom.y}, {bottom.x + tick, bottom.y}, bracket);
  canvas.pop_clip();
  const std::string text = fmt::format("Minimum clearance {:.1f} m", p.min_clearance_m);
  const double font = 13.0 * s;
  const render::TextStyle ts{.size_px = font, .color = Color::hex(0x222222),
                             .halign = render::HAlign::kCenter, .valign = render::VAlign::kMiddle};
  const render::TextMetrics tm = canvas.measure_text(text, font);
  // The first spot, searching outwards from the bracket, where the label touches neither the
  // path nor the seabed line nor the legend; a leader line joins them.
  std::vector<render::Vec2> curve;
  for (std::size_t i = 0; i < p.along_km.size(); ++i) {
    curve.push_back(layout.to_px(p.along_km[i], p.path_depth_m[i]));
    curve.push_back(layout.to_px(p.along_km[i], p.seabed_depth_m[i]));
  }
  const render::Vec2 mid{top.x, 0.5 * (top.y + bottom.y)};
  const render::Rect inner = layout.plot.inset(4.0 * s);
  auto clear = [&](const render::Rect& box) {
    if (box.left() < inner.left() || box.right() > inner.right() || box.top() < inner.top() ||
        box.bottom() > inner.bottom()) {
      return false;
    }
    if (layout.legend_box && layout.legend_box->overlaps(box)) return false;
    for (const render::Vec2& q : curve) {
      if (box.contains(q)) return false;
    }
    return true;
  };
  render::Vec2 anchor{mid.x, mid.y - 40.0 * s};
  bool found = false;
  for (int ring = 1; ring <= 24 && !found; ++ring) {
    const double r = ring * 16.0 * s;
    for (int k = 0; k < 16 && !found; ++k) {
      // Above first (water), then the sides, then below.
      static constexpr double kAngles[] = {90, 60, 120, 30, 150, 0, 180, 45, 135, 15, 165, 300, 240, 270, 330, 210};
      const double a = kAngles[k] * std::numbers::pi / 180.0;
      const render::Vec2 c{mid.x + 1.6 * r * std::cos(a), mid.y - r * std::sin(a)};
      const render::Rect box{c.x - 0.5 * tm.width - 4.0 * s, c.y - 0.5 * tm.height() - 3.0 * s,
                             tm.width + 8.0 * s, tm.height() + 6.0 * s};
      if (clear(box)) {
        anchor = c;
        found = true;
      }
    }
  }
  const render::Rect box{anchor.x - 0.5 * tm.width - 4.0 * s, anchor.y - 0.5 * tm.height() - 3.0 * s,
                         tm.width + 8.0 * s, tm.height() + 6.0 * s};
  // Leader from the box edge nearest the bracket.
  const render::Vec2 from{std::clamp(mid.x, box.left(), box.right()), std::clamp(mid.y, box.top(), box.bottom())};
  if (found) {
    canvas.line(from, mid, {.color = Color::hex(0x555555), .width_px = 1.0 * s});
    canvas.fill_rect(box, Color::hex(0xFFFFFF, 0.9f));
    canvas.stroke_rect(box, {.color = Color::hex(0x888888), .width_px = 0.8 * s});
    canvas.text(anchor, text, ts);
  }
  return fig;
}

}  // namespace auvplan::figures
