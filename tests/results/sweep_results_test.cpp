// SPDX-License-Identifier: MIT
// Sweep result files: job order and shards, the sweep's identity, job and manifest files read
// back, reference.csv, runs.csv, and the statistics of a hand-made sweep checked against the
// stats module and against counts done by hand.
#include "results/sweep_results.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "results/sweep_analysis.h"
#include "stats/descriptive.h"
#include "stats/rank_tests.h"

namespace auvplan::results {
namespace {

namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();

fs::path fresh_dir(const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() /
                       ("auvplan-sweep-results-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

SweepManifest manifest(int runs = 3) {
  SweepManifest m;
  m.algorithms = {"amfa", "ga", "ompl-bitstar"};
  m.runs = runs;
  m.tool_version = "0.1.0";
  m.git_commit = "abc1234";
  m.scenarios = {{.name = "strait",
                  .file = "suite/strait.yaml",
                  .file_sha256 = "f1",
                  .settings_sha256 = "s1",
                  .resolved_yaml = "name: strait\n",
                  .description = "a strait",
                  .straight_km = 100.0,
                  .best_known_km = 110.0,
                  .best_known_by = "ompl-bitstar 60 s"},
                 {.name = "maze",
                  .file = "suite/maze.yaml",
                  .file_sha256 = "f2",
                  .settings_sha256 = "s2",
                  .resolved_yaml = "name: maze\n",
                  .description = "",
                  .straight_km = 10.0}};
  return m;
}

SweepJobResult job(const std::string& scenario, const std::string& algorithm, int run,
                   double length_km, bool feasible = true) {
  SweepJobResult j;
  j.scenario = scenario;
  j.algorithm = algorithm;
  j.run = run;
  j.seed = 1000 + static_cast<std::uint64_t>(run);
  j.status = feasible ? planning::PlanStatus::kFeasible : planning::PlanStatus::kInfeasible;
  j.length_km = length_km;
  j.length_planning_m = length_km * 1000.0;
  j.cost = length_km * 500.0;
  j.path = {{10.0, 40.0, 100.0}, {10.5, 40.25, 120.5}, {11.0, 40.5, 100.0}};
  j.plan_seconds = 0.25;
  j.job_seconds = 0.26;
  j.host = "node1";
  j.shard = "1/1";
  return j;
}

TEST(SweepJobs, OrderIsScenarioAlgorithmRunAndShardsPartitionIt) {
  const SweepManifest m = manifest();
  const auto all = sweep_jobs(m);
  ASSERT_EQ(all.size(), m.job_count());
  ASSERT_EQ(all.size(), 18u);
  EXPECT_EQ(all[0].scenario, 0u);
  EXPECT_EQ(all[0].algorithm, 0u);
  EXPECT_EQ(all[2].run, 2);
  EXPECT_EQ(all[3].algorithm, 1u);
  EXPECT_EQ(all[9].scenario, 1u);
  std::set<std::size_t> seen;
  for (int k = 1; k <= 4; ++k) {
    const auto shard = shard_jobs(m, k, 4);
    for (const auto& j : shard) {
      EXPECT_EQ(j.number % 4, static_cast<std::size_t>(k - 1));
      EXPECT_TRUE(seen.insert(j.number).second) << j.number;
    }
    // Round robin: shards differ in size by at most one job.
    EXPECT_GE(shard.size(), 4u);
    EXPECT_LE(shard.size(), 5u);
  }
  EXPECT_EQ(seen.size(), all.size());
  EXPECT_EQ(shard_jobs(m, 1, 1).size(), all.size());
  EXPECT_THROW(shard_jobs(m, 0, 2), std::invalid_argument);
  EXPECT_THROW(shard_jobs(m, 3, 2), std::invalid_argument);
}

TEST(SweepJobs, IdentityIgnoresPathsAndShardsOnly) {
  const SweepManifest m = manifest();
  SweepManifest other = m;
  other.scenarios[0].file = "/elsewhere/strait.yaml";
  other.shard_index = 2;
  other.shard_count = 3;
  other.scenarios[1].description = "changed text";
  EXPECT_EQ(other.sweep_id(), m.sweep_id());
  for (int change = 0; change < 5; ++change) {
    SweepManifest d = m;
    if (change == 0) d.runs = 4;
    if (change == 1) d.algorithms.pop_back();
    if (change == 2) d.scenarios[1].settings_sha256 = "s3";
    if (change == 3) d.git_commit = "def5678";
    if (change == 4) d.scenarios[0].best_known_km = 111.0;
    EXPECT_NE(d.sweep_id(), m.sweep_id()) << change;
  }
}

TEST(SweepFiles, JobAndManifestReadBack) {
  const fs::path dir = fresh_dir("files");
  const SweepManifest m = manifest();
  write_file_atomically(dir / "sweep.json", sweep_manifest_json(m));
  const SweepManifest back = load_sweep_manifest(dir);
  EXPECT_EQ(sweep_manifest_json(back), sweep_manifest_json(m));
  EXPECT_EQ(back.sweep_id(), m.sweep_id());

  const SweepJobResult j = job("strait", "ga", 2, 123.456789012345);
  const std::string rel = sweep_job_file(j.scenario, j.algorithm, j.run);
  EXPECT_EQ(rel, "jobs/strait/ga-002.json");
  write_file_atomically(dir / rel, sweep_job_json(j, m.sweep_id()));
  const SweepJobResult r = load_sweep_job(dir / rel, m.sweep_id());
  EXPECT_EQ(sweep_job_json(r, m.sweep_id()), sweep_job_json(j, m.sweep_id()));
  EXPECT_EQ(r.length_km, j.length_km);
  EXPECT_EQ(r.path.size(), 3u);
  EXPECT_EQ(r.path[1].depth_m, 120.5);
  try {
    load_sweep_job(dir / rel, "another");
    FAIL() << "a job of another sweep was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / rel).string() +
                                         ": error: sweep_id: expected another (this sweep), got " +
                                         m.sweep_id());
  }
  fs::remove_all(dir);
}

TEST(SweepFiles, ManifestWhoseIdDoesNotMatchIsRejected) {
  const fs::path dir = fresh_dir("tampered");
  std::string text = sweep_manifest_json(manifest());
  text.replace(text.find("\"runs\": 3"), 9, "\"runs\": 4");
  write_file_atomically(dir / "sweep.json", text);
  EXPECT_THROW(load_sweep_manifest(dir), InputError);
  fs::remove_all(dir);
}

TEST(ReferenceCsv, ReadsLengthsAndReportsWhereItIsWrong) {
  const fs::path dir = fresh_dir("reference");
  const fs::path file = dir / "reference.csv";
  write_file_atomically(
      file, "scenario,best_known_km,found_by\nstrait,110.5,\"bitstar, 60 s\"\nmaze,9\n");
  try {
    load_reference_lengths(file);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ":3: error: expected 3 fields, got 2");
  }
  write_file_atomically(file,
                        "scenario,best_known_km,found_by\nstrait,110.5,\"bitstar, 60 s\"\n"
                        "maze,-1,x\n");
  try {
    load_reference_lengths(file);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              file.string() + ":3: error: best_known_km: expected a number > 0, got -1");
  }
  write_file_atomically(file, "scenario,best_known_km,found_by\nstrait,110.5,\"bitstar, 60 s\"\n");
  const auto refs = load_reference_lengths(file);
  ASSERT_EQ(refs.size(), 1u);
  EXPECT_EQ(refs.at("strait").length_km, 110.5);
  EXPECT_EQ(refs.at("strait").found_by, "bitstar, 60 s");
  write_file_atomically(file, "name,km\n");
  EXPECT_THROW(load_reference_lengths(file), InputError);
  fs::remove_all(dir);
}

TEST(RunsCsv, ExcessOverTheReferenceAndFailuresAsInfinity) {
  const std::string csv = sweep_runs_csv(
      {job("strait", "amfa", 0, 121.0), job("strait", "ga", 0, 5.0, false)}, {{"strait", 110.0}});
  EXPECT_EQ(csv,
            "scenario,algorithm,run,seed,status,length_km,excess_pct,cost,min_clearance_m,"
            "mean_clearance_m,turning_rad,evaluations\n"
            "strait,amfa,0,1000,feasible,121,10.000000000000009,60500,0,0,0,0\n"
            "strait,ga,0,1000,infeasible,5,inf,2500,0,0,0,0\n");
}

// A sweep of 2 scenarios × 3 algorithms × 3 runs made by hand.
std::vector<SweepJobResult> hand_sweep() {
  std::vector<SweepJobResult> jobs;
  // strait (best known 110): AMFA 121, 132, 143 (10 %, 20 %, 30 %); GA 111.1, 112.2 and a failure;
  // BIT* 110, 110, 110 (0 %).
  for (const auto& [alg, lengths] : std::vector<std::pair<std::string, std::vector<double>>>{
           {"amfa", {121, 132, 143}},
           {"ga", {111.1, 112.2, 50}},
           {"ompl-bitstar", {110, 110, 110}}}) {
    for (int r = 0; r < 3; ++r)
      jobs.push_back(job("strait", alg, r, lengths[r], !(alg == "ga" && r == 2)));
  }
  // maze (no best known: the sweep's best, 10.5 by GA run 1, is the reference).
  for (const auto& [alg, lengths] : std::vector<std::pair<std::string, std::vector<double>>>{
           {"amfa", {12, 13, 14}}, {"ga", {11, 10.5, 11}}, {"ompl-bitstar", {11.5, 12.5, 10.5}}}) {
    for (int r = 0; r < 3; ++r) jobs.push_back(job("maze", alg, r, lengths[r]));
  }
  return jobs;
}

TEST(SweepAnalysis, StatisticsOfAHandMadeSweep) {
  const SweepManifest m = manifest();
  const SweepAnalysis a = analyze_sweep(m, hand_sweep(), "amfa");
  ASSERT_EQ(a.suite.size(), 2u);
  EXPECT_EQ(a.suite[0].reference, "best_known");
  EXPECT_EQ(a.suite[0].reference_km, 110.0);
  EXPECT_EQ(a.suite[0].best_found_km, 110.0);
  EXPECT_EQ(a.suite[0].best_found_by, "ompl-bitstar run 0");
  EXPECT_EQ(a.suite[0].feasible_runs, 8);
  EXPECT_EQ(a.suite[1].reference, "sweep_best");
  EXPECT_EQ(a.suite[1].reference_km, 10.5);
  EXPECT_EQ(a.suite[1].best_found_by, "ga run 1");  // the earlier of two 10.5 km runs

  ASSERT_EQ(a.stats.size(), 6u);
  const StatsRow& base = a.stats[0];
  EXPECT_EQ(base.algorithm, "amfa");
  EXPECT_NEAR(base.median_excess, 20.0, 1e-9);
  EXPECT_NEAR(base.q25_excess, 15.0, 1e-9);
  EXPECT_FALSE(base.p_value.has_value());
  const StatsRow& ga = a.stats[1];
  EXPECT_EQ(ga.feasible_runs, 2);
  EXPECT_NEAR(ga.success, 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(ga.median_excess, 2.0, 1e-9);  // 1 %, 2 %, +inf
  EXPECT_EQ(ga.q75_excess, kInf);
  EXPECT_EQ(ga.median_length_km, 112.2);
  EXPECT_EQ(ga.best_length_km, 111.1);
  // GA's runs beat every AMFA run but its failure, which loses to all three: 6 of 9 pairs.
  EXPECT_NEAR(*ga.a12, 6.0 / 9.0, 1e-15);
  // The analysis tests the excess as computed from the lengths (rounding included).
  std::vector<double> amfa_exact, ga_exact;
  for (const double l : {121.0, 132.0, 143.0}) amfa_exact.push_back(100.0 * (l / 110.0 - 1.0));
  for (const double l : {111.1, 112.2}) ga_exact.push_back(100.0 * (l / 110.0 - 1.0));
  ga_exact.push_back(kInf);
  const auto mw = stats::mann_whitney_u(ga_exact, amfa_exact);
  EXPECT_EQ(*ga.p_value, mw.p_value);
  EXPECT_EQ(ga.test, "exact");
  const StatsRow& bit = a.stats[2];
  EXPECT_EQ(*bit.a12, 1.0);  // every BIT* run is shorter than every AMFA run
  // BIT*'s three 0 % tie, so the test is asymptotic: U = 9, σ² = 9/12·(7 − 24/30) = 4.65,
  // z = (9 − 4.5 − ½)/σ = 1.854956, p = 2·P(Z > z) = 0.063603.
  EXPECT_EQ(bit.test, "asymptotic");
  EXPECT_NEAR(*bit.p_value, 0.0636025696207536, 1e-12);
  // Holm over the 4 comparisons (2 scenarios × 2 algorithms).
  EXPECT_EQ(a.holm_family, 4u);
  std::vector<double> ps;
  for (const auto& r : a.stats) {
    if (r.p_value) ps.push_back(*r.p_value);
  }
  const auto holm = stats::holm_adjust(ps);
  std::size_t k = 0;
  for (const auto& r : a.stats) {
    if (r.p_value) {
      EXPECT_EQ(*r.p_holm, holm[k++]) << r.scenario << " " << r.algorithm;
    }
  }
  // Friedman on median excess: strait ranks BIT* 1, GA 2, AMFA 3; maze (medians 23.8 %, 4.8 %,
  // 9.5 %) ranks GA 1, BIT* 2, AMFA 3: mean ranks 3, 1.5, 1.5.
  ASSERT_TRUE(a.friedman.has_value());
  EXPECT_EQ(a.friedman->mean_ranks, (std::vector<double>{3.0, 1.5, 1.5}));
  ASSERT_TRUE(a.critical_difference.has_value());
  // Performance profiles on median lengths: strait 132 / 112.2 / 110, maze 13 / 11 / 11.5.
  ASSERT_EQ(a.profiles.size(), 3u);
  EXPECT_EQ(a.profiles[2].at(1.0), 0.5);
  EXPECT_NEAR(a.profiles[0].at(1.2), 1.0, 1e-15);  // 132/110 = 1.2 and 13/11 = 1.18
  EXPECT_EQ(a.profiles[0].at(1.17), 0.0);
  // ECDF of GA's excess over its 6 runs: one failure, so it ends at 5/6.
  EXPECT_NEAR(a.ecdfs[1].at(kInf), 5.0 / 6.0, 1e-15);
}

TEST(SweepAnalysis, TablesAreDeterministicText) {
  const SweepManifest m = manifest();
  auto jobs = hand_sweep();
  const SweepAnalysis a = analyze_sweep(m, jobs, "");
  EXPECT_EQ(a.baseline, "amfa");
  std::reverse(jobs.begin(), jobs.end());  // the order jobs are found in does not matter
  const SweepAnalysis b = analyze_sweep(m, jobs, "amfa");
  EXPECT_EQ(stats_csv(a), stats_csv(b));
  EXPECT_EQ(ranks_csv(a), ranks_csv(b));
  EXPECT_EQ(suite_csv(a), suite_csv(b));
  EXPECT_EQ(profiles_csv(a), profiles_csv(b));
  EXPECT_EQ(ecdf_csv(a), ecdf_csv(b));
  EXPECT_EQ(analysis_json(a), analysis_json(b));
  EXPECT_EQ(stats_csv(a).substr(0, 125),
            "scenario,algorithm,baseline,runs,success,median_excess,q25_excess,q75_excess,p_value,"
            "p_holm,a12,test,feasible_runs,median_len");
  EXPECT_NE(stats_csv(a).find("\nstrait,amfa,amfa,3,1,19.999999999999996,"), std::string::npos)
      << stats_csv(a);
  EXPECT_NE(ranks_csv(a).find("amfa,3,"), std::string::npos) << ranks_csv(a);
}

TEST(SweepAnalysis, RefusesIncompleteSweepsAndUnknownBaselines) {
  const SweepManifest m = manifest();
  auto jobs = hand_sweep();
  EXPECT_THROW(analyze_sweep(m, jobs, "pso"), std::invalid_argument);
  jobs.pop_back();
  EXPECT_THROW(analyze_sweep(m, jobs, "amfa"), std::invalid_argument);
  jobs = hand_sweep();
  jobs.push_back(jobs.front());
  EXPECT_THROW(analyze_sweep(m, jobs, "amfa"), std::invalid_argument);
}

}  // namespace
}  // namespace auvplan::results
