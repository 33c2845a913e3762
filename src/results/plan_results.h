// SPDX-License-Identifier: MIT
// Result files of `auvplan plan`, written and read back (by `auvplan render`, the figure builder
// and regression tests).
//
// Folder layout (format "auvplan.plan", version 2):
//
//   DIR/result.json        everything: provenance, request, endpoint checks, per-algorithm summary,
//                          every run's metrics (paths and traces live in the CSV files), timing
//   DIR/summary.csv        one row per algorithm: runs, success rate, best/median/worst cost, …
//   DIR/metrics.csv        one row per run: the shared metric set of peers/metrics.h (length,
//                          clearances, turning, evaluations, wall seconds)
//   DIR/metrics.md         the same per algorithm as a Markdown table (medians over runs)
//   DIR/path.csv           the best run's path (also in its run folder)
//   DIR/path.geojson       the best run's path as GeoJSON
//   DIR/trace.csv          the best run's convergence trace
//   DIR/trajectory.csv     the best run's trajectory (planning/trajectory.h), dense samples
//   DIR/trajectory.kml     the same for Google Earth
//   DIR/mission.plan       the same as a QGroundControl mission for ArduSub
//   DIR/runs/<algo>-<NNN>/path.csv, path.geojson, trace.csv   every run (NNN = run index, 0-based)
//   DIR/runs/<algo>-<NNN>/trajectory.csv   every run, when vehicle limits shaped the trajectory
//
// With an invalid start or goal only result.json is written (status and message, no runs).
// Every value is deterministic for a given scenario, seed and binary except the "timing" object of
// result.json (wall-clock seconds and the thread count) and the seconds columns of metrics.csv and
// metrics.md, which a comparison should ignore (OMPL runs with a wall-time budget are
// machine-dependent altogether: peers/ompl_planners.h).
//
// result.json's request records every input of the plan, so that it can be re-run exactly:
// request.algorithm_options has population and one block per optimizer that ran with every field
// of its options struct (report/plan_algorithm_json.h), and request.ompl, present when an OMPL
// planner ran, the planner.ompl settings. Version 2 added amfa.repair, pso.velocity_limit,
// pso.repair, ga.mutation and request.ompl; a version 1 file is still read, those fields taking
// today's defaults (a version 1 file written before commit 027af89 ran GA with per-bit mutation,
// which the file cannot tell; re-plan to get a complete record). Version 3 added frame.projection
// and frame.scale_error (issue 13); a version 1 or 2 file was planned in the equirectangular frame
// with ETOPO5 on the file's axis (PlanRecord::legacy_geography), and its length_km values are the
// frame's, not geodesic.
//
// path.csv: index,lon_deg,lat_deg,depth_m,x,y,z — start, route points, goal; x, y, z in the
// planning frame (x east, y north, z up, metres; x and y divided by the horizontal compression);
// longitudes in the region's own convention, continuous across the antimeridian (179.5, 180.5).
// trajectory.csv: lon_deg,lat_deg,depth_m,distance_km,heading_deg,pitch_deg,turn_radius_m,
// clearance_m,time_s,x,y,z — one row per sample, spaced no farther apart than a quarter grid cell
// and a quarter of vehicle.min_turn_radius_m; distance real (3D) from the start, heading compass
// degrees and pitch degrees (up positive) towards the next sample, turn radius of the circle
// through the sample and its neighbours in real metres ("inf" when straight), clearance above the
// seabed, time at vehicle.speed_m_s (empty when unknown), then the planning-frame position. With
// limits off the samples are the route polyline at the final check's spacing.
// result.json gains, only for plans that use them (so other plans write what they always wrote):
// request.path.vehicle.{max_pitch_deg, min_turn_radius_m, min_depth_m, speed_m_s},
// request.path.operators.contracting_rule, request.algorithm_options.amfa.update (when not the
// default), and per run shaped by vehicle limits cost.{steep_segments, cramped_segments} and a
// "trajectory" object: waypoints (route point indices kept by the shortcut), fillet_radius_m,
// samples, length_km, duration_s (with a speed) and the final check limit by limit
// (pitch_deg, turn_radius_m, shallowest_depth_m, deepest_depth_m, clearance_m: value — null for an
// infinite turn radius —, along_km, at, limited, holds; feasible).
// trace.csv: evaluations,best_cost — every improvement of the best-so-far cost E.
// path.geojson: a FeatureCollection with the path as a LineString and the start and goal as Points.
// Coordinates are [lon, lat, elevation] as RFC 7946 defines the third element (metres, up
// positive), so a point 300 m deep has −300; the positive depths of the path's points are in the
// "depth_m" property. Longitudes are in [−180, 180] and a path across the antimeridian is cut
// there into a MultiLineString (RFC 7946 section 3.1.9), the cut points interpolated on the leg.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "planning/planner.h"
#include "scenario/scenario.h"

