// SPDX-License-Identifier: MIT
// The optimizer options and the OMPL peer settings as JSON: the one writer and reader that
// result.json (plan_results.h) and the bench summary.json (bench_results.h) share, so both record
// every field a reader needs to re-run exactly. Keys and enumeration values are spelled as in
// scenario files — the writer and the reader walk the options structs' field tables
// (optim/algorithm_options.h, scenario/scenario.h) — so a block reads like the scenario's
// planner.amfa.
// Internal to auvplan_report (it includes nlohmann/json).
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "optim/algorithm_options.h"
#include "scenario/scenario.h"

namespace auvplan::results {

using PlanJson = nlohmann::ordered_json;

/// Reads values out of one JSON document, naming the file and the key path in every error.
class PlanJsonReader {
 public:
  explicit PlanJsonReader(std::filesystem::path file) : file_(std::move(file)) {}

  /// Throws InputError "FILE: error: KEY: WHAT".
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

  /// parent[key]; throws when parent is not an object or has no `key`. `path` is parent's path.
  const PlanJson& member(const PlanJson& parent, const std::string& key,
                         const std::string& path) const;
  // parent[key] as the named type; each throws InputError naming "path.key" when the member is
  // missing or of another JSON type (unsigned_integer also rejects negative numbers).
  double number(const PlanJson& parent, const std::string& key, const std::string& path) const;
  std::int64_t integer(const PlanJson& parent, const std::string& key,
                       const std::string& path) const;
  std::uint64_t unsigned_integer(const PlanJson& parent, const std::string& key,
                                 const std::string& path) const;
  bool boolean(const PlanJson& parent, const std::string& key, const std::string& path) const;
  std::string string(const PlanJson& parent, const std::string& key, const std::string& path) const;
  const PlanJson& array(const PlanJson& parent, const std::string& key,
                        const std::string& path) const;

  /// "path.key", or "key" for the top level.
  static std::string join(const std::string& path, const std::string& key);
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

/// Every option of optimizer `id` (one of scenario::optimizer_ids()) as a flat object in the
/// options struct's field order ({"beta0": 1.0, …, "repair": "lamarckian"}); an empty object for
/// any other id (an OMPL planner, a pagmo optimizer), which has no options here.
PlanJson algorithm_block_json(const optim::AlgorithmOptions& options, std::string_view id);

/// result.json's request.algorithm_options: {"population": P, "<id>": block, …} with a block for
/// each optimizer of `algorithms` (only what was used is recorded).
PlanJson algorithm_options_json(const optim::AlgorithmOptions& options,
                                const std::vector<std::string>& algorithms);

/// Reads algorithm_options_json()'s object `j` found at key path `path`. Blocks that are absent
/// keep their defaults (their algorithm did not run). In `format_version` 1 (result.json before
/// the options were complete) amfa.repair, pso.velocity_limit, pso.repair and ga.mutation may be
/// absent and then take today's defaults; from version 2 on every field is required. Throws
/// InputError naming the key for a missing field, a wrong type or an unknown enumeration value.
optim::AlgorithmOptions read_algorithm_options_json(const PlanJsonReader& r, const PlanJson& j,
                                                    const std::string& path, int format_version);

/// The OMPL settings of a plan as an object: time_limit_s, match_time_of, max_states_checked,
/// simplify, simplify_share, motion_step_m, safety_margin_m, range_m (the planner.ompl keys).
PlanJson ompl_settings_json(const scenario::OmplSettings& settings);

/// Reads ompl_settings_json()'s object `j` at key path `path`; every key is required. Throws
/// InputError naming the key.
scenario::OmplSettings read_ompl_settings_json(const PlanJsonReader& r, const PlanJson& j,
                                               const std::string& path);

}  // namespace auvplan::results
