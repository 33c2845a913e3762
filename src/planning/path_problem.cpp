// SPDX-License-Identifier: MIT
#include "planning/path_problem.h"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace auvplan::planning {
namespace {

// Excluded points land this far (metres) beyond the clearance surface, so that rounding in a later
// test of the same point cannot put them back inside.
constexpr double kExcludeMargin = 1e-6;
constexpr int kExcludeNormalSteps = 4;
constexpr int kContractHalvings = 3;

double distance(double ax, double ay, double az, double bx, double by, double bz) {
  const double dx = bx - ax, dy = by - ay, dz = bz - az;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// Subcells per grid cell along x and y for the seabed bounds: as many as keep the table at 65,536
// entries or fewer (8 for the paper's 24 × 24 cells, 2 for a 129² synthetic grid), so building it
// stays under ~20 ms while a small grid of large cells (ETOPO5's 9 km cells, where one reef lifts
// the bound of the whole cell) gets bounds 64 times as local: fewer points then need the bicubic
// lookup (BM_AmfaRecommendedRun 6–10 % faster than with 4, no faster with 16; docs/performance.md).
// Obstacle tests of the same seabed with other limits share the table (the OMPL peers' margin).
int subcells_per_cell(const terrain::ElevationGrid& g) {
  const double cells = static_cast<double>(g.nx - 1) * (g.ny - 1);
  for (const int s : {8, 4, 2}) {
    if (cells * s * s <= 65536.0) return s;
  }
  return 1;
}

// Upper bound of each of the s × s sub-patches of every bicubic cell from 16 samples of it: the
// samples at t, u ∈ {0, 1/3, 2/3, 1} of the sub-patch determine its polynomial (the cell's,
// restricted), whose Bernstein coefficients b = A⁻¹·V·A⁻ᵀ (A[a][k] = B_k(t_a), the cubic
// Bernstein basis at the sample positions) bound it from above by the convex-hull property.
// Row-major over the (nx − 1)·s × (ny − 1)·s sub-patches.
std::vector<double> cell_upper_bounds(const terrain::Terrain& terrain, int s) {
  const auto& g = terrain.grid();
  Eigen::Matrix4d a;
  for (int r = 0; r < 4; ++r) {
    const double t = r / 3.0, u = 1.0 - t;
    a(r, 0) = u * u * u;
    a(r, 1) = 3.0 * t * u * u;
    a(r, 2) = 3.0 * t * t * u;
    a(r, 3) = t * t * t;
  }
  const Eigen::Matrix4d inv = a.inverse();
  const std::size_t across = static_cast<std::size_t>(g.nx - 1) * s;
  std::vector<double> bounds(across * static_cast<std::size_t>(g.ny - 1) * s);
  for (int j = 0; j < (g.ny - 1) * s; ++j) {
    for (int i = 0; i < (g.nx - 1) * s; ++i) {
      Eigen::Matrix4d v;
      double scale = 0.0;
      for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) {
          // Sample positions strictly in the cell's own coordinates (a sub-patch's far corners
          // are the cell's nodes where they coincide).
          // i / s is the grid cell (integer division meant), i % s the patch within it.
          const double x =
              g.x0 + (i / s + (i % s + r / 3.0) / s) * g.dx;  // NOLINT(bugprone-integer-division)
          const double y =
              g.y0 + (j / s + (j % s + c / 3.0) / s) * g.dy;  // NOLINT(bugprone-integer-division)
          v(r, c) = terrain.elevation(x, y);
          scale = std::max(scale, std::abs(v(r, c)));
        }
      }
      const Eigen::Matrix4d b = inv * v * inv.transpose();
      // Rounding in the samples and the transform is ~1e-12 of the values; 1e-9 relative plus
      // 1e-6 m covers it with a wide margin.
      bounds[static_cast<std::size_t>(j) * across + i] = b.maxCoeff() + 1e-9 * scale + 1e-6;
    }
  }
  return bounds;
}

}  // namespace

Obstacles::Obstacles(const terrain::Terrain& terrain, const VehicleLimits& limits)
    : Obstacles(terrain, limits,
                std::make_shared<const std::vector<double>>(
                    cell_upper_bounds(terrain, subcells_per_cell(terrain.grid())))) {}

Obstacles::Obstacles(const Obstacles& same_seabed, const VehicleLimits& limits)
    : Obstacles(*same_seabed.terrain_, limits, same_seabed.seabed_upper_) {}

