// SPDX-License-Identifier: MIT
// The trajectory outputs of a plan with vehicle limits, checked from the files alone:
// trajectory.csv re-derived by formulas of this test (haversine distances, a local tangent plane
// per sample, the seabed looked up at each longitude and latitude) must agree with the final
// check recorded in result.json; trajectory.kml and mission.plan must parse (Python's XML and
// JSON parsers) and follow the trajectory; the folder reads back exactly.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "app/run_plan.h"
#include "core/atomic_file.h"
#include "core/geodesic.h"
#include "report/model.h"
#include "results/plan_results.h"

namespace auvplan::app {
namespace {

namespace fs = std::filesystem;

constexpr double kPitchLimit = 20.0, kRadiusLimit = 500.0, kMinDepth = 30.0, kSpeed = 1.5;

// tiny-ridge with a vehicle that has limits: the ridge forces a climb, the turn radius and the
// min depth apply.
std::string scenario_yaml() {
  return fmt::format(R"(name: tiny-ridge-vehicle
region: {{lon_min_deg: 0.0, lon_max_deg: 0.05, lat_min_deg: 0.0, lat_max_deg: 0.05}}
bathymetry:
  source: synthetic
  seed: 3
  base_depth_m: 1000
  roughness_m: 20
  resolution: 33
  features:
    - {{kind: ridge, u: 0.5, v: 0.0, u2: 0.5, v2: 1.0, height_m: 600, width: 0.08}}
start: {{lon_deg: 0.005, lat_deg: 0.02, depth_m: 600}}
goal: {{lon_deg: 0.045, lat_deg: 0.03, depth_m: 600}}
path: {{route_points: 8}}
vehicle: {{max_pitch_deg: {}, min_turn_radius_m: {}, min_depth_m: {}, speed_m_s: {}}}
planner:
  profile: recommended
  algorithms: [amfa]
  population: 12
  evaluations: 2000
  runs: 2
)",
                     kPitchLimit, kRadiusLimit, kMinDepth, kSpeed);
}

struct Row {
  double lon, lat, depth, distance_km, heading, pitch, radius, clearance, time;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

std::vector<Row> read_rows(const fs::path& file) {
  std::stringstream in(read_file(file));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line,
            "lon_deg,lat_deg,depth_m,distance_km,heading_deg,pitch_deg,turn_radius_m,clearance_m,"
            "time_s,x,y,z");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    const auto f = split(line);
    EXPECT_EQ(f.size(), 12u) << line;
    if (f.size() != 12) break;
    rows.push_back({std::stod(f[0]), std::stod(f[1]), std::stod(f[2]), std::stod(f[3]),
                    std::stod(f[4]), std::stod(f[5]),
                    f[6] == "inf" ? std::numeric_limits<double>::infinity() : std::stod(f[6]),
                    std::stod(f[7]), f[8].empty() ? -1.0 : std::stod(f[8])});
  }
  return rows;
}

// Our own geometry, independent of the planning frame: geodesic distances on WGS84 and, per
// sample, east/north metres in the tangent plane at that sample (geodesic distance and azimuth).
// The trajectory is measured in the frame, so the two agree within the frame's scale error.
constexpr double kRad = std::numbers::pi / 180.0;
double geodesic_m(const Row& a, const Row& b) {
  return geodesic_inverse(a.lat, a.lon, b.lat, b.lon).distance_m;
}
std::pair<double, double> east_north(const Row& origin, const Row& p) {
  const GeodesicInverse g = geodesic_inverse(origin.lat, origin.lon, p.lat, p.lon);
  return {g.distance_m * std::sin(g.azimuth1_deg * kRad),
          g.distance_m * std::cos(g.azimuth1_deg * kRad)};
}

double json_value(const nlohmann::json& j) {
  return j.is_null() ? std::numeric_limits<double>::infinity() : j.get<double>();
}

