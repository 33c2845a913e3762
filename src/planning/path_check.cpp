// SPDX-License-Identifier: MIT
#include "planning/path_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace auvplan::planning {

double default_check_step(const terrain::Terrain& terrain) {
  const auto& grid = terrain.grid();
  return std::min(grid.dx, grid.dy) / 100.0;
}

PathCheck check_path(const terrain::Terrain& terrain, std::span<const LocalPoint> path,
                     const VehicleLimits& limits, double step) {
  if (path.empty()) throw std::invalid_argument("check_path: the path has no points");
  if (!(step >= 0.0) || !std::isfinite(step)) {
    throw std::invalid_argument("check_path: the step must be >= 0 (0 = default)");
  }
  if (step == 0.0) step = default_check_step(terrain);

  PathCheck check;
  check.min_clearance_m = std::numeric_limits<double>::infinity();
  check.max_depth_m = -std::numeric_limits<double>::infinity();
  check.min_depth_m = std::numeric_limits<double>::infinity();
  const double c = terrain.frame().horizontal_compression();
  double along = 0.0;
  double along_real = 0.0;  // metres
  double weighted_clearance = 0.0;
  double previous_clearance = 0.0;
  double previous_along = 0.0;
  double total_length = 0.0;

  // Deliberately not the cost's Obstacles class: this check is the independent second opinion.
  auto visit = [&](double x, double y, double z, double s, double s_real) {
    const double clearance = z - terrain.elevation(x, y);
    const double depth = -z;
    const bool bad = z > -limits.min_depth_m ||
                     (limits.max_depth_m > 0.0 && depth > limits.max_depth_m) ||
                     clearance < limits.min_clearance_m;
    if (bad) ++check.violating_samples;
    if (clearance < 0.0) check.hits_seabed = true;
    if (clearance < check.min_clearance_m) {
      check.min_clearance_m = clearance;
      check.min_clearance_at = {x, y, z};
      check.min_clearance_along = s;
      check.min_clearance_along_km = s_real / 1000.0;
    }
    check.max_depth_m = std::max(check.max_depth_m, depth);
    if (depth < check.min_depth_m) {
      check.min_depth_m = depth;
      check.min_depth_at = {x, y, z};
      check.min_depth_along_km = s_real / 1000.0;
    }
    if (check.samples > 0) {
      weighted_clearance += 0.5 * (clearance + previous_clearance) * (s - previous_along);
    }
    previous_clearance = clearance;
    previous_along = s;
    ++check.samples;
  };

  visit(path[0].x, path[0].y, path[0].z, 0.0, 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const LocalPoint& a = path[i - 1];
    const LocalPoint& b = path[i];
    const double dx = b.x - a.x, dy = b.y - a.y, dz = b.z - a.z;
    const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double len_real = std::sqrt(c * c * (dx * dx + dy * dy) + dz * dz);
    const auto pieces = static_cast<std::size_t>(std::max(1.0, std::ceil(len / step)));
    check.step = std::max(check.step, len / static_cast<double>(pieces));
    for (std::size_t j = 1; j <= pieces; ++j) {
      const double t = static_cast<double>(j) / static_cast<double>(pieces);
      if (j == pieces) {
        visit(b.x, b.y, b.z, along + len, along_real + len_real);  // exact endpoint, no drift
      } else {
        visit(a.x + t * dx, a.y + t * dy, a.z + t * dz, along + t * len, along_real + t * len_real);
      }
    }
    along += len;
    along_real += len_real;
  }
  total_length = along;
  check.mean_clearance_m =
      total_length > 0.0 ? weighted_clearance / total_length : check.min_clearance_m;
  check.collision_free = check.violating_samples == 0;
  return check;
}

}  // namespace auvplan::planning
