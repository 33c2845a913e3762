// SPDX-License-Identifier: MIT
#include "planning/path_geo.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/geodesic.h"

namespace auvplan::planning {
namespace {

TEST(GeoPath, EndpointsAreTheUsersAndTheRestFollowsTheRegionsConvention) {
  const LocalFrame frame(region_from_user(170.0, -170.0, 30.0, 40.0), 1.0,
                         Projection::kAzimuthalEquidistant);
  const GeoPoint start{175.0, 35.0, 100.0}, goal{-175.0, 35.5, 200.0};
  const std::vector<LocalPoint> path = {
      frame.local_from_geo(start), frame.local_from_geo({179.5, 35.2, 150.0}),
      frame.local_from_geo({180.5, 35.3, 150.0}), frame.local_from_geo(goal)};
  const std::vector<GeoPoint> geo = geo_path(frame, path, start, goal);
  ASSERT_EQ(geo.size(), 4u);
  EXPECT_EQ(geo[0].lon_deg, 175.0);
  EXPECT_EQ(geo[0].depth_m, 100.0);
  EXPECT_NEAR(geo[1].lon_deg, 179.5, 1e-9);
  EXPECT_NEAR(geo[2].lon_deg, 180.5, 1e-9);  // continuous across 180°, not −179.5
  EXPECT_EQ(geo[3].lon_deg, 185.0);          // −175 written, 185 in the region's convention
  EXPECT_EQ(geo[3].lat_deg, 35.5);
}

TEST(GeoPath, RealLengthIsGeodesicAndTheFrameAgreesWithinItsScaleError) {
  const LocalFrame frame(GeoBox{150.0, 210.0, 30.0, 50.0}, 111.12,
                         Projection::kAzimuthalEquidistant);
  std::vector<LocalPoint> path;
  for (int k = 0; k <= 30; ++k) {
    path.push_back(frame.local_from_geo({155.0 + 50.0 * k / 30.0, 38.0 + 4.0 * k / 30.0, 500.0}));
  }
  const std::vector<GeoPoint> geo =
      geo_path(frame, path, {155.0, 38.0, 500.0}, {205.0, 42.0, 500.0});
  const double real = real_length_km(geo);
  EXPECT_DOUBLE_EQ(real, geodesic_path_length_m(geo) / 1000.0);
  const double frame_km = frame_length_km(path, 111.12);
  EXPECT_NEAR(frame_km / real - 1.0, 0.0, frame.scale_error().worst);
  const std::vector<double> along = real_along_km(geo);
  EXPECT_EQ(along.front(), 0.0);
  EXPECT_DOUBLE_EQ(along.back(), real);
}

}  // namespace
}  // namespace auvplan::planning
