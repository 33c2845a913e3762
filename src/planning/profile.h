// SPDX-License-Identifier: MIT
// Planner profiles: named sets of defaults for the path problem's operators and the optimizers'
// options. `paper` is the paper's settings (for reproduction); `recommended` is what the
// measurements in docs/algorithms.md ("Profiles") justify for planning paths a vehicle can fly.
#pragma once

#include <string_view>

#include "core/schema.h"
#include "optim/algorithm_options.h"
#include "planning/path_options.h"

namespace auvplan::planning {

/// A planner profile (scenario key planner.profile).
enum class PlannerProfile {
  kPaper,        // Liu et al. 2015's settings and our paper-mode readings: today's defaults
  kRecommended,  // the settings the path-planning measurements favour (docs/algorithms.md)
};

/// Stable lowercase id: "paper", "recommended".
std::string_view to_string(PlannerProfile profile);

/// Spellings of PlannerProfile in files (the ids of to_string()).
const schema::Spellings<PlannerProfile>& profile_spellings();

/// Sets the defaults of `profile` in `path` (operators) and `options` (optimizer parameters),
/// leaving everything the profile does not name as it is (route points, cost, vehicle limits,
/// population). kPaper changes nothing. A scenario applies its profile first and its explicit
/// keys after, so a key always wins over the profile.
void apply_profile(PlannerProfile profile, PathOptions& path, optim::AlgorithmOptions& options);

}  // namespace auvplan::planning
