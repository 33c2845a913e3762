// SPDX-License-Identifier: MIT
#include "results/plan_results.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/output_folder.h"
#include "core/sha256.h"
#include "results/algorithm_json.h"

namespace auvplan::results {
namespace {

namespace fs = std::filesystem;
using planning::PlanStatus;

fs::path fresh_dir(const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("auvplan-plan-results-" + tag);
  fs::remove_all(dir);
  return dir;
}

planning::RunPlan make_run(const std::string& algorithm, int index, double offset) {
  planning::RunPlan r;
  r.algorithm = algorithm;
  r.run = index;
  r.seed = 0xfedcba9876543210ULL + static_cast<unsigned>(index);
  r.status = index == 1 ? PlanStatus::kInfeasible : PlanStatus::kFeasible;
  r.path = {
      {-100.25, 3.0 + offset, -300}, {0.1 + offset, 1.0 / 3.0, -123.456789012345}, {100, 7, -300}};
  r.geo_path = {{111.1, 17.07, 300}, {111.8 + offset, 16.9, 123.456789012345}, {112.5, 16.69, 300}};
  r.cost = {1234.5 + offset, 2000.25, 234.5 + offset, 1, 2};
  r.length_planning = 200.5 + offset;
  r.length_km = 22.28 + offset;
  r.check.collision_free = r.status == PlanStatus::kFeasible;
  r.check.hits_seabed = !r.check.collision_free;
  r.check.samples = 12345;
  r.check.violating_samples = r.check.collision_free ? 0 : 17;
  r.check.step = 0.83;
  r.check.min_clearance_m = 21.5 - offset;
  r.check.min_clearance_at = {1, 2, -3};
  r.check.min_clearance_along = 55.5;
  r.check.mean_clearance_m = 400.125;
  r.check.max_depth_m = 310.0;
  r.check.min_depth_m = 120.0;
  r.evaluations = 60000;
  r.trace = {{1, 1e9}, {40, 5.5e5 + offset}, {59999, 1234.5 + offset}};
  r.seconds = 0.25 * (index + 1);
  return r;
}

PlanRecord make_record() {
  PlanRecord rec;
  rec.provenance = {"paper-exp1",
                    "scenarios/paper-exp1.yaml",
                    std::string(64, 'a'),
                    "name: paper-exp1\n",
                    "0.1.0",
                    "abc123"};
  auto& q = rec.request;
  q.start = {111.1, 17.07, 300};
  q.goal = {112.5, 16.69, 300};
  q.algorithms = {"amfa", "pso"};
  q.runs = 2;
  q.seed = 0xffffffffffffffffULL;
  q.max_evaluations = 60000;
  q.threads = 2;
  q.path.route_points = 1;
  q.path.cost.collision_cost = 0.0;
  q.path.vehicle.max_depth_m = 800.0;
  q.path.operators.contracting = false;
  q.algorithm_options.population = 40;
  q.algorithm_options.amfa.step = optim::AmfaStep::kRootD;
  q.algorithm_options.amfa.brightest = optim::BrightestMove::kStay;
  q.algorithm_options.pso.inertia = 0.5;
  auto& res = rec.result;
  res.status = PlanStatus::kFeasible;
  res.message = "feasible path found";
  res.start = {true, {-100.25, 3, -300}, 800.5, ""};
  res.goal = {true, {100, 7, -300}, 700.25, ""};
  res.collision_cost = 123456.789;
  res.box = {-1000, 1000, -900, 900, -3000, 0};
  res.horizontal_compression = 111.12;
  res.runs = {make_run("amfa", 0, 0.0), make_run("amfa", 1, 1.0), make_run("pso", 0, 2.0),
              make_run("pso", 1, 3.0)};
  planning::AlgorithmSummary s;
  s.algorithm = "amfa";
  s.runs = 2;
  s.feasible_runs = 1;
  s.success_rate = 0.5;
  s.best_cost = 1234.5;
  s.median_cost = 1235.0;
  s.worst_cost = 1235.5;
  s.mean_cost = 1235.0;
  s.best_run = 0;
  s.best_length_km = 22.28;
  s.median_length_km = 22.78;
  s.median_min_clearance_m = 21.0;
  res.summaries = {s, s};
  res.summaries[1].algorithm = "pso";
  res.best = 0;
  res.seconds = 1.5;
  return rec;
}

TEST(PlanResults, WriteThenReadRoundTripsEveryField) {
  const fs::path dir = fresh_dir("roundtrip");
  const PlanRecord in = make_record();
  write_plan_results(dir, in);
  for (const char* f : {"result.json", "summary.csv", "metrics.csv", "metrics.md", "path.csv",
                        "path.geojson", "trace.csv", "runs/amfa-000/path.csv",
                        "runs/amfa-001/trace.csv", "runs/pso-001/path.geojson"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  const PlanRecord out = load_plan_results(dir);
  EXPECT_EQ(out.provenance.scenario_name, in.provenance.scenario_name);
  EXPECT_EQ(out.provenance.scenario_file, in.provenance.scenario_file);
  EXPECT_EQ(out.provenance.scenario_sha256, in.provenance.scenario_sha256);
  EXPECT_EQ(out.provenance.scenario_yaml, in.provenance.scenario_yaml);
  EXPECT_EQ(out.provenance.git_commit, "abc123");
  EXPECT_EQ(out.request.seed, in.request.seed);
  EXPECT_EQ(out.request.algorithms, in.request.algorithms);
  EXPECT_EQ(out.request.runs, 2);
  EXPECT_EQ(out.request.threads, 2u);
  EXPECT_EQ(out.request.path.vehicle.max_depth_m, 800.0);
  EXPECT_FALSE(out.request.path.operators.contracting);
  EXPECT_EQ(out.request.algorithm_options.amfa.step, optim::AmfaStep::kRootD);
  EXPECT_EQ(out.request.algorithm_options.amfa.brightest, optim::BrightestMove::kStay);
  EXPECT_EQ(out.request.algorithm_options.pso.inertia, 0.5);
  EXPECT_EQ(out.request.start.lat_deg, 17.07);
  EXPECT_EQ(out.result.status, PlanStatus::kFeasible);
  EXPECT_EQ(out.result.message, in.result.message);
  EXPECT_EQ(out.result.collision_cost, in.result.collision_cost);
  EXPECT_EQ(out.result.horizontal_compression, 111.12);
  EXPECT_EQ(out.result.box.z_lo, -3000.0);
  EXPECT_EQ(out.result.start.clearance_m, 800.5);
  EXPECT_EQ(out.result.best, std::optional<std::size_t>(0));
  ASSERT_EQ(out.result.summaries.size(), 2u);
  EXPECT_EQ(out.result.summaries[1].algorithm, "pso");
  EXPECT_EQ(out.result.summaries[0].median_cost, 1235.0);
  EXPECT_DOUBLE_EQ(out.result.summaries[0].mean_seconds, (0.25 + 0.5) / 2.0);
  ASSERT_EQ(out.result.runs.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& a = in.result.runs[i];
    const auto& b = out.result.runs[i];
    EXPECT_EQ(b.algorithm, a.algorithm);
    EXPECT_EQ(b.run, a.run);
    EXPECT_EQ(b.seed, a.seed);
    EXPECT_EQ(b.status, a.status);
    EXPECT_EQ(b.cost.total, a.cost.total);
    EXPECT_EQ(b.cost.evaluating_points_inside, a.cost.evaluating_points_inside);
    EXPECT_EQ(b.length_km, a.length_km);
    EXPECT_EQ(b.check.samples, a.check.samples);
    EXPECT_EQ(b.check.violating_samples, a.check.violating_samples);
    EXPECT_EQ(b.check.min_clearance_m, a.check.min_clearance_m);
    EXPECT_EQ(b.check.min_clearance_at.z, a.check.min_clearance_at.z);
    EXPECT_EQ(b.check.hits_seabed, a.check.hits_seabed);
    EXPECT_EQ(b.evaluations, a.evaluations);
    EXPECT_EQ(b.seconds, a.seconds);
    ASSERT_EQ(b.path.size(), a.path.size());
    for (std::size_t k = 0; k < a.path.size(); ++k) {
      EXPECT_EQ(b.path[k].x, a.path[k].x);  // bit-exact: shortest round-trip digits
      EXPECT_EQ(b.path[k].y, a.path[k].y);
      EXPECT_EQ(b.path[k].z, a.path[k].z);
      EXPECT_EQ(b.geo_path[k].lon_deg, a.geo_path[k].lon_deg);
      EXPECT_EQ(b.geo_path[k].depth_m, a.geo_path[k].depth_m);
    }
    ASSERT_EQ(b.trace.size(), a.trace.size());
    for (std::size_t k = 0; k < a.trace.size(); ++k) {
      EXPECT_EQ(b.trace[k].evaluations, a.trace[k].evaluations);
      EXPECT_EQ(b.trace[k].best, a.trace[k].best);
    }
  }
  // Writing what was read gives the same bytes (the format is stable).
  const fs::path again = fresh_dir("roundtrip-again");
  write_plan_results(again, out);
  EXPECT_EQ(read_file(again / "result.json"), read_file(dir / "result.json"));
  EXPECT_EQ(read_file(again / "runs/pso-001/path.csv"), read_file(dir / "runs/pso-001/path.csv"));
  fs::remove_all(dir);
  fs::remove_all(again);
}

TEST(PlanResults, CsvAndGeoJsonContent) {
  const auto run = make_run("amfa", 0, 0.0);
  EXPECT_EQ(path_csv(run),
            "index,lon_deg,lat_deg,depth_m,x,y,z\n"
            "0,111.1,17.07,300,-100.25,3,-300\n"
            "1,111.8,16.9,123.456789012345,0.1,0.3333333333333333,-123.456789012345\n"
            "2,112.5,16.69,300,100,7,-300\n");
  EXPECT_EQ(trace_csv(run), "evaluations,best_cost\n1,1000000000\n40,550000\n59999,1234.5\n");
  const auto geo = nlohmann::json::parse(path_geojson(run));
  EXPECT_EQ(geo["type"], "FeatureCollection");
  const auto& line = geo["features"][0];
  EXPECT_EQ(line["geometry"]["type"], "LineString");
  EXPECT_EQ(line["geometry"]["coordinates"][1][2].get<double>(), -123.456789012345);
  EXPECT_EQ(line["properties"]["depth_m"][0].get<double>(), 300.0);
  EXPECT_EQ(geo["features"][1]["properties"]["role"], "start");
  EXPECT_EQ(geo["features"][2]["geometry"]["coordinates"][0].get<double>(), 112.5);
  EXPECT_EQ(run_folder("ga", 12), "runs/ga-012");
}

TEST(PlanResults, GeoJsonAcrossTheAntimeridianIsCutThereAndStaysInRange) {
  auto run = make_run("amfa", 0, 0.0);
  // path.csv keeps the region's continuous longitudes; GeoJSON cuts at 180 (RFC 7946 3.1.9).
  run.geo_path = {{179.0, 40.0, 1000.0}, {179.8, 40.2, 1000.0}, {180.4, 40.8, 1600.0}};
  EXPECT_NE(path_csv(run).find("\n2,180.4,40.8,1600,"), std::string::npos) << path_csv(run);
  const auto geo = nlohmann::json::parse(path_geojson(run));
  const auto& g = geo["features"][0]["geometry"];
  ASSERT_EQ(g["type"], "MultiLineString");
  ASSERT_EQ(g["coordinates"].size(), 2u);
  EXPECT_EQ(g["coordinates"][0].back()[0].get<double>(), 180.0);
  EXPECT_NEAR(g["coordinates"][0].back()[1].get<double>(), 40.2 + 0.6 * (0.2 / 0.6), 1e-12);
  EXPECT_NEAR(g["coordinates"][0].back()[2].get<double>(), -1200.0, 1e-9);
  EXPECT_EQ(g["coordinates"][1][0][0].get<double>(), -180.0);
  EXPECT_NEAR(g["coordinates"][1][1][0].get<double>(), -179.6, 1e-12);
  // Every position is in [−180, 180], the goal too.
  EXPECT_NEAR(geo["features"][2]["geometry"]["coordinates"][0].get<double>(), -179.6, 1e-12);
  EXPECT_EQ(geo["features"][0]["properties"]["depth_m"].size(), 3u);  // the path's own points
}

TEST(PlanResults, InvalidStartWritesOnlyResultJson) {
  const fs::path dir = fresh_dir("invalid");
  PlanRecord rec = make_record();
  rec.result.status = PlanStatus::kInvalidStart;
  rec.result.message = "invalid start: depth 1001 m is below the seabed";
  rec.result.runs.clear();
  rec.result.summaries.clear();
  rec.result.best.reset();
  write_plan_results(dir, rec);
  EXPECT_TRUE(fs::exists(dir / "result.json"));
  EXPECT_FALSE(fs::exists(dir / "path.csv"));
  EXPECT_FALSE(fs::exists(dir / "runs"));
  const PlanRecord out = load_plan_results(dir);
  EXPECT_EQ(out.result.status, PlanStatus::kInvalidStart);
  EXPECT_EQ(out.result.message, rec.result.message);
  EXPECT_FALSE(out.result.best.has_value());
  EXPECT_TRUE(out.result.runs.empty());
  fs::remove_all(dir);
}

std::string load_error(const fs::path& dir) {
  try {
    (void)load_plan_results(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PlanResults, ReaderErrorsNameFileAndKey) {
  const fs::path dir = fresh_dir("errors");
  write_plan_results(dir, make_record());
  const std::string json_path = (dir / "result.json").string();
  const std::string good = read_file(dir / "result.json");

  auto j = nlohmann::ordered_json::parse(good);
  j["runs"][2]["cost"]["total"] = "cheap";
  write_file_atomically(dir / "result.json", j.dump());
  EXPECT_EQ(load_error(dir),
            json_path + ": error: runs[2].cost.total: expected a number, got \"cheap\"");

  j = nlohmann::ordered_json::parse(good);
  j["request"].erase("seed");
  write_file_atomically(dir / "result.json", j.dump());
  EXPECT_EQ(load_error(dir), json_path + ": error: request.seed: missing");

  j = nlohmann::ordered_json::parse(good);
  j["format_version"] = 99;
  write_file_atomically(dir / "result.json", j.dump());
  EXPECT_EQ(load_error(dir), json_path + ": error: format_version: expected 1 to 3, got 99");

  write_file_atomically(dir / "result.json", std::string("{\"format\": \"other\"}"));
  EXPECT_EQ(load_error(dir),
            json_path + ": error: format: expected \"auvplan.plan\" (not an auvplan plan result)");

  write_file_atomically(dir / "result.json", std::string("{not json"));
  EXPECT_EQ(load_error(dir).rfind(json_path + ": error: not valid JSON: ", 0), 0u);

  write_file_atomically(dir / "result.json", good);
  write_file_atomically(dir / "runs/amfa-001/path.csv",
                        std::string("index,lon_deg,lat_deg,depth_m,x,y,z\n0,1,2,3,4,5,six\n"));
  EXPECT_EQ(load_error(dir),
            (dir / "runs/amfa-001/path.csv").string() + ":2: error: expected a number, got 'six'");

  fs::remove(dir / "runs/amfa-001/path.csv");
  EXPECT_EQ(load_error(dir), (dir / "runs/amfa-001/path.csv").string() +
                                 ": error: cannot read: No such file or directory");

  EXPECT_EQ(load_error(dir / "nowhere").rfind((dir / "nowhere/result.json").string(), 0), 0u);
  fs::remove_all(dir);
}

// Every field of every options struct, each set away from its default, survives the file.
optim::AlgorithmOptions every_option_changed() {
  optim::AlgorithmOptions o;
  o.population = 17;
  o.amfa = {0.5,
            0.1,
            0.2,
            1.5,
            0.05,
            optim::AmfaStep::kFixed,
            optim::AttractionSign::kLiteral,
            optim::DistanceMetric::kNormalized,
            false,
            optim::BrightestMove::kStay,
            optim::FireflyEvaluation::kEachSweep,
            optim::RepairMemory::kBaldwinian};
  o.fa = {2.0, 0.01, 0.25, optim::DistanceMetric::kNormalized,
          optim::FireflyEvaluation::kEachSweep};
  o.pso = {
      0.5, 2.0, 2.05, 0.2, optim::PsoVelocityLimit::kHalfRange, optim::RepairMemory::kBaldwinian};
  o.ga = {16, 0.9, 0.01, optim::GaMutation::kPerBit, false, optim::GaFitness::kInverse};
  return o;
}

TEST(PlanAlgorithmJson, EveryOptionFieldRoundTrips) {
  const optim::AlgorithmOptions in = every_option_changed();
  const PlanJson j = algorithm_options_json(in, {"ga", "pso", "fa", "amfa", "ompl-rrtstar"});
  EXPECT_FALSE(j.contains("ompl-rrtstar"));  // no options of ours
  EXPECT_EQ(j["amfa"]["repair"], "baldwinian");
  EXPECT_EQ(j["pso"]["velocity_limit"], "half_range");
  EXPECT_EQ(j["ga"]["mutation"], "per_bit");
  // Fields in struct order, so a file reads like the scenario's planner.amfa.
  EXPECT_EQ(j["amfa"].begin().key(), "beta0");
  EXPECT_EQ(j["amfa"].size(), 12u);
  EXPECT_EQ(j["fa"].size(), 5u);
  EXPECT_EQ(j["pso"].size(), 6u);
  EXPECT_EQ(j["ga"].size(), 6u);
  const PlanJsonReader r("x.json");
  const optim::AlgorithmOptions out =
      read_algorithm_options_json(r, PlanJson::parse(j.dump()), "opts", kPlanFormatVersion);
  EXPECT_EQ(algorithm_options_json(out, {"ga", "pso", "fa", "amfa"}).dump(), j.dump());
  EXPECT_EQ(out.amfa.evaluation, optim::FireflyEvaluation::kEachSweep);
  EXPECT_EQ(out.pso.repair, optim::RepairMemory::kBaldwinian);
  EXPECT_EQ(out.ga.bits_per_variable, 16);
}

TEST(PlanAlgorithmJson, Version1FilesMayLackTheNewFieldsVersion2MayNot) {
  PlanJson j = algorithm_options_json(every_option_changed(), {"amfa", "ga"});
  j["amfa"].erase("repair");
  j["ga"].erase("mutation");
  const PlanJsonReader r("x.json");
  const auto old = read_algorithm_options_json(r, j, "opts", 1);
  EXPECT_EQ(old.amfa.repair, optim::RepairMemory::kLamarckian);  // today's default
  EXPECT_EQ(old.ga.mutation, optim::GaMutation::kPerVariable);
  EXPECT_EQ(old.ga.fitness, optim::GaFitness::kInverse);  // present: read
  try {
    (void)read_algorithm_options_json(r, j, "opts", 2);
    FAIL() << "accepted a version 2 block without amfa.repair";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "x.json: error: opts.amfa.repair: missing");
  }
  j = algorithm_options_json(every_option_changed(), {"pso"});
  j["pso"]["velocity_limit"] = "range";
  try {
    (void)read_algorithm_options_json(r, j, "opts", 2);
    FAIL() << "accepted an unknown velocity_limit";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "x.json: error: opts.pso.velocity_limit: unknown value 'range' (expected one of: "
                 "magnitude, half_range)");
  }
}

TEST(PlanResults, OmplSettingsAreRecordedWhenAPeerRan) {
  const fs::path dir = fresh_dir("ompl");
  PlanRecord rec = make_record();
  write_plan_results(dir, rec);
  EXPECT_FALSE(nlohmann::json::parse(read_file(dir / "result.json"))["request"].contains("ompl"));

  rec.request.algorithms = {"amfa", "ompl-rrtstar"};
  rec.result.runs[2].algorithm = rec.result.runs[3].algorithm = "ompl-rrtstar";
  rec.result.summaries[1].algorithm = "ompl-rrtstar";
  rec.ompl = {2.5, "amfa", 200000, true, 0.3, 4.0, 2.0, 50.0};
  write_plan_results(dir, rec);
  const auto j = nlohmann::ordered_json::parse(read_file(dir / "result.json"));
  EXPECT_EQ(j["request"]["ompl"].dump(),
            R"({"time_limit_s":2.5,"match_time_of":"amfa","max_states_checked":200000,)"
            R"("simplify":true,"simplify_share":0.3,"motion_step_m":4.0,"safety_margin_m":2.0,)"
            R"("range_m":50.0})");
  const PlanRecord out = load_plan_results(dir);
  EXPECT_EQ(out.ompl.time_limit_s, 2.5);
  EXPECT_EQ(out.ompl.match_time_of, "amfa");
  EXPECT_EQ(out.ompl.max_states_checked, 200000u);
  EXPECT_TRUE(out.ompl.simplify);
  EXPECT_EQ(out.ompl.simplify_share, 0.3);
  EXPECT_EQ(out.ompl.motion_step_m, 4.0);
  EXPECT_EQ(out.ompl.safety_margin_m, 2.0);
  EXPECT_EQ(out.ompl.range_m, 50.0);

  auto broken = j;
  broken["request"].erase("ompl");
  write_file_atomically(dir / "result.json", broken.dump());
  EXPECT_EQ(load_error(dir), (dir / "result.json").string() +
                                 ": error: request.ompl: missing (the request runs OMPL planners)");
  fs::remove_all(dir);
}

TEST(PlanResults, Version1FileIsStillRead) {
  const fs::path dir = fresh_dir("version1");
  write_plan_results(dir, make_record());
  auto j = nlohmann::ordered_json::parse(read_file(dir / "result.json"));
  j["format_version"] = 1;
  j["request"]["algorithm_options"]["amfa"].erase("repair");
  j["request"]["algorithm_options"]["pso"].erase("velocity_limit");
  j["request"]["algorithm_options"]["pso"].erase("repair");
  write_file_atomically(dir / "result.json", j.dump());
  const PlanRecord out = load_plan_results(dir);
  EXPECT_EQ(out.request.algorithm_options.amfa.step, optim::AmfaStep::kRootD);
  EXPECT_EQ(out.request.algorithm_options.pso.velocity_limit, optim::PsoVelocityLimit::kMagnitude);
  fs::remove_all(dir);
}

TEST(PlanResults, MetricsFilesHoldOneRowPerRun) {
  const fs::path dir = fresh_dir("metrics");
  write_plan_results(dir, make_record());
  const std::string csv = read_file(dir / "metrics.csv");
  EXPECT_EQ(csv.rfind("algorithm,run,status,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);  // header + 4 runs
  EXPECT_NE(csv.find("\npso,1,infeasible,"), std::string::npos) << csv;
  const std::string md = read_file(dir / "metrics.md");
  EXPECT_NE(md.find("| AMFA"), std::string::npos) << md;
  fs::remove_all(dir);
}

// write_plan_results() writes; what an earlier plan into the same folder left goes with the output
// folder's transaction (core/output_folder.h), by its manifest: never a folder or file merely
// named like an output (issue 16: a user's runs/survey-2024/notes.txt was deleted).
void write_through_transaction(const fs::path& dir, const PlanRecord& record) {
  FolderTransaction tx = FolderTransaction::begin(dir);
  write_plan_results(tx.staging(), record);
  tx.commit();
}

TEST(PlanResults, ReplanningRemovesWhatTheEarlierPlanWroteAndNothingElse) {
  const fs::path dir = fresh_dir("stale");
  PlanRecord big = make_record();
  big.result.runs.push_back(make_run("ga", 0, 4.0));
  big.result.runs.push_back(make_run("amfa", 1000, 5.0));  // 4 digits: runs/amfa-1000
  write_through_transaction(dir, big);
  ASSERT_TRUE(fs::exists(dir / "runs/ga-000/path.csv"));
  ASSERT_TRUE(fs::exists(dir / "runs/amfa-1000"));
  // The user's, whatever their names look like: kept whatever the new plan writes.
  fs::create_directories(dir / "runs/notes");
  fs::create_directories(dir / "runs/amfa-12");
  write_file_atomically(dir / "runs/survey-2024/notes.txt", std::string("survey\n"));
  write_file_atomically(dir / "runs/pso-007.txt", std::string("a file, not a folder\n"));
  write_file_atomically(dir / "runs/ga-000/remark.txt", std::string("inside a run folder\n"));
  write_file_atomically(dir / "keep.txt", std::string("mine\n"));

  PlanRecord small = make_record();
  small.result.runs.resize(3);  // amfa-000, amfa-001, pso-000
  write_through_transaction(dir, small);
  EXPECT_TRUE(fs::exists(dir / "runs/amfa-000/path.csv"));
  EXPECT_TRUE(fs::exists(dir / "runs/amfa-001/trace.csv"));
  EXPECT_TRUE(fs::exists(dir / "runs/pso-000/path.geojson"));
  EXPECT_FALSE(fs::exists(dir / "runs/pso-001"));
  EXPECT_FALSE(fs::exists(dir / "runs/ga-000/path.csv"));
  EXPECT_FALSE(fs::exists(dir / "runs/amfa-1000"));
  EXPECT_TRUE(fs::exists(dir / "runs/notes"));
  EXPECT_TRUE(fs::exists(dir / "runs/amfa-12"));
  EXPECT_EQ(read_file(dir / "runs/survey-2024/notes.txt"), "survey\n");
  EXPECT_TRUE(fs::exists(dir / "runs/pso-007.txt"));
  EXPECT_EQ(read_file(dir / "runs/ga-000/remark.txt"), "inside a run folder\n");
  EXPECT_TRUE(fs::exists(dir / "keep.txt"));
  fs::remove_all(dir);
}

TEST(PlanResults, AnInvalidEndpointRemovesAnEarlierPlansOutputsButNotTheUsers) {
  const fs::path dir = fresh_dir("stale-top");
  // A user's file named like an output, in a folder no plan wrote yet (issue 16).
  write_file_atomically(dir / "notes/metrics.md", std::string("mine\n"));
  write_file_atomically(dir / "path.csv", std::string("a user's own path\n"));
  PlanRecord invalid = make_record();
  invalid.result.runs.clear();
  invalid.result.summaries.clear();
  invalid.result.best.reset();
  invalid.result.status = planning::PlanStatus::kInvalidStart;
  write_through_transaction(dir, invalid);
  EXPECT_EQ(read_file(dir / "path.csv"), "a user's own path\n");
  EXPECT_EQ(read_file(dir / "notes/metrics.md"), "mine\n");
  fs::remove(dir / "path.csv");

  write_through_transaction(dir, make_record());
  ASSERT_TRUE(fs::exists(dir / "path.csv"));
  ASSERT_TRUE(fs::exists(dir / "metrics.csv"));
  write_through_transaction(dir, invalid);
  EXPECT_TRUE(fs::exists(dir / "result.json"));
  for (const char* gone : {"path.csv", "path.geojson", "trace.csv", "summary.csv", "metrics.csv",
                           "metrics.md", "runs/amfa-000"}) {
    EXPECT_FALSE(fs::exists(dir / gone)) << gone;
  }
  EXPECT_EQ(read_file(dir / "notes/metrics.md"), "mine\n");
  EXPECT_EQ(load_plan_results(dir).result.status, planning::PlanStatus::kInvalidStart);
  fs::remove_all(dir);
}

TEST(PlanResults, FrameIsRecordedAndOlderFilesReadAsTheLegacyFrame) {
  const fs::path dir = fresh_dir("frame");
  PlanRecord rec = make_record();
  rec.result.projection = Projection::kAzimuthalEquidistant;
  rec.result.scale_error = 0.0378;
  write_plan_results(dir, rec);
  const PlanRecord out = load_plan_results(dir);
  EXPECT_EQ(out.result.projection, Projection::kAzimuthalEquidistant);
  EXPECT_EQ(out.result.scale_error, 0.0378);
  EXPECT_FALSE(out.legacy_geography);
  auto j = nlohmann::ordered_json::parse(read_file(dir / "result.json"));
  j["format_version"] = 2;
  j["frame"].erase("projection");
  j["frame"].erase("scale_error");
  write_file_atomically(dir / "result.json", j.dump());
  const PlanRecord old = load_plan_results(dir);
  EXPECT_TRUE(old.legacy_geography);
  EXPECT_EQ(old.result.projection, Projection::kEquirectangular);
  j["format_version"] = 3;
  j["frame"]["projection"] = "mercator";
  j["frame"]["scale_error"] = 0.0;
  write_file_atomically(dir / "result.json", j.dump());
  EXPECT_EQ(load_error(dir), (dir / "result.json").string() +
                                 ": error: frame.projection: expected azimuthal_equidistant or "
                                 "equirectangular, got \"mercator\"");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace auvplan::results