class VehiclePlan : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("auvplan-vehicle-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    write_file_atomically(dir_ / "scenario.yaml", scenario_yaml());
    const PlanJob job = prepare_plan(dir_ / "scenario.yaml", {}, 2);
    terrain_ = new terrain::Terrain(load_plan_terrain(job));
    const results::PlanRecord record =
        run_plan(job, *terrain_, {.style = ProgressStyle::kSilent, .out = nullptr});
    write_plan_outputs(dir_ / "out", record, *terrain_, plan_figure_spec(job, {}), false);
  }
  static void TearDownTestSuite() {
    delete terrain_;
    terrain_ = nullptr;
    fs::remove_all(dir_);
  }
  static fs::path out() { return dir_ / "out"; }
  static nlohmann::json result() { return nlohmann::json::parse(read_file(out() / "result.json")); }
  static nlohmann::json best_run() {
    const auto j = result();
    return j["runs"][j["best_run"].get<std::size_t>()];
  }

  static fs::path dir_;
  static terrain::Terrain* terrain_;
};
fs::path VehiclePlan::dir_;
terrain::Terrain* VehiclePlan::terrain_ = nullptr;

TEST_F(VehiclePlan, TrajectoryCsvReDerivedAloneAgreesWithTheFinalCheck) {
  const auto rows = read_rows(out() / "trajectory.csv");
  ASSERT_GE(rows.size(), 10u);
  const auto run = best_run();
  ASSERT_TRUE(run.contains("trajectory"));
  const auto& check = run["trajectory"]["check"];
  EXPECT_EQ(run["trajectory"]["samples"].get<std::size_t>(), rows.size());

  double worst_pitch = 0.0, tightest = std::numeric_limits<double>::infinity();
  double shallowest = std::numeric_limits<double>::infinity(), least_clearance = shallowest;
  double along = 0.0;
  const auto& grid = terrain_->grid();
  const double c = terrain_->frame().horizontal_compression();
  const double scale = 1.0 + terrain_->frame().scale_error().worst;  // frame vs geodesic metres
  const double spacing_limit =
      std::min(0.25 * std::min(grid.dx, grid.dy) * c, kRadiusLimit / 4.0) * scale;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    shallowest = std::min(shallowest, r.depth);
    // Clearance from the seabed at this longitude and latitude (the one seabed model).
    const LocalPoint q = terrain_->frame().local_from_geo({r.lon, r.lat, r.depth});
    const double clearance = -r.depth - terrain_->elevation(q.x, q.y);
    EXPECT_NEAR(clearance, r.clearance, 1e-6) << "row " << k;
    least_clearance = std::min(least_clearance, clearance);
    if (k + 1 < rows.size()) {
      const double h = geodesic_m(r, rows[k + 1]);
      EXPECT_LE(h, spacing_limit) << "row " << k;
      const double pitch = std::atan2(r.depth - rows[k + 1].depth, h) / kRad;
      EXPECT_NEAR(pitch, r.pitch, 1e-3) << "row " << k;
      worst_pitch = std::max(worst_pitch, std::fabs(pitch));
      along += std::hypot(h, rows[k + 1].depth - r.depth);
      EXPECT_NEAR(along / 1000.0, rows[k + 1].distance_km, (scale - 1.0 + 1e-6) * along / 1000.0);
      EXPECT_NEAR(rows[k + 1].time, rows[k + 1].distance_km * 1000.0 / kSpeed, 1e-6);
    }
    if (k > 0 && k + 1 < rows.size()) {
      const auto [ax, ay] = east_north(r, rows[k - 1]);
      const auto [bx, by] = east_north(r, rows[k + 1]);
      const double area2 = std::fabs(ax * by - ay * bx);
      const double la = std::hypot(ax, ay), lb = std::hypot(bx, by),
                   lc = std::hypot(bx - ax, by - ay);
      const double radius =
          area2 > 0.0 ? la * lb * lc / (2.0 * area2) : std::numeric_limits<double>::infinity();
      if (std::isfinite(radius) && radius < 1e5) {
        EXPECT_NEAR(radius, r.radius, 1e-3 * radius) << "row " << k;
      }
      tightest = std::min(tightest, radius);
    }
  }
  // Every limit, as the check reports it, from the file alone.
  EXPECT_NEAR(worst_pitch, check["pitch_deg"]["value"].get<double>(), 1e-3);
  EXPECT_NEAR(tightest, json_value(check["turn_radius_m"]["value"]), 1e-3 * tightest);
  EXPECT_NEAR(shallowest, check["shallowest_depth_m"]["value"].get<double>(), 1e-9);
  // The dense check also looks between samples, so it can only find less clearance.
  const double checked = check["clearance_m"]["value"].get<double>();
  EXPECT_LE(checked, least_clearance + 1e-6);
  EXPECT_GE(checked, least_clearance - 0.05);
  const bool holds = worst_pitch <= kPitchLimit + 1e-3 && tightest >= kRadiusLimit * (1 - 1e-3) &&
                     shallowest >= kMinDepth && least_clearance >= 20.0;
  EXPECT_EQ(holds, check["feasible"].get<bool>());
  EXPECT_EQ(run["status"], holds ? "feasible" : "infeasible");
  // The trajectory ends where the user asked.
  EXPECT_EQ(rows.front().lon, 0.005);
  EXPECT_EQ(rows.back().lat, 0.03);
  EXPECT_EQ(rows.back().depth, 600.0);
  EXPECT_NEAR(rows.back().distance_km, run["trajectory"]["length_km"].get<double>(), 1e-12);
}

