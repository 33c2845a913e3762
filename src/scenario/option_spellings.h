// SPDX-License-Identifier: MIT
// How the optimizer options' enumerations are spelled in scenario files, and in the result files
// that record them (report/plan_algorithm_json.h): one table per enumeration, so a value reads
// and prints the same everywhere.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "optim/algorithm_options.h"

namespace auvplan::scenario {

/// Spellings of enumeration E, in the order docs/scenario-format.md lists them.
template <typename E>
using OptionTable = std::vector<std::pair<std::string, E>>;

/// The table of E; defined (below) for every enumeration of optim/algorithm_options.h.
template <typename E>
const OptionTable<E>& option_spellings();

template <>
inline const OptionTable<optim::AmfaStep>& option_spellings<optim::AmfaStep>() {
  static const OptionTable<optim::AmfaStep> kTable = {
      {"literal", optim::AmfaStep::kLiteral},
      {"per_coordinate", optim::AmfaStep::kPerCoordinate},
      {"root_d", optim::AmfaStep::kRootD},
      {"fixed", optim::AmfaStep::kFixed}};
  return kTable;
}

template <>
inline const OptionTable<optim::AttractionSign>& option_spellings<optim::AttractionSign>() {
  static const OptionTable<optim::AttractionSign> kTable = {
      {"towards", optim::AttractionSign::kTowards}, {"literal", optim::AttractionSign::kLiteral}};
  return kTable;
}

template <>
inline const OptionTable<optim::DistanceMetric>& option_spellings<optim::DistanceMetric>() {
  static const OptionTable<optim::DistanceMetric> kTable = {
      {"raw", optim::DistanceMetric::kRaw}, {"normalized", optim::DistanceMetric::kNormalized}};
  return kTable;
}

template <>
inline const OptionTable<optim::BrightestMove>& option_spellings<optim::BrightestMove>() {
  static const OptionTable<optim::BrightestMove> kTable = {
      {"random_walk", optim::BrightestMove::kRandomWalk}, {"stay", optim::BrightestMove::kStay}};
  return kTable;
}

template <>
inline const OptionTable<optim::FireflyEvaluation>& option_spellings<optim::FireflyEvaluation>() {
  static const OptionTable<optim::FireflyEvaluation> kTable = {
      {"each_move", optim::FireflyEvaluation::kEachMove},
      {"each_sweep", optim::FireflyEvaluation::kEachSweep}};
  return kTable;
}

template <>
inline const OptionTable<optim::RepairMemory>& option_spellings<optim::RepairMemory>() {
  static const OptionTable<optim::RepairMemory> kTable = {
      {"lamarckian", optim::RepairMemory::kLamarckian},
      {"baldwinian", optim::RepairMemory::kBaldwinian}};
  return kTable;
}

template <>
inline const OptionTable<optim::PsoVelocityLimit>& option_spellings<optim::PsoVelocityLimit>() {
  static const OptionTable<optim::PsoVelocityLimit> kTable = {
      {"magnitude", optim::PsoVelocityLimit::kMagnitude},
      {"half_range", optim::PsoVelocityLimit::kHalfRange}};
  return kTable;
}

template <>
inline const OptionTable<optim::GaMutation>& option_spellings<optim::GaMutation>() {
  static const OptionTable<optim::GaMutation> kTable = {
      {"per_variable", optim::GaMutation::kPerVariable}, {"per_bit", optim::GaMutation::kPerBit}};
  return kTable;
}

template <>
inline const OptionTable<optim::GaFitness>& option_spellings<optim::GaFitness>() {
  static const OptionTable<optim::GaFitness> kTable = {
      {"windowing", optim::GaFitness::kWindowing}, {"inverse", optim::GaFitness::kInverse}};
  return kTable;
}

/// The spelling of `value`. Throws std::logic_error for a value missing from its table (a new
/// enumerator nobody spelled).
template <typename E>
const std::string& option_name(E value) {
  for (const auto& [name, v] : option_spellings<E>()) {
    if (v == value) return name;
  }
  throw std::logic_error("option value missing from its spelling table");
}

/// The value spelled `name`, or nullopt.
template <typename E>
std::optional<E> parse_option(std::string_view name) {
  for (const auto& [n, v] : option_spellings<E>()) {
    if (n == name) return v;
  }
  return std::nullopt;
}

}  // namespace auvplan::scenario
