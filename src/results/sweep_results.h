// SPDX-License-Identifier: MIT
// Result files of `auvplan sweep` and `auvplan merge`: every (scenario, algorithm, run) job of a
// benchmark suite, one small file per finished job, and the tables made from them.
//
// Folder layout (format "auvplan.sweep", version 1):
//
//   DIR/sweep.json       the manifest: algorithms, runs, every scenario (name, file, SHA-256s,
//                        resolved YAML, straight-line and best-known lengths), tool and commit,
//                        and the shard this folder ran (1/1 for a whole sweep or a merge)
//   DIR/jobs/<scenario>/<algorithm>-<NNN>.json   one finished job (NNN = run, 0-based)
//   DIR/runs.csv         one row per finished job, in job order (analysis inputs, below)
//   DIR/timings.csv      wall-clock seconds of every finished job (the only machine-dependent file)
//   DIR/suite.csv, stats.csv, ranks.csv, profiles.csv, ecdf.csv, analysis.json
//                        the statistics (results/sweep_analysis.h), written once every job of the
//                        sweep is in the folder
//
// Jobs are numbered scenario-major, then algorithm, then run; shard K of N holds the jobs whose
// number is K − 1 modulo N (round robin, so every shard gets a share of every algorithm). A job's
// result depends on its scenario, algorithm, run, settings and binary only, never on the shard or
// thread that ran it, so merged shards give the files of a single-process sweep byte for byte,
// timings.csv and the "timing" object of the job files aside (and the OMPL planners' results,
// which are budgeted in wall time: peers/ompl_planners.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/geo.h"
#include "planning/planner.h"

namespace auvplan::results {

/// Current sweep.json and job file format version.
inline constexpr int kSweepFormatVersion = 1;

/// A best-known length of a scenario, from a reference.csv beside the scenario files.
struct ReferenceLength {
  double length_km = 0.0;  // best known real length, kilometres, > 0
  std::string found_by;    // how it was found ("ompl-bitstar 60 s, simplified")
};

/// Reads a reference.csv (header `scenario,best_known_km,found_by`; one row per scenario name).
/// Throws InputError "FILE:LINE: error: …" for a missing file, a wrong header, a malformed row, a
/// length that is not a number > 0 or a scenario listed twice.
std::map<std::string, ReferenceLength> load_reference_lengths(const std::filesystem::path& file);

/// One scenario of a sweep.
struct SweepScenario {
  std::string name{};             // unique within the sweep; its jobs' folder is
                                  // scenario_folder_name(name)
  std::string file{};             // the scenario file as given (not part of the sweep's identity)
  std::string file_sha256{};      // SHA-256 of the file's bytes
  std::string settings_sha256{};  // SHA-256 of everything that decides its results (the resolved
                                  // scenario with the sweep's overrides, ResultInputs::settings)
  std::string resolved_yaml{};    // the resolved scenario, to rebuild its seabed for figures
  std::string description{};      // the scenario's description (may be empty)
  double straight_km = 0.0;       // straight line from start to goal, real kilometres
  double best_known_km = 0.0;     // reference length, real km; 0 = none (the sweep's own best
                                  // feasible run is the reference then)
  std::string best_known_by{};    // how the reference was found (empty without one)
};

/// What a sweep folder holds: the jobs it is made of and the slice of them this folder ran.
struct SweepManifest {
  std::vector<std::string> algorithms;   // ids in job order
  int runs = 0;                          // runs per (scenario, algorithm), >= 1
  std::vector<SweepScenario> scenarios;  // in job order
  std::string tool_version;              // auvplan version
  std::string git_commit;                // commit of the binary
  int shard_index = 1;                   // K of --shard K/N; 1/1 = the whole sweep (or a merge)
  int shard_count = 1;                   // N

