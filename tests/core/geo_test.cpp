// SPDX-License-Identifier: MIT
#include "core/geo.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/frame_check.h"
#include "core/geodesic.h"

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

TEST(GeoBox, WrapLonKeepsTheBoxConventionAndLeavesItsOwnValuesAlone) {
  const GeoBox pacific = region_from_user(170.0, -170.0, -20.0, -10.0);
  EXPECT_EQ(pacific.lon_min_deg, 170.0);
  EXPECT_EQ(pacific.lon_max_deg, 190.0);
  EXPECT_EQ(pacific.wrap_lon(-175.0), 185.0);
  EXPECT_EQ(pacific.wrap_lon(175.25), 175.25);
  EXPECT_TRUE(pacific.contains(-175.0, -15.0));
  EXPECT_TRUE(pacific.contains(185.0, -15.0));
  EXPECT_FALSE(pacific.contains(-160.0, -15.0));
  const GeoBox hawaii{-157.5, -155.8, 20.3, 21.4};
  EXPECT_TRUE(hawaii.contains(202.65, 21.0));  // 157.35°W written 0–360
  EXPECT_EQ(hawaii.wrap_lon(-157.35), -157.35);
  // A box written the ordinary way is not touched.
  const GeoBox plain = region_from_user(111.0, 113.0, 15.5, 17.5);
  EXPECT_EQ(plain.lon_max_deg, 113.0);
}

TEST(Antimeridian, LongitudesNormalisedAndLinesCutAt180) {
  EXPECT_EQ(normalized_lon(185.0), -175.0);
  EXPECT_EQ(normalized_lon(-157.35), -157.35);
  EXPECT_EQ(normalized_lon(180.0), 180.0);
  EXPECT_EQ(normalized_lon(-540.0), -180.0);
  const GeoPoint path[] = {
      {179.0, 10.0, 100.0}, {179.5, 11.0, 200.0}, {180.5, 12.0, 400.0}, {181.0, 12.0, 400.0}};
  const auto pieces = split_at_antimeridian(path);
  ASSERT_EQ(pieces.size(), 2u);
  ASSERT_EQ(pieces[0].size(), 3u);
  EXPECT_EQ(pieces[0][2].lon_deg, 180.0);
  EXPECT_DOUBLE_EQ(pieces[0][2].lat_deg, 11.5);  // halfway along the 179.5–180.5 leg
  EXPECT_DOUBLE_EQ(pieces[0][2].depth_m, 300.0);
  ASSERT_EQ(pieces[1].size(), 3u);
  EXPECT_EQ(pieces[1][0].lon_deg, -180.0);
  EXPECT_DOUBLE_EQ(pieces[1][0].lat_deg, 11.5);
  EXPECT_DOUBLE_EQ(pieces[1][1].lon_deg, -179.5);
  EXPECT_DOUBLE_EQ(pieces[1][2].lon_deg, -179.0);
  // Westward across, in the −180 convention.
  const GeoPoint west[] = {{-179.0, 0.0, 0.0}, {179.0, 2.0, 0.0}};
  const auto w = split_at_antimeridian(west);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].back().lon_deg, -180.0);
  EXPECT_DOUBLE_EQ(w[0].back().lat_deg, 1.0);
  EXPECT_EQ(w[1].front().lon_deg, 180.0);
  // A path that does not cross stays one piece; an empty one is one empty piece.
  const GeoPoint paracel[] = {{111.1, 17.07, 300.0}, {112.5, 16.69, 300.0}};
  EXPECT_EQ(split_at_antimeridian(paracel).size(), 1u);
  EXPECT_EQ(split_at_antimeridian({}).size(), 1u);
  EXPECT_TRUE(split_at_antimeridian({})[0].empty());
}

