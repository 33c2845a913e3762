// SPDX-License-Identifier: MIT
// The metric set every planner is compared on (issue 8): our optimizers and the OMPL peers alike,
// computed from the same planning::RunPlan values so no algorithm is measured differently.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/geo.h"
#include "planning/path_problem.h"
#include "planning/planner.h"

namespace auvplan::peers {

/// The shared metrics of one run. Lengths and angles in the planning frame unless named "km";
/// clearances are vertical heights above the seabed from the final dense check
/// (planning/path_check.h).
struct PathMetrics {
  double length_planning_m = 0.0;  // polyline length, planning-frame metres
  double length_km = 0.0;          // real length (horizontal compression undone), kilometres
  double min_clearance_m = 0.0;    // smallest height above the seabed, metres
  double mean_clearance_m = 0.0;   // height above the seabed averaged along the path, metres
  double turning_rad = 0.0;       // smoothness: sum of turning angles at interior vertices, radians
  std::uint64_t evaluations = 0;  // objective evaluations (optimizers) or states checked (OMPL)
  double seconds = 0.0;           // wall time of the run (machine-dependent)
  bool feasible = false;          // the run passed the final check
};

/// Sum over the interior vertices of the angle between the incoming and outgoing segment, radians
/// in [0, π] each; a straight line gives 0. Zero-length segments are skipped (a repeated vertex
/// neither turns nor hides the turn around it). Horizontal components are multiplied by
/// `horizontal_scale` first: 1 measures in the planning frame (what the optimizers see), the
/// frame's compression measures real angles. Precondition: horizontal_scale > 0.
double turning_angle_sum(std::span<const LocalPoint> path, double horizontal_scale = 1.0);

/// The metrics of one planner run (its path, final check, evaluations and wall time).
PathMetrics path_metrics(const planning::RunPlan& run);

/// E = ω1·E_L + ω2·E_D (Liu et al. 2015, eqs. 6–8) of an arbitrary polyline, with the problem's
/// weights, collision cost C, obstacle test and m evaluating points per segment: k1 counts the
/// interior vertices inside an obstacle, k2 the points at t = j/(m+1) of every segment. For the
/// n + 2 points PathProblem::decode(x) gives, it equals PathProblem::cost_terms(x) exactly, so
/// a peer's path (any number of vertices) is costed like ours. Precondition: path.size() >= 2.
planning::CostTerms polyline_cost(const planning::PathProblem& problem,
                                  std::span<const LocalPoint> path);

/// The metrics of one algorithm over its runs: counts, the shortest feasible real length and the
/// median over runs of every metric (feasible or not, as the runs came out).
struct MetricsSummary {
  std::string algorithm;                 // id ("amfa", "ompl-rrtstar")
  int runs = 0;                          // runs of this algorithm
  int feasible_runs = 0;                 // runs that passed the final check
  double best_feasible_length_km = 0.0;  // shortest feasible real length; +inf when none is
  double median_length_km = 0.0;
  double median_length_planning_m = 0.0;
  double median_min_clearance_m = 0.0;
  double median_mean_clearance_m = 0.0;
  double median_turning_rad = 0.0;
  double median_evaluations = 0.0;  // objective evaluations or states checked
  double median_seconds = 0.0;      // wall time (machine-dependent)
};

/// One MetricsSummary per algorithm, in the order the algorithms first appear in result.runs.
std::vector<MetricsSummary> summarize_metrics(const planning::PlanResult& result);

/// metrics.csv: one row per run, header
/// algorithm,run,status,length_planning_m,length_km,min_clearance_m,mean_clearance_m,turning_rad,
/// evaluations,seconds (17 significant digits; seconds with microsecond resolution).
std::string metrics_csv(const planning::PlanResult& result);

/// A Markdown table, one row per algorithm in result order (labelled with
/// algorithm_display_name()): runs, feasible runs, the shortest feasible real length, and the
/// median over runs of every metric.
std::string metrics_markdown(const planning::PlanResult& result);

}  // namespace auvplan::peers
