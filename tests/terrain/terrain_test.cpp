// SPDX-License-Identifier: MIT
#include "terrain/terrain.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/rng.h"

namespace auvplan::terrain {
namespace {

const LocalFrame kFrame(GeoBox{111.0, 113.0, 15.5, 17.5});

ElevationGrid make_grid(int nx, int ny, double x0, double y0, double dx, double dy, auto&& value) {
  ElevationGrid g{nx, ny, x0, y0, dx, dy, {}};
  g.z.resize(static_cast<std::size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) g.z[static_cast<std::size_t>(j) * nx + i] = value(i, j);
  }
  return g;
}

// A rough grid: independent random node values, the hardest case for smoothness.
Terrain random_terrain(std::uint64_t seed) {
  Rng rng(seed);
  return Terrain(kFrame, make_grid(9, 7, -40.0, 10.0, 5.0, 3.0,
                                   [&](int, int) { return rng.uniform(-3000.0, -50.0); }));
}

TEST(Terrain, ReproducesNodeValues) {
  const Terrain t = random_terrain(1);
  const ElevationGrid& g = t.grid();
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      EXPECT_NEAR(t.elevation(g.x0 + i * g.dx, g.y0 + j * g.dy), g.at(i, j), 1e-9)
          << "node " << i << ", " << j;
    }
  }
  // Where the position lands exactly on a cell's origin, the value is the node bit for bit.
  EXPECT_EQ(t.elevation(g.x0, g.y0), g.at(0, 0));
  EXPECT_EQ(t.elevation(g.x0 + 2 * g.dx, g.y0 + 4 * g.dy), g.at(2, 4));
}

TEST(Terrain, ExactOnPlanesIncludingEdgeCells) {
  auto plane = [](double x, double y) { return -1200.0 + 3.5 * x - 7.25 * y; };
  const ElevationGrid g = make_grid(6, 5, -10.0, 20.0, 4.0, 2.5, [&](int i, int j) {
    return plane(-10.0 + 4.0 * i, 20.0 + 2.5 * j);
  });
  const Terrain t(kFrame, g);
  Rng rng(7);
  for (int k = 0; k < 2000; ++k) {
    const double x = rng.uniform(g.x0, g.x_max()), y = rng.uniform(g.y0, g.y_max());
    ASSERT_NEAR(t.elevation(x, y), plane(x, y), 1e-9) << x << ", " << y;
    const Eigen::Vector2d grad = t.gradient(x, y);
    ASSERT_NEAR(grad.x(), 3.5, 1e-9);
    ASSERT_NEAR(grad.y(), -7.25, 1e-9);
  }
  const Eigen::Vector3d n = t.normal(1.0, 25.0);
  const Eigen::Vector3d expected = Eigen::Vector3d(-3.5, 7.25, 1.0).normalized();
  EXPECT_NEAR((n - expected).norm(), 0.0, 1e-12);
  EXPECT_NEAR(t.min_elevation(), plane(g.x0, g.y_max()), 1e-9);
  EXPECT_NEAR(t.max_elevation(), plane(g.x_max(), g.y0), 1e-9);
}

TEST(Terrain, ConstantGridIsFlatEverywhere) {
  const Terrain t(kFrame, make_grid(3, 2, 0.0, 0.0, 1.0, 1.0, [](int, int) { return -812.5; }));
  for (double x : {-5.0, 0.0, 0.3, 1.7, 2.0, 9.0}) {
    for (double y : {-1.0, 0.0, 0.5, 1.0, 3.0}) {
      EXPECT_EQ(t.elevation(x, y), -812.5);
      EXPECT_EQ(t.normal(x, y), Eigen::Vector3d(0.0, 0.0, 1.0));
    }
  }
  EXPECT_EQ(t.min_elevation(), -812.5);
  EXPECT_EQ(t.max_elevation(), -812.5);
}

