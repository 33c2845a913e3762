// SPDX-License-Identifier: MIT
#include "figures/plan_view.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "figures/contour_labels.h"
#include "figures/contours.h"
#include "figures/furniture.h"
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
  double x_per_deg, y_per_deg;    // planning-frame units per degree
};

MapView map_view(const LocalFrame& frame, const terrain::Rect& region,
                 const std::vector<FigurePath>& paths) {
  const GeoBox& geo = frame.box();
  const double lon_span = geo.lon_max_deg - geo.lon_min_deg,
               lat_span = geo.lat_max_deg - geo.lat_min_deg;
  MapView v{geo.lon_min_deg,
            geo.lon_max_deg,
            geo.lat_min_deg,
            geo.lat_max_deg,
            false,
            (region.x_max - region.x_min) / lon_span,
            (region.y_max - region.y_min) / lat_span};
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

// Depth colours, row 0 at the north edge, optionally hill-shaded.
std::shared_ptr<render::Image> depth_raster(const SeabedRaster& seabed, double region_extent,
                                            double compression, const FigureSpec& spec) {
  const terrain::ElevationGrid& grid = seabed.grid;
  const int nx = grid.nx, ny = grid.ny;
  const double shoalest = seabed.shoalest_m, deepest = seabed.deepest_m;
  const render::Colormap cmap = depth_colormap(spec.colormap);
  auto raster = std::make_shared<render::Image>(nx, ny);
  const double relief = deepest - shoalest;
  const double z_factor =
      relief > 0.0 ? std::max(1.0, kShadeRelief * region_extent * compression / relief) : 1.0;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      Color c = cmap.map(-grid.at(i, j), shoalest, deepest);
      if (spec.hillshade && relief > 0.0) {
        const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, nx - 1);
        const int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, ny - 1);
        const double gx = (grid.at(i1, j) - grid.at(i0, j)) / ((i1 - i0) * grid.dx * compression) * z_factor;
        const double gy = (grid.at(i, j1) - grid.at(i, j0)) / ((j1 - j0) * grid.dy * compression) * z_factor;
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

std::string plan_view_subtitle(const SeabedRaster& seabed, double contour_interval,
                               const PathFigureData& data, bool on_edge) {
  const double shoalest = seabed.shoalest_m, deepest = seabed.deepest_m;
  // Land (negative depth) is named as such rather than printed as a negative depth.
  std::string subtitle =
      shoalest >= 0.0 ? fmt::format("Seabed depth {:.0f}\u2013{:.0f} m", shoalest, deepest)
                      : fmt::format("Seabed from {:.0f} m above the sea surface to {:.0f} m deep",
                                    -shoalest, deepest);
  if (contour_interval > 0.0) {
    subtitle += fmt::format("; contours every {} m", render::format_number(contour_interval, contour_interval));
  }
  if (data.paths.size() == 1) subtitle += "; path coloured by its depth";
  if (data.paths.size() > 1) subtitle += "; best path of each algorithm";
  if (on_edge) subtitle += "; grey: outside the region, whose edge bounds the search";
  return subtitle;
}

render::ChartOptions map_chart_options(const MapView& view, const SeabedRaster& seabed,
                                       const FigureSpec& spec, const FigureStyle& style) {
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
  co.color_bar = render::ColorBarOptions{.colormap = depth_colormap_render_id(spec.colormap),
                                         .min = seabed.shoalest_m,
                                         .max = seabed.deepest_m,
                                         .min_at_top = true,
                                         .label = "Seabed depth (m)",
                                         .width_px = style.px(style.map.color_bar_width)};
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
    ls.style = {.color = style.map.contour, .width_px = style.px(style.map.contour_width)};
    chart.add_line(std::move(ls));
  }
  return contours;
}

// Depth range of a depth-coded path (at least 1 m wide).
struct DepthRange {
  double lo = 0.0, hi = 0.0;
};

// The paths, each on a white casing. One path: coloured by its own depth. Several (a comparison):
// each in its algorithm's colour, as in the other figures, since a depth-coded line beside
// coloured ones reads as another algorithm. The featured path is drawn first and widest, the
// others thinner on top of it: where two paths coincide (near-straight paths of different
// algorithms often do) both stay visible. Returns the depth range of a depth-coded path.
DepthRange add_path_layers(render::Chart& chart, const LocalFrame& frame,
                           const PathFigureData& data, const FigureStyle& style) {
  const bool depth_coded = data.paths.size() == 1;
  const render::Colormap path_map = style.path_depth_colormap();
  DepthRange range;
  for (std::size_t k = 0; k < data.paths.size(); ++k) {
    const PathRole role = k == 0 ? PathRole::kFeatured : PathRole::kMuted;
    std::vector<double> lon, lat, depth;
    for (const LocalPoint& q : data.paths[k].points) {
      const GeoPoint g = frame.geo_from_local(q);
      lon.push_back(g.lon_deg);
      lat.push_back(g.lat_deg);
      depth.push_back(g.depth_m);
    }
    chart.add_line({.x = lon, .y = lat, .style = style.map_path_casing(role, depth_coded)});
    render::LineSeries line{
        .x = lon, .y = lat, .style = style.map_path_line(role, data.paths[k].color, depth_coded)};
    if (k == 0 && depth_coded) {
      range = {*std::min_element(depth.begin(), depth.end()),
               *std::max_element(depth.begin(), depth.end())};
      if (range.hi - range.lo < 1.0) range = {range.lo - 0.5, range.hi + 0.5};
      for (double d : depth) line.colors.push_back(path_map.map(d, range.lo, range.hi));
      line.style.color = path_map.at(0.5);
    }
    chart.add_line(std::move(line));
  }
  return range;
}

