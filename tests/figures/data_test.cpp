// SPDX-License-Identifier: MIT
// GL-free parts of the figures: contours, the depth profile, convergence statistics, labels.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/geodesic.h"
#include "figures/common.h"
#include "figures/contours.h"
#include "figures/convergence.h"
#include "figures/furniture.h"
#include "figures/profile.h"
#include "figures/writers.h"
#include "test_util.h"

namespace auvplan::figures {
namespace {

terrain::ElevationGrid cone(int n) {
  terrain::ElevationGrid g{
      .nx = n, .ny = n, .x0 = -1.0, .y0 = -1.0, .dx = 2.0 / (n - 1), .dy = 2.0 / (n - 1), .z = {}};
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) g.z.push_back(std::hypot(g.x0 + i * g.dx, g.y0 + j * g.dy));
  }
  return g;
}

TEST(ContourLines, ConeGivesOneClosedCircle) {
  const std::vector<double> levels{0.5};
  const auto lines = contour_lines(cone(41), levels);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(lines[0].closed);
  EXPECT_GT(lines[0].x.size(), 20u);
  for (std::size_t i = 0; i < lines[0].x.size(); ++i) {
    EXPECT_NEAR(std::hypot(lines[0].x[i], lines[0].y[i]), 0.5, 0.01);
  }
}

TEST(ContourLines, PlaneGivesOneOpenStraightLine) {
  terrain::ElevationGrid g{.nx = 11, .ny = 7, .x0 = 0.0, .y0 = 0.0, .dx = 1.0, .dy = 1.0, .z = {}};
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) g.z.push_back(static_cast<double>(i));
  }
  const std::vector<double> levels{3.5};
  const auto lines = contour_lines(g, levels);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_FALSE(lines[0].closed);
  EXPECT_EQ(lines[0].x.size(), 7u);  // one crossing per row of cells' edges
  for (double x : lines[0].x) EXPECT_DOUBLE_EQ(x, 3.5);
}

TEST(ContourLines, FlatGridHasNoLinesAndLevelsSkipTheEnds) {
  terrain::ElevationGrid g{.nx = 5,
                           .ny = 5,
                           .x0 = 0.0,
                           .y0 = 0.0,
                           .dx = 1.0,
                           .dy = 1.0,
                           .z = std::vector<double>(25, 7.0)};
  const std::vector<double> levels{5.0, 10.0};
  EXPECT_TRUE(contour_lines(g, levels).empty());
  EXPECT_THAT(contour_levels(100.0, 400.0, 100.0), ::testing::ElementsAre(200.0, 300.0));
  EXPECT_THAT(contour_levels(50.0, 260.0, 100.0), ::testing::ElementsAre(100.0, 200.0));
  EXPECT_TRUE(contour_levels(10.0, 10.0, 5.0).empty());
  EXPECT_TRUE(contour_levels(0.0, 10.0, 0.0).empty());
}

TEST(DepthProfile, FlatSeabedStraightPathInTrueKilometres) {
  const auto t = testing::flat_terrain(1000.0);
  const terrain::Rect r = t.region();
  const LocalPoint a{r.x_min + 100.0, r.y_min + 100.0, -300.0};
  const LocalPoint b{r.x_min + 10100.0, r.y_min + 100.0, -500.0};
  const auto path = testing::straight_path(a, b, 3);
  const DepthProfile p = depth_profile(t, path, 101);
  // Distances are geodesic: the legs' geodesics, within the frame's scale error of its 10 km.
  double real_km = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    real_km += geodesic_distance_m(t.frame().geo_from_local(path[k - 1]),
                                   t.frame().geo_from_local(path[k])) /
               1000.0;
  }
  EXPECT_NEAR(p.length_km, real_km, 1e-9);
  EXPECT_NEAR(p.length_km / 10.0, 1.0, 1.001 * t.frame().scale_error().worst);
  ASSERT_EQ(p.vertex_along_km.size(), 5u);
  EXPECT_NEAR(p.vertex_along_km[2], real_km / 2.0, 1e-6);
  EXPECT_DOUBLE_EQ(p.along_km.front(), 0.0);
  EXPECT_NEAR(p.along_km.back(), real_km, 1e-9);
  for (double d : p.seabed_depth_m) EXPECT_NEAR(d, 1000.0, 1e-6);
  // Deepest point of the path is the goal: 500 m clearance there.
  EXPECT_NEAR(p.min_clearance_m, 500.0, 1e-6);
  EXPECT_NEAR(p.min_clearance_along_km, real_km, 1e-9);
  EXPECT_GE(p.along_km.size(), 101u);
}