TEST(Terrain, GradientMatchesFiniteDifferencesOfElevation) {
  const Terrain t = random_terrain(2);
  const ElevationGrid& g = t.grid();
  Rng rng(3);
  for (int k = 0; k < 1000; ++k) {
    const double x = rng.uniform(g.x0 + 0.01, g.x_max() - 0.01);
    const double y = rng.uniform(g.y0 + 0.01, g.y_max() - 0.01);
    const double h = 1e-5;
    const double fx = (t.elevation(x + h, y) - t.elevation(x - h, y)) / (2 * h);
    const double fy = (t.elevation(x, y + h) - t.elevation(x, y - h)) / (2 * h);
    const Eigen::Vector2d grad = t.gradient(x, y);
    // Slopes reach ~1000 m per unit here; the difference quotient is good to ~1e-4 of that.
    ASSERT_NEAR(grad.x(), fx, 1e-3 * (1.0 + std::fabs(fx))) << x << ", " << y;
    ASSERT_NEAR(grad.y(), fy, 1e-3 * (1.0 + std::fabs(fy))) << x << ", " << y;
    Eigen::Vector2d g2;
    EXPECT_EQ(t.elevation_and_gradient(x, y, &g2), t.elevation(x, y));
    EXPECT_EQ(g2, grad);
    const Eigen::Vector3d n = t.normal(x, y);
    ASSERT_NEAR(n.norm(), 1.0, 1e-12);
    ASSERT_GT(n.z(), 0.0);
    // The normal is perpendicular to both surface tangents (1, 0, ∂z/∂x) and (0, 1, ∂z/∂y).
    ASSERT_NEAR(n.dot(Eigen::Vector3d(1.0, 0.0, grad.x())), 0.0, 1e-12);
    ASSERT_NEAR(n.dot(Eigen::Vector3d(0.0, 1.0, grad.y())), 0.0, 1e-12);
  }
}

TEST(Terrain, ContinuousAndC1AcrossCellBorders) {
  const Terrain t = random_terrain(4);
  const ElevationGrid& g = t.grid();
  const double eps = 1e-7;
  double worst_value = 0.0, worst_slope = 0.0;
  for (int i = 1; i < g.nx - 1; ++i) {
    const double x = g.x0 + i * g.dx;
    for (double y = g.y0 + 0.1; y < g.y_max(); y += 0.37) {
      worst_value =
          std::max(worst_value, std::fabs(t.elevation(x + eps, y) - t.elevation(x - eps, y)));
      worst_slope = std::max(worst_slope, (t.gradient(x + eps, y) - t.gradient(x - eps, y)).norm());
    }
  }
  for (int j = 1; j < g.ny - 1; ++j) {
    const double y = g.y0 + j * g.dy;
    for (double x = g.x0 + 0.1; x < g.x_max(); x += 0.41) {
      worst_value =
          std::max(worst_value, std::fabs(t.elevation(x, y + eps) - t.elevation(x, y - eps)));
      worst_slope = std::max(worst_slope, (t.gradient(x, y + eps) - t.gradient(x, y - eps)).norm());
    }
  }
  // Node values differ by up to ~3000 m between neighbours, slopes by hundreds of m per unit: a
  // kink (bilinear facets) would show jumps of that size; C1 leaves O(eps · curvature).
  EXPECT_LT(worst_value, 1e-3);
  EXPECT_LT(worst_slope, 1e-1);
}

TEST(Terrain, ClampedOutsideTheGrid) {
  const Terrain t = random_terrain(5);
  const ElevationGrid& g = t.grid();
  const double y = g.y0 + 1.3 * g.dy;
  EXPECT_EQ(t.elevation(g.x0 - 100.0, y), t.elevation(g.x0, y));
  EXPECT_EQ(t.elevation(g.x_max() + 5.0, y), t.elevation(g.x_max(), y));
  EXPECT_EQ(t.elevation(g.x0 - 1.0, g.y0 - 1.0), g.at(0, 0));
  EXPECT_EQ(t.gradient(g.x0 - 1.0, y).x(), 0.0);
  EXPECT_EQ(t.gradient(g.x0 - 1.0, y).y(), t.gradient(g.x0, y).y());
  EXPECT_EQ(t.gradient(g.x0 + 0.5, g.y_max() + 1.0).y(), 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isfinite(t.elevation(nan, nan)));
}

