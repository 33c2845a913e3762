// SPDX-License-Identifier: MIT
// The planner request and the planning frame a scenario asks for, so `auvplan plan` and the report
// builder build it the same way.
#pragma once

#include "planning/planner.h"
#include "scenario/scenario.h"

namespace auvplan::scenario {

/// The PlanRequest of `s`: its endpoints, path options, planner.algorithms (which may include OMPL
/// planner ids; run those through peers::plan_with_peers), options, budget, runs, seed and
/// use_improve, on `threads` worker threads (0 = all cores; results do not depend on it).
/// check_step stays at its default. Does not validate (peers::validate_peer_request() or, without
/// OMPL ids, PlanRequest::validate() do).
planning::PlanRequest plan_request(const Scenario& s, unsigned threads);

/// The planning frame of `s`: its region, projection and horizontal compression.
LocalFrame planning_frame(const Scenario& s);

}  // namespace auvplan::scenario
