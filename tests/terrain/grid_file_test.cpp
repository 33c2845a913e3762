// SPDX-License-Identifier: MIT
// The GDAL reader on small rasters written by the tests themselves (GeoTIFF, netCDF, ESRI ASCII),
// and the shipped ETOPO5 cut against the independent reference cut.
#include <fmt/format.h>
#include <gdal_priv.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/memory_budget.h"
#include "terrain/geo_grid.h"
#include "terrain/load_terrain.h"
#include "terrain_fixture.h"

namespace auvplan::terrain {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            (std::string("auvplan_terrain_") + info->test_suite_name() + "_" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

struct Raster {
  int width = 0, height = 0;
  double gt[6] = {0, 1, 0, 0, 0, -1};
  std::optional<double> nodata{};
  int epsg = 0;                                           // 0: no CRS
  std::function<double(double lon, double lat)> value{};  // at pixel centres
  std::vector<std::pair<int, int>> holes{};               // (column, row) set to nodata
};

// Writes `r` with GDAL (driver "GTiff", or "netCDF" with one variable per band_count).
void write_raster(const fs::path& path, const Raster& r, const char* driver = "GTiff",
                  int band_count = 1) {
  GDALAllRegister();
  GDALDriver* drv =
      GetGDALDriverManager()->GetDriverByName(driver == std::string("netCDF") ? "MEM" : driver);
  ASSERT_NE(drv, nullptr);
  GDALDataset* ds = drv->Create(driver == std::string("netCDF") ? "" : path.c_str(), r.width,
                                r.height, band_count, GDT_Float64, nullptr);
  ASSERT_NE(ds, nullptr);
  double gt[6];
  std::copy(r.gt, r.gt + 6, gt);
  ds->SetGeoTransform(gt);
  if (r.epsg != 0) {
    OGRSpatialReference srs;
    srs.importFromEPSG(r.epsg);
    ds->SetSpatialRef(&srs);
  }
  std::vector<double> buf(static_cast<std::size_t>(r.width) * r.height);
  for (int b = 1; b <= band_count; ++b) {
    for (int row = 0; row < r.height; ++row) {
      for (int col = 0; col < r.width; ++col) {
        const double lon = r.gt[0] + (col + 0.5) * r.gt[1];
        const double lat = r.gt[3] + (row + 0.5) * r.gt[5];
        buf[static_cast<std::size_t>(row) * r.width + col] = r.value(lon, lat) * b;
      }
    }
    for (auto [col, row] : r.holes) buf[static_cast<std::size_t>(row) * r.width + col] = *r.nodata;
    GDALRasterBand* band = ds->GetRasterBand(b);
    if (r.nodata) band->SetNoDataValue(*r.nodata);
    ASSERT_EQ(band->RasterIO(GF_Write, 0, 0, r.width, r.height, buf.data(), r.width, r.height,
                             GDT_Float64, 0, 0, nullptr),
              CE_None);
  }
  if (driver == std::string("netCDF")) {
    GDALDriver* nc = GetGDALDriverManager()->GetDriverByName("netCDF");
    ASSERT_NE(nc, nullptr);
    GDALDataset* out = nc->CreateCopy(path.c_str(), ds, FALSE, nullptr, nullptr, nullptr);
    ASSERT_NE(out, nullptr);
    GDALClose(out);
  }
  GDALClose(ds);
}

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

std::string input_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

// A value that tells where it was sampled: checks orientation and georeferencing at once.
// Linear, and within the physical range of elevations (±12,000 m) for any longitude in [-360, 360].
double probe(double lon, double lat) { return 10.0 * lon + lat / 100.0; }

Raster north_up_10x8() {
  Raster r{.width = 10, .height = 8, .gt = {100.0, 0.5, 0.0, 24.0, 0.0, -0.5}, .value = probe};
  return r;
}

void expect_probe_values(const GeoGrid& g, double lon_offset = 0.0) {
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      ASSERT_NEAR(g.at(i, j), probe(g.lon_deg(i) + lon_offset, g.lat_deg(j)), 1e-6)
          << "node " << i << ", " << j;
    }
  }
}

