// SPDX-License-Identifier: MIT
#include "figures/plan_view.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

#include "core/geodesic.h"
#include "figures/contour_labels.h"
#include "figures/contours.h"
#include "figures/furniture.h"
#include "figures/relief.h"
#include "render/ticks.h"

namespace auvplan::figures {
namespace {

using render::Color;
using render::Rect;
using render::Vec2;

// Hill shading: slopes exaggerated until the relief spans about this fraction of the region's
// width (true slopes of a 9 km grid are a few percent at most), lit from the north-west 45° up.
constexpr double kShadeRelief = 0.3;
constexpr double kLight[3] = {-0.5, 0.5, std::numbers::sqrt2 / 2.0};
constexpr double kShadeStrength = 0.7;
constexpr double kShadeMin = 0.55, kShadeMax = 1.2;

Color shade(Color c, double f) {
  auto ch = [&](float v) { return static_cast<float>(std::clamp(v * f, 0.0, 1.0)); };
  return {ch(c.r), ch(c.g), ch(c.b), 1.0f};
}

// The map's frame: the region, grown to take in any path on or beyond its edge. Optimizers clamp
// route points to the search box, which is the region, so a path can run along the edge; drawn
// on the frame itself half its line would be cut off. Outside the region is grey.
struct MapView {
  double lon0, lon1, lat0, lat1;  // the view, degrees
  bool on_edge = false;           // a path touches the region's edge: the view is grown
  double x_per_deg, y_per_deg;    // planning-frame units per degree (at the centre if projected)
  double m_per_deg_lon, m_per_deg_lat;  // ground metres per degree at the centre (geodesic)
};

// Ground metres per degree at the region's centre, on the ellipsoid: the scale bar's and, in a
// projected frame, the map's shape.
std::pair<double, double> metres_per_degree(const GeoBox& geo) {
  const double lon_c = geo.center_lon_deg(), lat_c = geo.center_lat_deg();
  return {geodesic_distance_m({lon_c - 0.005, lat_c, 0.0}, {lon_c + 0.005, lat_c, 0.0}) / 0.01,
          geodesic_distance_m({lon_c, lat_c - 0.005, 0.0}, {lon_c, lat_c + 0.005, 0.0}) / 0.01};
}

MapView map_view(const LocalFrame& frame, const terrain::Rect& region,
                 const std::vector<FigurePath>& paths) {
  const GeoBox& geo = frame.box();
  const double lon_span = geo.lon_max_deg - geo.lon_min_deg,
               lat_span = geo.lat_max_deg - geo.lat_min_deg;
  const auto [m_lon, m_lat] = metres_per_degree(geo);
  // The map is drawn in longitude and latitude: in the equirectangular frame that is the frame's
  // own rectangle; in a projected one a degree is as long as on the ground at the centre.
  const double c = frame.horizontal_compression();
  const bool projected = !frame.axis_aligned();
  MapView v{geo.lon_min_deg,
            geo.lon_max_deg,
            geo.lat_min_deg,
            geo.lat_max_deg,
            false,
            projected ? m_lon / c : (region.x_max - region.x_min) / lon_span,
            projected ? m_lat / c : (region.y_max - region.y_min) / lat_span,
            m_lon,
            m_lat};
  const double tol = 0.004 * std::max(lon_span, lat_span);
  for (const FigurePath& p : paths) {
    for (const LocalPoint& q : p.points) {
      const GeoPoint g = frame.geo_from_local(q);
      v.on_edge = v.on_edge || g.lon_deg < geo.lon_min_deg + tol ||
                  g.lon_deg > geo.lon_max_deg - tol || g.lat_deg < geo.lat_min_deg + tol ||
                  g.lat_deg > geo.lat_max_deg - tol;
      v.lon0 = std::min(v.lon0, g.lon_deg);
      v.lon1 = std::max(v.lon1, g.lon_deg);
      v.lat0 = std::min(v.lat0, g.lat_deg);
      v.lat1 = std::max(v.lat1, g.lat_deg);
    }
  }
  if (v.on_edge) {
    const double pad = 0.03 * std::max(v.lon1 - v.lon0, v.lat1 - v.lat0);
    v.lon0 -= pad;
    v.lon1 += pad;
    v.lat0 -= pad;
    v.lat1 += pad;
  }
  return v;
}

// Relief colours (land on a scale of its own), row 0 at the north edge, optionally hill-shaded.
// `ground_extent_m` is the region's larger side and `m_per_x`, `m_per_y` the ground metres per unit
// of the raster's x and y (planning-frame units × compression, or degrees × metres per degree).
std::shared_ptr<render::Image> depth_raster(const SeabedRaster& seabed, double ground_extent_m,
                                            double m_per_x, double m_per_y, const FigureSpec& spec,
                                            const ReliefColors& colors) {
  const terrain::ElevationGrid& grid = seabed.grid;
  const int nx = grid.nx, ny = grid.ny;
  const double shoalest = seabed.shoalest_m, deepest = seabed.deepest_m;
  auto raster = std::make_shared<render::Image>(nx, ny);
  const double relief = deepest - shoalest;
  const double z_factor =
      relief > 0.0 ? std::max(1.0, kShadeRelief * ground_extent_m / relief) : 1.0;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      Color c = colors.at_depth(-grid.at(i, j));
      if (spec.hillshade && relief > 0.0) {
        const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, nx - 1);
        const int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, ny - 1);
        const double gx =
            (grid.at(i1, j) - grid.at(i0, j)) / ((i1 - i0) * grid.dx * m_per_x) * z_factor;
        const double gy =
            (grid.at(i, j1) - grid.at(i, j0)) / ((j1 - j0) * grid.dy * m_per_y) * z_factor;
        const double norm = std::sqrt(gx * gx + gy * gy + 1.0);
        const double lambert = (-gx * kLight[0] - gy * kLight[1] + kLight[2]) / norm;
        // 1 on flat ground, so a flat seabed keeps exactly its colour.
        c = shade(c,
                  std::clamp(1.0 + kShadeStrength * (lambert - kLight[2]), kShadeMin, kShadeMax));
      }
      raster->set(i, ny - 1 - j, c);
    }
  }
  return raster;
}

