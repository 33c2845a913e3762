// SPDX-License-Identifier: MIT
#include "core/geodesic.h"

#include <gtest/gtest.h>

#include <cmath>

namespace auvplan {
namespace {

// Published WGS84 geodesics: the first six of the 20 test cases in C. F. F. Karney's geodtest.c
// (GeographicLib, MIT/X11; drawn from his GeodTest.dat), lat1, lon1, lat2, lon2, azi1, s12.
struct Published {
  double lat1, lon1, lat2, lon2, azi1, s12;
};
constexpr Published kKarney[] = {
    {35.60777, -139.44815, -11.17491, -69.95921, 111.098748429560326, 8935244.5604818305},
    {55.52454, 106.05087, 77.03196, 197.18234, 22.020059880982801, 4105086.1713924406},
    {-21.97856, 142.59065, 41.84138, 98.56635, -32.44456876433189, 8394328.894657671},
    {-66.99028, 112.2363, -12.70631, 285.90344, 173.73491240878403, 11150344.2312080241},
    {-17.42761, 173.34268, -15.84784, 5.93557, -159.033557661192928, 16076603.1631180673},
    {32.84994, 48.28919, -56.28556, 202.29132, 150.492927788121982, 16727068.9438164461},
};

TEST(Geodesic, MatchesKarneysPublishedGeodesics) {
  for (const Published& c : kKarney) {
    const GeodesicInverse g = geodesic_inverse(c.lat1, c.lon1, c.lat2, c.lon2);
    EXPECT_NEAR(g.distance_m, c.s12, 1e-6 * c.s12) << c.lat1 << ", " << c.lon1;
    EXPECT_NEAR(g.azimuth1_deg, c.azi1, 1e-9);
    EXPECT_NEAR(geodesic_distance_m({c.lon1, c.lat1, 0.0}, {c.lon2, c.lat2, 0.0}), c.s12,
                1e-6 * c.s12);
  }
}

TEST(Geodesic, HandCheckedPairs) {
  // One degree of the equator is a · π/180 on WGS84; one degree of meridian at the equator is
  // 110,574.389 m (the meridian arc from 0° to 1°); JFK to CDG is 5,853,226 m (GeodSolve0).
  EXPECT_NEAR(geodesic_distance_m({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}), 6378137.0 * M_PI / 180.0,
              1e-6);
  EXPECT_NEAR(geodesic_distance_m({0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}), 110574.389, 0.001);
  EXPECT_NEAR(geodesic_distance_m({-73.8, 40.6, 0.0}, {2.55, 49.01666667, 0.0}), 5853226.0, 0.5);
  // Either longitude convention: across the antimeridian is short.
  EXPECT_NEAR(geodesic_distance_m({179.5, 0.0, 0.0}, {-179.5, 0.0, 0.0}), 6378137.0 * M_PI / 180.0,
              1e-6);
}

TEST(Geodesic, PathLengthAddsDepthChangePerLeg) {
  const GeoPoint path[] = {
      {0.0, 0.0, 0.0}, {0.0, 0.0, 300.0}, {1.0, 0.0, 300.0}, {1.0, 0.0, 700.0}};
  const double degree = 6378137.0 * M_PI / 180.0;
  EXPECT_NEAR(geodesic_path_length_m(path), 300.0 + degree + 400.0, 1e-6);
  const std::vector<double> along = geodesic_along_m(path);
  ASSERT_EQ(along.size(), 4u);
  EXPECT_EQ(along[0], 0.0);
  EXPECT_NEAR(along[1], 300.0, 1e-9);
  EXPECT_NEAR(along[2], 300.0 + degree, 1e-6);
  // A sloping leg is the hypotenuse of its geodesic and its depth change.
  const GeoPoint slope[] = {{0.0, 0.0, 0.0}, {1.0, 0.0, 1000.0}};
  EXPECT_NEAR(geodesic_path_length_m(slope), std::hypot(degree, 1000.0), 1e-6);
  EXPECT_EQ(geodesic_path_length_m(std::span<const GeoPoint>(path, 1)), 0.0);
}

}  // namespace
}  // namespace auvplan