TEST(GridFile, CutsTheRegionWithOneNodeOfMarginAndSouthRowFirst) {
  TempDir dir;
  write_raster(dir / "a.tif", north_up_10x8());  // nodes at 100.25 … 104.75, 20.25 … 23.75
  GridInfo info;
  const GeoGrid g = read_grid({.path = dir / "a.tif"}, GeoBox{101.0, 102.5, 21.0, 22.0}, &info);
  EXPECT_EQ(g.nx, 7);  // 100.75 … 103.75: one node beyond 101.0 and 102.5
  EXPECT_EQ(g.ny, 6);  // 20.25 … 22.75
  EXPECT_DOUBLE_EQ(g.lon0_deg, 100.25);
  EXPECT_DOUBLE_EQ(g.lat0_deg, 20.25);
  EXPECT_DOUBLE_EQ(g.dlon_deg, 0.5);
  EXPECT_DOUBLE_EQ(g.dlat_deg, 0.5);
  expect_probe_values(g);
  EXPECT_FALSE(info.south_up);
  EXPECT_FALSE(info.wrapped);
  EXPECT_EQ(info.raster_nx, 10);
  EXPECT_EQ(info.first_column, 0);
  EXPECT_EQ(info.first_row, 2);
}

TEST(GridFile, RegionOnNodesGetsAFullNodeOfMargin) {
  TempDir dir;
  write_raster(dir / "a.tif", north_up_10x8());
  const GeoGrid g = read_grid({.path = dir / "a.tif"}, GeoBox{101.25, 102.25, 21.25, 22.25});
  EXPECT_DOUBLE_EQ(g.lon_deg(0), 100.75);
  EXPECT_DOUBLE_EQ(g.lon_deg(g.nx - 1), 102.75);
  EXPECT_DOUBLE_EQ(g.lat_deg(0), 20.75);
  EXPECT_DOUBLE_EQ(g.lat_deg(g.ny - 1), 22.75);
}

TEST(GridFile, MarginIsClampedWhereTheRasterEnds) {
  TempDir dir;
  write_raster(dir / "a.tif", north_up_10x8());
  // The whole pixel-corner extent is coverage; the outer half cells are beyond the last nodes.
  const GeoGrid g = read_grid({.path = dir / "a.tif"}, GeoBox{100.0, 105.0, 20.0, 24.0});
  EXPECT_EQ(g.nx, 10);
  EXPECT_EQ(g.ny, 8);
  expect_probe_values(g);
}

TEST(GridFile, SouthUpRasterReadsLikeNorthUp) {
  TempDir dir;
  Raster south = north_up_10x8();
  south.gt[3] = 20.0;
  south.gt[5] = 0.5;
  write_raster(dir / "north.tif", north_up_10x8());
  write_raster(dir / "south.tif", south);
  const GeoBox box{101.0, 102.5, 21.0, 22.0};
  GridInfo info;
  const GeoGrid s = read_grid({.path = dir / "south.tif"}, box, &info);
  const GeoGrid n = read_grid({.path = dir / "north.tif"}, box);
  EXPECT_TRUE(info.south_up);
  EXPECT_EQ(s.z, n.z);
  EXPECT_DOUBLE_EQ(s.lat0_deg, n.lat0_deg);
  expect_probe_values(s);
}

TEST(GridFile, NetcdfVariablesAreSelectableAndUnknownOnesListed) {
  TempDir dir;
  write_raster(dir / "two.nc", north_up_10x8(), "netCDF", 2);  // variables Band1, Band2 = 2 × Band1
  const GeoBox box{101.0, 102.5, 21.0, 22.0};
  const GeoGrid b1 = read_grid({.path = dir / "two.nc", .variable = "Band1"}, box);
  const GeoGrid b2 = read_grid({.path = dir / "two.nc", .variable = "Band2"}, box);
  expect_probe_values(b1);  // GDAL writes netCDF bottom-up; it reads back north-up
  ASSERT_EQ(b1.z.size(), b2.z.size());
  for (std::size_t k = 0; k < b1.z.size(); ++k) EXPECT_DOUBLE_EQ(b2.z[k], 2.0 * b1.z[k]);
  const std::string path = (dir / "two.nc").string();
  EXPECT_EQ(input_error([&] { read_grid({.path = dir / "two.nc", .variable = "depth"}, box); }),
            path + ": error: no variable 'depth' in the file (variables: Band1, Band2)");
  EXPECT_EQ(input_error([&] { read_grid({.path = dir / "two.nc"}, box); }),
            path + ": error: the file holds several variables; name one (variables: Band1, Band2)");
}

