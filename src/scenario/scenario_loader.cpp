// SPDX-License-Identifier: MIT
#include "scenario/scenario_loader.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/frame_check.h"
#include "core/geo_format.h"
#include "core/text.h"
#include "scenario/scenario_request.h"

namespace auvplan::scenario {
namespace {

namespace fs = std::filesystem;

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

/// Optimal-string-alignment distance: Levenshtein plus adjacent transpositions, so the common
/// typo "strat" is one edit from "start".
std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[n][m];
}

/// The nearest of `candidates` to `word`, if it is close enough to be a plausible typo.
std::optional<std::string> nearest(std::string_view word,
                                   const std::vector<std::string>& candidates) {
  if (word.size() > 64) return std::nullopt;  // nobody mistypes a key that long; keep it O(small)
  std::optional<std::string> best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance && d < std::max(word.size(), c.size())) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

std::string lower_case(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

/// The one candidate that differs from `word` in letter case only ('AMFA' for 'amfa').
std::optional<std::string> same_but_case(std::string_view word,
                                         const std::vector<std::string>& candidates) {
  const std::string lower = lower_case(word);
  std::optional<std::string> found;
  for (const auto& c : candidates) {
    if (c != word && lower_case(c) == lower) {
      if (found) return std::nullopt;
      found = c;
    }
  }
  return found;
}

/// The one candidate that is `word` with a unit suffix ("_m", "_deg", "_s", "_px": the last part
/// of a key, by the tables' naming) left off: 'depth' for 'depth_m'.
std::optional<std::string> with_suffix(std::string_view word,
                                       const std::vector<std::string>& candidates) {
  std::optional<std::string> found;
  for (const auto& c : candidates) {
    if (c.size() > word.size() + 1 && c.compare(0, word.size(), word) == 0 &&
        c[word.size()] == '_' && c.find('_', word.size() + 1) == std::string::npos) {
      if (found) return std::nullopt;
      found = c;
    }
  }
  return found;
}

/// What a user most likely meant by an unknown key: the key in other letter case, the key with
/// its unit suffix, or the nearest typo.
std::optional<std::string> suggest_key(std::string_view word,
                                       const std::vector<std::string>& candidates) {
  if (auto c = same_but_case(word, candidates)) return c;
  if (auto c = with_suffix(word, candidates)) return c;
  return nearest(word, candidates);
}

/// Text with control characters escaped, so a message stays one readable line (yaml-cpp puts the
/// offending raw character into some of its messages); never shortened.
std::string printable(std::string_view text) { return excerpt(text, text.size()); }

/// A user's text inside a message: quoted, shortened, control characters escaped, so a message is
/// always one readable line whatever the input holds.
std::string quote(std::string_view text) { return quoted_excerpt(text); }

/// Shortest text that reads back to the same double (fmt prints doubles that way).
std::string num(double x) { return fmt::format("{}", x); }

// ---------------------------------------------------------------------------------------------
// Locating and reporting errors

/// A YAML value with where it came from: its key path and the position to report for it.
struct Value {
  YAML::Node node;
  YAML::Mark mark;   // the value's own position, or its key's when the value has none (null)
  std::string path;  // "planner.amfa.beta0", "bathymetry.features[2].kind"; "" for the document
};

class Context {
 public:
  explicit Context(std::string file) : file_(std::move(file)) {}

  /// Throws InputError "FILE:LINE:COL: error: PATH: MESSAGE" (1-based line and column).
  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& path,
                         const std::string& message) const {
    const int line = mark.line >= 0 ? mark.line + 1 : 1;
    const int column = mark.column >= 0 ? mark.column + 1 : 1;
    const std::string where = path.empty() ? "" : path + ": ";
    throw InputError(fmt::format("{}:{}:{}: error: {}{}", file_, line, column, where, message));
  }
  [[noreturn]] void fail(const Value& v, const std::string& message) const {
    fail(v.mark, v.path, message);
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

bool is_quoted(const YAML::Node& n) { return n.Tag() == "!" || n.Tag() == "tag:yaml.org,2002:str"; }

/// What a value is, for the "got …" half of a message.
std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null:
      return "nothing (null)";
    case YAML::NodeType::Scalar:
      return is_quoted(n) ? "the string " + quote(n.Scalar()) : quote(n.Scalar());
    case YAML::NodeType::Sequence:
      return n.size() == 0 ? "an empty sequence" : "a sequence";
    case YAML::NodeType::Map:
      return n.size() == 0 ? "an empty mapping" : "a mapping";
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

Value make_value(const YAML::Node& node, const YAML::Mark& key_mark, std::string path) {
  YAML::Mark mark = node.Mark();
  if (node.IsNull() || mark.line < 0) mark = key_mark;
  return {node, mark, std::move(path)};
}

// ---------------------------------------------------------------------------------------------
// Scalars

// Ranges are core/schema.h's: the field tables state them, and messages word them as rule() does.
using schema::Range;

/// " in [0, 1]", " >= 0", or "" for no bound: the range as it follows "a number".
std::string range_words(const Range& range) {
  return range.bounded() ? " " + range.rule() : std::string();
}

/// The text of a plain (unquoted) scalar, for numbers and booleans; anything else is an error
/// saying what was expected.
const std::string& plain_scalar(const Context& ctx, const Value& v, const std::string& expected) {
  if (!v.node.IsScalar() || is_quoted(v.node)) {
    ctx.fail(v, fmt::format("expected {}, got {}", expected, describe(v.node)));
  }
  return v.node.Scalar();
}

bool is_non_finite_word(std::string_view s) {
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.remove_prefix(1);
  const std::string lower = lower_case(s);
  return lower == ".inf" || lower == "inf" || lower == "infinity" || lower == ".nan" ||
         lower == "nan";
}

/// A finite double in YAML's decimal notation ("12", "-0.5", "1e3", "+7"); nullopt otherwise.
std::optional<double> parse_double(std::string_view s) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  if (s.empty() || is_non_finite_word(s)) return std::nullopt;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

double read_number(const Context& ctx, const Value& v, const Range& range) {
  const std::string& s = plain_scalar(ctx, v, "a number" + range_words(range));
  if (is_non_finite_word(s)) ctx.fail(v, "expected a finite number, got " + quote(s));
  const auto value = parse_double(s);
  if (!value) ctx.fail(v, fmt::format("expected a number{}, got {}", range_words(range), quote(s)));
  if (!range.contains(*value))
    ctx.fail(v, fmt::format("expected a number{}, got {}", range_words(range), s));
  return *value;
}

/// An integer in [lo, hi]; integral values in float notation ("6e4", "40.0") are accepted.
std::int64_t read_integer(const Context& ctx, const Value& v, std::int64_t lo, std::int64_t hi) {
  const std::string range = fmt::format("an integer in [{}, {}]", lo, hi);
  const std::string& s = plain_scalar(ctx, v, range);
  std::string_view digits = s;
  if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-') digits.remove_prefix(1);
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc::result_out_of_range)
    ctx.fail(v, fmt::format("expected {}, got {}", range, s));
  if (ec != std::errc() || end != digits.data() + digits.size()) {
    const auto x = parse_double(s);
    if (!x) ctx.fail(v, fmt::format("expected {}, got {}", range, quote(s)));
    if (std::floor(*x) != *x) ctx.fail(v, fmt::format("expected an integer, got {}", s));
    if (*x < static_cast<double>(lo) || *x > static_cast<double>(hi)) {
      ctx.fail(v, fmt::format("expected {}, got {}", range, s));
    }
    value = static_cast<std::int64_t>(*x);
  }
  if (value < lo || value > hi) ctx.fail(v, fmt::format("expected {}, got {}", range, s));
  return value;
}

/// Any 64-bit unsigned integer (seeds), digits only.
std::uint64_t read_u64(const Context& ctx, const Value& v) {
  const std::string expected =
      fmt::format("an integer in [0, {}]", std::numeric_limits<std::uint64_t>::max());
  const std::string& s = plain_scalar(ctx, v, expected);
  std::string_view digits = s;
  if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-') digits.remove_prefix(1);
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || end != digits.data() + digits.size()) {
    const auto x = parse_double(s);
    const bool numeric = x.has_value() || ec == std::errc::result_out_of_range;
    ctx.fail(v, fmt::format("expected {}, got {}", expected, numeric ? s : quote(s)));
  }
  return value;
}

bool read_bool(const Context& ctx, const Value& v) {
  const std::string& s = plain_scalar(ctx, v, "true or false");
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  ctx.fail(v, "expected true or false, got " + quote(s));
}

std::string read_string(const Context& ctx, const Value& v) {
  if (!v.node.IsScalar()) ctx.fail(v, "expected a string, got " + describe(v.node));
  return v.node.Scalar();
}

template <typename E>
using EnumTable = std::vector<std::pair<std::string, E>>;

template <typename E>
std::vector<std::string> enum_names(const EnumTable<E>& table) {
  std::vector<std::string> names;
  for (const auto& [name, value] : table) names.push_back(name);
  return names;
}

template <typename E>
E read_enum(const Context& ctx, const Value& v, const EnumTable<E>& table) {
  const std::string expected = "one of: " + join(enum_names(table));
  if (!v.node.IsScalar())
    ctx.fail(v, fmt::format("expected {}, got {}", expected, describe(v.node)));
  for (const auto& [name, value] : table) {
    if (v.node.Scalar() == name) return value;
  }
  // Ids are lowercase: 'AMFA' is a slip of the shift key, so say which id it is.
  const auto meant = same_but_case(v.node.Scalar(), enum_names(table));
  const std::string hint = meant ? fmt::format("did you mean '{}'? ", *meant) : std::string();
  ctx.fail(v,
           fmt::format("unknown value {} ({}expected {})", quote(v.node.Scalar()), hint, expected));
}

template <typename E>
const std::string& enum_name(const EnumTable<E>& table, E value) {
  for (const auto& entry : table) {
    if (entry.second == value) return entry.first;
  }
  throw std::logic_error("enum value missing from its table");
}

// ---------------------------------------------------------------------------------------------
// Mappings

/// A mapping of the scenario with its keys checked: keys are strings, none is repeated and, after
/// allow(), none is unknown.
class MapReader {
 public:
  MapReader(const Context& ctx, Value value, const std::string& expected = "a mapping")
      : ctx_(ctx), self_(std::move(value)) {
    if (!self_.node.IsMap()) {
      ctx_.fail(self_, fmt::format("expected {}, got {}", expected, describe(self_.node)));
    }
    std::map<std::string, int> first_line;  // key -> 1-based line of its first occurrence
    for (auto it = self_.node.begin(); it != self_.node.end(); ++it) {
      const YAML::Node key = it->first;
      const YAML::Mark key_mark = key.Mark().line >= 0 ? key.Mark() : self_.mark;
      if (!key.IsScalar()) {
        ctx_.fail(key_mark, self_.path, "expected a key name, got " + describe(key));
      }
      const auto [previous, inserted] = first_line.emplace(key.Scalar(), key_mark.line + 1);
      if (!inserted) {
        ctx_.fail(key_mark, self_.path,
                  fmt::format("duplicate key {} (first given at line {})", quote(key.Scalar()),
                              previous->second));
      }
      entries_.push_back({key.Scalar(), key_mark, it->second});
    }
  }

