// SPDX-License-Identifier: MIT
#include "terrain/synthetic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "terrain/load_terrain.h"

namespace auvplan::terrain {
namespace {

const GeoBox kBox{111.0, 113.0, 15.5, 17.5};

std::string validate_message(const SyntheticSource& s) {
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "valid";
}

// Planning-frame position of fraction (u, v) of the region.
Eigen::Vector2d at_fraction(const Terrain& t, double u, double v) {
  const Rect r = t.region();
  return {r.x_min + u * (r.x_max - r.x_min), r.y_min + v * (r.y_max - r.y_min)};
}

TEST(Synthetic, SameSourceSameGridDifferentSeedDifferentGrid) {
  SyntheticSource s{.seed = 42, .roughness_m = 150.0, .random_seamounts = 3, .resolution = 33};
  const LocalFrame frame(kBox, 111.12);
  const ElevationGrid a = synthetic_grid(s, frame);
  const ElevationGrid b = synthetic_grid(s, frame);
  EXPECT_EQ(a.z, b.z);
  s.seed = 43;
  EXPECT_NE(synthetic_grid(s, frame).z, a.z);
}

TEST(Synthetic, PinnedValuesGuardCrossPlatformDeterminism) {
  // Recorded from this implementation; a change here changes every synthetic scenario's results.
  const SyntheticSource s{.seed = 7, .roughness_m = 120.0, .random_seamounts = 2, .resolution = 9};
  const ElevationGrid g = synthetic_grid(s, LocalFrame(kBox));
  EXPECT_DOUBLE_EQ(g.at(1, 1), -1455.7463487810471);
  EXPECT_DOUBLE_EQ(g.at(5, 5), -1508.5416941663675);
  EXPECT_DOUBLE_EQ(g.at(9, 3), -1499.3350141925976);
}

TEST(Synthetic, FlatWithoutNoiseOrFeatures) {
  const SyntheticSource s{.base_depth_m = 800.0, .roughness_m = 0.0, .resolution = 5};
  const ElevationGrid g = synthetic_grid(s, LocalFrame(kBox));
  for (double z : g.z) EXPECT_EQ(z, -800.0);
}

TEST(Synthetic, NoiseStaysWithinRoughness) {
  const SyntheticSource s{.seed = 9, .base_depth_m = 1000.0, .roughness_m = 50.0, .resolution = 65};
  const ElevationGrid g = synthetic_grid(s, LocalFrame(kBox));
  double lo = 0.0, hi = -1e9;
  for (double z : g.z) {
    ASSERT_LE(std::fabs(z + 1000.0), 50.0);
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  EXPECT_GT(hi - lo, 20.0);  // and it is really there
}

TEST(Synthetic, GridSpansTheRegionWithOneNodeOfMargin) {
  const SyntheticSource s{.resolution = 17};
  const Terrain t = load_terrain(s, kBox, 111.12);
  const ElevationGrid& g = t.grid();
  const Rect r = t.region();
  EXPECT_EQ(g.nx, 19);
  EXPECT_EQ(g.ny, 19);
  EXPECT_NEAR(g.x0 + g.dx, r.x_min, 1e-9);
  EXPECT_NEAR(g.x0 + 17 * g.dx, r.x_max, 1e-9);
  EXPECT_NEAR(g.y0 + g.dy, r.y_min, 1e-9);
  EXPECT_NEAR(g.y0 + 17 * g.dy, r.y_max, 1e-9);
}

TEST(Synthetic, SeamountRidgeAndCanyonHaveTheirDocumentedProfiles) {
  using Kind = SyntheticFeature::Kind;
  SyntheticSource s{.base_depth_m = 2000.0, .roughness_m = 0.0, .resolution = 129};
  s.features = {{.kind = Kind::kSeamount, .u = 0.25, .v = 0.5, .height_m = 1500.0, .width = 0.05},
                {.kind = Kind::kRidge,
                 .u = 0.75,
                 .v = 0.1,
                 .u2 = 0.75,
                 .v2 = 0.9,
                 .height_m = 1000.0,
                 .width = 0.03},
                {.kind = Kind::kCanyon,
                 .u = 0.1,
                 .v = 0.9,
                 .u2 = 0.5,
                 .v2 = 0.9,
                 .height_m = 500.0,
                 .width = 0.02}};
  const Terrain t = load_terrain(s, kBox, 1.0);
  auto z = [&](double u, double v) {
    const Eigen::Vector2d p = at_fraction(t, u, v);
    return t.elevation(p.x(), p.y());
  };
  EXPECT_NEAR(z(0.25, 0.5), -500.0, 1.0);   // summit: base + height
  EXPECT_NEAR(z(0.75, 0.5), -1000.0, 1.0);  // ridge crest, anywhere along it
  EXPECT_NEAR(z(0.75, 0.3), -1000.0, 1.0);
  EXPECT_NEAR(z(0.3, 0.9), -2500.0, 1.0);  // canyon floor
  EXPECT_NEAR(z(0.5, 0.3), -2000.0, 1.0);  // far from everything
  // Half height at the half-width: 0.05 of the diagonal, measured in true metres.
  const Rect r = t.region();
  const double diagonal = std::hypot(r.x_max - r.x_min, r.y_max - r.y_min);
  const Eigen::Vector2d c = at_fraction(t, 0.25, 0.5);
  EXPECT_NEAR(t.elevation(c.x(), c.y() + 0.05 * diagonal), -2000.0 + 750.0, 5.0);
  EXPECT_NEAR(t.elevation(c.x() + 0.05 * diagonal, c.y()), -2000.0 + 750.0, 5.0);
}

TEST(Synthetic, SameSeabedAtAnyCompression) {
  const SyntheticSource s{.seed = 3, .random_seamounts = 4, .resolution = 33};
  const Terrain a = load_terrain(s, kBox, 1.0);
  const Terrain b = load_terrain(s, kBox, 111.12);
  ASSERT_EQ(a.grid().z.size(), b.grid().z.size());
  for (std::size_t k = 0; k < a.grid().z.size(); ++k) {
    ASSERT_NEAR(a.grid().z[k], b.grid().z[k], 1e-9);  // the same up to rounding of the distances
  }
  EXPECT_NEAR(b.grid().dx * 111.12, a.grid().dx, 1e-9);
}

TEST(Synthetic, RandomSeamountsRiseAboveTheBase) {
  const SyntheticSource s{.seed = 11,
                          .base_depth_m = 3000.0,
                          .roughness_m = 0.0,
                          .random_seamounts = 5,
                          .resolution = 65};
  const Terrain t = load_terrain(s, kBox, 1.0);
  EXPECT_GT(t.max_elevation(), -3000.0 + 0.2 * 3000.0 - 1.0);
  EXPECT_GE(t.min_elevation(), -3000.0 - 1e-6);
}

TEST(Synthetic, ValidateNamesFieldRuleAndValue) {
  EXPECT_EQ(validate_message(SyntheticSource{}), "valid");
  EXPECT_EQ(validate_message({.base_depth_m = -3.0}), "synthetic.base_depth_m must be > 0, got -3");
  EXPECT_EQ(validate_message({.roughness_m = -1.5}),
            "synthetic.roughness_m must be >= 0, got -1.5");
  EXPECT_EQ(validate_message({.random_seamounts = -2}),
            "synthetic.random_seamounts must be in [0, 10000], got -2");
  EXPECT_EQ(validate_message({.resolution = 1}),
            "synthetic.resolution must be in [2, 8193], got 1");
  SyntheticSource s;
  s.features.push_back({});
  s.features.push_back({.width = 0.0});
  EXPECT_EQ(validate_message(s), "synthetic.features[1].width must be > 0, got 0");
  s.features[1] = {.u2 = std::nan("")};
  EXPECT_EQ(validate_message(s), "synthetic.features[1].u2 must be a finite number, got nan");
  EXPECT_THROW(load_terrain(SyntheticSource{.resolution = 0}, kBox, 1.0), std::invalid_argument);
}

TEST(Synthetic, KindIds) {
  EXPECT_STREQ(to_string(SyntheticFeature::Kind::kSeamount), "seamount");
  EXPECT_STREQ(to_string(SyntheticFeature::Kind::kRidge), "ridge");
  EXPECT_STREQ(to_string(SyntheticFeature::Kind::kCanyon), "canyon");
}

}  // namespace
}  // namespace auvplan::terrain
