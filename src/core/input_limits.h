// SPDX-License-Identifier: MIT
// Limits on the files auvplan reads back (result.json, summary.json, report-inputs.json, bench
// CSVs, the JSON compare diffs): a hostile or corrupt file gets a located error, never a crash.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/text.h"

namespace auvplan {

/// Deepest nesting of JSON arrays and objects auvplan reads. Its own files nest at most 6 deep;
/// the JSON serializer and the compare diff recurse once per level, so without a bound a
/// 70,000-deep file overflows the stack.
inline constexpr int kMaxJsonDepth = 64;

/// Scans JSON text for nesting deeper than `max_depth` (brackets inside strings do not count).
/// Throws InputError "LABEL:LINE:COL: error: nested deeper than MAX levels" at the first bracket
/// that goes past it (1-based line and column). Does not otherwise validate the text.
void check_json_depth(std::string_view text, const std::string& label,
                      int max_depth = kMaxJsonDepth);

/// Bytes of memory that splitting CSV `text` into a vector of rows of std::string fields takes,
/// estimated from its size and its count of separators and line ends.
std::size_t csv_memory_estimate(std::string_view text);

/// Requires (core/memory_budget.h) the memory of splitting `text` into fields; `label` names the
/// file. Throws InputError above the budget.
void check_csv_size(std::string_view text, const std::string& label);

/// Parses JSON `text` into a `Json` (nlohmann::json or nlohmann::ordered_json: a template, so core
/// does not depend on the library) after check_json_depth(). Throws InputError "LABEL:LINE:COL:
/// error: nested deeper than …" or "LABEL: error: not valid JSON: REASON" (the reason shortened).
template <typename Json>
Json parse_json_bounded(std::string_view text, const std::string& label,
                        int max_depth = kMaxJsonDepth) {
  check_json_depth(text, label, max_depth);
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const typename Json::parse_error& e) {
    throw InputError(label + ": error: not valid JSON: " + excerpt(e.what(), 300));
  }
}

/// read_file() (regular files of at most `max_bytes` only) and parse_json_bounded(), the label
/// being the path.
template <typename Json>
Json read_json_file(const std::filesystem::path& file, std::uint64_t max_bytes = kMaxReadBytes) {
  return parse_json_bounded<Json>(read_file(file, max_bytes), file.string());
}

}  // namespace auvplan