  /// Rejects any key not in `valid`, naming the nearest valid one. `context` qualifies the list,
  /// for maps whose keys depend on another key's value.
  void allow(const std::vector<std::string>& valid, const std::string& context = "") const {
    for (const auto& e : entries_) {
      if (std::find(valid.begin(), valid.end(), e.key) != valid.end()) continue;
      const auto suggestion = suggest_key(e.key, valid);
      const std::string hint =
          suggestion ? fmt::format("did you mean '{}'? ", *suggestion) : std::string();
      ctx_.fail(e.key_mark, self_.path,
                fmt::format("unknown key {} ({}valid keys{}: {})", quote(e.key), hint, context,
                            join(valid)));
    }
  }

  std::optional<Value> find(std::string_view key) const {
    for (const auto& e : entries_) {
      if (e.key == key) return make_value(e.value, e.key_mark, child_path(self_.path, key));
    }
    return std::nullopt;
  }
  bool has(std::string_view key) const { return find(key).has_value(); }

  Value require(std::string_view key) const {
    auto v = find(key);
    if (!v) ctx_.fail(self_, fmt::format("missing required key '{}'", key));
    return *v;
  }

  std::string string(std::string_view key, const std::string& fallback) const {
    const auto v = find(key);
    return v ? read_string(ctx_, *v) : fallback;
  }
  /// The sub-mapping at `key`, or nullopt when the key is absent.
  std::optional<MapReader> section(std::string_view key) const {
    const auto v = find(key);
    if (!v) return std::nullopt;
    return MapReader(ctx_, *v);
  }

