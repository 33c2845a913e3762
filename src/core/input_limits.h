// SPDX-License-Identifier: MIT
// Limits on the files auvplan reads back (result.json, summary.json, report-inputs.json, bench
// CSVs, the JSON compare diffs): a hostile or corrupt file gets a located error, never a crash.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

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

}  // namespace auvplan
