// SPDX-License-Identifier: MIT
// The length–time (timing) figure: marker positions, infeasible runs, the straight-line reference,
// the series taken from a plan record, and determinism for fixed seconds values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "figures/length_time.h"
#include "render/image.h"
#include "test_util.h"

namespace auvplan::figures {
namespace {

using render::Color;

std::vector<LengthTimeSeries> two_series() {
  LengthTimeSeries amfa{.label = "AMFA",
                        .color = algorithm_color("amfa", 0),
                        .shape = render::MarkerShape::kCircle,
                        .seconds = {0.21, 0.18, 0.25},
                        .length_km = {12.0, 14.5, 11.0},
                        .feasible = {true, true, false}};
  LengthTimeSeries rrt{.label = "OMPL RRT-Connect",
                       .color = algorithm_color("ompl-rrtconnect", 1),
                       .shape = render::MarkerShape::kSquare,
                       .seconds = {0.0004, 0.0007},
                       .length_km = {19.0, 16.0},
                       .feasible = {true, true}};
  return {amfa, rrt};
}

const LengthTimeContent kContent{.title = "test: path length against run time"};
const FigureSpec kSmall = FigureSpec{}.sized(640, 400);

TEST(LengthTimeFigure, MarkersSitAtTheirTimeAndLength) {
  const auto series = two_series();
  const LengthTimeFigure fig = length_time_figure(series, 10.0, kContent, kSmall);
  ASSERT_EQ(fig.points.size(), 5u);
  // The longest run (RRT-Connect run 0, 19 km) is the top-most marker, the shortest the lowest.
  const auto top = std::min_element(fig.points.begin(), fig.points.end(),
                                    [](const auto& a, const auto& b) { return a.px.y < b.px.y; });
  EXPECT_EQ(top->series, 1u);
  EXPECT_EQ(top->run, 0u);
  const auto low = std::max_element(fig.points.begin(), fig.points.end(),
                                    [](const auto& a, const auto& b) { return a.px.y < b.px.y; });
  EXPECT_EQ(low->series, 0u);
  EXPECT_EQ(low->run, 2u);
  // Log time axis: sub-millisecond OMPL runs left of every AMFA run.
  for (const auto& p : fig.points) {
    EXPECT_TRUE(fig.layout.plot.contains(p.px)) << p.series << "/" << p.run;
    if (p.series == 1) {
      EXPECT_LT(p.px.x, fig.points[0].px.x);
    }
  }
  EXPECT_EQ(fig.layout.x_scale, render::AxisScale::kLog10);
  EXPECT_DOUBLE_EQ(fig.layout.x_min, 0.0002);  // a factor of two beyond the extreme times
  EXPECT_DOUBLE_EQ(fig.layout.x_max, 0.5);
  std::vector<std::string> labels;
  for (const auto& t : fig.layout.x_ticks) {
    if (!t.label.empty()) labels.push_back(t.label);
  }
  EXPECT_NE(std::find(labels.begin(), labels.end(), "1 ms"), labels.end());  // times in their unit
  EXPECT_NE(std::find(labels.begin(), labels.end(), "100 ms"), labels.end());
  // The straight line (10 km) is inside the length axis, below every run.
  EXPECT_LE(fig.layout.y_min, 10.0);
  EXPECT_GT(fig.layout.y_to_px(10.0), low->px.y);
}

TEST(LengthTimeFigure, InfeasibleRunsAreHollowAndLookDifferent) {
  const auto series = two_series();
  const LengthTimeFigure fig = length_time_figure(series, 10.0, kContent, kSmall);
  const LengthTimePoint& feasible = fig.points[0];
  const LengthTimePoint& infeasible = fig.points[2];
  EXPECT_EQ(infeasible.style.fill.a, 0.0f);
  EXPECT_EQ(infeasible.style.edge, series[0].color);
  EXPECT_EQ(feasible.style.fill, series[0].color);
  EXPECT_EQ(infeasible.style.shape, feasible.style.shape);  // still the algorithm's shape
  // In the image: the filled marker's centre has the algorithm colour, the hollow one's does not.
  const render::Image img = testing::renderer().render(fig.canvas);
  auto at = [&](const render::Vec2& p) {
    return img.color_at(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
  };
  auto distance = [](Color a, Color b) {
    return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
  };
  EXPECT_LT(distance(at(feasible.px), series[0].color), 0.08f);
  EXPECT_GT(distance(at(infeasible.px), series[0].color), 0.3f);
}

TEST(LengthTimeFigure, SameInputSameBytes) {
  const auto series = two_series();
  const render::Image a =
      testing::renderer().render(length_time_figure(series, 10.0, kContent, kSmall).canvas);
  const render::Image b =
      testing::renderer().render(length_time_figure(series, 10.0, kContent, kSmall).canvas);
  EXPECT_EQ(render::encode_png(a), render::encode_png(b));
}

TEST(LengthTimeFigure, RejectsBadInput) {
  EXPECT_THROW(length_time_figure({}, 1.0, kContent, kSmall), std::invalid_argument);
  auto series = two_series();
  series[0].feasible.pop_back();
  EXPECT_THROW(length_time_figure(series, 1.0, kContent, kSmall), std::invalid_argument);
  series = two_series();
  series[1].seconds[0] = -1.0;
  EXPECT_THROW(length_time_figure(series, 1.0, kContent, kSmall), std::invalid_argument);
  EXPECT_THROW(length_time_figure(two_series(), std::nan(""), kContent, kSmall),
               std::invalid_argument);
  EXPECT_THROW(length_time_figure(two_series(), 1.0, kContent, kSmall.sized(8, 400)),
               std::invalid_argument);
  // Zero seconds (a run under the microsecond resolution) is drawn at 1 µs, not dropped.
  series = two_series();
  series[1].seconds[0] = 0.0;
  const LengthTimeFigure fig = length_time_figure(series, 10.0, kContent, kSmall);
  EXPECT_EQ(fig.points.size(), 5u);
  EXPECT_DOUBLE_EQ(fig.layout.x_min, 0.5e-6);
}

TEST(LengthTimeSeries, FromAPlanRecord) {
  results::PlanRecord rec;
  rec.provenance.scenario_name = "ridge";
  rec.request.algorithms = {"amfa", "ompl-rrtstar"};
  rec.result.horizontal_compression = 10.0;
  rec.result.start.local = {0.0, 0.0, -100.0};
  rec.result.goal.local = {300.0, 400.0, -100.0};  // 500 planning metres = 5 km horizontally
  for (int r = 0; r < 3; ++r) {
    for (const char* alg : {"amfa", "ompl-rrtstar"}) {
      planning::RunPlan run;
      run.algorithm = alg;
      run.run = r;
      run.path = {rec.result.start.local, rec.result.goal.local};
      run.length_km = 5.0 + r;
      run.seconds = 0.1 * (r + 1);
      run.status = r == 2 ? planning::PlanStatus::kInfeasible : planning::PlanStatus::kFeasible;
      rec.result.runs.push_back(run);
    }
  }
  rec.result.runs.back().path.clear();  // a run without a path is not drawn
  const auto series = plan_length_time_series(rec);
  ASSERT_EQ(series.size(), 2u);
  EXPECT_EQ(series[0].label, "AMFA");
  EXPECT_EQ(series[1].label, "OMPL RRT*");  // the report tables' names
  EXPECT_EQ(series[0].seconds, (std::vector<double>{0.1, 0.2, 0.30000000000000004}));
  EXPECT_EQ(series[0].feasible, (std::vector<bool>{true, true, false}));
  EXPECT_EQ(series[1].length_km.size(), 2u);
  EXPECT_NE(series[0].shape, series[1].shape);
  EXPECT_NE(series[0].color, series[1].color);
  // The straight line is the geodesic between the requested ends: one degree of meridian from
  // the equator, 110.574 km.
  rec.request.start = {0.0, 0.0, 100.0};
  rec.request.goal = {0.0, 1.0, 100.0};
  EXPECT_NEAR(straight_line_km(rec), 110.574389, 1e-6);
  EXPECT_EQ(length_time_title(rec), "ridge: path length against run time");
  EXPECT_NE(length_time_caption(rec).find("not part of the golden-image comparison"),
            std::string::npos);
}

}  // namespace
}  // namespace auvplan::figures
