// SPDX-License-Identifier: MIT
// One schema, one table: the fields of an options struct declared once — key, member, kind, unit,
// range, one-line meaning; the default is the member's initialiser — and walked by every reader,
// writer and check of that struct (the scenario loader's YAML reader and writer, the result files'
// JSON, validate(), the docs test). Adding an option is one line in its struct's table.
// Modelled on nlohmann/json's NLOHMANN_DEFINE_TYPE_* (one list of members drives both directions)
// and COLMAP's option registration (one call per option carries its key and its check).
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace auvplan::schema {

/// What a field holds, as files see it.
enum class Kind {
  kInt,     // a signed integer (int, std::int64_t members)
  kUint,    // an unsigned 64-bit integer (seeds, counts)
  kDouble,  // a finite double
  kBool,    // true or false
  kEnum,    // one of `choices` (an enum class, or a string restricted to a list of ids)
  kString,  // free text
  kList,    // a list of ids from `choices`
};

/// A numeric range with open or closed ends; an infinite end is unbounded.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  /// True when x lies inside (NaN never does).
  bool contains(double x) const {
    return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
  /// True when at least one end is finite.
  bool bounded() const { return std::isfinite(lo) || std::isfinite(hi); }
  /// The rule as messages word it: "in [0, 1]", "in (0, 1e+06]", ">= 0", "> 0", "<= 5";
  /// "" when unbounded. Numbers print with fmt's shortest round-trip digits.
  std::string rule() const;
  bool operator==(const Range&) const = default;
};

inline constexpr Range kAny{};
constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr Range open(double lo, double hi) { return {lo, hi, true, true}; }
constexpr Range left_open(double lo, double hi) { return {lo, hi, true, false}; }
constexpr Range right_open(double lo, double hi) { return {lo, hi, false, true}; }
constexpr Range at_least(double lo) {
  return {lo, std::numeric_limits<double>::infinity(), false, false};
}
constexpr Range above(double lo) {
  return {lo, std::numeric_limits<double>::infinity(), true, false};
}

/// A field's value, kind-erased: kInt → int64, kUint → uint64, kDouble → double, kBool → bool,
/// kEnum and kString → string (an enumeration by its spelling), kList → vector of strings.
using Value =
    std::variant<std::int64_t, std::uint64_t, double, bool, std::string, std::vector<std::string>>;

/// Spellings of enumeration E in files, in the order docs list them.
template <typename E>
using Spellings = std::vector<std::pair<std::string, E>>;

/// Everything about a field but how to reach it in its struct.
struct FieldInfo {
  std::string key;  // as in files; a dot nests: "camera.azimuth_deg" is azimuth_deg in camera
  Kind kind = Kind::kDouble;
  Range range;                       // what validate() demands of a number
  std::optional<Range> file_range;   // what a scenario file accepts, where stricter or other than
                                     // `range` (limits that keep a typo from asking for a run that
                                     // never ends); nullopt = `range`
  std::string range_doc;             // the range as docs word it when no Range states it
                                     // ("[population, 1e10]"); "" = from the ranges
  std::string note;                  // said after validate()'s rule: "0 = automatic"
  std::string unit;                  // "m", "s", "px", "°"; "" for none
  std::string meaning;               // one line
  std::vector<std::string> choices;  // kEnum, kList: the valid ids in doc order
  bool required = false;             // a file must give it (it has no default)
  /// Result files record it only when it differs from its default (and read the default when it
  /// is absent): for a field added after files that must not change (the paper mode's result.json
  /// and bench summary are byte-identical). Scenario files and their resolved copies list it
  /// like any other field.
  bool sparse = false;

  /// The range a file's value must lie in.
  const Range& accepted() const { return file_range ? *file_range : range; }
};

/// A field of struct S: its description and its member's accessors.
template <typename S>
struct Field : FieldInfo {
  std::function<Value(const S&)> get;
  std::function<void(S&, const Value&)> set;

  // Fluent qualifiers, so a table line reads "number(...).in_files(closed(0, 11000)).unit("m")".
  Field in_files(Range r) && {
    file_range = r;
    return std::move(*this);
  }
  Field with_unit(std::string u) && {
    unit = std::move(u);
    return std::move(*this);
  }
  Field with_note(std::string n) && {
    note = std::move(n);
    return std::move(*this);
  }
  Field documented_as(std::string text) && {
    range_doc = std::move(text);
    return std::move(*this);
  }
  Field must_be_given() && {
    required = true;
    return std::move(*this);
  }
  Field written_when_set() && {
    sparse = true;
    return std::move(*this);
  }
};

/// The fields of S in file order, and the name validate() prefixes to their keys ("amfa": messages
/// read "amfa.beta0 must be > 0, got 0"; "" for none).
template <typename S>
struct Table {
  std::string name;
  std::vector<Field<S>> fields;

  /// The field at `key`; throws std::logic_error when there is none (a programming error).
  const Field<S>& at(std::string_view key) const {
    for (const auto& f : fields) {
      if (f.key == key) return f;
    }
    throw std::logic_error("schema: no field '" + std::string(key) + "' in table '" + name + "'");
  }
  /// The table without the fields at `keys`.
  Table without(const std::vector<std::string>& keys) const {
    Table t{name, {}};
    for (const auto& f : fields) {
      bool drop = false;
      for (const auto& k : keys) drop = drop || f.key == k;
      if (!drop) t.fields.push_back(f);
    }
    return t;
  }
};

// ---- building fields ------------------------------------------------------------------------

namespace detail {

template <typename T>
constexpr Kind number_kind() {
  if constexpr (std::is_same_v<T, double>) {
    return Kind::kDouble;
  } else if constexpr (std::is_same_v<T, std::uint64_t>) {
    return Kind::kUint;
  } else {
    static_assert(std::is_same_v<T, int> || std::is_same_v<T, std::int64_t>,
                  "schema::number takes int, int64, uint64 or double members");
    return Kind::kInt;
  }
}

template <typename T>
Value to_value(const T& v) {
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::uint64_t> ||
                std::is_same_v<T, bool> || std::is_same_v<T, std::string> ||
                std::is_same_v<T, std::vector<std::string>>) {
    return v;
  } else {
    return static_cast<std::int64_t>(v);
  }
}

template <typename T>
T from_value(const Value& v) {
  if constexpr (std::is_same_v<T, int>) {
    return static_cast<int>(std::get<std::int64_t>(v));
  } else {
    return std::get<T>(v);
  }
}

}  // namespace detail