void add_endpoint_layers(render::Chart& chart, const GeoPoint& start, const GeoPoint& goal,
                         const FigureStyle& style) {
  chart.add_scatter({.label = "Start",
                     .x = {start.lon_deg},
                     .y = {start.lat_deg},
                     .style = style.endpoint_marker(Endpoint::kStart, MarkerPlace::kMap)});
  chart.add_scatter({.label = "Goal",
                     .x = {goal.lon_deg},
                     .y = {goal.lat_deg},
                     .style = style.endpoint_marker(Endpoint::kGoal, MarkerPlace::kMap)});
}

// The legend: the paths' lines, or for one depth-coded path its depth key as a ramp, shallow end
// left (in the map it would cover the seabed, and on small maps the scale bar).
std::vector<LegendItem> plan_view_legend(const PathFigureData& data, DepthRange range,
                                         const FigureStyle& style) {
  std::vector<LegendItem> legend = path_legend_items(data, style);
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
      const GeoPoint a = frame.geo_from_local(p.points[k]), b = frame.geo_from_local(p.points[k + 1]);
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

}  // namespace

PlanViewFigure plan_view_figure(const terrain::Terrain& terrain, const PathFigureData& data,
                                const FigureSpec& spec) {
  spec.validate("plan_view");
  require_drawable_paths(data.paths, "plan view");
  const FigureStyle style = spec.scaled_style();
  const LocalFrame& frame = terrain.frame();
  const GeoBox& geo = frame.box();
  const terrain::Rect region = terrain.region();

  // Layout: the view, the header and the chart's axes.
  const SeabedRaster seabed = resample_seabed(terrain, spec.raster_nodes);
  const MapView view = map_view(frame, region, data.paths);
  double contour_interval = 0.0;
  if (spec.show_contours) {
    contour_interval = spec.contour_interval_m > 0.0
                           ? spec.contour_interval_m
                           : nice_contour_interval(seabed.shoalest_m, seabed.deepest_m, 10);
  }
  render::Canvas canvas(spec.width_px, spec.height_px);
  const std::string title =
      data.title.empty() ? "Plan view of the path" : fmt::format("{}: plan view", data.title);
  const double top = draw_header(
      canvas, title, plan_view_subtitle(seabed, contour_interval, data, view.on_edge), style);
  render::Chart chart(map_chart_options(view, seabed, spec, style));

  // Data layers, bottom to top: depth colours, contours, paths, the region's outline, endpoints.
  const double extent = std::max(region.x_max - region.x_min, region.y_max - region.y_min);
  chart.add_raster({.image = depth_raster(seabed, extent, frame.horizontal_compression(), spec),
                    .x_min = geo.lon_min_deg,
                    .x_max = geo.lon_max_deg,
                    .y_min = geo.lat_min_deg,
                    .y_max = geo.lat_max_deg});
  const std::vector<ContourLine> contours =
      add_contour_layer(chart, seabed, geo, contour_interval, style);
  const DepthRange path_depths = add_path_layers(chart, frame, data, style);
  if (view.on_edge) {
    // The region's outline, so the edge the paths run along is visible against the grey.
    std::vector<double> dash;
    for (double d : style.map.outline_dash) dash.push_back(style.px(d));
    chart.add_line(
        {.x = {geo.lon_min_deg, geo.lon_max_deg, geo.lon_max_deg, geo.lon_min_deg, geo.lon_min_deg},
         .y = {geo.lat_min_deg, geo.lat_min_deg, geo.lat_max_deg, geo.lat_max_deg, geo.lat_min_deg},
         .style = {.color = style.ink.outline,
                   .width_px = style.px(style.map.outline_width),
                   .dash = dash}});
  }
  add_endpoint_layers(chart, frame.geo_from_local(data.start), frame.geo_from_local(data.goal),
                      style);

  const double margin = style.px(style.page.chart_margin);
  const Rect legend_box =
      draw_page_legend(canvas, top, plan_view_legend(data, path_depths, style), style);
  const double chart_top = top + legend_box.height + style.px(style.page.below_legend_map);
  const Rect area{margin, chart_top, spec.width_px - 2.0 * margin,
                  spec.height_px - chart_top - margin - credit_height(canvas, spec.credit, style)};
  PlanViewFigure fig{std::move(canvas), {}, legend_box};
  render::Canvas& cv = fig.canvas;
  fig.layout = chart.draw(cv, area);

  // Annotations inside the plot: scale bar (bottom left), north arrow (top left), contour labels
  // clear of both, of the paths and of the endpoints.
  const Rect plot = fig.layout.plot;
  const double km_across =
      (view.lon1 - view.lon0) * view.x_per_deg * frame.horizontal_compression() / 1000.0;
  const Vec2 bar_origin{plot.left() + style.px(style.map.scale_bar_inset_x),
                        plot.bottom() - style.px(style.map.scale_bar_inset_y)};
  std::vector<Rect> taken{render::draw_scale_bar(
      cv, bar_origin, plot.width / km_across, "km",
      std::min(style.px(style.map.scale_bar_max), style.map.scale_bar_max_fraction * plot.width),
      style.px(style.font.scale_bar))};
  taken.push_back(draw_north_arrow(cv, plot, style));
  add_path_keepouts(fig.layout, frame, data, style, taken);
  if (contour_interval > 0.0) {
    draw_contour_labels(
        cv, plot, place_contour_labels(cv, fig.layout, contours, contour_interval, style, taken),
        style);
  }
  draw_credit(cv, spec.credit, margin, style);
  return fig;
}

}  // namespace auvplan::figures