TEST(Terrain, ExtremesCoverNodesAndOvershoot) {
  // One spike: Catmull–Rom dips below the flat neighbours beside it, and min_elevation sees that.
  const Terrain t(kFrame, make_grid(7, 7, 0.0, 0.0, 1.0, 1.0,
                                    [](int i, int j) { return i == 3 && j == 3 ? 100.0 : 0.0; }));
  EXPECT_EQ(t.max_elevation(), 100.0);
  EXPECT_LT(t.min_elevation(), 0.0);
  // In 1-D the overshoot is 100 · ½(t³ − t²) at t = ⅔, −7.41 m; the 5 × 5 sample finds −7.03 m.
  EXPECT_LT(t.min_elevation(), -7.0);
  EXPECT_GE(t.min_elevation(), -100.0 * 2.0 / 27.0 - 1e-9);
  EXPECT_LT(t.elevation(3.0 - 4.0 / 3.0, 3.0), t.min_elevation());
}

TEST(Terrain, RejectsMalformedGrids) {
  auto msg = [](ElevationGrid g) -> std::string {
    try {
      Terrain t(kFrame, std::move(g));
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no exception";
  };
  EXPECT_EQ(msg({1, 3, 0, 0, 1, 1, {1, 2, 3}}),
            "terrain grid needs at least 2 x 2 nodes, got 1 x 3");
  EXPECT_EQ(msg({2, 2, 0, 0, 1, 1, {1, 2, 3}}), "terrain grid has 3 values, expected nx * ny = 4");
  EXPECT_EQ(msg({2, 2, 0, 0, 0, 1, {1, 2, 3, 4}}),
            "terrain grid spacing must be positive and finite, origin finite");
  EXPECT_EQ(msg({2, 2, 0, 0, 1, 1, {1, 2, std::nan(""), 4}}),
            "terrain grid value at node (0, 1) is not finite");
}

TEST(Terrain, RegionIsTheFrameBoxInThePlanningFrame) {
  const Terrain t(LocalFrame(GeoBox{111.0, 113.0, 15.5, 17.5}, 111.12),
                  make_grid(2, 2, -5000, -5000, 10000, 10000, [](int, int) { return -1.0; }));
  const Rect r = t.region();
  EXPECT_NEAR(r.x_max, -r.x_min, 1e-9);
  EXPECT_NEAR(r.y_max - r.y_min, 2.0 * 111194.93 / 111.12, 0.01);
  EXPECT_NEAR(r.x_max - r.x_min, 2.0 * 111194.93 * std::cos(16.5 * M_PI / 180.0) / 111.12, 0.01);
}

TEST(Resample, SamplesExactlyTheSurfaceThePlannerSees) {
  const Terrain t = random_terrain(6);
  const Rect rect{-38.0, 1.5, 11.0, 27.0};
  const ElevationGrid r = resample(t, rect, 17, 9);
  ASSERT_EQ(r.nx, 17);
  ASSERT_EQ(r.ny, 9);
  EXPECT_EQ(r.x0, rect.x_min);
  EXPECT_EQ(r.y0, rect.y_min);
  EXPECT_EQ(r.at(16, 8), t.elevation(rect.x_max, rect.y_max));
  for (int j = 0; j < r.ny - 1; ++j) {
    for (int i = 0; i < r.nx - 1; ++i) {
      ASSERT_EQ(r.at(i, j), t.elevation(r.x0 + r.dx * i, r.y0 + r.dy * j));
    }
  }
  EXPECT_THROW(resample(t, rect, 1, 9), std::invalid_argument);
  EXPECT_THROW(resample(t, Rect{1, 0, 0, 1}, 4, 4), std::invalid_argument);
}

}  // namespace
}  // namespace auvplan::terrain
