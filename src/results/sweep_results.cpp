// SPDX-License-Identifier: MIT
#include "results/sweep_results.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/sha256.h"
#include "results/algorithm_json.h"
#include "results/plan_results.h"

namespace auvplan::results {
namespace {

using Json = PlanJson;

constexpr const char* kManifestFormat = "auvplan.sweep";
constexpr const char* kJobFormat = "auvplan.sweep-job";

Json parse_json_file(const std::filesystem::path& file) {
  const std::string text = read_file(file);
  try {
    return Json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(fmt::format("{}: error: not valid JSON: {}", file.string(), e.what()));
  }
}

void check_format(const PlanJsonReader& r, const Json& j, const char* format) {
  if (!j.is_object() || !j.contains("format") || j["format"] != format) {
    r.fail("format", fmt::format("expected \"{}\"", format));
  }
  const std::int64_t version = r.integer(j, "format_version", "");
  if (version != kSweepFormatVersion) {
    r.fail("format_version", fmt::format("expected {}, got {}", kSweepFormatVersion, version));
  }
}

// A double as its shortest round-trip text ("inf" for infinity).
std::string number(double v) { return fmt::format("{}", v); }

double parse_number(const std::string& text, const std::string& where) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) {
    throw InputError(fmt::format("{}: expected a number, got '{}'", where, text));
  }
  return v;
}

}  // namespace

std::map<std::string, ReferenceLength> load_reference_lengths(const std::filesystem::path& file) {
  const std::string text = read_file(file);
  std::vector<csv::Record> records;
  try {
    records = csv::parse(text);
  } catch (const csv::ParseError& e) {
    throw InputError(
        fmt::format("{}:{}:{}: error: {}", file.string(), e.line(), e.column(), e.what()));
  }
  const std::vector<std::string> header = {"scenario", "best_known_km", "found_by"};
  if (records.empty() || records.front().fields != header) {
    throw InputError(fmt::format("{}:1: error: expected the header scenario,best_known_km,found_by",
                                 file.string()));
  }
  std::map<std::string, ReferenceLength> out;
  for (std::size_t i = 1; i < records.size(); ++i) {
    const csv::Record& rec = records[i];
    const std::string at = fmt::format("{}:{}: error", file.string(), rec.line);
    if (rec.fields.size() != 3) {
      throw InputError(fmt::format("{}: expected 3 fields, got {}", at, rec.fields.size()));
    }
    const double km = parse_number(rec.fields[1], at + ": best_known_km");
    if (!(km > 0.0) || !std::isfinite(km)) {
      throw InputError(
          fmt::format("{}: best_known_km: expected a number > 0, got {}", at, rec.fields[1]));
    }
    if (!out.emplace(rec.fields[0], ReferenceLength{km, rec.fields[2]}).second) {
      throw InputError(fmt::format("{}: scenario '{}' is listed twice", at, rec.fields[0]));
    }
  }
  return out;
}

std::size_t SweepManifest::job_count() const {
  return scenarios.size() * algorithms.size() * static_cast<std::size_t>(std::max(runs, 0));
}

std::string SweepManifest::sweep_id() const {
  std::string text = fmt::format("auvplan sweep {}\ntool {} {}\nruns {}\n", kSweepFormatVersion,
                                 tool_version, git_commit, runs);
  for (const auto& a : algorithms) text += fmt::format("algorithm {}\n", a);
  for (const auto& s : scenarios) {
    text += fmt::format("scenario {} {} {}\n", s.name, s.settings_sha256, number(s.best_known_km));
  }
  return sha256_hex(text);
}

std::vector<SweepJobRef> sweep_jobs(const SweepManifest& m) {
  std::vector<SweepJobRef> jobs;
  jobs.reserve(m.job_count());
  for (std::size_t s = 0; s < m.scenarios.size(); ++s) {
    for (std::size_t a = 0; a < m.algorithms.size(); ++a) {
      for (int r = 0; r < m.runs; ++r) jobs.push_back({s, a, r, jobs.size()});
    }
  }
  return jobs;
}

std::vector<SweepJobRef> shard_jobs(const SweepManifest& m, int index, int count) {
  if (count < 1 || index < 1 || index > count) {
    throw std::invalid_argument(
        fmt::format("shard must be K/N with 1 <= K <= N, got {}/{}", index, count));
  }
  std::vector<SweepJobRef> out;
  for (const SweepJobRef& j : sweep_jobs(m)) {
    if (j.number % static_cast<std::size_t>(count) == static_cast<std::size_t>(index - 1)) {
      out.push_back(j);
    }
  }
  return out;
}