TEST(GridFile, AsciiGridCornerAndCentreRegistrationGiveTheSameNodes) {
  TempDir dir;
  const std::string rows = "1 2 3 4\n5 6 7 8\n9 10 11 12\n";
  write_text(dir / "corner.asc",
             "ncols 4\nnrows 3\nxllcorner 10\nyllcorner 20\ncellsize 0.5\n" + rows);
  write_text(dir / "centre.asc",
             "ncols 4\nnrows 3\nxllcenter 10.25\nyllcenter 20.25\ncellsize 0.5\n" + rows);
  const GeoBox box{10.0, 12.0, 20.0, 21.5};
  const GeoGrid a = read_grid({.path = dir / "corner.asc"}, box);
  const GeoGrid b = read_grid({.path = dir / "centre.asc"}, box);
  EXPECT_DOUBLE_EQ(a.lon0_deg, 10.25);
  EXPECT_DOUBLE_EQ(b.lon0_deg, 10.25);
  EXPECT_DOUBLE_EQ(a.lat0_deg, 20.25);
  EXPECT_DOUBLE_EQ(b.lat0_deg, 20.25);
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.z, (std::vector<double>{9, 10, 11, 12, 5, 6, 7, 8, 1, 2, 3, 4}));  // south row first
}

TEST(GridFile, DepthSignIsNegated) {
  TempDir dir;
  write_text(dir / "d.asc",
             "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n"
             "100 200\n300 400\n");
  const GeoBox box{0.0, 2.0, 0.0, 2.0};
  const GeoGrid up = read_grid({.path = dir / "d.asc"}, box);
  const GeoGrid down = read_grid({.path = dir / "d.asc", .sign = ValueSign::kDepth}, box);
  EXPECT_EQ(up.z, (std::vector<double>{300, 400, 100, 200}));
  EXPECT_EQ(down.z, (std::vector<double>{-300, -400, -100, -200}));
}

TEST(GridFile, NodataIsRejectedWithWhereAndHowMany) {
  TempDir dir;
  Raster r = north_up_10x8();
  r.nodata = -32768.0;
  r.holes = {{3, 4}, {4, 4}};  // nodes (101.75, 21.75) and (102.25, 21.75)
  write_raster(dir / "h.tif", r);
  const std::string path = (dir / "h.tif").string();
  EXPECT_EQ(input_error([&] {
              read_grid({.path = dir / "h.tif"}, GeoBox{101, 102.5, 21, 22});
            }),
            path +
                ": error: no data at 2 of 42 nodes of the region cut (7 x 6 nodes around the "
                "region, nodata value -32768), first at lon 101.75, lat 21.75; choose another "
                "region, or set bathymetry.nodata: fill in the scenario to fill them from their "
                "neighbours");
  // A region whose cut, margin included, avoids the holes reads fine.
  EXPECT_NO_THROW(read_grid({.path = dir / "h.tif"}, GeoBox{103.5, 104.5, 20.5, 23.5}));
}

TEST(GridFile, NodataFillAveragesTheNeighbours) {
  TempDir dir;
  Raster r = north_up_10x8();
  r.nodata = -32768.0;
  r.holes = {{3, 4}};
  write_raster(dir / "h.tif", r);
  GridInfo info;
  const GeoGrid g = read_grid({.path = dir / "h.tif", .nodata = NodataPolicy::kFill},
                              GeoBox{101, 102.5, 21, 22}, &info);
  EXPECT_EQ(info.filled_nodes, 1);
  EXPECT_EQ(info.warnings, std::vector<std::string>{
                               (dir / "h.tif").string() +
                               ": warning: filled 1 of 42 nodes of the region cut that had no "
                               "data from their neighbours, first at lon 101.75, lat 21.75"});
  expect_probe_values(g);  // probe is linear, so the neighbours' mean is exact
}

