// SPDX-License-Identifier: MIT
// The suite figures: axis ranges from the data, clamped ECDF steps said in the subtitle, the
// overview's grid and its obstacles drawn in grey, and the files written with provenance.
#include "figures/suite.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <limits>

#include "render/image.h"
#include "test_util.h"

namespace auvplan::figures {
namespace {

namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Two algorithms on two scenarios: A best on the first, B twice as long there and best on the
// second, where A is 1.5 times as long.
results::SweepAnalysis analysis() {
  results::SweepAnalysis a;
  a.algorithms = {"amfa", "ga"};
  a.scenarios = {"one", "two"};
  a.profiles = stats::performance_profiles({{10.0, 20.0}, {15.0, 10.0}});
  a.ecdfs = {stats::ecdf(std::vector<double>{0.0, 5.0, 50.0, kInf}),
             stats::ecdf(std::vector<double>{0.05, 2.0, 3.0, 4.0})};
  for (const auto& sc : a.scenarios) {
    for (const auto& al : a.algorithms)
      a.stats.push_back({.scenario = sc, .algorithm = al, .runs = 2});
  }
  return a;
}

TEST(SuiteFigures, ProfileAxisSpansTheRatios) {
  const SuiteChartFigure f =
      performance_profile_figure(analysis(), {.width_px = 700, .height_px = 450});
  EXPECT_EQ(f.layout.x_scale, render::AxisScale::kLog10);
  EXPECT_DOUBLE_EQ(f.layout.x_min, 1.0);
  EXPECT_GE(f.layout.x_max, 2.0);  // the largest ratio, 20/10
  EXPECT_LT(f.layout.x_max, 2.2);
  EXPECT_DOUBLE_EQ(f.layout.y_min, 0.0);
  EXPECT_GT(f.layout.y_max, 1.0);
  EXPECT_THROW(performance_profile_figure(results::SweepAnalysis{}), std::invalid_argument);
  EXPECT_THROW(performance_profile_figure(analysis(), {.width_px = 8}), std::invalid_argument);
}

TEST(SuiteFigures, EcdfStartsAtATenthOfAPercent) {
  const SuiteChartFigure f = excess_ecdf_figure(analysis(), {.width_px = 700, .height_px = 450});
  EXPECT_DOUBLE_EQ(f.layout.x_min, 0.1);
  EXPECT_DOUBLE_EQ(f.layout.x_max, 100.0);  // 50 % rounded up to a decade
  EXPECT_THROW(excess_ecdf_figure(results::SweepAnalysis{}), std::invalid_argument);
}

TEST(SuiteFigures, OverviewDrawsObstaclesInGrey) {
  // A seabed 500 m deep with a bank 20 m deep in the middle third (x): with 30 m clearance the
  // bank is an obstacle.
  const terrain::Terrain t = testing::make_terrain(
      [](double x, double) { return x > 5600.0 && x < 11200.0 ? -20.0 : -500.0; });
  SuiteMap m{.title = "bank",
             .subtitle = "test",
             .terrain = &t,
             .obstacle_depth_m = 30.0,
             .path = {{10.02, 40.1, 100.0}, {10.1, 40.19, 100.0}, {10.18, 40.1, 100.0}},
             .path_color = render::Color::hex(0xCC79A7),
             .start = {10.02, 40.1, 100.0},
             .goal = {10.18, 40.1, 100.0}};
  std::vector<SuiteMap> maps(5, m);
  const render::Canvas c =
      suite_overview_figure(maps, {.columns = 3, .tile_width_px = 300, .tile_height_px = 280});
  EXPECT_EQ(c.width(), 900);
  EXPECT_GT(c.height(), 2 * 280);
  const render::Image img = testing::renderer().render(c);
  std::size_t grey = 0;
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) {
      const render::Color p = img.color_at(x, y);
      grey += std::abs(p.r - 0.549f) < 0.02f && std::abs(p.g - 0.549f) < 0.02f &&
              std::abs(p.b - 0.549f) < 0.02f;
    }
  }
  EXPECT_GT(grey, 5u * 2000u);  // a third of each map's plot
  maps[2].terrain = nullptr;
  EXPECT_THROW(suite_overview_figure(maps), std::invalid_argument);
  EXPECT_THROW(suite_overview_figure({}), std::invalid_argument);
  EXPECT_THROW(suite_overview_figure({m}, {.columns = 0}), std::invalid_argument);
}

TEST(SuiteFigures, WritesTheThreeFiles) {
  const fs::path dir =
      fs::temp_directory_path() / ("auvplan-suite-fig-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const terrain::Terrain t = testing::flat_terrain(300.0);
  const SuiteMap m{
      .title = "flat", .terrain = &t, .start = {10.05, 40.1, 50.0}, .goal = {10.15, 40.1, 50.0}};
  const auto names = write_suite_figures(dir, analysis(), {m}, "abc", &testing::renderer());
  EXPECT_EQ(names, (std::vector<std::string>{"performance_profile.png", "excess_ecdf.png",
                                             "suite_overview.png"}));
  for (const auto& n : names) EXPECT_TRUE(fs::exists(dir / n)) << n;
  EXPECT_EQ(suite_figure_names().size(), names.size());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace auvplan::figures