  const Value& self() const { return self_; }
  const Context& ctx() const { return ctx_; }

 private:
  struct Entry {
    std::string key;
    YAML::Mark key_mark;
    YAML::Node value;
  };
  const Context& ctx_;
  Value self_;
  std::vector<Entry> entries_;
};

// ---------------------------------------------------------------------------------------------
// Enumerations as they are spelled in files

using FeatureKind = terrain::SyntheticFeature::Kind;
const EnumTable<FeatureKind>& kFeatureKinds = terrain::feature_kind_spellings();

enum class SourceKind { kEtopo5, kFile, kSynthetic };
const EnumTable<SourceKind> kSources = {{"etopo5", SourceKind::kEtopo5},
                                        {"file", SourceKind::kFile},
                                        {"synthetic", SourceKind::kSynthetic}};

template <typename T>
EnumTable<T> string_table(const std::vector<std::string>& names) {
  EnumTable<T> table;
  for (const auto& n : names) table.emplace_back(n, n);
  return table;
}

// A limit that is not physical: it keeps a typo (an extra zero or three) from asking for a
// computation that would never finish.
constexpr int kMaxFeatures = 1000;

// ---------------------------------------------------------------------------------------------
// Field tables (core/schema.h): one reader and one writer for every section that has a table

/// A range end of an integer field as an integer (their ranges have integral ends).
std::int64_t integer_bound(double x) { return static_cast<std::int64_t>(x); }

/// Reads the YAML value of a field by its kind and file range.
schema::Value read_field_value(const Context& ctx, const Value& v, const schema::FieldInfo& f) {
  const Range& range = f.accepted();
  switch (f.kind) {
    case schema::Kind::kDouble:
      return read_number(ctx, v, range);
    case schema::Kind::kInt:
      return read_integer(ctx, v, integer_bound(range.lo), integer_bound(range.hi));
    case schema::Kind::kUint:
      if (!range.bounded()) return read_u64(ctx, v);
      return static_cast<std::uint64_t>(
          read_integer(ctx, v, integer_bound(range.lo), integer_bound(range.hi)));
    case schema::Kind::kBool:
      return read_bool(ctx, v);
    case schema::Kind::kString:
      return read_string(ctx, v);
    case schema::Kind::kEnum:
      return read_enum(ctx, v, string_table<std::string>(f.choices));
    case schema::Kind::kList:
      break;
  }
  throw std::logic_error("scenario loader: field " + f.key + " needs its own reader");
}

/// A section's own way with one field: called for every field with the field's value in the file
/// (nullopt when absent); returns true when it has read (or checked) the field itself.
template <typename S>
using FieldHook =
    std::function<bool(const schema::Field<S>& field, const std::optional<Value>& value, S& obj)>;

/// The key before the first dot ("camera" of "camera.azimuth_deg"), or "" for a plain key.
std::string_view group_of(std::string_view key) {
  const auto dot = key.find('.');
  return dot == std::string_view::npos ? std::string_view() : key.substr(0, dot);
}

/// Reads `fields` (keys relative to `m`, each with its field) from mapping `m`, in order: keys
/// with a dot are read from the nested mapping their first part names, which is checked in turn
/// when the first of its fields comes up. Unknown keys are rejected first.
template <typename S>
void read_level(const MapReader& m,
                const std::vector<std::pair<std::string, const schema::Field<S>*>>& fields, S& obj,
                const FieldHook<S>& hook) {
  std::vector<std::string> allowed;
  for (const auto& [key, field] : fields) {
    const std::string head(group_of(key).empty() ? std::string_view(key) : group_of(key));
    if (std::find(allowed.begin(), allowed.end(), head) == allowed.end()) allowed.push_back(head);
  }
  m.allow(allowed);
  std::vector<std::string> groups_done;
  for (const auto& [key, field] : fields) {
    const std::string group(group_of(key));
    if (group.empty()) {
      const std::optional<Value> v = m.find(key);
      if (hook && hook(*field, v, obj)) continue;
      if (!v) {
        if (field->required) m.require(key);  // throws "missing required key"
        continue;
      }
      field->set(obj, read_field_value(m.ctx(), *v, *field));
      continue;
    }
    if (std::find(groups_done.begin(), groups_done.end(), group) != groups_done.end()) continue;
    groups_done.push_back(group);
    std::vector<std::pair<std::string, const schema::Field<S>*>> inner;
    for (const auto& [k, f] : fields) {
      if (group_of(k) == group) inner.emplace_back(k.substr(group.size() + 1), f);
    }
    if (const auto sub = m.section(group)) read_level(*sub, inner, obj, hook);
  }
}

/// Reads every field of `table` from mapping `m` into `obj`; absent keys keep obj's values.
template <typename S>
void read_fields(const MapReader& m, const schema::Table<S>& table, S& obj,
                 const FieldHook<S>& hook = {}) {
  std::vector<std::pair<std::string, const schema::Field<S>*>> fields;
  for (const auto& f : table.fields) fields.emplace_back(f.key, &f);
  read_level(m, fields, obj, hook);
}

/// "a mapping (k1, k2, …)" naming the table's keys, for a section that has to be a mapping.
template <typename S>
std::string mapping_of(const schema::Table<S>& table) {
  std::vector<std::string> keys;
  for (const auto& f : table.fields) keys.push_back(f.key);
  return "a mapping (" + join(keys) + ")";
}

// ---------------------------------------------------------------------------------------------
// Sections

GeoBox read_region(const MapReader& root) {
  const MapReader r(root.ctx(), root.require("region"), mapping_of(region_fields()));
  GeoBox box;
  read_fields(r, region_fields(), box);
  // lon_max < lon_min is a box eastward across the antimeridian (170 to -170) or the 0/360 seam,
  // if that box is at most 180° wide; anything wider is more likely a slip.
  if (box.lon_max_deg < box.lon_min_deg && box.lon_max_deg + 360 - box.lon_min_deg <= 180) {
    box = region_from_user(box.lon_min_deg, box.lon_max_deg, box.lat_min_deg, box.lat_max_deg);
  }
  if (box.lon_max_deg <= box.lon_min_deg) {
    r.ctx().fail(*r.find("lon_max_deg"),
                 fmt::format("expected a number > region.lon_min_deg ({}), or one that puts the "
                             "region across the antimeridian at most 180° wide (170 to -170), "
                             "got {}",
                             num(box.lon_min_deg), num(box.lon_max_deg)));
  }
  if (box.lon_max_deg - box.lon_min_deg > 360) {
    r.ctx().fail(*r.find("lon_max_deg"),
                 fmt::format("expected at most 360° east of region.lon_min_deg ({}), got {}",
                             num(box.lon_min_deg), num(box.lon_max_deg)));
  }
  if (box.lat_max_deg <= box.lat_min_deg) {
    r.ctx().fail(*r.find("lat_max_deg"),
                 fmt::format("expected a number > region.lat_min_deg ({}), got {}",
                             num(box.lat_min_deg), num(box.lat_max_deg)));
  }
  return box;
}

/// Checks that a bathymetry file exists and can be opened, without reading it (and without
/// opening anything but a regular file, which could block).
void check_readable_file(const Context& ctx, const Value& v, const fs::path& resolved) {
  std::error_code ec;
  const auto status = fs::status(resolved, ec);
  std::string reason;
  if (ec) {
    reason = ec.message();
  } else if (!fs::is_regular_file(status)) {
    reason = fs::is_directory(status) ? "Is a directory" : "not a regular file";
  } else if (std::FILE* f = std::fopen(resolved.c_str(), "rb")) {
    std::fclose(f);
    return;
  } else {
    reason = std::strerror(errno);
  }
  // The whole resolved path, never shortened: it is what the user has to go and fix.
  ctx.fail(v, fmt::format("cannot read '{}': {}", printable(resolved.string()), reason));
}

terrain::SyntheticFeature read_feature(const Context& ctx, const Value& item) {
  const MapReader f(ctx, item, "a feature mapping (kind, u, v, …)");
  std::vector<std::string> all = {"kind"};
  for (const auto& field : terrain::feature_fields().fields) all.push_back(field.key);
  if (!f.has("kind")) f.allow(all);
  terrain::SyntheticFeature feature;
  feature.kind = read_enum(ctx, f.require("kind"), kFeatureKinds);
  const bool has_second_end = feature.kind != FeatureKind::kSeamount;
  // The keys the kind takes: a seamount has no second end, and a ridge or canyon needs both ends.
  std::vector<std::string> keys = {"kind"};
  for (const auto& field : terrain::feature_fields().fields) {
    if (has_second_end || (field.key != "u2" && field.key != "v2")) keys.push_back(field.key);
  }
  f.allow(keys, fmt::format(" for kind {}", enum_name(kFeatureKinds, feature.kind)));
  for (const auto& field : terrain::feature_fields().fields) {
    const bool is_end =
        field.key == "u" || field.key == "v" || field.key == "u2" || field.key == "v2";
    if (!has_second_end && (field.key == "u2" || field.key == "v2")) continue;
    const auto v =
        (has_second_end && is_end) ? std::optional<Value>(f.require(field.key)) : f.find(field.key);
    if (v) field.set(feature, read_field_value(ctx, *v, field));
  }
  if (!has_second_end) {
    feature.u2 = feature.u;
    feature.v2 = feature.v;
  }
  return feature;
}

terrain::BathymetrySource read_bathymetry(const MapReader& root, const fs::path& base_dir) {
  const MapReader b(root.ctx(), root.require("bathymetry"), "a mapping (source, …)");
  const Context& ctx = b.ctx();
  const std::vector<std::string> all = {"source",       "path",        "variable",
                                        "sign",         "nodata",      "seed",
                                        "base_depth_m", "roughness_m", "random_seamounts",
                                        "features",     "resolution",  "georeferencing"};
  if (!b.has("source")) b.allow(all);
  const SourceKind kind = read_enum(ctx, b.require("source"), kSources);
  switch (kind) {
    case SourceKind::kEtopo5: {
      b.allow({"source", "georeferencing"}, " for source etopo5");
      terrain::Etopo5Source etopo5;
      for (const auto& field : terrain::etopo5_fields().fields) {
        if (const auto v = b.find(field.key)) field.set(etopo5, read_field_value(ctx, *v, field));
      }
      return etopo5;
    }
    case SourceKind::kFile: {
      b.allow({"source", "path", "variable", "sign", "nodata"}, " for source file");
      terrain::GridFileSource file;
      const Value path_value = b.require("path");
      const std::string written = read_string(ctx, path_value);
      if (written.empty() || written.find('\0') != std::string::npos) {
        ctx.fail(path_value, "expected a file path, got " + describe(path_value.node));
      }
      fs::path p(written);
      if (p.is_relative()) p = base_dir / p;
      std::error_code ec;
      fs::path absolute = fs::absolute(p, ec);
      file.path = (ec ? p : absolute).lexically_normal();
      check_readable_file(ctx, path_value, file.path);
      for (const auto& field : terrain::grid_file_fields().fields) {
        if (field.key == "path") continue;  // resolved and checked above
        if (const auto v = b.find(field.key)) field.set(file, read_field_value(ctx, *v, field));
      }
      return file;
    }
    case SourceKind::kSynthetic: {
      b.allow({"source", "seed", "base_depth_m", "roughness_m", "random_seamounts", "features",
               "resolution"},
              " for source synthetic");
      terrain::SyntheticSource s;
      for (const auto& field : terrain::synthetic_fields().fields) {
        if (const auto v = b.find(field.key)) field.set(s, read_field_value(ctx, *v, field));
      }
      if (const auto features = b.find("features")) {
        if (!features->node.IsSequence()) {
          ctx.fail(*features, "expected a sequence of features, got " + describe(features->node));
        }
        if (features->node.size() > static_cast<std::size_t>(kMaxFeatures)) {
          ctx.fail(*features, fmt::format("expected at most {} features, got {}", kMaxFeatures,
                                          features->node.size()));
        }
        std::size_t i = 0;
        for (const auto& item : features->node) {
          s.features.push_back(read_feature(
              ctx, make_value(item, features->mark, fmt::format("{}[{}]", features->path, i))));
          ++i;
        }
      }
      return s;
    }
  }
  throw std::logic_error("unhandled bathymetry source");
}

struct PointRead {
  GeoPoint point;
  Value self;
  Value depth;
};

PointRead read_point(const MapReader& root, std::string_view key) {
  const MapReader p(root.ctx(), root.require(key), mapping_of(point_fields()));
  GeoPoint point;
  read_fields(p, point_fields(), point);
  return {point, p.self(), p.require("depth_m")};
}

void check_inside(const Context& ctx, const PointRead& p, const GeoBox& box) {
  if (box.contains(p.point.lon_deg, p.point.lat_deg)) return;
  ctx.fail(p.self,
           fmt::format("({}, {}) is outside the region {}", format_lon_short(p.point.lon_deg),
                       format_lat_short(p.point.lat_deg), format_box(box)));
}

planning::CostOptions read_cost(const MapReader& root) {
  planning::CostOptions cost;
  const auto c = root.section("cost");
  if (!c) return cost;
  const bool has_length = c->has("length_weight"), has_danger = c->has("danger_weight");
  read_fields(*c, cost_section_fields(), cost,
              FieldHook<planning::CostOptions>([&](const auto& field, const auto& v, auto& o) {
                if (field.key != "danger_weight") return false;
                if (v) field.set(o, read_field_value(c->ctx(), *v, field));
                // Eq. (6) needs ω1 + ω2 = 1: one weight given fixes the other.
                if (has_length && !has_danger) o.danger_weight = 1.0 - o.length_weight;
                if (has_danger && !has_length) o.length_weight = 1.0 - o.danger_weight;
                const double sum = o.length_weight + o.danger_weight;
                if (std::abs(sum - 1.0) > 1e-9) {
                  c->ctx().fail(c->self(),
                                fmt::format("expected length_weight + danger_weight = "
                                            "1 (eq. 6), got {} + {} = {}",
                                            num(o.length_weight), num(o.danger_weight), num(sum)));
                }
                return true;
              }));
  return cost;
}

void read_path(const MapReader& root, planning::PathOptions& path) {
  if (const auto p = root.section("path")) read_fields(*p, path_section_fields(), path);
  const int samples = path.cost.samples_per_segment;
  path.cost = read_cost(root);
  path.cost.samples_per_segment = samples;
  if (const auto v = root.section("vehicle")) {
    read_fields(*v, planning::vehicle_fields(), path.vehicle);
    const auto& vehicle = path.vehicle;
    if (vehicle.max_depth_m > 0 && !(vehicle.min_depth_m < vehicle.max_depth_m)) {
      v->ctx().fail(*v->find("min_depth_m"),
                    fmt::format("expected a depth < vehicle.max_depth_m ({}), got {}",
                                num(vehicle.max_depth_m), num(vehicle.min_depth_m)));
    }
  }
  if (const auto o = root.section("operators")) {
    read_fields(*o, planning::operator_fields(), path.operators);
  }
}

/// A list of ids from `ids`, each at most once (a single id is a one-item list); `what` and `each`
/// name them in messages ("algorithm ids", "algorithm").
std::vector<std::string> read_id_list(const Context& ctx, const Value& v,
                                      const std::vector<std::string>& ids, std::string_view what,
                                      std::string_view each) {
  const auto table = string_table<std::string>(ids);
  if (v.node.IsScalar()) return {read_enum(ctx, v, table)};
  if (!v.node.IsSequence() || v.node.size() == 0) {
    ctx.fail(v,
             fmt::format("expected a list of {} ({}), got {}", what, join(ids), describe(v.node)));
  }
  std::vector<std::string> out;
  std::size_t i = 0;
  for (const auto& item : v.node) {
    const Value element = make_value(item, v.mark, fmt::format("{}[{}]", v.path, i++));
    std::string id = read_enum(ctx, element, table);
    if (std::find(out.begin(), out.end(), id) != out.end()) {
      ctx.fail(element, fmt::format("expected each {} once, got '{}' again", each, id));
    }
    out.push_back(std::move(id));
  }
  return out;
}

/// planner.ompl.match_time_of: "" (how the resolved scenario prints "no matching") or an optimizer
/// that this plan runs.
void check_match_time_of(const Context& ctx, const Value& v, const PlannerSettings& planner) {
  const std::string& id = planner.ompl.match_time_of;
  std::vector<std::string> listed;
  for (const auto& a : planner.algorithms) {
    if (std::find(optimizer_ids().begin(), optimizer_ids().end(), a) != optimizer_ids().end()) {
      listed.push_back(a);
    }
  }
  if (!id.empty() && std::find(listed.begin(), listed.end(), id) == listed.end()) {
    ctx.fail(v, fmt::format("expected \"\" or an optimizer of planner.algorithms ({}), got {}",
                            listed.empty() ? "none listed" : join(listed), quote(id)));
  }
}

/// planner.profile, read before everything it provides defaults for (kPaper when absent).
planning::PlannerProfile read_profile(const MapReader& root) {
  const auto p = root.section("planner");
  const auto v = p ? p->find("profile") : std::nullopt;
  if (!v) return planning::PlannerProfile::kPaper;
  const auto& field = planner_fields().at("profile");
  PlannerSettings s;
  field.set(s, read_field_value(p->ctx(), *v, field));
  return s.profile;
}

/// `planner` comes with the profile's defaults; the section's keys override them.
PlannerSettings read_planner(const MapReader& root, PlannerSettings planner) {
  const auto p = root.section("planner");
  if (!p) return planner;
  const Context& ctx = p->ctx();
  read_fields(*p, planner_fields(), planner,
              FieldHook<PlannerSettings>([&ctx](const auto& field, const auto& v, auto& o) {
                const int population = o.options.population;
                if (field.key == "algorithms") {
                  if (v)
                    o.algorithms =
                        read_id_list(ctx, *v, algorithm_ids(), "algorithm ids", "algorithm");
                } else if (field.key == "evaluations") {
                  // Its lower bound is the population read just before.
                  if (v) {
                    o.evaluations = static_cast<std::uint64_t>(
                        read_integer(ctx, *v, population, integer_bound(field.accepted().hi)));
                  } else if (o.evaluations < static_cast<std::uint64_t>(population)) {
                    o.evaluations = static_cast<std::uint64_t>(population);
                  }
                } else if (field.key == "ompl.match_time_of") {
                  if (v) {
                    field.set(o, read_field_value(ctx, *v, field));
                    check_match_time_of(ctx, *v, o);
                  }
                } else {
                  return false;
                }
                return true;
              }));
  return planner;
}

/// render.featured must name "best" or an algorithm the plan runs.
RenderSettings read_render(const MapReader& root, const std::vector<std::string>& algorithms) {
  RenderSettings r;
  const auto m = root.section("render");
  if (!m) return r;
  const Context& ctx = m->ctx();
  read_fields(
      *m, render_fields(), r,
      FieldHook<RenderSettings>([&](const auto& field, const auto& v, auto& o) {
        if (field.key == "formats") {
          if (v)
            o.formats = read_id_list(ctx, *v, figure_format_names(), "figure formats", "format");
        } else if (field.key == "featured") {
          if (!v) return true;
          field.set(o, read_field_value(ctx, *v, field));
          if (o.featured != "best" &&
              std::find(algorithms.begin(), algorithms.end(), o.featured) == algorithms.end()) {
            ctx.fail(*v, fmt::format("expected \"best\" or an algorithm of planner.algorithms "
                                     "({}), got {}",
                                     join(algorithms), quote(o.featured)));
          }
        } else {
          return false;
        }
        return true;
      }));
  return r;
}

/// Records where each document of a stream starts, without building nodes.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;

  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

/// Rejects the C0 control characters YAML does not allow in a stream (YAML 1.2, section 5.1:
/// only tab, line feed and carriage return), before yaml-cpp sees them.
void check_characters(const Context& ctx, std::string_view yaml) {
  YAML::Mark mark;
  for (char c : yaml) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\t' && c != '\n' && c != '\r') || u == 0x7f) {
      ctx.fail(mark, "",
               fmt::format("invalid YAML: control character \\x{:02x} is not allowed", u));
    }
    if (c == '\n') {
      ++mark.line;
      mark.column = 0;
    } else {
      ++mark.column;
    }
    ++mark.pos;
  }
}

