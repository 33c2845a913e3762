// SPDX-License-Identifier: MIT
// The AUV path problem of Liu et al. 2015, section 4: encoding (eq. 5), cost (eqs. 6–8), and the
// excluding (eq. 9) and contracting (eq. 10) operators, as an optim::Problem.
#pragma once

#include <cmath>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/geo.h"
#include "optim/problem.h"
#include "planning/path_options.h"
#include "terrain/terrain.h"

namespace auvplan::planning {

/// The obstacle test of DESIGN item 11 in the planning frame (x east, y north, z up, metres; x and
/// y divided by the horizontal compression). A point is inside an obstacle when it is shallower
/// than the vehicle's min depth (z > −min_depth_m; with the default 0, above the sea surface),
/// deeper than its max depth (when one is set), or closer to the seabed than the required clearance
/// (z < seabed + clearance, which includes "below the seabed"). Holds a reference to the terrain,
/// which must outlive it. Immutable and thread-safe.
class Obstacles {
 public:
  Obstacles(const terrain::Terrain& terrain, const VehicleLimits& limits);
  /// The same seabed with other limits (another clearance, say): shares the seabed bounds of
  /// `same_seabed`, the costly part of the set-up, so this costs a fraction of a millisecond.
  Obstacles(const Obstacles& same_seabed, const VehicleLimits& limits);

  /// Whether (x, y, z) is inside an obstacle. Inline because the cost calls it ~400 times per
  /// evaluation. The bicubic seabed lookup (the expensive part) is skipped when z is above an upper
  /// bound of the seabed over the point's patch of grid cell (a cell, or down to an eighth of one
  /// each way on small grids) plus the clearance.
  bool inside(double x, double y, double z) const {
    if (z > z_ceiling_ || z < z_floor_) return true;
    if (z >= z_always_clear_) return false;
    if (z >= cell_clear_z_[cell_index(x, y)]) return false;
    return z < terrain_->elevation(x, y) + clearance_;
  }
  bool inside(const LocalPoint& p) const { return inside(p.x, p.y, p.z); }

  /// Lowest z any point may have: -max_depth, or -infinity without a depth limit.
  double z_floor() const { return z_floor_; }
  /// Highest z any point may have: −min_depth_m (0, the surface, by default).
  double z_ceiling() const { return z_ceiling_; }
  double clearance() const { return clearance_; }
  const terrain::Terrain& terrain() const { return *terrain_; }
  /// Upper bound of the seabed elevation over the patch of grid cell holding (x, y) (clamped to the
  /// grid, as the terrain clamps), metres. Rigorous for the terrain's bicubic cells: the largest
  /// Bernstein coefficient of the patch's polynomial, plus 1e-6 m for rounding.
  double cell_max_elevation(double x, double y) const {
    return cell_clear_z_[cell_index(x, y)] - clearance_;
  }

 private:
  Obstacles(const terrain::Terrain& terrain, const VehicleLimits& limits,
            std::shared_ptr<const std::vector<double>> seabed_upper);
  std::size_t cell_index(double x, double y) const {
    double u = (x - x0_) * inv_dx_, v = (y - y0_) * inv_dy_;
    // Clamp as the terrain does (NaN goes to cell 0 too).
    u = u > 0.0 ? (u < u_last_ ? u : u_last_) : 0.0;
    v = v > 0.0 ? (v < v_last_ ? v : v_last_) : 0.0;
    return static_cast<std::size_t>(static_cast<int>(v)) * cells_x_ +
           static_cast<std::size_t>(static_cast<int>(u));
  }