// Python's XML and JSON parsers on the mission files, and their agreement with trajectory.csv.
constexpr const char* kMissionChecker = R"py(
import csv, json, math, sys
import xml.etree.ElementTree as ET
folder, min_depth, tolerance = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
errors = []
rows = list(csv.DictReader(open(folder + '/trajectory.csv')))
pts = [(float(r['lon_deg']), float(r['lat_deg']), -float(r['depth_m'])) for r in rows]
ns = {'k': 'http://www.opengis.net/kml/2.2'}
root = ET.parse(folder + '/trajectory.kml').getroot()
if root.tag != '{http://www.opengis.net/kml/2.2}kml': errors.append('root is ' + root.tag)
doc = root.find('k:Document', ns)
lines = doc.findall('.//k:LineString', ns)
if len(lines) != 1: errors.append('%d LineStrings' % len(lines))
else:
    if lines[0].find('k:altitudeMode', ns).text != 'absolute': errors.append('altitudeMode')
    coords = [tuple(map(float, c.split(','))) for c in lines[0].find('k:coordinates', ns).text.split()]
    if coords != pts: errors.append('KML line differs from trajectory.csv (%d vs %d points)' % (len(coords), len(pts)))
names = {p.find('k:name', ns).text: p for p in doc.iter('{http://www.opengis.net/kml/2.2}Placemark')}
for n, want in (('start', pts[0]), ('goal', pts[-1])):
    c = tuple(map(float, names[n].find('.//k:coordinates', ns).text.split(',')))
    if c != want: errors.append('%s at %s, trajectory %s' % (n, c, want))
plan = json.load(open(folder + '/mission.plan'))
for key, want in (('fileType', 'Plan'), ('version', 1), ('groundStation', 'QGroundControl')):
    if plan.get(key) != want: errors.append('%s = %r' % (key, plan.get(key)))
m = plan['mission']
for key, want in (('version', 2), ('firmwareType', 3), ('vehicleType', 12)):
    if m.get(key) != want: errors.append('mission.%s = %r' % (key, m.get(key)))
if not isinstance(plan['geoFence']['polygons'], list) or not isinstance(plan['rallyPoints']['points'], list):
    errors.append('geoFence or rallyPoints malformed')