/// The first tab in a line's indentation at or before line `last_line` (0-based), if any: yaml-cpp
/// reports such a file as "illegal map value" or the like, far from the cause.
std::optional<YAML::Mark> indentation_tab(std::string_view text, int last_line) {
  YAML::Mark mark;
  bool at_line_start = true;
  for (std::size_t i = 0; i < text.size() && mark.line <= last_line; ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++mark.line;
      mark.column = 0;
      at_line_start = true;
      continue;
    }
    if (at_line_start && c == '\t') {
      // Only a tab before the line's first visible character indents it; a blank or comment line
      // indents nothing.
      const std::size_t end = text.find('\n', i);
      const std::string_view rest = text.substr(i, end == std::string_view::npos ? end : end - i);
      const std::size_t visible = rest.find_first_not_of(" \t\r");
      if (visible != std::string_view::npos && rest[visible] != '#') {
        mark.pos = static_cast<int>(i);
        return mark;
      }
    }
    if (c != ' ' && c != '\t') at_line_start = false;
    ++mark.column;
  }
  return std::nullopt;
}

/// Parses the text into its one document, turning every yaml-cpp exception into an InputError.
YAML::Node parse_document(const Context& ctx, std::string_view yaml) {
  check_characters(ctx, yaml);
  const std::string text(yaml);
  YAML::Node root;
  try {
    // First pass: count documents. YAML::LoadAll is not used: yaml-cpp 0.7 loops forever on a
    // token that cannot start a node, such as a lone ',' (jbeder/yaml-cpp#1040, fixed upstream
    // in 2024 by #1319), emitting the same empty document again and again. Seeing a document
    // start where the previous one started is that loop.
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStarts documents;
    while (documents.starts.size() < 3 && parser.HandleNextDocument(documents)) {
      const auto& starts = documents.starts;
      if (starts.size() >= 2 && starts[starts.size() - 1].pos == starts[starts.size() - 2].pos) {
        const YAML::Mark& at = starts.back();
        const std::size_t pos = at.pos >= 0 ? static_cast<std::size_t>(at.pos) : 0;
        const std::string shown = pos < text.size() ? quote(text.substr(pos, 1)) : "end of input";
        ctx.fail(at, "", "invalid YAML: unexpected " + shown);
      }
    }
    if (documents.starts.empty()) {
      ctx.fail(YAML::Mark(), "",
               "expected a mapping of scenario keys (region, bathymetry, start, goal, …), got an "
               "empty document");
    }
    if (documents.starts.size() > 1) {
      ctx.fail(documents.starts[1], "", "expected one YAML document, got a second one");
    }
    root = YAML::Load(text);  // builds the first (only) document
  } catch (const YAML::DeepRecursion& e) {
    ctx.fail(e.mark, "", "invalid YAML: collections nested too deeply (a scenario needs 4 levels)");
  } catch (const YAML::Exception& e) {  // ParserException and every other yaml-cpp error
    if (const auto tab = indentation_tab(text, e.mark.line)) {
      ctx.fail(*tab, "",
               "invalid YAML: a tab indents this line (YAML forbids tabs for indentation; indent "
               "with spaces)");
    }
    ctx.fail(e.mark, "", "invalid YAML: " + printable(e.msg));
  }
  if (!root.IsMap()) {
    ctx.fail(root.Mark(), "",
             "expected a mapping of scenario keys (region, bathymetry, start, goal, …), got " +
                 describe(root));
  }
  return root;
}

