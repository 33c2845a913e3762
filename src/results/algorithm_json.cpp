// SPDX-License-Identifier: MIT
#include "results/algorithm_json.h"

#include <fmt/format.h>

#include <type_traits>

#include "core/error.h"
#include "core/text.h"
#include "scenario/option_spellings.h"

namespace auvplan::results {
namespace {

// One list of fields per options struct, walked by the writer and by the reader alike, so the two
// cannot drift apart. `since` is the result.json format version that first recorded the field.
template <typename Options, typename Visit>
void amfa_fields(Options& o, Visit&& visit) {
  visit("beta0", o.beta0, 1);
  visit("gamma_begin", o.gamma_begin, 1);
  visit("gamma_end", o.gamma_end, 1);
  visit("alpha_begin", o.alpha_begin, 1);
  visit("alpha_end", o.alpha_end, 1);
  visit("step", o.step, 1);
  visit("attraction", o.attraction, 1);
  visit("distance", o.distance, 1);
  visit("autonomous_flight", o.autonomous_flight, 1);
  visit("brightest", o.brightest, 1);
  visit("evaluation", o.evaluation, 1);
  visit("repair", o.repair, 2);
}

template <typename Options, typename Visit>
void fa_fields(Options& o, Visit&& visit) {
  visit("beta0", o.beta0, 1);
  visit("gamma", o.gamma, 1);
  visit("alpha", o.alpha, 1);
  visit("distance", o.distance, 1);
  visit("evaluation", o.evaluation, 1);
}

template <typename Options, typename Visit>
void pso_fields(Options& o, Visit&& visit) {
  visit("inertia", o.inertia, 1);
  visit("cognitive", o.cognitive, 1);
  visit("social", o.social, 1);
  visit("max_velocity_fraction", o.max_velocity_fraction, 1);
  visit("velocity_limit", o.velocity_limit, 2);
  visit("repair", o.repair, 2);
}

template <typename Options, typename Visit>
void ga_fields(Options& o, Visit&& visit) {
  visit("bits_per_variable", o.bits_per_variable, 1);
  visit("crossover_rate", o.crossover_rate, 1);
  visit("mutation_rate", o.mutation_rate, 1);
  visit("mutation", o.mutation, 2);
  visit("elitism", o.elitism, 1);
  visit("fitness", o.fitness, 1);
}

template <typename Settings, typename Visit>
void ompl_fields(Settings& o, Visit&& visit) {
  visit("time_limit_s", o.time_limit_s, 2);
  visit("match_time_of", o.match_time_of, 2);
  visit("max_states_checked", o.max_states_checked, 2);
  visit("simplify", o.simplify, 2);
  visit("simplify_share", o.simplify_share, 2);
  visit("motion_step_m", o.motion_step_m, 2);
  visit("safety_margin_m", o.safety_margin_m, 2);
  visit("range_m", o.range_m, 2);
}

/// Calls fields(options-of-id, visit) for an optimizer id; false for any other id.
template <typename AllOptions, typename Visit>
bool visit_block(AllOptions& o, std::string_view id, Visit&& visit) {
  if (id == "amfa") {
    amfa_fields(o.amfa, visit);
  } else if (id == "fa") {
    fa_fields(o.fa, visit);
  } else if (id == "pso") {
    pso_fields(o.pso, visit);
  } else if (id == "ga") {
    ga_fields(o.ga, visit);
  } else {
    return false;
  }
  return true;
}

// Writes each field into an object, enumerations by their scenario spelling.
struct Writer {
  PlanJson& j;
  template <typename T>
  void operator()(const char* key, const T& value, int /*since*/) const {
    if constexpr (std::is_enum_v<T>) {
      j[key] = scenario::option_name(value);
    } else {
      j[key] = value;
    }
  }
};

// Reads each field from an object; a field newer than the file's format keeps its default.
struct Reader {
  const PlanJsonReader& r;
  const PlanJson& j;
  const std::string& path;
  int format_version;
  template <typename T>
  void operator()(const char* key, T& value, int since) const {
    if (since > format_version && !(j.is_object() && j.contains(key))) return;
    if constexpr (std::is_enum_v<T>) {
      const std::string id = r.string(j, key, path);
      const auto parsed = scenario::parse_option<T>(id);
      if (!parsed) {
        std::string valid;
        for (const auto& entry : scenario::option_spellings<T>()) {
          valid += (valid.empty() ? "" : ", ") + entry.first;
        }
        r.fail(PlanJsonReader::join(path, key),
               fmt::format("unknown value {} (expected one of: {})", quoted_excerpt(id), valid));
      }
      value = *parsed;
    } else if constexpr (std::is_same_v<T, bool>) {
      value = r.boolean(j, key, path);
    } else if constexpr (std::is_same_v<T, std::string>) {
      value = r.string(j, key, path);
    } else if constexpr (std::is_same_v<T, std::uint64_t>) {
      value = r.unsigned_integer(j, key, path);
    } else if constexpr (std::is_same_v<T, int>) {
      value = static_cast<int>(r.integer(j, key, path));
    } else {
      static_assert(std::is_same_v<T, double>);
      value = r.number(j, key, path);
    }
  }
};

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
  if (!v.is_number_integer()) fail(join(path, key), "expected an integer, got " + excerpt(v.dump()));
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
  visit_block(options, id, Writer{j});
  return j;
}

PlanJson algorithm_options_json(const optim::AlgorithmOptions& options,
                                const std::vector<std::string>& algorithms) {
  PlanJson j = {{"population", options.population}};
  for (const auto& id : algorithms) {
    PlanJson block = PlanJson::object();
    if (visit_block(options, id, Writer{block})) j[id] = std::move(block);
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
    visit_block(o, id, Reader{r, block, block_path, format_version});
  }
  return o;
}

PlanJson ompl_settings_json(const scenario::OmplSettings& settings) {
  PlanJson j = PlanJson::object();
  ompl_fields(settings, Writer{j});
  return j;
}

scenario::OmplSettings read_ompl_settings_json(const PlanJsonReader& r, const PlanJson& j,
                                               const std::string& path) {
  scenario::OmplSettings s;
  if (!j.is_object()) r.fail(path, "expected an object");
  ompl_fields(s, Reader{r, j, path, 2});
  return s;
}

}  // namespace auvplan::results
