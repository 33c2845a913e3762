// SPDX-License-Identifier: MIT
#include "app/sweep.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <tuple>

#include "app/run_plan.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/output_folder.h"
#include "core/parallel.h"
#include "core/sha256.h"
#include "core/version.h"
#include "peers/metrics.h"
#include "planning/path_geo.h"
#include "planning/path_problem.h"
#include "scenario/scenario.h"

namespace auvplan::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

// One scenario, ready to run any of its jobs.
struct PreparedScenario {
  PlanJob job;  // every algorithm of the sweep, the sweep's overrides applied
  terrain::Terrain terrain;
};

void check_output_folder(const fs::path& dir) {
  if (fs::exists(dir) && !fs::is_directory(dir)) {
    throw InputError(
        fmt::format("{}: error: the output path exists and is not a folder", dir.string()));
  }
}

// The manifest already in `dir`, if any; a folder holding another sweep is refused.
std::optional<results::SweepManifest> existing_manifest(const fs::path& dir,
                                                        const std::string& sweep_id) {
  if (!fs::exists(dir / "sweep.json")) return std::nullopt;
  results::SweepManifest old = results::load_sweep_manifest(dir);
  if (old.sweep_id() != sweep_id) {
    throw UsageError(fmt::format(
        "{} holds another sweep (id {}; this one is {}): its algorithms, runs, scenarios, "
        "settings or binary differ; use another output folder",
        dir.string(), old.sweep_id().substr(0, 12), sweep_id.substr(0, 12)));
  }
  return old;
}

// The job file in `dir` if it is a finished job of this sweep (a missing, unreadable or foreign
// file means the job still has to run).
std::optional<results::SweepJobResult> finished_job(const fs::path& dir,
                                                    const results::SweepManifest& m,
                                                    const results::SweepJobRef& ref) {
  const fs::path file = dir / results::sweep_job_file(m.scenarios[ref.scenario].name,
                                                      m.algorithms[ref.algorithm], ref.run);
  if (!fs::exists(file)) return std::nullopt;
  try {
    return results::load_sweep_job(file, m.sweep_id());
  } catch (const InputError&) {
    return std::nullopt;
  }
}

results::SweepJobResult job_result(const std::string& scenario, const std::string& algorithm,
                                   int run, const results::PlanRecord& record) {
  results::SweepJobResult j;
  j.scenario = scenario;
  j.algorithm = algorithm;
  j.run = run;
  const planning::PlanResult& res = record.result;
  j.status = res.status;
  if (res.runs.empty()) {  // an invalid start or goal: nothing ran
    j.length_km = 0.0;
    return j;
  }
  const planning::RunPlan& r = res.runs.front();
  const peers::PathMetrics m = peers::path_metrics(r);
  j.seed = r.seed;
  j.status = r.status;
  j.length_km = m.length_km;
  j.length_planning_m = m.length_planning_m;
  j.cost = r.cost.total;
  j.min_clearance_m = m.min_clearance_m;
  j.mean_clearance_m = m.mean_clearance_m;
  j.turning_rad = m.turning_rad;
  j.evaluations = m.evaluations;
  j.path = r.geo_path;
  j.plan_seconds = r.seconds;
  return j;
}

// runs.csv, timings.csv and, for a complete sweep, the statistics; sweep.json last (shard 1/1 once
// complete), so a folder whose manifest is there has the tables that go with it.
std::vector<std::string> write_tables(const fs::path& dir, results::SweepManifest manifest,
                                      const std::vector<results::SweepJobResult>& jobs,
                                      const std::string& baseline, bool* complete) {
  *complete = jobs.size() == manifest.job_count();
  std::vector<std::pair<std::string, std::string>> files;
  std::map<std::string, double> reference;
  if (*complete) {
    const results::SweepAnalysis a = results::analyze_sweep(manifest, jobs, baseline);
    reference = a.reference_km;
    files = {{"suite.csv", results::suite_csv(a)}, {"stats.csv", results::stats_csv(a)},
             {"ranks.csv", results::ranks_csv(a)}, {"profiles.csv", results::profiles_csv(a)},
             {"ecdf.csv", results::ecdf_csv(a)},   {"analysis.json", results::analysis_json(a)}};
    manifest.shard_index = manifest.shard_count = 1;
  } else {
    reference = results::reference_lengths(manifest, jobs);
  }
  files.insert(files.begin(), {{"runs.csv", results::sweep_runs_csv(jobs, reference)},
                               {"timings.csv", results::sweep_timings_csv(jobs)}});
  files.emplace_back("sweep.json", results::sweep_manifest_json(manifest));
  std::vector<std::string> written;
  for (const auto& [name, text] : files) {
    write_file_atomically(dir / name, text);
    written.push_back(name);
  }
  return written;
}

}  // namespace