// ---------------------------------------------------------------------------------------------
// Writing

/// A double-quoted YAML string: reads back byte for byte.
std::string yaml_string(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      out += fmt::format("\\x{:02x}", u);
    } else {
      out += c;
    }
  }
  return out + "\"";
}

/// Appends "key:" and then every field of `table` as "  key: value", one per line, nested keys
/// under their mapping ("camera.distance" as "camera:" and "    distance: …"); strings double
/// quoted, everything else as schema::format_value() prints it.
template <typename S>
void write_section(std::string& y, std::string_view key, const schema::Table<S>& table,
                   const S& obj) {
  y += std::string(key) + ":\n";
  std::string open_group;  // the nested mapping the previous field was in, "" for none
  for (const auto& f : table.fields) {
    const std::string group(group_of(f.key));
    if (!group.empty() && group != open_group) y += "  " + group + ":\n";
    open_group = group;
    const std::string indent = group.empty() ? "  " : "    ";
    const std::string name = group.empty() ? f.key : f.key.substr(group.size() + 1);
    const schema::Value value = f.get(obj);
    const std::string shown = f.kind == schema::Kind::kString
                                  ? yaml_string(std::get<std::string>(value))
                                  : schema::format_value(value);
    y += indent;
    y += name;
    y += ": ";
    y += shown;
    y += '\n';
  }
}

}  // namespace

