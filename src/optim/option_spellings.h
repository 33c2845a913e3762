// SPDX-License-Identifier: MIT
// How the optimizer options' enumerations are spelled in scenario files and in the result files
// that record them: one table per enumeration, which the options' field tables
// (algorithm_options.h) name, so a value reads and prints the same everywhere.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/schema.h"
#include "optim/algorithm_options.h"

namespace auvplan::optim {

/// Spellings of enumeration E, in the order docs/scenario-format.md lists them.
template <typename E>
using OptionTable = schema::Spellings<E>;

/// The table of E; defined (below) for every enumeration of optim/algorithm_options.h.
template <typename E>
const OptionTable<E>& option_spellings();

template <>
inline const OptionTable<AmfaStep>& option_spellings<AmfaStep>() {
  static const OptionTable<AmfaStep> kTable = {{"literal", AmfaStep::kLiteral},
                                               {"per_coordinate", AmfaStep::kPerCoordinate},
                                               {"root_d", AmfaStep::kRootD},
                                               {"fixed", AmfaStep::kFixed}};
  return kTable;
}

template <>
inline const OptionTable<AttractionSign>& option_spellings<AttractionSign>() {
  static const OptionTable<AttractionSign> kTable = {{"towards", AttractionSign::kTowards},
                                                     {"literal", AttractionSign::kLiteral}};
  return kTable;
}

template <>
inline const OptionTable<DistanceMetric>& option_spellings<DistanceMetric>() {
  static const OptionTable<DistanceMetric> kTable = {{"raw", DistanceMetric::kRaw},
                                                     {"normalized", DistanceMetric::kNormalized}};
  return kTable;
}

template <>
inline const OptionTable<BrightestMove>& option_spellings<BrightestMove>() {
  static const OptionTable<BrightestMove> kTable = {{"random_walk", BrightestMove::kRandomWalk},
                                                    {"stay", BrightestMove::kStay}};
  return kTable;
}

template <>
inline const OptionTable<FireflyEvaluation>& option_spellings<FireflyEvaluation>() {
  static const OptionTable<FireflyEvaluation> kTable = {
      {"each_move", FireflyEvaluation::kEachMove}, {"each_sweep", FireflyEvaluation::kEachSweep}};
  return kTable;
}

template <>
inline const OptionTable<RepairMemory>& option_spellings<RepairMemory>() {
  static const OptionTable<RepairMemory> kTable = {{"lamarckian", RepairMemory::kLamarckian},
                                                   {"baldwinian", RepairMemory::kBaldwinian}};
  return kTable;
}

template <>
inline const OptionTable<FaStep>& option_spellings<FaStep>() {
  static const OptionTable<FaStep> kTable = {{"fixed", FaStep::kFixed}, {"range", FaStep::kRange}};
  return kTable;
}

template <>
inline const OptionTable<AmfaUpdate>& option_spellings<AmfaUpdate>() {
  static const OptionTable<AmfaUpdate> kTable = {{"gauss_seidel", AmfaUpdate::kGaussSeidel},
                                                 {"jacobi", AmfaUpdate::kJacobi}};
  return kTable;
}

template <>
inline const OptionTable<PsoVelocityLimit>& option_spellings<PsoVelocityLimit>() {
  static const OptionTable<PsoVelocityLimit> kTable = {
      {"magnitude", PsoVelocityLimit::kMagnitude}, {"half_range", PsoVelocityLimit::kHalfRange}};
  return kTable;
}

template <>
inline const OptionTable<GaMutation>& option_spellings<GaMutation>() {
  static const OptionTable<GaMutation> kTable = {{"per_variable", GaMutation::kPerVariable},
                                                 {"per_bit", GaMutation::kPerBit}};
  return kTable;
}

template <>
inline const OptionTable<GaFitness>& option_spellings<GaFitness>() {
  static const OptionTable<GaFitness> kTable = {{"windowing", GaFitness::kWindowing},
                                                {"inverse", GaFitness::kInverse}};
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

}  // namespace auvplan::optim
