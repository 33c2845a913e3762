// SPDX-License-Identifier: MIT
// OMPL path planners (RRT-Connect, RRT*, Informed RRT*, BIT*) as peers of our optimizers on exactly
// the same work: the same search box, the same seabed model and obstacle test (planning::Obstacles
// as OMPL's StateValidityChecker), and our own final dense path check on every result.
//
// Determinism, read before comparing numbers:
//  - OMPL's random numbers come from one process-wide seed (ompl::RNG::setSeed), which can be set
//    only once per process and before OMPL draws anything; every planner instance then takes its
//    seed from that global sequence. A run's result therefore depends on the seed AND on how many
//    OMPL planners ran before it in the same process (seed_ompl() below).
//  - A wall-time budget makes results machine-dependent: a faster machine does more iterations in
//    the same time. With options.max_states_checked the runs also stop after a fixed number of
//    validity checks, which is machine-independent (but still subject to the first point).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "planning/path_problem.h"
#include "planning/planner.h"

namespace auvplan::peers {

/// Settings of the OMPL peers (one set for every OMPL planner of a plan).
struct OmplOptions {
  double time_limit_s = 1.0;             // wall-time budget of one run, seconds, > 0
  std::uint64_t max_states_checked = 0;  // also stop after this many validity checks; 0 = no limit
  bool simplify = false;                 // PathSimplifier (shortcuts, smoothing) inside the budget
  double simplify_share = 0.2;           // share of the budget kept for simplifying, in (0, 1)
  /// Spacing of the motion validator's checks along an edge, planning-frame metres, >= 0; 0 = a
  /// tenth of the smaller grid spacing (8.3 m on the paper's 5′ grid at 111.12× compression).
  double motion_step_m = 0.0;
  /// Extra clearance the validity checker demands beyond the vehicle's, metres, >= 0, so that an
  /// edge dipping between two motion checks still passes our final check. Capped by the spare
  /// clearance of the start and goal (OMPL must accept both).
  double safety_margin_m = 1.0;
  double range_m = 0.0;  // longest edge RRT-Connect/RRT*/Informed RRT* add; 0 = OMPL's default
  /// Throws std::invalid_argument naming the field ("ompl.time_limit_s must be > 0, got 0").
  void validate() const;
};

/// What OMPL reported about one run, beyond the planning::RunPlan values.
struct OmplRunInfo {
  std::string ompl_status;           // OMPL's PlannerStatus ("Exact solution", "Timeout", …)
  bool exact_solution = false;       // OMPL reached the goal state exactly
  double time_budget_s = 0.0;        // the budget the run was given, seconds
  std::uint64_t states_checked = 0;  // validity checks made by the planner and the simplifier
  std::size_t solution_states = 0;   // states of OMPL's solution before simplifying (0: none)
  double margin_m = 0.0;             // safety margin actually used, metres
  double motion_step_m = 0.0;        // motion check spacing actually used, planning-frame metres
  std::uint32_t ompl_seed = 0;       // OMPL's process-wide seed
};

/// One OMPL run: the same values our planner produces per run, plus OMPL's own report.
struct OmplRun {
  /// algorithm = the planner id; seed = OMPL's process-wide seed; path from start to goal (the
  /// straight segment when OMPL found nothing, which the final check then rejects); cost = E of
  /// that polyline (polyline_cost); evaluations = states checked; trace = E of each improving
  /// intermediate solution against states checked so far; seconds = whole run.
  planning::RunPlan plan;
  OmplRunInfo info;
};

/// Seeds OMPL's process-wide RNG the first time it is called (from a 64-bit seed folded to OMPL's
/// 32 bits, never 0) and sets OMPL's log level to warnings; later calls change nothing and return
/// the seed in use. Thread-safe.
std::uint32_t seed_ompl(std::uint64_t seed);

/// Plans from problem.start() to problem.goal() with OMPL planner `planner` (one of
/// ompl_planner_ids()) over problem.search box (RealVectorStateSpace(3), planning frame), valid
/// states being those outside problem.obstacles() with the clearance raised by the safety margin.
/// Optimizing planners minimise path length. Stops at the wall-time budget `time_budget_s` (> 0;
/// instead of options.time_limit_s, so a caller can match another algorithm's wall time) or at
/// options.max_states_checked. The result is checked with planning::check_path at `check_step`
/// (0 = default) against the vehicle's true limits: status kFeasible only if that passes.
/// Calls seed_ompl(seed) first. Throws std::invalid_argument for an unknown planner, bad options
/// or a non-positive budget.
OmplRun run_ompl_planner(const planning::PathProblem& problem, std::string_view planner, int run,
                         double time_budget_s, const OmplOptions& options, std::uint64_t seed,
                         double check_step = 0.0);

}  // namespace auvplan::peers