items = m['items']
wps = []
for i, it in enumerate(items):
    if it['type'] != 'SimpleItem' or it['command'] != 16 or it['frame'] != 3 or it['doJumpId'] != i + 1:
        errors.append('item %d: %r' % (i, it))
    p = it['params']
    if len(p) != 7 or p[6] != it['Altitude'] or p[6] > -min_depth + 1e-9: errors.append('item %d params %r' % (i, p))
    wps.append((p[5], p[4], p[6]))
on = set(pts)
if any(w not in on for w in wps): errors.append('a waypoint is not a trajectory sample')
if wps[0] != pts[0] or wps[-1] != pts[-1]: errors.append('mission does not start and end with the trajectory')
if len(wps) >= len(pts): errors.append('no simplification: %d waypoints for %d samples' % (len(wps), len(pts)))
# every sample within the tolerance of the waypoint polyline (local metres)
lat0 = pts[0][1]
def xyz(p): return (p[0] * math.pi / 180 * 6371008.8 * math.cos(lat0 * math.pi / 180), p[1] * math.pi / 180 * 6371008.8, p[2])
W = [xyz(w) for w in wps]
def seg_dist(p, a, b):
    ab = [b[i] - a[i] for i in range(3)]; ap = [p[i] - a[i] for i in range(3)]
    L = sum(v * v for v in ab); t = 0 if L == 0 else max(0, min(1, sum(ap[i] * ab[i] for i in range(3)) / L))
    return math.sqrt(sum((ap[i] - t * ab[i]) ** 2 for i in range(3)))
worst = max(min(seg_dist(xyz(p), W[j], W[j + 1]) for j in range(len(W) - 1)) for p in pts)
if worst > tolerance * 1.01 + 1e-6: errors.append('a sample is %.3f m from the mission' % worst)
for e in errors: print(e)
print('waypoints %d, samples %d, worst %.3f m' % (len(wps), len(pts), worst))
sys.exit(1 if errors else 0)
)py";

TEST_F(VehiclePlan, MissionFilesParseAndFollowTheTrajectory) {
  const fs::path script = dir_ / "check_mission.py", log = dir_ / "check_mission.log";
  write_file_atomically(script, std::string(kMissionChecker));
  const std::string cmd =
      fmt::format("python3 '{}' '{}' {} {} > '{}' 2>&1", script.string(), out().string(), kMinDepth,
                  results::kMissionToleranceM, log.string());
  const bool ok = std::system(cmd.c_str()) == 0;
  EXPECT_TRUE(ok) << read_file(log);
}

TEST_F(VehiclePlan, CheckerRejectsAMissionThatLeavesTheTrajectory) {
  const fs::path copy = dir_ / "broken";
  fs::create_directories(copy);
  for (const char* f : {"trajectory.csv", "trajectory.kml"}) fs::copy_file(out() / f, copy / f);
  auto plan = nlohmann::json::parse(read_file(out() / "mission.plan"));
  plan["mission"]["items"][1]["params"][4] =
      plan["mission"]["items"][1]["params"][4].get<double>() + 0.01;
  write_file_atomically(copy / "mission.plan", plan.dump(2));
  const fs::path script = dir_ / "check_mission.py";
  write_file_atomically(script, std::string(kMissionChecker));
  const std::string cmd = fmt::format("python3 '{}' '{}' {} {} > /dev/null 2>&1", script.string(),
                                      copy.string(), kMinDepth, results::kMissionToleranceM);
  EXPECT_NE(std::system(cmd.c_str()), 0);
}

TEST_F(VehiclePlan, ReadsBackExactlyWithEveryRunsTrajectory) {
  const results::PlanRecord again = results::load_plan_results(out());
  EXPECT_EQ(results::plan_result_json(again), read_file(out() / "result.json"));
  for (const auto& run : again.result.runs) {
    ASSERT_TRUE(run.trajectory.shaped);
    EXPECT_EQ(results::trajectory_csv(run, kSpeed),
              read_file(out() / results::run_folder(run.algorithm, run.run) / "trajectory.csv"));
  }
  EXPECT_EQ(again.request.path.vehicle.min_turn_radius_m, kRadiusLimit);
}