Scenario parse_scenario(std::string_view yaml, const std::string& display_path,
                        const std::filesystem::path& base_dir, const LoadOptions& options) {
  const Context ctx(display_path);
  const YAML::Node doc = parse_document(ctx, yaml);
  const MapReader root(ctx, Value{doc, doc.Mark(), ""});
  root.allow({"name", "description", "region", "bathymetry", "start", "goal", "frame", "path",
              "cost", "vehicle", "operators", "planner", "render"});

  Scenario s;
  s.source_file = display_path;
  std::string stem = fs::path(display_path).stem().string();
  s.name = root.string("name", stem.empty() ? "scenario" : stem);
  if (s.name.empty()) ctx.fail(*root.find("name"), "expected a non-empty string, got ''");
  s.description = root.string("description", "");
  s.region = read_region(root);
  s.bathymetry = read_bathymetry(root, base_dir);
  const PointRead start = read_point(root, "start");
  const PointRead goal = read_point(root, "goal");
  s.start = start.point;
  s.goal = goal.point;
  if (const auto f = root.section("frame")) read_fields(*f, frame_fields(), s);
  if (const std::string refusal = check_frame(planning_frame(s)).refusal; !refusal.empty()) {
    ctx.fail(*root.find("region"), refusal);
  }
  // The profile sets defaults; the keys read after it override them.
  PlannerSettings planner;
  planner.profile = read_profile(root);  // read (and checked) even when options override it
  if (options.profile) planner.profile = *options.profile;
  const planning::PlannerProfile profile = planner.profile;
  planning::apply_profile(profile, s.path, planner.options);
  read_path(root, s.path);
  s.planner = read_planner(root, std::move(planner));
  s.planner.profile = profile;  // what read_planner() read of it again, or options' override
  s.render = read_render(root, s.planner.algorithms);

  check_inside(ctx, start, s.region);
  check_inside(ctx, goal, s.region);
  const double max_depth = s.path.vehicle.max_depth_m;
  const double min_depth = s.path.vehicle.min_depth_m;
  for (const PointRead* p : {&start, &goal}) {
    if (max_depth > 0 && p->point.depth_m > max_depth) {
      ctx.fail(p->depth, fmt::format("expected a depth <= vehicle.max_depth_m ({}), got {}",
                                     num(max_depth), num(p->point.depth_m)));
    }
    if (p->point.depth_m < min_depth) {
      ctx.fail(p->depth, fmt::format("expected a depth >= vehicle.min_depth_m ({}), got {}",
                                     num(min_depth), num(p->point.depth_m)));
    }
  }
  return s;
}

