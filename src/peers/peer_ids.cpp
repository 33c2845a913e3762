// SPDX-License-Identifier: MIT
#include "peers/peer_ids.h"

#include <algorithm>

#include "optim/optimizer.h"
#include "scenario/scenario.h"

namespace auvplan::peers {

// The list lives in the scenario module, so that planner.algorithms accepts exactly these ids.
const std::vector<std::string>& ompl_planner_ids() { return scenario::ompl_planner_ids(); }

bool is_peer_planner(std::string_view id) {
  const auto& ids = ompl_planner_ids();
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

const std::vector<std::string>& pagmo_algorithm_ids() {
  static const std::vector<std::string> ids{"pagmo-pso", "pagmo-sga", "pagmo-de", "pagmo-cmaes"};
  return ids;
}

bool is_pagmo_algorithm(std::string_view id) {
  const auto& ids = pagmo_algorithm_ids();
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

std::string algorithm_display_name(std::string_view id) {
  if (id == "ompl-rrtconnect") return "OMPL RRT-Connect";
  if (id == "ompl-rrtstar") return "OMPL RRT*";
  if (id == "ompl-informedrrtstar") return "OMPL Informed RRT*";
  if (id == "ompl-bitstar") return "OMPL BIT*";
  // The label says "different implementation" so nobody reads the column as our PSO or GA.
  if (id == "pagmo-pso") return "pagmo2 PSO (different implementation)";
  if (id == "pagmo-sga") return "pagmo2 SGA (different implementation)";
  if (id == "pagmo-de") return "pagmo2 DE (different implementation)";
  if (id == "pagmo-cmaes") return "pagmo2 CMA-ES (different implementation)";
  return optim::optimizer_display_name(id);
}

}  // namespace auvplan::peers
