// SPDX-License-Identifier: MIT
#include "core/geo_format.h"

#include <gtest/gtest.h>

namespace auvplan {
namespace {

TEST(GeoFormat, HemisphereLettersNotSigns) {
  EXPECT_EQ(format_lon(-175.0, 2), "175.00°W");
  EXPECT_EQ(format_lon(185.0, 1), "175.0°W");
  EXPECT_EQ(format_lon(112.5, 4), "112.5000°E");
  EXPECT_EQ(format_lat(-15.0, 1), "15.0°S");
  EXPECT_EQ(format_lat(17.07, 2), "17.07°N");
  EXPECT_EQ(format_lon(0.0, 1), "0.0°");
  EXPECT_EQ(format_lon(-180.0, 0), "180°");
  EXPECT_EQ(format_lat(-0.00001, 2), "0.00°");
  EXPECT_EQ(format_position(-157.35, 21.0), "(157.3500°W, 21.0000°N)");
}

TEST(GeoFormat, ShortFormKeepsEveryWrittenDecimal) {
  EXPECT_EQ(format_lon_short(-157.35), "157.35°W");  // not 157.3°W
  EXPECT_EQ(format_lon_short(112.123456), "112.123456°E");
  EXPECT_EQ(format_lat_short(20.0), "20°N");
  EXPECT_EQ(format_box(region_from_user(170.0, -170.0, -20.0, -10.0)),
            "170°E to 170°W, 20°S to 10°S");
}

TEST(GeoFormat, LandIsLand) {
  EXPECT_EQ(format_depth_range(53.0, 3069.0), "seabed 53 to 3069 m deep");
  EXPECT_EQ(format_depth_range(-255.1, 3000.0),
            "seabed down to 3000 m deep, land up to 255 m above sea level");
}

}  // namespace
}  // namespace auvplan
