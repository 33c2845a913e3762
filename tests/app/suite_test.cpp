// SPDX-License-Identifier: MIT
// The benchmark suite in scenarios/suite/ (issue 14): every file loads; there are at least 12
// scenarios on ETOPO5 relief and 3 synthetic ones, each described; reference.csv gives each one
// best-known length at least 3 % above its straight (geodesic) line; and that straight line is
// really blocked: the 2-point path fails the planner's final check. Cheap: no optimizer runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "app/run_plan.h"
#include "planning/path_geo.h"
#include "planning/path_problem.h"
#include "planning/planner.h"
#include "results/sweep_results.h"
#include "terrain/bathymetry_source.h"

namespace auvplan::app {
namespace {

namespace fs = std::filesystem;

const fs::path kSuite = fs::path(AUVPLAN_SOURCE_DIR) / "scenarios/suite";

// The suite's scenario files, sorted.
std::vector<fs::path> suite_files() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(kSuite)) {
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(BenchmarkSuite, HasTwelveEtopo5AndThreeSyntheticScenariosEachDescribed) {
  int etopo5 = 0;
  int synthetic = 0;
  std::set<std::string> names;
  for (const fs::path& file : suite_files()) {
    SCOPED_TRACE(file.string());
    const PlanJob job = prepare_plan(file, {}, 1);
    EXPECT_TRUE(names.insert(job.scenario.name).second) << "name used twice";
    EXPECT_EQ(job.scenario.name, file.stem().string());
    EXPECT_GE(job.scenario.description.size(), 80u) << "a paragraph saying what makes it hard";
    etopo5 += std::holds_alternative<terrain::Etopo5Source>(job.scenario.bathymetry);
    synthetic += std::holds_alternative<terrain::SyntheticSource>(job.scenario.bathymetry);
  }
  EXPECT_GE(etopo5, 12);
  EXPECT_GE(synthetic, 3);
}

TEST(BenchmarkSuite, ReferenceListsEveryScenarioOnceAtLeastThreePercentAboveTheStraightLine) {
  const std::map<std::string, results::ReferenceLength> refs =
      results::load_reference_lengths(kSuite / "reference.csv");  // throws on a duplicate
  std::set<std::string> names;
  for (const fs::path& file : suite_files()) {
    const PlanJob job = prepare_plan(file, {}, 1);
    SCOPED_TRACE(job.scenario.name);
    names.insert(job.scenario.name);
    const auto it = refs.find(job.scenario.name);
    ASSERT_NE(it, refs.end()) << "no best-known length";
    const GeoPoint ends[] = {job.request.start, job.request.goal};
    EXPECT_GE(it->second.length_km, 1.03 * planning::real_length_km(ends));
    EXPECT_FALSE(it->second.found_by.empty());
  }
  for (const auto& [name, ref] : refs) EXPECT_TRUE(names.count(name)) << name << " has no file";
}

TEST(BenchmarkSuite, EveryStraightLineFailsTheFinalCheck) {
  for (const fs::path& file : suite_files()) {
    const PlanJob job = prepare_plan(file, {}, 1);
    SCOPED_TRACE(job.scenario.name);
    const terrain::Terrain terrain = load_plan_terrain(job);
    const planning::VehicleLimits& limits = job.request.path.vehicle;
    const planning::EndpointCheck start =
        planning::check_endpoint(terrain, job.request.start, limits);
    const planning::EndpointCheck goal =
        planning::check_endpoint(terrain, job.request.goal, limits);
    ASSERT_TRUE(start.valid) << start.reason;  // else "blocked" would say nothing of the seabed
    ASSERT_TRUE(goal.valid) << goal.reason;
    const planning::PathProblem problem(terrain, start.local, goal.local, job.request.path);
    planning::RunPlan straight;
    straight.path = {start.local, goal.local};
    planning::finish_run(problem, straight, job.request.check_step);
    EXPECT_EQ(straight.status, planning::PlanStatus::kInfeasible);
    EXPECT_GT(straight.check.violating_samples, 0u);
  }
}

}  // namespace
}  // namespace auvplan::app