  const terrain::Terrain* terrain_;
  // Per patch of grid cell, row-major: an upper bound of the seabed (shared between obstacle tests
  // of the same seabed).
  std::shared_ptr<const std::vector<double>> seabed_upper_;
  double clearance_;
  double z_floor_;
  double z_ceiling_;
  double z_always_clear_;             // above this z no seabed point is within the clearance
  std::vector<double> cell_clear_z_;  // per patch of grid cell: seabed upper bound + clearance
  double x0_, y0_, inv_dx_, inv_dy_;
  double u_last_, v_last_;  // largest cell index along x and y, as doubles
  std::size_t cells_x_;
};

/// E = ω1·E_L + ω2·E_D of one path and the counts behind E_D (eq. 8).
struct CostTerms {
  double total = 0.0;   // E, eq. (6)
  double length = 0.0;  // E_L, eq. (7): start → P1 → … → Pn → goal, planning-frame metres
  double danger = 0.0;  // E_D = C·(k1 + k2 + k3 + k4), eq. (8) extended by the vehicle limits
  int route_points_inside = 0;       // k1: route points inside an obstacle
  int evaluating_points_inside = 0;  // k2: evaluating points (m per segment) inside an obstacle
  int steep_segments = 0;    // k3: segments steeper than vehicle.max_pitch_deg (0 when unlimited)
  int cramped_segments = 0;  // k4: segments too short for the fillets of radius
                             // vehicle.min_turn_radius_m at their two ends (0 when unlimited)
};

/// The vehicle-limit part of the cost, counted as eq. (8) counts obstacles: each segment of a
/// polyline that breaks a limit adds one to a count that costs C, like one point inside an
/// obstacle, so (with the automatic C) every path that keeps every limit costs less than every path
/// that breaks one. In the planning frame, with the horizontal compression c:
///  - pitch: a segment is steep when |Δz| > tan(max pitch)·c·h, h its horizontal length;
///  - turns: the fillet of radius R (real metres; R/c in the frame) at a vertex whose horizontal
///    direction turns by θ needs a tangent length d = (R/c)·tan(θ/2) on both of its segments
///    (planning/trajectory.h fillets corners this way); a segment is cramped when the tangent
///    lengths at its two ends add up to more than h. Start and goal have no heading to keep
///    (d = 0). A segment without horizontal extent (vertical) has no direction: it is skipped and
///    the turn is measured between its neighbours, and it is steep whenever pitch is limited.
/// Immutable and thread-safe.
class LimitCounter {
 public:
  LimitCounter(const VehicleLimits& limits, double horizontal_compression);
  /// Whether any limit is counted (max_pitch_deg or min_turn_radius_m set).
  bool active() const { return pitch_slope_ > 0.0 || turn_radius_ > 0.0; }
  /// Adds the steep and cramped segments of the polyline of `count` points given by
  /// point(i) (a LocalPoint for i in [0, count)) to `terms`.
  template <typename PointAt>
  void count(std::size_t count, PointAt point, CostTerms& terms) const {
    visit(
        count, point, [&](std::size_t) { ++terms.steep_segments; },
        [&](std::size_t) { ++terms.cramped_segments; });
  }
  /// Calls steep(s) for every steep segment s (from point s to s + 1) and cramped(s) for every
  /// cramped one, in order.
  template <typename PointAt, typename Steep, typename Cramped>
  void visit(std::size_t count, PointAt point, Steep steep, Cramped cramped) const;

 private:
  double pitch_slope_;  // tan(max pitch)·c, 0 = unlimited
  double turn_radius_;  // R/c, planning-frame metres, 0 = unlimited
};

/// The path cost as an optim::Problem (Liu et al. 2015, section 4).
///
/// Encoding (eq. 5): x = (x1, y1, z1, …, xn, yn, zn), the n route points P1..Pn in the planning
/// frame; the start S and goal G are fixed and not part of x, so the path is S, P1, …, Pn, G with n
/// + 1 segments. Bounds: x and y span the region's box (intersected with the terrain grid), z spans
/// from the deepest seabed (or -max depth, whichever is shallower) to the surface z = 0.
///
/// Cost: E_L is the polyline length (eq. 7). E_D = C·(k1 + k2) (eq. 8), k1 counting route points
/// P1..Pn inside an obstacle and k2 the m evaluating points at t = j/(m+1), j = 1..m, of every
/// segment. The automatic C is 1.01·(ω1/ω2)·(n+1)·D with D the diagonal of the bounds box: no path
/// of n + 1 segments inside the box is longer than (n+1)·D, so ω2·C > ω1·E_L of any path, and any
/// path with a collision costs more than every collision-free path.
///
/// improve() applies the excluding operator and then the contracting operator (each when enabled in
/// the options); see exclude() and contract(). Immutable after construction and thread-safe; keeps
/// a reference to the terrain, which must outlive the problem.
class PathProblem final : public optim::Problem {
 public:
  /// `start` and `goal` in the planning frame. Throws std::invalid_argument for invalid options
  /// (PathOptions::validate) or an empty bounds box. Does not check the endpoints (the planner
  /// does).
  PathProblem(const terrain::Terrain& terrain, LocalPoint start, LocalPoint goal,
              const PathOptions& options);

  std::string name() const override { return "path"; }
  const optim::Bounds& bounds() const override { return bounds_; }
  /// E of eq. (6) at x (3n values).
  double evaluate(std::span<const double> x) const override;
  /// Excluding, then contracting (each if enabled); keeps x inside the bounds.
  void improve(std::span<double> x) const override;
  bool has_improve() const override {
    return options_.operators.excluding || options_.operators.contracting;
  }

  /// E and its terms at x.
  CostTerms cost_terms(std::span<const double> x) const;

  /// Excluding operator (eq. 9, read as DESIGN item 12): every route point inside an obstacle moves
  /// out along the seabed normal n by its distance to the clearance surface's tangent plane,
  /// (seabed + clearance − z)·n_z; that is repeated up to 4 times where the seabed curves, and if
  /// the point is still inside it moves vertically to seabed + clearance. A depth-limit violation
  /// moves the point up to the limit. Points end inside the bounds; a point that cannot leave (no
  /// room between the seabed plus clearance and the surface or depth limit) keeps its best attempt
  /// and the cost counts it. Points outside obstacles are not touched.
  void exclude(std::span<double> x) const;
  /// Excluding operator on one point; returns whether the point ends outside every obstacle.
  bool exclude_point(double& px, double& py, double& pz) const;