std::string sweep_job_file(const std::string& scenario, const std::string& algorithm, int run) {
  return fmt::format("jobs/{}/{}-{:03}.json", scenario_folder_name(scenario), algorithm, run);
}

std::string sweep_job_json(const SweepJobResult& job, const std::string& sweep_id) {
  Json path = Json::array();
  for (const GeoPoint& p : job.path) path.push_back({p.lon_deg, p.lat_deg, p.depth_m});
  // JSON has no infinity; every value here is finite for a run that ran.
  auto finite = [](double v) { return std::isfinite(v) ? v : 0.0; };
  const Json j = {{"format", kJobFormat},
                  {"format_version", kSweepFormatVersion},
                  {"sweep_id", sweep_id},
                  {"scenario", job.scenario},
                  {"algorithm", job.algorithm},
                  {"run", job.run},
                  {"seed", job.seed},
                  {"status", std::string(planning::to_string(job.status))},
                  {"length_km", finite(job.length_km)},
                  {"length_planning_m", finite(job.length_planning_m)},
                  {"cost", finite(job.cost)},
                  {"min_clearance_m", finite(job.min_clearance_m)},
                  {"mean_clearance_m", finite(job.mean_clearance_m)},
                  {"turning_rad", finite(job.turning_rad)},
                  {"evaluations", job.evaluations},
                  {"path", path},
                  {"timing",
                   {{"plan_seconds", job.plan_seconds},
                    {"job_seconds", job.job_seconds},
                    {"host", job.host},
                    {"shard", job.shard}}}};
  return j.dump(2) + "\n";
}

SweepJobResult load_sweep_job(const std::filesystem::path& file, const std::string& sweep_id) {
  const Json j = parse_json_file(file);
  const PlanJsonReader r(file);
  check_format(r, j, kJobFormat);
  const std::string id = r.string(j, "sweep_id", "");
  if (id != sweep_id) {
    r.fail("sweep_id", fmt::format("expected {} (this sweep), got {}", sweep_id, id));
  }
  SweepJobResult out;
  out.scenario = r.string(j, "scenario", "");
  out.algorithm = r.string(j, "algorithm", "");
  out.run = static_cast<int>(r.integer(j, "run", ""));
  out.seed = r.unsigned_integer(j, "seed", "");
  try {
    out.status = planning::plan_status_from_string(r.string(j, "status", ""));
  } catch (const std::invalid_argument& e) {
    r.fail("status", e.what());
  }
  out.length_km = r.number(j, "length_km", "");
  out.length_planning_m = r.number(j, "length_planning_m", "");
  out.cost = r.number(j, "cost", "");
  out.min_clearance_m = r.number(j, "min_clearance_m", "");
  out.mean_clearance_m = r.number(j, "mean_clearance_m", "");
  out.turning_rad = r.number(j, "turning_rad", "");
  out.evaluations = r.unsigned_integer(j, "evaluations", "");
  const Json& path = r.array(j, "path", "");
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Json& p = path[i];
    if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
        !p[2].is_number()) {
      r.fail(fmt::format("path[{}]", i), "expected [lon_deg, lat_deg, depth_m]");
    }
    out.path.push_back({p[0].get<double>(), p[1].get<double>(), p[2].get<double>()});
  }
  const Json& t = r.member(j, "timing", "");
  out.plan_seconds = r.number(t, "plan_seconds", "timing");
  out.job_seconds = r.number(t, "job_seconds", "timing");
  out.host = r.string(t, "host", "timing");
  out.shard = r.string(t, "shard", "timing");
  return out;
}

std::string sweep_manifest_json(const SweepManifest& m) {
  Json scenarios = Json::array();
  for (const auto& s : m.scenarios) {
    scenarios.push_back({{"name", s.name},
                         {"file", s.file},
                         {"file_sha256", s.file_sha256},
                         {"settings_sha256", s.settings_sha256},
                         {"description", s.description},
                         {"straight_km", s.straight_km},
                         {"best_known_km", s.best_known_km},
                         {"best_known_by", s.best_known_by},
                         {"resolved_yaml", s.resolved_yaml}});
  }
  const Json j = {{"format", kManifestFormat},
                  {"format_version", kSweepFormatVersion},
                  {"sweep_id", m.sweep_id()},
                  {"tool", {{"version", m.tool_version}, {"git_commit", m.git_commit}}},
                  {"algorithms", m.algorithms},
                  {"runs", m.runs},
                  {"jobs", m.job_count()},
                  {"shard", {{"index", m.shard_index}, {"count", m.shard_count}}},
                  {"scenarios", scenarios}};
  return j.dump(2) + "\n";
}