TEST(DepthProfile, CompressionIsUndone) {
  const auto t = testing::make_terrain([](double, double) { return -800.0; }, 100.0);
  const terrain::Rect r = t.region();
  const std::vector<LocalPoint> path{{r.x_min, r.y_min, -100.0},
                                     {r.x_min + 30.0, r.y_min + 40.0, -100.0}};
  // 50 planning units × 100 m = 5 km in the frame, the geodesic within its scale error.
  EXPECT_NEAR(depth_profile(t, path).length_km / 5.0, 1.0, 1.001 * t.frame().scale_error().worst);
  EXPECT_GT(depth_profile(t, path).length_km, 4.9);
}

TEST(DepthProfile, RejectsShortPaths) {
  const auto t = testing::flat_terrain(1000.0);
  const std::vector<LocalPoint> one{{0.0, 0.0, -10.0}};
  EXPECT_THROW(depth_profile(t, one), std::invalid_argument);
}

TEST(ConvergenceStatistics, MedianAndQuartilesOfStepFunctions) {
  ConvergenceSeries s;
  s.runs = {{{1, 10.0}, {50, 4.0}}, {{1, 20.0}, {30, 2.0}}, {{1, 30.0}, {80, 1.0}}};
  s.end_evaluations = 100;
  const ConvergenceStatistics st = convergence_statistics(s);
  EXPECT_EQ(st.runs, 3u);
  EXPECT_THAT(st.evaluations, ::testing::ElementsAre(1.0, 30.0, 50.0, 80.0, 100.0));
  EXPECT_THAT(st.median, ::testing::ElementsAre(20.0, 10.0, 4.0, 2.0, 2.0));
  // Linear interpolation between order statistics: at evaluation 1, {10, 20, 30} → 15 and 25.
  EXPECT_DOUBLE_EQ(st.lower_quartile[0], 15.0);
  EXPECT_DOUBLE_EQ(st.upper_quartile[0], 25.0);
  EXPECT_DOUBLE_EQ(st.lower_quartile[4], 1.5);
  EXPECT_DOUBLE_EQ(st.upper_quartile[4], 3.0);
}

TEST(ConvergenceStatistics, LateStartingRunsCountFromTheirFirstPoint) {
  ConvergenceSeries s;
  s.runs = {{{1, 8.0}}, {{10, 2.0}}, {}};
  const ConvergenceStatistics st = convergence_statistics(s);
  EXPECT_EQ(st.runs, 2u);
  EXPECT_THAT(st.median, ::testing::ElementsAre(8.0, 5.0));
}

TEST(ConvergenceStatistics, ManyPointsAreResampled) {
  ConvergenceSeries s;
  std::vector<optim::TracePoint> trace;
  for (std::uint64_t e = 1; e <= 10000; ++e) trace.push_back({e, 1.0 / static_cast<double>(e)});
  s.runs = {trace};
  const ConvergenceStatistics st = convergence_statistics(s, 100);
  ASSERT_EQ(st.evaluations.size(), 100u);
  EXPECT_DOUBLE_EQ(st.evaluations.front(), 1.0);
  EXPECT_DOUBLE_EQ(st.evaluations.back(), 10000.0);
  EXPECT_DOUBLE_EQ(st.median.back(), 1e-4);
}

TEST(FigureLabels, DegreesAndAlgorithms) {
  EXPECT_EQ(format_longitude(111.5, 0.5), "111.5\u00B0E");
  EXPECT_EQ(format_longitude(112.0, 0.5), "112.0\u00B0E");
  EXPECT_EQ(format_longitude(-30.25, 0.05), "30.25\u00B0W");
  EXPECT_EQ(format_longitude(350.0, 10.0), "10\u00B0W");
  EXPECT_EQ(format_latitude(-3.0, 1.0), "3\u00B0S");
  EXPECT_EQ(format_latitude(0.0, 1.0), "0\u00B0");
  EXPECT_EQ(algorithm_label("amfa"), "AMFA");
  EXPECT_EQ(algorithm_label("fa"), "Basic FA");
  EXPECT_EQ(algorithm_label("amfa-no-afs"), "amfa-no-afs");
  EXPECT_NE(algorithm_color("amfa", 0), algorithm_color("pso", 0));
  EXPECT_NE(algorithm_color("amfa-literal", 0), algorithm_color("amfa-no-afs", 1));
}

