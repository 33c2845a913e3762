// SPDX-License-Identifier: MIT
#include "render/axes3d.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "render/ticks.h"

namespace auvplan::render {
namespace {

std::vector<std::pair<double, std::string>> ticks_for(const Axis3DOptions& a, double lo,
                                                      double hi) {
  if (a.target_ticks < 2) {
    throw std::invalid_argument(
        fmt::format("axes box target_ticks must be >= 2, got {}", a.target_ticks));
  }
  std::vector<std::pair<double, std::string>> out;
  auto label = [&](double v, double step, const std::string& automatic) {
    if (a.step_format) return a.step_format(v, step);
    return a.format ? a.format(v) : automatic;
  };
  if (!a.ticks.empty()) {
    const double step = a.ticks.size() > 1 ? std::abs(a.ticks[1] - a.ticks[0]) : 1.0;
    for (double v : a.ticks) out.emplace_back(v, label(v, step, format_number(v, step)));
    return out;
  }
  if (!(hi > lo)) return out;
  const double step = linear_tick_step(lo, hi, a.target_ticks);
  for (const Tick& t : linear_ticks(lo, hi, a.target_ticks)) {
    out.emplace_back(t.value, label(t.value, step, t.label));
  }
  return out;
}

}  // namespace

void add_axes_box(Scene& scene, const Box3& b, const AxesBoxOptions& o) {
  if (b.empty()) throw std::invalid_argument("add_axes_box: the box is empty");
  const double az = scene.camera.azimuth_deg * std::numbers::pi / 180.0;
  // Edges nearest the eye: its bearing points towards +x when sin(az) > 0 and +y when cos(az) > 0.
  const double y_near = std::cos(az) >= 0.0 ? b.max.y : b.min.y;
  const double x_near = std::sin(az) >= 0.0 ? b.max.x : b.min.x;
  const double y_out = std::cos(az) >= 0.0 ? 1.0 : -1.0;
  const double x_out = std::sin(az) >= 0.0 ? 1.0 : -1.0;
  // Offsets are measured in world units and converted back to data units per axis, so vertical
  // exaggeration does not squash them.
  const double wx = (b.max.x - b.min.x) * scene.scale.x, wy = (b.max.y - b.min.y) * scene.scale.y;
  const double size = std::max(wx, wy);
  const double dx = size / scene.scale.x, dy = size / scene.scale.y;
  const double z0 = b.min.z;

  const Line3Style edge{.color = o.color, .width_px = o.line_width_px};
  scene.add_line({{b.min.x, b.min.y, z0},
                  {b.max.x, b.min.y, z0},
                  {b.max.x, b.max.y, z0},
                  {b.min.x, b.max.y, z0},
                  {b.min.x, b.min.y, z0}},
                 edge);
  // Vertical edge at the far end of the near x edge, where the z labels do not collide with y's.
  const double x_vert = x_near == b.max.x ? b.min.x : b.max.x;
  scene.add_line({{x_vert, y_near, b.min.z}, {x_vert, y_near, b.max.z}}, edge);

  for (const auto& [v, label] : ticks_for(o.x, b.min.x, b.max.x)) {
    if (v < b.min.x - 1e-9 * dx || v > b.max.x + 1e-9 * dx) continue;
    scene.add_line({{v, y_near, z0}, {v, y_near + y_out * o.tick_fraction * dy, z0}}, edge);
    scene.add_label({v, y_near + y_out * o.label_fraction * dy, z0}, label, o.tick_style);
  }
  for (const auto& [v, label] : ticks_for(o.y, b.min.y, b.max.y)) {
    if (v < b.min.y - 1e-9 * dy || v > b.max.y + 1e-9 * dy) continue;
    scene.add_line({{x_near, v, z0}, {x_near + x_out * o.tick_fraction * dx, v, z0}}, edge);
    scene.add_label({x_near + x_out * o.label_fraction * dx, v, z0}, label, o.tick_style);
  }
  const double xv_out = x_vert == b.max.x ? 1.0 : -1.0;
  const double zspan = b.max.z - b.min.z;
  for (const auto& [v, label] : ticks_for(o.z, b.min.z, b.max.z)) {
    if (v < b.min.z - 1e-9 * zspan || v > b.max.z + 1e-9 * zspan) continue;
    scene.add_line({{x_vert, y_near, v}, {x_vert + xv_out * o.tick_fraction * dx, y_near, v}},
                   edge);
    scene.add_label({x_vert + xv_out * o.label_fraction * dx, y_near, v}, label, o.tick_style);
  }
  if (!o.x.label.empty()) {
    scene.add_label({0.5 * (b.min.x + b.max.x), y_near + y_out * o.title_fraction * dy, z0},
                    o.x.label, o.label_style);
  }
  if (!o.y.label.empty()) {
    scene.add_label({x_near + x_out * o.title_fraction * dx, 0.5 * (b.min.y + b.max.y), z0},
                    o.y.label, o.label_style);
  }
  if (!o.z.label.empty() && o.z_title_on_top) {
    TextStyle st = o.label_style;
    st.halign = HAlign::kCenter;
    st.valign = VAlign::kBottom;
    scene.add_label({x_vert, y_near, b.max.z}, o.z.label, st, {0.0, -1.6 * o.tick_style.size_px});
  } else if (!o.z.label.empty()) {
    scene.add_label({x_vert + xv_out * o.title_fraction * dx, y_near, 0.5 * (b.min.z + b.max.z)},
                    o.z.label, o.label_style);
  }
}

}  // namespace auvplan::render