// What the map shows, said once for the subtitle and the caption (so they cannot disagree with
// what is drawn).
struct MapFacts {
  double shoalest, deepest, contour_interval;
  bool on_edge, depth_coded, has_muted, collisions;
};

std::string plan_view_subtitle(const MapFacts& f) {
  // Land (negative depth) is named as such rather than printed as a negative depth.
  std::string subtitle =
      f.shoalest >= 0.0 ? fmt::format("Seabed depth {:.0f}\u2013{:.0f} m", f.shoalest, f.deepest)
                        : fmt::format(
                              "Seabed down to {:.0f} m deep, land up to {:.0f} m above sea level "
                              "(heavy line: coast)",
                              f.deepest, -f.shoalest);
  if (f.contour_interval > 0.0) {
    subtitle += fmt::format("; contours every {} m",
                            render::format_number(f.contour_interval, f.contour_interval));
  }
  if (f.on_edge) subtitle += "; grey: outside the region, whose edge bounds the search";
  return subtitle;
}

std::string plan_view_caption(const PathFigureData& data, const MapFacts& f) {
  std::vector<std::string> parts;
  parts.push_back(
      f.shoalest >= 0.0
          ? fmt::format("Seabed depth {:.0f}\u2013{:.0f} m in colour, hill-shaded", f.shoalest,
                        f.deepest)
          : fmt::format(
                "Relief in colour, hill-shaded: the sea by depth to {:.0f} m, land on a scale of "
                "its own up to {:.0f} m, the coast as a heavy line",
                f.deepest, -f.shoalest));
  if (f.contour_interval > 0.0) {
    parts.push_back(fmt::format("contours every {} m",
                                render::format_number(f.contour_interval, f.contour_interval)));
  }
  if (!data.paths.empty()) {
    const FigurePath& p = data.paths.front();
    std::string featured = fmt::format(
        "the featured path ({}, {}) {}", p.label.empty() ? "path" : p.label, data.featured_note,
        f.depth_coded ? "coloured by its own depth" : "in its colour, drawn on top");
    if (f.collisions)
      featured += fmt::format(", red crosses where it is closer than {} m to the seabed",
                              render::format_number(data.min_clearance_m, 0.1));
    parts.push_back(featured);
  }
  if (f.has_muted)
    parts.push_back("the best path of each other algorithm thin and dashed beneath it");
  std::string ends = "start black, goal red";
  if (!data.start_problem.empty())
    ends += fmt::format("; the start is invalid ({}), drawn hollow", data.start_problem);
  if (!data.goal_problem.empty())
    ends += fmt::format("; the goal is invalid ({}), drawn hollow", data.goal_problem);
  parts.push_back(ends);
  if (f.on_edge) parts.push_back("grey outside the region, whose edge bounds the search");
  std::string caption = "Plan view";
  for (std::size_t i = 0; i < parts.size(); ++i) caption += (i == 0 ? ": " : "; ") + parts[i];
  return caption + ".";
}

