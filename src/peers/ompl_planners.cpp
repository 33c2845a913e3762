// SPDX-License-Identifier: MIT
#include "peers/ompl_planners.h"

#include <fmt/format.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "peers/metrics.h"
#include "peers/peer_ids.h"
#include "planning/path_check.h"
#include "planning/path_geo.h"

namespace auvplan::peers {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

// Our obstacle test as OMPL's validity checker; counts every check (the planners' "evaluations").
class ObstacleValidityChecker final : public ob::StateValidityChecker {
 public:
  ObstacleValidityChecker(const ob::SpaceInformationPtr& si, const planning::Obstacles& obstacles,
                          std::atomic<std::uint64_t>& counter)
      : ob::StateValidityChecker(si), obstacles_(obstacles), counter_(counter) {}

  bool isValid(const ob::State* state) const override {
    counter_.fetch_add(1, std::memory_order_relaxed);
    const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    return !obstacles_.inside(v[0], v[1], v[2]);
  }

 private:
  const planning::Obstacles& obstacles_;
  std::atomic<std::uint64_t>& counter_;
};

std::invalid_argument unknown_planner(std::string_view id) {
  return std::invalid_argument(
      fmt::format("unknown OMPL planner '{}' (expected one of: ompl-rrtconnect, ompl-rrtstar, "
                  "ompl-informedrrtstar, ompl-bitstar)",
                  id));
}

ob::PlannerPtr make_planner(std::string_view id, const ob::SpaceInformationPtr& si,
                            double range_m) {
  if (id == "ompl-rrtconnect") {
    auto p = std::make_shared<og::RRTConnect>(si);
    if (range_m > 0.0) p->setRange(range_m);
    return p;
  }
  if (id == "ompl-rrtstar") {
    auto p = std::make_shared<og::RRTstar>(si);
    if (range_m > 0.0) p->setRange(range_m);
    return p;
  }
  if (id == "ompl-informedrrtstar") {
    auto p = std::make_shared<og::InformedRRTstar>(si);
    if (range_m > 0.0) p->setRange(range_m);
    return p;
  }
  // "kBITstar": the k-nearest BIT* (OMPL's default) renames itself with a warning otherwise.
  if (id == "ompl-bitstar") return std::make_shared<og::BITstar>(si, "kBITstar");
  throw unknown_planner(id);
}

LocalPoint to_local(const ob::State* s) {
  const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return {v[0], v[1], v[2]};
}

bool same_point(const LocalPoint& a, const LocalPoint& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}

double squared_distance(const LocalPoint& a, const LocalPoint& b) {
  const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return dx * dx + dy * dy + dz * dz;
}

// The full polyline start → goal of an intermediate solution. Planners report these differently
// (RRT* without start and goal, goal first), so orient the states and add the missing ends; the
// result is then the same polyline, bit for bit, as the final solution path.
std::vector<LocalPoint> start_to_goal(const std::vector<const ob::State*>& states,
                                      const LocalPoint& start, const LocalPoint& goal) {
  std::vector<LocalPoint> pts;
  pts.reserve(states.size() + 2);
  for (const ob::State* st : states) pts.push_back(to_local(st));
  if (!pts.empty() && squared_distance(pts.front(), goal) < squared_distance(pts.front(), start)) {
    std::reverse(pts.begin(), pts.end());
  }
  if (pts.empty() || !same_point(pts.front(), start)) pts.insert(pts.begin(), start);
  if (!same_point(pts.back(), goal)) pts.push_back(goal);
  return pts;
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

void OmplOptions::validate() const {
  if (!(time_limit_s > 0.0) || !std::isfinite(time_limit_s)) {
    throw std::invalid_argument(fmt::format("ompl.time_limit_s must be > 0, got {}", time_limit_s));
  }
  if (!(simplify_share > 0.0 && simplify_share < 1.0)) {
    throw std::invalid_argument(
        fmt::format("ompl.simplify_share must be in (0, 1), got {}", simplify_share));
  }
  if (!(motion_step_m >= 0.0) || !std::isfinite(motion_step_m)) {
    throw std::invalid_argument(
        fmt::format("ompl.motion_step_m must be >= 0, got {}", motion_step_m));
  }
  if (!(safety_margin_m >= 0.0) || !std::isfinite(safety_margin_m)) {
    throw std::invalid_argument(
        fmt::format("ompl.safety_margin_m must be >= 0, got {}", safety_margin_m));
  }
  if (!(range_m >= 0.0) || !std::isfinite(range_m)) {
    throw std::invalid_argument(fmt::format("ompl.range_m must be >= 0, got {}", range_m));
  }
}

std::uint32_t seed_ompl(std::uint64_t seed) {
  static std::once_flag once;
  static std::uint32_t used = 0;
  std::call_once(once, [seed] {
    auto folded = static_cast<std::uint32_t>(seed ^ (seed >> 32));
    if (folded == 0) folded = 1;  // OMPL ignores a zero seed
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(folded);
    used = folded;
  });
  return used;
}

OmplRun run_ompl_planner(const planning::PathProblem& problem, std::string_view planner, int run,
                         double time_budget_s, const OmplOptions& options, std::uint64_t seed,
                         double check_step) {
  options.validate();
  if (!is_peer_planner(planner)) throw unknown_planner(planner);
  if (!(time_budget_s > 0.0) || !std::isfinite(time_budget_s)) {
    throw std::invalid_argument(
        fmt::format("OMPL time budget must be > 0 seconds, got {}", time_budget_s));
  }
  const auto t0 = Clock::now();
  OmplRun out;
  OmplRunInfo& info = out.info;
  info.ompl_seed = seed_ompl(seed);
  info.time_budget_s = time_budget_s;

  const terrain::Terrain& terrain = problem.obstacles().terrain();
  const planning::VehicleLimits& limits = problem.options().vehicle;
  const LocalPoint start = problem.start(), goal = problem.goal();

  // The margin cannot exceed what the endpoints have to spare, or OMPL would reject them.
  const double spare_start = start.z - terrain.elevation(start.x, start.y) - limits.min_clearance_m;
  const double spare_goal = goal.z - terrain.elevation(goal.x, goal.y) - limits.min_clearance_m;
  info.margin_m =
      std::max(0.0, std::min({options.safety_margin_m, spare_start - 1e-9, spare_goal - 1e-9}));
  planning::VehicleLimits checker_limits = limits;
  checker_limits.min_clearance_m += info.margin_m;
  // The problem's seabed with the margin added to the clearance: sharing its seabed bounds keeps
  // the set-up out of the planner's budget.
  const planning::Obstacles obstacles(problem.obstacles(), checker_limits);

  const planning::SearchBox box = planning::search_box(terrain, limits);
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  bounds.setLow(0, box.x_lo), bounds.setHigh(0, box.x_hi);
  bounds.setLow(1, box.y_lo), bounds.setHigh(1, box.y_hi);
  bounds.setLow(2, box.z_lo), bounds.setHigh(2, box.z_hi);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  std::atomic<std::uint64_t> checks{0};
  si->setStateValidityChecker(std::make_shared<ObstacleValidityChecker>(si, obstacles, checks));
  const terrain::ElevationGrid& grid = terrain.grid();
  info.motion_step_m =
      options.motion_step_m > 0.0 ? options.motion_step_m : 0.1 * std::min(grid.dx, grid.dy);
  // OMPL takes the resolution as a fraction of the space's extent.
  si->setStateValidityCheckingResolution(
      std::min(1.0, info.motion_step_m / space->getMaximumExtent()));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> s(space), g(space);
  s[0] = start.x, s[1] = start.y, s[2] = start.z;
  g[0] = goal.x, g[1] = goal.y, g[2] = goal.z;
  pdef->setStartAndGoalStates(s, g);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));

