// SPDX-License-Identifier: MIT
#include "figures/terrain3d.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

#include "figures/furniture.h"
#include "figures/relief.h"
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
        m_(render::camera_matrices(scene.camera, scene.world_bounds(),
                                   viewport.width / viewport.height)) {}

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
render::Mesh side_walls(const terrain::ElevationGrid& g, double floor_z, double z_scale,
                        Color color) {
  render::Mesh m;
  m.color = color;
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

// The block's vertical extent and scale: the deepest of seabed, paths and endpoints, rounded to a
// whole depth tick; the top at the highest land (relief above the sea surface is not cut off);
// the exaggeration (the spec's, else a round one making the box about 30 % as deep as it is wide).
struct BlockDepth {
  double floor_depth = 0.0;
  double exaggeration = 1.0;
  double top_z = 0.0;  // the box's top: 0 (the sea surface) or the highest land
};

BlockDepth block_depth(const terrain::Terrain& terrain, const SeabedRaster& seabed,
                       const PathFigureData& data, const FigureSpec& spec) {
  double deepest = seabed.deepest_m;
  for (const FigurePath& p : data.paths) {
    for (const LocalPoint& q : p.points) deepest = std::max(deepest, -q.z);
  }
  deepest = std::max({deepest, -data.start.z, -data.goal.z, 1.0});
  BlockDepth b{render::nice_bounds(0.0, deepest, 5).second, spec.vertical_exaggeration,
               std::max(0.0, -seabed.shoalest_m)};
  if (b.exaggeration <= 0.0) {
    const terrain::Rect region = terrain.region();
    const double extent = std::max(region.x_max - region.x_min, region.y_max - region.y_min);
    b.exaggeration = nice_floor(0.3 * extent * terrain.frame().horizontal_compression() /
                                (b.floor_depth + b.top_z));
  }
  return b;
}

// Data layer: the planner's surface coloured as relief (land on its own scale), with depth
// contours from the fragment shader, the block's side walls, and a translucent sea surface at
// 0 m, so depth reads as depth below it. Returns the contour interval drawn (0 = none).
double add_seabed_layer(render::Scene& scene, const SeabedRaster& seabed, double floor_depth,
                        const FigureSpec& spec, const FigureStyle& style) {
  const terrain::ElevationGrid& grid = seabed.grid;
  const ReliefColors relief(spec.colormap, seabed.shoalest_m, seabed.deepest_m, style);
  std::vector<Color> node_colors(grid.z.size());
  std::vector<double> node_depths(grid.z.size());
  for (std::size_t k = 0; k < grid.z.size(); ++k) {
    node_depths[k] = -grid.z[k];
    node_colors[k] = relief.at_depth(node_depths[k]);
  }
  render::HeightField field{.nx = grid.nx,
                            .ny = grid.ny,
                            .x0 = grid.x0,
                            .y0 = grid.y0,
                            .dx = grid.dx,
                            .dy = grid.dy,
                            .z = grid.z};
  double interval = 0.0;
  if (spec.show_contours) {
    interval = spec.contour_interval_m > 0.0
                   ? spec.contour_interval_m
                   : nice_contour_interval(seabed.shoalest_m, seabed.deepest_m, 8);
  }
  scene.add_mesh(render::height_field_mesh(field, node_colors, node_depths),
                 {.interval = interval,
                  .offset = 0.0,
                  .width_px = style.px(style.block.contour_width),
                  .color = style.block.contour});
  scene.add_mesh(side_walls(grid, -floor_depth, scene.scale.z, style.block.wall));
  const double x1 = grid.x0 + (grid.nx - 1) * grid.dx, y1 = grid.y0 + (grid.ny - 1) * grid.dy;
  render::Mesh sea;
  sea.positions = {{grid.x0, grid.y0, 0.0}, {x1, grid.y0, 0.0}, {x1, y1, 0.0}, {grid.x0, y1, 0.0}};
  sea.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  sea.indices = {0, 1, 2, 0, 2, 3};
  sea.color = style.scene_path.sea;
  sea.opacity = style.scene_path.sea_alpha;
  scene.add_mesh(std::move(sea));
  return interval;
}

// Points along `path` about `step` apart (every vertex kept), for lines that follow the seabed.
std::vector<LocalPoint> densify(const std::vector<LocalPoint>& path, double step) {
  std::vector<LocalPoint> out;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const LocalPoint& a = path[k];
    const LocalPoint& b = path[k + 1];
    const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / step)));
    for (int i = 0; i < n; ++i) {
      const double t = static_cast<double>(i) / n;
      out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)});
    }
  }
  out.push_back(path.back());
  return out;
}

