// SPDX-License-Identifier: MIT
// Rendered figures: structural checks that do not depend on anti-aliasing, and determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "figures/convergence.h"
#include "figures/plan_view.h"
#include "figures/profile.h"
#include "figures/terrain3d.h"
#include "render/image.h"
#include "render/ticks.h"
#include "test_util.h"

namespace auvplan::figures {
namespace {

using render::Color;

int channel_distance(Color a, Color b) {
  auto d = [](float x, float y) { return static_cast<int>(std::lround(std::abs(x - y) * 255.0f)); };
  return std::max({d(a.r, b.r), d(a.g, b.g), d(a.b, b.b)});
}

// Mean colour of the 3 × 3 block around (x, y).
Color mean_around(const render::Image& img, double x, double y) {
  float r = 0, g = 0, b = 0;
  const int cx = static_cast<int>(std::lround(x)), cy = static_cast<int>(std::lround(y));
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const Color c = img.color_at(cx + dx, cy + dy);
      r += c.r;
      g += c.g;
      b += c.b;
    }
  }
  return {r / 9, g / 9, b / 9, 1.0f};
}

// A seamount in the middle of the region and a path over it from west to east.
struct Seamount {
  terrain::Terrain terrain = testing::make_terrain([](double x, double y) {
    return -1500.0 + 1000.0 * std::exp(-(x * x + y * y) / (2.0 * 3000.0 * 3000.0));
  });
  PathFigureData data;

  Seamount() {
    const terrain::Rect r = terrain.region();
    const double ym = 0.5 * (r.y_min + r.y_max);
    data.title = "test";
    data.start = {r.x_min + 0.1 * (r.x_max - r.x_min), ym - 2000.0, -400.0};
    data.goal = {r.x_max - 0.1 * (r.x_max - r.x_min), ym + 2000.0, -300.0};
    data.min_clearance_m = 50.0;
    data.paths.push_back(
        {"AMFA", algorithm_color("amfa", 0), testing::straight_path(data.start, data.goal, 8)});
  }
};

TEST(Terrain3dFigure, StartProjectsBlackAndGoalRed) {
  const Seamount s;
  const FigureSpec o = FigureSpec{}.sized(480, 360);
  const Terrain3dFigure fig = terrain3d_figure(s.terrain, s.data, o);
  const render::Image img = testing::renderer().render(fig.canvas);
  const auto ps =
      fig.scene->project({s.data.start.x, s.data.start.y, s.data.start.z}, fig.viewport);
  const auto pg = fig.scene->project({s.data.goal.x, s.data.goal.y, s.data.goal.z}, fig.viewport);
  ASSERT_TRUE(ps && pg);
  ASSERT_TRUE(fig.viewport.contains({ps->x, ps->y}) && fig.viewport.contains({pg->x, pg->y}));
  const Color start = mean_around(img, ps->x, ps->y);
  const Color goal = mean_around(img, pg->x, pg->y);
  EXPECT_LT(std::max({start.r, start.g, start.b}), 0.3f) << "start pixel is not black";
  EXPECT_GT(goal.r, 0.5f) << "goal pixel is not red";
  EXPECT_LT(std::max(goal.g, goal.b), 0.3f) << "goal pixel is not red";
}

TEST(Terrain3dFigure, AutomaticExaggerationAndDeterministicBytes) {
  const Seamount s;
  FigureSpec o = FigureSpec{}.sized(320, 240);
  o.surface_nodes = 96;
  const Terrain3dFigure a = terrain3d_figure(s.terrain, s.data, o);
  // 0.3 × ~17 km / 1500 m floor ≈ 3.4 → 2 (the largest 1-2-5 value not above it).
  EXPECT_DOUBLE_EQ(a.vertical_exaggeration, 2.0);
  const auto png1 = render::encode_png(testing::renderer().render(a.canvas));
  const auto png2 =
      render::encode_png(testing::renderer().render(terrain3d_figure(s.terrain, s.data, o).canvas));
  EXPECT_EQ(png1, png2);
  o.vertical_exaggeration = 7.0;
  EXPECT_DOUBLE_EQ(terrain3d_figure(s.terrain, s.data, o).vertical_exaggeration, 7.0);
}

