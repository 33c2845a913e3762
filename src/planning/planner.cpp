// SPDX-License-Identifier: MIT
#include "planning/planner.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "core/geo_format.h"
#include "core/parallel.h"
#include "core/rng.h"
#include "optim/optimizer.h"
#include "planning/path_geo.h"

namespace auvplan::planning {

bool better_run(const RunPlan& a, const RunPlan& b) {
  const bool fa = a.status == PlanStatus::kFeasible, fb = b.status == PlanStatus::kFeasible;
  if (fa != fb) return fa;
  return a.cost.total < b.cost.total;
}

AlgorithmSummary summarize_runs(const std::string& algorithm, std::span<const RunPlan> runs) {
  AlgorithmSummary s;
  s.algorithm = algorithm;
  s.runs = static_cast<int>(runs.size());
  if (runs.empty()) return s;
  std::vector<double> costs, lengths, clearances;
  double total_cost = 0.0, total_seconds = 0.0;
  std::size_t best = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunPlan& r = runs[i];
    if (r.status == PlanStatus::kFeasible) ++s.feasible_runs;
    costs.push_back(r.cost.total);
    lengths.push_back(r.length_km);
    clearances.push_back(r.check.min_clearance_m);
    total_cost += r.cost.total;
    total_seconds += r.seconds;
    if (better_run(r, runs[best])) best = i;
  }
  s.success_rate = static_cast<double>(s.feasible_runs) / static_cast<double>(s.runs);
  s.best_cost = *std::min_element(costs.begin(), costs.end());
  s.worst_cost = *std::max_element(costs.begin(), costs.end());
  s.median_cost = median(costs);
  s.mean_cost = total_cost / static_cast<double>(s.runs);
  s.best_run = runs[best].run;
  s.best_length_km = runs[best].length_km;
  s.median_length_km = median(lengths);
  s.median_min_clearance_m = median(clearances);
  s.mean_seconds = total_seconds / static_cast<double>(s.runs);
  return s;
}

std::string_view to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kFeasible:
      return "feasible";
    case PlanStatus::kInfeasible:
      return "infeasible";
    case PlanStatus::kInvalidStart:
      return "invalid_start";
    case PlanStatus::kInvalidGoal:
      return "invalid_goal";
  }
  return "unknown";
}

PlanStatus plan_status_from_string(std::string_view id) {
  for (const PlanStatus s : {PlanStatus::kFeasible, PlanStatus::kInfeasible,
                             PlanStatus::kInvalidStart, PlanStatus::kInvalidGoal}) {
    if (to_string(s) == id) return s;
  }
  throw std::invalid_argument(
      fmt::format("unknown plan status '{}' (expected one of: feasible, infeasible, invalid_start, "
                  "invalid_goal)",
                  id));
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

void PlanRequest::validate() const {
  path.validate();
  algorithm_options.validate();
  if (algorithms.empty())
    throw std::invalid_argument("algorithms must name at least one optimizer");
  for (const auto& id : algorithms) (void)optim::make_optimizer(id, algorithm_options);
  for (std::size_t i = 0; i < algorithms.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (algorithms[i] == algorithms[j]) {
        throw std::invalid_argument(fmt::format("algorithms lists '{}' twice", algorithms[i]));
      }
    }
  }
  if (max_evaluations < 1) throw std::invalid_argument("max_evaluations must be >= 1, got 0");
  if (runs < 1) throw std::invalid_argument(fmt::format("runs must be >= 1, got {}", runs));
  if (first_run < 0) {
    throw std::invalid_argument(fmt::format("first_run must be >= 0, got {}", first_run));
  }
  if (!(check_step >= 0.0) || !std::isfinite(check_step)) {
    throw std::invalid_argument(fmt::format("check_step must be >= 0, got {}", check_step));
  }
  for (const auto* p : {&start, &goal}) {
    if (!std::isfinite(p->lon_deg) || !std::isfinite(p->lat_deg) || !std::isfinite(p->depth_m)) {
      throw std::invalid_argument(
          fmt::format("{} must have finite coordinates", p == &start ? "start" : "goal"));
    }
  }
}

