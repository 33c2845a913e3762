// SPDX-License-Identifier: MIT
// Result files of `auvplan plan`, written and read back (by `auvplan render`, the figure builder
// and regression tests).
//
// Folder layout (format "auvplan.plan", version 1):
//
//   DIR/result.json        everything: provenance, request, endpoint checks, per-algorithm summary,
//                          every run's metrics (paths and traces live in the CSV files), timing
//   DIR/summary.csv        one row per algorithm: runs, success rate, best/median/worst cost, …
//   DIR/path.csv           the best run's path (also in its run folder)
//   DIR/path.geojson       the best run's path as GeoJSON
//   DIR/trace.csv          the best run's convergence trace
//   DIR/runs/<algo>-<NNN>/path.csv, path.geojson, trace.csv   every run (NNN = run index, 0-based)
//
// With an invalid start or goal only result.json is written (status and message, no runs).
// Every value is deterministic for a given scenario, seed and binary except the "timing" object of
// result.json (wall-clock seconds and the thread count), which a comparison should ignore.
//
// path.csv: index,lon_deg,lat_deg,depth_m,x,y,z — start, route points, goal; x, y, z in the
// planning frame (x east, y north, z up, metres; x and y divided by the horizontal compression).
// trace.csv: evaluations,best_cost — every improvement of the best-so-far cost E.
// path.geojson: a FeatureCollection with the path as a LineString and the start and goal as Points.
// Coordinates are [lon, lat, elevation] as RFC 7946 defines the third element (metres, up
// positive), so a point 300 m deep has −300; the positive depths are in the "depth_m" property.
#pragma once

#include <filesystem>
#include <string>

#include "planning/planner.h"

namespace auvplan::report {

/// Where a set of plan results came from.
struct PlanProvenance {
  std::string scenario_name;    // the scenario's name
  std::string scenario_file;    // path as the user gave it
  std::string scenario_sha256;  // SHA-256 of the scenario file's bytes, lowercase hex
  std::string scenario_yaml;    // the resolved scenario (defaults and CLI overrides applied)
  std::string tool_version;     // auvplan version
  std::string git_commit;       // commit the binary was built from
};

/// The content of a result folder.
struct PlanRecord {
  PlanProvenance provenance;
  planning::PlanRequest request;
  planning::PlanResult result;
};

/// Current result.json format version; load_plan_results() rejects others.
inline constexpr int kPlanFormatVersion = 1;

/// Run folder of run `run` of `algorithm`, relative to the result folder ("runs/amfa-003").
std::string run_folder(const std::string& algorithm, int run);

/// result.json text (2-space indented, keys in a fixed order).
std::string plan_result_json(const PlanRecord& record);
/// path.csv text of one run.
std::string path_csv(const planning::RunPlan& run);
/// trace.csv text of one run.
std::string trace_csv(const planning::RunPlan& run);
/// path.geojson text of one run.
std::string path_geojson(const planning::RunPlan& run);
/// summary.csv text (one row per algorithm).
std::string summary_csv(const planning::PlanResult& result);

/// Writes the whole folder layout above into `dir` (created if missing), every file atomically.
/// Throws std::runtime_error naming the file when one cannot be written.
void write_plan_results(const std::filesystem::path& dir, const PlanRecord& record);

/// Reads a folder written by write_plan_results(): result.json plus every run's path.csv and
/// trace.csv. Throws InputError "PATH: error: …" naming the file and the key for a missing or
/// malformed file, a wrong format or version.
PlanRecord load_plan_results(const std::filesystem::path& dir);

}  // namespace auvplan::report