/// A number field (int, int64, uint64 or double member) with validate()'s range.
template <typename S, typename T>
Field<S> number(std::string key, T S::*member, Range range, std::string meaning) {
  Field<S> f;
  f.key = std::move(key);
  f.kind = detail::number_kind<T>();
  f.range = range;
  f.meaning = std::move(meaning);
  f.get = [member](const S& s) { return detail::to_value(s.*member); };
  f.set = [member](S& s, const Value& v) { s.*member = detail::from_value<T>(v); };
  return f;
}

/// A boolean field.
template <typename S>
Field<S> flag(std::string key, bool S::*member, std::string meaning) {
  Field<S> f;
  f.key = std::move(key);
  f.kind = Kind::kBool;
  f.meaning = std::move(meaning);
  f.get = [member](const S& s) { return Value(s.*member); };
  f.set = [member](S& s, const Value& v) { s.*member = std::get<bool>(v); };
  return f;
}

/// A free-text field.
template <typename S>
Field<S> text(std::string key, std::string S::*member, std::string meaning) {
  Field<S> f;
  f.key = std::move(key);
  f.kind = Kind::kString;
  f.meaning = std::move(meaning);
  f.get = [member](const S& s) { return Value(s.*member); };
  f.set = [member](S& s, const Value& v) { s.*member = std::get<std::string>(v); };
  return f;
}