EndpointCheck check_endpoint(const terrain::Terrain& terrain, const GeoPoint& point,
                             const VehicleLimits& limits) {
  EndpointCheck c;
  c.local = terrain.frame().local_from_geo(point);
  const GeoBox& region = terrain.frame().box();
  // The region decides, in geography: a point inside it is planned from even where the data end
  // half a cell short of the region's edge (the surface continues flat there).
  if (!region.contains(point.lon_deg, point.lat_deg)) {
    c.reason = fmt::format("{} is outside the region {}",
                           format_position(point.lon_deg, point.lat_deg), format_box(region));
    return c;
  }
  const double seabed_z = terrain.elevation(c.local.x, c.local.y);
  c.clearance_m = c.local.z - seabed_z;
  if (point.depth_m < 0.0) {
    c.reason = fmt::format("depth {} m is above the sea surface", point.depth_m);
  } else if (point.depth_m < limits.min_depth_m) {
    c.reason = fmt::format("depth {} m is shallower than the vehicle's min depth {} m",
                           point.depth_m, limits.min_depth_m);
  } else if (limits.max_depth_m > 0.0 && point.depth_m > limits.max_depth_m) {
    c.reason = fmt::format("depth {} m is deeper than the vehicle's max depth {} m", point.depth_m,
                           limits.max_depth_m);
  } else if (seabed_z > 0.0) {
    c.reason = fmt::format("{} is on land, {:.0f} m above sea level",
                           format_position(point.lon_deg, point.lat_deg), seabed_z);
  } else if (c.clearance_m < 0.0) {
    c.reason = fmt::format("depth {} m is below the seabed, which is {:.1f} m deep there",
                           point.depth_m, -seabed_z);
  } else if (c.clearance_m < limits.min_clearance_m) {
    c.reason = fmt::format(
        "depth {} m is {:.1f} m above the seabed ({:.1f} m deep there), less than the required "
        "clearance {} m",
        point.depth_m, c.clearance_m, -seabed_z, limits.min_clearance_m);
  } else {
    c.valid = true;
  }
  return c;
}

namespace {

// An endpoint on land in a grid that is mostly land is more likely a grid of depths read as
// elevations (bathymetry.sign) than a misplaced endpoint: say so.
std::string sign_hint(const terrain::Terrain& terrain, const EndpointCheck& end) {
  const double seabed_z = terrain.elevation(end.local.x, end.local.y);
  if (!(seabed_z > 0.0)) return {};
  const std::vector<double>& z = terrain.grid().z;
  const auto land = std::count_if(z.begin(), z.end(), [](double v) { return v > 0.0; });
  const double share = static_cast<double>(land) / static_cast<double>(z.size());
  if (share <= 0.5) return {};
  return fmt::format(
      "; {:.0f} % of the seabed grid is above sea level too: if the file holds "
      "depths (positive down), set bathymetry.sign: depth",
      std::floor(100.0 * share));
}

}  // namespace

void finish_run(const PathProblem& problem, RunPlan& run, double check_step) {
  const VehicleLimits& limits = problem.options().vehicle;
  const terrain::Terrain& terrain = problem.obstacles().terrain();
  run.trajectory = build_trajectory(problem.obstacles(), run.path, limits, check_step);
  run.trajectory_check = check_trajectory(terrain, run.trajectory, limits, check_step);
  run.check = run.trajectory_check.path;
  if (run.trajectory.shaped) {
    run.length_planning = planning_length(run.trajectory.points());
    run.length_km = run.trajectory.length_km();
  } else {
    run.length_planning = planning_length(run.path);
    run.length_km = frame_length_km(run.path, terrain.frame().horizontal_compression());
  }
  run.status = run.trajectory_check.feasible ? PlanStatus::kFeasible : PlanStatus::kInfeasible;
}

void locate_run(const LocalFrame& frame, RunPlan& run, const GeoPoint& start,
                const GeoPoint& goal) {
  run.geo_path = geo_path(frame, run.path, start, goal);
  if (!run.trajectory.shaped) run.length_km = real_length_km(run.geo_path);
  auto& samples = run.trajectory.samples;
  if (!samples.empty()) {
    samples.front().geo = run.geo_path.front();
    samples.back().geo = run.geo_path.back();
  }
}

std::string plan_message(const RunPlan& b, const VehicleLimits& limits) {
  if (!limits.shapes_trajectory()) {
    return b.status == PlanStatus::kFeasible
               ? fmt::format("feasible path found ({} run {}): {:.3f} km, min clearance {:.1f} m",
                             b.algorithm, b.run, b.length_km, b.check.min_clearance_m)
               : fmt::format(
                     "no collision-free path found; best ({} run {}) has min clearance {:.1f} m, "
                     "{} of {} check samples inside an obstacle",
                     b.algorithm, b.run, b.check.min_clearance_m, b.check.violating_samples,
                     b.check.samples);
  }
  const TrajectoryCheck& c = b.trajectory_check;
  if (b.status == PlanStatus::kFeasible) {
    std::string turn = std::isinf(c.turn.value)
                           ? std::string("no turns")
                           : fmt::format("tightest turn {:.0f} m", c.turn.value);
    return fmt::format(
        "feasible trajectory found ({} run {}): {:.3f} km, min clearance {:.1f} m, depth {:.1f} to "
        "{:.1f} m, steepest pitch {:.1f}°, {}",
        b.algorithm, b.run, b.length_km, c.clearance.value, c.shallowest.value, c.deepest.value,
        c.pitch.value, turn);
  }
  std::vector<std::string> broken;
  auto at = [](const LimitExtreme& e) { return fmt::format("at {:.2f} km", e.along_km); };
  if (!c.clearance.holds) {
    broken.push_back(fmt::format("clearance {:.1f} m < {} m {}", c.clearance.value,
                                 limits.min_clearance_m, at(c.clearance)));
  }
  if (!c.shallowest.holds) {
    broken.push_back(fmt::format("depth {:.1f} m < {} m {}", c.shallowest.value, limits.min_depth_m,
                                 at(c.shallowest)));
  }
  if (!c.deepest.holds) {
    broken.push_back(fmt::format("depth {:.1f} m > {} m {}", c.deepest.value, limits.max_depth_m,
                                 at(c.deepest)));
  }
  if (!c.pitch.holds) {
    broken.push_back(
        fmt::format("pitch {:.1f}° > {}° {}", c.pitch.value, limits.max_pitch_deg, at(c.pitch)));
  }
  if (!c.turn.holds) {
    broken.push_back(fmt::format("turn radius {:.0f} m < {} m {}", c.turn.value,
                                 limits.min_turn_radius_m, at(c.turn)));
  }
  std::string list;
  for (const auto& item : broken) list += (list.empty() ? "" : "; ") + item;
  return fmt::format("no feasible trajectory found; best ({} run {}) breaks {}", b.algorithm, b.run,
                     list.empty() ? std::string("the dense check") : list);
}

