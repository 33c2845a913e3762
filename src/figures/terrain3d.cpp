// SPDX-License-Identifier: MIT
#include "figures/terrain3d.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "render/axes3d.h"
#include "render/chart.h"
#include "render/ticks.h"

namespace auvplan::figures {
namespace {

using render::Color;
using render::Rect;
using render::Vec2;
using render::Vec3;

constexpr double kDefaultDistance = 2.2;  // the scenario's default camera distance
constexpr double kFovDeg = 30.0;
constexpr double kDegToRad = std::numbers::pi / 180.0;

// The largest 1-2-5 × 10^k not above `raw` (exaggerations read best as round numbers).
double nice_floor(double raw) {
  const double base = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * base <= raw * (1.0 + 1e-9)) return m * base;
  }
  return base;
}

// Projects data points with one set of camera matrices.
class Projector {
 public:
  Projector(const render::Scene& scene, const Rect& viewport)
      : scene_(scene),
        viewport_(viewport),
        m_(render::camera_matrices(scene.camera, scene.world_bounds(), viewport.width / viewport.height)) {}

  std::optional<Vec2> operator()(const Vec3& data) const {
    const Vec3 w = scene_.to_world(data);
    const double p[4] = {w.x - m_.origin.x, w.y - m_.origin.y, w.z - m_.origin.z, 1.0};
    double v[4], c[4];
    for (int r = 0; r < 4; ++r) {
      v[r] = 0.0;
      for (int k = 0; k < 4; ++k) v[r] += static_cast<double>(m_.view[k * 4 + r]) * p[k];
    }
    for (int r = 0; r < 4; ++r) {
      c[r] = 0.0;
      for (int k = 0; k < 4; ++k) c[r] += static_cast<double>(m_.projection[k * 4 + r]) * v[k];
    }
    if (c[3] <= 1e-12) return std::nullopt;
    return Vec2{viewport_.x + 0.5 * (c[0] / c[3] + 1.0) * viewport_.width,
                viewport_.y + 0.5 * (1.0 - c[1] / c[3]) * viewport_.height};
  }

 private:
  const render::Scene& scene_;
  Rect viewport_;
  render::CameraMatrices m_;
};

Rect unite(const Rect& a, const Rect& b) {
  const double x0 = std::min(a.left(), b.left()), y0 = std::min(a.top(), b.top());
  const double x1 = std::max(a.right(), b.right()), y1 = std::max(a.bottom(), b.bottom());
  return {x0, y0, x1 - x0, y1 - y0};
}

// Screen-space extent of everything drawn in the viewport: the box corners and every label.
Rect drawn_extent(const render::Canvas& canvas, const render::Scene& scene, const Rect& viewport,
                  const render::Box3& box) {
  const Projector project(scene, viewport);
  Rect u{viewport.center().x, viewport.center().y, 0.0, 0.0};
  for (int k = 0; k < 8; ++k) {
    const Vec3 p{(k & 1) ? box.max.x : box.min.x, (k & 2) ? box.max.y : box.min.y,
                 (k & 4) ? box.max.z : box.min.z};
    if (auto q = project(p)) u = unite(u, {q->x, q->y, 0.0, 0.0});
  }
  for (const auto& label : scene.labels()) {
    auto q = project(label.position);
    if (!q) continue;
    const Vec2 at{q->x + label.offset_px.x, q->y + label.offset_px.y};
    u = unite(u, canvas.text_bounds(at, label.text, label.style));
  }
  return u;
}

