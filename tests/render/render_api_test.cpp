// SPDX-License-Identifier: MIT
// The haxby and gray colour maps, step-aware tick formatters and the axes box's z title on top.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "render/axes3d.h"
#include "render/chart.h"
#include "render/colormap.h"
#include "render_test_util.h"

namespace auvplan::render {
namespace {

TEST(Colormap, HaxbyRunsFromDeepBlueToWhiteThroughGreenAndYellow) {
  const Colormap& h = Colormap::named("haxby");
  ASSERT_EQ(h.size(), 32U);
  EXPECT_EQ(h.at(0.0), Color::rgb8(10, 0, 121));     // deepest slice: dark blue
  EXPECT_EQ(h.at(1.0), Color::rgb8(255, 254, 253));  // the table's last node, near white
  // Node colours of GMT 6.4's haxby.cpt: node 13 is the blue-green 124/235/200, node 16 (middle)
  // green, node 20 orange; every node colour is a control point.
  EXPECT_EQ(h.entries()[13], Color::rgb8(124, 235, 200));
  EXPECT_EQ(h.entries()[16], Color::rgb8(205, 255, 162));
  EXPECT_EQ(h.entries()[20], Color::rgb8(255, 189, 87));
  EXPECT_EQ(Colormap::named("haxby_r").at(0.0), h.at(1.0));
}

TEST(Colormap, GrayIsALinearRamp) {
  const Colormap& g = Colormap::named("gray");
  EXPECT_NEAR(g.at(0.0).r, 0.12f, 1e-6);
  EXPECT_NEAR(g.at(1.0).r, 0.95f, 1e-6);
  for (double t : {0.1, 0.37, 0.5, 0.9}) {
    const Color c = g.at(t);
    EXPECT_NEAR(c.r, 0.12 + 0.83 * t, 1e-5) << t;
    EXPECT_EQ(c.r, c.g);
    EXPECT_EQ(c.g, c.b);
  }
}

TEST(Chart, StepFormatGetsTheStepOfTheTicksDrawn) {
  // A wide chart labels every 0.1; a narrow one drops to coarser ticks, and the formatter is
  // told their (larger) step.
  auto labels = [](int width) {
    Canvas canvas(width, 200);
    Chart chart({.x = {.min = 10.0,
                       .max = 11.0,
                       .nice = false,
                       .target_ticks = 11,
                       .step_format = [](double v, double step) {
                         return fmt::format("{}|{}", format_number(v, step),
                                            format_number(step, step));
                       }}});
    chart.add_line({.x = {10.0, 11.0}, .y = {0.0, 1.0}});
    std::vector<std::string> out;
    for (const Tick& t : chart.layout(canvas, canvas.bounds()).x_ticks) {
      if (!t.label.empty()) out.push_back(t.label);
    }
    return out;
  };
  const auto wide = labels(1600);
  ASSERT_FALSE(wide.empty());
  EXPECT_EQ(wide.front(), "10.0|0.1");
  const auto narrow = labels(120);
  ASSERT_FALSE(narrow.empty());
  const std::string step = narrow.front().substr(narrow.front().find('|') + 1);
  EXPECT_GT(std::stod(step), 0.1) << narrow.front();
}

TEST(Canvas, HollowCircleMarkersShowWhatIsUnderThem) {
  Canvas canvas(64, 64);
  canvas.fill_rect(canvas.bounds(), colors::kWhite);
  canvas.marker({32.0, 32.0}, {.shape = MarkerShape::kCircle,
                               .size_px = 30.0,
                               .fill = colors::kTransparent,
                               .edge = Color::hex(0xCC0000),
                               .edge_width_px = 4.0});
  const Image img = testing::render(canvas);
  EXPECT_EQ(img.color_at(32, 32), colors::kWhite);  // the inside is the background
  const Color ring = img.color_at(32, 32 - 13);     // 2 px inside the outer edge
  EXPECT_GT(ring.r, 0.7f);
  EXPECT_LT(ring.g, 0.1f);
}

TEST(Axes3D, ZTitleOnTopSitsAboveTheVerticalEdge) {
  Scene scene;
  scene.camera.azimuth_deg = 210.0;
  const Box3 box{{0, 0, -2}, {7, 7, 0}};
  add_axes_box(
      scene, box,
      {.z = {.label = "Depth (m)",
             .step_format = [](double z, double step) { return format_number(std::abs(z), step); }},
       .z_title_on_top = true});
  bool found = false;
  for (const auto& l : scene.labels()) {
    if (l.text == "Depth (m)") {
      found = true;
      EXPECT_DOUBLE_EQ(l.position.z, box.max.z);  // at the top end of the edge
      EXPECT_LT(l.offset_px.y, 0.0);              // and lifted above it
      EXPECT_EQ(l.style.valign, VAlign::kBottom);
    }
    EXPECT_EQ(l.text.find("\u2212"), std::string::npos) << l.text;  // depths without a minus
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace auvplan::render