  planning::RunPlan& plan = out.plan;
  plan.algorithm = std::string(planner);
  plan.run = run;
  plan.seed = info.ompl_seed;
  // Every improving intermediate solution, costed like our paths, against states checked so far.
  pdef->setIntermediateSolutionCallback(
      [&](const ob::Planner*, const std::vector<const ob::State*>& states, const ob::Cost) {
        const std::vector<LocalPoint> pts = start_to_goal(states, start, goal);
        const double e = polyline_cost(problem, pts).total;
        if (plan.trace.empty() || e < plan.trace.back().best) {
          plan.trace.push_back({checks.load(std::memory_order_relaxed), e});
        }
      });

  ob::PlannerPtr p = make_planner(planner, si, options.range_m);
  p->setProblemDefinition(pdef);
  p->setup();

  const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(time_budget_s));
  const auto solve_deadline =
      options.simplify
          ? t0 + std::chrono::duration_cast<Clock::duration>(
                     std::chrono::duration<double>(time_budget_s * (1.0 - options.simplify_share)))
          : deadline;
  const std::uint64_t max_checks = options.max_states_checked;
  auto stop_at = [&](Clock::time_point when) {
    return ob::PlannerTerminationCondition([&checks, max_checks, when] {
      return Clock::now() >= when ||
             (max_checks > 0 && checks.load(std::memory_order_relaxed) >= max_checks);
    });
  };
  const ob::PlannerStatus status = p->solve(stop_at(solve_deadline));
  info.ompl_status = status.asString();
  info.exact_solution = status == ob::PlannerStatus::EXACT_SOLUTION;

  std::vector<LocalPoint> path;
  if (status == ob::PlannerStatus::EXACT_SOLUTION ||
      status == ob::PlannerStatus::APPROXIMATE_SOLUTION) {
    auto& solution = *pdef->getSolutionPath()->as<og::PathGeometric>();
    info.solution_states = solution.getStateCount();
    if (options.simplify && info.exact_solution) {
      og::PathSimplifier simplifier(si, pdef->getGoal(), pdef->getOptimizationObjective());
      // atLeastOnce = false: the budget is a budget, even if nothing is left for simplifying.
      simplifier.simplify(solution, stop_at(deadline), false);
    }
    for (std::size_t i = 0; i < solution.getStateCount(); ++i) {
      path.push_back(to_local(solution.getState(static_cast<unsigned>(i))));
    }
  }
  // A path always runs from start to goal: an approximate solution ends short of the goal and no
  // solution at all leaves the straight segment; the final check then reports either honestly.
  if (path.empty() || !same_point(path.front(), start)) path.insert(path.begin(), start);
  if (!same_point(path.back(), goal)) path.push_back(goal);
  info.states_checked = checks.load(std::memory_order_relaxed);

  plan.path = std::move(path);
  plan.cost = polyline_cost(problem, plan.path);
  if (plan.trace.empty() || plan.cost.total < plan.trace.back().best) {
    plan.trace.push_back({info.states_checked, plan.cost.total});
  }
  // The same trajectory stage and final check as our optimizers' routes.
  planning::finish_run(problem, plan, check_step);
  // Ends as the frame places them; plan_with_peers pins them to the user's exact endpoints.
  planning::locate_run(terrain.frame(), plan, terrain.frame().geo_from_local(plan.path.front()),
                       terrain.frame().geo_from_local(plan.path.back()));
  plan.evaluations = info.states_checked;
  plan.seconds = seconds_since(t0);
  return out;
}

}  // namespace auvplan::peers