// The paper report draws all eight algorithms in one figure: no two may look alike (distance in
// sRGB over 0.25 of the cube's side; PSO's bluish green and a teal once differed by 0.1).
TEST(FigureLabels, EveryAlgorithmOfThePaperReportHasItsOwnColour) {
  const std::vector<std::string> ids = {
      "amfa",        "fa", "pso", "ga", "ompl-rrtconnect", "ompl-rrtstar", "ompl-informedrrtstar",
      "ompl-bitstar"};
  for (std::size_t i = 0; i < ids.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const render::Color a = algorithm_color(ids[i], i), b = algorithm_color(ids[j], j);
      const double d = std::sqrt(double(a.r - b.r) * (a.r - b.r) + double(a.g - b.g) * (a.g - b.g) +
                                 double(a.b - b.b) * (a.b - b.b));
      EXPECT_GT(d, 0.25) << ids[i] << " and " << ids[j];
    }
  }
}

TEST(FigureLabels, ColormapsAndIntervals) {
  for (const char* id : {"deep", "viridis", "cividis", "haxby", "gray"}) {
    const render::Colormap m = depth_colormap(id);
    // Shallow water is the light end of every map.
    const render::Color lo = m.at(0.0), hi = m.at(1.0);
    EXPECT_GT(lo.r + lo.g + lo.b, hi.r + hi.g + hi.b) << id;
  }
  EXPECT_THROW(depth_colormap("jet"), std::invalid_argument);
  EXPECT_DOUBLE_EQ(nice_contour_interval(0.0, 3000.0, 10), 500.0);
  EXPECT_DOUBLE_EQ(nice_contour_interval(0.0, 230.0, 10), 25.0);
  EXPECT_DOUBLE_EQ(nice_contour_interval(5.0, 5.0, 10), 0.0);
  EXPECT_EQ(terrain::sample_size(2000.0, 1000.0, 512), std::make_pair(512, 256));
  EXPECT_EQ(terrain::sample_size(10.0, 1000.0, 512), std::make_pair(5, 512));
}

TEST(PlanFigureData, DrawsTheTrajectoryWithItsRoutePointsWhenLimitsShapedIt) {
  results::PlanRecord record;
  record.request.algorithms = {"amfa", "fa"};
  planning::RunPlan shaped;
  shaped.algorithm = "amfa";
  shaped.path = {{0, 0, -100}, {50, 40, -120}, {100, 0, -100}};
  shaped.trajectory.shaped = true;
  for (int k = 0; k <= 10; ++k) {
    planning::TrajectorySample t;
    t.p = {10.0 * k, 4.0 * (k <= 5 ? k : 10 - k), -100.0 - k};
    shaped.trajectory.samples.push_back(t);
  }
  planning::RunPlan plain;
  plain.algorithm = "fa";
  plain.path = {{0, 0, -100}, {50, -40, -110}, {100, 0, -100}};
  record.result.runs = {shaped, plain};
  record.result.best = 0;
  record.result.summaries = {
      planning::summarize_runs("amfa", std::span(record.result.runs).first(1)),
      planning::summarize_runs("fa", std::span(record.result.runs).subspan(1))};
  const PathFigureData d = plan_figure_data(record);
  ASSERT_EQ(d.paths.size(), 2u);
  ASSERT_EQ(d.paths[0].points.size(), 11u);  // the trajectory's samples …
  EXPECT_EQ(d.paths[0].points[3].y, 12.0);
  ASSERT_EQ(d.paths[0].route.size(), 3u);  // … with the route points as markers
  EXPECT_EQ(d.paths[0].route[1].x, 50.0);
  // Limits off: the route is the path, as before trajectories.
  ASSERT_EQ(d.paths[1].points.size(), 3u);
  EXPECT_EQ(d.paths[1].points[1].y, -40.0);
  EXPECT_TRUE(d.paths[1].route.empty());
  // The legend says what the markers are.
  const auto items = path_legend_items(d, FigureStyle{});
  EXPECT_TRUE(std::any_of(items.begin(), items.end(),
                          [](const LegendItem& i) { return i.label == "Route points"; }));
}

}  // namespace
}  // namespace auvplan::figures
