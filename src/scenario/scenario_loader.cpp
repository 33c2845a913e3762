// SPDX-License-Identifier: MIT
#include "scenario/scenario_loader.h"

#include <fmt/format.h>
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
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "core/error.h"
#include "scenario/option_spellings.h"

namespace auvplan::scenario {
namespace {

namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxDepthM = 11000.0;  // deeper than the Challenger Deep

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

/// Text with control characters escaped, so a message stays one readable line (yaml-cpp puts the
/// offending raw character into some of its messages).
std::string printable(std::string_view text) {
  std::string out;
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    out += (u < 0x20 || u == 0x7f) ? fmt::format("\\x{:02x}", u) : std::string(1, c);
  }
  return out;
}

/// A user's text inside a message: quoted, shortened, control characters escaped, so a message is
/// always one readable line whatever the input holds.
std::string quote(std::string_view text) {
  constexpr std::size_t kMaxShown = 60;
  std::string out = "'";
  std::size_t shown = 0;
  for (char c : text) {
    if (shown == kMaxShown) {
      out += "...";
      break;
    }
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      out += fmt::format("\\x{:02x}", u);
    } else {
      out += c;
    }
    ++shown;
  }
  return out + "'";
}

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

/// Numeric range [lo, hi] with open or closed ends, printed the way messages show it.
struct Range {
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;

  bool contains(double x) const {
    return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
  std::string text() const {
    if (std::isinf(lo) && std::isinf(hi)) return "";
    if (std::isinf(hi)) return fmt::format(" {} {}", lo_open ? ">" : ">=", num(lo));
    if (std::isinf(lo)) return fmt::format(" {} {}", hi_open ? "<" : "<=", num(hi));
    return fmt::format(" in {}{}, {}{}", lo_open ? "(" : "[", num(lo), num(hi),
                       hi_open ? ")" : "]");
  }
};
constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr Range at_least(double lo) { return {lo, kInf, false, false}; }
constexpr Range above(double lo) { return {lo, kInf, true, false}; }
constexpr Range open(double lo, double hi) { return {lo, hi, true, true}; }
constexpr Range left_open(double lo, double hi) { return {lo, hi, true, false}; }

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
  std::string lower(s);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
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
  const std::string& s = plain_scalar(ctx, v, "a number" + range.text());
  if (is_non_finite_word(s)) ctx.fail(v, "expected a finite number, got " + quote(s));
  const auto value = parse_double(s);
  if (!value) ctx.fail(v, fmt::format("expected a number{}, got {}", range.text(), quote(s)));
  if (!range.contains(*value))
    ctx.fail(v, fmt::format("expected a number{}, got {}", range.text(), s));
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
  ctx.fail(v, fmt::format("unknown value {} (expected {})", quote(v.node.Scalar()), expected));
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
      const auto suggestion = nearest(e.key, valid);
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

