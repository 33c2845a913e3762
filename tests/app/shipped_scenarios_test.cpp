// SPDX-License-Identifier: MIT
// The shipped synthetic scenarios do what their descriptions say (issue 17): checked on the seabed
// they build, not on a plan (which would only show what one optimizer found).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <utility>
#include <vector>

#include "app/run_plan.h"
#include "terrain/terrain.h"

namespace auvplan::app {
namespace {

namespace fs = std::filesystem;

struct Shipped {
  PlanJob job;
  terrain::Terrain terrain;
};

Shipped load(const char* name) {
  PlanJob job = prepare_plan(fs::path(AUVPLAN_SOURCE_DIR) / "scenarios" / name, {}, 1);
  terrain::Terrain t = load_plan_terrain(job);
  return {std::move(job), std::move(t)};
}

// Seabed depth (positive down) at a fraction (u east, v north) of the region.
double depth_at(const Shipped& s, double u, double v) {
  const GeoBox& box = s.job.scenario.region;
  const GeoPoint g{box.lon_min_deg + u * (box.lon_max_deg - box.lon_min_deg),
                   box.lat_min_deg + v * (box.lat_max_deg - box.lat_min_deg), 0.0};
  const LocalPoint p = s.terrain.frame().local_from_geo(g);
  return -s.terrain.elevation(p.x, p.y);
}

TEST(ShippedScenarios, TheCanyonIsTheOnlyWayThrough) {
  const Shipped s = load("synthetic-canyon.yaml");
  const auto& vehicle = s.job.scenario.path.vehicle;
  ASSERT_GT(vehicle.min_depth_m, 0.0);
  // The vehicle needs the seabed deeper than its min depth plus its clearance.
  const double needed = vehicle.min_depth_m + vehicle.min_clearance_m;
  // Along the canyon's axis (its two features, ends trimmed) there is room everywhere …
  const std::pair<double, double> axis[] = {
      {0.1, 0.2 + 0.5 * 0.05 / 0.45}, {0.5, 0.7}, {0.9, 0.25 + 0.45 * 0.05 / 0.45}};
  double shallowest_on_axis = std::numeric_limits<double>::infinity();
  for (int leg = 0; leg < 2; ++leg) {
    for (int k = 0; k <= 100; ++k) {
      const double t = k / 100.0;
      const double u = axis[leg].first + t * (axis[leg + 1].first - axis[leg].first);
      const double v = axis[leg].second + t * (axis[leg + 1].second - axis[leg].second);
      shallowest_on_axis = std::min(shallowest_on_axis, depth_at(s, u, v));
    }
  }
  EXPECT_GT(shallowest_on_axis, needed + 200.0);
  // … while the shelf beside it is too shallow for the vehicle, so it cannot climb out …
  EXPECT_LT(depth_at(s, 0.5, 0.3), needed);
  EXPECT_LT(depth_at(s, 0.2, 0.8), needed);
  // … and the straight line from start to goal crosses the shelf.
  const GeoPoint a = s.job.request.start, b = s.job.request.goal;
  const GeoBox& box = s.job.scenario.region;
  double shallowest_straight = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= 200; ++k) {
    const double t = k / 200.0;
    const double u = (a.lon_deg + t * (b.lon_deg - a.lon_deg) - box.lon_min_deg) /
                     (box.lon_max_deg - box.lon_min_deg);
    const double v = (a.lat_deg + t * (b.lat_deg - a.lat_deg) - box.lat_min_deg) /
                     (box.lat_max_deg - box.lat_min_deg);
    shallowest_straight = std::min(shallowest_straight, depth_at(s, u, v));
  }
  EXPECT_LT(shallowest_straight, needed);
}

TEST(ShippedScenarios, TheSeamountFieldIsAsDescribed) {
  const Shipped s = load("synthetic-seamounts.yaml");
  // The two named seamounts, with the random ones beside them, reach the surface: islands …
  EXPECT_LT(depth_at(s, 0.4, 0.45), 0.0);
  EXPECT_LT(depth_at(s, 0.65, 0.6), 50.0);
  // … the highest 546 m above sea level, on a 2000 m plain.
  const terrain::DepthRange range = terrain::region_depth_range(s.terrain);
  EXPECT_NEAR(-range.shoalest_m, 546.0, 1.0);
  EXPECT_GT(range.deepest_m, 2000.0);
  EXPECT_NEAR(depth_at(s, 0.05, 0.95), 2000.0, 100.0);
  // Start and goal at 1200 m, and nothing keeps the vehicle that deep.
  EXPECT_EQ(s.job.request.start.depth_m, 1200.0);
  EXPECT_EQ(s.job.request.goal.depth_m, 1200.0);
  EXPECT_EQ(s.job.scenario.path.vehicle.min_depth_m, 0.0);
}

}  // namespace
}  // namespace auvplan::app