TEST(LocalFrame, EquirectangularRectangleIsTheCornersImages) {
  LocalFrame frame(kParacel, 111.12);
  const auto sw = frame.local_from_geo({111.0, 15.5, 0.0});
  const auto ne = frame.local_from_geo({113.0, 17.5, 0.0});
  const PlaneRect r = frame.region_rect();
  EXPECT_EQ(r.x_min, sw.x);
  EXPECT_EQ(r.x_max, ne.x);
  EXPECT_EQ(r.y_min, sw.y);
  EXPECT_EQ(r.y_max, ne.y);
  EXPECT_TRUE(frame.axis_aligned());
}

TEST(LocalFrame, AzimuthalEquidistantDistancesFromTheCentreAreGeodesic) {
  const GeoBox box{150.0, 210.0, 30.0, 50.0};  // 60° of the North Pacific, across 180°
  const LocalFrame frame(box, 1.0, Projection::kAzimuthalEquidistant);
  EXPECT_FALSE(frame.axis_aligned());
  const GeoPoint centre{180.0, 40.0, 0.0};
  const LocalPoint o = frame.local_from_geo(centre);
  EXPECT_NEAR(o.x, 0.0, 1e-6);
  EXPECT_NEAR(o.y, 0.0, 1e-6);
  for (const GeoPoint g : {GeoPoint{155.0, 32.0, 0.0}, GeoPoint{-155.0, 48.0, 0.0},
                           GeoPoint{200.0, 31.0, 0.0}, GeoPoint{180.0, 50.0, 0.0}}) {
    const LocalPoint p = frame.local_from_geo(g);
    const GeodesicInverse inv = geodesic_inverse(40.0, 180.0, g.lat_deg, g.lon_deg);
    EXPECT_NEAR(std::hypot(p.x, p.y), inv.distance_m, 1e-6 * inv.distance_m);
    // x east, y north: the bearing from the centre is the geodesic's.
    EXPECT_NEAR(std::atan2(p.x, p.y) * 180.0 / M_PI, inv.azimuth1_deg, 1e-6);
  }
}

TEST(LocalFrame, AzimuthalEquidistantRoundTripsInTheRegionsConvention) {
  const LocalFrame frame(region_from_user(170.0, -170.0, -20.0, -10.0), 111.12,
                         Projection::kAzimuthalEquidistant);
  for (const GeoPoint g : {GeoPoint{-175.0, -15.0, 300.0}, GeoPoint{172.5, -19.0, 10.0}}) {
    const GeoPoint back = frame.geo_from_local(frame.local_from_geo(g));
    EXPECT_NEAR(back.lon_deg, frame.box().wrap_lon(g.lon_deg), 1e-9);
    EXPECT_NEAR(back.lat_deg, g.lat_deg, 1e-9);
    EXPECT_EQ(back.depth_m, g.depth_m);
  }
  // Both conventions give the same point; east of 180° is east (x > 0).
  const LocalPoint a = frame.local_from_geo({-175.0, -15.0, 0.0});
  const LocalPoint b = frame.local_from_geo({185.0, -15.0, 0.0});
  EXPECT_EQ(a.x, b.x);
  EXPECT_GT(a.x, 0.0);
  // The bulk conversion is the same as one point at a time.
  const std::vector<LocalPoint> pts = {a, {0.0, 0.0, -5.0}};
  const std::vector<GeoPoint> bulk = frame.geo_from_local(pts);
  EXPECT_NEAR(bulk[0].lon_deg, 185.0, 1e-9);
  EXPECT_EQ(bulk[1].lon_deg, frame.geo_from_local(pts[1]).lon_deg);
  EXPECT_EQ(bulk[1].depth_m, 5.0);
}