/// An enumeration field, spelled by `spellings` (which must outlive the table).
template <typename S, typename E>
Field<S> choice(std::string key, E S::*member, const Spellings<E>& spellings, std::string meaning) {
  Field<S> f;
  f.key = std::move(key);
  f.kind = Kind::kEnum;
  f.meaning = std::move(meaning);
  for (const auto& entry : spellings) f.choices.push_back(entry.first);
  const Spellings<E>* table = &spellings;
  f.get = [member, table](const S& s) -> Value {
    for (const auto& [name, value] : *table) {
      if (value == s.*member) return name;
    }
    throw std::logic_error("schema: enumeration value missing from its spellings");
  };
  f.set = [member, table](S& s, const Value& v) {
    for (const auto& [name, value] : *table) {
      if (name == std::get<std::string>(v)) {
        s.*member = value;
        return;
      }
    }
    throw std::logic_error("schema: unknown spelling " + std::get<std::string>(v));
  };
  return f;
}

/// A string field restricted to one of `ids`.
template <typename S>
Field<S> choice(std::string key, std::string S::*member, std::vector<std::string> ids,
                std::string meaning) {
  Field<S> f = text(std::move(key), member, std::move(meaning));
  f.kind = Kind::kEnum;
  f.choices = std::move(ids);
  return f;
}

/// A list of ids from `ids`.
template <typename S>
Field<S> list(std::string key, std::vector<std::string> S::*member, std::vector<std::string> ids,
              std::string meaning) {
  Field<S> f;
  f.key = std::move(key);
  f.kind = Kind::kList;
  f.meaning = std::move(meaning);
  f.choices = std::move(ids);
  f.get = [member](const S& s) { return Value(s.*member); };
  f.set = [member](S& s, const Value& v) { s.*member = std::get<std::vector<std::string>>(v); };
  return f;
}

/// The fields of Inner reached through `member` of Outer, their keys prefixed with `prefix`
/// ("camera." nests them in a mapping; "" keeps the keys).
template <typename Outer, typename Inner>
std::vector<Field<Outer>> rebase(const std::vector<Field<Inner>>& fields, Inner Outer::*member,
                                 const std::string& prefix) {
  std::vector<Field<Outer>> out;
  for (const auto& inner : fields) {
    Field<Outer> f;
    static_cast<FieldInfo&>(f) = inner;
    f.key = prefix + inner.key;
    f.get = [member, get = inner.get](const Outer& o) { return get(o.*member); };
    f.set = [member, set = inner.set](Outer& o, const Value& v) { set(o.*member, v); };
    out.push_back(std::move(f));
  }
  return out;
}

/// `field` of Inner reached through `member` of Outer, under key `key`.
template <typename Outer, typename Inner>
Field<Outer> rebase(const Field<Inner>& field, Inner Outer::*member, std::string key) {
  Field<Outer> f = rebase(std::vector<Field<Inner>>{field}, member, "").front();
  f.key = std::move(key);
  return f;
}

/// Concatenates field lists (a table made of its own fields and its members' tables).
template <typename S>
std::vector<Field<S>> join(std::vector<Field<S>> a, const std::vector<Field<S>>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// ---- walking a table ------------------------------------------------------------------------

/// The value as plain text: integers in digits, doubles with the shortest digits that read back
/// to the same value, booleans as true/false, strings and ids as they are, lists as "[a, b]".
std::string format_value(const Value& value);

/// Throws std::invalid_argument "<name>.<key> must be <rule>[ (<note>)], got <value>" when a
/// number lies outside info.range, or "… must be a finite number, got nan" for a double that is not
/// finite. `name` is the key path the message shows.
void check_value(const FieldInfo& info, const std::string& name, const Value& value);

/// "<table name>.<key>", or the key alone for a table without a name.
std::string qualified(const std::string& table_name, const std::string& key);

/// Checks every field of `s` against its table (check_value), in table order; throws
/// std::invalid_argument naming the first field out of range.
template <typename S>
void validate(const Table<S>& table, const S& s) {
  for (const auto& f : table.fields) check_value(f, qualified(table.name, f.key), f.get(s));
}

}  // namespace auvplan::schema
