// SPDX-License-Identifier: MIT
// Stable ids and display names of the peer algorithms (issue 8). Cheap to include: no OMPL or
// pagmo headers.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace auvplan::peers {

/// OMPL path planners, in report order: "ompl-rrtconnect", "ompl-rrtstar",
/// "ompl-informedrrtstar", "ompl-bitstar" (scenario::ompl_planner_ids(), the one list).
const std::vector<std::string>& ompl_planner_ids();
/// Whether `id` is one of ompl_planner_ids() (a planner `auvplan plan` runs through OMPL).
bool is_peer_planner(std::string_view id);

/// pagmo2 optimizers for the benchmark functions, in report order: "pagmo-pso", "pagmo-sga",
/// "pagmo-de", "pagmo-cmaes".
const std::vector<std::string>& pagmo_algorithm_ids();
/// Whether `id` is one of pagmo_algorithm_ids().
bool is_pagmo_algorithm(std::string_view id);

/// Name for tables and legends: "OMPL RRT-Connect", "OMPL RRT*", "OMPL Informed RRT*",
/// "OMPL BIT*", "pagmo2 PSO (different implementation)", …; our optimizers' ids get
/// optim::optimizer_display_name(); anything else is returned unchanged.
std::string algorithm_display_name(std::string_view id);

}  // namespace auvplan::peers
