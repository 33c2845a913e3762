// SPDX-License-Identifier: MIT
#include "cli/args.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/memory_budget.h"
#include "core/text.h"

namespace auvplan::cli {
namespace {

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

}  // namespace

std::string Args::get(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

std::int64_t Args::get_int(const std::string& name, std::int64_t fallback, std::int64_t min,
                           std::int64_t max) const {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  std::int64_t value = 0;
  const auto& s = it->second;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size()) {
    throw UsageError(fmt::format("--{}: expected an integer, got {}", name, quoted_excerpt(s)));
  }
  if (value < min || value > max) {
    throw UsageError(
        fmt::format("--{}: expected an integer in [{}, {}], got {}", name, min, max, value));
  }
  return value;
}

std::uint64_t Args::get_u64(const std::string& name, std::uint64_t fallback) const {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  std::uint64_t value = 0;
  const auto& s = it->second;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size()) {
    throw UsageError(
        fmt::format("--{}: expected a non-negative integer, got {}", name, quoted_excerpt(s)));
  }
  return value;
}

double Args::get_double(const std::string& name, double fallback) const {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  double value = 0;
  const auto& s = it->second;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value)) {
    throw UsageError(fmt::format("--{}: expected a number, got {}", name, quoted_excerpt(s)));
  }
  return value;
}

std::string error_line(std::string_view command, std::string_view message) {
  // Every located message of the tool names its place before ": error: " (see core/error.h).
  const bool located = message.find(": error: ") != std::string_view::npos;
  return located ? fmt::format("{}\n", message) : fmt::format("auvplan {}: {}\n", command, message);
}

std::vector<std::string> split_list(const std::string& option, const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (item.empty()) {
      throw UsageError(fmt::format("--{}: empty item in {}", option, quoted_excerpt(text)));
    }
    items.push_back(item);
  }
  if (items.empty()) throw UsageError(fmt::format("--{}: expected a comma-separated list", option));
  return items;
}

std::vector<std::string> Args::get_list(const std::string& name,
                                        const std::vector<std::string>& fallback,
                                        const std::vector<std::string>& allowed) const {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  std::vector<std::string> items;
  for (const std::string& item : split_list(name, it->second)) {
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), item) == allowed.end()) {
      throw UsageError(fmt::format("--{}: unknown value {} (expected one of: {})", name,
                                   quoted_excerpt(item), join(allowed)));
    }
    if (std::find(items.begin(), items.end(), item) == items.end()) items.push_back(item);
  }
  return items;
}

CommandSpec::CommandSpec(std::string name, std::string usage, std::string description,
                         std::vector<OptionSpec> options)
    : name_(std::move(name)),
      usage_(std::move(usage)),
      description_(std::move(description)),
      options_(std::move(options)) {}

const OptionSpec* CommandSpec::find_long(const std::string& name) const {
  for (const auto& o : options_)
    if (o.name == name) return &o;
  return nullptr;
}

const OptionSpec* CommandSpec::find_short(char c) const {
  for (const auto& o : options_)
    if (o.short_name != 0 && o.short_name == c) return &o;
  return nullptr;
}

Args CommandSpec::parse(std::span<const std::string> args, std::size_t min_positionals,
                        std::size_t max_positionals) const {
  Args out;
  const std::string hint = fmt::format(" (run 'auvplan {} --help' for the options)", name_);
  bool only_positionals = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& word = args[i];
    if (only_positionals || word == "-" || word.empty() || word[0] != '-') {
      out.positionals_.push_back(word);
      continue;
    }
    if (word == "--") {
      only_positionals = true;
      continue;
    }
    if (word == "--help" || word == "-h") {
      out.help_ = true;
      continue;
    }
    const OptionSpec* spec = nullptr;
    std::optional<std::string> inline_value;
    std::string shown = word;
    if (word.rfind("--", 0) == 0) {
      std::string name = word.substr(2);
      if (auto eq = name.find('='); eq != std::string::npos) {
        inline_value = name.substr(eq + 1);
        name = name.substr(0, eq);
        shown = "--" + name;
      }
      spec = find_long(name);
    } else if (word.size() == 2) {
      spec = find_short(word[1]);
    }
    if (spec == nullptr) {
      throw UsageError(fmt::format("unknown option {}{}", quoted_excerpt(shown), hint));
    }
    if (spec->value_name.empty()) {
      if (inline_value)
        throw UsageError(fmt::format("option '--{}' takes no value{}", spec->name, hint));
      out.values_[spec->name] = "";
      continue;
    }
    if (!inline_value) {
      if (i + 1 >= args.size()) {
        throw UsageError(
            fmt::format("option '{}' needs a value ({}){}", shown, spec->value_name, hint));
      }
      inline_value = args[++i];
    }
    out.values_[spec->name] = *inline_value;
  }
  if (out.help_) return out;
  if (out.positionals_.size() < min_positionals) {
    throw UsageError(fmt::format("missing argument; usage: {}{}", usage_, hint));
  }
  if (out.positionals_.size() > max_positionals) {
    throw UsageError(fmt::format("unexpected argument {}; usage: {}{}",
                                 quoted_excerpt(out.positionals_[max_positionals]), usage_, hint));
  }
  return out;
}

