// SPDX-License-Identifier: MIT
// Renderer tests on real OSMesa: structural checks that do not depend on anti-aliasing, golden
// images under a tolerance, determinism.
#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/memory_budget.h"
#include "render/axes3d.h"
#include "render/chart.h"
#include "render/colormap.h"
#include "render_test_util.h"

namespace auvplan::render {
namespace {

using testing::count_non_background;
using testing::render;

bool near(Color a, Color b, float tol = 0.02f) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

Scene flat_scene(Color color) {
  HeightField hf{
      .nx = 8, .ny = 8, .x0 = 0, .y0 = 0, .dx = 1, .dy = 1, .z = std::vector<double>(64, 0.0)};
  Mesh mesh = height_field_mesh(hf);
  mesh.color = color;
  Scene scene;
  scene.add_mesh(std::move(mesh));
  scene.camera.elevation_deg = 60;
  return scene;
}

TEST(Renderer, ReportsACoreProfileContext) {
  EXPECT_NE(testing::shared_renderer().gl_info().find("Core Profile"), std::string::npos)
      << testing::shared_renderer().gl_info();
}

// A 16384 x 16384 figure with 2x supersampling wants a 13 GiB frame: refused before GL is asked.
TEST(Renderer, AFrameAboveTheMemoryBudgetIsRefusedBeforeAllocating) {
  EXPECT_EQ(frame_bytes(16384, 16384, Antialiasing::kSupersample2x),
            std::uint64_t{16384} * 16384 * (4 * 8 + 4 * 4 + 3));
  set_memory_budget_bytes(std::uint64_t{1} << 30);
  try {
    render(Canvas(16384, 16384));
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "render: error: a 16384 x 16384 frame needs 13 GiB, more than the memory budget "
                 "of 1.0 GiB (set by --max-memory)");
  }
  set_memory_budget_bytes(0);
  EXPECT_FALSE(render(Canvas(16, 16)).empty());
}

TEST(Renderer, FlatUniformMeshRendersOneColour) {
  Canvas canvas(160, 120, colors::kWhite);
  Scene scene = flat_scene(Color::hex(0x4080C0));
  scene.fit_camera(160.0 / 120.0, 0.0);
  canvas.scene(std::move(scene), canvas.bounds());
  const Image img = render(canvas);
  // Every pixel that is not background has the same colour (edges excepted: look inside).
  const Color centre = img.color_at(80, 60);
  EXPECT_FALSE(near(centre, colors::kWhite));
  int differing = 0, covered = 0;
  for (int y = 40; y < 80; ++y) {
    for (int x = 50; x < 110; ++x) {
      ++covered;
      if (img.color_at(x, y) != centre) ++differing;
    }
  }
  EXPECT_EQ(differing, 0) << "of " << covered;
}

TEST(Renderer, SphereCentresProjectToTheirColours) {
  Canvas canvas(200, 150);
  Scene scene = flat_scene(Color::hex(0xC0C0C0));
  const Vec3 start{1, 1, 0.5}, goal{6, 6, 0.5};
  scene.add_sphere(start, {.radius = 6, .color = colors::kBlack});
  scene.add_sphere(goal, {.radius = 6, .color = Color::hex(0xFF0000)});
  scene.fit_camera(200.0 / 150.0);
  const Rect vp = canvas.bounds();
  const auto ps = scene.project(start, vp), pg = scene.project(goal, vp);
  ASSERT_TRUE(ps && pg);
  canvas.scene(std::move(scene), vp);
  const Image img = render(canvas);
  const Color s = img.color_at(static_cast<int>(ps->x), static_cast<int>(ps->y));
  const Color g = img.color_at(static_cast<int>(pg->x), static_cast<int>(pg->y));
  EXPECT_LT(s.r + s.g + s.b, 0.5f) << "start pixel " << s.r << "," << s.g << "," << s.b;
  EXPECT_GT(g.r, 0.5f);
  EXPECT_LT(g.g, 0.25f);
  EXPECT_LT(g.b, 0.25f);
}

TEST(Renderer, TerrainHidesAPathBehindItUnlessOnTop) {
  // A wall between the eye and a red line: hidden with depth test, visible when drawn on top.
  auto make = [](bool on_top) {
    Canvas canvas(120, 120);
    Mesh wall;
    wall.positions = {{-2, 0, -2}, {2, 0, -2}, {2, 0, 2}, {-2, 0, 2}};
    wall.indices = {0, 1, 2, 0, 2, 3};
    wall.color = Color::hex(0x808080);
    Scene scene;
    scene.add_mesh(wall);
    scene.add_line({{-1, 1, 0}, {1, 1, 0}},
                   {.color = Color::hex(0xFF0000), .width_px = 4, .on_top = on_top});
    scene.camera = {.target = {0, 0, 0}, .azimuth_deg = 180, .elevation_deg = 0, .distance = 10};
    canvas.scene(std::move(scene), canvas.bounds());
    return render(canvas);
  };
  const Color hidden = make(false).color_at(60, 60);
  const Color shown = make(true).color_at(60, 60);
  EXPECT_LT(hidden.r - hidden.g, 0.05f);
  EXPECT_GT(shown.r, 0.9f);
  EXPECT_LT(shown.g, 0.1f);
}

TEST(Renderer, MarkerCentresAreTheirFill) {
  Canvas canvas(100, 60);
  canvas.marker({30.3, 30.7}, {.size_px = 9, .fill = colors::kBlack});
  canvas.marker({70, 30}, {.shape = MarkerShape::kSquare,
                           .size_px = 9,
                           .fill = Color::hex(0xFF0000),
                           .edge = colors::kBlack,
                           .edge_width_px = 1});
  const Image img = render(canvas);
  EXPECT_EQ(img.color_at(30, 30), Color::rgb8(0, 0, 0));
  EXPECT_EQ(img.color_at(70, 30), Color::rgb8(255, 0, 0));
  EXPECT_EQ(img.color_at(50, 30), Color::rgb8(255, 255, 255));
}

TEST(Renderer, TextStaysInsideItsMeasuredBox) {
  for (double rotation : {0.0, 90.0}) {
    Canvas canvas(240, 240);
    const TextStyle style{.size_px = 13,
                          .halign = HAlign::kCenter,
                          .valign = VAlign::kMiddle,
                          .rotation_deg = rotation};
    const std::string text = "Depth (m) \u22121500";
    canvas.text({120, 120}, text, style);
    const Rect box = canvas.text_bounds({120, 120}, text, style);
    const Image img = render(canvas);
    const int inside = count_non_background(img, box.inset(-1.0), colors::kWhite);
    const int total = count_non_background(img, canvas.bounds(), colors::kWhite);
    EXPECT_GT(inside, 100) << "rotation " << rotation;
    EXPECT_EQ(inside, total) << "rotation " << rotation;
    EXPECT_GT(rotation == 0.0 ? box.width : box.height, 80.0);
  }
}

TEST(Renderer, EvenOddPolygonLeavesItsHoleEmpty) {
  Canvas canvas(100, 100);
  // A square traced twice with an inner square in the opposite direction: a frame.
  const std::vector<Vec2> ring = {{10, 10}, {90, 10}, {90, 90}, {10, 90}, {10, 10},
                                  {30, 30}, {30, 70}, {70, 70}, {70, 30}, {30, 30}};
  canvas.fill_polygon(ring, Color::hex(0x0000FF));
  const Image img = render(canvas);
  EXPECT_EQ(img.color_at(20, 50), Color::rgb8(0, 0, 255));
  EXPECT_EQ(img.color_at(50, 50), Color::rgb8(255, 255, 255));
  EXPECT_EQ(img.color_at(5, 5), Color::rgb8(255, 255, 255));
}

TEST(Renderer, ClipRestrictsDrawing) {
  Canvas canvas(100, 100);
  canvas.push_clip({0, 0, 50, 100});
  canvas.fill_rect({0, 0, 100, 100}, colors::kBlack);
  canvas.pop_clip();
  const Image img = render(canvas);
  EXPECT_EQ(img.color_at(25, 50), Color::rgb8(0, 0, 0));
  EXPECT_EQ(img.color_at(75, 50), Color::rgb8(255, 255, 255));
  EXPECT_THROW(canvas.pop_clip(), std::logic_error);
}

Canvas small_figure() {
  Canvas canvas(160, 120);
  HeightField hf{.nx = 24, .ny = 24, .x0 = 0, .y0 = 0, .dx = 1, .dy = 1, .z = {}};
  std::vector<Color> cols;
  std::vector<double> depth;
  for (int j = 0; j < 24; ++j) {
    for (int i = 0; i < 24; ++i) {
      const double d = 10 + 4 * std::sin(i * 0.3) * std::cos(j * 0.25);
      hf.z.push_back(-d);
      depth.push_back(d);
      cols.push_back(Colormap::named("deep").map(d, 0, 15));
    }
  }
  Scene scene;
  scene.add_mesh(height_field_mesh(hf, cols, depth), {.interval = 2});
  scene.add_tube({{2, 2, -4}, {12, 16, -5}, {21, 20, -4}}, {.radius = 2.5});
  scene.add_sphere({2, 2, -4}, {.radius = 4, .color = colors::kBlack});
  scene.add_sphere({21, 20, -4}, {.radius = 4, .color = colors::kRed});
  scene.fit_camera(160.0 / 100.0);
  canvas.scene(std::move(scene), {0, 20, 160, 100});
  canvas.text({80, 14}, "Small 3D", {.size_px = 12, .halign = HAlign::kCenter});
  return canvas;
}

TEST(Renderer, SameCanvasGivesIdenticalBytes) {
  const Canvas canvas = small_figure();
  const Image a = render(canvas);
  const Image b = render(canvas);
  EXPECT_EQ(encode_png(a), encode_png(b));
  // A second renderer (fresh context) agrees too.
  Renderer other;
  EXPECT_EQ(other.render(canvas), a);
}

TEST(Renderer, OneRendererDrawsFiguresOfDifferentSizes) {
  const Image small = render(Canvas(31, 17, colors::kBlack));
  const Image big = render(small_figure());
  const Image small_again = render(Canvas(31, 17, colors::kBlack));
  EXPECT_EQ(small.width(), 31);
  EXPECT_EQ(big.width(), 160);
  EXPECT_EQ(small, small_again);
}

TEST(Renderer, MsaaAndNoAntialiasingAlsoWork) {
  for (Antialiasing aa : {Antialiasing::kNone, Antialiasing::kMsaa4x}) {
    Renderer r({.antialiasing = aa});
    const Image img = r.render(small_figure());
    const Image ss = render(small_figure());
    const testing::ImageDiff d = testing::diff_images(img, ss);
    EXPECT_LT(d.mean, 3.0) << static_cast<int>(aa);  // same picture, different edges
  }
}

TEST(Golden, Small3DScene) {
  testing::expect_matches_golden(render(small_figure()), "small_scene", 48, 0.6);
}

TEST(Golden, SmallChart) {
  Canvas canvas(240, 160);
  Chart chart({.title = "Chart",
               .x = {.label = "x"},
               .y = {.label = "cost", .scale = AxisScale::kLog10},
               .tick_font_px = 11,
               .label_font_px = 11,
               .title_font_px = 12,
               .legend_font_px = 11});
  LineSeries a{.label = "a", .style = {.color = Color::hex(0x0072B2), .width_px = 1.5}};
  for (int i = 0; i <= 20; ++i) {
    a.x.push_back(i);
    a.y.push_back(100.0 * std::pow(0.7, i));
  }
  chart.add_line(a);
  chart.draw(canvas, canvas.bounds());
  testing::expect_matches_golden(render(canvas), "small_chart", 48, 0.6);
}

TEST(Chart, LogAxisTicksAtPowersOfTenAndLabelsNeverOverlap) {
  for (int width : {200, 320, 640, 1200}) {
    Canvas canvas(width, width * 2 / 3);
    Chart chart({.x = {.label = "evaluations", .target_ticks = 12},
                 .y = {.label = "cost", .scale = AxisScale::kLog10}});
    LineSeries s;
    for (int i = 0; i <= 100; ++i) {
      s.x.push_back(i * 600.0);
      s.y.push_back(1e4 * std::pow(10.0, -0.1 * i));
    }
    chart.add_line(s);
    const ChartLayout l = chart.draw(canvas, canvas.bounds());
    for (const Tick& t : l.y_ticks) {
      if (!t.major) continue;
      EXPECT_NEAR(std::log10(t.value), std::round(std::log10(t.value)), 1e-12);
    }
    for (const auto* boxes : {&l.x_label_boxes, &l.y_label_boxes}) {
      ASSERT_GE(boxes->size(), 2U) << width;
      for (std::size_t i = 0; i < boxes->size(); ++i) {
        for (std::size_t j = i + 1; j < boxes->size(); ++j) {
          EXPECT_FALSE((*boxes)[i].overlaps((*boxes)[j])) << "width " << width;
        }
      }
    }
    for (const Rect& b : l.x_label_boxes) EXPECT_GE(b.left(), 0.0);
    for (const Rect& b : l.text_boxes) EXPECT_TRUE(canvas.bounds().contains({b.left(), b.top()}));
  }
}

TEST(Chart, LegendAvoidsTheData) {
  Canvas canvas(400, 300);
  Chart chart;
  LineSeries s{.label = "rising"};
  for (int i = 0; i <= 50; ++i) {  // occupies the lower-left to upper-right diagonal
    s.x.push_back(i);
    s.y.push_back(i);
  }
  chart.add_line(s);
  const ChartLayout l = chart.draw(canvas, canvas.bounds());
  ASSERT_TRUE(l.legend_box);
  // The diagonal leaves the upper-left and lower-right corners free.
  const bool upper_left =
      l.legend_box->center().x < l.plot.center().x && l.legend_box->center().y < l.plot.center().y;
  const bool lower_right =
      l.legend_box->center().x > l.plot.center().x && l.legend_box->center().y > l.plot.center().y;
  EXPECT_TRUE(upper_left || lower_right);
}

TEST(Chart, BadInputThrows) {
  Chart chart({.y = {.scale = AxisScale::kLog10}});
  EXPECT_THROW(chart.add_line({.x = {1, 2}, .y = {1}}), std::invalid_argument);
  Canvas canvas(100, 100);
  chart.add_line({.x = {1, 2}, .y = {-1, 0}});
  EXPECT_THROW(chart.layout(canvas, canvas.bounds()), std::invalid_argument);
}

TEST(Axes3D, LabelsAroundTheBoxAreDrawn) {
  Canvas canvas(320, 240);
  Scene scene = flat_scene(Color::hex(0x8080FF));
  add_axes_box(scene, {{0, 0, -2}, {7, 7, 0}},
               {.x = {.label = "Longitude"}, .y = {.label = "Latitude"}, .z = {.label = "Depth"}});
  EXPECT_GT(scene.labels().size(), 9U);
  scene.fit_camera(320.0 / 240.0);
  const Rect vp = canvas.bounds();
  for (const auto& label : scene.labels()) {
    const auto p = scene.project(label.position, vp);
    ASSERT_TRUE(p);
    EXPECT_TRUE(vp.contains({p->x, p->y})) << label.text;
  }
  canvas.scene(std::move(scene), vp);
  testing::save_output(render(canvas), "axes3d");
}

}  // namespace
}  // namespace auvplan::render
