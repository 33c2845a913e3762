// SPDX-License-Identifier: MIT
// Small figures drawn with the real renderer for the image-comparison tests and the calibration of
// the default tolerances (docs/nightly.md): a 3D terrain view with a path, a plan-view chart and a
// convergence chart, each with knobs for the perturbations that must pass (anti-aliasing mode,
// sub-pixel jitter) and the changes that must fail (a moved marker, a shifted path, another
// colormap, a missing label).
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "render/canvas.h"
#include "render/chart.h"
#include "render/colormap.h"
#include "render/scene.h"

namespace auvplan::compare::testing {

/// What to change in a test figure; the defaults draw the reference figure.
struct FigureKnobs {
  int width = 360;  ///< canvas size in pixels
  int height = 270;
  double view_dx_px = 0.0;        ///< shift of the 3D viewport / chart area (camera jitter)
  double azimuth_deg = 205.0;     ///< 3D camera bearing
  std::string colormap = "deep";  ///< depth colours
  double goal_dx = 0.0;           ///< goal marker shift, data units (3D) or degrees (plan view)
  double path_dy = 0.0;           ///< shift of the path's middle points, data units / degrees
  bool goal_label = true;         ///< draw the small "Goal" label
  bool title = true;              ///< draw the title
  render::Color path_color = render::Color::hex(0xE66100);
  double curve_scale = 1.0;  ///< convergence: multiplies the second algorithm's costs
};

/// Seabed depth (m, positive down) of the synthetic test terrain at (u, v) in [0, 1]²: a ridge
/// across the middle and two knolls.
inline double test_depth(double u, double v) {
  const double ridge = 420.0 * std::exp(-std::pow((u - 0.5 - 0.08 * std::sin(6.0 * v)) / 0.09, 2));
  const double knoll = 250.0 * std::exp(-(std::pow(u - 0.2, 2) + std::pow(v - 0.75, 2)) / 0.01);
  const double knoll2 = 180.0 * std::exp(-(std::pow(u - 0.8, 2) + std::pow(v - 0.3, 2)) / 0.006);
  return 1000.0 - ridge - knoll - knoll2 + 15.0 * std::sin(11.0 * u) * std::cos(9.0 * v);
}

/// The path of the test figures: start, five route points over the ridge, goal, as (u, v, depth).
inline std::vector<render::Vec3> test_path(double goal_dx, double path_dy) {
  std::vector<render::Vec3> p = {{0.1, 0.5, 600},  {0.25, 0.45, 620}, {0.4, 0.5, 540},
                                 {0.5, 0.55, 520}, {0.6, 0.5, 540},   {0.75, 0.5, 610},
                                 {0.9, 0.48, 600}};
  for (std::size_t i = 1; i + 1 < p.size(); ++i) p[i].y += path_dy;
  p.back().x += goal_dx;
  return p;
}

/// A 3D figure: terrain mesh coloured by depth with contours, the path as a tube, start (black) and
/// goal (red) spheres, a "Goal" label, a colour bar and a title.
inline render::Canvas terrain_figure(const FigureKnobs& k) {
  constexpr int kN = 40;
  render::HeightField field{
      .nx = kN, .ny = kN, .x0 = 0, .y0 = 0, .dx = 1.0 / (kN - 1), .dy = 1.0 / (kN - 1), .z = {}};
  std::vector<render::Color> colours;
  std::vector<double> scalars;
  const auto& cmap = render::Colormap::named(k.colormap);
  for (int j = 0; j < kN; ++j) {
    for (int i = 0; i < kN; ++i) {
      const double depth = test_depth(i * field.dx, j * field.dy);
      field.z.push_back(-depth);
      colours.push_back(cmap.map(depth, 400.0, 1050.0));
      scalars.push_back(depth);
    }
  }
  render::Scene scene;
  scene.scale = {1000.0, 1000.0, 0.6};
  scene.camera.azimuth_deg = k.azimuth_deg;
  scene.camera.elevation_deg = 35.0;
  scene.add_mesh(render::height_field_mesh(field, colours, scalars),
                 {.interval = 100.0, .width_px = 1.0});
  std::vector<render::Vec3> path;
  for (const auto& p : test_path(k.goal_dx, k.path_dy)) path.push_back({p.x, p.y, -p.z});
  scene.add_tube(path, {.radius = 2.5, .color = k.path_color});
  scene.add_sphere(path.front(), {.radius = 4.5, .color = render::colors::kBlack});
  scene.add_sphere(path.back(), {.radius = 4.5, .color = render::colors::kRed});
  if (k.goal_label) {
    scene.add_label(path.back(), "Goal", {.size_px = 11, .halign = render::HAlign::kLeft},
                    {7.0, -6.0});
  }
  render::Canvas canvas(k.width, k.height);
  const double bar_w = 12.0;
  const render::Rect view{4.0 + k.view_dx_px, 22.0, k.width - 70.0, k.height - 26.0};
  scene.fit_camera(view.width / view.height);
  canvas.scene(std::move(scene), view);
  render::draw_color_bar(canvas, {k.width - 60.0, 34.0, bar_w, k.height - 60.0},
                         {.colormap = k.colormap,
                          .min = 400.0,
                          .max = 1050.0,
                          .min_at_top = true,
                          .label = "Depth (m)",
                          .target_ticks = 5},
                         10.0, 11.0);
  if (k.title) {
    canvas.text({k.width / 2.0, 15.0}, "Terrain and path (test)",
                {.size_px = 13, .halign = render::HAlign::kCenter});
  }
  return canvas;
}

/// A plan-view chart: depth raster, the path as a line, start and goal markers with a legend, a
/// colour bar, axis labels and a title.
inline render::Canvas plan_view_figure(const FigureKnobs& k) {
  constexpr int kN = 64;
  auto raster = std::make_shared<render::Image>(kN, kN);
  const auto& cmap = render::Colormap::named(k.colormap);
  for (int j = 0; j < kN; ++j) {
    for (int i = 0; i < kN; ++i) {
      // Row 0 of the raster is the top (v = 1).
      const double depth = test_depth((i + 0.5) / kN, 1.0 - (j + 0.5) / kN);
      raster->set(i, j, cmap.map(depth, 400.0, 1050.0));
    }
  }
  render::ChartOptions options;
  options.title = k.title ? "Plan view (test)" : "";
  options.x.label = "Longitude (°E)";
  options.y.label = "Latitude (°N)";
  options.x.min = 0.0;
  options.x.max = 1.0;
  options.y.min = 0.0;
  options.y.max = 1.0;
  options.x.grid = options.y.grid = false;
  options.tick_font_px = 10.0;
  options.label_font_px = 11.0;
  options.title_font_px = 13.0;
  options.legend_font_px = 10.0;
  options.legend = render::LegendPlacement::kUpperLeft;
  options.color_bar = render::ColorBarOptions{.colormap = k.colormap,
                                              .min = 400.0,
                                              .max = 1050.0,
                                              .min_at_top = true,
                                              .label = "Depth (m)",
                                              .target_ticks = 5};
  render::Chart chart(options);
  chart.add_raster({.image = raster, .x_min = 0, .x_max = 1, .y_min = 0, .y_max = 1});
  render::LineSeries line{.label = "AMFA path"};
  for (const auto& p : test_path(k.goal_dx, k.path_dy)) {
    line.x.push_back(p.x);
    line.y.push_back(p.y);
  }
  line.style = {.color = k.path_color, .width_px = 2.0};
  const auto path = line;
  chart.add_line(std::move(line));
  chart.add_scatter({.label = "Start",
                     .x = {path.x.front()},
                     .y = {path.y.front()},
                     .style = {.size_px = 8, .fill = render::colors::kBlack}});
  chart.add_scatter({.label = "Goal",
                     .x = {path.x.back()},
                     .y = {path.y.back()},
                     .style = {.size_px = 8, .fill = render::colors::kRed}});
  if (k.goal_label) {
    chart.add_annotation({.x = path.x.back(),
                          .y = path.y.back(),
                          .text = "G",
                          .style = {.size_px = 10},
                          .offset_px = {6.0, -6.0}});
  }
  render::Canvas canvas(k.width, k.height);
  chart.draw(canvas,
             {k.view_dx_px, 0.0, static_cast<double>(k.width), static_cast<double>(k.height)});
  return canvas;
}

/// A convergence chart: best cost against evaluations on a log axis for two algorithms.
inline render::Canvas convergence_figure(const FigureKnobs& k) {
  render::ChartOptions options;
  options.title = k.title ? "Convergence (test)" : "";
  options.x.label = "Evaluations";
  options.y.label = "Best cost";
  options.y.scale = render::AxisScale::kLog10;
  options.tick_font_px = 10.0;
  options.label_font_px = 11.0;
  options.title_font_px = 13.0;
  options.legend_font_px = 10.0;
  options.legend = render::LegendPlacement::kUpperRight;
  render::Chart chart(options);
  render::LineSeries a{.label = "AMFA"}, b{.label = "PSO"};
  for (int i = 0; i <= 60; ++i) {
    const double e = i * 100.0;
    a.x.push_back(e);
    a.y.push_back(3000.0 * std::exp(-e / 900.0) + 2600.0);
    b.x.push_back(e);
    b.y.push_back(k.curve_scale * (3200.0 * std::exp(-e / 1500.0) + 2700.0));
  }
  a.style = {.color = k.path_color, .width_px = 1.8};
  b.style = {.color = render::Color::hex(0x0072B2), .width_px = 1.8};
  chart.add_line(std::move(a));
  chart.add_line(std::move(b));
  render::Canvas canvas(k.width, k.height);
  chart.draw(canvas,
             {k.view_dx_px, 0.0, static_cast<double>(k.width), static_cast<double>(k.height)});
  return canvas;
}

}  // namespace auvplan::compare::testing
