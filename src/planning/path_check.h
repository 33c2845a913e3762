// SPDX-License-Identifier: MIT
// The final, independent check of a planned path: dense sampling against the terrain, written
// separately from the cost function so that a bug or a coarse sampling in the cost cannot hide a
// collision.
#pragma once

#include <cstddef>
#include <span>

#include "core/geo.h"
#include "planning/path_options.h"
#include "terrain/terrain.h"

namespace auvplan::planning {

/// Result of check_path(). Clearances are vertical (z − seabed elevation at the same x, y), metres.
struct PathCheck {
  bool collision_free = false;        // every sample respects surface, depth limit and clearance
  bool hits_seabed = false;           // some sample is below the seabed itself (clearance < 0)
  std::size_t samples = 0;            // points checked, endpoints included
  std::size_t violating_samples = 0;  // samples inside an obstacle
  double step = 0.0;                  // largest spacing between samples, planning-frame metres
  double min_clearance_m = 0.0;       // smallest clearance over all samples
  LocalPoint min_clearance_at;        // where it occurs (planning frame)
  double min_clearance_along = 0.0;  // distance along the path to that point, planning-frame metres
  double mean_clearance_m = 0.0;     // clearance averaged over the path length (trapezoid rule)
  double max_depth_m = 0.0;          // deepest point of the path, metres
  double min_depth_m = 0.0;  // shallowest point of the path, metres (negative = above surface)
  LocalPoint min_depth_at;   // where the shallowest point is (planning frame)
  // Real distances along the path (horizontal compression undone), kilometres, of the points of
  // least clearance and least depth.
  double min_clearance_along_km = 0.0;
  double min_depth_along_km = 0.0;
};

/// Default spacing of check_path() samples: 1/100 of the smaller grid spacing, planning-frame
/// metres (0.83 for the paper's 5′ grid at 111.12× compression). The cost samples m = 10 points per
/// segment of ~50 planning metres, so this is a few hundred times finer.
double default_check_step(const terrain::Terrain& terrain);

/// Samples every segment of `path` (the full polyline, start and goal included) at a spacing of at
/// most `step` (planning-frame metres, > 0; 0 = default_check_step) and tests each sample against
/// `limits`: shallower than min_depth_m (0: above the surface), deeper than max_depth_m (when set),
/// or closer to the seabed than min_clearance_m is a violation. Precondition: path.size() >= 1.
/// Throws std::invalid_argument for a negative step or an empty path.
PathCheck check_path(const terrain::Terrain& terrain, std::span<const LocalPoint> path,
                     const VehicleLimits& limits, double step = 0.0);

}  // namespace auvplan::planning