  double number(std::string_view key, double fallback, const Range& range) const {
    const auto v = find(key);
    return v ? read_number(ctx_, *v, range) : fallback;
  }
  double required_number(std::string_view key, const Range& range) const {
    return read_number(ctx_, require(key), range);
  }
  int integer(std::string_view key, int fallback, int lo, int hi) const {
    const auto v = find(key);
    return v ? static_cast<int>(read_integer(ctx_, *v, lo, hi)) : fallback;
  }
  std::int64_t integer64(std::string_view key, std::int64_t fallback, std::int64_t lo,
                         std::int64_t hi) const {
    const auto v = find(key);
    return v ? read_integer(ctx_, *v, lo, hi) : fallback;
  }
  std::uint64_t u64(std::string_view key, std::uint64_t fallback) const {
    const auto v = find(key);
    return v ? read_u64(ctx_, *v) : fallback;
  }
  bool boolean(std::string_view key, bool fallback) const {
    const auto v = find(key);
    return v ? read_bool(ctx_, *v) : fallback;
  }
  std::string string(std::string_view key, const std::string& fallback) const {
    const auto v = find(key);
    return v ? read_string(ctx_, *v) : fallback;
  }
  template <typename E>
  E enumeration(std::string_view key, E fallback, const EnumTable<E>& table) const {
    const auto v = find(key);
    return v ? read_enum(ctx_, *v, table) : fallback;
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

const EnumTable<terrain::ValueSign> kSigns = {{"elevation", terrain::ValueSign::kElevation},
                                              {"depth", terrain::ValueSign::kDepth}};
using FeatureKind = terrain::SyntheticFeature::Kind;
const EnumTable<FeatureKind> kFeatureKinds = {{"seamount", FeatureKind::kSeamount},
                                              {"ridge", FeatureKind::kRidge},
                                              {"canyon", FeatureKind::kCanyon}};
// The optimizer options' tables are shared with the result files (scenario/option_spellings.h).
const EnumTable<optim::AmfaStep>& kAmfaSteps = option_spellings<optim::AmfaStep>();
const EnumTable<optim::AttractionSign>& kAttractions = option_spellings<optim::AttractionSign>();
const EnumTable<optim::DistanceMetric>& kDistances = option_spellings<optim::DistanceMetric>();
const EnumTable<optim::BrightestMove>& kBrightestMoves = option_spellings<optim::BrightestMove>();
const EnumTable<optim::FireflyEvaluation>& kEvaluations =
    option_spellings<optim::FireflyEvaluation>();
const EnumTable<optim::RepairMemory>& kRepairs = option_spellings<optim::RepairMemory>();
const EnumTable<optim::PsoVelocityLimit>& kVelocityLimits =
    option_spellings<optim::PsoVelocityLimit>();
const EnumTable<optim::GaMutation>& kGaMutations = option_spellings<optim::GaMutation>();
const EnumTable<optim::GaFitness>& kGaFitness = option_spellings<optim::GaFitness>();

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

// Limits that are not physical: they keep a typo (an extra zero or three) from asking for a
// computation that would never finish.
constexpr int kMaxRoutePoints = 1000;
constexpr int kMaxPopulation = 100000;
constexpr std::int64_t kMaxEvaluations = 10000000000;
constexpr int kMaxFeatures = 1000;
constexpr double kMaxOmplSeconds = 1e6;
constexpr std::int64_t kMaxStatesChecked = 1000000000000;

// ---------------------------------------------------------------------------------------------
// Sections

GeoBox read_region(const MapReader& root) {
  const MapReader r(root.ctx(), root.require("region"),
                    "a mapping (lon_min_deg, lon_max_deg, lat_min_deg, lat_max_deg)");
  r.allow({"lon_min_deg", "lon_max_deg", "lat_min_deg", "lat_max_deg"});
  GeoBox box;
  box.lon_min_deg = r.required_number("lon_min_deg", closed(-180, 360));
  box.lon_max_deg = r.required_number("lon_max_deg", closed(-180, 360));
  box.lat_min_deg = r.required_number("lat_min_deg", closed(-90, 90));
  box.lat_max_deg = r.required_number("lat_max_deg", closed(-90, 90));
  if (box.lon_max_deg <= box.lon_min_deg) {
    r.ctx().fail(*r.find("lon_max_deg"),
                 fmt::format("expected a number > region.lon_min_deg ({}), got {}",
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
  const std::vector<std::string> all = {"kind", "u", "v", "u2", "v2", "height_m", "width"};
  if (!f.has("kind")) f.allow(all);
  terrain::SyntheticFeature feature;
  feature.kind = read_enum(ctx, f.require("kind"), kFeatureKinds);
  const bool has_second_end = feature.kind != FeatureKind::kSeamount;
  if (has_second_end) {
    f.allow(all, fmt::format(" for kind {}", enum_name(kFeatureKinds, feature.kind)));
    feature.u = f.required_number("u", closed(0, 1));
    feature.v = f.required_number("v", closed(0, 1));
    feature.u2 = f.required_number("u2", closed(0, 1));
    feature.v2 = f.required_number("v2", closed(0, 1));
  } else {
    f.allow({"kind", "u", "v", "height_m", "width"}, " for kind seamount");
    feature.u = f.number("u", feature.u, closed(0, 1));
    feature.v = f.number("v", feature.v, closed(0, 1));
    feature.u2 = feature.u;
    feature.v2 = feature.v;
  }
  feature.height_m = f.number("height_m", feature.height_m, left_open(0, kMaxDepthM));
  feature.width = f.number("width", feature.width, left_open(0, 10));
  return feature;
}

terrain::BathymetrySource read_bathymetry(const MapReader& root, const fs::path& base_dir) {
  const MapReader b(root.ctx(), root.require("bathymetry"), "a mapping (source, …)");
  const Context& ctx = b.ctx();
  const std::vector<std::string> all = {
      "source",       "path",        "variable",         "sign",     "seed",
      "base_depth_m", "roughness_m", "random_seamounts", "features", "resolution"};
  if (!b.has("source")) b.allow(all);
  const SourceKind kind = read_enum(ctx, b.require("source"), kSources);
  switch (kind) {
    case SourceKind::kEtopo5:
      b.allow({"source"}, " for source etopo5");
      return terrain::Etopo5Source{};
    case SourceKind::kFile: {
      b.allow({"source", "path", "variable", "sign"}, " for source file");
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
      file.variable = b.string("variable", "");
      file.sign = b.enumeration("sign", file.sign, kSigns);
      return file;
    }
    case SourceKind::kSynthetic: {
      b.allow({"source", "seed", "base_depth_m", "roughness_m", "random_seamounts", "features",
               "resolution"},
              " for source synthetic");
      terrain::SyntheticSource s;
      s.seed = b.u64("seed", s.seed);
      s.base_depth_m = b.number("base_depth_m", s.base_depth_m, left_open(0, kMaxDepthM));
      s.roughness_m = b.number("roughness_m", s.roughness_m, closed(0, kMaxDepthM));
      s.random_seamounts = b.integer("random_seamounts", s.random_seamounts, 0, kMaxFeatures);
      s.resolution = b.integer("resolution", s.resolution, 2, 4097);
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
  const MapReader p(root.ctx(), root.require(key), "a mapping (lon_deg, lat_deg, depth_m)");
  p.allow({"lon_deg", "lat_deg", "depth_m"});
  GeoPoint point;
  point.lon_deg = p.required_number("lon_deg", closed(-180, 360));
  point.lat_deg = p.required_number("lat_deg", closed(-90, 90));
  point.depth_m = p.required_number("depth_m", closed(0, kMaxDepthM));
  return {point, p.self(), p.require("depth_m")};
}

void check_inside(const Context& ctx, const PointRead& p, const GeoBox& box) {
  if (box.contains(p.point.lon_deg, p.point.lat_deg)) return;
  ctx.fail(p.self, fmt::format("({}°E, {}°N) is outside the region [{}, {}]°E × [{}, {}]°N",
                               num(p.point.lon_deg), num(p.point.lat_deg), num(box.lon_min_deg),
                               num(box.lon_max_deg), num(box.lat_min_deg), num(box.lat_max_deg)));
}

planning::CostOptions read_cost(const MapReader& root) {
  planning::CostOptions cost;
  const auto c = root.section("cost");
  if (!c) return cost;
  c->allow({"length_weight", "danger_weight", "collision_cost"});
  const bool has_length = c->has("length_weight"), has_danger = c->has("danger_weight");
  cost.length_weight = c->number("length_weight", cost.length_weight, closed(0, 1));
  cost.danger_weight = c->number("danger_weight", cost.danger_weight, closed(0, 1));
  // Eq. (6) needs ω1 + ω2 = 1: one weight given fixes the other.
  if (has_length && !has_danger) cost.danger_weight = 1.0 - cost.length_weight;
  if (has_danger && !has_length) cost.length_weight = 1.0 - cost.danger_weight;
  const double sum = cost.length_weight + cost.danger_weight;
  if (std::abs(sum - 1.0) > 1e-9) {
    c->ctx().fail(
        c->self(),
        fmt::format("expected length_weight + danger_weight = 1 (eq. 6), got {} + {} = {}",
                    num(cost.length_weight), num(cost.danger_weight), num(sum)));
  }
  cost.collision_cost = c->number("collision_cost", cost.collision_cost, at_least(0));
  return cost;
}

void read_path(const MapReader& root, planning::PathOptions& path) {
  if (const auto p = root.section("path")) {
    p->allow({"route_points", "samples_per_segment"});
    path.route_points = p->integer("route_points", path.route_points, 1, kMaxRoutePoints);
    path.cost.samples_per_segment =
        p->integer("samples_per_segment", path.cost.samples_per_segment, 1, 10000);
  }
  const int samples = path.cost.samples_per_segment;
  path.cost = read_cost(root);
  path.cost.samples_per_segment = samples;
  if (const auto v = root.section("vehicle")) {
    v->allow({"min_clearance_m", "max_depth_m"});
    path.vehicle.min_clearance_m =
        v->number("min_clearance_m", path.vehicle.min_clearance_m, closed(0, kMaxDepthM));
    path.vehicle.max_depth_m =
        v->number("max_depth_m", path.vehicle.max_depth_m, closed(0, kMaxDepthM));
  }
  if (const auto o = root.section("operators")) {
    o->allow({"excluding", "contracting", "resistance", "contracting_sweeps"});
    auto& ops = path.operators;
    ops.excluding = o->boolean("excluding", ops.excluding);
    ops.contracting = o->boolean("contracting", ops.contracting);
    ops.resistance = o->number("resistance", ops.resistance, open(0, 1));
    ops.contracting_sweeps = o->integer("contracting_sweeps", ops.contracting_sweeps, 1, 1000);
  }
}

void read_algorithm_options(const MapReader& p, optim::AlgorithmOptions& options) {
  if (const auto a = p.section("amfa")) {
    a->allow({"beta0", "gamma_begin", "gamma_end", "alpha_begin", "alpha_end", "step", "attraction",
              "distance", "autonomous_flight", "brightest", "evaluation", "repair"});
    auto& o = options.amfa;
    o.beta0 = a->number("beta0", o.beta0, above(0));
    o.gamma_begin = a->number("gamma_begin", o.gamma_begin, at_least(0));
    o.gamma_end = a->number("gamma_end", o.gamma_end, at_least(0));
    o.alpha_begin = a->number("alpha_begin", o.alpha_begin, at_least(0));
    o.alpha_end = a->number("alpha_end", o.alpha_end, at_least(0));
    o.step = a->enumeration("step", o.step, kAmfaSteps);
    o.attraction = a->enumeration("attraction", o.attraction, kAttractions);
    o.distance = a->enumeration("distance", o.distance, kDistances);
    o.autonomous_flight = a->boolean("autonomous_flight", o.autonomous_flight);
    o.brightest = a->enumeration("brightest", o.brightest, kBrightestMoves);
    o.evaluation = a->enumeration("evaluation", o.evaluation, kEvaluations);
    o.repair = a->enumeration("repair", o.repair, kRepairs);
  }
  if (const auto f = p.section("fa")) {
    f->allow({"beta0", "gamma", "alpha", "distance", "evaluation"});
    auto& o = options.fa;
    o.beta0 = f->number("beta0", o.beta0, above(0));
    o.gamma = f->number("gamma", o.gamma, at_least(0));
    o.alpha = f->number("alpha", o.alpha, at_least(0));
    o.distance = f->enumeration("distance", o.distance, kDistances);
    o.evaluation = f->enumeration("evaluation", o.evaluation, kEvaluations);
  }
  if (const auto s = p.section("pso")) {
    s->allow(
        {"inertia", "cognitive", "social", "max_velocity_fraction", "velocity_limit", "repair"});
    auto& o = options.pso;
    o.inertia = s->number("inertia", o.inertia, closed(0, 1));
    o.cognitive = s->number("cognitive", o.cognitive, at_least(0));
    o.social = s->number("social", o.social, at_least(0));
    o.max_velocity_fraction = s->number("max_velocity_fraction", o.max_velocity_fraction, above(0));
    o.velocity_limit = s->enumeration("velocity_limit", o.velocity_limit, kVelocityLimits);
    o.repair = s->enumeration("repair", o.repair, kRepairs);
  }
  if (const auto g = p.section("ga")) {
    g->allow(
        {"bits_per_variable", "crossover_rate", "mutation_rate", "mutation", "elitism", "fitness"});
    auto& o = options.ga;
    o.bits_per_variable = g->integer("bits_per_variable", o.bits_per_variable, 2, 52);
    o.crossover_rate = g->number("crossover_rate", o.crossover_rate, closed(0, 1));
    o.mutation_rate = g->number("mutation_rate", o.mutation_rate, closed(0, 1));
    o.mutation = g->enumeration("mutation", o.mutation, kGaMutations);
    o.elitism = g->boolean("elitism", o.elitism);
    o.fitness = g->enumeration("fitness", o.fitness, kGaFitness);
  }
}

OmplSettings read_ompl(const MapReader& p, const std::vector<std::string>& algorithms) {
  OmplSettings o;
  const auto m = p.section("ompl");
  if (!m) return o;
  m->allow({"time_limit_s", "match_time_of", "max_states_checked", "simplify", "simplify_share",
            "motion_step_m", "safety_margin_m", "range_m"});
  o.time_limit_s = m->number("time_limit_s", o.time_limit_s, left_open(0, kMaxOmplSeconds));
  if (const auto v = m->find("match_time_of")) {
    // "" (how the resolved scenario prints "no matching") or an optimizer that this plan runs.
    o.match_time_of = read_string(m->ctx(), *v);
    std::vector<std::string> listed;
    for (const auto& id : algorithms) {
      if (std::find(optimizer_ids().begin(), optimizer_ids().end(), id) != optimizer_ids().end()) {
        listed.push_back(id);
      }
    }
    if (!o.match_time_of.empty() &&
        std::find(listed.begin(), listed.end(), o.match_time_of) == listed.end()) {
      m->ctx().fail(*v, fmt::format("expected \"\" or an optimizer of planner.algorithms ({}), got {}",
                                    listed.empty() ? "none listed" : join(listed),
                                    quote(o.match_time_of)));
    }
  }
  o.max_states_checked = static_cast<std::uint64_t>(
      m->integer64("max_states_checked", static_cast<std::int64_t>(o.max_states_checked), 0,
                   kMaxStatesChecked));
  o.simplify = m->boolean("simplify", o.simplify);
  o.simplify_share = m->number("simplify_share", o.simplify_share, open(0, 1));
  o.motion_step_m = m->number("motion_step_m", o.motion_step_m, at_least(0));
  o.safety_margin_m = m->number("safety_margin_m", o.safety_margin_m, closed(0, kMaxDepthM));
  o.range_m = m->number("range_m", o.range_m, at_least(0));
  return o;
}

std::vector<std::string> read_algorithms(const Context& ctx, const Value& v) {
  const auto table = string_table<std::string>(algorithm_ids());
  if (v.node.IsScalar()) return {read_enum(ctx, v, table)};  // a single id is a one-item list
  if (!v.node.IsSequence() || v.node.size() == 0) {
    ctx.fail(v, "expected a list of algorithm ids (" + join(algorithm_ids()) + "), got " +
                    describe(v.node));
  }
  std::vector<std::string> ids;
  std::size_t i = 0;
  for (const auto& item : v.node) {
    const Value element = make_value(item, v.mark, fmt::format("{}[{}]", v.path, i++));
    std::string id = read_enum(ctx, element, table);
    if (std::find(ids.begin(), ids.end(), id) != ids.end()) {
      ctx.fail(element, fmt::format("expected each algorithm once, got '{}' again", id));
    }
    ids.push_back(std::move(id));
  }
  return ids;
}

PlannerSettings read_planner(const MapReader& root) {
  PlannerSettings planner;
  const auto p = root.section("planner");
  if (!p) return planner;
  p->allow({"algorithms", "population", "evaluations", "runs", "seed", "use_improve", "amfa", "fa",
            "pso", "ga", "ompl"});
  if (const auto a = p->find("algorithms")) planner.algorithms = read_algorithms(p->ctx(), *a);
  auto& options = planner.options;
  options.population = p->integer("population", options.population, 2, kMaxPopulation);
  if (const auto e = p->find("evaluations")) {
    planner.evaluations =
        static_cast<std::uint64_t>(read_integer(p->ctx(), *e, options.population, kMaxEvaluations));
  } else if (planner.evaluations < static_cast<std::uint64_t>(options.population)) {
    planner.evaluations = static_cast<std::uint64_t>(options.population);
  }
  planner.runs = p->integer("runs", planner.runs, 1, 10000);
  planner.seed = p->u64("seed", planner.seed);
  planner.use_improve = p->boolean("use_improve", planner.use_improve);
  read_algorithm_options(*p, options);
  planner.ompl = read_ompl(*p, planner.algorithms);
  return planner;
}

std::vector<std::string> read_formats(const Context& ctx, const Value& v) {
  const auto table = string_table<std::string>(figure_format_names());
  if (v.node.IsScalar()) return {read_enum(ctx, v, table)};  // a single format is a one-item list
  if (!v.node.IsSequence() || v.node.size() == 0) {
    ctx.fail(v, "expected a list of figure formats (" + join(figure_format_names()) + "), got " +
                    describe(v.node));
  }
  std::vector<std::string> formats;
  std::size_t i = 0;
  for (const auto& item : v.node) {
    const Value element = make_value(item, v.mark, fmt::format("{}[{}]", v.path, i++));
    std::string f = read_enum(ctx, element, table);
    if (std::find(formats.begin(), formats.end(), f) != formats.end()) {
      ctx.fail(element, fmt::format("expected each format once, got '{}' again", f));
    }
    formats.push_back(std::move(f));
  }
  return formats;
}

RenderSettings read_render(const MapReader& root, const std::vector<std::string>& algorithms) {
  RenderSettings r;
  const auto m = root.section("render");
  if (!m) return r;
  m->allow({"width_px", "height_px", "camera", "vertical_exaggeration", "colormap",
            "contour_interval_m", "show_contours", "featured", "other_paths", "width_mm", "dpi",
            "formats"});
  r.width_px = m->integer("width_px", r.width_px, 16, 8192);
  r.height_px = m->integer("height_px", r.height_px, 16, 8192);
  if (const auto c = m->section("camera")) {
    c->allow({"azimuth_deg", "elevation_deg", "distance"});
    r.camera.azimuth_deg = c->number("azimuth_deg", r.camera.azimuth_deg, closed(-360, 360));
    r.camera.elevation_deg = c->number("elevation_deg", r.camera.elevation_deg, closed(0, 90));
    r.camera.distance = c->number("distance", r.camera.distance, left_open(0, 100));
  }
  r.vertical_exaggeration =
      m->number("vertical_exaggeration", r.vertical_exaggeration, closed(0, 1000));
  r.colormap = m->enumeration("colormap", r.colormap, string_table<std::string>(colormap_names()));
  r.contour_interval_m = m->number("contour_interval_m", r.contour_interval_m, closed(0, 10000));
  r.show_contours = m->boolean("show_contours", r.show_contours);
  if (const auto f = m->find("featured")) {
    std::vector<std::string> ids = algorithm_ids();
    ids.insert(ids.begin(), "best");
    r.featured = read_enum(m->ctx(), *f, string_table<std::string>(ids));
    if (r.featured != "best" &&
        std::find(algorithms.begin(), algorithms.end(), r.featured) == algorithms.end()) {
      m->ctx().fail(*f, fmt::format("expected \"best\" or an algorithm of planner.algorithms ({}), got {}",
                                    join(algorithms), quote(r.featured)));
    }
  }
  r.other_paths = m->boolean("other_paths", r.other_paths);
  r.width_mm = m->number("width_mm", r.width_mm, closed(0, 2000));
  r.dpi = m->number("dpi", r.dpi, closed(50, 2400));
  if (const auto f = m->find("formats")) r.formats = read_formats(m->ctx(), *f);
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
  } catch (const YAML::ParserException& e) {
    ctx.fail(e.mark, "", "invalid YAML: " + printable(e.msg));
  } catch (const YAML::Exception& e) {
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

const char* yaml_bool(bool b) { return b ? "true" : "false"; }

}  // namespace

Scenario parse_scenario(std::string_view yaml, const std::string& display_path,
                        const std::filesystem::path& base_dir) {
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
  if (const auto f = root.section("frame")) {
    f->allow({"horizontal_compression"});
    s.horizontal_compression =
        f->number("horizontal_compression", s.horizontal_compression, left_open(0, 1e6));
  }
  read_path(root, s.path);
  s.planner = read_planner(root);
  s.render = read_render(root, s.planner.algorithms);

  check_inside(ctx, start, s.region);
  check_inside(ctx, goal, s.region);
  const double max_depth = s.path.vehicle.max_depth_m;
  for (const PointRead* p : {&start, &goal}) {
    if (max_depth > 0 && p->point.depth_m > max_depth) {
      ctx.fail(p->depth, fmt::format("expected a depth <= vehicle.max_depth_m ({}), got {}",
                                     num(max_depth), num(p->point.depth_m)));
    }
  }
  return s;
}

Scenario load_scenario(const std::filesystem::path& file) {
  const std::string display = file.string();
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (f == nullptr) {
    throw InputError(fmt::format("{}: error: cannot read: {}", display, std::strerror(errno)));
  }
  std::string text;
  char buffer[65536];
  int read_errno = 0;
  while (true) {
    const std::size_t n = std::fread(buffer, 1, sizeof buffer, f);
    text.append(buffer, n);
    if (text.size() > kMaxScenarioBytes) break;
    if (n < sizeof buffer) {
      if (std::ferror(f)) read_errno = errno;
      break;
    }
  }
  std::fclose(f);
  if (read_errno != 0) {
    throw InputError(fmt::format("{}: error: cannot read: {}", display, std::strerror(read_errno)));
  }
  if (text.size() > kMaxScenarioBytes) {
    throw InputError(
        fmt::format("{}: error: cannot read: larger than {} bytes, not a scenario file", display,
                    kMaxScenarioBytes));
  }
  fs::path base = file.parent_path();
  if (base.empty()) base = ".";
  return parse_scenario(text, display, base);
}

std::string to_yaml(const Scenario& s) {
  std::string y;
  auto line = [&y](std::string_view text) {
    y += text;
    y += '\n';
  };
  line("name: " + yaml_string(s.name));
  line("description: " + yaml_string(s.description));
  line("region:");
  line("  lon_min_deg: " + num(s.region.lon_min_deg));
  line("  lon_max_deg: " + num(s.region.lon_max_deg));
  line("  lat_min_deg: " + num(s.region.lat_min_deg));
  line("  lat_max_deg: " + num(s.region.lat_max_deg));
  line("bathymetry:");
  if (std::holds_alternative<terrain::Etopo5Source>(s.bathymetry)) {
    line("  source: etopo5");
  } else if (const auto* file = std::get_if<terrain::GridFileSource>(&s.bathymetry)) {
    line("  source: file");
    line("  path: " + yaml_string(file->path.string()));
    line("  variable: " + yaml_string(file->variable));
    line("  sign: " + enum_name(kSigns, file->sign));
  } else {
    const auto& syn = std::get<terrain::SyntheticSource>(s.bathymetry);
    line("  source: synthetic");
    line(fmt::format("  seed: {}", syn.seed));
    line("  base_depth_m: " + num(syn.base_depth_m));
    line("  roughness_m: " + num(syn.roughness_m));
    line(fmt::format("  random_seamounts: {}", syn.random_seamounts));
    line(fmt::format("  resolution: {}", syn.resolution));
    line(syn.features.empty() ? "  features: []" : "  features:");
    for (const auto& f : syn.features) {
      line("    - kind: " + enum_name(kFeatureKinds, f.kind));
      line("      u: " + num(f.u));
      line("      v: " + num(f.v));
      if (f.kind != FeatureKind::kSeamount) {
        line("      u2: " + num(f.u2));
        line("      v2: " + num(f.v2));
      }
      line("      height_m: " + num(f.height_m));
      line("      width: " + num(f.width));
    }
  }
  for (const auto& [key, p] : {std::pair<const char*, const GeoPoint&>{"start", s.start},
                               std::pair<const char*, const GeoPoint&>{"goal", s.goal}}) {
    line(std::string(key) + ":");
    line("  lon_deg: " + num(p.lon_deg));
    line("  lat_deg: " + num(p.lat_deg));
    line("  depth_m: " + num(p.depth_m));
  }
  line("frame:");
  line("  horizontal_compression: " + num(s.horizontal_compression));
  line("path:");
  line(fmt::format("  route_points: {}", s.path.route_points));
  line(fmt::format("  samples_per_segment: {}", s.path.cost.samples_per_segment));
  line("cost:");
  line("  length_weight: " + num(s.path.cost.length_weight));
  line("  danger_weight: " + num(s.path.cost.danger_weight));
  line("  collision_cost: " + num(s.path.cost.collision_cost));
  line("vehicle:");
  line("  min_clearance_m: " + num(s.path.vehicle.min_clearance_m));
  line("  max_depth_m: " + num(s.path.vehicle.max_depth_m));
  const auto& ops = s.path.operators;
  line("operators:");
  line(fmt::format("  excluding: {}", yaml_bool(ops.excluding)));
  line(fmt::format("  contracting: {}", yaml_bool(ops.contracting)));
  line("  resistance: " + num(ops.resistance));
  line(fmt::format("  contracting_sweeps: {}", ops.contracting_sweeps));
  const auto& pl = s.planner;
  const auto& o = pl.options;
  line("planner:");
  line("  algorithms: [" + join(pl.algorithms) + "]");
  line(fmt::format("  population: {}", o.population));
  line(fmt::format("  evaluations: {}", pl.evaluations));
  line(fmt::format("  runs: {}", pl.runs));
  line(fmt::format("  seed: {}", pl.seed));
  line(fmt::format("  use_improve: {}", yaml_bool(pl.use_improve)));
  line("  amfa:");
  line("    beta0: " + num(o.amfa.beta0));
  line("    gamma_begin: " + num(o.amfa.gamma_begin));
  line("    gamma_end: " + num(o.amfa.gamma_end));
  line("    alpha_begin: " + num(o.amfa.alpha_begin));
  line("    alpha_end: " + num(o.amfa.alpha_end));
  line("    step: " + enum_name(kAmfaSteps, o.amfa.step));
  line("    attraction: " + enum_name(kAttractions, o.amfa.attraction));
  line("    distance: " + enum_name(kDistances, o.amfa.distance));
  line(fmt::format("    autonomous_flight: {}", yaml_bool(o.amfa.autonomous_flight)));
  line("    brightest: " + enum_name(kBrightestMoves, o.amfa.brightest));
  line("    evaluation: " + enum_name(kEvaluations, o.amfa.evaluation));
  line("    repair: " + enum_name(kRepairs, o.amfa.repair));
  line("  fa:");
  line("    beta0: " + num(o.fa.beta0));
  line("    gamma: " + num(o.fa.gamma));
  line("    alpha: " + num(o.fa.alpha));
  line("    distance: " + enum_name(kDistances, o.fa.distance));
  line("    evaluation: " + enum_name(kEvaluations, o.fa.evaluation));
  line("  pso:");
  line("    inertia: " + num(o.pso.inertia));
  line("    cognitive: " + num(o.pso.cognitive));
  line("    social: " + num(o.pso.social));
  line("    max_velocity_fraction: " + num(o.pso.max_velocity_fraction));
  line("    velocity_limit: " + enum_name(kVelocityLimits, o.pso.velocity_limit));
  line("    repair: " + enum_name(kRepairs, o.pso.repair));
  line("  ga:");
  line(fmt::format("    bits_per_variable: {}", o.ga.bits_per_variable));
  line("    crossover_rate: " + num(o.ga.crossover_rate));
  line("    mutation_rate: " + num(o.ga.mutation_rate));
  line("    mutation: " + enum_name(kGaMutations, o.ga.mutation));
  line(fmt::format("    elitism: {}", yaml_bool(o.ga.elitism)));
  line("    fitness: " + enum_name(kGaFitness, o.ga.fitness));
  const auto& om = pl.ompl;
  line("  ompl:");
  line("    time_limit_s: " + num(om.time_limit_s));
  line("    match_time_of: " + yaml_string(om.match_time_of));
  line(fmt::format("    max_states_checked: {}", om.max_states_checked));
  line(fmt::format("    simplify: {}", yaml_bool(om.simplify)));
  line("    simplify_share: " + num(om.simplify_share));
  line("    motion_step_m: " + num(om.motion_step_m));
  line("    safety_margin_m: " + num(om.safety_margin_m));
  line("    range_m: " + num(om.range_m));
  const auto& r = s.render;
  line("render:");
  line(fmt::format("  width_px: {}", r.width_px));
  line(fmt::format("  height_px: {}", r.height_px));
  line("  camera:");
  line("    azimuth_deg: " + num(r.camera.azimuth_deg));
  line("    elevation_deg: " + num(r.camera.elevation_deg));
  line("    distance: " + num(r.camera.distance));
  line("  vertical_exaggeration: " + num(r.vertical_exaggeration));
  line("  colormap: " + r.colormap);
  line("  contour_interval_m: " + num(r.contour_interval_m));
  line(fmt::format("  show_contours: {}", yaml_bool(r.show_contours)));
  line("  featured: " + r.featured);
  line(fmt::format("  other_paths: {}", yaml_bool(r.other_paths)));
  line("  width_mm: " + num(r.width_mm));
  line("  dpi: " + num(r.dpi));
  line(fmt::format("  formats: [{}]", join(r.formats)));
  return y;
}

}  // namespace auvplan::scenario