SweepManifest load_sweep_manifest(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "sweep.json";
  const Json j = parse_json_file(file);
  const PlanJsonReader r(file);
  check_format(r, j, kManifestFormat);
  SweepManifest m;
  const Json& tool = r.member(j, "tool", "");
  m.tool_version = r.string(tool, "version", "tool");
  m.git_commit = r.string(tool, "git_commit", "tool");
  const Json& algos = r.array(j, "algorithms", "");
  for (std::size_t i = 0; i < algos.size(); ++i) {
    if (!algos[i].is_string()) r.fail(fmt::format("algorithms[{}]", i), "expected a string");
    m.algorithms.push_back(algos[i].get<std::string>());
  }
  m.runs = static_cast<int>(r.integer(j, "runs", ""));
  if (m.runs < 1) r.fail("runs", fmt::format("expected an integer >= 1, got {}", m.runs));
  const Json& shard = r.member(j, "shard", "");
  m.shard_index = static_cast<int>(r.integer(shard, "index", "shard"));
  m.shard_count = static_cast<int>(r.integer(shard, "count", "shard"));
  if (m.shard_count < 1 || m.shard_index < 1 || m.shard_index > m.shard_count) {
    r.fail("shard",
           fmt::format("expected 1 <= index <= count, got {}/{}", m.shard_index, m.shard_count));
  }
  const Json& scenarios = r.array(j, "scenarios", "");
  std::set<std::string> names;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const std::string p = fmt::format("scenarios[{}]", i);
    const Json& js = scenarios[i];
    SweepScenario s;
    s.name = r.string(js, "name", p);
    if (!names.insert(s.name).second) r.fail(p + ".name", fmt::format("'{}' twice", s.name));
    s.file = r.string(js, "file", p);
    s.file_sha256 = r.string(js, "file_sha256", p);
    s.settings_sha256 = r.string(js, "settings_sha256", p);
    s.description = r.string(js, "description", p);
    s.straight_km = r.number(js, "straight_km", p);
    s.best_known_km = r.number(js, "best_known_km", p);
    s.best_known_by = r.string(js, "best_known_by", p);
    s.resolved_yaml = r.string(js, "resolved_yaml", p);
    m.scenarios.push_back(std::move(s));
  }
  const std::string id = r.string(j, "sweep_id", "");
  if (id != m.sweep_id()) {
    r.fail("sweep_id", fmt::format("does not match the manifest's content (expected {}, got {})",
                                   m.sweep_id(), id));
  }
  return m;
}

std::string sweep_runs_csv(const std::vector<SweepJobResult>& jobs,
                           const std::map<std::string, double>& reference_km) {
  std::string out =
      "scenario,algorithm,run,seed,status,length_km,excess_pct,cost,min_clearance_m,"
      "mean_clearance_m,turning_rad,evaluations\n";
  for (const auto& j : jobs) {
    const auto ref = reference_km.find(j.scenario);
    std::string excess;
    if (j.status != planning::PlanStatus::kFeasible) {
      excess = "inf";
    } else if (ref != reference_km.end() && ref->second > 0.0) {
      excess = number(100.0 * (j.length_km / ref->second - 1.0));
    }
    out += csv::row({j.scenario, j.algorithm, std::to_string(j.run), std::to_string(j.seed),
                     planning::to_string(j.status), number(j.length_km), excess, number(j.cost),
                     number(j.min_clearance_m), number(j.mean_clearance_m), number(j.turning_rad),
                     std::to_string(j.evaluations)});
  }
  return out;
}

std::string sweep_timings_csv(const std::vector<SweepJobResult>& jobs) {
  std::string out = "scenario,algorithm,run,plan_seconds,job_seconds,host,shard\n";
  for (const auto& j : jobs) {
    out += csv::row({j.scenario, j.algorithm, std::to_string(j.run),
                     fmt::format("{:.6f}", j.plan_seconds), fmt::format("{:.6f}", j.job_seconds),
                     j.host, j.shard});
  }
  return out;
}

}  // namespace auvplan::results
