// SPDX-License-Identifier: MIT
#include "core/input_limits.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.h"
#include "core/memory_budget.h"

namespace auvplan {

void check_json_depth(std::string_view text, const std::string& label, int max_depth) {
  int depth = 0;
  bool in_string = false, escaped = false;
  std::size_t line = 1, line_start = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      line_start = i + 1;
    }
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) {
        throw InputError(fmt::format("{}:{}:{}: error: nested deeper than {} levels", label, line,
                                     i - line_start + 1, max_depth));
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

std::size_t csv_memory_estimate(std::string_view text) {
  const auto separators = static_cast<std::size_t>(
      std::count_if(text.begin(), text.end(), [](char c) { return c == ',' || c == '\n'; }));
  // Each field is a std::string (32 bytes, short ones inline) in a vector; each row a vector.
  return text.size() + (separators + 1) * (sizeof(std::string) + 8);
}

void check_csv_size(std::string_view text, const std::string& label) {
  require_memory(label, fmt::format("reading {} bytes of CSV", text.size()),
                 csv_memory_estimate(text));
}

}  // namespace auvplan
