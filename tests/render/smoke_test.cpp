// SPDX-License-Identifier: MIT
#include <cmath>

#include <gtest/gtest.h>

#include "render/colormap.h"
#include "render_test_util.h"

namespace auvplan::render {
namespace {

TEST(Smoke, CanvasAndScene) {
  Canvas canvas(640, 480);
  canvas.fill_rect({20, 20, 100, 60}, Color::hex(0x0072B2, 0.5f));
  canvas.line({20, 100}, {300, 140}, {.color = colors::kBlack, .width_px = 1.0});
  canvas.line({20, 110}, {300, 150}, {.color = Color::hex(0xD55E00), .width_px = 3.0});
  std::vector<Vec2> poly = {{320, 40}, {420, 40}, {370, 90}, {420, 140}, {320, 140}, {360, 90}};
  canvas.fill_polygon(poly, Color::hex(0x009E73));
  canvas.marker({500, 60}, {.shape = MarkerShape::kCircle, .size_px = 16, .fill = colors::kRed,
                            .edge = colors::kBlack, .edge_width_px = 1.5});
  canvas.text({20, 200}, "Depth (m) 12 px: 0123456789 −1.5°E", {.size_px = 12});
  canvas.text({20, 230}, "Title 16 px — AMFA vs PSO", {.size_px = 16});
  canvas.text({600, 300}, "rotated label", {.size_px = 12, .halign = HAlign::kCenter, .rotation_deg = 90});

  HeightField hf{.nx = 64, .ny = 64, .x0 = 0, .y0 = 0, .dx = 1, .dy = 1, .z = {}};
  std::vector<Color> cols;
  std::vector<double> scal;
  for (int j = 0; j < 64; ++j) {
    for (int i = 0; i < 64; ++i) {
      const double z = 6.0 * std::sin(i * 0.15) * std::cos(j * 0.1);
      hf.z.push_back(z);
      cols.push_back(Colormap::named("deep").map(-z, -6, 6));
      scal.push_back(z);
    }
  }
  Scene scene;
  scene.add_mesh(height_field_mesh(hf, cols, scal), {.interval = 2.0});
  scene.add_tube({{5, 5, 8}, {30, 40, 9}, {60, 50, 8}}, {.radius = 3});
  scene.add_sphere({5, 5, 8}, {.radius = 6, .color = colors::kBlack});
  scene.add_sphere({60, 50, 8}, {.radius = 6, .color = colors::kRed});
  scene.add_line({{0, 0, 0}, {63, 0, 0}, {63, 63, 0}}, {.width_px = 1.5});
  scene.add_label({0, 0, 0}, "origin", {.size_px = 11});
  const Rect vp{20, 250, 400, 220};
  scene.fit_camera(vp.width / vp.height);
  canvas.scene(std::move(scene), vp);
  const Image img = testing::render(canvas);
  testing::save_output(img, "smoke");
  EXPECT_EQ(img.width(), 640);
}

TEST(Smoke, Spheres) {
  Canvas canvas(400, 200);
  Scene scene;
  scene.add_sphere({0, 0, 0}, {.radius = 1, .unit = SizeUnit::kWorld, .color = colors::kRed});
  scene.add_sphere({3, 0, 0}, {.radius = 1, .unit = SizeUnit::kWorld, .color = colors::kBlack});
  scene.add_tube({{-2, -2, 0}, {5, -2, 0}}, {.radius = 0.5, .unit = SizeUnit::kWorld});
  scene.fit_camera(2.0);
  canvas.scene(std::move(scene), canvas.bounds());
  testing::save_output(testing::render(canvas), "spheres");
}

}  // namespace
}  // namespace auvplan::render