render::ChartOptions map_chart_options(const MapView& view, const ReliefColors& relief,
                                       const FigureStyle& style) {
  render::ChartOptions co = style.chart_options();
  co.x = {.label = "Longitude",
          .min = view.lon0,
          .max = view.lon1,
          .nice = false,
          .target_ticks = 6,
          .step_format = format_longitude,
          .grid = false};
  co.y = {.label = "Latitude",
          .min = view.lat0,
          .max = view.lat1,
          .nice = false,
          .target_ticks = 6,
          .step_format = format_latitude,
          .grid = false};
  co.aspect = view.y_per_deg /
              view.x_per_deg;  // true shape: a degree of latitude is longer than one of longitude
  co.legend = render::LegendPlacement::kNone;  // a row under the title: a map has no empty corner
  co.plot_background = style.map.background;
  co.color_bar = relief.color_bar(style.px(style.map.color_bar_width));
  return co;
}

// Contour lines of the seabed's depth in lon/lat, added to the chart; returned for labelling.
std::vector<ContourLine> add_contour_layer(render::Chart& chart, const SeabedRaster& seabed,
                                           const GeoBox& geo, double interval,
                                           const FigureStyle& style) {
  if (!(interval > 0.0)) return {};
  const terrain::ElevationGrid& grid = seabed.grid;
  terrain::ElevationGrid depth_grid{.nx = grid.nx,
                                    .ny = grid.ny,
                                    .x0 = geo.lon_min_deg,
                                    .y0 = geo.lat_min_deg,
                                    .dx = (geo.lon_max_deg - geo.lon_min_deg) / (grid.nx - 1),
                                    .dy = (geo.lat_max_deg - geo.lat_min_deg) / (grid.ny - 1),
                                    .z = {}};
  depth_grid.z.reserve(grid.z.size());
  for (double z : grid.z) depth_grid.z.push_back(-z);
  std::vector<ContourLine> contours =
      contour_lines(depth_grid, contour_levels(seabed.shoalest_m, seabed.deepest_m, interval));
  for (const ContourLine& c : contours) {
    render::LineSeries ls;
    ls.x = c.x;
    ls.y = c.y;
    if (c.closed && !c.x.empty()) {
      ls.x.push_back(c.x.front());
      ls.y.push_back(c.y.front());
    }
    // The 0 m line is the coast: heavy, as on a chart.
    ls.style = c.level == 0.0 ? render::LineStyle{.color = style.land.coastline,
                                                  .width_px = style.px(style.land.coastline_width)}
                              : render::LineStyle{.color = style.map.contour,
                                                  .width_px = style.px(style.map.contour_width)};
    chart.add_line(std::move(ls));
  }
  return contours;
}

// Depth range of a depth-coded path (at least 1 m wide).
struct DepthRange {
  double lo = 0.0, hi = 0.0;
};

// Geographic coordinates of a path.
struct GeoLine {
  std::vector<double> lon, lat, depth;
};