TEST(GridFile, NodataEverywhereCannotBeFilled) {
  TempDir dir;
  write_text(dir / "n.asc",
             "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n"
             "NODATA_value -9999\n-9999 -9999\n-9999 -9999\n");
  EXPECT_THAT(
      input_error([&] {
        read_grid({.path = dir / "n.asc", .nodata = NodataPolicy::kFill}, GeoBox{0, 2, 0, 2});
      }),
      HasSubstr("error: no data at 4 of 4 nodes of the region cut (2 x 2 nodes around "
                "the region, nodata value -9999), first at lon 0.5, lat 0.5: nothing to "
                "fill from"));
}

TEST(GridFile, ErrorsNameTheFileAndSayWhatIsWrong) {
  TempDir dir;
  const GeoBox box{101, 102, 21, 22};
  EXPECT_EQ(input_error([&] { read_grid({.path = "/nonexistent/bathy.tif"}, box); }),
            "/nonexistent/bathy.tif: error: bathymetry file not found");
  write_text(dir / "junk.tif", "this is not a raster\n");
  EXPECT_THAT(input_error([&] { read_grid({.path = dir / "junk.tif"}, box); }),
              StartsWith((dir / "junk.tif").string() + ": error: cannot read as a raster: "));
  EXPECT_EQ(input_error([&] { read_grid({.path = dir.operator/("")}, box); }),
            (dir / "").string() + ": error: expected a bathymetry file, got a directory");

  write_raster(dir / "a.tif", north_up_10x8());
  const std::string a = (dir / "a.tif").string();
  EXPECT_EQ(input_error([&] {
              read_grid({.path = dir / "a.tif"}, GeoBox{99, 101, 21, 22});
            }),
            a + ": error: region lon 99 to 101, lat 21 to 22 is not inside the raster's "
                "coverage (lon 100 to 105, lat 20 to 24): it reaches 1° beyond its west edge");
  EXPECT_EQ(input_error([&] {
              read_grid({.path = dir / "a.tif"}, GeoBox{101, 102, 23, 25});
            }),
            a + ": error: region lon 101 to 102, lat 23 to 25 is not inside the raster's "
                "coverage (lon 100 to 105, lat 20 to 24): it reaches 1° beyond its north edge");
  // Both ranges in the region's own convention, whichever the raster uses.
  EXPECT_EQ(input_error([&] {
              read_grid({.path = dir / "a.tif"}, GeoBox{-259.5, -256, 21, 24.5});
            }),
            a + ": error: region lon -259.5 to -256, lat 21 to 24.5 is not inside the raster's "
                "coverage (lon -260 to -255, lat 20 to 24): it reaches 0.5° beyond its north edge");
  EXPECT_EQ(input_error([&] { read_grid({.path = dir / "a.tif", .variable = "depth"}, box); }),
            a + ": error: no variable 'depth' in the file (variables: none; leave the variable "
                "empty)");

  Raster projected = north_up_10x8();
  projected.epsg = 3857;
  write_raster(dir / "p.tif", projected);
  EXPECT_EQ(input_error([&] { read_grid({.path = dir / "p.tif"}, box); }),
            (dir / "p.tif").string() +
                ": error: expected geographic longitude/latitude coordinates, got 'WGS 84 / "
                "Pseudo-Mercator' (reproject it, e.g. gdalwarp -t_srs EPSG:4326)");
  Raster rotated = north_up_10x8();
  rotated.gt[2] = 0.01;
  write_raster(dir / "r.tif", rotated);
  EXPECT_EQ(input_error([&] { read_grid({.path = dir / "r.tif"}, box); }),
            (dir / "r.tif").string() + ": error: rotated rasters are not supported");

  EXPECT_THROW(read_grid({.path = dir / "a.tif"}, GeoBox{102, 101, 21, 22}), std::invalid_argument);
}

// A global raster in 0–360°: 5° pixels, corners 0 … 360, values tell the longitude in 0–360.
Raster global_0_360() {
  return Raster{.width = 72,
                .height = 36,
                .gt = {0.0, 5.0, 0.0, 90.0, 0.0, -5.0},
                .epsg = 4326,
                .value = probe};
}