Obstacles::Obstacles(const terrain::Terrain& terrain, const VehicleLimits& limits,
                     std::shared_ptr<const std::vector<double>> seabed_upper)
    : terrain_(&terrain),
      seabed_upper_(std::move(seabed_upper)),
      clearance_(limits.min_clearance_m),
      z_floor_(limits.max_depth_m > 0.0 ? -limits.max_depth_m
                                        : -std::numeric_limits<double>::infinity()),
      z_ceiling_(limits.min_depth_m > 0.0 ? -limits.min_depth_m : 0.0) {
  const auto& g = terrain.grid();
  const int s = subcells_per_cell(g);
  cell_clear_z_.reserve(seabed_upper_->size());
  double highest = -std::numeric_limits<double>::infinity();
  for (const double b : *seabed_upper_) {
    highest = std::max(highest, b);
    cell_clear_z_.push_back(b + clearance_);
  }
  z_always_clear_ = highest + clearance_;
  x0_ = g.x0, y0_ = g.y0;
  inv_dx_ = s / g.dx, inv_dy_ = s / g.dy;
  // Largest sub-patch index; a coordinate on the far edge maps into the last one, as the terrain
  // maps it into its last cell.
  u_last_ = std::nextafter(static_cast<double>((g.nx - 1) * s), 0.0);
  v_last_ = std::nextafter(static_cast<double>((g.ny - 1) * s), 0.0);
  cells_x_ = static_cast<std::size_t>(g.nx - 1) * static_cast<std::size_t>(s);
}

LimitCounter::LimitCounter(const VehicleLimits& limits, double horizontal_compression)
    : pitch_slope_(limits.max_pitch_deg > 0.0
                       ? std::tan(limits.max_pitch_deg * (std::numbers::pi / 180.0)) *
                             horizontal_compression
                       : 0.0),
      turn_radius_(limits.min_turn_radius_m / horizontal_compression) {}

SearchBox search_box(const terrain::Terrain& terrain, const VehicleLimits& limits) {
  const PlaneRect region = terrain.frame().region_rect();
  const auto& grid = terrain.grid();
  SearchBox b{};
  b.x_lo = std::max(region.x_min, grid.x0);
  b.x_hi = std::min(region.x_max, grid.x_max());
  b.y_lo = std::max(region.y_min, grid.y0);
  b.y_hi = std::min(region.y_max, grid.y_max());
  // +0.0 without a min depth, not −0.0: a coordinate clamped to the surface must stay +0.0.
  b.z_hi = limits.min_depth_m > 0.0 ? -limits.min_depth_m : 0.0;
  b.z_lo = terrain.min_elevation();
  if (limits.max_depth_m > 0.0) b.z_lo = std::max(b.z_lo, -limits.max_depth_m);
  if (!(b.x_lo < b.x_hi) || !(b.y_lo < b.y_hi)) {
    throw std::invalid_argument(
        fmt::format("the region box and the terrain grid do not overlap (x [{}, {}], y [{}, {}])",
                    b.x_lo, b.x_hi, b.y_lo, b.y_hi));
  }
  if (!(b.z_lo < b.z_hi)) {
    throw std::invalid_argument(
        fmt::format("no depth range to plan in: the deepest seabed is at {} m", -b.z_lo));
  }
  return b;
}

