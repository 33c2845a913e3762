// SPDX-License-Identifier: MIT
// One plan with our optimizers and the OMPL peers side by side: the request's algorithm list may
// mix optimizer ids ("amfa") and OMPL planner ids ("ompl-rrtstar"); the result is one
// planning::PlanResult, so the plan result files, figures, report and compare treat the peers like
// any other algorithm.
#pragma once

#include <string>
#include <vector>

#include "peers/ompl_planners.h"
#include "planning/planner.h"
#include "scenario/scenario.h"
#include "terrain/terrain.h"

namespace auvplan::peers {

/// How the OMPL runs of a mixed plan get their wall-time budget.
struct PeerPlanOptions {
  OmplOptions ompl;  // settings of every OMPL run; ompl.time_limit_s is the fixed budget
  /// "" = every OMPL run gets ompl.time_limit_s. Otherwise an optimizer id of the request
  /// ("amfa"): OMPL run r gets the wall time that optimizer's run r took (equal wall time).
  std::string match_time_of;
  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

/// The peer options of a scenario's planner settings: planner.ompl field by field (time_limit_s,
/// max_states_checked, simplify, simplify_share, motion_step_m, safety_margin_m, range_m) and
/// match_time_of. Does not validate (the scenario loader has checked the ranges; a hand-built
/// PlannerSettings is checked by validate_peer_request()).
PeerPlanOptions peer_options(const scenario::PlannerSettings& planner);

/// PlanRequest::validate() for a request whose algorithms may include ompl_planner_ids(), plus
/// the peer options; match_time_of must name an optimizer of the request. Throws
/// std::invalid_argument naming the field ("algorithms lists 'ompl-rrtstar' twice").
void validate_peer_request(const planning::PlanRequest& request, const PeerPlanOptions& options);

/// Extra facts about the OMPL runs of a mixed plan (parallel to the OMPL runs in the result).
struct PeerRunInfo {
  std::size_t run_index = 0;  // index into PlanResult::runs
  OmplRunInfo info;
};

/// A mixed plan's result and the OMPL runs' own reports.
struct PeerPlanResult {
  planning::PlanResult result;
  std::vector<PeerRunInfo> ompl_runs;
};

/// Plans `request` like planning::plan_path(), but its algorithms may include OMPL planners.
/// Our optimizers run first (through plan_path, on request.threads threads); then the OMPL runs
/// one at a time on the calling thread (a wall-time budget means nothing with other work competing
/// for the core), planner by planner in request order, run r of each after run r − 1. Runs,
/// summaries and the best run are merged in request order, with the planner's rules (feasible
/// first, then lower cost E, where a peer's E is that of its polyline, peers/metrics.h
/// polyline_cost). An invalid start or goal returns kInvalidStart/kInvalidGoal without running
/// anything. OMPL's seed is request.seed, set once per process (peers/ompl_planners.h: the OMPL
/// runs of a second plan in the same process do not repeat the first's). Throws as
/// validate_peer_request().
PeerPlanResult plan_with_peers(const terrain::Terrain& terrain,
                               const planning::PlanRequest& request, const PeerPlanOptions& options,
                               const planning::PlanProgress& progress = {});

}  // namespace auvplan::peers