TEST(GridFileWrap, WesternBoxFromA0To360RasterEqualsTheSameBoxIn0To360) {
  TempDir dir;
  write_raster(dir / "g.tif", global_0_360());
  const GeoGrid west = read_grid({.path = dir / "g.tif"}, GeoBox{-70, -50, 10, 30});
  const GeoGrid east = read_grid({.path = dir / "g.tif"}, GeoBox{290, 310, 10, 30});
  EXPECT_EQ(west.z, east.z);
  EXPECT_EQ(west.nx, east.nx);
  EXPECT_NEAR(west.lon0_deg + 360.0, east.lon0_deg, 1e-9);
  EXPECT_DOUBLE_EQ(west.lon0_deg, -77.5);  // the request's convention
  expect_probe_values(west, 360.0);
  // The same seabed in each box's own planning frame (azimuthal: 20° is too wide for the
  // equirectangular one).
  const auto aeqd = Projection::kAzimuthalEquidistant;
  const Terrain tw = load_terrain(GridFileSource{.path = dir / "g.tif"},
                                  LocalFrame({-70, -50, 10, 30}, 111.12, aeqd));
  const Terrain te = load_terrain(GridFileSource{.path = dir / "g.tif"},
                                  LocalFrame({290, 310, 10, 30}, 111.12, aeqd));
  ASSERT_EQ(tw.grid().z.size(), te.grid().z.size());
  for (std::size_t k = 0; k < tw.grid().z.size(); ++k) {
    ASSERT_NEAR(tw.grid().z[k], te.grid().z[k], 1e-6) << k;  // PROJ rounds 300 and −60 apart
  }
  EXPECT_NEAR(tw.grid().x0, te.grid().x0, 1e-6);
  EXPECT_NEAR(tw.elevation(123.0, -45.0), te.elevation(123.0, -45.0), 1e-6);
}

TEST(GridFileWrap, BoxAcrossTheSeamIsContinuous) {
  TempDir dir;
  write_raster(dir / "g.tif", global_0_360());
  GridInfo info;
  const GeoGrid g = read_grid({.path = dir / "g.tif"}, GeoBox{-12, 12, 0, 10}, &info);
  EXPECT_TRUE(info.wrapped);
  EXPECT_EQ(g.nx, 8);
  EXPECT_DOUBLE_EQ(g.lon_deg(0), -17.5);
  EXPECT_DOUBLE_EQ(g.lon_deg(7), 17.5);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const double lon360 = g.lon_deg(i) < 0 ? g.lon_deg(i) + 360.0 : g.lon_deg(i);
      ASSERT_NEAR(g.at(i, j), probe(lon360, g.lat_deg(j)), 1e-6);
    }
  }
  // The same box in 0–360 terms (348 … 372 is not a GeoBox; 348 … 360 is half of it).
  const GeoGrid half = read_grid({.path = dir / "g.tif"}, GeoBox{348, 360, 0, 10});
  EXPECT_DOUBLE_EQ(half.lon_deg(0), 342.5);
  EXPECT_EQ(half.at(0, 0), g.at(0, 0));
}

TEST(GridFileWrap, RasterInMinus180To180ServesA0To360Request) {
  TempDir dir;
  Raster r = global_0_360();
  r.gt[0] = -180.0;
  r.value = [](double lon, double lat) { return probe(lon < 0 ? lon + 360 : lon, lat); };
  write_raster(dir / "m.tif", r);
  const GeoGrid a = read_grid({.path = dir / "m.tif"}, GeoBox{190, 200, 0, 10});
  const GeoGrid b = read_grid({.path = dir / "m.tif"}, GeoBox{-170, -160, 0, 10});
  EXPECT_EQ(a.z, b.z);
  EXPECT_NEAR(a.lon0_deg, b.lon0_deg + 360.0, 1e-9);
  expect_probe_values(a);
}

TEST(GridFileWrap, NodeRegisteredRasterWithADuplicatedSeamColumnWraps) {
  TempDir dir;
  // Nodes at 0, 10, …, 360 (37 columns, the last repeats the first), corners −5 … 365.
  Raster r{.width = 37,
           .height = 10,
           .gt = {-5.0, 10.0, 0.0, 50.0, 0.0, -10.0},
           .value = [](double lon, double lat) { return probe(std::fmod(lon, 360.0), lat); }};
  write_raster(dir / "n.tif", r);
  const GeoGrid g = read_grid({.path = dir / "n.tif"}, GeoBox{-15, 15, 0, 20});
  EXPECT_DOUBLE_EQ(g.lon_deg(0), -30.0);
  EXPECT_DOUBLE_EQ(g.lon_deg(g.nx - 1), 30.0);
  for (int i = 0; i < g.nx; ++i) {
    const double lon360 = g.lon_deg(i) < 0 ? g.lon_deg(i) + 360.0 : g.lon_deg(i);
    EXPECT_NEAR(g.at(i, 0), probe(std::fmod(lon360, 360.0), g.lat_deg(0)), 1e-6) << i;
  }
}

