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

/// Obstacles: a point is inside one when it is above the sea surface, deeper than max_depth_m, or
/// closer to the seabed than min_clearance_m.
struct VehicleLimits {
  double min_clearance_m = 20.0;  // required height above the seabed, metres, >= 0
  double max_depth_m = 0.0;       // deepest allowed depth, metres; 0 = no limit besides the seabed
  void validate() const;
};

/// The excluding (eq. 9) and contracting (eq. 10) operators.
struct OperatorOptions {
  bool excluding = true;       // push points inside an obstacle out along the seabed normal
  bool contracting = true;     // pull each point towards its neighbours
  double resistance = 0.9553;  // k of eq. (10), in (0, 1)
  int contracting_sweeps = 1;  // sequential passes over the route points per call, >= 1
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

/// The fields of CostOptions, named "cost".
const schema::Table<CostOptions>& cost_fields();
/// The fields of VehicleLimits, named "vehicle".
const schema::Table<VehicleLimits>& vehicle_fields();
/// The fields of OperatorOptions, named "operators".
const schema::Table<OperatorOptions>& operator_fields();
/// Every field of PathOptions: route_points, then cost.*, vehicle.*, operators.*; unnamed.
const schema::Table<PathOptions>& path_fields();

}  // namespace auvplan::planning
