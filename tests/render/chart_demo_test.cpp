// SPDX-License-Identifier: MIT
// Renders example figures into BUILD/render_test_output/ for visual review, and checks the
// layout properties that must hold for any figure.
#include <cmath>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "render/chart.h"
#include "render_test_util.h"

namespace auvplan::render {
namespace {

void expect_no_overlaps(const std::vector<Rect>& boxes) {
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      EXPECT_FALSE(boxes[i].overlaps(boxes[j])) << "labels " << i << " and " << j << " overlap";
    }
  }
}

TEST(ChartDemo, Convergence) {
  Canvas canvas(1200, 800);
  Chart chart({.title = "Convergence on Rastrigin (D = 30, 30 runs)",
               .x = {.label = "Objective evaluations"},
               .y = {.label = "Best cost", .scale = AxisScale::kLog10}});
  const Colormap& pal = Colormap::named("okabe_ito");
  const char* names[] = {"AMFA", "FA", "PSO", "GA"};
  const std::size_t order[] = {5, 6, 3, 1};
  for (int a = 0; a < 4; ++a) {
    BandSeries band{.label = names[a], .color = pal.category(order[a]).with_alpha(0.2f)};
    LineSeries line{.label = names[a], .style = {.color = pal.category(order[a]), .width_px = 2.0}};
    for (int i = 0; i <= 200; ++i) {
      const double x = i * 300.0;
      const double y = 300.0 * std::exp(-x / (4000.0 * (a + 1))) + 0.5 * (a + 1) + 1e-3;
      line.x.push_back(x);
      line.y.push_back(y);
      band.x.push_back(x);
      band.lower.push_back(y * 0.7);
      band.upper.push_back(y * 1.4);
    }
    chart.add_band(band);
    chart.add_line(line);
  }
  const ChartLayout l = chart.draw(canvas, canvas.bounds());
  const Image img = testing::render(canvas);
  testing::save_output(img, "demo_convergence");
  expect_no_overlaps(l.x_label_boxes);
  expect_no_overlaps(l.y_label_boxes);
  ASSERT_TRUE(l.legend_box.has_value());
}

TEST(ChartDemo, DepthProfileWithColorBar) {
  Canvas canvas(1200, 600);
  Chart chart(
      {.title = "Depth profile along the planned path",
       .x = {.label = "Along-track distance (km)"},
       .y = {.label = "Depth (m)", .reversed = true},
       .color_bar = ColorBarOptions{
           .colormap = "deep", .min = 0, .max = 3000, .min_at_top = true, .label = "Depth (m)"}});
  PolygonSeries seabed{.label = "Seabed", .color = Color::hex(0xC8B89A)};
  LineSeries path{.label = "Path", .style = {.color = Color::hex(0xD55E00), .width_px = 2.0}};
  BandSeries clearance{.label = "Clearance", .color = Color::hex(0x56B4E9, 0.3f)};
  for (int i = 0; i <= 300; ++i) {
    const double x = i * 0.5;
    const double bed = 900 + 500 * std::sin(x / 20.0) + 200 * std::cos(x / 7.0);
    const double d = std::min(300.0 + x, bed - 60);
    seabed.x.push_back(x);
    seabed.y.push_back(bed);
    path.x.push_back(x);
    path.y.push_back(d);
    clearance.x.push_back(x);
    clearance.lower.push_back(d);
    clearance.upper.push_back(bed);
  }
  seabed.x.push_back(150);
  seabed.y.push_back(3000);
  seabed.x.push_back(0);
  seabed.y.push_back(3000);
  chart.options().y.min = 0.0;
  chart.add_polygon(seabed);
  chart.add_band(clearance);
  chart.add_line(path);
  chart.add_annotation({.x = 75,
                        .y = 800,
                        .text = "min clearance 60 m",
                        .style = {.size_px = 12, .halign = HAlign::kCenter}});
  const ChartLayout l = chart.draw(canvas, canvas.bounds());
  draw_scale_bar(canvas, {l.plot.left() + 20, l.plot.bottom() - 20}, l.plot.width / 150.0, "km");
  testing::save_output(testing::render(canvas), "demo_profile");
  expect_no_overlaps(l.x_label_boxes);
  expect_no_overlaps(l.y_label_boxes);
}

// A y label too long for a short plot even at 60 % size reaches past the plot (into what sits
// above it) unless the axis has a short label, which is then said instead.
TEST(ChartLayout, ALongYLabelGivesWayToItsShortLabelOnAShortPlot) {
  auto y_label_box = [](const std::string& short_label) {
    Canvas canvas(400, 170);
    Chart chart(
        {.x = {.label = "Evaluations"},
         .y = {.label = "Excess length over the straight line (%)", .short_label = short_label}});
    chart.add_line({.x = {0.0, 1.0}, .y = {0.0, 1.0}});
    const ChartLayout l = chart.draw(canvas, canvas.bounds());
    Rect label{};
    for (const Rect& b : l.text_boxes) {
      if (b.right() <= l.plot.left()) label = b;  // the only text left of the plot
    }
    return std::pair(label, l.plot);
  };
  const auto [long_box, plot] = y_label_box("");
  EXPECT_GT(long_box.height, plot.height);  // the test's premise: 60 % is not enough
  const auto [short_box, short_plot] = y_label_box("Excess length (%)");
  EXPECT_GT(short_box.height, 0.0);
  EXPECT_LE(short_box.height, short_plot.height + 1e-9);
  EXPECT_GE(short_box.top(), short_plot.top() - 1e-9);
}

}  // namespace
}  // namespace auvplan::render
