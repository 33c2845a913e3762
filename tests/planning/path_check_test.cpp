// SPDX-License-Identifier: MIT
#include "planning/path_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "planning/path_problem.h"
#include "test_terrains.h"

namespace auvplan::planning {
namespace {

using testing::flat_terrain;
using testing::make_terrain;

VehicleLimits limits(double clearance, double max_depth = 0.0) {
  VehicleLimits v;
  v.min_clearance_m = clearance;
  v.max_depth_m = max_depth;
  return v;
}

TEST(PathCheck, ConstantClearanceOverFlatSeabed) {
  const auto terrain = flat_terrain(1000.0);
  const std::vector<LocalPoint> path = {{-3000, 0, -900}, {0, 1000, -900}, {3000, 0, -900}};
  const PathCheck c = check_path(terrain, path, limits(50.0), 10.0);
  EXPECT_TRUE(c.collision_free);
  EXPECT_FALSE(c.hits_seabed);
  EXPECT_EQ(c.violating_samples, 0u);
  EXPECT_NEAR(c.min_clearance_m, 100.0, 1e-9);
  EXPECT_NEAR(c.mean_clearance_m, 100.0, 1e-9);
  EXPECT_DOUBLE_EQ(c.max_depth_m, 900.0);
  EXPECT_DOUBLE_EQ(c.min_depth_m, 900.0);
  EXPECT_LE(c.step, 10.0);
  // Two segments of √(3000² + 1000²) = 3162.3 m at ≤ 10 m: 317 pieces each, plus the start.
  EXPECT_EQ(c.samples, 2u * 317u + 1u);
}

TEST(PathCheck, FindsWhereAndHowCloseTheMinimumClearanceIs) {
  // Seabed rising to the east, z = −1000 + 0.1·(x + 6000): −700 at x = −3000, −100 at x = 3000. A
  // level path at −50 has clearance 650 at its west end falling linearly to 50 at its east end.
  const auto terrain = make_terrain([](double x, double) { return -1000.0 + 0.1 * (x + 6000.0); });
  const std::vector<LocalPoint> path = {{-3000, 0, -50}, {3000, 0, -50}};
  const PathCheck c = check_path(terrain, path, limits(20.0), 1.0);
  EXPECT_TRUE(c.collision_free);
  EXPECT_NEAR(c.min_clearance_m, 50.0, 1e-6);
  EXPECT_NEAR(c.min_clearance_at.x, 3000.0, 1e-9);
  EXPECT_NEAR(c.min_clearance_along, 6000.0, 1e-9);
  EXPECT_NEAR(c.mean_clearance_m, 350.0, 1e-6);
  EXPECT_FALSE(check_path(terrain, path, limits(60.0), 1.0).collision_free);
}

TEST(PathCheck, ReportsSeabedHitsClearanceAndDepthViolations) {
  const auto terrain = flat_terrain(1000.0);
  const PathCheck below =
      check_path(terrain, std::vector<LocalPoint>{{-100, 0, -900}, {0, 0, -1010}, {100, 0, -900}},
                 limits(20.0), 1.0);
  EXPECT_FALSE(below.collision_free);
  EXPECT_TRUE(below.hits_seabed);
  EXPECT_NEAR(below.min_clearance_m, -10.0, 1e-9);
  EXPECT_NEAR(below.min_clearance_at.x, 0.0, 1e-9);

  const PathCheck close = check_path(
      terrain, std::vector<LocalPoint>{{-100, 0, -900}, {100, 0, -985}}, limits(20.0), 1.0);
  EXPECT_FALSE(close.collision_free);
  EXPECT_FALSE(close.hits_seabed);
  EXPECT_NEAR(close.min_clearance_m, 15.0, 1e-9);

  const PathCheck deep = check_path(
      terrain, std::vector<LocalPoint>{{-100, 0, -500}, {100, 0, -700}}, limits(20.0, 600.0), 1.0);
  EXPECT_FALSE(deep.collision_free);
  EXPECT_DOUBLE_EQ(deep.max_depth_m, 700.0);

  const PathCheck surface =
      check_path(terrain, std::vector<LocalPoint>{{-100, 0, -10}, {100, 0, 5}}, limits(20.0), 1.0);
  EXPECT_FALSE(surface.collision_free);
  EXPECT_DOUBLE_EQ(surface.min_depth_m, -5.0);
}

// A narrow seamount between two of the cost's evaluating points: the cost (m = 1) misses it, the
// dense final check does not. This is why the check exists.
TEST(PathCheck, CatchesWhatTheCostSamplingMisses) {
  const auto terrain = make_terrain(
      [](double x, double y) {
        const double r2 = (x - 1000.0) * (x - 1000.0) + y * y;
        return -1000.0 + 900.0 * std::exp(-r2 / (2.0 * 150.0 * 150.0));
      },
      161);
  PathOptions o;
  o.route_points = 1;
  o.cost.samples_per_segment = 1;
  o.vehicle.min_clearance_m = 20.0;
  const PathProblem p(terrain, {-4000, 0, -500}, {4000, 0, -500}, o);
  const std::vector<double> x = {0.0, 0.0, -500.0};  // midpoints at x = −2000 and 2000
  const CostTerms t = p.cost_terms(x);
  EXPECT_EQ(t.route_points_inside + t.evaluating_points_inside, 0);
  const PathCheck c = check_path(terrain, p.decode(x), o.vehicle);
  EXPECT_FALSE(c.collision_free);
  EXPECT_TRUE(c.hits_seabed);
  EXPECT_NEAR(c.min_clearance_at.x, 1000.0, 5.0);
}

TEST(PathCheck, DefaultStepIsAHundredthOfTheGridSpacing) {
  const auto terrain = flat_terrain();
  EXPECT_DOUBLE_EQ(default_check_step(terrain), terrain.grid().dx / 100.0);
  const PathCheck c =
      check_path(terrain, std::vector<LocalPoint>{{0, 0, -10}, {1000, 0, -10}}, limits(0.0));
  EXPECT_LE(c.step, default_check_step(terrain));
  EXPECT_THROW((void)check_path(terrain, std::vector<LocalPoint>{}, limits(0.0)),
               std::invalid_argument);
  EXPECT_THROW((void)check_path(terrain, std::vector<LocalPoint>{{0, 0, -10}}, limits(0.0), -1.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace auvplan::planning