GeoLine geo_line(const LocalFrame& frame, const std::vector<LocalPoint>& points) {
  GeoLine l;
  for (const LocalPoint& q : points) {
    const GeoPoint g = frame.geo_from_local(q);
    l.lon.push_back(g.lon_deg);
    l.lat.push_back(g.lat_deg);
    l.depth.push_back(g.depth_m);
  }
  return l;
}

// The paths: the others first, thin, dashed in their series' pattern and a little translucent;
// the featured one last, widest, on a white casing, so it is the one seen. Alone it is coloured by
// its own depth (a depth-coded line beside coloured ones would read as another algorithm).
// Returns the depth range of a depth-coded path.
DepthRange add_path_layers(render::Chart& chart, const LocalFrame& frame,
                           const PathFigureData& data, const FigureStyle& style) {
  const bool depth_coded = data.paths.size() == 1;
  for (std::size_t k = 1; k < data.paths.size(); ++k) {
    const GeoLine l = geo_line(frame, data.paths[k].points);
    chart.add_line({.x = l.lon, .y = l.lat, .style = style.map_path_casing(PathRole::kMuted)});
    render::LineStyle line = style.map_path_line(
        PathRole::kMuted, data.paths[k].color.with_alpha(style.map_path.muted_alpha));
    line.dash = style.dash_px(data.paths[k].dash);
    if (!line.dash.empty()) line.cap = render::LineCap::kButt;
    chart.add_line({.x = l.lon, .y = l.lat, .style = line});
  }
  DepthRange range;
  if (data.paths.empty()) return range;
  const GeoLine l = geo_line(frame, data.paths.front().points);
  chart.add_line(
      {.x = l.lon, .y = l.lat, .style = style.map_path_casing(PathRole::kFeatured, depth_coded)});
  render::LineSeries line{
      .x = l.lon,
      .y = l.lat,
      .style = style.map_path_line(PathRole::kFeatured, data.paths.front().color, depth_coded)};
  if (depth_coded) {
    const render::Colormap path_map = style.path_depth_colormap();
    range = {*std::min_element(l.depth.begin(), l.depth.end()),
             *std::max_element(l.depth.begin(), l.depth.end())};
    if (range.hi - range.lo < 1.0) range = {range.lo - 0.5, range.hi + 0.5};
    for (double d : l.depth) line.colors.push_back(path_map.map(d, range.lo, range.hi));
    line.style.color = path_map.at(0.5);
  }
  chart.add_line(std::move(line));
  // A trajectory's route points as markers (the optimizer's decision variables).
  const FigurePath& featured = data.paths.front();
  if (featured.route.size() > 2) {
    const std::vector<LocalPoint> inner(featured.route.begin() + 1, featured.route.end() - 1);
    const GeoLine r = geo_line(frame, inner);
    chart.add_scatter({.label = "Route points",
                       .x = r.lon,
                       .y = r.lat,
                       .style = style.route_point_marker(featured.color)});
  }
  return range;
}

// Crosses where the featured path is closer to the seabed than required (a failing path).
bool add_collision_layer(render::Chart& chart, const terrain::Terrain& terrain,
                         const PathFigureData& data, const MapView& view,
                         const FigureStyle& style) {
  if (data.paths.empty() || data.paths.front().feasible) return false;
  // About one cross per 1 % of the view's width.
  const double step = 0.01 * (view.lon1 - view.lon0) * view.x_per_deg;
  const std::vector<LocalPoint> hits =
      collision_points(terrain, data.paths.front().points, data.min_clearance_m, step);
  if (hits.empty()) return false;
  const GeoLine l = geo_line(terrain.frame(), hits);
  chart.add_scatter({.label = "Too close to the seabed",
                     .x = l.lon,
                     .y = l.lat,
                     .style = style.collision_marker()});
  return true;
}