TEST(GridFileWrap, RegionalRasterAcceptsTheOtherConvention) {
  TempDir dir;
  Raster r{.width = 40, .height = 10, .gt = {-20.0, 1.0, 0.0, 50.0, 0.0, -1.0}, .value = probe};
  write_raster(dir / "r.tif", r);
  const GeoGrid g = read_grid({.path = dir / "r.tif"}, GeoBox{350, 355, 42, 45});
  EXPECT_DOUBLE_EQ(g.lon0_deg, 348.5);
  expect_probe_values(g, -360.0);
  EXPECT_THAT(input_error([&] {
                read_grid({.path = dir / "r.tif"}, GeoBox{10, 30, 42, 45});
              }),
              HasSubstr("is not inside the raster's coverage (lon -20 to 20, lat 40 to 50): it "
                        "reaches 10° beyond its east edge"));
}

TEST(GridFile, FormatEsriAsciiRoundTripsThroughGdal) {
  TempDir dir;
  GeoGrid g{.nx = 3,
            .ny = 2,
            .lon0_deg = 110.3343551751694,
            .lat0_deg = 15.416666666666671,
            .dlon_deg = 0.083334105116925211,
            .dlat_deg = 1.0 / 12.0,
            .z = {-1.5, -2.25, -3e3, 4.0, 5.0, -6.125}};
  write_text(dir / "g.asc", format_esri_ascii(g));
  write_text(dir / "g.prj", geographic_prj());
  const GeoGrid back = read_grid({.path = dir / "g.asc"},
                                 GeoBox{g.lon_deg(0), g.lon_deg(2), g.lat_deg(0), g.lat_deg(1)});
  EXPECT_EQ(back.nx, 3);
  EXPECT_EQ(back.ny, 2);
  EXPECT_NEAR(back.lon0_deg, g.lon0_deg, 1e-12);
  EXPECT_NEAR(back.lat0_deg, g.lat0_deg, 1e-12);
  EXPECT_NEAR(back.dlon_deg, g.dlon_deg, 1e-15);
  EXPECT_EQ(back.z, g.z);
}

// The shipped cut (ours, from the real file) against the independent cut in ../shared/data:
// the reference relabels ETOPO5's nodes at exact 1/12° spacing; the file's own X spacing is
// 0.0833341°, so the same nodes sit up to 0.00105° (≈ 112 m at 16.5°N) further east in ours.
TEST(Fixture, MatchesTheIndependentReferenceCutUpToItsGeoreferencing) {
  const fs::path dir = testing::data_dir();
  const GeoGrid ours = read_grid({.path = dir / "paracel_etopo5_cut.asc"}, testing::kFixtureRegion);
  const GeoGrid ref = read_grid({.path = dir / "paracel_etopo5_5min.asc"}, testing::kFixtureRegion);
  ASSERT_EQ(ref.nx, 37);
  ASSERT_EQ(ref.ny, 25);
  double max_dz = 0.0, max_dlon = 0.0, max_dlat = 0.0;
  for (int j = 0; j < ref.ny; ++j) {
    for (int i = 0; i < ref.nx; ++i) {
      const int oi =
          static_cast<int>(std::lround((ref.lon_deg(i) - ours.lon0_deg) / ours.dlon_deg));
      const int oj =
          static_cast<int>(std::lround((ref.lat_deg(j) - ours.lat0_deg) / ours.dlat_deg));
      ASSERT_GE(oi, 1);  // ours has a node of margin beyond the reference on every side
      ASSERT_GE(oj, 1);
      ASSERT_LT(oi, ours.nx - 1);
      ASSERT_LT(oj, ours.ny - 1);
      max_dz = std::max(max_dz, std::fabs(ours.at(oi, oj) - ref.at(i, j)));
      max_dlon = std::max(max_dlon, std::fabs(ours.lon_deg(oi) - ref.lon_deg(i)));
      max_dlat = std::max(max_dlat, std::fabs(ours.lat_deg(oj) - ref.lat_deg(j)));
    }
  }
  std::printf("fixture vs reference: max |dz| = %g m, max node offset lon %.6f deg, lat %.2g deg\n",
              max_dz, max_dlon, max_dlat);
  EXPECT_EQ(max_dz, 0.0);
  EXPECT_LT(max_dlon, 0.00106);
  EXPECT_GT(max_dlon, 0.00100);  // the offset is real: ours uses the file's coordinates
  EXPECT_LT(max_dlat, 1e-9);
}

