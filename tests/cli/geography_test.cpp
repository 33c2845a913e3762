// SPDX-License-Identifier: MIT
// Issue 13's done-when, end to end: an ocean-basin transit across the antimeridian
// (scenarios/pacific-transit.yaml, 5,090 km at 38°N), its goal written in either convention.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/geodesic.h"
#include "run_cli.h"

namespace auvplan::testing {
namespace {

namespace fs = std::filesystem;

// (lon, lat, depth) of every row of a path.csv.
std::vector<GeoPoint> read_path_csv(const fs::path& file) {
  std::istringstream in(slurp(file));
  std::string line;
  std::getline(in, line);  // header
  std::vector<GeoPoint> path;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string index, lon, lat, depth;
    std::getline(row, index, ',');
    std::getline(row, lon, ',');
    std::getline(row, lat, ',');
    std::getline(row, depth, ',');
    path.push_back({std::stod(lon), std::stod(lat), std::stod(depth)});
  }
  return path;
}

TEST(Geography, OceanBasinTransitAcrossTheAntimeridianInEitherConvention) {
  const fs::path root = make_temp_dir("transit");
  // The shipped scenario writes the goal as −143 (143°W); a copy writes it as 217.
  std::string yaml = slurp("scenarios/pacific-transit.yaml");
  const auto at = yaml.find("lon_deg: -143");
  ASSERT_NE(at, std::string::npos);
  const fs::path east = root / "pacific-transit-east.yaml";
  write_file_atomically(east, yaml.replace(at, 13, "lon_deg: 217"));
  nlohmann::json results[2];
  std::vector<GeoPoint> paths[2];
  int k = 0;
  for (const std::string& scenario :
       {std::string("scenarios/pacific-transit.yaml"), east.string()}) {
    const fs::path dir = root / ("out" + std::to_string(k));
    const auto r = run_auvplan({"plan", scenario, "-o", dir.string(), "--algorithm", "amfa",
                                "--runs", "1", "--threads", "1", "--no-figures"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // The frame's scale error is above the warning threshold, and said so.
    EXPECT_NE(r.err.find("warning: the azimuthal_equidistant planning frame's scale error "
                         "reaches 3.78 %"),
              std::string::npos)
        << r.err;
    results[k] = nlohmann::json::parse(slurp(dir / "result.json"));
    paths[k] = read_path_csv(dir / "path.csv");
    ++k;
  }
  EXPECT_EQ(results[0]["summary"][0]["best_cost"], results[1]["summary"][0]["best_cost"]);
  EXPECT_EQ(results[0]["frame"]["projection"], "azimuthal_equidistant");
  const double best_km = results[0]["summary"][0]["best_length_km"].get<double>();
  // Within 0.2 % of the geodesic length of its own path.csv ...
  const double own_km = geodesic_path_length_m(paths[0]) / 1000.0;
  EXPECT_NEAR(best_km / own_km, 1.0, 0.002) << best_km << " km against " << own_km << " km";
  // ... and within 3 % of the great-circle (geodesic) distance between the ends.
  const double great_circle_km = geodesic_distance_m(paths[0].front(), paths[0].back()) / 1000.0;
  EXPECT_NEAR(great_circle_km, 5089.8, 0.1);
  EXPECT_GE(best_km, great_circle_km);
  EXPECT_LT(best_km, 1.03 * great_circle_km);
  // path.csv runs continuously across 180° in the region's convention (155 to 220).
  for (const GeoPoint& g : paths[0]) {
    EXPECT_GE(g.lon_deg, 150.0);
    EXPECT_LE(g.lon_deg, 225.0);
  }
  EXPECT_EQ(paths[0].back().lon_deg, 217.0);
  // path.geojson is cut at the antimeridian, every longitude in [−180, 180].
  const auto geo = nlohmann::json::parse(slurp(root / "out0" / "path.geojson"));
  const auto& geometry = geo["features"][0]["geometry"];
  ASSERT_EQ(geometry["type"], "MultiLineString");
  ASSERT_EQ(geometry["coordinates"].size(), 2u);
  EXPECT_EQ(geometry["coordinates"][0].back()[0].get<double>(), 180.0);
  EXPECT_EQ(geometry["coordinates"][1][0][0].get<double>(), -180.0);
  EXPECT_EQ(geo["features"][2]["geometry"]["coordinates"][0].get<double>(), -143.0);
  // trajectory.kml likewise: one LineString per side, longitudes in [−180, 180]; mission.plan's
  // waypoints too.
  const std::string kml = slurp(root / "out0" / "trajectory.kml");
  std::size_t line_strings = 0;
  for (std::size_t pos = kml.find("<LineString>"); pos != std::string::npos;
       pos = kml.find("<LineString>", pos + 1)) {
    ++line_strings;
  }
  EXPECT_EQ(line_strings, 2u);
  std::istringstream words(kml);
  for (std::string w; words >> w;) {
    const auto comma = w.find(',');
    if (comma == std::string::npos || w.find('<') != std::string::npos) continue;
    const double lon = std::stod(w.substr(0, comma));
    EXPECT_GE(lon, -180.0) << w;
    EXPECT_LE(lon, 180.0) << w;
  }
  const auto mission = nlohmann::json::parse(slurp(root / "out0" / "mission.plan"));
  for (const auto& item : mission["mission"]["items"]) {
    EXPECT_LE(std::abs(item["params"][5].get<double>()), 180.0);
  }
  EXPECT_LE(std::abs(mission["mission"]["plannedHomePosition"][1].get<double>()), 180.0);
  fs::remove_all(root);
}

}  // namespace
}  // namespace auvplan::testing
