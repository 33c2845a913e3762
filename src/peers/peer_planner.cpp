// SPDX-License-Identifier: MIT
#include "peers/peer_planner.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "optim/optimizer.h"
#include "peers/peer_ids.h"
#include "planning/path_geo.h"

namespace auvplan::peers {
namespace {

// The request without its peer ids (PlanRequest::validate and plan_path know only optimizers).
planning::PlanRequest optimizer_part(const planning::PlanRequest& request) {
  planning::PlanRequest sub = request;
  sub.algorithms.clear();
  for (const auto& id : request.algorithms) {
    if (!is_peer_planner(id)) sub.algorithms.push_back(id);
  }
  return sub;
}

}  // namespace

void PeerPlanOptions::validate() const { ompl.validate(); }

PeerPlanOptions peer_options(const scenario::PlannerSettings& planner) {
  const scenario::OmplSettings& s = planner.ompl;
  PeerPlanOptions o;
  o.ompl.time_limit_s = s.time_limit_s;
  o.ompl.max_states_checked = s.max_states_checked;
  o.ompl.simplify = s.simplify;
  o.ompl.simplify_share = s.simplify_share;
  o.ompl.motion_step_m = s.motion_step_m;
  o.ompl.safety_margin_m = s.safety_margin_m;
  o.ompl.range_m = s.range_m;
  o.match_time_of = s.match_time_of;
  return o;
}

void validate_peer_request(const planning::PlanRequest& request, const PeerPlanOptions& options) {
  options.validate();
  if (request.algorithms.empty()) {
    throw std::invalid_argument("algorithms must name at least one optimizer or planner");
  }
  for (std::size_t i = 0; i < request.algorithms.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (request.algorithms[i] == request.algorithms[j]) {
        throw std::invalid_argument(
            fmt::format("algorithms lists '{}' twice", request.algorithms[i]));
      }
    }
  }
  planning::PlanRequest sub = optimizer_part(request);
  // Everything but the algorithm list is checked by the planner's own rules; with only peers in
  // the list a stand-in optimizer lets it check the rest.
  if (sub.algorithms.empty()) sub.algorithms = {"amfa"};
  sub.validate();
  if (!options.match_time_of.empty()) {
    const auto& ids = request.algorithms;
    if (is_peer_planner(options.match_time_of) ||
        std::find(ids.begin(), ids.end(), options.match_time_of) == ids.end()) {
      throw std::invalid_argument(fmt::format(
          "match_time_of must name an optimizer of the request, got '{}'", options.match_time_of));
    }
  }
}

PeerPlanResult plan_with_peers(const terrain::Terrain& terrain,
                               const planning::PlanRequest& request, const PeerPlanOptions& options,
                               const planning::PlanProgress& progress) {
  validate_peer_request(request, options);
  const auto wall_start = std::chrono::steady_clock::now();
  const planning::PlanRequest ours = optimizer_part(request);
  std::vector<std::string> peer_ids;
  for (const auto& id : request.algorithms) {
    if (is_peer_planner(id)) peer_ids.push_back(id);
  }
  const auto runs_per_algorithm = static_cast<std::size_t>(request.runs);
  const std::size_t total = request.algorithms.size() * runs_per_algorithm;
  std::size_t done = 0;

  PeerPlanResult out;
  planning::PlanResult& result = out.result;
  planning::PlanResult mine;
  if (!ours.algorithms.empty()) {
    mine = planning::plan_path(terrain, ours,
                               [&](const planning::RunPlan& run, std::size_t, std::size_t) {
                                 ++done;
                                 if (progress) progress(run, done, total);
                               });
    if (mine.status == planning::PlanStatus::kInvalidStart ||
        mine.status == planning::PlanStatus::kInvalidGoal) {
      return {std::move(mine), {}};
    }
    result.start = mine.start;
    result.goal = mine.goal;
    result.box = mine.box;
  } else {
    result.box = planning::search_box(terrain, request.path.vehicle);
    result.start = planning::check_endpoint(terrain, request.start, request.path.vehicle);
    result.goal = planning::check_endpoint(terrain, request.goal, request.path.vehicle);
  }
  result.horizontal_compression = terrain.frame().horizontal_compression();
  result.projection = terrain.frame().projection();
  result.scale_error = terrain.frame().scale_error().worst;
  result.threads = mine.threads;  // OMPL runs one at a time on this thread
  if (!result.start.valid) {
    result.status = planning::PlanStatus::kInvalidStart;
    result.message = "invalid start: " + result.start.reason;
    return out;
  }
  if (!result.goal.valid) {
    result.status = planning::PlanStatus::kInvalidGoal;
    result.message = "invalid goal: " + result.goal.reason;
    return out;
  }
  const planning::PathProblem problem(terrain, result.start.local, result.goal.local, request.path);
  result.collision_cost = problem.collision_cost();

  // OMPL runs, one at a time on this thread.
  std::vector<planning::RunPlan> peer_runs;
  std::vector<OmplRunInfo> peer_infos;
  for (const auto& id : peer_ids) {
    for (std::size_t r = 0; r < runs_per_algorithm; ++r) {
      const int run_index = request.first_run + static_cast<int>(r);
      double budget = options.ompl.time_limit_s;
      if (!options.match_time_of.empty()) {
        for (const auto& run : mine.runs) {
          if (run.algorithm == options.match_time_of && run.run == run_index) {
            budget = run.seconds;
          }
        }
      }
      OmplRun one = run_ompl_planner(problem, id, run_index, budget, options.ompl, request.seed,
                                     request.check_step);
      // The endpoints are exactly what the user asked for, as in the planner.
      planning::locate_run(terrain.frame(), one.plan, request.start, request.goal);
      ++done;
      if (progress) progress(one.plan, done, total);
      peer_runs.push_back(std::move(one.plan));
      peer_infos.push_back(std::move(one.info));
    }
  }

  // Merge in request order.
  for (const auto& id : request.algorithms) {
    const std::size_t first = result.runs.size();
    if (is_peer_planner(id)) {
      for (std::size_t i = 0; i < peer_runs.size(); ++i) {
        if (peer_runs[i].algorithm != id) continue;
        out.ompl_runs.push_back({result.runs.size(), peer_infos[i]});
        result.runs.push_back(peer_runs[i]);
      }
    } else {
      for (const auto& run : mine.runs) {
        if (run.algorithm == id) result.runs.push_back(run);
      }
    }
    result.summaries.push_back(planning::summarize_runs(
        id, std::span<const planning::RunPlan>(result.runs).subspan(first, runs_per_algorithm)));
  }
  std::size_t best = 0;
  for (std::size_t i = 1; i < result.runs.size(); ++i) {
    if (planning::better_run(result.runs[i], result.runs[best])) best = i;
  }
  result.best = best;
  const planning::RunPlan& b = result.runs[best];
  result.status = b.status;
  result.message = planning::plan_message(b, request.path.vehicle);
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

}  // namespace auvplan::peers
