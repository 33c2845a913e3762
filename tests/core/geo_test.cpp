// SPDX-License-Identifier: MIT
#include "core/geo.h"

#include <gtest/gtest.h>

#include <cmath>

namespace auvplan {
namespace {

const GeoBox kParacel{111.0, 113.0, 15.5, 17.5};

TEST(LocalFrame, CentreIsOriginAndDepthIsMinusZ) {
  LocalFrame frame(kParacel);
  const auto p = frame.local_from_geo({112.0, 16.5, 300.0});
  EXPECT_DOUBLE_EQ(p.x, 0.0);
  EXPECT_DOUBLE_EQ(p.y, 0.0);
  EXPECT_DOUBLE_EQ(p.z, -300.0);
}

TEST(LocalFrame, OneDegreeOfLatitudeIsAbout111Km) {
  LocalFrame frame(kParacel);
  const auto a = frame.local_from_geo({112.0, 16.0, 0.0});
  const auto b = frame.local_from_geo({112.0, 17.0, 0.0});
  EXPECT_NEAR(b.y - a.y, 111195.0, 1.0);  // 6371.0088 km * pi / 180
  const auto c = frame.local_from_geo({113.0, 16.5, 0.0});
  EXPECT_NEAR(c.x, 111195.0 * std::cos(16.5 * M_PI / 180.0), 1.0);
}

TEST(LocalFrame, CompressionDividesHorizontalOnlyAndRoundTrips) {
  LocalFrame plain(kParacel), paper(kParacel, 111.12);
  const GeoPoint g{111.1, 17.07, 300.0};
  const auto a = plain.local_from_geo(g), b = paper.local_from_geo(g);
  EXPECT_NEAR(b.x * 111.12, a.x, 1e-6);
  EXPECT_NEAR(b.y * 111.12, a.y, 1e-6);
  EXPECT_DOUBLE_EQ(b.z, a.z);
  const auto back = paper.geo_from_local(b);
  EXPECT_NEAR(back.lon_deg, g.lon_deg, 1e-12);
  EXPECT_NEAR(back.lat_deg, g.lat_deg, 1e-12);
  EXPECT_DOUBLE_EQ(back.depth_m, g.depth_m);
}

TEST(LocalFrame, RejectsNonPositiveCompression) {
  EXPECT_THROW(LocalFrame(kParacel, 0.0), std::invalid_argument);
  EXPECT_THROW(LocalFrame(kParacel, -2.0), std::invalid_argument);
}

}  // namespace
}  // namespace auvplan