PathProblem::PathProblem(const terrain::Terrain& terrain, LocalPoint start, LocalPoint goal,
                         const PathOptions& options)
    : terrain_(terrain),
      start_(start),
      goal_(goal),
      options_(options),
      obstacles_(terrain, options.vehicle),
      limits_(options.vehicle, terrain.frame().horizontal_compression()) {
  options_.validate();
  const SearchBox box = search_box(terrain, options_.vehicle);
  x_lo_ = box.x_lo, x_hi_ = box.x_hi, y_lo_ = box.y_lo, y_hi_ = box.y_hi;
  z_lo_ = box.z_lo, z_hi_ = box.z_hi;
  const auto n = static_cast<std::size_t>(options_.route_points);
  bounds_.lower.resize(3 * n);
  bounds_.upper.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    bounds_.lower[3 * i] = x_lo_, bounds_.upper[3 * i] = x_hi_;
    bounds_.lower[3 * i + 1] = y_lo_, bounds_.upper[3 * i + 1] = y_hi_;
    bounds_.lower[3 * i + 2] = z_lo_, bounds_.upper[3 * i + 2] = z_hi_;
  }
  const double diagonal = distance(x_lo_, y_lo_, z_lo_, x_hi_, y_hi_, z_hi_);
  const auto& cost = options_.cost;
  collision_cost_ = cost.collision_cost > 0.0 ? cost.collision_cost
                                              : 1.01 * (cost.length_weight / cost.danger_weight) *
                                                    static_cast<double>(n + 1) * diagonal;
  // With ω1 = 0 the automatic rule gives 0, but E_D must still count: any positive C then works.
  if (!(collision_cost_ > 0.0)) collision_cost_ = 1.0;
  const int m = cost.samples_per_segment;
  sample_t_.resize(static_cast<std::size_t>(m));
  for (int j = 1; j <= m; ++j) sample_t_[static_cast<std::size_t>(j - 1)] = j / (m + 1.0);
}

CostTerms PathProblem::cost_terms(std::span<const double> x) const {
  assert(x.size() == bounds_.dimension());
  const auto n = static_cast<std::size_t>(options_.route_points);
  CostTerms terms;
  double length = 0.0;
  int k1 = 0, k2 = 0;
  double ax = start_.x, ay = start_.y, az = start_.z;
  for (std::size_t s = 0; s <= n; ++s) {
    double bx, by, bz;
    if (s < n) {
      bx = x[3 * s], by = x[3 * s + 1], bz = x[3 * s + 2];
      if (obstacles_.inside(bx, by, bz)) ++k1;
    } else {
      bx = goal_.x, by = goal_.y, bz = goal_.z;
    }
    const double dx = bx - ax, dy = by - ay, dz = bz - az;
    length += std::sqrt(dx * dx + dy * dy + dz * dz);
    for (const double t : sample_t_) {
      if (obstacles_.inside(ax + t * dx, ay + t * dy, az + t * dz)) ++k2;
    }
    ax = bx, ay = by, az = bz;
  }
  terms.length = length;
  terms.route_points_inside = k1;
  terms.evaluating_points_inside = k2;
  limits_.count(
      n + 2,
      [&](std::size_t i) {
        if (i == 0) return start_;
        if (i == n + 1) return goal_;
        return LocalPoint{x[3 * (i - 1)], x[3 * (i - 1) + 1], x[3 * (i - 1) + 2]};
      },
      terms);
  terms.danger = collision_cost_ * (k1 + k2 + terms.steep_segments + terms.cramped_segments);
  terms.total = options_.cost.length_weight * length + options_.cost.danger_weight * terms.danger;
  return terms;
}

double PathProblem::evaluate(std::span<const double> x) const { return cost_terms(x).total; }

double PathProblem::length(std::span<const double> x) const {
  const auto n = static_cast<std::size_t>(options_.route_points);
  double total = 0.0;
  double ax = start_.x, ay = start_.y, az = start_.z;
  for (std::size_t i = 0; i < n; ++i) {
    total += distance(ax, ay, az, x[3 * i], x[3 * i + 1], x[3 * i + 2]);
    ax = x[3 * i], ay = x[3 * i + 1], az = x[3 * i + 2];
  }
  return total + distance(ax, ay, az, goal_.x, goal_.y, goal_.z);
}

void PathProblem::clamp_point(double& px, double& py, double& pz) const {
  px = std::clamp(px, x_lo_, x_hi_);
  py = std::clamp(py, y_lo_, y_hi_);
  pz = std::clamp(pz, z_lo_, z_hi_);
}

bool PathProblem::exclude_point(double& px, double& py, double& pz) const {
  if (!obstacles_.inside(px, py, pz)) return true;
  const double clearance = obstacles_.clearance();
  // Too deep: the depth limit is a horizontal plane, whose normal is vertical.
  if (pz < obstacles_.z_floor()) pz = obstacles_.z_floor() + kExcludeMargin;
  for (int step = 0; step < kExcludeNormalSteps; ++step) {
    const double floor_z = terrain_.elevation(px, py) + clearance;
    const double penetration = floor_z - pz;
    if (penetration <= 0.0) break;
    // Distance from P to the tangent plane of the clearance surface, measured along its normal.
    const Eigen::Vector3d n = terrain_.normal(px, py);
    const double move = (penetration + kExcludeMargin) * n.z();
    px += move * n.x();
    py += move * n.y();
    pz += move * n.z();
    clamp_point(px, py, pz);
    if (!obstacles_.inside(px, py, pz)) return true;
  }
  // Curved seabed or a clamp at the box edge: fall back to a vertical move, which always ends on
  // the clearance surface when there is water above it.
  const double floor_z = terrain_.elevation(px, py) + clearance + kExcludeMargin;
  if (pz < floor_z) pz = std::min(floor_z, z_hi_);
  if (pz < z_lo_) pz = z_lo_;
  return !obstacles_.inside(px, py, pz);
}