// Side walls from the seabed's edge down to the box floor, so the surface reads as a block.
render::Mesh side_walls(const terrain::ElevationGrid& g, double floor_z, double z_scale) {
  render::Mesh m;
  m.color = Color::hex(0xD9D1C1);
  auto wall = [&](int count, auto node, Vec3 normal) {
    const auto first = static_cast<std::uint32_t>(m.positions.size());
    for (int k = 0; k < count; ++k) {
      const Vec3 top = node(k);
      m.positions.push_back(top);
      m.positions.push_back({top.x, top.y, floor_z});
      m.normals.push_back(normal);
      m.normals.push_back(normal);
    }
    for (int k = 0; k + 1 < count; ++k) {
      const std::uint32_t a = first + 2 * static_cast<std::uint32_t>(k);
      m.indices.insert(m.indices.end(), {a, a + 1, a + 3, a, a + 3, a + 2});
    }
  };
  const int nx = g.nx, ny = g.ny;
  auto at = [&](int i, int j) { return Vec3{g.x0 + i * g.dx, g.y0 + j * g.dy, g.at(i, j)}; };
  // Normals tilted up from the outward direction: a wall facing away from the light still reads
  // as a lit surface, a little darker than its neighbour. The renderer divides data normals by
  // the scene's scale, so the z part is multiplied by it here to give these world normals at any
  // vertical exaggeration.
  const double t = 1.0 / std::sqrt(1.25);
  const double up = t * z_scale;
  wall(nx, [&](int i) { return at(i, 0); }, {0.0, -0.5 * t, up});
  wall(nx, [&](int i) { return at(i, ny - 1); }, {0.0, 0.5 * t, up});
  wall(ny, [&](int j) { return at(0, j); }, {-0.5 * t, 0.0, up});
  wall(ny, [&](int j) { return at(nx - 1, j); }, {0.5 * t, 0.0, up});
  return m;
}

void check_size(int v, const char* name) {
  if (v < 16 || v > 16384) {
    throw std::invalid_argument(fmt::format("terrain3d.{} must be in [16, 16384], got {}", name, v));
  }
}

}  // namespace

void Terrain3dOptions::validate() const {
  check_size(width_px, "width_px");
  check_size(height_px, "height_px");
  if (!(elevation_deg >= 0.0 && elevation_deg <= 90.0)) {
    throw std::invalid_argument(fmt::format("terrain3d.elevation_deg must be in [0, 90], got {}", elevation_deg));
  }
  if (!std::isfinite(azimuth_deg)) {
    throw std::invalid_argument(fmt::format("terrain3d.azimuth_deg must be finite, got {}", azimuth_deg));
  }
  if (!(distance > 0.0) || !std::isfinite(distance)) {
    throw std::invalid_argument(fmt::format("terrain3d.distance must be > 0, got {}", distance));
  }
  if (!(vertical_exaggeration >= 0.0) || !std::isfinite(vertical_exaggeration)) {
    throw std::invalid_argument(
        fmt::format("terrain3d.vertical_exaggeration must be >= 0, got {}", vertical_exaggeration));
  }
  if (!(contour_interval_m >= 0.0) || !std::isfinite(contour_interval_m)) {
    throw std::invalid_argument(
        fmt::format("terrain3d.contour_interval_m must be >= 0, got {}", contour_interval_m));
  }
  if (surface_nodes < 2 || surface_nodes > 2048) {
    throw std::invalid_argument(fmt::format("terrain3d.surface_nodes must be in [2, 2048], got {}", surface_nodes));
  }
  depth_colormap(colormap);  // throws for an unknown id
}