// Depth cues of the featured path: a translucent curtain down to the seabed, its shadow (trace)
// on the seabed, and drop lines from the route points (the optimizer's variables).
void add_depth_cues(render::Scene& scene, const terrain::Terrain& terrain, const FigurePath& p,
                    const FigureStyle& style) {
  const FigureStyle::ScenePaths& sp = style.scene_path;
  const terrain::Rect region = terrain.region();
  const std::vector<LocalPoint> dense =
      densify(p.points, 0.004 * std::max(region.x_max - region.x_min, region.y_max - region.y_min));
  render::Mesh curtain;
  std::vector<Vec3> shadow;
  for (const LocalPoint& q : dense) {
    const double bed = terrain.elevation(q.x, q.y);
    curtain.positions.push_back({q.x, q.y, q.z});
    curtain.positions.push_back({q.x, q.y, std::min(q.z, bed)});
    shadow.push_back({q.x, q.y, bed});
  }
  for (std::uint32_t k = 0; k + 1 < dense.size(); ++k) {
    const std::uint32_t a = 2 * k;
    curtain.indices.insert(curtain.indices.end(), {a, a + 1, a + 3, a, a + 3, a + 2});
  }
  curtain.color = p.color;
  curtain.opacity = sp.curtain_alpha;
  scene.add_mesh(std::move(curtain));
  scene.add_line(shadow, {.color = sp.shadow, .width_px = style.px(sp.shadow_width)});
  // On a trajectory the drop lines start at the route points, which are also marked.
  const std::vector<LocalPoint>& vertices = p.route.empty() ? p.points : p.route;
  for (std::size_t k = 1; k + 1 < vertices.size(); ++k) {
    const LocalPoint& q = vertices[k];
    scene.add_line({{q.x, q.y, q.z}, {q.x, q.y, terrain.elevation(q.x, q.y)}},
                   {.color = sp.drop_line, .width_px = style.px(sp.drop_line_width)});
    if (!p.route.empty()) {
      scene.add_sphere({q.x, q.y, q.z}, {.radius = style.px(sp.route_point_radius),
                                         .unit = render::SizeUnit::kPixels,
                                         .color = render::colors::kWhite});
    }
  }
}

// Data layers: the other paths as thin translucent lines (their runaways must not fill the
// view); the featured path as a lit tube with its depth cues and a faint on-top trace that shows
// through ridges; red spheres where a failing featured path is too close to the seabed; the
// endpoints last and on top, findable from any view (an invalid one labelled).
bool add_path_layers(render::Scene& scene, const terrain::Terrain& terrain,
                     const PathFigureData& data, const FigureStyle& style) {
  const FigureStyle::ScenePaths& sp = style.scene_path;
  auto points3 = [](const std::vector<LocalPoint>& pts) {
    std::vector<Vec3> out;
    out.reserve(pts.size());
    for (const LocalPoint& q : pts) out.push_back({q.x, q.y, q.z});
    return out;
  };
  for (std::size_t n = 1; n < data.paths.size(); ++n) {
    scene.add_line(points3(data.paths[n].points),
                   {.color = data.paths[n].color.with_alpha(sp.muted_alpha),
                    .width_px = style.px(sp.muted_width)});
  }
  bool collisions = false;
  if (!data.paths.empty()) {
    const FigurePath& p = data.paths.front();
    add_depth_cues(scene, terrain, p, style);
    const std::vector<Vec3> pts = points3(p.points);
    scene.add_tube(pts, {.radius = style.px(sp.tube_radius),
                         .unit = render::SizeUnit::kPixels,
                         .sides = sp.tube_sides,
                         .color = p.color});
    scene.add_line(pts, {.color = p.color.with_alpha(sp.trace_alpha),
                         .width_px = style.px(sp.trace_width),
                         .on_top = true});
    if (!p.feasible) {
      const terrain::Rect region = terrain.region();
      const std::vector<LocalPoint> hits = collision_points(
          terrain, p.points, data.min_clearance_m,
          0.01 * std::max(region.x_max - region.x_min, region.y_max - region.y_min));
      for (const LocalPoint& q : hits) {
        scene.add_sphere({q.x, q.y, q.z}, {.radius = style.px(sp.collision_radius),
                                           .unit = render::SizeUnit::kPixels,
                                           .color = style.map_path.collision,
                                           .on_top = true});
      }
      collisions = !hits.empty();
    }
  }
  for (const auto& [at, color, name, problem] :
       {std::tuple{data.start, style.endpoint.start, "start", data.start_problem},
        std::tuple{data.goal, style.endpoint.goal, "goal", data.goal_problem}}) {
    scene.add_sphere({at.x, at.y, at.z}, {.radius = style.px(sp.endpoint_radius),
                                          .unit = render::SizeUnit::kPixels,
                                          .color = color,
                                          .on_top = true});
    if (!problem.empty()) {
      scene.add_label(
          {at.x, at.y, at.z}, fmt::format("invalid {}", name),
          style.text(TextRole::kCallout, render::HAlign::kCenter, render::VAlign::kBottom),
          {0.0, -style.px(2.0 * sp.endpoint_radius)});
    }
  }
  return collisions;
}