void add_endpoint_layers(render::Chart& chart, const LocalFrame& frame, const PathFigureData& data,
                         const FigureStyle& style) {
  for (const auto& [at, end, problem] :
       {std::tuple{data.start, Endpoint::kStart, data.start_problem},
        std::tuple{data.goal, Endpoint::kGoal, data.goal_problem}}) {
    const GeoPoint g = frame.geo_from_local(at);
    chart.add_scatter({.x = {g.lon_deg},
                       .y = {g.lat_deg},
                       .style = problem.empty()
                                    ? style.endpoint_marker(end, MarkerPlace::kMap)
                                    : style.invalid_endpoint_marker(end, MarkerPlace::kMap)});
  }
}

// The legend: the paths' lines, or for one depth-coded path its depth key as a ramp, shallow end
// left (in the map it would cover the seabed, and on small maps the scale bar).
std::vector<LegendItem> plan_view_legend(const PathFigureData& data, DepthRange range,
                                         bool collisions, const FigureStyle& style) {
  std::vector<LegendItem> legend = path_legend_items(data, style);
  if (collisions) {
    legend.push_back({.label = fmt::format("closer than {} m to the seabed",
                                           render::format_number(data.min_clearance_m, 0.1)),
                      .marker = style.collision_marker()});
  }
  if (data.paths.size() == 1 && !legend.empty() && legend.front().line) {
    const render::Colormap path_map = style.path_depth_colormap();
    auto ramp = std::make_shared<render::Image>(64, 1);
    for (int i = 0; i < 64; ++i) ramp->set(i, 0, path_map.at(i / 63.0));
    legend.front().line.reset();
    legend.front().gradient = ramp;
    legend.front().label = fmt::format(
        "{}, coloured by its depth: {:.0f} m (left) to {:.0f} m (right)",
        data.paths.front().label.empty() ? "Path" : data.paths.front().label, range.lo, range.hi);
  }
  return legend;
}

// The north arrow at the plot's top-left corner, on a translucent backing; returns its box.
Rect draw_north_arrow(render::Canvas& cv, const Rect& plot, const FigureStyle& style) {
  const FigureStyle::Map& m = style.map;
  const double arrow_h = style.px(m.north_arrow_height), half = style.px(m.north_arrow_half_width);
  const Vec2 tip{plot.left() + style.px(m.north_arrow_inset_x),
                 plot.top() + style.px(m.north_arrow_inset_y)};
  const Rect box{
      tip.x - style.px(m.north_arrow_box_half_width), tip.y - style.px(m.north_arrow_box_top),
      2.0 * style.px(m.north_arrow_box_half_width), arrow_h + style.px(m.north_arrow_box_below)};
  cv.fill_rect(box, m.furniture_backing);
  const std::vector<Vec2> left_half{
      tip, {tip.x - half, tip.y + arrow_h}, {tip.x, tip.y + arrow_h * m.north_arrow_notch}};
  const std::vector<Vec2> right_half{
      tip, {tip.x + half, tip.y + arrow_h}, {tip.x, tip.y + arrow_h * m.north_arrow_notch}};
  cv.fill_polygon(left_half, m.north_arrow_dark);
  cv.fill_polygon(right_half, m.north_arrow_light);
  cv.text({tip.x, tip.y + arrow_h + style.px(m.north_arrow_label_gap)}, "N",
          style.text(TextRole::kMapLabel, render::HAlign::kCenter, render::VAlign::kTop));
  return box;
}