TEST(Terrain3dFigure, RejectsBadOptions) {
  const Seamount s;
  FigureSpec o;
  o.camera.distance = 0.0;
  EXPECT_THROW(terrain3d_figure(s.terrain, s.data, o), std::invalid_argument);
  o = {};
  o.colormap = "rainbow";
  EXPECT_THROW(terrain3d_figure(s.terrain, s.data, o), std::invalid_argument);
  o = {};
  o.camera.elevation_deg = 95.0;
  EXPECT_THROW(terrain3d_figure(s.terrain, s.data, o), std::invalid_argument);
}

TEST(PlanViewFigure, FlatSeabedIsOneColour) {
  const auto t = testing::flat_terrain(1200.0);
  const terrain::Rect r = t.region();
  PathFigureData data;
  data.start = {r.x_min + 100.0, r.y_min + 100.0, -300.0};
  data.goal = {r.x_max - 100.0, r.y_max - 100.0, -300.0};
  const FigureSpec o = FigureSpec{}.sized(480, 400);
  const PlanViewFigure fig = plan_view_figure(t, data, o);
  const render::Image img = testing::renderer().render(fig.canvas);
  // The middle half of the map holds nothing but seabed (furniture sits in the corners).
  const render::Rect plot = fig.layout.plot;
  const int x0 = static_cast<int>(plot.x + 0.3 * plot.width),
            x1 = static_cast<int>(plot.x + 0.7 * plot.width);
  const int y0 = static_cast<int>(plot.y + 0.3 * plot.height),
            y1 = static_cast<int>(plot.y + 0.7 * plot.height);
  const Color ref = img.color_at(x0, y0);
  int differing = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x)
      differing += channel_distance(img.color_at(x, y), ref) > 1 ? 1 : 0;
  }
  EXPECT_EQ(differing, 0);
  // And it is the map's colour for that depth (the middle of the colour map when the range is 0).
  EXPECT_LE(channel_distance(ref, depth_colormap("deep").at(0.5)), 2);
}

TEST(PlanViewFigure, APathOnTheRegionEdgeIsDrawnWholeInsideTheFrame) {
  const Seamount s;
  const FigureSpec o = FigureSpec{}.sized(640, 480);
  const GeoBox& geo = s.terrain.frame().box();
  // Inside the region: the view is the region, and the legend sits above the map.
  const PlanViewFigure inside = plan_view_figure(s.terrain, s.data, o);
  EXPECT_DOUBLE_EQ(inside.layout.y_max, geo.lat_max_deg);
  EXPECT_DOUBLE_EQ(inside.layout.x_min, geo.lon_min_deg);
  EXPECT_GT(inside.legend_box.height, 0.0);
  EXPECT_LE(inside.legend_box.bottom(), inside.layout.plot.top());
  // A route point clamped to the north edge (as optimizers do at the search bound): the view
  // grows so the line, casing included, stays inside the frame.
  PathFigureData d = s.data;
  const terrain::Rect r = s.terrain.region();
  d.paths[0].points[4].y = r.y_max;
  const PlanViewFigure edge = plan_view_figure(s.terrain, d, o);
  const GeoPoint top = s.terrain.frame().geo_from_local(d.paths[0].points[4]);
  EXPECT_NEAR(top.lat_deg, geo.lat_max_deg, 1e-9);
  EXPECT_GT(edge.layout.y_max, geo.lat_max_deg);
  EXPECT_GT(edge.layout.y_to_px(top.lat_deg) - edge.layout.plot.top(), 8.0);
}

TEST(PlanViewFigure, EndpointsAreBlackAndRed) {
  const Seamount s;
  const FigureSpec o = FigureSpec{}.sized(640, 480);
  const PlanViewFigure fig = plan_view_figure(s.terrain, s.data, o);
  const render::Image img = testing::renderer().render(fig.canvas);
  const GeoPoint a = s.terrain.frame().geo_from_local(s.data.start);
  const GeoPoint b = s.terrain.frame().geo_from_local(s.data.goal);
  const Color start =
      mean_around(img, fig.layout.x_to_px(a.lon_deg), fig.layout.y_to_px(a.lat_deg));
  const Color goal = mean_around(img, fig.layout.x_to_px(b.lon_deg), fig.layout.y_to_px(b.lat_deg));
  EXPECT_LT(std::max({start.r, start.g, start.b}), 0.2f);
  EXPECT_GT(goal.r, 0.6f);
  EXPECT_LT(std::max(goal.g, goal.b), 0.2f);
}