Terrain3dFigure terrain3d_figure(const terrain::Terrain& terrain, const PathFigureData& data,
                                 const Terrain3dOptions& options) {
  options.validate();
  require_drawable_paths(data.paths, "terrain3d");
  const double s = figure_scale(options.width_px, options.height_px);
  const LocalFrame& frame = terrain.frame();
  const GeoBox& geo = frame.box();
  const double compression = frame.horizontal_compression();
  const terrain::Rect region = terrain.region();
  const double width = region.x_max - region.x_min, height = region.y_max - region.y_min;

  // The planner's surface, resampled finer than the data grid.
  const SeabedRaster seabed = resample_seabed(terrain, options.surface_nodes);
  const terrain::ElevationGrid& grid = seabed.grid;
  const double shoalest = seabed.shoalest_m, deepest_seabed = seabed.deepest_m;
  double deepest = deepest_seabed;
  for (const FigurePath& p : data.paths) {
    for (const LocalPoint& q : p.points) deepest = std::max(deepest, -q.z);
  }
  deepest = std::max({deepest, -data.start.z, -data.goal.z, 1.0});
  const double floor_depth = render::nice_bounds(0.0, deepest, 5).second;

  double exaggeration = options.vertical_exaggeration;
  if (exaggeration <= 0.0) {
    exaggeration = nice_floor(0.3 * std::max(width, height) * compression / floor_depth);
  }

  auto scene = std::make_shared<render::Scene>();
  scene->scale = {1.0, 1.0, exaggeration / compression};

  // Surface coloured by depth, with depth contours from the fragment shader.
  const render::Colormap cmap = depth_colormap(options.colormap);
  std::vector<Color> node_colors(grid.z.size());
  std::vector<double> node_depths(grid.z.size());
  for (std::size_t k = 0; k < grid.z.size(); ++k) {
    node_depths[k] = -grid.z[k];
    node_colors[k] = cmap.map(node_depths[k], shoalest, deepest_seabed);
  }
  render::HeightField field{.nx = grid.nx, .ny = grid.ny, .x0 = grid.x0, .y0 = grid.y0,
                            .dx = grid.dx, .dy = grid.dy, .z = grid.z};
  double contour_interval = 0.0;
  if (options.show_contours) {
    contour_interval = options.contour_interval_m > 0.0
                           ? options.contour_interval_m
                           : nice_contour_interval(shoalest, deepest_seabed, 8);
  }
  scene->add_mesh(render::height_field_mesh(field, node_colors, node_depths),
                  {.interval = contour_interval, .offset = 0.0, .width_px = 1.0 * s,
                   .color = Color{0.0f, 0.0f, 0.0f, 0.33f}});
  scene->add_mesh(side_walls(grid, -floor_depth, scene->scale.z));

  // Paths: a lit tube, depth tested, plus a faint on-top trace that shows through ridges.
  for (std::size_t n = 0; n < data.paths.size(); ++n) {
    const FigurePath& p = data.paths[n];
    std::vector<Vec3> pts;
    pts.reserve(p.points.size());
    for (const LocalPoint& q : p.points) pts.push_back({q.x, q.y, q.z});
    // Drop lines from the route points to the seabed show the height above it, which a tube
    // alone does not (a path at 300 m over a 1000 m seabed looks as if it lay on it). Only for the
    // primary path: for every path they would hide the seabed.
    // On a trajectory the drop lines start at the route points, which are also marked.
    const std::vector<LocalPoint>& vertices = p.route.empty() ? p.points : p.route;
    for (std::size_t k = 1; n == 0 && k + 1 < vertices.size(); ++k) {
      const LocalPoint& q = vertices[k];
      scene->add_line({{q.x, q.y, q.z}, {q.x, q.y, terrain.elevation(q.x, q.y)}},
                      {.color = Color{0.15f, 0.15f, 0.15f, 0.55f}, .width_px = 1.0 * s});
      if (!p.route.empty()) {
        scene->add_sphere({q.x, q.y, q.z}, {.radius = 3.5 * s, .unit = render::SizeUnit::kPixels,
                                            .color = render::colors::kWhite});
      }
    }
    scene->add_tube(pts, {.radius = 3.2 * s, .unit = render::SizeUnit::kPixels, .sides = 14, .color = p.color});
    scene->add_line(pts, {.color = p.color.with_alpha(0.45f), .width_px = 1.6 * s, .on_top = true});
  }
  // Endpoints drawn last and on top: they must be findable from any view.
  scene->add_sphere({data.start.x, data.start.y, data.start.z},
                    {.radius = 7.0 * s, .unit = render::SizeUnit::kPixels, .color = render::colors::kBlack, .on_top = true});
  scene->add_sphere({data.goal.x, data.goal.y, data.goal.z},
                    {.radius = 7.0 * s, .unit = render::SizeUnit::kPixels, .color = render::colors::kRed, .on_top = true});

  render::Camera camera;
  camera.azimuth_deg = options.azimuth_deg;
  camera.elevation_deg = std::min(options.elevation_deg, 89.5);
  camera.fov_y_deg = kFovDeg;
  scene->camera = camera;

  // Axes: ticks at round longitudes, latitudes and depths, placed at their planning-frame values.
  render::Box3 box;
  box.extend(Vec3{region.x_min, region.y_min, -floor_depth});
  box.extend(Vec3{region.x_max, region.y_max, 0.0});
  render::AxesBoxOptions axes;
  axes.color = Color::hex(0x555555);
  axes.line_width_px = 1.1 * s;
  axes.tick_style.size_px = 12.5 * s;
  axes.label_style.size_px = 14.0 * s;
  const auto lon_ticks = render::linear_ticks(geo.lon_min_deg, geo.lon_max_deg, 5);
  const auto lat_ticks = render::linear_ticks(geo.lat_min_deg, geo.lat_max_deg, 5);
  const double lon_step = render::linear_tick_step(geo.lon_min_deg, geo.lon_max_deg, 5);
  const double lat_step = render::linear_tick_step(geo.lat_min_deg, geo.lat_max_deg, 5);
  auto lon_of_x = [&](double x) {
    return geo.lon_min_deg + (x - region.x_min) / width * (geo.lon_max_deg - geo.lon_min_deg);
  };
  auto lat_of_y = [&](double y) {
    return geo.lat_min_deg + (y - region.y_min) / height * (geo.lat_max_deg - geo.lat_min_deg);
  };
  std::vector<double> lon_values, lat_values;
  for (const auto& t : lon_ticks) {
    axes.x.ticks.push_back(frame.local_from_geo({t.value, geo.center_lat_deg(), 0.0}).x);
    lon_values.push_back(t.value);
  }
  for (const auto& t : lat_ticks) {
    axes.y.ticks.push_back(frame.local_from_geo({geo.center_lon_deg(), t.value, 0.0}).y);
    lat_values.push_back(t.value);
  }
  // In a projected frame meridians and parallels are not straight: a tick marks where its line
  // crosses the region's centre line and is labelled with its own value.
  auto value_at = [](const std::vector<double>& at, const std::vector<double>& values, double v) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < at.size(); ++k) {
      if (std::abs(at[k] - v) < std::abs(at[best] - v)) best = k;
    }
    return values[best];
  };
  if (frame.axis_aligned()) {
    axes.x.format = [=](double x) { return format_longitude(lon_of_x(x), lon_step); };
    axes.y.format = [=](double y) { return format_latitude(lat_of_y(y), lat_step); };
  } else {
    axes.x.format = [=, xs = axes.x.ticks](double x) {
      return format_longitude(value_at(xs, lon_values, x), lon_step);
    };
    axes.y.format = [=, ys = axes.y.ticks](double y) {
      return format_latitude(value_at(ys, lat_values, y), lat_step);
    };
  }
  axes.x.label = "Longitude";
  axes.y.label = "Latitude";
  // The vertical edge carrying the depth ticks sits where add_axes_box puts it: at the far end
  // of the bottom x edge nearest the eye.
  const double az_rad = camera.azimuth_deg * kDegToRad;
  const double y_near = std::cos(az_rad) >= 0.0 ? box.max.y : box.min.y;
  const double x_near = std::sin(az_rad) >= 0.0 ? box.max.x : box.min.x;
  const double x_vert = x_near == box.max.x ? box.min.x : box.max.x;

  // Page layout: header, legend row, the scene, the colour bar on the right, credit below.
  Terrain3dFigure fig{render::Canvas(options.width_px, options.height_px), nullptr, {}, exaggeration};
  render::Canvas& canvas = fig.canvas;
  const std::string title = data.title.empty() ? "Seabed and planned path (3D view)"
                                               : fmt::format("{}: seabed and planned path (3D view)", data.title);
  std::string subtitle = fmt::format("Vertical exaggeration {}\u00D7; camera bearing {}\u00B0, {}\u00B0 above the horizon",
                                     render::format_number(exaggeration, exaggeration < 1 ? 0.01 : 1.0),
                                     render::format_number(options.azimuth_deg, 1.0),
                                     render::format_number(camera.elevation_deg, 0.5));
  if (contour_interval > 0.0) {
    subtitle += fmt::format("; contours every {} m", render::format_number(contour_interval, contour_interval));
  }
  double y = draw_header(canvas, title, subtitle, s);
  const double margin = 14.0 * s;
  y += draw_legend_row(canvas, {margin, y + 2.0 * s}, options.width_px - 2.0 * margin,
                       path_legend_items(data, s), s)
           .height +
       8.0 * s;

  const double credit_h = data.credit.empty() ? 0.0 : canvas.measure_text("Ag", 11.0 * s).height() + 4.0 * s;
  render::ColorBarOptions bar{.colormap = depth_colormap_render_id(options.colormap),
                              .min = shoalest, .max = deepest_seabed, .min_at_top = true,
                              .label = "Seabed depth (m)", .width_px = 16.0 * s};
  const double tick_px = 12.5 * s, label_px = 14.0 * s;
  const double bar_w = render::color_bar_width(canvas, bar, tick_px, label_px);
  const Rect viewport{margin, y, options.width_px - 2.0 * margin - bar_w - 10.0 * s,
                      options.height_px - y - margin - credit_h};
  if (viewport.width < 16.0 || viewport.height < 16.0) {
    throw std::invalid_argument(fmt::format("terrain3d: {}x{} px is too small for the figure",
                                            options.width_px, options.height_px));
  }

  // Depth ticks as dense as the vertical edge's length on screen allows (it is short at small
  // exaggerations): measured with the camera fitted to the box before the axes exist.
  const double aspect = viewport.width / viewport.height;
  scene->fit_camera(aspect, 0.06);
  bool show_depth_axis = true;
  {
    const Projector project(*scene, viewport);
    const auto a = project({x_vert, y_near, -floor_depth}), b = project({x_vert, y_near, 0.0});
    const double edge_px = (a && b) ? std::hypot(a->x - b->x, a->y - b->y) : 0.0;
    const double min_gap = 2.0 * axes.tick_style.size_px;
    int target = 6;
    for (; target > 2; --target) {
      const double step = render::linear_tick_step(0.0, floor_depth, target);
      if (edge_px * step / floor_depth >= min_gap) break;
    }
    const double depth_step = render::linear_tick_step(0.0, floor_depth, target);
    for (const auto& t : render::linear_ticks(0.0, floor_depth, target)) axes.z.ticks.push_back(-t.value);
    if (axes.z.ticks.size() > 2 && edge_px * depth_step / floor_depth < min_gap) {
      axes.z.ticks = {0.0, -floor_depth};  // too short for round steps: the two ends only
    }
    if (edge_px < 3.0 * axes.tick_style.size_px) {
      // Seen from (nearly) straight above the edge is a dot: no depth axis at all. An empty list
      // would mean automatic ticks, so the one tick lies outside the box, where none is drawn.
      show_depth_axis = false;
      axes.z.ticks = {1e300};
    }
    axes.z.step_format = [](double z, double step) { return render::format_number(std::abs(z), step); };

    // Where the nearest corner holds a longitude and a latitude tick, their labels can meet
    // (views along the box diagonal): then the latitude one goes.
    const double size = std::max(width * scene->scale.x, height * scene->scale.y);
    const double y_out = std::cos(az_rad) >= 0.0 ? 1.0 : -1.0, x_out = std::sin(az_rad) >= 0.0 ? 1.0 : -1.0;
    auto corner_box = [&](Vec3 at, const std::string& text) -> std::optional<Rect> {
      const auto q = project(at);
      if (!q) return std::nullopt;
      return canvas.text_bounds(*q, text, axes.tick_style);
    };
    const auto near = [](double u, double v, double span) { return std::abs(u - v) <= 1e-9 * span; };
    const auto lon_corner = std::find_if(axes.x.ticks.begin(), axes.x.ticks.end(),
                                         [&](double v) { return near(v, x_near, width); });
    const auto lat_corner = std::find_if(axes.y.ticks.begin(), axes.y.ticks.end(),
                                         [&](double v) { return near(v, y_near, height); });
    if (lon_corner != axes.x.ticks.end() && lat_corner != axes.y.ticks.end()) {
      const auto bx = corner_box({x_near, y_near + y_out * axes.label_fraction * size / scene->scale.y, box.min.z},
                                 axes.x.format(x_near));
      const auto by = corner_box({x_near + x_out * axes.label_fraction * size / scene->scale.x, y_near, box.min.z},
                                 axes.y.format(y_near));
      if (bx && by && bx->inset(-3.0 * s).overlaps(*by)) axes.y.ticks.erase(lat_corner);
    }
  }
  if (show_depth_axis) axes.z.label = "Depth (m)";
  axes.z_title_on_top = true;
  render::add_axes_box(*scene, box, axes);

  // Fit the box, then re-centre and shrink until its labels are inside the viewport too.
  scene->fit_camera(aspect, 0.02);
  for (int iter = 0; iter < 6; ++iter) {
    const Rect u = drawn_extent(canvas, *scene, viewport, box);
    const Rect inner = viewport.inset(2.0 * s);
    const bool inside = u.left() >= inner.left() && u.right() <= inner.right() && u.top() >= inner.top() &&
                        u.bottom() <= inner.bottom();
    const double du = u.center().x - viewport.center().x, dv = u.center().y - viewport.center().y;
    if (inside && std::abs(du) < 2.0 * s && std::abs(dv) < 2.0 * s) break;
    // Move the target by the offset of the drawn extent (in world units at the target).
    const double az = scene->camera.azimuth_deg * kDegToRad, el = scene->camera.elevation_deg * kDegToRad;
    const Vec3 right{-std::cos(az), std::sin(az), 0.0};
    const Vec3 fwd{-std::cos(el) * std::sin(az), -std::cos(el) * std::cos(az), -std::sin(el)};
    const Vec3 up{right.y * fwd.z - right.z * fwd.y, right.z * fwd.x - right.x * fwd.z,
                  right.x * fwd.y - right.y * fwd.x};
    const double wpp = 2.0 * scene->camera.distance * std::tan(0.5 * kFovDeg * kDegToRad) / viewport.height;
    render::Camera& cam = scene->camera;
    cam.target = {cam.target.x + (right.x * du - up.x * dv) * wpp, cam.target.y + (right.y * du - up.y * dv) * wpp,
                  cam.target.z + (right.z * du - up.z * dv) * wpp};
    // Scale so the (centred) extent fits, with a little slack.
    const double fx = inner.width / std::max(u.width, 1.0), fy = inner.height / std::max(u.height, 1.0);
    const double f = std::min(fx, fy);
    if (f < 1.0) cam.distance /= f * 0.99;
  }
  scene->camera.distance *= options.distance / kDefaultDistance;
  const Rect drawn = drawn_extent(canvas, *scene, viewport, box);

  fig.viewport = viewport;
  fig.scene = scene;
  canvas.scene(scene, viewport);

  const double bar_h = std::min(0.6 * viewport.height, 520.0 * s);
  // The colour bar sits close to what the scene covers, not at the page edge.
  const double bar_x = std::clamp(drawn.right() + 30.0 * s, viewport.right() - 0.25 * viewport.width,
                                  options.width_px - margin - bar_w);
  const Rect bar_rect{bar_x, viewport.center().y - 0.5 * bar_h, bar.width_px, bar_h};
  render::draw_color_bar(canvas, bar_rect, bar, tick_px, label_px);
  if (!data.credit.empty()) {
    canvas.text({options.width_px - margin, options.height_px - margin}, data.credit,
                {.size_px = 11.0 * s, .color = Color::hex(0x777777), .halign = render::HAlign::kRight,
                 .valign = render::VAlign::kBottom});
  }
  return fig;
}

}  // namespace auvplan::figures