std::string CommandSpec::help() const {
  std::string out = fmt::format("usage: {}\n\n{}\n", usage_, description_);
  if (!options_.empty()) out += "\noptions:\n";
  std::vector<std::string> heads;
  std::size_t width = 0;
  for (const auto& o : options_) {
    std::string head = o.short_name ? fmt::format("  -{}, --{}", o.short_name, o.name)
                                    : fmt::format("      --{}", o.name);
    if (!o.value_name.empty()) head += " " + o.value_name;
    width = std::max(width, head.size());
    heads.push_back(std::move(head));
  }
  for (std::size_t i = 0; i < options_.size(); ++i) {
    out += fmt::format("{:<{}}  {}\n", heads[i], width, options_[i].help);
  }
  out += fmt::format("{:<{}}  {}\n", "  -h, --help", width, "show this help");
  return out;
}

std::string command_line(const std::string& name, std::span<const std::string> args) {
  std::string out = "auvplan " + name;
  for (const auto& a : args) {
    const bool plain = !a.empty() && a.find_first_of(" \t\n'\"\\$`*?;&|<>()") == std::string::npos;
    if (plain) {
      out += " " + a;
      continue;
    }
    std::string quoted = "'";
    for (const char c : a) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    out += " " + quoted + "'";
  }
  return out;
}

OptionSpec max_memory_option() {
  return {.name = "max-memory",
          .value_name = "SIZE",
          .help =
              "memory budget: grids, frames and images larger than this are refused before "
              "they are allocated (bytes, or with K, M, G, T; default half of physical memory)"};
}

void apply_max_memory(const Args& args) {
  if (!args.has("max-memory")) return;
  const std::string text = args.get("max-memory", "");
  std::uint64_t value = 0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  auto [stop, ec] = std::from_chars(begin, end, value);
  int shift = 0;
  if (ec == std::errc() && stop + 1 == end) {
    switch (*stop) {
      case 'K':
      case 'k':
        shift = 10;
        break;
      case 'M':
      case 'm':
        shift = 20;
        break;
      case 'G':
      case 'g':
        shift = 30;
        break;
      case 'T':
      case 't':
        shift = 40;
        break;
      default:
        shift = -1;
    }
    ++stop;
  }
  constexpr std::uint64_t kMin = std::uint64_t{16} << 20;
  if (ec != std::errc() || stop != end || shift < 0 || value > (~std::uint64_t{0} >> shift) ||
      (value << shift) < kMin) {
    throw UsageError(fmt::format(
        "--max-memory: expected a size of at least 16M (bytes, or with K, M, G, T), got {}",
        quoted_excerpt(text)));
  }
  set_memory_budget_bytes(value << shift);
}

OptionSpec profile_option() {
  return {.name = "profile",
          .value_name = "NAME",
          .help =
              "read the scenario as if its planner.profile were NAME (its own keys still "
              "win): paper or recommended (default: the scenario's)"};
}

std::optional<planning::PlannerProfile> get_profile(const Args& args) {
  if (!args.has("profile")) return std::nullopt;
  const std::string name = args.get("profile", "");
  std::vector<std::string> names;
  for (const auto& [spelling, profile] : planning::profile_spellings()) {
    if (spelling == name) return profile;
    names.push_back(spelling);
  }
  throw UsageError(fmt::format("--profile: expected one of {}, got '{}'", join(names), name));
}

}  // namespace auvplan::cli
