// SPDX-License-Identifier: MIT
#include "compare/json.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/error.h"
#include "core/input_limits.h"
#include "core/text.h"

namespace auvplan::compare {
namespace {

// Document order matters for a readable report, so keys keep the file's order.
using Json = nlohmann::ordered_json;

constexpr std::size_t kMaxValueChars = 160;

std::string show(const Json& v) {
  std::string s = v.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (s.size() > kMaxValueChars) s = s.substr(0, kMaxValueChars - 3) + "...";
  return s;
}

bool is_path_pattern(const std::string& p) {
  return p.find('.') != std::string::npos || p.find('[') != std::string::npos;
}

// Exact for integers of either sign (long double holds 64 mantissa bits), so a changed 64-bit seed
// is seen even where a double would round both to the same value.
long double as_long_double(const Json& v) {
  if (v.is_number_unsigned()) return static_cast<long double>(v.get<std::uint64_t>());
  if (v.is_number_integer()) return static_cast<long double>(v.get<std::int64_t>());
  return static_cast<long double>(v.get<double>());
}

// The JSON type family for comparison: all numbers are one family.
int family(const Json& v) {
  if (v.is_number()) return 0;
  if (v.is_string()) return 1;
  if (v.is_boolean()) return 2;
  if (v.is_null()) return 3;
  if (v.is_array()) return 4;
  return 5;
}

class Walker {
 public:
  Walker(const NumberTolerances& t, JsonComparison& out) : t_(t), out_(out) {}

  void walk(const Json& g, const Json& a, const std::string& path) {
    if (family(g) != family(a)) {
      out_.changes.push_back(
          {.path = shown(path), .kind = "type", .golden = show(g), .actual = show(a)});
      return;
    }
    if (g.is_object()) {
      for (auto it = g.begin(); it != g.end(); ++it) {
        const std::string child = join(path, it.key());
        if (key_ignored(child, it.key(), t_.ignore)) {
          ++out_.ignored;
          continue;
        }
        auto other = a.find(it.key());
        if (other == a.end()) {
          out_.changes.push_back(
              {.path = child, .kind = "missing", .golden = show(it.value()), .actual = ""});
          continue;
        }
        walk(it.value(), *other, child);
      }
      for (auto it = a.begin(); it != a.end(); ++it) {
        if (g.contains(it.key())) continue;
        const std::string child = join(path, it.key());
        if (key_ignored(child, it.key(), t_.ignore)) {
          ++out_.ignored;
          continue;
        }
        out_.changes.push_back(
            {.path = child, .kind = "extra", .golden = "", .actual = show(it.value())});
      }
      return;
    }
    if (g.is_array()) {
      const std::size_t common = std::min(g.size(), a.size());
      for (std::size_t i = 0; i < common; ++i) walk(g[i], a[i], fmt::format("{}[{}]", path, i));
      for (std::size_t i = common; i < g.size(); ++i) {
        out_.changes.push_back({.path = fmt::format("{}[{}]", path, i),
                                .kind = "missing",
                                .golden = show(g[i]),
                                .actual = ""});
      }
      for (std::size_t i = common; i < a.size(); ++i) {
        out_.changes.push_back({.path = fmt::format("{}[{}]", path, i),
                                .kind = "extra",
                                .golden = "",
                                .actual = show(a[i])});
      }
      return;
    }
    ++out_.compared;
    if (g.is_number()) {
      const long double x = as_long_double(g), y = as_long_double(a);
      const long double diff = std::fabs(x - y);
      const long double scale = std::max(std::fabs(x), std::fabs(y));
      // Integers on both sides are counts, seeds and indices: exact. Tolerances are for
      // floating-point values.
      const bool integers = g.is_number_integer() && a.is_number_integer();
      const long double allowed = integers ? 0.0L
                                           : static_cast<long double>(t_.abs_tol) +
                                                 static_cast<long double>(t_.rel_tol) * scale;
      if (diff <= allowed) return;
      out_.changes.push_back({.path = shown(path),
                              .kind = "changed",
                              .golden = show(g),
                              .actual = show(a),
                              .abs_diff = static_cast<double>(diff),
                              .rel_diff = scale > 0 ? static_cast<double>(diff / scale) : 0.0});
      return;
    }
    if (g != a) {
      out_.changes.push_back(
          {.path = shown(path), .kind = "changed", .golden = show(g), .actual = show(a)});
    }
  }

