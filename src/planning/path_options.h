// SPDX-License-Identifier: MIT
#pragma once

#include "core/schema.h"

namespace auvplan::planning {

/// Cost of a candidate path, E = ω1·E_L + ω2·E_D (Liu et al. 2015, eqs. 6–8).
struct CostOptions {
  double length_weight = 0.5;  // ω1, in [0, 1]; ω1 + ω2 = 1
  double danger_weight = 0.5;  // ω2, in [0, 1]
  /// C of eq. (8), cost per route or evaluating point inside an obstacle, planning-frame metres.
  /// 0 means "automatic": C = 1.01·(ω1/ω2)·(n+1)·D with D the diagonal of the search box
  /// (PathProblem docs), so ω2·C exceeds ω1 times the longest possible path and one collision
  /// always costs more than any detour inside the region.
  double collision_cost = 0.0;
  int samples_per_segment = 10;  // m of eq. (8): evaluating points per path segment, >= 1
  void validate() const;
};

/// What the vehicle can do. Obstacles: a point is inside one when it is shallower than
/// min_depth_m (0: above the sea surface), deeper than max_depth_m, or closer to the seabed than
/// min_clearance_m. The pitch and turn limits apply to the trajectory the vehicle flies
/// (planning/trajectory.h). Every length is in real metres, whatever the frame's horizontal
/// compression. The defaults are today's behaviour ("limits off"): no pitch or turn limit, the
/// surface as the only ceiling, and then the trajectory is the route polyline itself.
struct VehicleLimits {
  double min_clearance_m = 20.0;   // required height above the seabed, metres, >= 0
  double max_depth_m = 0.0;        // deepest allowed depth, metres; 0 = no limit besides the seabed
  double max_pitch_deg = 0.0;      // steepest climb or dive, degrees, in [0, 90); 0 = no limit
  double min_turn_radius_m = 0.0;  // tightest horizontal turn, real metres, >= 0; 0 = no limit
  double min_depth_m = 0.0;  // shallowest allowed depth, metres, >= 0, < max_depth_m if that is set
  double speed_m_s = 0.0;    // cruise speed, m/s, >= 0; 0 = unknown (no mission times)
  /// Whether the trajectory stage shapes the route (any of max_pitch_deg, min_turn_radius_m,
  /// min_depth_m set); false = the trajectory is the route polyline, as before these limits.
  bool shapes_trajectory() const {
    return max_pitch_deg > 0.0 || min_turn_radius_m > 0.0 || min_depth_m > 0.0;
  }
  void validate() const;
};

/// How k of eq. (10) scales the contracting step (docs/algorithms.md, "Contracting operator").
enum class ContractingRule {
  kPairSum,  // S = k·((P_{i−1} − P_i) + (P_{i+1} − P_i)), eq. (10) as printed: at k > 0.5
             // the point overshoots its neighbours' midpoint M, to M − (2k − 1)(P_i − M)
  kMidpointFraction,  // S = k·(M − P_i): k is the fraction of the way to M, never overshooting
};

/// The excluding (eq. 9) and contracting (eq. 10) operators.
struct OperatorOptions {
  bool excluding = true;       // push points inside an obstacle out along the seabed normal
  bool contracting = true;     // pull each point towards its neighbours
  double resistance = 0.9553;  // k of eq. (10), in (0, 1)
  int contracting_sweeps = 1;  // sequential passes over the route points per call, >= 1
  ContractingRule contracting_rule = ContractingRule::kPairSum;  // what k scales
  void validate() const;
};

/// Everything the path problem needs besides the terrain and the endpoints.
struct PathOptions {
  int route_points = 30;  // n of eq. (5): free points between start and goal, >= 1
  CostOptions cost;
  VehicleLimits vehicle;
  OperatorOptions operators;
  void validate() const;
};

// Field tables (core/schema.h): key, member, range, meaning; the member's initialiser is the
// default. validate() walks them; so do the scenario loader, the YAML writer and the docs test.
// `in_files` ranges are what a scenario file accepts where that is stricter (a typo guard) or, for
// cost.danger_weight, wider (a file may say 0, which validate() rejects when a plan starts).

/// Spellings of ContractingRule in files ("pair_sum", "midpoint_fraction").
const schema::Spellings<ContractingRule>& contracting_rule_spellings();

/// The fields of CostOptions, named "cost".
const schema::Table<CostOptions>& cost_fields();
/// The fields of VehicleLimits, named "vehicle".
const schema::Table<VehicleLimits>& vehicle_fields();
/// The fields of OperatorOptions, named "operators".
const schema::Table<OperatorOptions>& operator_fields();
/// Every field of PathOptions: route_points, then cost.*, vehicle.*, operators.*; unnamed.
const schema::Table<PathOptions>& path_fields();

}  // namespace auvplan::planning