const std::vector<std::string>& default_sweep_algorithms() {
  static const std::vector<std::string> kIds = {"amfa", "fa", "pso", "ga"};
  return kIds;
}

void SweepOptions::validate() const {
  if (inputs.empty()) throw UsageError("expected at least one scenario file or folder");
  if (runs < 1 || runs > 10000) {
    throw UsageError(fmt::format("--runs: expected an integer in [1, 10000], got {}", runs));
  }
  if (shard_count < 1 || shard_index < 1 || shard_index > shard_count) {
    throw UsageError(
        fmt::format("--shard: expected K/N with 1 <= K <= N, got {}/{}", shard_index, shard_count));
  }
  if (output_dir.empty()) throw UsageError("--output: expected a folder, got ''");
  const auto& algs = algorithms.empty() ? default_sweep_algorithms() : algorithms;
  const auto& known = scenario::algorithm_ids();
  std::set<std::string> seen;
  for (const auto& a : algs) {
    if (std::find(known.begin(), known.end(), a) == known.end()) {
      throw UsageError(fmt::format("--algorithms: unknown value '{}' (expected one of: {})", a,
                                   fmt::join(known, ", ")));
    }
    if (!seen.insert(a).second) {
      throw UsageError(fmt::format("--algorithms: '{}' is listed twice", a));
    }
  }
  for (const auto& a : only) {
    if (!seen.count(a)) {
      throw UsageError(fmt::format("--only: '{}' is not one of the sweep's algorithms ({})", a,
                                   fmt::join(algs, ", ")));
    }
  }
  if (!baseline.empty() && !seen.count(baseline)) {
    throw UsageError(fmt::format("--baseline: '{}' is not one of the sweep's algorithms ({})",
                                 baseline, fmt::join(algs, ", ")));
  }
}

std::vector<fs::path> sweep_scenario_files(const std::vector<fs::path>& inputs) {
  std::vector<fs::path> files;
  for (const fs::path& in : inputs) {
    std::error_code ec;
    if (fs::is_directory(in, ec)) {
      std::vector<fs::path> found;
      for (const auto& e : fs::directory_iterator(in)) {
        if (e.is_regular_file() && e.path().extension() == ".yaml") found.push_back(e.path());
      }
      std::sort(found.begin(), found.end());
      if (found.empty()) {
        throw InputError(
            fmt::format("{}: error: no scenario files (*.yaml) in this folder", in.string()));
      }
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::exists(in, ec)) {
      files.push_back(in);
    } else {
      throw InputError(
          fmt::format("{}: error: cannot read: No such file or directory", in.string()));
    }
  }
  std::set<fs::path> seen;
  for (const fs::path& f : files) {
    if (!seen.insert(fs::weakly_canonical(f)).second) {
      throw InputError(fmt::format("{}: error: the scenario is named twice", f.string()));
    }
  }
  return files;
}

std::vector<results::SweepJobResult> load_sweep_jobs(const fs::path& dir,
                                                     const results::SweepManifest& m) {
  std::vector<results::SweepJobResult> out;
  const std::string id = m.sweep_id();
  for (const results::SweepJobRef& ref : results::sweep_jobs(m)) {
    const fs::path file = dir / results::sweep_job_file(m.scenarios[ref.scenario].name,
                                                        m.algorithms[ref.algorithm], ref.run);
    if (fs::exists(file)) out.push_back(results::load_sweep_job(file, id));
  }
  return out;
}