// ---- hostile grids: each was read without complaint before (issue 16)
// ----------------------------

// A 56 x 36 float32 classic netCDF (9,416 bytes) cut after 4,000 bytes: libnetcdf reads the
// missing rows as 0 m without any error.
TEST(GridFileHostile, ATruncatedNetcdfIsRejectedWithTheFirstMissingNode) {
  TempDir dir;
  Raster r{.width = 56,
           .height = 36,
           .gt = {110.0, 0.05, 0.0, 16.8, 0.0, -0.05},
           .value = [](double lon, double lat) { return -1000.0 - lon - lat; }};
  write_raster(dir / "full.nc", r, "netCDF");
  std::string bytes;
  {
    std::ifstream in(dir / "full.nc", std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_GT(bytes.size(), 8000u);
  std::ofstream(dir / "cut.nc", std::ios::binary) << bytes.substr(0, 4000);
  const GeoBox box{110.5, 112.0, 15.5, 16.5};
  EXPECT_NO_THROW(read_grid({.path = dir / "full.nc"}, box));
  const std::string message = input_error([&] { read_grid({.path = dir / "cut.nc"}, box); });
  EXPECT_THAT(message, StartsWith((dir / "cut.nc").string() +
                                  ": error: the file is truncated (4000 bytes; its netCDF header "
                                  "describes " +
                                  std::to_string(bytes.size()) +
                                  "): variable 'Band1' has no "
                                  "values from lon "));
  EXPECT_THAT(message, HasSubstr("libnetcdf would read the missing values as 0 m"));
}

TEST(GridFileHostile, ElevationsBeyondThePhysicalRangeAreRejected) {
  TempDir dir;
  for (const double bad : {-1e300, -3.4e38, 12000.5}) {
    Raster r = north_up_10x8();
    r.value = [bad](double lon, double lat) {
      return (lon > 101.5 && lon < 102 && lat > 21.5 && lat < 22) ? bad : -1000.0;
    };
    write_raster(dir / "x.tif", r);
    EXPECT_EQ(input_error([&] {
                read_grid({.path = dir / "x.tif"}, GeoBox{101, 102.5, 21, 22});
              }),
              (dir / "x.tif").string() +
                  fmt::format(": error: elevation {:g} m at lon 101.75, lat 21.75 is outside the "
                              "physical range -12000 to 12000 m (1 of 42 nodes of the region cut "
                              "are; a nodata value the file does not declare, or values in another "
                              "unit?)",
                              bad));
  }
}

// A tiled GeoTIFF with SPARSE_OK whose blocks were never written reads as 0 when it declares no
// nodata value.
TEST(GridFileHostile, ASparseFileWithoutNodataIsRejectedAtItsFirstEmptyBlock) {
  TempDir dir;
  GDALAllRegister();
  const char* options[] = {"TILED=YES", "BLOCKXSIZE=16", "BLOCKYSIZE=16", "SPARSE_OK=TRUE",
                           nullptr};
  GDALDataset* ds = GetGDALDriverManager()->GetDriverByName("GTiff")->Create(
      (dir / "s.tif").c_str(), 64, 64, 1, GDT_Float32, const_cast<char**>(options));
  ASSERT_NE(ds, nullptr);
  double gt[6] = {100.0, 0.125, 0.0, 24.0, 0.0, -0.125};
  ds->SetGeoTransform(gt);
  std::vector<float> block(16 * 16, -500.0f);
  ASSERT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 16, 16, block.data(), 16, 16,
                                           GDT_Float32, 0, 0, nullptr),
            CE_None);
  GDALClose(ds);
  EXPECT_NO_THROW(read_grid({.path = dir / "s.tif"}, GeoBox{100.2, 101.6, 22.4, 23.8}));
  EXPECT_EQ(input_error([&] {
              read_grid({.path = dir / "s.tif"}, GeoBox{100.2, 105, 20, 23.8});
            }),
            (dir / "s.tif").string() +
                ": error: the file stores no data for the block at lon 102.062, lat 23.9375 "
                "(raster column 16, row 0) and declares no nodata value, so it would read as 0 m");
}

