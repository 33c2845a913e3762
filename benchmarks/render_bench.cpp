// SPDX-License-Identifier: MIT
// Renderer speed: the paper's 3D view (1600×1200, 512² height field, tube, markers, axes, colour
// bar, PNG encoding) per anti-aliasing method, and a 1200×800 convergence chart.
//   build/benchmarks/auvplan_bench_render --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <cmath>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "render/axes3d.h"
#include "render/chart.h"
#include "render/colormap.h"
#include "render/renderer.h"

namespace auvplan::render {
namespace {

Canvas terrain_figure(int grid, int width, int height) {
  Canvas canvas(width, height);
  HeightField hf{.nx = grid, .ny = grid, .x0 = 0, .y0 = 0, .dx = 100.0, .dy = 100.0, .z = {}};
  const double extent = 100.0 * (grid - 1);
  std::vector<Color> cols;
  std::vector<double> depth;
  const Colormap& deep = Colormap::named("deep");
  for (int j = 0; j < grid; ++j) {
    for (int i = 0; i < grid; ++i) {
      const double u = i / static_cast<double>(grid - 1), v = j / static_cast<double>(grid - 1);
      const double d = 1500 + 900 * std::sin(6 * u) * std::cos(5 * v) -
                       600 * std::exp(-30 * ((u - 0.6) * (u - 0.6) + (v - 0.4) * (v - 0.4)));
      hf.z.push_back(-d);
      depth.push_back(d);
      cols.push_back(deep.map(d, 0, 3000));
    }
  }
  Scene scene;
  scene.scale = {1, 1, 10};
  scene.add_mesh(height_field_mesh(hf, cols, depth), {.interval = 250, .major_every = 4});
  std::vector<Vec3> path;
  for (int k = 0; k <= 200; ++k) {
    const double t = k / 200.0;
    path.push_back({extent * (0.1 + 0.8 * t), extent * (0.2 + 0.5 * t + 0.1 * std::sin(8 * t)),
                    -300.0 - 100 * t});
  }
  scene.add_tube(path, {.radius = 3.5});
  scene.add_sphere(path.front(), {.radius = 7, .color = colors::kBlack});
  scene.add_sphere(path.back(), {.radius = 7, .color = colors::kRed});
  add_axes_box(
      scene, {{0, 0, -3000}, {extent, extent, 0}},
      {.x = {.label = "Easting (km)",
             .format = [](double v) { return format_number(v / 1000, 10); }},
       .y = {.label = "Northing (km)",
             .format = [](double v) { return format_number(v / 1000, 10); }},
       .z = {.label = "Depth (m)", .format = [](double v) { return format_number(-v, 1000); }}});
  const Rect view{0, 40, width - 140.0, height - 40.0};
  scene.fit_camera(view.width / view.height);
  canvas.scene(std::move(scene), view);
  canvas.text({0.5 * view.width, 28}, "Planned path over the seabed (10× vertical exaggeration)",
              {.size_px = 18, .halign = HAlign::kCenter});
  draw_color_bar(
      canvas, {width - 120.0, 120, 16, height - 240.0},
      {.colormap = "deep", .min = 0, .max = 3000, .min_at_top = true, .label = "Depth (m)"});
  return canvas;
}

Canvas convergence_chart() {
  Canvas canvas(1200, 800);
  Chart chart({.title = "Convergence",
               .x = {.label = "Objective evaluations"},
               .y = {.label = "Best cost", .scale = AxisScale::kLog10}});
  const Colormap& pal = Colormap::named("okabe_ito");
  for (int a = 0; a < 4; ++a) {
    LineSeries line{.label = fmt::format("algorithm {}", a),
                    .style = {.color = pal.category(5 - a), .width_px = 2}};
    BandSeries band{.label = line.label, .color = pal.category(5 - a).with_alpha(0.2f)};
    for (int i = 0; i <= 600; ++i) {
      const double x = i * 100.0, y = 300.0 * std::exp(-x / (4000.0 * (a + 1))) + 0.5 * (a + 1);
      line.x.push_back(x);
      line.y.push_back(y);
      band.x.push_back(x);
      band.lower.push_back(0.7 * y);
      band.upper.push_back(1.4 * y);
    }
    chart.add_band(std::move(band));
    chart.add_line(std::move(line));
  }
  chart.draw(canvas, canvas.bounds());
  return canvas;
}

void BM_Terrain3D(benchmark::State& state) {
  const auto aa = static_cast<Antialiasing>(state.range(0));
  Renderer renderer({.antialiasing = aa});
  for (auto _ : state) {
    const Canvas canvas = terrain_figure(512, 1600, 1200);
    const Image img = renderer.render(canvas);
    const std::vector<std::uint8_t> png = encode_png(img);
    benchmark::DoNotOptimize(png.data());
  }
}
BENCHMARK(BM_Terrain3D)
    ->Arg(static_cast<int>(Antialiasing::kNone))
    ->Arg(static_cast<int>(Antialiasing::kSupersample2x))
    ->Arg(static_cast<int>(Antialiasing::kMsaa4x))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

void BM_ConvergenceChart(benchmark::State& state) {
  Renderer renderer;
  for (auto _ : state) {
    const Canvas canvas = convergence_chart();
    const Image img = renderer.render(canvas);
    const std::vector<std::uint8_t> png = encode_png(img);
    benchmark::DoNotOptimize(png.data());
  }
}
BENCHMARK(BM_ConvergenceChart)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_EncodePng(benchmark::State& state) {
  Renderer renderer;
  const Image img = renderer.render(terrain_figure(128, 1600, 1200));
  for (auto _ : state) {
    const std::vector<std::uint8_t> png =
        encode_png(img, {.compression_level = static_cast<int>(state.range(0))});
    state.counters["bytes"] = static_cast<double>(png.size());
  }
}
BENCHMARK(BM_EncodePng)
    ->Arg(1)
    ->Arg(3)
    ->Arg(5)
    ->Arg(8)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// Saves the figures once so they can be looked at: AUVPLAN_BENCH_SAVE=DIR.
const bool saved = [] {
  if (const char* dir = std::getenv("AUVPLAN_BENCH_SAVE")) {
    Renderer renderer;
    write_png(std::string(dir) + "/bench_terrain.png",
              renderer.render(terrain_figure(512, 1600, 1200)));
    write_png(std::string(dir) + "/bench_chart.png", renderer.render(convergence_chart()));
  }
  return true;
}();

}  // namespace
}  // namespace auvplan::render