PlanResult plan_path(const terrain::Terrain& terrain, const PlanRequest& request,
                     const PlanProgress& progress) {
  request.validate();
  const auto wall_start = std::chrono::steady_clock::now();
  PlanResult result;
  result.horizontal_compression = terrain.frame().horizontal_compression();
  result.projection = terrain.frame().projection();
  result.scale_error = terrain.frame().scale_error().worst;
  result.box = search_box(terrain, request.path.vehicle);
  result.start = check_endpoint(terrain, request.start, request.path.vehicle);
  result.goal = check_endpoint(terrain, request.goal, request.path.vehicle);
  if (!result.start.valid) {
    result.status = PlanStatus::kInvalidStart;
    result.message = "invalid start: " + result.start.reason + sign_hint(terrain, result.start);
    return result;
  }
  if (!result.goal.valid) {
    result.status = PlanStatus::kInvalidGoal;
    result.message = "invalid goal: " + result.goal.reason + sign_hint(terrain, result.goal);
    return result;
  }

  const PathProblem problem(terrain, result.start.local, result.goal.local, request.path);
  result.collision_cost = problem.collision_cost();
  std::vector<std::unique_ptr<optim::Optimizer>> optimizers;
  for (const auto& id : request.algorithms) {
    optimizers.push_back(optim::make_optimizer(id, request.algorithm_options));
  }
  const auto runs_per_algorithm = static_cast<std::size_t>(request.runs);
  const std::size_t total = optimizers.size() * runs_per_algorithm;
  result.runs.resize(total);
  const optim::RunSettings settings{.max_evaluations = request.max_evaluations,
                                    .use_improve = request.use_improve && problem.has_improve()};
  std::mutex progress_mutex;
  std::size_t done = 0;

  result.threads = static_cast<unsigned>(std::min<std::size_t>(
      resolve_thread_count(request.threads), std::max<std::size_t>(total, 1)));
  parallel_for(total, request.threads, [&](std::size_t task) {
    const std::size_t a = task / runs_per_algorithm;
    const std::size_t r = task % runs_per_algorithm;
    RunPlan& out = result.runs[task];
    out.algorithm = request.algorithms[a];
    out.run = request.first_run + static_cast<int>(r);
    out.seed = derive_seed(request.seed, static_cast<std::uint64_t>(out.run));
    const auto t0 = std::chrono::steady_clock::now();
    Rng rng(out.seed);
    optim::RunResult run = optimizers[a]->minimize(problem, settings, rng);
    out.path = problem.decode(run.best_point);
    out.cost = problem.cost_terms(run.best_point);
    finish_run(problem, out, request.check_step);
    locate_run(terrain.frame(), out, request.start, request.goal);
    out.evaluations = run.evaluations;
    out.trace = std::move(run.improvements);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (progress) {
      std::lock_guard lock(progress_mutex);
      progress(out, ++done, total);
    }
  });

  for (std::size_t a = 0; a < optimizers.size(); ++a) {
    result.summaries.push_back(summarize_runs(
        request.algorithms[a],
        std::span<const RunPlan>(result.runs).subspan(a * runs_per_algorithm, runs_per_algorithm)));
  }
  std::size_t best = 0;
  for (std::size_t i = 1; i < result.runs.size(); ++i) {
    if (better_run(result.runs[i], result.runs[best])) best = i;
  }
  result.best = best;
  const RunPlan& b = result.runs[best];
  result.status = b.status;
  result.message = plan_message(b, request.path.vehicle);
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace auvplan::planning