TEST(LocalFrame, RegionRectangleHoldsTheWholeRegion) {
  const LocalFrame frame(GeoBox{150.0, 210.0, 30.0, 50.0}, 1.0, Projection::kAzimuthalEquidistant);
  const PlaneRect r = frame.region_rect();
  for (double lon = 150.0; lon <= 210.0; lon += 2.5) {
    for (double lat = 30.0; lat <= 50.0; lat += 2.5) {
      const LocalPoint p = frame.local_from_geo({lon, lat, 0.0});
      EXPECT_GE(p.x, r.x_min - 1.0);
      EXPECT_LE(p.x, r.x_max + 1.0);
      EXPECT_GE(p.y, r.y_min - 1.0);
      EXPECT_LE(p.y, r.y_max + 1.0);
    }
  }
  // Its geographic bounds reach beyond the box's corners (parallels curve in the frame).
  const GeoBox b = frame.geo_bounds(r);
  EXPECT_LT(b.lat_min_deg, 30.0);
  EXPECT_GT(b.lat_max_deg, 50.0);
  EXPECT_LE(b.lon_min_deg, 150.0);
  EXPECT_GE(b.lon_max_deg, 210.0);
}

TEST(LocalFrame, ScaleErrorOfThePaperFrameAndOfTheAzimuthalOne) {
  // The paper's equirectangular frame over its 2° × 2° is 0.63 % off the ellipsoid along the
  // southern parallel: cos 16.5° / cos 15.5° times the sphere's radius over the ellipsoid's
  // prime-vertical radius there, 0.99502 × 0.99864.
  const ScaleError paper = LocalFrame(kParacel, 111.12).scale_error();
  EXPECT_NEAR(paper.worst, 0.00634, 0.00002);
  EXPECT_EQ(paper.lat_deg, 15.5);
  const ScaleError aeqd =
      LocalFrame(kParacel, 111.12, Projection::kAzimuthalEquidistant).scale_error();
  EXPECT_LT(aeqd.worst, 0.0001);
  EXPECT_GT(aeqd.worst, 0.0);
}

TEST(FrameCheck, AdmitsAnOceanBasinTransitAndRefusesAHemisphere) {
  // 5,000 km across the North Pacific (155°E to 145°W, 33–47°N): a few percent, admitted.
  const FrameCheck basin = check_frame(LocalFrame(region_from_user(155.0, -145.0, 33.0, 47.0), 1.0,
                                                  Projection::kAzimuthalEquidistant));
  EXPECT_GT(basin.error.worst, kScaleErrorWarn);
  EXPECT_LT(basin.error.worst, kScaleErrorLimit);
  EXPECT_TRUE(basin.refusal.empty());
  EXPECT_EQ(
      basin.warning.rfind("the azimuthal_equidistant planning frame's scale error reaches ", 0),
      0u);
  // The 170° × 120° Pacific box: refused, with what to do.
  const FrameCheck pacific = check_frame(
      LocalFrame(GeoBox{120.0, 290.0, -40.0, 80.0}, 1.0, Projection::kAzimuthalEquidistant));
  EXPECT_GT(pacific.error.worst, kScaleErrorLimit);
  EXPECT_NE(pacific.refusal.find("split the region into smaller ones"), std::string::npos);
  EXPECT_EQ(pacific.refusal.rfind("too large for one planning frame: ", 0), 0u);
  // The legacy frame over 10° at 35°N is 7 % off east–west: refused as well.
  EXPECT_FALSE(check_frame(LocalFrame(GeoBox{-70.0, -60.0, 30.0, 40.0})).refusal.empty());
  // The paper's frame is admitted with a warning; the azimuthal one over the same 2° passes
  // silently.
  const FrameCheck paper = check_frame(LocalFrame(kParacel, 111.12));
  EXPECT_EQ(paper.warning,
            "the equirectangular planning frame's scale error reaches 0.63 % at (112.0000°E, "
            "15.5000°N) (above 0.5 %): lengths the planner compares are off by up to that much; "
            "reported lengths are geodesic");
  EXPECT_TRUE(paper.refusal.empty());
  const FrameCheck aeqd =
      check_frame(LocalFrame(kParacel, 111.12, Projection::kAzimuthalEquidistant));
  EXPECT_TRUE(aeqd.warning.empty());
  EXPECT_TRUE(aeqd.refusal.empty());
}

}  // namespace
}  // namespace auvplan