SweepOutcome run_sweep(const SweepOptions& options) {
  options.validate();
  const auto t_start = Clock::now();
  SweepOutcome outcome;
  const std::vector<std::string> algorithms =
      options.algorithms.empty() ? default_sweep_algorithms() : options.algorithms;

  // --- every input read and checked before anything is written --------------------------------
  check_output_folder(options.output_dir);
  PlanOverrides overrides;
  overrides.algorithms = algorithms;
  overrides.runs = options.runs;
  overrides.seed = options.seed;
  overrides.evaluations = options.evaluations;
  overrides.ompl_time_limit_s = options.ompl_time_limit_s;
  overrides.ompl_match_time_of = "";
  overrides.profile = options.profile;
  std::vector<PreparedScenario> prepared;
  std::map<fs::path, std::map<std::string, results::ReferenceLength>> references;
  results::SweepManifest& m = outcome.manifest;
  m.algorithms = algorithms;
  m.runs = options.runs;
  m.tool_version = std::string(version());
  m.git_commit = std::string(git_commit());
  m.shard_index = options.shard_index;
  m.shard_count = options.shard_count;
  std::set<std::string> names;
  for (const fs::path& file : sweep_scenario_files(options.inputs)) {
    PlanJob job = prepare_plan(file, overrides, 1);
    const std::string& name = job.scenario.name;
    if (!names.insert(name).second) {
      throw InputError(
          fmt::format("{}: error: name: another scenario of the sweep is also named '{}'",
                      file.string(), name));
    }
    const fs::path folder = file.parent_path();
    if (!references.count(folder)) {
      const fs::path ref_file = folder / "reference.csv";
      references[folder] = fs::exists(ref_file) ? results::load_reference_lengths(ref_file)
                                                : std::map<std::string, results::ReferenceLength>{};
    }
    terrain::Terrain terrain = load_plan_terrain(job);
    const GeoPoint ends[] = {job.request.start, job.request.goal};  // the geodesic between them
    results::SweepScenario s{.name = name,
                             .file = file.string(),
                             .file_sha256 = job.provenance.scenario_sha256,
                             .settings_sha256 = sha256_hex(job.inputs.settings),
                             .resolved_yaml = job.provenance.scenario_yaml,
                             .description = job.scenario.description,
                             .straight_km = planning::real_length_km(ends)};
    const auto& refs = references[folder];
    if (const auto it = refs.find(name); it != refs.end()) {
      s.best_known_km = it->second.length_km;
      s.best_known_by = it->second.found_by;
    }
    m.scenarios.push_back(std::move(s));
    prepared.push_back({std::move(job), std::move(terrain)});
  }
  const std::string id = m.sweep_id();
  const FolderLock folder_lock = FolderLock::acquire(
      resolve_output_folder(options.output_dir),
      fmt::format("auvplan sweep, shard {}/{}", options.shard_index, options.shard_count));
  existing_manifest(options.output_dir, id);

  // --- which jobs of the shard are still to run
  // ----------------------------------------------------
  const std::vector<results::SweepJobRef> shard =
      results::shard_jobs(m, options.shard_index, options.shard_count);
  std::vector<results::SweepJobRef> pending;
  const auto& only = options.only;
  for (const auto& ref : shard) {
    if (!only.empty() &&
        std::find(only.begin(), only.end(), m.algorithms[ref.algorithm]) == only.end()) {
      continue;  // another invocation runs it
    }
    if (finished_job(options.output_dir, m, ref)) {
      ++outcome.jobs_reused;
    } else {
      pending.push_back(ref);
    }
  }
  outcome.jobs_in_shard = pending.size() + outcome.jobs_reused;
  outcome.setup_seconds = since(t_start);

  // The manifest first: a folder interrupted from here on is recognised and resumed.
  fs::create_directories(options.output_dir);
  write_file_atomically(options.output_dir / "sweep.json", results::sweep_manifest_json(m));

  // --- run
  // ------------------------------------------------------------------------------------------
  const std::string host = host_name();
  const std::string shard_label = fmt::format("{}/{}", options.shard_index, options.shard_count);
  Progress progress(fmt::format("sweep {}", shard_label), pending.size(), options.progress);
  std::mutex totals_mutex;
  const ProgressOptions silent{.style = ProgressStyle::kSilent};
  parallel_for(pending.size(), options.threads, [&](std::size_t i) {
    const auto t0 = Clock::now();
    const results::SweepJobRef& ref = pending[i];
    const PreparedScenario& p = prepared[ref.scenario];
    const std::string& algorithm = m.algorithms[ref.algorithm];
    const PlanJob job = single_run_job(p.job, algorithm, ref.run);
    const results::PlanRecord record = run_plan(job, p.terrain, silent);
    results::SweepJobResult r = job_result(p.job.scenario.name, algorithm, ref.run, record);
    r.host = host;
    r.shard = shard_label;
    r.job_seconds = since(t0);
    write_file_atomically(
        options.output_dir / results::sweep_job_file(r.scenario, algorithm, r.run),
        results::sweep_job_json(r, id));
    const double total = since(t0);
    {
      std::lock_guard lock(totals_mutex);
      outcome.plan_seconds += r.plan_seconds;
      outcome.job_seconds += total;
    }
    progress.advance(fmt::format("{} {} run {}: {}, {:.1f} km, {:.2f} s", r.scenario, algorithm,
                                 r.run, planning::to_string(r.status), r.length_km,
                                 r.plan_seconds));
  });
  outcome.jobs_run = pending.size();

  // --- tables over every job in the folder
  // --------------------------------------------------------
  const std::vector<results::SweepJobResult> present = load_sweep_jobs(options.output_dir, m);
  outcome.jobs_present = present.size();
  outcome.written =
      write_tables(options.output_dir, m, present, options.baseline, &outcome.complete);
  outcome.written.insert(outcome.written.begin(),
                         fmt::format("jobs/ ({} files)", outcome.jobs_run));
  if (outcome.complete) outcome.manifest.shard_index = outcome.manifest.shard_count = 1;
  progress.finish(fmt::format("{} run, {} already there, {} of {} jobs in the folder",
                              outcome.jobs_run, outcome.jobs_reused, outcome.jobs_present,
                              m.job_count()));
  outcome.seconds = since(t_start);
  return outcome;
}

