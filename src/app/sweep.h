// SPDX-License-Identifier: MIT
// The sweep pipeline, for `auvplan sweep`, `auvplan merge`, a Slurm job array and GNU parallel:
// every (scenario, algorithm, run) job of a benchmark suite, each planned through the plan
// pipeline (run_plan.h) as one run of its scenario, saved as it finishes, so a sweep can stop and
// resume, run as shards on many machines, and be merged into the folder one process would have
// written (results/sweep_results.h has the layout and the guarantees).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/progress.h"
#include "planning/profile.h"
#include "results/sweep_analysis.h"
#include "results/sweep_results.h"

namespace auvplan::app {

/// What the sweep runs by default: the paper's four optimizers (budgeted in evaluations, so
/// deterministic) — the OMPL planners are named explicitly.
const std::vector<std::string>& default_sweep_algorithms();

/// One sweep (or one shard of it).
struct SweepOptions {
  std::vector<std::filesystem::path> inputs;   // scenario files and folders of them (every *.yaml
                                               // directly inside, by file name), in this order
  std::vector<std::string> algorithms{};       // ids (optimizers and OMPL planners); empty =
                                               // default_sweep_algorithms()
  int runs = 30;                               // runs per (scenario, algorithm), [1, 10000]
  std::optional<std::uint64_t> seed{};         // every scenario's planner.seed; unset = its own
  std::optional<std::uint64_t> evaluations{};  // every scenario's planner.evaluations
  std::optional<double> ompl_time_limit_s{};   // every scenario's planner.ompl.time_limit_s
  std::optional<planning::PlannerProfile> profile{};  // every scenario read with this
                                                      // planner.profile (its keys still win)
  std::vector<std::string> only{};  // run only these algorithms' jobs now (e.g. the wall-time
                                    // budgeted OMPL planners alone on a quiet machine); the sweep
                                    // is still all of `algorithms`; empty = every algorithm
  int shard_index = 1;              // run shard K of N (1 <= K <= N)
  int shard_count = 1;
  std::filesystem::path output_dir;  // the sweep folder; created if missing; non-empty
  unsigned threads = 0;              // jobs run at once, 0 = all cores; never changes results
  std::string baseline{};            // algorithm the statistics test against; "" = the first
  ProgressOptions progress{};        // where and how progress is shown
  /// Throws UsageError naming the option ("--runs: expected an integer in [1, 10000], got 0").
  void validate() const;
};

/// What run_sweep() did.
struct SweepOutcome {
  results::SweepManifest manifest;   // as written to sweep.json
  std::size_t jobs_in_shard = 0;     // jobs of this shard
  std::size_t jobs_run = 0;          // jobs planned now
  std::size_t jobs_reused = 0;       // jobs of this shard already in the folder (not run again)
  std::size_t jobs_present = 0;      // jobs of the whole sweep now in the folder
  bool complete = false;             // every job is there: the statistics were written
  double seconds = 0.0;              // wall time of everything
  double setup_seconds = 0.0;        // loading scenarios and seabeds, checking the folder
  double plan_seconds = 0.0;         // sum over the jobs run of the planner's own time
  double job_seconds = 0.0;          // sum over the jobs run of the whole job's time
  std::vector<std::string> written;  // files written, relative to the folder (jobs/ counted, not
                                     // listed: "jobs/ (N files)")
};

/// Runs the jobs of options' shard (of options.only's algorithms, when given) that the folder does
/// not hold yet, `threads` at a time, each
/// through app::single_run_job() and app::run_plan() over its scenario's seabed (loaded once per
/// scenario), writing each job's file as it finishes; then runs.csv and timings.csv over every
/// job in the folder, and, when the folder holds the whole sweep, the statistics. Every scenario
/// is loaded and every setting validated before anything is written. A sweep forces
/// planner.ompl.match_time_of to "" (a job runs alone, so OMPL gets time_limit_s). Throws
/// UsageError for bad options or a folder holding another sweep, InputError for a bad scenario or
/// reference.csv (two scenarios with one name included), WriteError when another process holds the
/// folder's lock (FolderLock: a second sweep into one folder is turned away, not mixed in),
/// std::runtime_error when a job or a write fails (jobs finished before it are kept).
SweepOutcome run_sweep(const SweepOptions& options);

/// Merging shard folders.
struct MergeOptions {
  std::vector<std::filesystem::path> inputs;  // sweep folders (shards) of one sweep, >= 1
  std::filesystem::path output_dir;           // the merged folder; may be one of the inputs
  std::string baseline{};                     // as SweepOptions::baseline
};

/// What merge_sweeps() did.
struct MergeOutcome {
  results::SweepManifest manifest;
  std::size_t jobs_total = 0;    // jobs of the sweep
  std::size_t jobs_present = 0;  // jobs found in the inputs (and the output folder)
  std::size_t jobs_copied = 0;   // job files copied into the output folder
  bool complete = false;         // every job found: the statistics were written
  double seconds = 0.0;
  std::vector<std::string> written;
};

/// Gathers the job files of `inputs` (and of the output folder, if it already holds this sweep)
/// into the output folder, copying each file's bytes (the first folder holding a job wins), then
/// writes sweep.json (shard 1/1), runs.csv, timings.csv and, when every job is there, the
/// statistics: the folder a single-process sweep of the same settings writes. Reads and checks
/// every input first: a folder without sweep.json or of another sweep is an InputError and nothing
/// is written.
MergeOutcome merge_sweeps(const MergeOptions& options);

/// The scenario files of `inputs`: files as given, folders expanded to the *.yaml files directly
/// inside them sorted by name. Throws InputError for a path that does not exist, a folder without
/// scenario files, or a file named twice.
std::vector<std::filesystem::path> sweep_scenario_files(
    const std::vector<std::filesystem::path>& inputs);

/// The jobs present in a sweep folder, in job order (every job file of `manifest` found and read).
/// Throws InputError for a job file that cannot be read or belongs to another sweep.
std::vector<results::SweepJobResult> load_sweep_jobs(const std::filesystem::path& dir,
                                                     const results::SweepManifest& manifest);

}  // namespace auvplan::app