 private:
  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string shown(const std::string& path) { return path.empty() ? "(document)" : path; }

  const NumberTolerances& t_;
  JsonComparison& out_;
};

Json parse(std::string_view text, const std::string& label) {
  // Bounded first: the diff below and the serializer recurse once per level, and a 70,000-deep
  // document overflowed the stack.
  check_json_depth(text, label);
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    // nlohmann's message starts with "[json.exception.parse_error.101] parse error at line 3, ...":
    // keep the part after the bracket.
    std::string what = e.what();
    if (auto close = what.find("] "); close != std::string::npos) what = what.substr(close + 2);
    throw InputError(fmt::format("{}: error: not valid JSON: {}", label, excerpt(what, 300)));
  }
}

}  // namespace

std::vector<std::string> default_ignored_keys() {
  // One pattern per line (clang-format off keeps it so), with why it changes between runs.
  // clang-format off
  return {
      "timing",                  // wall-clock seconds and the thread count of `auvplan plan`
      "*seconds*",               // other wall times: "total_seconds", "run_seconds", "seconds"
      "wall_*",                  // "wall_time", "wall_ms"
      "elapsed*",                // "elapsed", "elapsed_ms"
      "threads",                 // the machine's thread count
      "tool.version",            // version and commit of the binary (`auvplan plan`)
      "tool.git_commit",
      "version",                 // version and commit of the binary (`auvplan bench`)
      "commit",
      "git_commit",
      "date",                    // dates and times of a run
      "timestamp",
      "created*",
      "generated*",
      "scenario.file",           // the scenario path as typed, and the resolved YAML, which holds
      "scenario.resolved_yaml",  // the machine's absolute paths (its values are under "request")
  };
  // clang-format on
}

void NumberTolerances::validate() const {
  if (!(rel_tol >= 0.0) || !std::isfinite(rel_tol)) {
    throw std::invalid_argument(fmt::format("compare.rel_tol must be >= 0, got {}", rel_tol));
  }
  if (!(abs_tol >= 0.0) || !std::isfinite(abs_tol)) {
    throw std::invalid_argument(fmt::format("compare.abs_tol must be >= 0, got {}", abs_tol));
  }
  for (const auto& p : ignore) {
    if (p.empty()) throw std::invalid_argument("compare.ignore: empty pattern");
  }
}

bool glob_match(std::string_view pattern, std::string_view text) {
  // Iterative matcher with one backtracking point per '*': linear enough for key paths.
  std::size_t p = 0, t = 0, star = std::string_view::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == text[t])) {
      ++p;
      ++t;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = t;
    } else if (star != std::string_view::npos) {
      p = star + 1;
      t = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

bool key_ignored(const std::string& path, const std::string& key,
                 const std::vector<std::string>& patterns) {
  for (const auto& p : patterns) {
    if (is_path_pattern(p) ? glob_match(p, path) : glob_match(p, key)) return true;
  }
  return false;
}

JsonComparison compare_json(std::string_view golden_text, std::string_view actual_text,
                            const NumberTolerances& tolerances, const std::string& golden_label,
                            const std::string& actual_label) {
  tolerances.validate();
  const Json g = parse(golden_text, golden_label);
  const Json a = parse(actual_text, actual_label);
  JsonComparison out;
  Walker(tolerances, out).walk(g, a, "");
  return out;
}

}  // namespace auvplan::compare