  /// Number of jobs of the whole sweep: scenarios × algorithms × runs.
  std::size_t job_count() const;
  /// SHA-256 (lowercase hex) of the sweep's identity: format version, tool version and commit,
  /// algorithms, runs, and every scenario's name and settings_sha256 and reference length (not the
  /// file paths, so shards made on different machines merge, and not the shard). Folders with
  /// equal ids hold jobs of the same sweep.
  std::string sweep_id() const;
};

/// One job of a sweep, by position.
struct SweepJobRef {
  std::size_t scenario = 0;   // index into SweepManifest::scenarios
  std::size_t algorithm = 0;  // index into SweepManifest::algorithms
  int run = 0;                // run index, 0-based
  std::size_t number = 0;     // position in job order
};

/// Every job of the sweep in job order (scenario-major, then algorithm, then run).
std::vector<SweepJobRef> sweep_jobs(const SweepManifest& manifest);

/// The jobs of shard `index` of `count` (1 <= index <= count): those whose number is
/// index − 1 modulo count, in job order. Throws std::invalid_argument for a bad shard.
std::vector<SweepJobRef> shard_jobs(const SweepManifest& manifest, int index, int count);

/// What one finished job produced.
struct SweepJobResult {
  std::string scenario{};   // scenario name
  std::string algorithm{};  // algorithm id
  int run = 0;              // run index
  std::uint64_t seed = 0;   // the run's seed (OMPL: the process-wide OMPL seed)
  planning::PlanStatus status = planning::PlanStatus::kInfeasible;
  double length_km = 0.0;          // real length, kilometres
  double length_planning_m = 0.0;  // length in the planning frame, metres
  double cost = 0.0;               // E of eqs. (6)–(8)
  double min_clearance_m = 0.0;    // final check: smallest height above the seabed
  double mean_clearance_m = 0.0;   // final check: mean height above the seabed along the path
  double turning_rad = 0.0;        // sum of real turning angles at the vertices
  std::uint64_t evaluations = 0;   // objective evaluations (OMPL: states checked)
  std::vector<GeoPoint> path{};    // the run's path, start to goal
  // Wall clock (machine-dependent; kept out of every table but timings.csv):
  double plan_seconds = 0.0;  // the planner's own time for the run
  double job_seconds = 0.0;   // the whole job: preparing, planning, writing its file
  std::string host{};         // the machine that ran it
  std::string shard{};        // "K/N" of the sweep that ran it
};

/// The job file of `algorithm` run `run` on `scenario`, relative to the sweep folder:
/// "jobs/<scenario_folder_name(scenario)>/<algorithm>-<NNN>.json".
std::string sweep_job_file(const std::string& scenario, const std::string& algorithm, int run);

/// A job file's text (2-space indented JSON, keys in a fixed order): format, version, sweep id,
/// the job's identity and results, its path as [lon, lat, depth] triples, and a "timing" object
/// (plan_seconds, job_seconds, host, shard).
std::string sweep_job_json(const SweepJobResult& job, const std::string& sweep_id);

/// Reads a job file. Throws InputError "PATH: error: KEY: …" for a missing or malformed file, a
/// wrong format or version, or a sweep id other than `sweep_id`.
SweepJobResult load_sweep_job(const std::filesystem::path& file, const std::string& sweep_id);

/// sweep.json's text.
std::string sweep_manifest_json(const SweepManifest& manifest);

/// Reads `dir`/sweep.json. Throws InputError naming the file and key for a missing or malformed
/// manifest or a wrong format or version.
SweepManifest load_sweep_manifest(const std::filesystem::path& dir);

/// runs.csv: header scenario,algorithm,run,seed,status,length_km,excess_pct,cost,min_clearance_m,
/// mean_clearance_m,turning_rad,evaluations; one row per job of `jobs` (in the given order).
/// excess_pct = 100·(length_km / reference − 1) for a feasible run, "inf" for one that failed the
/// final check; `reference_km[scenario]` is the scenario's reference length (0 or absent: "").
/// Numbers are printed with the shortest digits that read back exactly.
std::string sweep_runs_csv(const std::vector<SweepJobResult>& jobs,
                           const std::map<std::string, double>& reference_km);

/// timings.csv: header scenario,algorithm,run,plan_seconds,job_seconds,host,shard.
std::string sweep_timings_csv(const std::vector<SweepJobResult>& jobs);

}  // namespace auvplan::results