TEST(PlanOutputs, WithoutLimitsResultJsonIsWhatItWasAndTheTrajectoryIsTheRoute) {
  const fs::path dir =
      fs::temp_directory_path() / ("auvplan-nolimits-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path scenario = fs::path(AUVPLAN_SOURCE_DIR) / "scenarios/tiny-ridge.yaml";
  const PlanJob job = prepare_plan(scenario, {.evaluations = 300}, 1);
  const terrain::Terrain terrain = load_plan_terrain(job);
  const results::PlanRecord record =
      run_plan(job, terrain, {.style = ProgressStyle::kSilent, .out = nullptr});
  write_plan_outputs(dir, record, terrain, plan_figure_spec(job, {}), false);
  // Everything but the resolved scenario, which lists every key with its default.
  auto doc = nlohmann::json::parse(read_file(dir / "result.json"));
  doc.erase("scenario");
  const std::string text = doc.dump();
  for (const char* key :
       {"trajectory", "max_pitch_deg", "contracting_rule", "steep_segments", "\"update\""}) {
    EXPECT_EQ(text.find(key), std::string::npos) << key;
  }
  const planning::RunPlan& best = record.result.runs.at(*record.result.best);
  EXPECT_FALSE(best.trajectory.shaped);
  EXPECT_EQ(best.trajectory.samples.size(), best.check.samples);
  EXPECT_TRUE(fs::exists(dir / "trajectory.csv"));
  EXPECT_FALSE(fs::exists(dir / results::run_folder(best.algorithm, best.run) / "trajectory.csv"));
  fs::remove_all(dir);
}

// The report's per-algorithm table: an OMPL planner has no population; its row shows
// planner.ompl's settings and the seed its runs record (OMPL's process-wide one).
TEST(ReportModel, OmplRowsShowTheirOwnSettingsAndSeed) {
  const fs::path dir =
      fs::temp_directory_path() / ("auvplan-ompl-row-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  PlanOverrides o;
  o.algorithms = std::vector<std::string>{"amfa", "ompl-rrtconnect"};
  o.runs = 2;
  o.ompl_time_limit_s = 0.05;
  const PlanJob job = prepare_plan(AUVPLAN_SOURCE_DIR "/scenarios/tiny-ridge.yaml", o, 1);
  const terrain::Terrain terrain = load_plan_terrain(job);
  const results::PlanRecord record =
      run_plan(job, terrain, {.style = ProgressStyle::kSilent, .out = nullptr});
  write_plan_outputs(dir / "tiny", record, terrain, plan_figure_spec(job), false);
  const report::ScenarioReport s = report::load_scenario_report(dir, "tiny", "Tiny", 0);
  ASSERT_EQ(s.algorithm_parameters.size(), 2u);
  auto value = [](const results::BenchAlgorithmInfo& a, const std::string& key) {
    for (const auto& [k, v] : a.options) {
      if (k == key) return v;
    }
    return std::string("(none)");
  };
  const auto& amfa = s.algorithm_parameters[0];
  const auto& rrt = s.algorithm_parameters[1];
  EXPECT_EQ(value(amfa, "population"), std::to_string(job.scenario.planner.options.population));
  EXPECT_EQ(value(rrt, "population"), "(none)");
  EXPECT_EQ(value(rrt, "time_limit_s"), "0.05");
  EXPECT_EQ(value(rrt, "simplify"), "false");
  std::uint64_t seed = 0;
  for (const auto& r : record.result.runs) {
    if (r.algorithm == "ompl-rrtconnect") seed = r.seed;
  }
  EXPECT_NE(seed, 0u);
  EXPECT_EQ(value(rrt, "OMPL seed"), std::to_string(seed));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace auvplan::app
