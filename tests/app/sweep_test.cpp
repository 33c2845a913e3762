// SPDX-License-Identifier: MIT
// The sweep pipeline on tiny scenarios: a job is exactly that run of a whole plan; shards merged
// give the single-process folder byte for byte (timings aside) for any thread count; a sweep
// resumes without re-running finished jobs; a folder of another sweep is refused; bad input
// writes nothing.
#include "app/sweep.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>

#include "app/run_plan.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/output_folder.h"

namespace auvplan::app {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = AUVPLAN_SOURCE_DIR;

fs::path fresh_dir(const std::string& tag) {
  const fs::path dir =
      fs::temp_directory_path() / ("auvplan-sweep-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

// Two scenarios in a folder with a reference.csv for one of them.
fs::path scenario_folder(const fs::path& root) {
  const fs::path dir = root / "suite";
  fs::create_directories(dir);
  std::string tiny = read_file(kSource / "scenarios/tiny-ridge.yaml");
  write_file_atomically(dir / "a-ridge.yaml", tiny);
  tiny.replace(tiny.find("name: tiny-ridge"), 16, "name: tiny-ridge-b");
  tiny.replace(tiny.find("seed: 3"), 7, "seed: 4");
  write_file_atomically(dir / "b-ridge.yaml", tiny);
  write_file_atomically(dir / "reference.csv",
                        "scenario,best_known_km,found_by\ntiny-ridge,4.4,a long run\n");
  return dir;
}

SweepOptions tiny_sweep(const fs::path& suite, const fs::path& out) {
  SweepOptions o;
  o.inputs = {suite};
  o.algorithms = {"amfa", "pso", "ga"};
  o.runs = 3;
  o.evaluations = 600;
  o.output_dir = out;
  o.threads = 2;
  o.progress = {.style = ProgressStyle::kSilent, .out = nullptr};
  return o;
}

// Every file of `dir` (relative path → bytes), timings.csv and the job files' timing left out.
std::map<std::string, std::string> deterministic_files(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).string();
    if (rel == "timings.csv") continue;
    std::string text = read_file(e.path());
    if (rel.starts_with("jobs/")) text = text.substr(0, text.find("\"timing\""));
    out[rel] = text;
  }
  return out;
}

TEST(SingleRunJob, PlansWhatThatRunPlansInTheWholePlan) {
  PlanOverrides o;
  o.algorithms = std::vector<std::string>{"amfa", "ga"};
  o.runs = 3;
  const PlanJob whole = prepare_plan(kSource / "scenarios/tiny-ridge.yaml", o, 1);
  const terrain::Terrain terrain = load_plan_terrain(whole);
  const ProgressOptions silent{.style = ProgressStyle::kSilent};
  const results::PlanRecord all = run_plan(whole, terrain, silent);
  const PlanJob one = single_run_job(whole, "ga", 2);
  EXPECT_EQ(one.request.algorithms, std::vector<std::string>{"ga"});
  EXPECT_EQ(one.request.first_run, 2);
  EXPECT_NE(one.inputs.key(), whole.inputs.key());
  const results::PlanRecord single = run_plan(one, terrain, silent);
  ASSERT_EQ(single.result.runs.size(), 1u);
  const planning::RunPlan& a = all.result.runs[5];  // ga run 2
  const planning::RunPlan& b = single.result.runs[0];
  EXPECT_EQ(b.algorithm, "ga");
  EXPECT_EQ(b.run, 2);
  EXPECT_EQ(b.seed, a.seed);
  EXPECT_EQ(b.cost.total, a.cost.total);
  EXPECT_EQ(b.length_km, a.length_km);
  ASSERT_EQ(b.path.size(), a.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(b.path[i].x, a.path[i].x) << i;
  EXPECT_THROW(single_run_job(whole, "pso", 0), std::invalid_argument);
  EXPECT_THROW(single_run_job(whole, "ga", -1), std::invalid_argument);
}

TEST(Sweep, ShardsMergeIntoTheSingleProcessFolderForAnyThreadCount) {
  const fs::path root = fresh_dir("shards");
  const fs::path suite = scenario_folder(root);
  SweepOptions whole = tiny_sweep(suite, root / "whole");
  whole.threads = 1;
  const SweepOutcome w = run_sweep(whole);
  EXPECT_TRUE(w.complete);
  EXPECT_EQ(w.jobs_run, 18u);
  EXPECT_EQ(w.manifest.scenarios.size(), 2u);
  EXPECT_EQ(w.manifest.scenarios[0].best_known_km, 4.4);
  EXPECT_EQ(w.manifest.scenarios[1].best_known_km, 0.0);
  for (const char* f : {"sweep.json", "runs.csv", "timings.csv", "suite.csv", "stats.csv",
                        "ranks.csv", "profiles.csv", "ecdf.csv", "analysis.json",
                        "jobs/tiny-ridge/amfa-000.json", "jobs/tiny-ridge-b/ga-002.json"}) {
    EXPECT_TRUE(fs::exists(root / "whole" / f)) << f;
  }
  std::vector<fs::path> shards;
  for (int k = 1; k <= 4; ++k) {
    SweepOptions s = tiny_sweep(suite, root / ("shard" + std::to_string(k)));
    s.shard_index = k;
    s.shard_count = 4;
    const SweepOutcome o = run_sweep(s);
    EXPECT_FALSE(o.complete);
    EXPECT_EQ(o.jobs_run, k <= 2 ? 5u : 4u);
    EXPECT_FALSE(fs::exists(root / ("shard" + std::to_string(k)) / "stats.csv"));
    shards.push_back(s.output_dir);
  }
  const MergeOutcome merged = merge_sweeps({.inputs = shards, .output_dir = root / "merged"});
  EXPECT_TRUE(merged.complete);
  EXPECT_EQ(merged.jobs_copied, 18u);
  const auto expected = deterministic_files(root / "whole");
  EXPECT_EQ(deterministic_files(root / "merged"), expected);
  EXPECT_EQ(expected.size(), 26u);  // sweep.json, 7 tables (timings.csv aside) and 18 jobs
  // The timing columns are there, and say which shard ran each job.
  EXPECT_NE(read_file(root / "merged/timings.csv").find(",3/4\n"), std::string::npos);
  EXPECT_NE(read_file(root / "whole/timings.csv").find(",1/1\n"), std::string::npos);
  fs::remove_all(root);
}

TEST(Sweep, ResumesWithoutRerunningFinishedJobs) {
  const fs::path root = fresh_dir("resume");
  const fs::path suite = scenario_folder(root);
  const SweepOptions o = tiny_sweep(suite, root / "out");
  run_sweep(o);
  const auto before = deterministic_files(root / "out");
  fs::remove(root / "out/jobs/tiny-ridge/pso-001.json");
  fs::remove(root / "out/jobs/tiny-ridge-b/amfa-000.json");
  const std::string kept = read_file(root / "out/jobs/tiny-ridge/ga-000.json");
  const SweepOutcome again = run_sweep(o);
  EXPECT_EQ(again.jobs_run, 2u);
  EXPECT_EQ(again.jobs_reused, 16u);
  EXPECT_TRUE(again.complete);
  EXPECT_EQ(deterministic_files(root / "out"), before);
  // A reused job file is not rewritten (its timing object is that of the first sweep).
  EXPECT_EQ(read_file(root / "out/jobs/tiny-ridge/ga-000.json"), kept);
  // Shards run one after the other into the same folder complete it too.
  SweepOptions s1 = tiny_sweep(suite, root / "same"), s2 = s1;
  s1.shard_index = 1, s1.shard_count = 2, s2.shard_index = 2, s2.shard_count = 2;
  EXPECT_FALSE(run_sweep(s1).complete);
  EXPECT_TRUE(run_sweep(s2).complete);
  EXPECT_EQ(deterministic_files(root / "same"), before);
  fs::remove_all(root);
}

TEST(Sweep, OnlyRunsTheNamedAlgorithmsAndLaterInvocationsCompleteTheSweep) {
  const fs::path root = fresh_dir("only");
  const fs::path suite = scenario_folder(root);
  run_sweep(tiny_sweep(suite, root / "whole"));
  SweepOptions o = tiny_sweep(suite, root / "parts");
  o.only = {"ga"};
  const SweepOutcome first = run_sweep(o);
  EXPECT_EQ(first.jobs_run, 6u);  // 2 scenarios x 3 runs of ga
  EXPECT_EQ(first.jobs_in_shard, 6u);
  EXPECT_FALSE(first.complete);
  EXPECT_FALSE(fs::exists(root / "parts/jobs/tiny-ridge/amfa-000.json"));
  EXPECT_FALSE(fs::exists(root / "parts/stats.csv"));
  o.only = {"pso", "amfa"};
  const SweepOutcome second = run_sweep(o);
  EXPECT_EQ(second.jobs_run, 12u);
  EXPECT_TRUE(second.complete);
  EXPECT_EQ(deterministic_files(root / "parts"), deterministic_files(root / "whole"));
  o.only = {"fa"};  // not an algorithm of the sweep
  EXPECT_THROW(run_sweep(o), UsageError);
  fs::remove_all(root);
}

TEST(Sweep, AProfileReadsEveryScenarioWithItAndMakesAnotherSweep) {
  const fs::path root = fresh_dir("profile");
  const fs::path suite = scenario_folder(root);
  SweepOptions o = tiny_sweep(suite, root / "out");
  o.algorithms = {"amfa"};
  o.runs = 1;
  o.profile = planning::PlannerProfile::kRecommended;
  const SweepOutcome rec = run_sweep(o);
  ASSERT_EQ(rec.manifest.scenarios.size(), 2u);
  for (const auto& sc : rec.manifest.scenarios) {
    EXPECT_NE(sc.resolved_yaml.find("profile: recommended"), std::string::npos) << sc.name;
  }
  o.profile = planning::PlannerProfile::kPaper;  // tiny-ridge's own: another sweep
  try {
    run_sweep(o);
    FAIL() << "a paper-profile sweep ran into the recommended sweep's folder";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("holds another sweep"), std::string::npos) << e.what();
  }
  fs::remove_all(root);
}

TEST(Sweep, ASecondWriterIsTurnedAwayWhileTheFolderIsLocked) {
  const fs::path root = fresh_dir("lock");
  const fs::path suite = scenario_folder(root);
  const SweepOptions o = tiny_sweep(suite, root / "out");
  {
    const FolderLock held = FolderLock::acquire(root / "out", "another auvplan sweep");
    try {
      run_sweep(o);
      FAIL() << "a sweep wrote into a locked folder";
    } catch (const WriteError& e) {
      EXPECT_NE(std::string(e.what()).find("another auvplan sweep"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(root / "out"));
    // The same folder spelt with a trailing slash or a "./" is the same lock.
    SweepOptions spelt = o;
    for (const fs::path& other : {fs::path((root / "out").string() + "/"), root / "." / "out"}) {
      spelt.output_dir = other;
      EXPECT_THROW(run_sweep(spelt), WriteError) << other;
    }
  }
  EXPECT_TRUE(run_sweep(o).complete);  // the lock released, the sweep runs
  fs::create_directories(root / "copy");
  {
    const FolderLock held = FolderLock::acquire(root / "copy", "another auvplan merge");
    EXPECT_THROW(merge_sweeps({.inputs = {root / "out"}, .output_dir = root / "copy"}), WriteError);
  }
  fs::remove_all(root);
}

TEST(Sweep, RefusesAFolderOfAnotherSweep) {
  const fs::path root = fresh_dir("other");
  const fs::path suite = scenario_folder(root);
  SweepOptions o = tiny_sweep(suite, root / "out");
  o.runs = 2;
  run_sweep(o);
  const std::string manifest = read_file(root / "out/sweep.json");
  o.runs = 3;
  try {
    run_sweep(o);
    FAIL() << "a sweep ran into another sweep's folder";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("holds another sweep"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_file(root / "out/sweep.json"), manifest);
  EXPECT_FALSE(fs::exists(root / "out/jobs/tiny-ridge/amfa-002.json"));
  // Nor do merges mix sweeps: nothing is written.
  try {
    merge_sweeps({.inputs = {root / "out", suite}, .output_dir = root / "merged"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (suite).string() + ": error: not a sweep folder (no sweep.json)");
  }
  EXPECT_FALSE(fs::exists(root / "merged"));
  fs::remove_all(root);
}

TEST(Sweep, BadInputWritesNothing) {
  const fs::path root = fresh_dir("bad");
  const fs::path suite = scenario_folder(root);
  SweepOptions o = tiny_sweep(suite, root / "out");
  o.inputs.push_back(root / "missing.yaml");
  try {
    run_sweep(o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (root / "missing.yaml").string() + ": error: cannot read: No such file or directory");
  }
  o.inputs = {suite, suite / "a-ridge.yaml"};
  EXPECT_THROW(run_sweep(o), InputError);  // the same file twice
  o.inputs = {suite};
  o.algorithms = {"amfa", "sa"};
  try {
    run_sweep(o);
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, 40), "--algorithms: unknown value 'sa' (expect");
  }
  o.algorithms = {"amfa"};
  o.baseline = "ga";
  EXPECT_THROW(run_sweep(o), UsageError);
  o.baseline = "";
  o.shard_index = 3;
  o.shard_count = 2;
  EXPECT_THROW(run_sweep(o), UsageError);
  EXPECT_FALSE(fs::exists(root / "out"));
  fs::remove_all(root);
}

}  // namespace
}  // namespace auvplan::app
