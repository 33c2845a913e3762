// SPDX-License-Identifier: MIT
// The reader on the real ETOPO5 file from Debian's ferret-datasets (installed by scripts/setup.sh;
// these tests do not skip when it is missing: they fail with the install hint).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "core/error.h"
#include "terrain/geo_grid.h"
#include "terrain/load_terrain.h"
#include "terrain_fixture.h"

namespace auvplan::terrain {
namespace {

using ::testing::HasSubstr;

std::string input_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

constexpr auto kFileAxis = Etopo5Georeferencing::kFileAxis;

TEST(Etopo5, ShippedFixtureIsWhatTheReaderCutsFromTheDebianFileNow) {
  GridInfo info;
  const GeoGrid now = read_etopo5(testing::kFixtureRegion, &info, etopo5_path(), kFileAxis);
  const GeoGrid fixture =
      read_grid({.path = testing::data_dir() / "paracel_etopo5_cut.asc"}, testing::kFixtureRegion);
  ASSERT_EQ(now.nx, fixture.nx);
  ASSERT_EQ(now.ny, fixture.ny);
  EXPECT_EQ(now.nx, 40);  // 37 × 25 nodes of the region, a node of margin, the 0.0833341° drift
  EXPECT_EQ(now.ny, 27);
  EXPECT_NEAR(now.lon0_deg, fixture.lon0_deg, 1e-9);
  EXPECT_NEAR(now.lat0_deg, fixture.lat0_deg, 1e-9);
  EXPECT_NEAR(now.dlon_deg, fixture.dlon_deg, 1e-12);
  EXPECT_NEAR(now.dlat_deg, fixture.dlat_deg, 1e-12);
  EXPECT_EQ(now.z, fixture.z);
  EXPECT_EQ(info.raster_nx, 4320);
  EXPECT_EQ(info.raster_ny, 2161);
  EXPECT_EQ(info.first_column, 1324);
  EXPECT_FALSE(info.south_up);  // GDAL presents the bottom-up netCDF north-up
  EXPECT_THAT(info.description, HasSubstr("ETOPO5 (NOAA NGDC 1988), "));
  EXPECT_THAT(info.gdal_name, HasSubstr(":ROSE"));
}

TEST(Etopo5, FileAxisReadingUsesTheFilesOwnLongitudes) {
  const GeoGrid g = read_etopo5(testing::kFixtureRegion, nullptr, etopo5_path(), kFileAxis);
  EXPECT_NEAR(g.dlon_deg, 359.92 / 4319.0, 1e-12);  // ETOPO05_X runs 0 … 359.92 in 4320 steps
  EXPECT_NEAR(g.lon0_deg, 1324 * 359.92 / 4319.0, 1e-9);
  EXPECT_NEAR(g.dlat_deg, 1.0 / 12.0, 1e-12);
  EXPECT_NEAR(g.lat0_deg, 15.5 - 1.0 / 12.0, 1e-9);
}

// The default reading puts node i at exactly i/12 °E: the independent reference cut of
// ../shared/data (made on the true grid) has the same value at the same longitude and latitude
// for every one of its 37 × 25 nodes.
TEST(Etopo5, TrueGridMatchesTheReferenceCutNodeForNode) {
  GridInfo info;
  const GeoGrid g = read_etopo5(testing::kFixtureRegion, &info);
  EXPECT_DOUBLE_EQ(g.dlon_deg, 1.0 / 12.0);
  EXPECT_NEAR(g.lon0_deg, 1325.0 / 12.0, 1e-12);  // 110.5°E is column 1326; one node of margin
  EXPECT_EQ(info.first_column, 1325);
  EXPECT_EQ(g.nx, 39);  // 37 nodes of the region and a node of margin each side
  EXPECT_EQ(g.ny, 27);
  EXPECT_THAT(info.description, HasSubstr("on its 1/12° grid"));
  const GeoGrid ref =
      read_grid({.path = testing::data_dir() / "paracel_etopo5_5min.asc"}, testing::kFixtureRegion);
  ASSERT_EQ(ref.nx, 37);
  ASSERT_EQ(ref.ny, 25);
  for (int j = 0; j < ref.ny; ++j) {
    for (int i = 0; i < ref.nx; ++i) {
      const double fi = (ref.lon_deg(i) - g.lon0_deg) / g.dlon_deg;
      const double fj = (ref.lat_deg(j) - g.lat0_deg) / g.dlat_deg;
      const int gi = static_cast<int>(std::lround(fi)), gj = static_cast<int>(std::lround(fj));
      ASSERT_NEAR(fi, gi, 1e-6) << "node " << i << ", " << j << " is not on the true grid";
      ASSERT_NEAR(fj, gj, 1e-6);
      ASSERT_EQ(g.at(gi, gj), ref.at(i, j)) << ref.lon_deg(i) << "°E, " << ref.lat_deg(j) << "°N";
    }
  }
  // Known nodes (values from the reference file): its south-west corner, 110.5°E 15.5°N, and
  // the shoalest, 53 m near Woody Island.
  EXPECT_EQ(g.at(1, 1), ref.at(0, 0));
  double shoalest = -1e9;
  for (double z : ref.z) shoalest = std::max(shoalest, z);
  EXPECT_EQ(shoalest, -53.0);
}

TEST(Etopo5, TrueGridAcrossTheAntimeridianInEitherConvention) {
  GridInfo info;
  const GeoGrid a = read_etopo5(GeoBox{170.0, 190.0, -20.0, -10.0}, &info);
  EXPECT_FALSE(info.wrapped);  // 170–190°E lies inside the file's 0–360° columns
  const GeoGrid b = read_etopo5(region_from_user(170.0, -170.0, -20.0, -10.0));
  const GeoGrid c = read_etopo5(GeoBox{-190.0, -170.0, -20.0, -10.0});
  EXPECT_EQ(a.nx, 20 * 12 + 3);
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.z, c.z);
  EXPECT_NEAR(c.lon0_deg + 360.0, a.lon0_deg, 1e-9);
}

TEST(Etopo5, ParacelSeabedAsThePaperDescribesIt) {
  const Terrain t = load_terrain(Etopo5Source{.georeferencing = kFileAxis},
                                 GeoBox{111.0, 113.0, 15.5, 17.5}, 111.12);
  // The Paracel reef platforms rise above 300 m (the paper's obstacles); the basin is ~3 km deep.
  EXPECT_GT(t.max_elevation(), -300.0);
  EXPECT_LT(t.min_elevation(), -2500.0);
  // The grid's nodes are the file's: the surface passes through them in the planning frame.
  const GeoGrid g =
      read_etopo5(GeoBox{111.0, 113.0, 15.5, 17.5}, nullptr, etopo5_path(), kFileAxis);
  const LocalFrame& frame = t.frame();
  for (int j = 0; j < g.ny; j += 5) {
    for (int i = 0; i < g.nx; i += 5) {
      const LocalPoint p = frame.local_from_geo({g.lon_deg(i), g.lat_deg(j), 0.0});
      ASSERT_NEAR(t.elevation(p.x, p.y), g.at(i, j), 1e-6) << g.lon_deg(i) << ", " << g.lat_deg(j);
    }
  }
}

TEST(Etopo5, WesternHemisphereBoxEqualsTheSameBoxIn0To360) {
  const GeoGrid west = read_etopo5(GeoBox{-70.0, -60.0, 30.0, 40.0});
  const GeoGrid east = read_etopo5(GeoBox{290.0, 300.0, 30.0, 40.0});
  EXPECT_EQ(west.nx, east.nx);
  EXPECT_EQ(west.z, east.z);
  EXPECT_NEAR(west.lon0_deg + 360.0, east.lon0_deg, 1e-9);
  const auto aeqd = Projection::kAzimuthalEquidistant;
  const Terrain tw =
      load_terrain(Etopo5Source{}, LocalFrame({-70.0, -60.0, 30.0, 40.0}, 1.0, aeqd));
  const Terrain te =
      load_terrain(Etopo5Source{}, LocalFrame({290.0, 300.0, 30.0, 40.0}, 1.0, aeqd));
  EXPECT_NEAR(tw.elevation(12345.0, -6789.0), te.elevation(12345.0, -6789.0), 1e-6);
}

// In the azimuthal frame the seabed is carried once onto a regular x/y grid: each of its nodes
// holds the lon/lat grid's bicubic surface at that node's position, and the result stays within
// the data's own range.
TEST(Etopo5, ProjectedTerrainSamplesTheLonLatSurfaceAtItsNodes) {
  const GeoBox box{111.0, 113.0, 15.5, 17.5};
  const LocalFrame frame(box, 111.12, Projection::kAzimuthalEquidistant);
  GridInfo info;
  const Terrain t = load_terrain(Etopo5Source{}, frame, &info);
  EXPECT_TRUE(info.warnings.empty());  // 0.004 % scale error: nothing to say
  const GeoBox cover = frame.geo_bounds(frame.region_rect());
  const GeoGrid g =
      read_etopo5(box, nullptr, etopo5_path(), Etopo5Georeferencing::kTrueGrid, &cover);
  const BicubicSurface lonlat(ElevationGrid{.nx = g.nx,
                                            .ny = g.ny,
                                            .x0 = g.lon0_deg,
                                            .y0 = g.lat0_deg,
                                            .dx = g.dlon_deg,
                                            .dy = g.dlat_deg,
                                            .z = g.z});
  const ElevationGrid& fg = t.grid();
  EXPECT_LE(fg.x0, t.region().x_min);
  EXPECT_GE(fg.x_max(), t.region().x_max);
  // Inside the test's own cut by a few cells (the set-up's cut is wider, so the bicubic's edge
  // extrapolation differs at this cut's border).
  for (int j = 4; j < fg.ny - 4; j += 7) {
    for (int i = 4; i < fg.nx - 4; i += 7) {
      const GeoPoint p = frame.geo_from_local({fg.x0 + i * fg.dx, fg.y0 + j * fg.dy, 0.0});
      ASSERT_NEAR(fg.at(i, j), lonlat.elevation(p.lon_deg, p.lat_deg), 1e-6) << i << ", " << j;
    }
  }
  double lo = 0.0, hi = -1e9;
  for (double z : g.z) lo = std::min(lo, z), hi = std::max(hi, z);
  EXPECT_GT(t.min_elevation(), lo - 100.0);
  EXPECT_LT(t.max_elevation(), hi + 100.0);
}

TEST(Etopo5, BoxAcrossTheGreenwichSeamJoinsBothEnds) {
  GridInfo info;
  const GeoGrid seam = read_etopo5(GeoBox{-1.0, 1.0, 5.0, 6.0}, &info);  // Gulf of Guinea
  EXPECT_TRUE(info.wrapped);
  const GeoGrid west = read_etopo5(GeoBox{359.0, 359.9, 5.0, 6.0});
  const GeoGrid east = read_etopo5(GeoBox{0.0, 1.0, 5.0, 6.0});
  ASSERT_EQ(seam.ny, west.ny);
  // The western nodes are the raster's last columns, the eastern ones its first.
  const int w =
      static_cast<int>(std::lround((seam.lon0_deg + 360.0 - west.lon0_deg) / west.dlon_deg));
  ASSERT_GE(w, 0);
  EXPECT_NEAR(seam.lon0_deg + 360.0, west.lon_deg(w), 1e-9);
  for (int j = 0; j < seam.ny; ++j) EXPECT_EQ(seam.at(0, j), west.at(w, j));
  const int e0 = static_cast<int>(std::lround(-seam.lon0_deg / seam.dlon_deg)) + 1;  // first ≥ 0
  for (int j = 0; j < seam.ny; ++j) {
    EXPECT_EQ(
        seam.at(e0, j),
        east.at(static_cast<int>(std::lround((seam.lon_deg(e0) - east.lon0_deg) / east.dlon_deg)),
                j));
  }
}

TEST(Etopo5, VariableByNameOrImplicit) {
  const GeoBox box{111.0, 113.0, 15.5, 17.5};
  const GeoGrid named = read_grid({.path = etopo5_path(), .variable = "ROSE"}, box);
  const GeoGrid implicit = read_grid({.path = etopo5_path()}, box);
  EXPECT_EQ(named.z, implicit.z);
  const GeoGrid depth =
      read_grid({.path = etopo5_path(), .variable = "ROSE", .sign = ValueSign::kDepth}, box);
  ASSERT_EQ(depth.z.size(), named.z.size());
  for (std::size_t k = 0; k < depth.z.size(); ++k) EXPECT_EQ(depth.z[k], -named.z[k]);
  // A GDAL subdataset name works as the path, too.
  const GeoGrid gdal_name =
      read_grid({.path = "NETCDF:\"" + etopo5_path().string() + "\":ROSE"}, box);
  EXPECT_EQ(gdal_name.z, named.z);
}

TEST(Etopo5, ErrorsVerbatim) {
  const std::string path = etopo5_path().string();
  EXPECT_EQ(input_error([] {
              read_grid({.path = etopo5_path(), .variable = "DEPTH"}, GeoBox{111, 113, 15.5, 17.5});
            }),
            path + ": error: no variable 'DEPTH' in the file (variables: ROSE)");
  EXPECT_EQ(input_error([] {
              read_etopo5(GeoBox{111, 113, 15.5, 17.5}, nullptr, "/nonexistent/etopo5.cdf");
            }),
            "/nonexistent/etopo5.cdf: error: ETOPO5 not found: install Debian's ferret-datasets "
            "package (sudo apt-get install ferret-datasets; scripts/setup.sh installs it)");
  EXPECT_THROW(read_etopo5(GeoBox{111, 113, 15.5, 95.0}), std::invalid_argument);
}

}  // namespace
}  // namespace auvplan::terrain
