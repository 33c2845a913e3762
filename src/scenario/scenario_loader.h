// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "scenario/scenario.h"

namespace auvplan::scenario {

/// How a scenario is read, beyond its text.
struct LoadOptions {
  /// The planner profile to read the file with, as if its planner.profile said so (the command
  /// line's --profile); the file's own keys still override the profile's defaults. Unset = the
  /// file's planner.profile, or paper when it names none.
  std::optional<planning::PlannerProfile> profile{};
};

/// Reads and validates a scenario file (docs/scenario-format.md). Relative bathymetry paths resolve
/// against the file's folder and are returned absolute. Throws InputError with
/// "PATH: error: cannot read: REASON" for a missing, unreadable or oversized file, and with
/// "FILE:LINE:COL: error: KEY.PATH: …" (1-based) for every problem inside it.
Scenario load_scenario(const std::filesystem::path& file, const LoadOptions& options = {});

/// Parses and validates scenario text. `display_path` names the text in messages and is stored as
/// the scenario's source_file (its stem is the default name); relative bathymetry paths resolve
/// against `base_dir`. Throws InputError only, whatever the input.
Scenario parse_scenario(std::string_view yaml, const std::string& display_path,
                        const std::filesystem::path& base_dir, const LoadOptions& options = {});

/// The resolved scenario as YAML: every key with its value, defaults filled in, doubles printed
/// with the shortest digits that read back to the same value. parse_scenario() of the result gives
/// the same Scenario (source_file aside).
std::string to_yaml(const Scenario& scenario);

/// Largest accepted scenario file, bytes (a scenario is a few kilobytes; this stops a mistaken
/// argument such as a bathymetry grid from being parsed as YAML).
inline constexpr std::size_t kMaxScenarioBytes = 1 << 20;

/// Largest planner.evaluations a scenario may ask for (and `plan --evaluations`).
inline constexpr std::int64_t kMaxEvaluations = 10000000000;
/// Largest planner.ompl.time_limit_s, seconds (and `plan --ompl-time`).
inline constexpr double kMaxOmplSeconds = 1e6;
/// Largest planner.runs (and `plan --runs`).
inline constexpr int kMaxRuns = 10000;

}  // namespace auvplan::scenario
