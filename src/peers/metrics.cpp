// SPDX-License-Identifier: MIT
#include "peers/metrics.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <vector>

#include "core/csv.h"
#include "peers/peer_ids.h"

namespace auvplan::peers {

double turning_angle_sum(std::span<const LocalPoint> path, double horizontal_scale) {
  assert(horizontal_scale > 0.0);
  // Segment directions, skipping zero-length ones.
  std::vector<std::array<double, 3>> dirs;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double dx = (path[i].x - path[i - 1].x) * horizontal_scale;
    const double dy = (path[i].y - path[i - 1].y) * horizontal_scale;
    const double dz = path[i].z - path[i - 1].z;
    const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (len > 0.0) dirs.push_back({dx / len, dy / len, dz / len});
  }
  double total = 0.0;
  for (std::size_t i = 1; i < dirs.size(); ++i) {
    const auto& a = dirs[i - 1];
    const auto& b = dirs[i];
    // atan2(|a×b|, a·b) is accurate for small and near-π angles, where acos(a·b) is not.
    const double cx = a[1] * b[2] - a[2] * b[1];
    const double cy = a[2] * b[0] - a[0] * b[2];
    const double cz = a[0] * b[1] - a[1] * b[0];
    const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    total += std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), dot);
  }
  return total;
}

PathMetrics path_metrics(const planning::RunPlan& run) {
  PathMetrics m;
  m.length_planning_m = run.length_planning;
  m.length_km = run.length_km;
  m.min_clearance_m = run.check.min_clearance_m;
  m.mean_clearance_m = run.check.mean_clearance_m;
  // The turning of what the vehicle flies. Limits off: the route polyline in the planning frame,
  // as before the trajectory stage. With limits: the trajectory's samples in real angles, the
  // frame the limits are stated in (in the paper's 111×-compressed frame a real 20° climb
  // is 88.6°).
  m.turning_rad = run.trajectory.shaped ? turning_angle_sum(run.trajectory.points(),
                                                            run.trajectory.horizontal_compression)
                                        : turning_angle_sum(run.path);
  m.evaluations = run.evaluations;
  m.seconds = run.seconds;
  m.feasible = run.status == planning::PlanStatus::kFeasible;
  return m;
}

planning::CostTerms polyline_cost(const planning::PathProblem& problem,
                                  std::span<const LocalPoint> path) {
  assert(path.size() >= 2);
  const planning::Obstacles& obstacles = problem.obstacles();
  const planning::PathOptions& options = problem.options();
  const int m = options.cost.samples_per_segment;
  // The same t values and the same order of operations as PathProblem::cost_terms, so the two
  // agree to the last bit on our own paths (a test checks it).
  std::vector<double> sample_t(static_cast<std::size_t>(m));
  for (int j = 1; j <= m; ++j) sample_t[static_cast<std::size_t>(j - 1)] = j / (m + 1.0);
  planning::CostTerms terms;
  double length = 0.0;
  int k1 = 0, k2 = 0;
  for (std::size_t s = 1; s < path.size(); ++s) {
    const LocalPoint& a = path[s - 1];
    const LocalPoint& b = path[s];
    if (s + 1 < path.size() && obstacles.inside(b.x, b.y, b.z)) ++k1;
    const double dx = b.x - a.x, dy = b.y - a.y, dz = b.z - a.z;
    length += std::sqrt(dx * dx + dy * dy + dz * dz);
    for (const double t : sample_t) {
      if (obstacles.inside(a.x + t * dx, a.y + t * dy, a.z + t * dz)) ++k2;
    }
  }
  terms.length = length;
  terms.route_points_inside = k1;
  terms.evaluating_points_inside = k2;
  problem.limit_counter().count(
      path.size(), [&](std::size_t i) { return path[i]; }, terms);
  terms.danger =
      problem.collision_cost() * (k1 + k2 + terms.steep_segments + terms.cramped_segments);
  terms.total = options.cost.length_weight * length + options.cost.danger_weight * terms.danger;
  return terms;
}

std::string metrics_csv(const planning::PlanResult& result) {
  std::string out =
      "algorithm,run,status,length_planning_m,length_km,min_clearance_m,mean_clearance_m,"
      "turning_rad,evaluations,seconds\n";
  for (const auto& run : result.runs) {
    const PathMetrics m = path_metrics(run);
    out += fmt::format("{},{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{},{:.6f}\n",
                       csv::quote(run.algorithm), run.run, planning::to_string(run.status),
                       m.length_planning_m, m.length_km, m.min_clearance_m, m.mean_clearance_m,
                       m.turning_rad, m.evaluations, m.seconds);
  }
  return out;
}

std::vector<MetricsSummary> summarize_metrics(const planning::PlanResult& result) {
  std::vector<MetricsSummary> out;
  for (const auto& run : result.runs) {
    const bool seen = std::any_of(out.begin(), out.end(), [&](const MetricsSummary& s) {
      return s.algorithm == run.algorithm;
    });
    if (!seen) out.push_back({.algorithm = run.algorithm});
  }
  for (auto& s : out) {
    std::vector<double> km, planning_m, min_c, mean_c, turning, evals, secs;
    s.best_feasible_length_km = std::numeric_limits<double>::infinity();
    for (const auto& run : result.runs) {
      if (run.algorithm != s.algorithm) continue;
      const PathMetrics m = path_metrics(run);
      ++s.runs;
      if (m.feasible) {
        ++s.feasible_runs;
        s.best_feasible_length_km = std::min(s.best_feasible_length_km, m.length_km);
      }
      km.push_back(m.length_km);
      planning_m.push_back(m.length_planning_m);
      min_c.push_back(m.min_clearance_m);
      mean_c.push_back(m.mean_clearance_m);
      turning.push_back(m.turning_rad);
      evals.push_back(static_cast<double>(m.evaluations));
      secs.push_back(m.seconds);
    }
    s.median_length_km = planning::median(km);
    s.median_length_planning_m = planning::median(planning_m);
    s.median_min_clearance_m = planning::median(min_c);
    s.median_mean_clearance_m = planning::median(mean_c);
    s.median_turning_rad = planning::median(turning);
    s.median_evaluations = planning::median(evals);
    s.median_seconds = planning::median(secs);
  }
  return out;
}

std::string metrics_markdown(const planning::PlanResult& result) {
  std::string out =
      "| algorithm | runs | feasible | best length (km) | median length (km) | median length "
      "(planning m) | median min clearance (m) | median mean clearance (m) | median turning (rad) "
      "| median evaluations / states checked | median wall time (s) |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : summarize_metrics(result)) {
    const std::string best =
        s.feasible_runs > 0 ? fmt::format("{:.3f}", s.best_feasible_length_km) : "–";
    out += fmt::format(
        "| {} | {} | {} | {} | {:.3f} | {:.1f} | {:.1f} | {:.1f} | {:.3f} | {:.0f} | {:.3f} |\n",
        algorithm_display_name(s.algorithm), s.runs, s.feasible_runs, best, s.median_length_km,
        s.median_length_planning_m, s.median_min_clearance_m, s.median_mean_clearance_m,
        s.median_turning_rad, s.median_evaluations, s.median_seconds);
  }
  return out;
}

}  // namespace auvplan::peers