MergeOutcome merge_sweeps(const MergeOptions& options) {
  const auto t_start = Clock::now();
  if (options.inputs.empty()) throw UsageError("expected at least one sweep folder to merge");
  if (options.output_dir.empty()) throw UsageError("--output: expected a folder, got ''");
  check_output_folder(options.output_dir);
  MergeOutcome outcome;
  // --- read and check every input first ---------------------------------------------------------
  std::vector<fs::path> sources;
  std::optional<std::string> id;
  for (const fs::path& in : options.inputs) {
    if (!fs::is_directory(in) || !fs::exists(in / "sweep.json")) {
      throw InputError(fmt::format("{}: error: not a sweep folder (no sweep.json)", in.string()));
    }
    results::SweepManifest m = results::load_sweep_manifest(in);
    if (!id) {
      id = m.sweep_id();
      outcome.manifest = std::move(m);
    } else if (m.sweep_id() != *id) {
      throw InputError(fmt::format(
          "{}: error: holds another sweep than {} (id {}, expected {}): algorithms, runs, "
          "scenarios, settings or binary differ",
          in.string(), options.inputs.front().string(), m.sweep_id().substr(0, 12),
          id->substr(0, 12)));
    }
    sources.push_back(in);
  }
  results::SweepManifest& m = outcome.manifest;
  m.shard_index = m.shard_count = 1;
  const FolderLock folder_lock =
      FolderLock::acquire(resolve_output_folder(options.output_dir), "auvplan merge");
  if (fs::exists(options.output_dir / "sweep.json")) {
    existing_manifest(options.output_dir, *id);
  }
  if (!options.baseline.empty() &&
      std::find(m.algorithms.begin(), m.algorithms.end(), options.baseline) == m.algorithms.end()) {
    throw UsageError(fmt::format("--baseline: '{}' is not one of the sweep's algorithms ({})",
                                 options.baseline, fmt::join(m.algorithms, ", ")));
  }

  // --- gather: the output folder's own jobs first, then the inputs in order -------------------
  std::vector<results::SweepJobResult> present;
  std::vector<std::pair<fs::path, std::string>> copies;
  std::error_code ec;
  for (const results::SweepJobRef& ref : results::sweep_jobs(m)) {
    const std::string rel = results::sweep_job_file(m.scenarios[ref.scenario].name,
                                                    m.algorithms[ref.algorithm], ref.run);
    const fs::path own = options.output_dir / rel;
    if (fs::exists(own)) {
      try {
        present.push_back(results::load_sweep_job(own, *id));
        continue;
      } catch (const InputError&) {
        // Not this sweep's: an input's copy replaces it below.
      }
    }
    for (const fs::path& src : sources) {
      const fs::path file = src / rel;
      if (!fs::exists(file)) continue;
      if (fs::equivalent(file, own, ec)) break;
      present.push_back(results::load_sweep_job(file, *id));
      copies.emplace_back(own, read_file(file));
      break;
    }
  }
  fs::create_directories(options.output_dir);
  for (const auto& [file, bytes] : copies) write_file_atomically(file, bytes);
  outcome.jobs_copied = copies.size();
  outcome.jobs_total = m.job_count();
  outcome.jobs_present = present.size();
  // Job order, whichever folder each came from.
  auto order = [&m](const results::SweepJobResult& j) {
    std::size_t s = 0, a = 0;
    while (s < m.scenarios.size() && m.scenarios[s].name != j.scenario) ++s;
    while (a < m.algorithms.size() && m.algorithms[a] != j.algorithm) ++a;
    return std::tuple(s, a, j.run);
  };
  std::stable_sort(present.begin(), present.end(),
                   [&](const auto& x, const auto& y) { return order(x) < order(y); });
  outcome.written =
      write_tables(options.output_dir, m, present, options.baseline, &outcome.complete);
  outcome.written.insert(outcome.written.begin(),
                         fmt::format("jobs/ ({} files)", outcome.jobs_copied));
  outcome.seconds = since(t_start);
  return outcome;
}

}  // namespace auvplan::app
