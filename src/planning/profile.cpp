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
  // Each value is justified by the measurement tables of docs/algorithms.md ("Profiles"): ten
  // sequential sweeps of eq. (10) per evaluation (what makes AMFA's routes straight); PSO's
  // velocity limit at 2 % of the range (the paper's Vmax = Xmax makes 1,000 km paths); FA's random
  // step at ±2 % of each coordinate's range (the paper's ±0.5 m cannot move a route out of a
  // canyon wall, so FA never left the path its first operators made).
  path.operators.contracting_sweeps = 10;
  options.pso.max_velocity_fraction = 0.02;
  options.fa.step = optim::FaStep::kRange;
  options.fa.alpha = 0.04;
}

}  // namespace auvplan::planning
