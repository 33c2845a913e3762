// SPDX-License-Identifier: MIT
// Numeric regression of result files: two JSON documents are walked together and every leaf is
// compared, numbers within relative and absolute tolerances, everything else exactly, except keys
// that legitimately change between runs (timings, tool version, git commit, dates, paths).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace auvplan::compare {

/// The keys a result comparison skips unless told otherwise. Each is a glob pattern ('*' any run of
/// characters, '?' one): a pattern without '.' or '[' matches a key name at any depth ("timing",
/// "*seconds*"); one with them matches the whole key path ("tool.version", "runs[*].seconds").
/// Skipping a key skips everything under it.
std::vector<std::string> default_ignored_keys();

/// Tolerances of a result-file comparison.
struct NumberTolerances {
  /// Floating-point numbers a (golden) and b (new) agree when |a − b| <= abs_tol + rel_tol ·
  /// max(|a|, |b|); integers on both sides (counts, seeds) must be equal.
  double rel_tol = 1e-6;  ///< relative tolerance, >= 0
  double abs_tol = 1e-9;  ///< absolute tolerance, >= 0
  /// Key patterns to skip (see default_ignored_keys()).
  std::vector<std::string> ignore = default_ignored_keys();

  /// Throws std::invalid_argument naming the field ("compare.rel_tol must be >= 0, got -1").
  void validate() const;
};

/// One difference between two documents.
struct ValueChange {
  std::string path;       ///< key path, "summary[0].best_cost"; "(document)" for the
                          ///< top level
  std::string kind;       ///< "changed", "missing" (only in golden), "extra" (only in
                          ///< new), "type"
  std::string golden;     ///< compact JSON of the golden value ("" when missing)
  std::string actual;     ///< compact JSON of the new value ("" when missing)
  double abs_diff = 0.0;  ///< numbers only: |a − b|
  double rel_diff = 0.0;  ///< numbers only: |a − b| / max(|a|, |b|)
};

/// Result of comparing two documents.
struct JsonComparison {
  std::vector<ValueChange> changes{};  ///< in document order of the golden file
  long long compared = 0;              ///< leaves compared
  long long ignored = 0;               ///< keys skipped by an ignore pattern
  bool pass() const { return changes.empty(); }
};

/// Compares two JSON texts. Throws InputError ("LABEL: error: not valid JSON: REASON") when either
/// does not parse; `golden_label` and `actual_label` name the sources (file paths).
JsonComparison compare_json(std::string_view golden_text, std::string_view actual_text,
                            const NumberTolerances& tolerances,
                            const std::string& golden_label = "<golden>",
                            const std::string& actual_label = "<new>");

/// Glob match of the whole `text`: '*' matches any run of characters (also none), '?' one.
bool glob_match(std::string_view pattern, std::string_view text);

/// Whether the key at `path` ("a.b[2].c", its last key name `key`) is skipped by `patterns`.
bool key_ignored(const std::string& path, const std::string& key,
                 const std::vector<std::string>& patterns);

}  // namespace auvplan::compare
