// SPDX-License-Identifier: MIT
// End-to-end tests of `auvplan check`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "run_cli.h"

namespace auvplan::testing {
namespace {

namespace fs = std::filesystem;

std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir)) names.insert(e.path().string());
  return names;
}

TEST(CheckCommand, ValidScenarioPrintsTheResolvedScenario) {
  const auto r = run_auvplan({"check", "tests/data/scenarios/valid/minimal.yaml"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out.rfind("name: \"minimal\"\n", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("\n  population: 40\n  evaluations: 60000\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n  resistance: 0.9553\n"), std::string::npos) << r.out;
}

TEST(CheckCommand, ResolvedOutputChecksAgainToTheSameText) {
  const std::string dir = make_temp_dir("check-roundtrip");
  const auto first = run_auvplan({"check", "scenarios/paper-exp2.yaml"});
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string resolved = dir + "/resolved.yaml";
  std::ofstream(resolved) << first.out;
  const auto second = run_auvplan({"check", resolved});
  EXPECT_EQ(second.exit_code, 0) << second.err;
  EXPECT_EQ(second.out, first.out);
  fs::remove_all(dir);
}

TEST(CheckCommand, EveryShippedScenarioIsValid) {
  std::vector<std::string> args = {"check", "--quiet"};
  std::string expected;
  std::set<std::string> files;
  for (const auto& e : fs::directory_iterator(AUVPLAN_SOURCE_DIR "/scenarios")) {
    if (e.path().extension() == ".yaml") files.insert("scenarios/" + e.path().filename().string());
  }
  ASSERT_GE(files.size(), 6u);
  for (const auto& f : files) {
    args.push_back(f);
    expected += f + ": ok\n";
  }
  const auto r = run_auvplan(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, expected);
}

TEST(CheckCommand, SeveralFilesGetAHeaderEach) {
  const auto r = run_auvplan(
      {"check", "tests/data/scenarios/valid/minimal.yaml", "scenarios/tiny-ridge.yaml"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("# tests/data/scenarios/valid/minimal.yaml\nname: \"minimal\"\n", 0), 0u);
  EXPECT_NE(r.out.find("\n# scenarios/tiny-ridge.yaml\nname: \"tiny-ridge\"\n"), std::string::npos);
}

TEST(CheckCommand, InvalidScenarioExitsTwoWithTheMessageOnStderr) {
  const auto r = run_auvplan({"check", "tests/data/scenarios/invalid/unknown-key.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err,
            "tests/data/scenarios/invalid/unknown-key.yaml:7:3: error: planner: "
            "unknown key 'populaton' (did you mean 'population'? valid keys: profile, algorithms, "
            "population, evaluations, runs, seed, use_improve, amfa, fa, pso, ga, ompl)\n");
}

TEST(CheckCommand, EveryFileIsCheckedEvenAfterAnInvalidOne) {
  const auto r = run_auvplan({"check", "--quiet", "tests/data/scenarios/invalid/nan.yaml",
                              "tests/data/scenarios/valid/minimal.yaml", "no-such.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "tests/data/scenarios/valid/minimal.yaml: ok\n");
  EXPECT_EQ(r.err,
            "tests/data/scenarios/invalid/nan.yaml:7:20: error: vehicle.min_clearance_m: "
            "expected a finite number, got '.nan'\n"
            "no-such.yaml: error: cannot read: No such file or directory\n");
}

TEST(CheckCommand, EveryInvalidFixtureIsRejectedCleanlyAndWritesNothing) {
  // Copies of the fixtures in a fresh folder: after `check`, the folder holds exactly the copies.
  const std::string dir = make_temp_dir("check-invalid");
  std::vector<std::string> args = {"check"};
  std::size_t count = 0;
  for (const auto& e : fs::directory_iterator(AUVPLAN_SOURCE_DIR "/tests/data/scenarios/invalid")) {
    if (e.path().extension() != ".yaml") continue;
    fs::copy_file(e.path(), dir / e.path().filename());
    args.push_back((dir / e.path().filename()).string());
    ++count;
  }
  const auto before = listing(dir);
  const auto r = run_auvplan(args);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  std::size_t lines = 0;
  std::istringstream err(r.err);
  for (std::string line; std::getline(err, line); ++lines) {
    EXPECT_EQ(line.rfind(dir + "/", 0), 0u) << line;
    EXPECT_NE(line.find(": error: "), std::string::npos) << line;
    EXPECT_EQ(line.find("bad conversion"), std::string::npos) << line;
    EXPECT_EQ(line.find("yaml-cpp"), std::string::npos) << line;
  }
  EXPECT_EQ(lines, count);
  EXPECT_EQ(listing(dir), before);
  fs::remove_all(dir);
}

TEST(CheckCommand, ValidCheckWritesNothing) {
  const std::string dir = make_temp_dir("check-valid");
  fs::copy_file(AUVPLAN_SOURCE_DIR "/scenarios/tiny-ridge.yaml", dir + "/tiny-ridge.yaml");
  const auto before = listing(dir);
  const auto r = run_auvplan({"check", dir + "/tiny-ridge.yaml"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(listing(dir), before);
  EXPECT_EQ(slurp(dir + "/tiny-ridge.yaml"),
            slurp(AUVPLAN_SOURCE_DIR "/scenarios/tiny-ridge.yaml"));
  fs::remove_all(dir);
}

TEST(CheckCommand, UsageErrors) {
  const auto none = run_auvplan({"check"});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_EQ(
      none.err,
      "auvplan check: missing argument; usage: auvplan check [--quiet] SCENARIO... (run 'auvplan "
      "check --help' for the options)\n");
  const auto bad = run_auvplan({"check", "--quite", "scenarios/tiny-ridge.yaml"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(
      bad.err,
      "auvplan check: unknown option '--quite' (run 'auvplan check --help' for the options)\n");
}

TEST(CheckCommand, HelpDescribesTheCommand) {
  const auto r = run_auvplan({"check", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("usage: auvplan check [--quiet] SCENARIO...\n", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("--quiet"), std::string::npos);
  EXPECT_NE(r.out.find("Exit status: 0 when every file is valid, 2 when any is not."),
            std::string::npos);
}

}  // namespace
}  // namespace auvplan::testing