namespace auvplan::results {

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
  scenario::OmplSettings ompl;  // settings of the OMPL planners among request.algorithms, if any
  planning::PlanResult result;
  /// Read from a result.json older than version 3: planned in the equirectangular frame with
  /// ETOPO5 on the file's axis, whatever its resolved scenario says (those keys did not exist).
  bool legacy_geography = false;
};

/// Current result.json format version; load_plan_results() reads this and versions 1 and 2 and
/// rejects others.
inline constexpr int kPlanFormatVersion = 3;

/// The result folder of a scenario (`plan`'s default reports/NAME, a report's NAME): its name with
/// anything but [A-Za-z0-9._-] as '-'; "scenario" for an empty name, "." or ".."; a name longer
/// than 100 bytes is cut to its first 83 and a '-' and 16 hex digits of its hash (a file name may
/// hold 255 bytes).
std::string scenario_folder_name(const std::string& scenario_name);

/// Run folder of run `run` of `algorithm`, relative to the result folder ("runs/amfa-003").
std::string run_folder(const std::string& algorithm, int run);

/// Each algorithm of record.request with its parameters as compact JSON, from the writer
/// result.json uses, so figures (PNG tEXt chunks) and the result file never disagree: population
/// and the optimizer's block, or the OMPL settings for an OMPL planner. In request.algorithms
/// order.
std::vector<std::pair<std::string, std::string>> algorithm_parameters_json(
    const PlanRecord& record);

/// result.json text (2-space indented, keys in a fixed order).
std::string plan_result_json(const PlanRecord& record);
/// path.csv text of one run.
std::string path_csv(const planning::RunPlan& run);
/// trace.csv text of one run.
std::string trace_csv(const planning::RunPlan& run);
/// path.geojson text of one run.
std::string path_geojson(const planning::RunPlan& run);
/// Mission files stay within this distance (real metres) of the checked trajectory: waypoints are
/// the samples planning::simplify_samples() keeps at this tolerance.
inline constexpr double kMissionToleranceM = 1.0;

/// trajectory.csv text of one run: its trajectory's samples (header kTrajectoryHeader below),
/// time_s from `speed_m_s` (empty when 0), "inf" for a straight stretch's turn radius.
std::string trajectory_csv(const planning::RunPlan& run, double speed_m_s);
/// trajectory.kml text of one run: the trajectory as a KML 2.2 LineString (altitudeMode absolute,
/// depth as negative altitude), start and goal, and the route points in a folder. `name` is the
/// document's name.
std::string trajectory_kml(const planning::RunPlan& run, const std::string& name);
/// mission.plan text of one run: a QGroundControl plan for ArduSub, one waypoint per sample that
/// planning::simplify_samples() keeps at kMissionToleranceM, altitudes relative to the surface
/// (negative = depth); cruise speed `speed_m_s` (1 m/s when 0).
std::string mission_plan(const planning::RunPlan& run, double speed_m_s);
/// summary.csv text (one row per algorithm).
std::string summary_csv(const planning::PlanResult& result);

/// Writes the whole folder layout above into `dir` (created if missing), every file atomically, and
/// then removes the run folders of an earlier plan into `dir` that this one did not write (folders
/// runs/<algo>-<NNN> only; other files and folders are left alone); with no run (invalid start or
/// goal) also an earlier plan's best-path, trace, summary and metrics files and its
/// depth_profile, convergence and length_time figures. Throws std::runtime_error
/// naming the file or folder when one cannot be written or removed.
void write_plan_results(const std::filesystem::path& dir, const PlanRecord& record);

/// Reads a folder written by write_plan_results(): result.json plus every run's path.csv and
/// trace.csv. Throws InputError "PATH: error: …" naming the file and the key for a missing or
/// malformed file, a wrong format or version.
PlanRecord load_plan_results(const std::filesystem::path& dir);

}  // namespace auvplan::results
