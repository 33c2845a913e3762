// SPDX-License-Identifier: MIT
#include "figures/plan_view.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "core/geodesic.h"
#include "render/ticks.h"
#include "figures/contours.h"

namespace auvplan::figures {
namespace {

using render::Color;
using render::Rect;
using render::Vec2;

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Colours of the path's own depth: warm hues that the depth maps of the seabed do not use, so
// the path never melts into the water around it.
render::Colormap path_depth_colormap() {
  return render::Colormap("path_depth", {Color::hex(0xFFB000), Color::hex(0xE8451E), Color::hex(0xA3005C),
                                         Color::hex(0x4B0055)});
}


Color shade(Color c, double f) {
  auto ch = [&](float v) { return static_cast<float>(std::clamp(v * f, 0.0, 1.0)); };
  return {ch(c.r), ch(c.g), ch(c.b), 1.0f};
}

void check_size(int v, const char* name) {
  if (v < 16 || v > 16384) {
    throw std::invalid_argument(fmt::format("plan_view.{} must be in [16, 16384], got {}", name, v));
  }
}

struct Label {
  Vec2 at;
  double angle_deg;
  std::string text;
};

// Corners of a text run centred on `at`, rotated by `angle_deg` (counter-clockwise on screen),
// grown by `pad` pixels.
std::vector<Vec2> rotated_box(Vec2 at, double w, double h, double angle_deg, double pad) {
  const double a = angle_deg * kDegToRad;
  const Vec2 u{std::cos(a), -std::sin(a)}, v{std::sin(a), std::cos(a)};
  const double hw = 0.5 * w + pad, hh = 0.5 * h + pad;
  std::vector<Vec2> out;
  for (const auto& [su, sv] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
    out.push_back({at.x + su * hw * u.x + sv * hh * v.x, at.y + su * hw * u.y + sv * hh * v.y});
  }
  return out;
}

Rect bounds_of(const std::vector<Vec2>& pts) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Vec2& p : pts) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

// Label positions along contour lines: at the middle of each line long enough to carry one (two
// on long lines), kept upright, skipping spots that would overlap a placed label or `avoid`.
std::vector<Label> place_contour_labels(const render::Canvas& canvas, const render::ChartLayout& layout,
                                        const std::vector<ContourLine>& lines, double interval,
                                        double font, double s, std::vector<Rect>& taken) {
  std::vector<Label> out;
  const Rect inner = layout.plot.inset(12.0 * s);
  // A label centred at distance `target` along the pixel polyline, if it fits and clashes with
  // nothing placed so far.
  auto try_label = [&](const std::vector<Vec2>& px, const std::vector<double>& cum, double target, double w,
                       const std::string& text) -> std::optional<Label> {
    const double length = cum.back();
    auto point_at = [&](double d) {
      d = std::clamp(d, 0.0, length);
      const auto j = std::clamp<std::size_t>(
          static_cast<std::size_t>(std::lower_bound(cum.begin(), cum.end(), d) - cum.begin()), 1, px.size() - 1);
      const double tt = (d - cum[j - 1]) / std::max(cum[j] - cum[j - 1], 1e-9);
      return Vec2{px[j - 1].x + tt * (px[j].x - px[j - 1].x), px[j - 1].y + tt * (px[j].y - px[j - 1].y)};
    };
    const Vec2 at = point_at(target);
    // Direction over about a label's width, for a steady angle on wiggly lines.
    const Vec2 a = point_at(target - w), b = point_at(target + w);
    double angle = -std::atan2(b.y - a.y, b.x - a.x) / kDegToRad;
    // Upright text, angles in (−80°, 100°]: near-vertical lines all read bottom to top instead of
    // flipping with the sign of a small tilt.
    if (angle > 100.0) angle -= 180.0;
    if (angle <= -80.0) angle += 180.0;
    const double h = canvas.measure_text(text, font).height();
    const Rect box = bounds_of(rotated_box(at, w, h, angle, 2.0 * s));
    if (!inner.contains({box.left(), box.top()}) || !inner.contains({box.right(), box.bottom()})) {
      return std::nullopt;
    }
    for (const Rect& r : taken) {
      if (r.overlaps(box.inset(-4.0 * s))) return std::nullopt;
    }
    taken.push_back(box);
    return Label{at, angle, text};
  };
  std::map<double, int> per_level;  // labels so far per level: two are enough to read a map
  for (const ContourLine& line : lines) {
    if (per_level[line.level] >= 2) continue;
    std::vector<Vec2> px;
    for (std::size_t i = 0; i < line.x.size(); ++i) px.push_back(layout.to_px(line.x[i], line.y[i]));
    if (line.closed && !px.empty()) px.push_back(px.front());
    std::vector<double> cum{0.0};
    for (std::size_t i = 1; i < px.size(); ++i) {
      cum.push_back(cum.back() + std::hypot(px[i].x - px[i - 1].x, px[i].y - px[i - 1].y));
    }
    const double length = cum.back();
    const std::string text = render::format_number(line.level, interval);
    const double w = canvas.measure_text(text, font).width;
    if (length < std::max(140.0 * s, 4.0 * w)) continue;
    const int count = length > 700.0 * s ? 2 : 1;
    // Try the middle of each of `count` stretches first, then spots further out along the line.
    static constexpr double kShifts[] = {0.0, -0.15, 0.15, -0.3, 0.3, -0.4, 0.4};
    for (int c = 0; c < count; ++c) {
      for (double shift : kShifts) {
        const double target = length * (c + 0.5 + shift) / count;
        if (target < w || target > length - w) continue;
        if (auto label = try_label(px, cum, target, w, text)) {
          out.push_back(*label);
          ++per_level[line.level];
          break;
        }
      }
    }
  }
  return out;
}

}  // namespace

