// SPDX-License-Identifier: MIT
// End-to-end tests of `auvplan plan` on the tiny scenarios (a few hundred milliseconds each).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "run_cli.h"

namespace auvplan::testing {
namespace {

namespace fs = std::filesystem;

nlohmann::json result_json(const fs::path& dir) {
  return nlohmann::json::parse(slurp(dir / "result.json"));
}

TEST(PlanCommand, TinyRidgeWritesAFeasibleResultFolder) {
  const fs::path dir = fs::path(make_temp_dir("plan-tiny")) / "out";
  const auto r =
      run_auvplan({"plan", "scenarios/tiny-ridge.yaml", "-o", dir.string(), "--threads", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("feasible: feasible path found (amfa run 0)", 0), 0u) << r.out;
  EXPECT_NE(r.err.find("plan tiny-ridge: 1/1 (100%)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" amfa run 0: feasible, cost "), std::string::npos) << r.err;
  for (const char* f : {"result.json", "summary.csv", "metrics.csv", "metrics.md", "path.csv",
                        "path.geojson", "trace.csv", "runs/amfa-000/path.csv",
                        "runs/amfa-000/path.geojson", "runs/amfa-000/trace.csv"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  const auto j = result_json(dir);
  EXPECT_EQ(j["status"], "feasible");
  EXPECT_EQ(j["scenario"]["name"], "tiny-ridge");
  EXPECT_EQ(j["scenario"]["file"], "scenarios/tiny-ridge.yaml");
  EXPECT_EQ(j["scenario"]["sha256"].get<std::string>().size(), 64u);
  EXPECT_EQ(j["tool"]["version"], "0.1.0");
  EXPECT_EQ(j["request"]["max_evaluations"], 2000);
  EXPECT_EQ(j["request"]["algorithm_options"]["population"], 12);
  const auto& run = j["runs"][0];
  EXPECT_EQ(run["evaluations"], 2000);
  EXPECT_TRUE(run["check"]["collision_free"].get<bool>());
  EXPECT_GE(run["check"]["min_clearance_m"].get<double>(), 20.0);
  // The ridge's crest is ~400 m deep and the ends 600 m: the path must rise over it.
  EXPECT_LT(run["check"]["min_depth_m"].get<double>(), 420.0);
  // 8 route points + start + goal, under the header.
  const std::string csv = slurp(dir / "path.csv");
  EXPECT_EQ(csv.rfind("index,lon_deg,lat_deg,depth_m,x,y,z\n0,0.005,0.025,600,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 11);
  EXPECT_EQ(slurp(dir / "path.csv"), slurp(dir / "runs/amfa-000/path.csv"));
  const auto geo = nlohmann::json::parse(slurp(dir / "path.geojson"));
  EXPECT_EQ(geo["features"][0]["geometry"]["coordinates"].size(), 10u);
  EXPECT_EQ(geo["features"][0]["geometry"]["coordinates"][0][2].get<double>(), -600.0);
  fs::remove_all(dir.parent_path());
}

TEST(PlanCommand, SeveralAlgorithmsAndRunsGivePerRunFoldersAndASummary) {
  const fs::path dir = fs::path(make_temp_dir("plan-multi")) / "out";
  const auto r =
      run_auvplan({"plan", "scenarios/tiny-ridge.yaml", "-o", dir.string(), "--algorithm",
                   "amfa,pso", "--runs", "2", "--evaluations", "600", "--seed", "9"});
  ASSERT_LE(r.exit_code, 1) << r.err;
  for (const char* f : {"runs/amfa-000", "runs/amfa-001", "runs/pso-000", "runs/pso-001"}) {
    EXPECT_TRUE(fs::exists(dir / f / "trace.csv")) << f;
  }
  const auto j = result_json(dir);
  EXPECT_EQ(j["runs"].size(), 4u);
  EXPECT_EQ(j["summary"].size(), 2u);
  EXPECT_EQ(j["summary"][1]["algorithm"], "pso");
  EXPECT_EQ(j["request"]["seed"], 9);
  EXPECT_EQ(j["runs"][3]["evaluations"], 600);
  const std::string summary = slurp(dir / "summary.csv");
  EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 3) << summary;
  EXPECT_NE(r.err.find("plan tiny-ridge: 4/4 (100%)"), std::string::npos) << r.err;
  fs::remove_all(dir.parent_path());
}

TEST(PlanCommand, ResultsDoNotDependOnThreads) {
  const std::string base = make_temp_dir("plan-threads");
  const fs::path one = fs::path(base) / "one", two = fs::path(base) / "two";
  const std::vector<std::string> common = {
      "plan", "scenarios/tiny-ridge.yaml", "--runs", "3", "--evaluations", "500"};
  auto with = [&](const fs::path& dir, const char* threads) {
    auto args = common;
    args.insert(args.end(), {"-o", dir.string(), "--threads", threads});
    return run_auvplan(args);
  };
  ASSERT_LE(with(one, "1").exit_code, 1);
  ASSERT_LE(with(two, "2").exit_code, 1);
  auto a = result_json(one), b = result_json(two);
  EXPECT_EQ(a["timing"]["threads"], 1);
  a.erase("timing");  // wall-clock seconds and the thread count: the only expected differences
  b.erase("timing");
  EXPECT_EQ(a.dump(), b.dump());
  for (const char* f :
       {"runs/amfa-000/path.csv", "runs/amfa-002/trace.csv", "summary.csv", "path.geojson"}) {
    EXPECT_EQ(slurp(one / f), slurp(two / f)) << f;
  }
  fs::remove_all(base);
}

TEST(PlanCommand, InvalidStartIsAResultWithExitOne) {
  const fs::path dir = fs::path(make_temp_dir("plan-invalid")) / "out";
  const auto r =
      run_auvplan({"plan", "tests/data/planning/invalid-start.yaml", "-o", dir.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.out.rfind("invalid_start: invalid start: depth 1200 m is below the seabed", 0), 0u)
      << r.out;
  const auto j = result_json(dir);
  EXPECT_EQ(j["status"], "invalid_start");
  EXPECT_TRUE(j["runs"].empty());
  EXPECT_FALSE(j["endpoints"]["start"]["valid"].get<bool>());
  EXPECT_FALSE(fs::exists(dir / "path.csv"));
  fs::remove_all(dir.parent_path());
}

TEST(PlanCommand, BadInputExitsTwoAndWritesNothing) {
  const fs::path base = make_temp_dir("plan-bad");
  const fs::path dir = base / "out";
  struct Case {
    std::vector<std::string> args;
    std::string error;
  };
  const std::vector<Case> cases = {
      {{"plan", "tests/data/planning/bad-key.yaml", "-o", dir.string()},
       "tests/data/planning/bad-key.yaml:8:3: error: planner: unknown key "
       "'populaton'"},
      {{"plan", "scenarios/tiny-ridge.yaml", "-o", dir.string(), "--algorithm", "amfa,psoo"},
       "auvplan plan: --algorithm: unknown value 'psoo' (expected one of: amfa, fa, pso, ga, "
       "ompl-rrtconnect, ompl-rrtstar, ompl-informedrrtstar, ompl-bitstar)\n"},
      {{"plan", "scenarios/tiny-ridge.yaml", "-o", dir.string(), "--runs", "0"},
       "auvplan plan: --runs: expected an integer in [1, 10000], got 0\n"},
      {{"plan", "scenarios/tiny-ridge.yaml", "-o", dir.string(), "--evaluations", "5"},
       "auvplan plan: --evaluations: expected at least the population (12), got 5\n"},
      {{"plan", "scenarios/tiny-ridge.yaml", "-o", dir.string(), "--seed", "x"},
       "auvplan plan: --seed: expected a non-negative integer, got 'x'\n"},
      {{"plan", "no/such.yaml", "-o", dir.string()}, "no/such.yaml: error: cannot read"},
      {{"plan", "-o", dir.string()},
       "auvplan plan: missing argument; usage: auvplan plan SCENARIO"},
      {{"plan", "scenarios/tiny-ridge.yaml", "--frobnicate"},
       "auvplan plan: unknown option '--frobnicate'"},
  };
  for (const auto& c : cases) {
    const auto r = run_auvplan(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.error;
    // The message starts its line: the location first, as editors' problem matchers want it.
    const std::size_t at = r.err.find(c.error);
    ASSERT_NE(at, std::string::npos) << r.err;
    EXPECT_TRUE(at == 0 || r.err[at - 1] == '\n') << r.err;
    EXPECT_FALSE(fs::exists(dir)) << c.error;
  }
  // An output path that is a file.
  const fs::path file = base / "taken";
  std::ofstream(file) << "x";
  const auto r = run_auvplan({"plan", "scenarios/tiny-ridge.yaml", "-o", file.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, file.string() + ": error: the output path exists and is not a folder\n");
  EXPECT_EQ(slurp(file), "x");
  fs::remove_all(base);
}

// tiny-ridge with a planner section of the test's choosing.
std::string tiny_ridge_with(const std::string& planner) {
  std::string text = slurp("scenarios/tiny-ridge.yaml");
  const std::size_t at = text.find("planner:\n");
  const std::size_t end = text.find("render:\n");
  return text.substr(0, at) + planner + text.substr(end);
}

TEST(PlanCommand, OmplSettingsComeFromTheScenarioAndFlagsOverrideThem) {
  const fs::path base = make_temp_dir("plan-ompl");
  const fs::path scenario = base / "peers.yaml";
  // max_states_checked bounds each OMPL run, so the test does not wait for the time limit.
  std::ofstream(scenario) << tiny_ridge_with(
      "planner:\n"
      "  algorithms: [amfa, ompl-rrtconnect]\n"
      "  population: 12\n"
      "  evaluations: 600\n"
      "  ompl:\n"
      "    time_limit_s: 5\n"
      "    max_states_checked: 3000\n"
      "    safety_margin_m: 2.5\n"
      "    motion_step_m: 7\n");
  const fs::path dir = base / "out";
  const auto r = run_auvplan(
      {"plan", scenario.string(), "-o", dir.string(), "--no-figures", "--ompl-simplify"});
  ASSERT_LE(r.exit_code, 1) << r.err;
  const auto j = result_json(dir);
  const auto& ompl = j["request"]["ompl"];
  EXPECT_EQ(ompl["time_limit_s"], 5.0);
  EXPECT_EQ(ompl["max_states_checked"], 3000);
  EXPECT_EQ(ompl["safety_margin_m"], 2.5);
  EXPECT_EQ(ompl["motion_step_m"], 7.0);
  EXPECT_TRUE(ompl["simplify"].get<bool>());  // --ompl-simplify
  EXPECT_EQ(ompl["match_time_of"], "");
  const std::string yaml = j["scenario"]["resolved_yaml"];
  EXPECT_NE(yaml.find("  algorithms: [amfa, ompl-rrtconnect]\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("  ompl:\n    time_limit_s: 5\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("    simplify: true\n"), std::string::npos) << yaml;
  ASSERT_EQ(j["runs"].size(), 2u);
  EXPECT_EQ(j["runs"][1]["algorithm"], "ompl-rrtconnect");
  EXPECT_GT(j["runs"][1]["evaluations"].get<int>(), 0);  // states checked
  // metrics.csv and metrics.md cover both algorithms.
  const std::string metrics = slurp(dir / "metrics.csv");
  EXPECT_EQ(std::count(metrics.begin(), metrics.end(), '\n'), 3) << metrics;
  EXPECT_NE(metrics.find("\nompl-rrtconnect,0,"), std::string::npos) << metrics;
  EXPECT_NE(slurp(dir / "metrics.md").find("OMPL RRT-Connect"), std::string::npos);

  // --ompl-time and --ompl-match override the file; the resolved scenario says so.
  const auto again = run_auvplan({"plan", scenario.string(), "-o", dir.string(), "--no-figures",
                                  "--ompl-time", "0.5", "--ompl-match", "amfa", "--runs", "1"});
  ASSERT_LE(again.exit_code, 1) << again.err;
  const auto k = result_json(dir);
  EXPECT_EQ(k["request"]["ompl"]["time_limit_s"], 0.5);
  EXPECT_EQ(k["request"]["ompl"]["match_time_of"], "amfa");
  EXPECT_FALSE(k["request"]["ompl"]["simplify"].get<bool>());
  const std::string yaml2 = k["scenario"]["resolved_yaml"];
  EXPECT_NE(yaml2.find("    match_time_of: \"amfa\"\n"), std::string::npos) << yaml2;
  fs::remove_all(base);
}

TEST(PlanCommand, ReplanningIntoTheSameFolderRemovesStaleRunFolders) {
  const fs::path base = make_temp_dir("plan-stale");
  const fs::path dir = base / "out";
  ASSERT_LE(run_auvplan({"plan", "scenarios/tiny-ridge.yaml", "-o", dir.string(), "--no-figures",
                         "--algorithm", "amfa,pso", "--runs", "3", "--evaluations", "300"})
                .exit_code,
            1);
  ASSERT_TRUE(fs::exists(dir / "runs/pso-002"));
  ASSERT_LE(run_auvplan({"plan", "scenarios/tiny-ridge.yaml", "-o", dir.string(), "--no-figures",
                         "--runs", "2", "--evaluations", "300"})
                .exit_code,
            1);
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir / "runs")) {
    left.push_back(e.path().filename().string());
  }
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"amfa-000", "amfa-001"}));
  fs::remove_all(base);
}

TEST(PlanCommand, HelpListsOptionsAndExitStatus) {
  const auto r = run_auvplan({"plan", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  for (const char* s : {"--algorithm", "--runs", "--seed", "--threads", "--evaluations",
                        "-o, --output", "Exit status"}) {
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  }
}

}  // namespace
}  // namespace auvplan::testing
