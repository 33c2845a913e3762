// SPDX-License-Identifier: MIT
#include "planning/path_options.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace auvplan::planning {
namespace {

[[noreturn]] void fail(const std::string& field, const std::string& rule, double value) {
  throw std::invalid_argument(fmt::format("{} must be {}, got {}", field, rule, value));
}

}  // namespace

void CostOptions::validate() const {
  if (!(length_weight >= 0.0 && length_weight <= 1.0)) {
    fail("cost.length_weight", "in [0, 1]", length_weight);
  }
  // ω2 = 0 would make the planner blind to obstacles: reject it rather than plan through rock.
  if (!(danger_weight > 0.0 && danger_weight <= 1.0)) {
    fail("cost.danger_weight", "in (0, 1]", danger_weight);
  }
  if (std::abs(length_weight + danger_weight - 1.0) > 1e-9) {
    throw std::invalid_argument(
        fmt::format("cost.length_weight + cost.danger_weight must be 1 (eq. 6), got {} + {} = {}",
                    length_weight, danger_weight, length_weight + danger_weight));
  }
  if (!(collision_cost >= 0.0) || !std::isfinite(collision_cost)) {
    fail("cost.collision_cost", ">= 0 (0 = automatic)", collision_cost);
  }
  if (samples_per_segment < 1 || samples_per_segment > 10000) {
    fail("cost.samples_per_segment", "in [1, 10000]", samples_per_segment);
  }
}

void VehicleLimits::validate() const {
  if (!(min_clearance_m >= 0.0) || !std::isfinite(min_clearance_m)) {
    fail("vehicle.min_clearance_m", ">= 0", min_clearance_m);
  }
  if (!(max_depth_m >= 0.0) || !std::isfinite(max_depth_m)) {
    fail("vehicle.max_depth_m", ">= 0 (0 = no limit)", max_depth_m);
  }
}

void OperatorOptions::validate() const {
  if (!(resistance > 0.0 && resistance < 1.0))
    fail("operators.resistance", "in (0, 1)", resistance);
  if (contracting_sweeps < 1 || contracting_sweeps > 1000) {
    fail("operators.contracting_sweeps", "in [1, 1000]", contracting_sweeps);
  }
}

void PathOptions::validate() const {
  if (route_points < 1 || route_points > 10000) fail("route_points", "in [1, 10000]", route_points);
  cost.validate();
  vehicle.validate();
  operators.validate();
}

}  // namespace auvplan::planning