// The edges of the axes box nearest the eye, where add_axes_box puts the ticks.
struct NearEdges {
  double x_near, y_near, x_vert;  // x_vert: the vertical edge carrying the depth ticks
  double x_out, y_out;            // outward directions of the near edges (±1)
};

NearEdges near_edges(const render::Box3& box, double azimuth_deg) {
  const double az_rad = azimuth_deg * kDegToRad;
  NearEdges e{};
  e.y_near = std::cos(az_rad) >= 0.0 ? box.max.y : box.min.y;
  e.x_near = std::sin(az_rad) >= 0.0 ? box.max.x : box.min.x;
  e.x_vert = e.x_near == box.max.x ? box.min.x : box.max.x;
  e.y_out = std::cos(az_rad) >= 0.0 ? 1.0 : -1.0;
  e.x_out = std::sin(az_rad) >= 0.0 ? 1.0 : -1.0;
  return e;
}

// Layout: longitude and latitude ticks at round values, placed at their planning-frame values.
render::AxesBoxOptions horizontal_axes(const LocalFrame& frame, const terrain::Rect& region,
                                       const FigureStyle& style) {
  const GeoBox& geo = frame.box();
  const double width = region.x_max - region.x_min, height = region.y_max - region.y_min;
  render::AxesBoxOptions axes;
  axes.color = style.ink.outline;
  axes.line_width_px = style.px(style.block.axis_width);
  axes.tick_style.size_px = style.px(style.font.axis3d_tick);
  axes.label_style.size_px = style.px(style.font.axis3d_label);
  const double lon_step = render::linear_tick_step(geo.lon_min_deg, geo.lon_max_deg, 5);
  const double lat_step = render::linear_tick_step(geo.lat_min_deg, geo.lat_max_deg, 5);
  auto lon_of_x = [=](double x) {
    return geo.lon_min_deg + (x - region.x_min) / width * (geo.lon_max_deg - geo.lon_min_deg);
  };
  auto lat_of_y = [=](double y) {
    return geo.lat_min_deg + (y - region.y_min) / height * (geo.lat_max_deg - geo.lat_min_deg);
  };
  std::vector<double> lon_values, lat_values;
  for (const auto& t : render::linear_ticks(geo.lon_min_deg, geo.lon_max_deg, 5)) {
    axes.x.ticks.push_back(frame.local_from_geo({t.value, geo.center_lat_deg(), 0.0}).x);
    lon_values.push_back(t.value);
  }
  for (const auto& t : render::linear_ticks(geo.lat_min_deg, geo.lat_max_deg, 5)) {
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
  return axes;
}

// Layout: depth ticks as dense as the vertical edge's length on screen allows (it is short at
// small exaggerations), measured with the camera fitted to the box before the axes exist. Returns
// whether there is a depth axis at all.
bool set_depth_ticks(render::AxesBoxOptions& axes, double edge_px, double floor_depth) {
  const double min_gap = 2.0 * axes.tick_style.size_px;
  int target = 6;
  for (; target > 2; --target) {
    const double step = render::linear_tick_step(0.0, floor_depth, target);
    if (edge_px * step / floor_depth >= min_gap) break;
  }
  const double depth_step = render::linear_tick_step(0.0, floor_depth, target);
  for (const auto& t : render::linear_ticks(0.0, floor_depth, target))
    axes.z.ticks.push_back(-t.value);
  if (axes.z.ticks.size() > 2 && edge_px * depth_step / floor_depth < min_gap) {
    axes.z.ticks = {0.0, -floor_depth};  // too short for round steps: the two ends only
  }
  axes.z.step_format = [](double z, double step) {
    return render::format_number(std::abs(z), step);
  };
  if (edge_px < 3.0 * axes.tick_style.size_px) {
    // Seen from (nearly) straight above the edge is a dot: no depth axis at all. An empty list
    // would mean automatic ticks, so the one tick lies outside the box, where none is drawn.
    axes.z.ticks = {1e300};
    return false;
  }
  return true;
}

// Where the nearest corner holds a longitude and a latitude tick, their labels can meet (views
// along the box diagonal): then the latitude one goes.
void drop_clashing_corner_tick(render::AxesBoxOptions& axes, const render::Canvas& canvas,
                               const Projector& project, const render::Scene& scene,
                               const render::Box3& box, const NearEdges& e,
                               const FigureStyle& style) {
  const double width = box.max.x - box.min.x, height = box.max.y - box.min.y;
  const double size = std::max(width * scene.scale.x, height * scene.scale.y);
  auto corner_box = [&](Vec3 at, const std::string& text) -> std::optional<Rect> {
    const auto q = project(at);
    if (!q) return std::nullopt;
    return canvas.text_bounds(*q, text, axes.tick_style);
  };
  const auto near = [](double u, double v, double span) { return std::abs(u - v) <= 1e-9 * span; };
  const auto lon_corner = std::find_if(axes.x.ticks.begin(), axes.x.ticks.end(),
                                       [&](double v) { return near(v, e.x_near, width); });
  const auto lat_corner = std::find_if(axes.y.ticks.begin(), axes.y.ticks.end(),
                                       [&](double v) { return near(v, e.y_near, height); });
  if (lon_corner == axes.x.ticks.end() || lat_corner == axes.y.ticks.end()) return;
  const auto bx = corner_box(
      {e.x_near, e.y_near + e.y_out * axes.label_fraction * size / scene.scale.y, box.min.z},
      axes.x.format(e.x_near));
  const auto by = corner_box(
      {e.x_near + e.x_out * axes.label_fraction * size / scene.scale.x, e.y_near, box.min.z},
      axes.y.format(e.y_near));
  if (bx && by && bx->inset(-style.px(style.block.label_clearance)).overlaps(*by))
    axes.y.ticks.erase(lat_corner);
}

// Layout: fits the box, then re-centres and shrinks until its labels are inside the viewport
// too; finally applies the spec's zoom.
void fit_view(render::Scene& scene, const render::Canvas& canvas, const Rect& viewport,
              const render::Box3& box, double distance, const FigureStyle& style) {
  scene.fit_camera(viewport.width / viewport.height, 0.02);
  const double tolerance = style.px(style.block.fit_inset);
  for (int iter = 0; iter < 6; ++iter) {
    const Rect u = drawn_extent(canvas, scene, viewport, box);
    const Rect inner = viewport.inset(tolerance);
    const bool inside = u.left() >= inner.left() && u.right() <= inner.right() &&
                        u.top() >= inner.top() && u.bottom() <= inner.bottom();
    const double du = u.center().x - viewport.center().x, dv = u.center().y - viewport.center().y;
    if (inside && std::abs(du) < tolerance && std::abs(dv) < tolerance) break;
    // Move the target by the offset of the drawn extent (in world units at the target).
    const double az = scene.camera.azimuth_deg * kDegToRad,
                 el = scene.camera.elevation_deg * kDegToRad;
    const Vec3 right{-std::cos(az), std::sin(az), 0.0};
    const Vec3 fwd{-std::cos(el) * std::sin(az), -std::cos(el) * std::cos(az), -std::sin(el)};
    const Vec3 up{right.y * fwd.z - right.z * fwd.y, right.z * fwd.x - right.x * fwd.z,
                  right.x * fwd.y - right.y * fwd.x};
    const double wpp =
        2.0 * scene.camera.distance * std::tan(0.5 * kFovDeg * kDegToRad) / viewport.height;
    render::Camera& cam = scene.camera;
    cam.target = {cam.target.x + (right.x * du - up.x * dv) * wpp,
                  cam.target.y + (right.y * du - up.y * dv) * wpp,
                  cam.target.z + (right.z * du - up.z * dv) * wpp};
    // Scale so the (centred) extent fits, with a little slack.
    const double fx = inner.width / std::max(u.width, 1.0),
                 fy = inner.height / std::max(u.height, 1.0);
    const double f = std::min(fx, fy);
    if (f < 1.0) cam.distance /= f * 0.99;
  }
  scene.camera.distance *= distance / kDefaultDistance;
}

std::string terrain3d_subtitle(double exaggeration, double contour_interval, const FigureSpec& spec,
                               double elevation_deg) {
  std::string subtitle = fmt::format(
      "Vertical exaggeration {}\u00D7; camera bearing {}\u00B0, {}\u00B0 above the horizon",
      render::format_number(exaggeration, exaggeration < 1 ? 0.01 : 1.0),
      render::format_number(spec.camera.azimuth_deg, 1.0),
      render::format_number(elevation_deg, 0.5));
  if (contour_interval > 0.0) {
    subtitle += fmt::format("; contours every {} m",
                            render::format_number(contour_interval, contour_interval));
  }
  return subtitle;
}

std::string terrain3d_caption(const PathFigureData& data, double exaggeration, bool land,
                              bool collisions) {
  std::string c = fmt::format(
      "3D view of the seabed{} under a translucent sea surface at 0 m, depth exaggerated {}\u00D7",
      land ? " and land (a colour scale of its own)" : "",
      render::format_number(exaggeration, exaggeration < 1 ? 0.01 : 1.0));
  if (!data.paths.empty()) {
    const FigurePath& p = data.paths.front();
    c += fmt::format(
        "; the featured path ({}, {}) as a tube, with a translucent curtain and drop lines down to "
        "the "
        "seabed and its trace on it",
        p.label.empty() ? "path" : p.label, data.featured_note);
    if (collisions) c += ", red spheres where it is too close to the seabed";
  }
  if (data.paths.size() > 1) c += "; the best path of each other algorithm as a thin line";
  c += "; start black, goal red";
  if (!data.start_problem.empty())
    c += fmt::format(" (the start is invalid: {})", data.start_problem);
  if (!data.goal_problem.empty()) c += fmt::format(" (the goal is invalid: {})", data.goal_problem);
  return c + ".";
}

// The whole figure at the spec's size.
Terrain3dFigure draw_terrain3d(const terrain::Terrain& terrain, const PathFigureData& data,
                               const FigureSpec& spec, const SeabedRaster& seabed) {
  const FigureStyle style = spec.scaled_style();
  const terrain::Rect region = terrain.region();

  // Data layers in a scene scaled by the exaggeration.
  const BlockDepth depth = block_depth(terrain, seabed, data, spec);
  auto scene = std::make_shared<render::Scene>();
  scene->scale = {1.0, 1.0, depth.exaggeration / terrain.frame().horizontal_compression()};
  const double contour_interval = add_seabed_layer(*scene, seabed, depth.floor_depth, spec, style);
  const bool collisions = add_path_layers(*scene, terrain, data, style);
  scene->camera.azimuth_deg = spec.camera.azimuth_deg;
  scene->camera.elevation_deg = std::min(spec.camera.elevation_deg, 89.5);
  scene->camera.fov_y_deg = kFovDeg;
  const ReliefColors relief(spec.colormap, seabed.shoalest_m, seabed.deepest_m, style);

  // Page layout: header, legend row, the scene, the colour bar on the right, footer below.
  Terrain3dFigure fig{render::Canvas(spec.width_px, spec.height_px),
                      nullptr,
                      {},
                      depth.exaggeration,
                      terrain3d_caption(data, depth.exaggeration, relief.has_land(), collisions),
                      0.0};
  render::Canvas& canvas = fig.canvas;
  const std::string title = data.title.empty()
                                ? "Seabed and planned path (3D view)"
                                : fmt::format("{}: seabed and planned path (3D view)", data.title);
  double y = draw_header(
      canvas, title,
      terrain3d_subtitle(depth.exaggeration, contour_interval, spec, scene->camera.elevation_deg),
      style);
  std::vector<LegendItem> legend = path_legend_items(data, style);
  if (collisions) {
    legend.push_back(
        {.label = "too close to the seabed",
         .marker = render::MarkerStyle{.shape = render::MarkerShape::kCircle,
                                       .size_px = style.px(2.0 * style.scene_path.collision_radius),
                                       .fill = style.map_path.collision}});
  }
  y += draw_page_legend(canvas, y, legend, style).height + style.px(style.page.below_legend_3d);
  const double margin = style.px(style.page.margin);
  const render::ColorBarOptions bar = relief.color_bar(style.px(style.block.color_bar_width));
  const double tick_px = style.px(style.font.axis3d_tick),
               label_px = style.px(style.font.axis3d_label);
  const double bar_w = render::color_bar_width(canvas, bar, tick_px, label_px);
  const double foot = footer_height(canvas, spec.credit, data.footer, style);
  const Rect viewport{margin, y,
                      spec.width_px - 2.0 * margin - bar_w - style.px(style.block.color_bar_gap),
                      spec.height_px - y - margin - foot};
  if (viewport.width < 16.0 || viewport.height < 16.0) {
    throw std::invalid_argument(fmt::format("terrain3d: {}x{} px is too small for the figure",
                                            spec.width_px, spec.height_px));
  }

  // Axes, with depth ticks fitted to the vertical edge as first seen.
  render::Box3 box;
  box.extend(Vec3{region.x_min, region.y_min, -depth.floor_depth});
  box.extend(Vec3{region.x_max, region.y_max, depth.top_z});
  render::AxesBoxOptions axes = horizontal_axes(terrain.frame(), region, style);
  const NearEdges edges = near_edges(box, scene->camera.azimuth_deg);
  scene->fit_camera(viewport.width / viewport.height, 0.06);
  bool show_depth_axis = true;
  {
    const Projector project(*scene, viewport);
    const auto a = project({edges.x_vert, edges.y_near, -depth.floor_depth});
    const auto b = project({edges.x_vert, edges.y_near, 0.0});
    show_depth_axis = set_depth_ticks(axes, (a && b) ? std::hypot(a->x - b->x, a->y - b->y) : 0.0,
                                      depth.floor_depth);
    drop_clashing_corner_tick(axes, canvas, project, *scene, box, edges, style);
  }
  if (show_depth_axis) axes.z.label = "Depth (m)";
  axes.z_title_on_top = true;
  render::add_axes_box(*scene, box, axes);
  fit_view(*scene, canvas, viewport, box, spec.camera.distance, style);
  const Rect drawn = drawn_extent(canvas, *scene, viewport, box);
  fig.viewport = viewport;
  fig.scene = scene;
  canvas.scene(scene, viewport);

  // Annotations: the colour bar close to what the scene covers (not at the page edge), the footer.
  const double bar_h = std::min({0.6 * viewport.height, style.px(style.block.color_bar_max_height),
                                 std::max(drawn.height, 0.3 * viewport.height)});
  const double bar_x =
      std::clamp(drawn.right() + style.px(style.block.color_bar_offset),
                 viewport.right() - 0.25 * viewport.width, spec.width_px - margin - bar_w);
  const double bar_y =
      std::clamp(drawn.center().y - 0.5 * bar_h, viewport.top(), viewport.bottom() - bar_h);
  render::draw_color_bar(canvas, {bar_x, bar_y, bar.width_px, bar_h}, bar, tick_px, label_px);
  draw_footer(canvas, spec.credit, data.footer, margin, style);
  fig.used_bottom =
      std::max(drawn.bottom(), bar_y + bar_h) + style.px(style.block.fit_inset) + margin + foot;
  return fig;
}

}  // namespace

Terrain3dFigure terrain3d_figure(const terrain::Terrain& terrain, const PathFigureData& data,
                                 const FigureSpec& spec) {
  spec.validate("terrain3d");
  require_drawable_paths(data.paths, "terrain3d");
  const SeabedRaster seabed = resample_seabed(terrain, spec.surface_nodes);
  // The canvas follows the block's shape: drawn at the spec's size, then again no taller than
  // the block and its labels need (a wide, flat block gets a wide figure).
  Terrain3dFigure fig = draw_terrain3d(terrain, data, spec, seabed);
  const int fitted = std::clamp(static_cast<int>(std::ceil(fig.used_bottom)), 16, spec.height_px);
  if (fitted < spec.height_px - 8)
    fig = draw_terrain3d(terrain, data, spec.sized(spec.width_px, fitted), seabed);
  return fig;
}

}  // namespace auvplan::figures