  /// Contracting operator (eq. 10), a sequential sweep i = 1..n (DESIGN item 13):
  /// P_i' = P_i + k·((P_{i-1} − P_i) + (P_{i+1} − P_i)) with the already-updated P_{i-1}, clamped
  /// to the bounds. With k ∈ (0, 1), P_i' = M + (1 − 2k)(P_i − M) for M the neighbours' midpoint,
  /// and |P−A| + |P−B| is convex and symmetric about M along that line, so no step lengthens the
  /// path. A step that would end inside an obstacle is halved up to 3 times and otherwise not
  /// taken, so no point moves into an obstacle. Repeats `operators.contracting_sweeps` times.
  /// With operators.contracting_rule = kMidpointFraction the step is k·(M − P_i) instead
  /// (P_i' = M + (1 − k)(P_i − M)), with the same guarantees.
  void contract(std::span<double> x) const;

  /// The full path S, P1..Pn, G.
  std::vector<LocalPoint> decode(std::span<const double> x) const;
  /// The encoding of n route points evenly spaced on the straight segment S–G.
  std::vector<double> straight_line() const;
  /// E_L of x (eq. 7), planning-frame metres.
  double length(std::span<const double> x) const;

  /// C of eq. (8) in use (the automatic value when the options say 0).
  double collision_cost() const { return collision_cost_; }
  const Obstacles& obstacles() const { return obstacles_; }
  const LimitCounter& limit_counter() const { return limits_; }
  const PathOptions& options() const { return options_; }
  LocalPoint start() const { return start_; }
  LocalPoint goal() const { return goal_; }
  int route_points() const { return options_.route_points; }

 private:
  void clamp_point(double& px, double& py, double& pz) const;

  const terrain::Terrain& terrain_;
  LocalPoint start_, goal_;
  PathOptions options_;
  Obstacles obstacles_;
  LimitCounter limits_;
  optim::Bounds bounds_;
  double x_lo_, x_hi_, y_lo_, y_hi_, z_lo_, z_hi_;
  double collision_cost_;
  std::vector<double> sample_t_;  // t = j/(m+1), j = 1..m, computed once
};

/// The planning-frame search box of a region: x, y from the frame's region rectangle
/// (LocalFrame::region_rect()) intersected with the grid, z from the deepest seabed (or −max
/// depth) to −min depth (0 by default). Throws std::invalid_argument if it is empty.
struct SearchBox {
  double x_lo, x_hi, y_lo, y_hi, z_lo, z_hi;
};
SearchBox search_box(const terrain::Terrain& terrain, const VehicleLimits& limits);

template <typename PointAt, typename Steep, typename Cramped>
void LimitCounter::visit(std::size_t count, PointAt point, Steep steep, Cramped cramped) const {
  if (!active() || count < 2) return;
  // One pass over the segments, keeping the last segment with a horizontal direction: its unit
  // direction, horizontal length, index and the tangent length already needed at its start.
  double prev_ux = 0.0, prev_uy = 0.0, prev_h = 0.0, prev_d = 0.0;
  std::size_t prev_s = 0;
  bool have_prev = false;
  LocalPoint a = point(0);
  for (std::size_t i = 1; i < count; ++i) {
    const LocalPoint b = point(i);
    const double dx = b.x - a.x, dy = b.y - a.y, dz = b.z - a.z;
    const double h = std::sqrt(dx * dx + dy * dy);
    a = b;
    if (pitch_slope_ > 0.0 && std::fabs(dz) > pitch_slope_ * h) steep(i - 1);
    if (turn_radius_ <= 0.0 || !(h > 0.0)) continue;
    const double ux = dx / h, uy = dy / h;
    if (have_prev) {
      // tan(θ/2) = |u×v| / (1 + u·v) for unit u, v; a full reversal needs an infinite tangent.
      const double cross = std::fabs(prev_ux * uy - prev_uy * ux);
      const double dot = prev_ux * ux + prev_uy * uy;
      const double d = 1.0 + dot > 0.0 ? turn_radius_ * cross / (1.0 + dot)
                                       : std::numeric_limits<double>::infinity();
      if (prev_d + d > prev_h) cramped(prev_s);
      prev_d = d;
    }
    prev_ux = ux, prev_uy = uy, prev_h = h, prev_s = i - 1;
    have_prev = true;
  }
  // The last segment ends at the goal (no tangent needed there).
  if (have_prev && prev_d > prev_h) cramped(prev_s);
}

/// Polyline length in the planning frame (metres, x and y compressed).
double planning_length(std::span<const LocalPoint> path);

}  // namespace auvplan::planning
