// SPDX-License-Identifier: MIT
#include "core/schema.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace auvplan::schema {

std::string Range::rule() const {
  // fmt's "{}" prints the shortest digits that read back (and "10000" for 1e4), which is how
  // every range in a message has always been printed.
  if (!bounded()) return "";
  if (!std::isfinite(hi)) return fmt::format("{} {}", lo_open ? ">" : ">=", lo);
  if (!std::isfinite(lo)) return fmt::format("{} {}", hi_open ? "<" : "<=", hi);
  return fmt::format("in {}{}, {}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]");
}

std::string format_value(const Value& value) {
  struct Format {
    std::string operator()(std::int64_t v) const { return fmt::format("{}", v); }
    std::string operator()(std::uint64_t v) const { return fmt::format("{}", v); }
    std::string operator()(double v) const { return fmt::format("{}", v); }
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(const std::string& v) const { return v; }
    std::string operator()(const std::vector<std::string>& v) const {
      return fmt::format("[{}]", fmt::join(v, ", "));
    }
  };
  return std::visit(Format{}, value);
}

std::string qualified(const std::string& table_name, const std::string& key) {
  return table_name.empty() ? key : table_name + "." + key;
}

void check_value(const FieldInfo& info, const std::string& name, const Value& value) {
  double x = 0.0;
  if (const auto* d = std::get_if<double>(&value)) {
    if (!std::isfinite(*d)) {
      throw std::invalid_argument(fmt::format("{} must be a finite number, got {}", name, *d));
    }
    x = *d;
  } else if (const auto* i = std::get_if<std::int64_t>(&value)) {
    x = static_cast<double>(*i);
  } else if (const auto* u = std::get_if<std::uint64_t>(&value)) {
    x = static_cast<double>(*u);
  } else {
    return;  // booleans, ids and strings are valid by construction
  }
  if (info.range.contains(x)) return;
  const std::string note = info.note.empty() ? "" : " (" + info.note + ")";
  throw std::invalid_argument(
      fmt::format("{} must be {}{}, got {}", name, info.range.rule(), note, format_value(value)));
}

}  // namespace auvplan::schema