// Boxes along every path and around the endpoints, which labels keep clear of.
void add_path_keepouts(const render::ChartLayout& layout, const LocalFrame& frame,
                       const PathFigureData& data, const FigureStyle& style,
                       std::vector<Rect>& taken) {
  const double half = style.px(style.map.path_keepout),
               step = style.px(style.map.path_keepout_step);
  for (const FigurePath& p : data.paths) {
    Vec2 last{-1e300, -1e300};
    for (std::size_t k = 0; k + 1 < p.points.size(); ++k) {
      const GeoPoint a = frame.geo_from_local(p.points[k]),
                     b = frame.geo_from_local(p.points[k + 1]);
      const Vec2 pa = layout.to_px(a.lon_deg, a.lat_deg), pb = layout.to_px(b.lon_deg, b.lat_deg);
      const int n = std::max(1, static_cast<int>(std::hypot(pb.x - pa.x, pb.y - pa.y) / step));
      for (int i = 0; i <= n; ++i) {
        const double t = static_cast<double>(i) / n;
        const Vec2 q{pa.x + t * (pb.x - pa.x), pa.y + t * (pb.y - pa.y)};
        if (std::hypot(q.x - last.x, q.y - last.y) < half) continue;
        taken.push_back({q.x - half, q.y - half, 2.0 * half, 2.0 * half});
        last = q;
      }
    }
  }
  const double end_half = style.px(style.map.endpoint_keepout);
  for (const LocalPoint& e : {data.start, data.goal}) {
    const GeoPoint g = frame.geo_from_local(e);
    const Vec2 p = layout.to_px(g.lon_deg, g.lat_deg);
    taken.push_back({p.x - end_half, p.y - end_half, 2.0 * end_half, 2.0 * end_half});
  }
}

// The whole figure at the spec's size. Layout, data layers, annotations.
PlanViewFigure draw_plan_view(const terrain::Terrain& terrain, const PathFigureData& data,
                              const FigureSpec& spec, const SeabedRaster& seabed,
                              const std::shared_ptr<render::Image>& raster) {
  const FigureStyle style = spec.scaled_style();
  const LocalFrame& frame = terrain.frame();
  const GeoBox& geo = frame.box();
  const ReliefColors relief(spec.colormap, seabed.shoalest_m, seabed.deepest_m, style);
  const MapView view = map_view(frame, terrain.region(), data.paths);
  MapFacts facts{seabed.shoalest_m,      seabed.deepest_m,      0.0,  view.on_edge,
                 data.paths.size() == 1, data.paths.size() > 1, false};
  if (spec.show_contours) {
    facts.contour_interval = spec.contour_interval_m > 0.0
                                 ? spec.contour_interval_m
                                 : nice_contour_interval(seabed.shoalest_m, seabed.deepest_m, 10);
  }
  render::Chart chart(map_chart_options(view, relief, style));

  // Data layers, bottom to top: relief, contours and coast, the other paths, the featured path,
  // collisions, the region's outline, endpoints.
  chart.add_raster({.image = raster,
                    .x_min = geo.lon_min_deg,
                    .x_max = geo.lon_max_deg,
                    .y_min = geo.lat_min_deg,
                    .y_max = geo.lat_max_deg});
  const std::vector<ContourLine> contours =
      add_contour_layer(chart, seabed, geo, facts.contour_interval, style);
  const DepthRange path_depths = add_path_layers(chart, frame, data, style);
  facts.collisions = add_collision_layer(chart, terrain, data, view, style);
  if (view.on_edge) {
    // The region's outline, so the edge the paths run along is visible against the grey.
    chart.add_line(
        {.x = {geo.lon_min_deg, geo.lon_max_deg, geo.lon_max_deg, geo.lon_min_deg, geo.lon_min_deg},
         .y = {geo.lat_min_deg, geo.lat_min_deg, geo.lat_max_deg, geo.lat_max_deg, geo.lat_min_deg},
         .style = {.color = style.ink.outline,
                   .width_px = style.px(style.map.outline_width),
                   .dash = style.dash_px(style.map.outline_dash)}});
  }
  add_endpoint_layers(chart, frame, data, style);

  // Layout of the page: header, legend row, the map, footer.
  render::Canvas canvas(spec.width_px, spec.height_px);
  const std::string title =
      data.title.empty() ? "Plan view of the path" : fmt::format("{}: plan view", data.title);
  const double top = draw_header(canvas, title, plan_view_subtitle(facts), style);
  const double margin = style.px(style.page.chart_margin);
  const Rect legend_box = draw_page_legend(
      canvas, top, plan_view_legend(data, path_depths, facts.collisions, style), style);
  const double chart_top = top + legend_box.height + style.px(style.page.below_legend_map);
  const double foot = footer_height(canvas, spec.credit, data.footer, style);
  const Rect area{margin, chart_top, spec.width_px - 2.0 * margin,
                  spec.height_px - chart_top - margin - foot};
  PlanViewFigure fig{std::move(canvas), {}, legend_box, plan_view_caption(data, facts), 0.0};
  render::Canvas& cv = fig.canvas;
  fig.layout = chart.draw(cv, area);
  double bottom = fig.layout.plot.bottom();
  for (const Rect& r : fig.layout.x_label_boxes) bottom = std::max(bottom, r.bottom());
  for (const Rect& r : fig.layout.text_boxes) bottom = std::max(bottom, r.bottom());
  fig.used_bottom = bottom + margin + foot;

  // Annotations inside the plot: scale bar (bottom left), north arrow (top left), contour labels
  // clear of both, of the paths and of the endpoints; credit and provenance below.
  const Rect plot = fig.layout.plot;
  // Real kilometres (geodesic) across the plot at the region's centre latitude.
  const double km_across = (view.lon1 - view.lon0) * view.m_per_deg_lon / 1000.0;
  const Vec2 bar_origin{plot.left() + style.px(style.map.scale_bar_inset_x),
                        plot.bottom() - style.px(style.map.scale_bar_inset_y)};
  std::vector<Rect> taken{render::draw_scale_bar(
      cv, bar_origin, plot.width / km_across, "km",
      std::min(style.px(style.map.scale_bar_max), style.map.scale_bar_max_fraction * plot.width),
      style.px(style.font.scale_bar))};
  taken.push_back(draw_north_arrow(cv, plot, style));
  add_path_keepouts(fig.layout, frame, data, style, taken);
  if (facts.contour_interval > 0.0) {
    draw_contour_labels(
        cv, plot,
        place_contour_labels(cv, fig.layout, contours, facts.contour_interval, style, taken),
        style);
  }
  draw_footer(cv, spec.credit, data.footer, margin, style);
  return fig;
}

}  // namespace