Scenario load_scenario(const std::filesystem::path& file, const LoadOptions& options) {
  const std::string display = file.string();
  auto cannot_read = [&display](const std::string& why) {
    return InputError(fmt::format("{}: error: cannot read: {}", display, why));
  };
  // O_NONBLOCK and the regular-file check: a FIFO (or a device) named as the scenario must fail at
  // once, not block the command forever.
  const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw cannot_read(std::strerror(errno));
  struct stat st {};
  const int stat_errno = ::fstat(fd, &st) == 0 ? 0 : errno;
  if (stat_errno != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw cannot_read(stat_errno != 0       ? std::strerror(stat_errno)
                      : S_ISDIR(st.st_mode) ? std::strerror(EISDIR)
                                            : "not a regular file");
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  std::string text;
  char buffer[65536];
  int read_errno = 0;
  while (text.size() <= kMaxScenarioBytes) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) read_errno = errno;
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  if (read_errno != 0) throw cannot_read(std::strerror(read_errno));
  if (text.size() > kMaxScenarioBytes) {
    throw cannot_read(fmt::format("larger than {} bytes, not a scenario file", kMaxScenarioBytes));
  }
  fs::path base = file.parent_path();
  if (base.empty()) base = ".";
  return parse_scenario(text, display, base, options);
}

