// SPDX-License-Identifier: MIT
// The planner: validates the endpoints, runs one or more optimizers on the PathProblem for several
// seeded runs, checks every returned path at fine resolution and summarises the runs.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/geo.h"
#include "optim/algorithm_options.h"
#include "optim/evaluator.h"
#include "planning/path_check.h"
#include "planning/path_options.h"
#include "planning/path_problem.h"
#include "planning/trajectory.h"
#include "terrain/terrain.h"

namespace auvplan::planning {

/// Expected outcomes of planning (OMPL-style status values, not exceptions).
enum class PlanStatus {
  kFeasible,      // the trajectory passed the final check
  kInfeasible,    // the best trajectory found still breaks a limit (fails the final check)
  kInvalidStart,  // the start is outside the region, shallower than the min depth (or above the
                  // surface), too deep or in the seabed
  kInvalidGoal,   // the same for the goal
};

/// Stable lowercase id: "feasible", "infeasible", "invalid_start", "invalid_goal".
std::string_view to_string(PlanStatus status);
/// Inverse of to_string(); throws std::invalid_argument for an unknown id.
PlanStatus plan_status_from_string(std::string_view id);

/// Everything a plan needs besides the terrain (the scenario maps to it; the CLI may override).
struct PlanRequest {
  GeoPoint start;                               // start (lon, lat, depth)
  GeoPoint goal;                                // goal (lon, lat, depth)
  PathOptions path;                             // encoding, cost, vehicle limits, operators
  std::vector<std::string> algorithms{"amfa"};  // optimizer ids (optim::optimizer_ids()), >= 1
  optim::AlgorithmOptions algorithm_options;    // population and per-algorithm parameters
  std::uint64_t max_evaluations = 60000;        // budget per run, >= 1
  int runs = 1;                                 // runs per algorithm, >= 1
  /// Index of the first run, >= 0: the runs are first_run .. first_run + runs − 1, run r seeded
  /// derive_seed(seed, r) as always, so one run of a larger experiment can be planned on its
  /// own and gives what it gives there (a sweep's jobs). 0 for every plan of `auvplan plan`.
  int first_run = 0;
  std::uint64_t seed = 1;   // run r uses Rng(derive_seed(seed, r))
  unsigned threads = 1;     // worker threads, 0 = all cores; never changes results
  bool use_improve = true;  // apply the enabled operators through the
                            // optimizer's improve() hook; false = none
  double check_step = 0.0;  // final check spacing, planning metres; 0 = default
  /// Throws std::invalid_argument naming the field ("runs must be >= 1, got 0"), including the
  /// nested options and unknown algorithm ids.
  void validate() const;
};

/// Result of checking one endpoint before planning.
struct EndpointCheck {
  bool valid = false;
  LocalPoint local;          // the endpoint in the planning frame
  double clearance_m = 0.0;  // height above the seabed (z − elevation), metres
  std::string reason;        // empty when valid, else a sentence for the user
};

/// Checks an endpoint: inside the region (longitude in either convention) and the grid, not above
/// the surface, not on land, not shallower than the vehicle's min depth, not deeper than its max
/// depth, at least the required clearance above the seabed. Reasons name positions as
/// 175.0000°W, 15.0000°S and land as "255 m above sea level".
EndpointCheck check_endpoint(const terrain::Terrain& terrain, const GeoPoint& point,
                             const VehicleLimits& limits);

/// One optimizer run and its checked best path.
struct RunPlan {
  std::string algorithm;                        // optimizer id
  int run = 0;                                  // run index within the algorithm, 0-based
                                                // (from request.first_run)
  std::uint64_t seed = 0;                       // derive_seed(request.seed, run)
  PlanStatus status = PlanStatus::kInfeasible;  // trajectory_check.feasible
  std::vector<LocalPoint> path;    // route points: start, P1..Pn, goal in the planning frame
  std::vector<GeoPoint> geo_path;  // the same points as (lon, lat, depth)
  CostTerms cost;                  // E and its terms of the best path (the route's)
  /// What the vehicle flies (build_trajectory of `path`); limits off, the route itself.
  Trajectory trajectory;
  TrajectoryCheck trajectory_check;  // the final check of `trajectory`, limit by limit
  // Lengths and the dense check are the trajectory's: limits off, those of the route polyline.
  double length_planning = 0.0;          // polyline length, planning-frame metres
  double length_km = 0.0;                // real, geodesic length (trajectory or geo_path), km
  PathCheck check;                       // final check at fine resolution (trajectory_check.path)
  std::uint64_t evaluations = 0;         // objective evaluations used
  std::vector<optim::TracePoint> trace;  // every improvement of the best-so-far cost
  double seconds = 0.0;  // wall-clock time of the run (the only non-deterministic field)
};

/// Statistics of one algorithm's runs.
struct AlgorithmSummary {
  std::string algorithm;
  int runs = 0;
  int feasible_runs = 0;
  double success_rate = 0.0;  // feasible_runs / runs
  double best_cost = 0.0, median_cost = 0.0, worst_cost = 0.0;
  double mean_cost = 0.0;
  double best_length_km = 0.0;  // length of the lowest-cost run
  double median_length_km = 0.0;
  double median_min_clearance_m = 0.0;
  int best_run = 0;  // run index of the lowest-cost run (feasible first)
  double mean_seconds = 0.0;
};

/// Everything plan_path() produces.
struct PlanResult {
  /// kFeasible/kInfeasible: the status of the best run; kInvalidStart/kInvalidGoal: nothing ran.
  PlanStatus status = PlanStatus::kInfeasible;
  std::string message;  // one line for the user explaining the status
  EndpointCheck start, goal;
  double collision_cost = 0.0;  // C of eq. (8) used
  SearchBox box{};              // planning-frame bounds of the search
  double horizontal_compression = 1.0;
  Projection projection = Projection::kAzimuthalEquidistant;  // of the planning frame
  double scale_error = 0.0;   // the frame's worst scale error over the region (0.01 = 1 %)
  std::vector<RunPlan> runs;  // algorithm-major: all runs of algorithms[0], then [1], …
  std::vector<AlgorithmSummary> summaries;  // one per algorithm, request order
  std::optional<std::size_t> best;          // index into runs of the best run (feasible first)
  double seconds = 0.0;                     // wall-clock time of all runs
  unsigned threads = 1;  // worker threads that ran: the request's count resolved (0 = all
                         // cores) and capped at the number of runs; not a result, a record
};

/// Called once per finished run (from the worker thread, serialised by the planner).
using PlanProgress = std::function<void(const RunPlan& run, std::size_t done, std::size_t total)>;

/// Plans `request` over `terrain`. Validates the request (std::invalid_argument), checks both
/// endpoints (an invalid one is returned as kInvalidStart/kInvalidGoal without running anything),
/// then runs every algorithm `runs` times on up to `threads` threads. Run r of every algorithm uses
/// Rng(derive_seed(seed, r)), so results are the same for any thread count.
PlanResult plan_path(const terrain::Terrain& terrain, const PlanRequest& request,
                     const PlanProgress& progress = {});

/// Run a is better than run b: feasible first, then lower cost E (a tie keeps b, so the earlier
/// run wins when runs are scanned in order).
bool better_run(const RunPlan& a, const RunPlan& b);

/// Summary of one algorithm's runs: success rate, best/median/worst/mean cost, the best run (by
/// better_run()) and its length, median length and minimum clearance, mean wall time. Every
/// planner, ours and the peers', is summarised by this one rule.
AlgorithmSummary summarize_runs(const std::string& algorithm, std::span<const RunPlan> runs);

/// Fills run.trajectory, run.trajectory_check, run.check, the lengths and run.status from
/// run.path: the trajectory stage (build_trajectory with `problem`'s obstacles) and the final check
/// (check_trajectory at `check_step`, 0 = default). Limits off, exactly the route's check and
/// lengths. Every planner, ours and the peers', ends its runs with this.
void finish_run(const PathProblem& problem, RunPlan& run, double check_step);

/// Places a finished run in geography: run.geo_path from run.path through `frame` (geo_path(), so
/// its ends are exactly `start` and `goal`, what the user asked for), the trajectory's end samples
/// pinned likewise, and — limits off, where the route is the trajectory — run.length_km the
/// route's geodesic length (real_length_km). With limits on, the trajectory's lengths, pitch and
/// turn radii stay those of the planning frame with the compression undone, within the frame's
/// reported scale error of geodesic ones. Every planner calls it after finish_run().
void locate_run(const LocalFrame& frame, RunPlan& run, const GeoPoint& start, const GeoPoint& goal);

/// The one-line message of a plan whose best run is `best` (feasible or not). Limits off, the
/// wording of the route check ("feasible path found …"); with limits, the trajectory's, naming each
/// broken limit with where along the trajectory it breaks.
std::string plan_message(const RunPlan& best, const VehicleLimits& limits);

/// Median of `values` (mean of the two middle ones for an even count); 0 for none.
double median(std::vector<double> values);

}  // namespace auvplan::planning
