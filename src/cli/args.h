// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "planning/profile.h"

namespace auvplan::cli {

/// One option of a subcommand: `--name VALUE` (or `--name=VALUE`, `-s VALUE`), or a flag `--name`.
struct OptionSpec {
  std::string name{};        // long name without dashes: "threads"
  char short_name = 0;       // 'o' for -o, 0 for none
  std::string value_name{};  // "N", "DIR"; empty for a flag
  std::string help{};        // one line, with the default where there is one
};

/// An input error as a line of stderr, in the form compilers use so that editors' problem matchers
/// (VS Code's $gcc, Emacs' compilation mode, vim's quickfix) jump to it: a message that carries a
/// location ("FILE:LINE:COL: error: …", "FILE: error: …") starts the line as is; one without (a
/// flag, a usage error) is prefixed with the command: "auvplan plan: --runs: …".
std::string error_line(std::string_view command, std::string_view message);

/// The items of a comma-separated option value ("sphere,rastrigin"). Throws UsageError naming
/// `option` for an empty item or an empty list.
std::vector<std::string> split_list(const std::string& option, const std::string& text);

/// Parsed command line of one subcommand. Getters throw UsageError naming the option and the value.
class Args {
 public:
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  bool flag(const std::string& name) const { return has(name); }
  std::string get(const std::string& name, const std::string& fallback) const;
  std::int64_t get_int(const std::string& name, std::int64_t fallback, std::int64_t min,
                       std::int64_t max) const;
  std::uint64_t get_u64(const std::string& name, std::uint64_t fallback) const;
  double get_double(const std::string& name, double fallback) const;
  /// Comma-separated list ("sphere,rastrigin"); every item must be in `allowed` (empty = any).
  std::vector<std::string> get_list(const std::string& name,
                                    const std::vector<std::string>& fallback,
                                    const std::vector<std::string>& allowed = {}) const;
  const std::vector<std::string>& positionals() const { return positionals_; }
  bool help_requested() const { return help_; }

 private:
  friend class CommandSpec;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positionals_;
  bool help_ = false;
};

/// A subcommand's interface: usage line, description and options, used both to parse and to print
/// `auvplan COMMAND --help`.
class CommandSpec {
 public:
  CommandSpec(std::string name, std::string usage, std::string description,
              std::vector<OptionSpec> options);

  /// Parses `args` (the words after the command name). Throws UsageError for an unknown option, a
  /// missing value or a stray word when `max_positionals` is exceeded.
  Args parse(std::span<const std::string> args, std::size_t min_positionals,
             std::size_t max_positionals) const;
  std::string help() const;
  const std::string& name() const { return name_; }

 private:
  const OptionSpec* find_long(const std::string& name) const;
  const OptionSpec* find_short(char c) const;

  std::string name_, usage_, description_;
  std::vector<OptionSpec> options_;
};

/// The command as the user could type it again: "auvplan NAME" and the words, those holding a
/// space or a shell character single-quoted. For lock files and report pages.
std::string command_line(const std::string& name, std::span<const std::string> args);

/// --max-memory SIZE, for the commands that read or allocate much (plan, bench, render, report,
/// compare): the memory budget of core/memory_budget.h.
OptionSpec max_memory_option();

/// Sets the memory budget from --max-memory when given: SIZE in bytes, or with a K, M, G or T
/// suffix in binary units ("4G" = 4 GiB), at least 16M. Throws UsageError naming the option.
void apply_max_memory(const Args& args);

/// --profile NAME, for the commands that plan (plan, sweep): read every scenario as if its
/// planner.profile were NAME (planning/profile.h); the scenario's own keys still win.
OptionSpec profile_option();

/// The profile --profile names, or nullopt without the option. Throws UsageError for another name.
std::optional<planning::PlannerProfile> get_profile(const Args& args);

}  // namespace auvplan::cli