std::string to_yaml(const Scenario& s) {
  std::string y;
  auto line = [&y](std::string_view text) {
    y += text;
    y += '\n';
  };
  line("name: " + yaml_string(s.name));
  line("description: " + yaml_string(s.description));
  write_section(y, "region", region_fields(), s.region);
  line("bathymetry:");
  if (const auto* etopo5 = std::get_if<terrain::Etopo5Source>(&s.bathymetry)) {
    line("  source: etopo5");
    for (const auto& field : terrain::etopo5_fields().fields) {
      line("  " + field.key + ": " + schema::format_value(field.get(*etopo5)));
    }
  } else if (const auto* file = std::get_if<terrain::GridFileSource>(&s.bathymetry)) {
    line("  source: file");
    for (const auto& field : terrain::grid_file_fields().fields) {
      const schema::Value v = field.get(*file);
      line("  " + field.key + ": " +
           (field.kind == schema::Kind::kString ? yaml_string(std::get<std::string>(v))
                                                : schema::format_value(v)));
    }
  } else {
    const auto& syn = std::get<terrain::SyntheticSource>(s.bathymetry);
    line("  source: synthetic");
    for (const auto& field : terrain::synthetic_fields().fields) {
      line("  " + field.key + ": " + schema::format_value(field.get(syn)));
    }
    line(syn.features.empty() ? "  features: []" : "  features:");
    for (const auto& f : syn.features) {
      line("    - kind: " + enum_name(kFeatureKinds, f.kind));
      for (const auto& field : terrain::feature_fields().fields) {
        if (f.kind == FeatureKind::kSeamount && (field.key == "u2" || field.key == "v2")) continue;
        line("      " + field.key + ": " + schema::format_value(field.get(f)));
      }
    }
  }
  write_section(y, "start", point_fields(), s.start);
  write_section(y, "goal", point_fields(), s.goal);
  write_section(y, "frame", frame_fields(), s);
  write_section(y, "path", path_section_fields(), s.path);
  write_section(y, "cost", cost_section_fields(), s.path.cost);
  write_section(y, "vehicle", planning::vehicle_fields(), s.path.vehicle);
  write_section(y, "operators", planning::operator_fields(), s.path.operators);
  write_section(y, "planner", planner_fields(), s.planner);
  write_section(y, "render", render_fields(), s.render);
  return y;
}

}  // namespace auvplan::scenario
