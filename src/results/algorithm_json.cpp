// SPDX-License-Identifier: MIT
#include "results/algorithm_json.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <stdexcept>
#include <variant>

#include "core/error.h"
#include "core/text.h"

namespace auvplan::results {
namespace {

// The fields are the options structs' own tables (optim/algorithm_options.h, scenario/scenario.h),
// walked by the writer and by the reader alike, so neither can drift from the scenario file.

/// Fields result.json's format version 1 did not record yet: they may be absent there and then
/// keep their defaults. Every other field is required.
bool newer_than_v1(std::string_view block, std::string_view key) {
  return (block == "amfa" && key == "repair") || (block == "pso" && key == "velocity_limit") ||
         (block == "pso" && key == "repair") || (block == "ga" && key == "mutation");
}

/// Calls walk(table-of-id, options-of-id) for an optimizer id; false for any other id.
template <typename AllOptions, typename Walk>
bool visit_block(AllOptions& o, std::string_view id, Walk&& walk) {
  if (id == "amfa") {
    walk(optim::amfa_fields(), o.amfa);
  } else if (id == "fa") {
    walk(optim::fa_fields(), o.fa);
  } else if (id == "pso") {
    walk(optim::pso_fields(), o.pso);
  } else if (id == "ga") {
    walk(optim::ga_fields(), o.ga);
  } else {
    return false;
  }
  return true;
}

/// Every field of `table` into object `j`, enumerations by their scenario spelling.
template <typename S>
void write_fields(PlanJson& j, const schema::Table<S>& table, const S& obj) {
  static const S defaults{};
  for (const auto& f : table.fields) {
    const schema::Value v = f.get(obj);
    if (f.sparse && v == f.get(defaults)) continue;
    std::visit([&j, &f](const auto& x) { j[f.key] = x; }, v);
  }
}

/// Every field of `table` from object `j` at key path `path`; a field that format_version did not
/// record yet keeps its default when absent.
template <typename S>
void read_fields(const PlanJsonReader& r, const PlanJson& j, const std::string& path,
                 int format_version, const schema::Table<S>& table, S& obj) {
  for (const auto& f : table.fields) {
    const std::string& key = f.key;
    if (format_version < 2 && newer_than_v1(table.name, key) &&
        !(j.is_object() && j.contains(key))) {
      continue;
    }
    if (f.sparse && !(j.is_object() && j.contains(key))) continue;  // the default
    switch (f.kind) {
      case schema::Kind::kEnum: {
        const std::string id = r.string(j, key, path);
        if (std::find(f.choices.begin(), f.choices.end(), id) == f.choices.end()) {
          r.fail(PlanJsonReader::join(path, key),
                 fmt::format("unknown value {} (expected one of: {})", quoted_excerpt(id),
                             fmt::join(f.choices, ", ")));
        }
        f.set(obj, id);
        break;
      }
      case schema::Kind::kBool:
        f.set(obj, r.boolean(j, key, path));
        break;
      case schema::Kind::kString:
        f.set(obj, r.string(j, key, path));
        break;
      case schema::Kind::kUint:
        f.set(obj, r.unsigned_integer(j, key, path));
        break;
      case schema::Kind::kInt:
        f.set(obj, r.integer(j, key, path));
        break;
      case schema::Kind::kDouble:
        f.set(obj, r.number(j, key, path));
        break;
      case schema::Kind::kList:
        throw std::logic_error("algorithm_json: no list fields in an options block");
    }
  }
}

}  // namespace

// ---- PlanJsonReader -----------------------------------------------------------------------------

void PlanJsonReader::fail(const std::string& key, const std::string& what) const {
  throw InputError(fmt::format("{}: error: {}: {}", file_.string(), key, what));
}

const PlanJson& PlanJsonReader::member(const PlanJson& parent, const std::string& key,
                                       const std::string& path) const {
  if (!parent.is_object()) fail(path.empty() ? "(top level)" : path, "expected an object");
  auto it = parent.find(key);
  if (it == parent.end()) fail(join(path, key), "missing");
  return *it;
}

double PlanJsonReader::number(const PlanJson& parent, const std::string& key,
                              const std::string& path) const {
  const PlanJson& v = member(parent, key, path);
  if (!v.is_number()) fail(join(path, key), "expected a number, got " + excerpt(v.dump()));
  return v.get<double>();
}

std::int64_t PlanJsonReader::integer(const PlanJson& parent, const std::string& key,
                                     const std::string& path) const {
  const PlanJson& v = member(parent, key, path);
  if (!v.is_number_integer())
    fail(join(path, key), "expected an integer, got " + excerpt(v.dump()));
  return v.get<std::int64_t>();
}

std::uint64_t PlanJsonReader::unsigned_integer(const PlanJson& parent, const std::string& key,
                                               const std::string& path) const {
  const PlanJson& v = member(parent, key, path);
  if (!v.is_number_unsigned()) {
    fail(join(path, key), "expected a non-negative integer, got " + excerpt(v.dump()));
  }
  return v.get<std::uint64_t>();
}

bool PlanJsonReader::boolean(const PlanJson& parent, const std::string& key,
                             const std::string& path) const {
  const PlanJson& v = member(parent, key, path);
  if (!v.is_boolean()) fail(join(path, key), "expected true or false, got " + excerpt(v.dump()));
  return v.get<bool>();
}

std::string PlanJsonReader::string(const PlanJson& parent, const std::string& key,
                                   const std::string& path) const {
  const PlanJson& v = member(parent, key, path);
  if (!v.is_string()) fail(join(path, key), "expected a string, got " + excerpt(v.dump()));
  return v.get<std::string>();
}

const PlanJson& PlanJsonReader::array(const PlanJson& parent, const std::string& key,
                                      const std::string& path) const {
  const PlanJson& v = member(parent, key, path);
  if (!v.is_array()) fail(join(path, key), "expected an array");
  return v;
}

std::string PlanJsonReader::join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// ---- options ------------------------------------------------------------------------------------

PlanJson algorithm_block_json(const optim::AlgorithmOptions& options, std::string_view id) {
  PlanJson j = PlanJson::object();
  visit_block(options, id, [&j](const auto& table, const auto& o) { write_fields(j, table, o); });
  return j;
}

PlanJson algorithm_options_json(const optim::AlgorithmOptions& options,
                                const std::vector<std::string>& algorithms) {
  PlanJson j = {{"population", options.population}};
  for (const auto& id : algorithms) {
    PlanJson block = PlanJson::object();
    const bool has_block = visit_block(
        options, id, [&block](const auto& table, const auto& o) { write_fields(block, table, o); });
    if (has_block) j[id] = std::move(block);
  }
  return j;
}

optim::AlgorithmOptions read_algorithm_options_json(const PlanJsonReader& r, const PlanJson& j,
                                                    const std::string& path, int format_version) {
  optim::AlgorithmOptions o;
  o.population = static_cast<int>(r.integer(j, "population", path));
  for (const auto& id : scenario::optimizer_ids()) {
    if (!j.contains(id)) continue;
    const std::string block_path = PlanJsonReader::join(path, id);
    const PlanJson& block = r.member(j, id, path);
    if (!block.is_object()) r.fail(block_path, "expected an object");
    visit_block(o, id, [&](const auto& table, auto& options) {
      read_fields(r, block, block_path, format_version, table, options);
    });
  }
  return o;
}

PlanJson ompl_settings_json(const scenario::OmplSettings& settings) {
  PlanJson j = PlanJson::object();
  write_fields(j, scenario::ompl_fields(), settings);
  return j;
}

scenario::OmplSettings read_ompl_settings_json(const PlanJsonReader& r, const PlanJson& j,
                                               const std::string& path) {
  scenario::OmplSettings s;
  if (!j.is_object()) r.fail(path, "expected an object");
  read_fields(r, j, path, 2, scenario::ompl_fields(), s);
  return s;
}

}  // namespace auvplan::results