void PlanViewOptions::validate() const {
  check_size(width_px, "width_px");
  check_size(height_px, "height_px");
  if (!(contour_interval_m >= 0.0) || !std::isfinite(contour_interval_m)) {
    throw std::invalid_argument(
        fmt::format("plan_view.contour_interval_m must be >= 0, got {}", contour_interval_m));
  }
  if (raster_nodes < 2 || raster_nodes > 4096) {
    throw std::invalid_argument(fmt::format("plan_view.raster_nodes must be in [2, 4096], got {}", raster_nodes));
  }
  depth_colormap(colormap);
}

PlanViewFigure plan_view_figure(const terrain::Terrain& terrain, const PathFigureData& data,
                                const PlanViewOptions& options) {
  options.validate();
  require_drawable_paths(data.paths, "plan view");
  const double s = figure_scale(options.width_px, options.height_px);
  const LocalFrame& frame = terrain.frame();
  const GeoBox& geo = frame.box();
  const double compression = frame.horizontal_compression();
  const terrain::Rect region = terrain.region();
  const double width = region.x_max - region.x_min, height = region.y_max - region.y_min;

  // Ground metres per degree at the region's centre, on the ellipsoid (the scale bar's and, in a
  // projected frame, the map's shape).
  const double lon_c = geo.center_lon_deg(), lat_c = geo.center_lat_deg();
  const double m_per_deg_lon =
      geodesic_distance_m({lon_c - 0.005, lat_c, 0.0}, {lon_c + 0.005, lat_c, 0.0}) / 0.01;
  const double m_per_deg_lat =
      geodesic_distance_m({lon_c, lat_c - 0.005, 0.0}, {lon_c, lat_c + 0.005, 0.0}) / 0.01;
  const double lon_span = geo.lon_max_deg - geo.lon_min_deg, lat_span = geo.lat_max_deg - geo.lat_min_deg;

  // The map is drawn in longitude and latitude. In the equirectangular frame that is the frame's
  // own rectangle; in a projected one the raster samples the region's lon/lat box through the
  // frame (its x/y rectangle is another shape).
  const bool projected = !frame.axis_aligned();
  SeabedRaster seabed = resample_seabed(terrain, options.raster_nodes);
  if (projected) {
    const auto [gnx, gny] = terrain::sample_size(lon_span * m_per_deg_lon, lat_span * m_per_deg_lat,
                                                 options.raster_nodes);
    seabed.grid = terrain::resample_geographic(terrain, gnx, gny);
  }
  const terrain::ElevationGrid& grid = seabed.grid;
  const int nx = grid.nx, ny = grid.ny;
  const double shoalest = seabed.shoalest_m, deepest = seabed.deepest_m;

  // Depth raster, row 0 at the north edge, optionally hill-shaded with slopes exaggerated enough
  // to show the relief (true slopes of a 9 km grid are a few percent at most).
  const render::Colormap cmap = depth_colormap(options.colormap);
  auto raster = std::make_shared<render::Image>(nx, ny);
  const double relief = deepest - shoalest;
  const double z_factor = relief > 0.0 ? std::max(1.0, 0.3 * std::max(width, height) * compression / relief) : 1.0;
  const double light[3] = {-0.5, 0.5, std::sqrt(0.5)};  // from the north-west, 45° up
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double depth = -grid.at(i, j);
      Color c = cmap.map(depth, shoalest, deepest);
      if (options.hillshade && relief > 0.0) {
        const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, nx - 1);
        const int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, ny - 1);
        // Node spacing in ground metres: frame units × compression, or degrees × metres per degree.
        const double sx = projected ? (i1 - i0) * grid.dx * m_per_deg_lon : (i1 - i0) * grid.dx * compression;
        const double sy = projected ? (j1 - j0) * grid.dy * m_per_deg_lat : (j1 - j0) * grid.dy * compression;
        const double gx = (grid.at(i1, j) - grid.at(i0, j)) / sx * z_factor;
        const double gy = (grid.at(i, j1) - grid.at(i, j0)) / sy * z_factor;
        const double norm = std::sqrt(gx * gx + gy * gy + 1.0);
        const double lambert = (-gx * light[0] - gy * light[1] + light[2]) / norm;
        // 1 on flat ground, so a flat seabed keeps exactly its colour.
        c = shade(c, std::clamp(1.0 + 0.7 * (lambert - light[2]), 0.55, 1.2));
      }
      raster->set(i, ny - 1 - j, c);
    }
  }

  render::Canvas canvas(options.width_px, options.height_px);
  const std::string title = data.title.empty() ? "Plan view of the path" : fmt::format("{}: plan view", data.title);
  double contour_interval = 0.0;
  if (options.show_contours) {
    contour_interval = options.contour_interval_m > 0.0 ? options.contour_interval_m
                                                        : nice_contour_interval(shoalest, deepest, 10);
  }
  // Land (negative depth) is named as such rather than printed as a negative depth.
  std::string subtitle = shoalest >= 0.0
                             ? fmt::format("Seabed depth {:.0f}\u2013{:.0f} m", shoalest, deepest)
                             : fmt::format("Seabed down to {:.0f} m deep, land up to {:.0f} m above sea level", deepest, -shoalest);
  if (contour_interval > 0.0) {
    subtitle += fmt::format("; contours every {} m", render::format_number(contour_interval, contour_interval));
  }
  if (data.paths.size() == 1) subtitle += "; path coloured by its depth";
  if (data.paths.size() > 1) subtitle += "; best path of each algorithm";

  const double x_per_deg = projected ? m_per_deg_lon : width / lon_span;
  const double y_per_deg = projected ? m_per_deg_lat : height / lat_span;

  // The view: the region, grown to take in any path on or beyond its edge. Optimizers clamp
  // route points to the search box, which is the region, so a path can run along the edge;
  // drawn on the frame itself half its line would be cut off. Outside the region is grey.
  double view_lon0 = geo.lon_min_deg, view_lon1 = geo.lon_max_deg;
  double view_lat0 = geo.lat_min_deg, view_lat1 = geo.lat_max_deg;
  bool on_edge = false;
  {
    const double tol = 0.004 * std::max(lon_span, lat_span);
    for (const FigurePath& p : data.paths) {
      for (const LocalPoint& q : p.points) {
        const GeoPoint g = frame.geo_from_local(q);
        on_edge = on_edge || g.lon_deg < geo.lon_min_deg + tol || g.lon_deg > geo.lon_max_deg - tol ||
                  g.lat_deg < geo.lat_min_deg + tol || g.lat_deg > geo.lat_max_deg - tol;
        view_lon0 = std::min(view_lon0, g.lon_deg);
        view_lon1 = std::max(view_lon1, g.lon_deg);
        view_lat0 = std::min(view_lat0, g.lat_deg);
        view_lat1 = std::max(view_lat1, g.lat_deg);
      }
    }
    if (on_edge) {
      const double pad = 0.03 * std::max(view_lon1 - view_lon0, view_lat1 - view_lat0);
      view_lon0 -= pad;
      view_lon1 += pad;
      view_lat0 -= pad;
      view_lat1 += pad;
      subtitle += "; grey: outside the region, whose edge bounds the search";
    }
  }
  const double top = draw_header(canvas, title, subtitle, s);

  render::ChartOptions co;
  co.tick_font_px = 13.0 * s;
  co.label_font_px = 14.0 * s;
  co.legend_font_px = 13.0 * s;
  co.x = {.label = "Longitude", .min = view_lon0, .max = view_lon1, .nice = false, .target_ticks = 6,
          .step_format = format_longitude, .grid = false};
  co.y = {.label = "Latitude", .min = view_lat0, .max = view_lat1, .nice = false, .target_ticks = 6,
          .step_format = format_latitude, .grid = false};
  co.aspect = y_per_deg / x_per_deg;  // true shape: a degree of latitude is longer than one of longitude
  co.legend = render::LegendPlacement::kNone;  // a row under the title: a map has no empty corner
  co.plot_background = Color::hex(0xD9D9D9);
  co.color_bar = render::ColorBarOptions{.colormap = depth_colormap_render_id(options.colormap),
                                         .min = shoalest, .max = deepest, .min_at_top = true,
                                         .label = "Seabed depth (m)", .width_px = 16.0 * s};
  render::Chart chart(co);
  chart.add_raster({.image = raster, .x_min = geo.lon_min_deg, .x_max = geo.lon_max_deg,
                    .y_min = geo.lat_min_deg, .y_max = geo.lat_max_deg});

  std::vector<ContourLine> contours;
  if (contour_interval > 0.0) {
    terrain::ElevationGrid depth_grid{.nx = nx, .ny = ny, .x0 = geo.lon_min_deg, .y0 = geo.lat_min_deg,
                                      .dx = lon_span / (nx - 1), .dy = lat_span / (ny - 1), .z = {}};
    depth_grid.z.reserve(grid.z.size());
    for (double z : grid.z) depth_grid.z.push_back(-z);
    const std::vector<double> levels = contour_levels(shoalest, deepest, contour_interval);
    contours = contour_lines(depth_grid, levels);
    for (const ContourLine& c : contours) {
      render::LineSeries ls;
      ls.x = c.x;
      ls.y = c.y;
      if (c.closed && !c.x.empty()) {
        ls.x.push_back(c.x.front());
        ls.y.push_back(c.y.front());
      }
      ls.style = {.color = Color{0.1f, 0.1f, 0.15f, 0.5f}, .width_px = 0.9 * s};
      chart.add_line(std::move(ls));
    }
  }

  // One path: coloured by its own depth. Several (a comparison): each in its algorithm's colour,
  // as in the other figures, since a depth-coded line beside coloured ones reads as another
  // algorithm. The legend lists the primary first, then the others in order.
  auto geo_line = [&](const FigurePath& p, std::vector<double>& lon, std::vector<double>& lat,
                      std::vector<double>& depth) {
    for (const LocalPoint& q : p.points) {
      const GeoPoint g = frame.geo_from_local(q);
      lon.push_back(g.lon_deg);
      lat.push_back(g.lat_deg);
      depth.push_back(g.depth_m);
    }
  };
  const bool depth_coded = data.paths.size() == 1;
  const render::Colormap path_map = path_depth_colormap();
  double path_lo = 0.0, path_hi = 0.0;
  auto style_of = [&](std::size_t k) {
    return render::LineStyle{.color = data.paths[k].color, .width_px = (k == 0 ? (depth_coded ? 3.6 : 5.5) : 2.0) * s,
                             .cap = render::LineCap::kRound};
  };
  // The primary is drawn first and widest, the others thinner on top of it: where two paths
  // coincide (near-straight paths of different algorithms often do) both stay visible.
  for (std::size_t k = 0; k < data.paths.size(); ++k) {
    const FigurePath& p = data.paths[k];
    std::vector<double> lon, lat, depth;
    geo_line(p, lon, lat, depth);
    render::LineSeries casing;
    casing.x = lon;
    casing.y = lat;
    casing.style = {.color = Color{1.0f, 1.0f, 1.0f, 0.9f},
                    .width_px = (k == 0 ? (depth_coded ? 6.5 : 8.0) : 3.0) * s,
                    .cap = render::LineCap::kRound};
    chart.add_line(std::move(casing));
    render::LineSeries line;
    line.x = lon;
    line.y = lat;
    line.style = style_of(k);
    if (k == 0) {
      if (depth_coded) {
        path_lo = *std::min_element(depth.begin(), depth.end());
        path_hi = *std::max_element(depth.begin(), depth.end());
        if (path_hi - path_lo < 1.0) {
          path_lo -= 0.5;
          path_hi += 0.5;
        }
        for (double d : depth) line.colors.push_back(path_map.map(d, path_lo, path_hi));
        line.style.color = path_map.at(0.5);
      }
    }
    chart.add_line(std::move(line));
  }
  if (on_edge) {
    // The region's outline, so the edge the paths run along is visible against the grey.
    chart.add_line({.x = {geo.lon_min_deg, geo.lon_max_deg, geo.lon_max_deg, geo.lon_min_deg, geo.lon_min_deg},
                    .y = {geo.lat_min_deg, geo.lat_min_deg, geo.lat_max_deg, geo.lat_max_deg, geo.lat_min_deg},
                    .style = {.color = Color::hex(0x555555), .width_px = 1.0 * s, .dash = {4.0 * s, 3.0 * s}}});
  }
  // The primary trajectory's route points as markers (the optimizer's decision variables).
  if (!data.paths.empty() && !data.paths.front().route.empty()) {
    render::ScatterSeries route;
    route.label = "Route points";
    const auto& r = data.paths.front().route;
    for (std::size_t k = 1; k + 1 < r.size(); ++k) {
      const GeoPoint g = frame.geo_from_local(r[k]);
      route.x.push_back(g.lon_deg);
      route.y.push_back(g.lat_deg);
    }
    route.style = route_marker_style(data.paths.front().color, s);
    if (!route.x.empty()) chart.add_scatter(std::move(route));
  }
  const GeoPoint start = frame.geo_from_local(data.start);
  const GeoPoint goal = frame.geo_from_local(data.goal);
  chart.add_scatter({.label = "Start", .x = {start.lon_deg}, .y = {start.lat_deg},
                     .style = {.shape = render::MarkerShape::kCircle, .size_px = 13.0 * s,
                               .fill = render::colors::kBlack, .edge = render::colors::kWhite,
                               .edge_width_px = 1.8 * s}});
  chart.add_scatter({.label = "Goal", .x = {goal.lon_deg}, .y = {goal.lat_deg},
                     .style = {.shape = render::MarkerShape::kCircle, .size_px = 13.0 * s,
                               .fill = render::colors::kRed, .edge = render::colors::kWhite,
                               .edge_width_px = 1.8 * s}});

  const double margin = 10.0 * s;
  const double credit_h = data.credit.empty() ? 0.0 : canvas.measure_text("Ag", 11.0 * s).height() + 4.0 * s;
  std::vector<LegendItem> legend = path_legend_items(data, s);
  if (depth_coded && !legend.empty() && legend.front().line) {
    // The depth key of a depth-coded path is its legend entry: a ramp, shallow end left. In the
    // map it would cover the seabed (and on small maps the scale bar).
    auto ramp = std::make_shared<render::Image>(64, 1);
    for (int i = 0; i < 64; ++i) ramp->set(i, 0, path_map.at(i / 63.0));
    legend.front().line.reset();
    legend.front().gradient = ramp;
    legend.front().label = fmt::format("{}, coloured by its depth: {:.0f} m (left) to {:.0f} m (right)",
                                       data.paths.front().label.empty() ? "Path" : data.paths.front().label,
                                       path_lo, path_hi);
  }
  const Rect legend_box =
      draw_legend_row(canvas, {14.0 * s, top + 2.0 * s}, options.width_px - 28.0 * s, legend, s);
  const double chart_top = top + legend_box.height + 6.0 * s;
  const Rect area{margin, chart_top, options.width_px - 2.0 * margin,
                  options.height_px - chart_top - margin - credit_h};
  PlanViewFigure fig{std::move(canvas), {}, legend_box};
  render::Canvas& cv = fig.canvas;
  fig.layout = chart.draw(cv, area);
  const render::ChartLayout& layout = fig.layout;

  // Map furniture inside the plot: contour labels, scale bar (bottom left), north arrow (top
  // left), the path-depth key (bottom right). Each reserves its box first so labels avoid them.
  std::vector<Rect> taken;
  const Rect plot = layout.plot;
  // Real kilometres (geodesic) across the plot at the region's centre latitude.
  const double km_across = (view_lon1 - view_lon0) * m_per_deg_lon / 1000.0;
  const double px_per_km = plot.width / km_across;
  const Vec2 bar_origin{plot.left() + 18.0 * s, plot.bottom() - 16.0 * s};
  const Rect scale_box =
      render::draw_scale_bar(cv, bar_origin, px_per_km, "km", std::min(170.0 * s, 0.45 * plot.width), 12.0 * s);
  taken.push_back(scale_box);

  const double arrow_h = 34.0 * s;
  const Vec2 tip{plot.left() + 28.0 * s, plot.top() + 16.0 * s};
  const Rect arrow_box{tip.x - 16.0 * s, tip.y - 6.0 * s, 32.0 * s, arrow_h + 26.0 * s};
  cv.fill_rect(arrow_box, Color{1.0f, 1.0f, 1.0f, 0.75f});
  const std::vector<Vec2> left_half{tip, {tip.x - 9.0 * s, tip.y + arrow_h}, {tip.x, tip.y + arrow_h * 0.72}};
  const std::vector<Vec2> right_half{tip, {tip.x + 9.0 * s, tip.y + arrow_h}, {tip.x, tip.y + arrow_h * 0.72}};
  cv.fill_polygon(left_half, Color::hex(0x222222));
  cv.fill_polygon(right_half, Color::hex(0x888888));
  cv.text({tip.x, tip.y + arrow_h + 2.0 * s}, "N",
          {.size_px = 13.0 * s, .color = Color::hex(0x222222), .halign = render::HAlign::kCenter,
           .valign = render::VAlign::kTop});
  taken.push_back(arrow_box);

  // Paths and endpoint markers stay clear of labels.
  for (const FigurePath& p : data.paths) {
    Vec2 last{-1e300, -1e300};
    for (std::size_t k = 0; k + 1 < p.points.size(); ++k) {
      const GeoPoint a = frame.geo_from_local(p.points[k]), b = frame.geo_from_local(p.points[k + 1]);
      const Vec2 pa = layout.to_px(a.lon_deg, a.lat_deg), pb = layout.to_px(b.lon_deg, b.lat_deg);
      const int n = std::max(1, static_cast<int>(std::hypot(pb.x - pa.x, pb.y - pa.y) / (6.0 * s)));
      for (int i = 0; i <= n; ++i) {
        const double t = static_cast<double>(i) / n;
        const Vec2 q{pa.x + t * (pb.x - pa.x), pa.y + t * (pb.y - pa.y)};
        if (std::hypot(q.x - last.x, q.y - last.y) < 5.0 * s) continue;
        taken.push_back({q.x - 5.0 * s, q.y - 5.0 * s, 10.0 * s, 10.0 * s});
        last = q;
      }
    }
  }
  for (const GeoPoint& g : {start, goal}) {
    const Vec2 p = layout.to_px(g.lon_deg, g.lat_deg);
    taken.push_back({p.x - 12.0 * s, p.y - 12.0 * s, 24.0 * s, 24.0 * s});
  }

  if (contour_interval > 0.0) {
    const double font = 11.0 * s;
    cv.push_clip(plot);
    for (const Label& l : place_contour_labels(cv, layout, contours, contour_interval, font, s, taken)) {
      const render::TextMetrics m = cv.measure_text(l.text, font);
      cv.fill_polygon(rotated_box(l.at, m.width, m.height(), l.angle_deg, 1.5 * s), Color{1.0f, 1.0f, 1.0f, 0.6f});
      cv.text(l.at, l.text,
              {.size_px = font, .color = Color::hex(0x1A1A26), .halign = render::HAlign::kCenter,
               .valign = render::VAlign::kMiddle, .rotation_deg = l.angle_deg});
    }
    cv.pop_clip();
  }
  if (!data.credit.empty()) {
    cv.text({options.width_px - margin, options.height_px - margin}, data.credit,
            {.size_px = 11.0 * s, .color = Color::hex(0x777777), .halign = render::HAlign::kRight,
             .valign = render::VAlign::kBottom});
  }
  return fig;
}

}  // namespace auvplan::figures