// 20000 x 20000 nodes in a file of a few KB: refused before anything is allocated.
TEST(GridFileHostile, AHugeSparseGridIsRefusedByTheMemoryBudget) {
  TempDir dir;
  GDALAllRegister();
  const char* options[] = {"TILED=YES", "SPARSE_OK=TRUE", nullptr};
  GDALDataset* ds = GetGDALDriverManager()->GetDriverByName("GTiff")->Create(
      (dir / "big.tif").c_str(), 20000, 20000, 1, GDT_Float32, const_cast<char**>(options));
  ASSERT_NE(ds, nullptr);
  double gt[6] = {100.0, 0.0001, 0.0, 22.0, 0.0, -0.0001};
  ds->SetGeoTransform(gt);
  GDALClose(ds);
  EXPECT_LT(fs::file_size(dir / "big.tif"), 2u << 20);
  set_memory_budget_bytes(std::uint64_t{8} << 30);
  EXPECT_EQ(input_error([&] {
              read_grid({.path = dir / "big.tif"}, GeoBox{100, 102, 20, 22});
            }),
            (dir / "big.tif").string() +
                ": error: a region cut of 20000 x 20000 nodes needs 60 GiB, more than the memory "
                "budget of 8.0 GiB (set by --max-memory)");
  set_memory_budget_bytes(0);
}

// GDAL's and libtiff's complaints become the reader's warnings; nothing goes raw onto stderr.
TEST(GridFileHostile, GdalWarningsAreReportedNotPrinted) {
  TempDir dir;
  write_raster(dir / "w.tif", north_up_10x8());
  // Renumber PhotometricInterpretation (262) to an unknown tag: libtiff then warns that the
  // directory's tags are out of order, and reads the data all the same.
  std::string tif;
  {
    std::ifstream in(dir / "w.tif", std::ios::binary);
    tif.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_EQ(tif.substr(0, 4), std::string("II*\0", 4));
  auto u16 = [&tif](std::size_t at) {
    return static_cast<unsigned>(static_cast<unsigned char>(tif[at])) |
           static_cast<unsigned>(static_cast<unsigned char>(tif[at + 1])) << 8;
  };
  const std::size_t ifd = u16(4) | static_cast<std::size_t>(u16(6)) << 16;
  bool patched = false;
  for (unsigned i = 0; i < u16(ifd); ++i) {
    const std::size_t entry = ifd + 2 + 12 * i;
    if (u16(entry) == 262) {
      tif[entry] = static_cast<char>(0xe8);  // 65000 = 0xfde8, little-endian
      tif[entry + 1] = static_cast<char>(0xfd);
      patched = true;
    }
  }
  ASSERT_TRUE(patched);
  std::ofstream(dir / "w.tif", std::ios::binary | std::ios::trunc) << tif;
  std::fflush(stderr);
  const int saved = ::dup(2);
  const fs::path captured = dir / "stderr.txt";
  std::FILE* sink = std::fopen(captured.c_str(), "w");
  ::dup2(::fileno(sink), 2);
  GridInfo info;
  std::string error;
  try {
    read_grid({.path = dir / "w.tif"}, GeoBox{101, 102.5, 21, 22}, &info);
  } catch (const InputError& e) {
    error = e.what();
  }
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  std::fclose(sink);
  std::ifstream in(captured);
  const std::string printed((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(printed, "");
  EXPECT_EQ(error, "");
  ASSERT_FALSE(info.warnings.empty());
  EXPECT_THAT(info.warnings[0], StartsWith((dir / "w.tif").string() +
                                           ": warning: GDAL: TIFFReadDirectoryCheckOrder:"));
}

}  // namespace
}  // namespace auvplan::terrain
