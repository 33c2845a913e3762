// SPDX-License-Identifier: MIT
#include "scenario/scenario_request.h"

namespace auvplan::scenario {

planning::PlanRequest plan_request(const Scenario& s, unsigned threads) {
  planning::PlanRequest q;
  q.start = s.start;
  q.goal = s.goal;
  q.path = s.path;
  q.algorithms = s.planner.algorithms;
  q.algorithm_options = s.planner.options;
  q.max_evaluations = s.planner.evaluations;
  q.runs = s.planner.runs;
  q.seed = s.planner.seed;
  q.threads = threads;
  q.use_improve = s.planner.use_improve;
  return q;
}

LocalFrame planning_frame(const Scenario& s) {
  return LocalFrame(s.region, s.horizontal_compression, s.projection);
}

}  // namespace auvplan::scenario
