// SPDX-License-Identifier: MIT
#include "planning/profile.h"

namespace auvplan::planning {

std::string_view to_string(PlannerProfile profile) {
  switch (profile) {
    case PlannerProfile::kPaper:
      return "paper";
    case PlannerProfile::kRecommended:
      return "recommended";
  }
  return "unknown";
}

const schema::Spellings<PlannerProfile>& profile_spellings() {
  static const schema::Spellings<PlannerProfile> kTable = {
      {"paper", PlannerProfile::kPaper}, {"recommended", PlannerProfile::kRecommended}};
  return kTable;
}

void apply_profile(PlannerProfile profile, PathOptions& path, optim::AlgorithmOptions& options) {
  if (profile == PlannerProfile::kPaper) return;
  // Each value below is a row of the measurement tables in docs/algorithms.md ("Profiles").
  path.operators.contracting_sweeps = 10;
  options.amfa.alpha_begin = 0.2;
  options.amfa.alpha_end = 0.08;
  options.pso.max_velocity_fraction = 0.02;
}

}  // namespace auvplan::planning