TEST(ProfileFigure, SeabedFillLiesBelowThePath) {
  const Seamount s;
  const FigureSpec o = FigureSpec{}.sized(960, 320);
  const ProfileFigure fig = profile_figure(s.terrain, s.data, o);
  const render::Image img = testing::renderer().render(fig.canvas);
  const Color seabed = Color::hex(0x9C8A6E);
  const DepthProfile& p = fig.profile;
  ASSERT_GT(p.min_clearance_m, 100.0);
  int checked = 0;
  // The legend lies beside or above the plot, not on the data.
  EXPECT_GT(fig.legend_box.height, 0.0);
  EXPECT_FALSE(fig.legend_box.overlaps(fig.layout.plot));
  for (std::size_t i = 0; i < p.along_km.size(); i += 17) {
    const double x = fig.layout.x_to_px(p.along_km[i]);
    const double y_path = fig.layout.y_to_px(p.path_depth_m[i]);
    const double y_bed = fig.layout.y_to_px(p.seabed_depth_m[i]);
    if (x < fig.layout.plot.left() + 30 || x > fig.layout.plot.right() - 30) continue;
    ASSERT_LT(y_path + 8.0, y_bed);
    const double y_water = 0.5 * (y_path + y_bed) - 0.25 * (y_bed - y_path);
    // The minimum-clearance label sits in the water: look beside it.
    if (std::abs(x - fig.layout.x_to_px(p.min_clearance_along_km)) < 150.0) continue;
    // Below the seabed line: rock colour. Between the path and the clearance band: not rock.
    EXPECT_LE(
        channel_distance(img.color_at(static_cast<int>(x), static_cast<int>(y_bed + 6.0)), seabed),
        3);
    EXPECT_GT(
        channel_distance(img.color_at(static_cast<int>(x), static_cast<int>(y_water)), seabed), 40);
    ++checked;
  }
  EXPECT_GE(checked, 5);
  EXPECT_TRUE(fig.layout.y_reversed);  // depth grows downwards
}

TEST(ConvergenceFigure, LogAxisHasTicksAtPowersOfTen) {
  ConvergenceSeries a{
      "AMFA", algorithm_color("amfa", 0), {{{1, 1e4}, {500, 30.0}, {900, 0.02}}}, 1000};
  ConvergenceSeries b{"PSO",
                      algorithm_color("pso", 0),
                      {{{1, 2e4}, {700, 5.0}}, {{1, 9e3}, {600, 1.0}}, {{1, 3e4}, {300, 2.0}}},
                      1000};
  const ConvergenceFigure fig = convergence_figure({a, b}, {}, FigureSpec{}.sized(640, 400));
  ASSERT_EQ(fig.layout.y_scale, render::AxisScale::kLog10);
  int majors = 0;
  for (const render::Tick& t : fig.layout.y_ticks) {
    if (!t.major) continue;
    ++majors;
    const double e = std::log10(t.value);
    EXPECT_NEAR(e, std::round(e), 1e-9) << t.value;
  }
  EXPECT_GE(majors, 3);
  EXPECT_LE(fig.layout.y_min, 0.02);
  EXPECT_GE(fig.layout.y_max, 3e4);
  const render::Image img = testing::renderer().render(fig.canvas);
  EXPECT_EQ(img.width(), 640);
}

TEST(ConvergenceFigure, ZerosSitAtTheFloor) {
  ConvergenceSeries a{"GA", algorithm_color("ga", 0), {{{1, 50.0}, {10, 0.5}, {20, 0.0}}}, 30};
  const ConvergenceFigure fig = convergence_figure({a}, {});
  // Zeros are drawn on a line a decade below the smallest positive value (0.5), and the axis
  // goes half a decade further, so the zero line (and a band ending on it) is clear of the frame.
  EXPECT_NEAR(fig.layout.y_min, 0.01 / std::sqrt(10.0), 1e-12);
  EXPECT_LT(fig.layout.y_to_px(0.01), fig.layout.plot.bottom() - 10.0);
  EXPECT_THROW(convergence_figure({}, {}), std::invalid_argument);
  ConvergenceSeries empty{"FA", algorithm_color("fa", 0), {{}}, 0};
  EXPECT_THROW(convergence_figure({empty}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace auvplan::figures