void PathProblem::exclude(std::span<double> x) const {
  const auto n = static_cast<std::size_t>(options_.route_points);
  for (std::size_t i = 0; i < n; ++i) exclude_point(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
}

void PathProblem::contract(std::span<double> x) const {
  const auto n = static_cast<std::size_t>(options_.route_points);
  // Both rules as S = kk·((P_{i−1} − P_i) + (P_{i+1} − P_i)): the fraction k of the way to the
  // midpoint is half of eq. (10)'s k.
  const double k = options_.operators.contracting_rule == ContractingRule::kMidpointFraction
                       ? 0.5 * options_.operators.resistance
                       : options_.operators.resistance;
  for (int sweep = 0; sweep < options_.operators.contracting_sweeps; ++sweep) {
    for (std::size_t i = 0; i < n; ++i) {
      const double* prev = i == 0 ? nullptr : &x[3 * (i - 1)];
      const double pvx = prev ? prev[0] : start_.x, pvy = prev ? prev[1] : start_.y,
                   pvz = prev ? prev[2] : start_.z;
      const double* next = i + 1 == n ? nullptr : &x[3 * (i + 1)];
      const double nxx = next ? next[0] : goal_.x, nxy = next ? next[1] : goal_.y,
                   nxz = next ? next[2] : goal_.z;
      double* p = &x[3 * i];
      // S = k·((P_{i-1} − P_i) + (P_{i+1} − P_i)), eq. (10).
      double sx = k * (pvx + nxx - 2.0 * p[0]);
      double sy = k * (pvy + nxy - 2.0 * p[1]);
      double sz = k * (pvz + nxz - 2.0 * p[2]);
      for (int attempt = 0; attempt <= kContractHalvings; ++attempt) {
        double qx = p[0] + sx, qy = p[1] + sy, qz = p[2] + sz;
        clamp_point(qx, qy, qz);
        if (!obstacles_.inside(qx, qy, qz)) {
          p[0] = qx, p[1] = qy, p[2] = qz;
          break;
        }
        sx *= 0.5, sy *= 0.5, sz *= 0.5;
      }
    }
  }
}

void PathProblem::improve(std::span<double> x) const {
  assert(x.size() == bounds_.dimension());
  if (options_.operators.excluding) exclude(x);
  if (options_.operators.contracting) contract(x);
}

std::vector<LocalPoint> PathProblem::decode(std::span<const double> x) const {
  const auto n = static_cast<std::size_t>(options_.route_points);
  if (x.size() != 3 * n) {
    throw std::invalid_argument(
        fmt::format("path encoding needs {} values (3 per route point), got {}", 3 * n, x.size()));
  }
  std::vector<LocalPoint> path;
  path.reserve(n + 2);
  path.push_back(start_);
  for (std::size_t i = 0; i < n; ++i) path.push_back({x[3 * i], x[3 * i + 1], x[3 * i + 2]});
  path.push_back(goal_);
  return path;
}

std::vector<double> PathProblem::straight_line() const {
  const auto n = static_cast<std::size_t>(options_.route_points);
  std::vector<double> x(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i + 1) / static_cast<double>(n + 1);
    x[3 * i] = start_.x + t * (goal_.x - start_.x);
    x[3 * i + 1] = start_.y + t * (goal_.y - start_.y);
    x[3 * i + 2] = start_.z + t * (goal_.z - start_.z);
    clamp_point(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
  }
  return x;
}

double planning_length(std::span<const LocalPoint> path) {
  double total = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    total += distance(path[i - 1].x, path[i - 1].y, path[i - 1].z, path[i].x, path[i].y, path[i].z);
  }
  return total;
}

}  // namespace auvplan::planning
