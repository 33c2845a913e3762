// SPDX-License-Identifier: MIT
#include "planning/path_options.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace auvplan::planning {

using schema::at_least;
using schema::closed;
using schema::flag;
using schema::left_open;
using schema::number;
using schema::open;

namespace {
constexpr double kMaxDepthM = 11000.0;   // deeper than the Challenger Deep: a file's typo guard
constexpr double kMaxTurnRadiusM = 1e6;  // a turn radius wider than any region
constexpr double kMaxSpeedMS = 100.0;    // faster than any underwater vehicle
}  // namespace

const schema::Table<CostOptions>& cost_fields() {
  using O = CostOptions;
  static const schema::Table<O> kTable{
      "cost",
      {number("length_weight", &O::length_weight, closed(0, 1), "ω1"),
       // ω2 = 0 would make the planner blind to obstacles: rejected rather than plan through rock.
       number("danger_weight", &O::danger_weight, left_open(0, 1), "ω2; ω1 + ω2 = 1")
           .in_files(closed(0, 1)),
       number("collision_cost", &O::collision_cost, at_least(0),
              "C of eq. (8), per point inside an obstacle, planning-frame metres")
           .with_note("0 = automatic"),
       number("samples_per_segment", &O::samples_per_segment, closed(1, 10000),
              "m of eq. (8): evaluating points per path segment")}};
  return kTable;
}

const schema::Table<VehicleLimits>& vehicle_fields() {
  using O = VehicleLimits;
  static const schema::Table<O> kTable{
      "vehicle",
      {number("min_clearance_m", &O::min_clearance_m, at_least(0),
              "required height above the seabed")
           .in_files(closed(0, kMaxDepthM))
           .with_unit("m"),
       number("max_depth_m", &O::max_depth_m, at_least(0), "deepest allowed depth")
           .in_files(closed(0, kMaxDepthM))
           .with_note("0 = no limit")
           .with_unit("m"),
       number("max_pitch_deg", &O::max_pitch_deg, schema::right_open(0, 90),
              "steepest climb or dive of the trajectory")
           .with_note("0 = no limit")
           .with_unit("°"),
       number("min_turn_radius_m", &O::min_turn_radius_m, at_least(0),
              "tightest horizontal turn of the trajectory")
           .in_files(closed(0, kMaxTurnRadiusM))
           .with_note("0 = no limit")
           .with_unit("m"),
       number("min_depth_m", &O::min_depth_m, at_least(0),
              "how far below the surface the vehicle must stay")
           .in_files(closed(0, kMaxDepthM))
           .with_note("0 = the surface")
           .with_unit("m"),
       number("speed_m_s", &O::speed_m_s, at_least(0), "cruise speed, for mission times")
           .in_files(closed(0, kMaxSpeedMS))
           .with_note("0 = unknown")
           .with_unit("m/s")}};
  return kTable;
}

const schema::Spellings<ContractingRule>& contracting_rule_spellings() {
  static const schema::Spellings<ContractingRule> kTable = {
      {"pair_sum", ContractingRule::kPairSum},
      {"midpoint_fraction", ContractingRule::kMidpointFraction}};
  return kTable;
}

const schema::Table<OperatorOptions>& operator_fields() {
  using O = OperatorOptions;
  static const schema::Table<O> kTable{
      "operators",
      {flag("excluding", &O::excluding, "push points inside an obstacle out along the normal"),
       flag("contracting", &O::contracting, "pull each point towards its neighbours"),
       number("resistance", &O::resistance, open(0, 1), "k of eq. (10)"),
       number("contracting_sweeps", &O::contracting_sweeps, closed(1, 1000),
              "sequential passes over the route points per application"),
       schema::choice("contracting_rule", &O::contracting_rule, contracting_rule_spellings(),
                      "what k scales: eq. (10) as printed, or the fraction of the way to the "
                      "neighbours' midpoint")}};
  return kTable;
}

const schema::Table<PathOptions>& path_fields() {
  using O = PathOptions;
  static const schema::Table<O> kTable = [] {
    std::vector<schema::Field<O>> fields = {
        number("route_points", &O::route_points, closed(1, 10000),
               "n of eq. (5): free points between start and goal")
            .in_files(closed(1, 1000))};
    fields = schema::join(fields, schema::rebase(cost_fields().fields, &O::cost, "cost."));
    fields = schema::join(fields, schema::rebase(vehicle_fields().fields, &O::vehicle, "vehicle."));
    fields =
        schema::join(fields, schema::rebase(operator_fields().fields, &O::operators, "operators."));
    return schema::Table<O>{"", std::move(fields)};
  }();
  return kTable;
}

void CostOptions::validate() const {
  schema::validate(cost_fields(), *this);
  if (std::abs(length_weight + danger_weight - 1.0) > 1e-9) {
    throw std::invalid_argument(
        fmt::format("cost.length_weight + cost.danger_weight must be 1 (eq. 6), got {} + {} = {}",
                    length_weight, danger_weight, length_weight + danger_weight));
  }
}

void VehicleLimits::validate() const {
  schema::validate(vehicle_fields(), *this);
  if (max_depth_m > 0.0 && !(min_depth_m < max_depth_m)) {
    throw std::invalid_argument(
        fmt::format("vehicle.min_depth_m must be < vehicle.max_depth_m ({}), got {}", max_depth_m,
                    min_depth_m));
  }
}

void OperatorOptions::validate() const { schema::validate(operator_fields(), *this); }

void PathOptions::validate() const {
  schema::validate(path_fields(), *this);
  cost.validate();     // the rule between the two weights (the fields passed above)
  vehicle.validate();  // and the one between the two depth limits
}

}  // namespace auvplan::planning