PlanViewFigure plan_view_figure(const terrain::Terrain& terrain, const PathFigureData& data,
                                const FigureSpec& spec) {
  spec.validate("plan_view");
  require_drawable_paths(data.paths, "plan view");
  const LocalFrame& frame = terrain.frame();
  const double c = frame.horizontal_compression();
  const terrain::Rect region = terrain.region();
  const double extent_m = std::max(region.x_max - region.x_min, region.y_max - region.y_min) * c;
  SeabedRaster seabed = resample_seabed(terrain, spec.raster_nodes);
  double m_per_x = c, m_per_y = c;
  if (!frame.axis_aligned()) {
    // A projected frame's x/y rectangle is another shape than the region's lon/lat box, which the
    // map draws: the raster samples that box through the frame.
    const GeoBox& geo = frame.box();
    std::tie(m_per_x, m_per_y) = metres_per_degree(geo);
    const auto [gnx, gny] =
        terrain::sample_size((geo.lon_max_deg - geo.lon_min_deg) * m_per_x,
                             (geo.lat_max_deg - geo.lat_min_deg) * m_per_y, spec.raster_nodes);
    seabed.grid = terrain::resample_geographic(terrain, gnx, gny);
  }
  const ReliefColors relief(spec.colormap, seabed.shoalest_m, seabed.deepest_m,
                            spec.scaled_style());
  const auto raster = depth_raster(seabed, extent_m, m_per_x, m_per_y, spec, relief);
  // The canvas follows the map's aspect ratio: drawn once at the spec's size to see how tall the
  // map needs to be at this width, then again at that height (never taller than asked for).
  PlanViewFigure fig = draw_plan_view(terrain, data, spec, seabed, raster);
  const double used = fig.used_bottom;
  const int fitted = std::clamp(static_cast<int>(std::ceil(used)), 16, spec.height_px);
  if (fitted < spec.height_px - 2)
    fig = draw_plan_view(terrain, data, spec.sized(spec.width_px, fitted), seabed, raster);
  return fig;
}

}  // namespace auvplan::figures
