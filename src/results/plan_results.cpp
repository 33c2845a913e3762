// SPDX-License-Identifier: MIT
#include "results/plan_results.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/html.h"
#include "core/input_limits.h"
#include "core/text.h"
#include "peers/metrics.h"
#include "peers/peer_ids.h"
#include "results/algorithm_json.h"
#include "scenario/scenario.h"

namespace auvplan::results {
namespace {

using Json = PlanJson;
using planning::PlanStatus;

// ---- writing ------------------------------------------------------------------------------------

bool uses_ompl(const std::vector<std::string>& algorithms) {
  const auto& ids = scenario::ompl_planner_ids();
  return std::any_of(algorithms.begin(), algorithms.end(), [&ids](const std::string& id) {
    return std::find(ids.begin(), ids.end(), id) != ids.end();
  });
}

// JSON has no NaN or infinity; nlohmann would write null, which the reader then rejects.
double finite(double v) { return std::isfinite(v) ? v : 0.0; }

Json geo_json(const GeoPoint& p) {
  return {{"lon_deg", p.lon_deg}, {"lat_deg", p.lat_deg}, {"depth_m", p.depth_m}};
}
Json local_json(const LocalPoint& p) { return {{"x", p.x}, {"y", p.y}, {"z", p.z}}; }

// The vehicle limits and the contracting rule added after format version 2 are written only when
// set (read as their defaults when absent), so a plan that does not use them writes the file it
// always wrote.
bool has_vehicle_extras(const planning::VehicleLimits& v) {
  return v.max_pitch_deg != 0.0 || v.min_turn_radius_m != 0.0 || v.min_depth_m != 0.0 ||
         v.speed_m_s != 0.0;
}

Json path_options_json(const planning::PathOptions& o) {
  Json j = {
      {"route_points", o.route_points},
      {"cost",
       {{"length_weight", o.cost.length_weight},
        {"danger_weight", o.cost.danger_weight},
        {"collision_cost", o.cost.collision_cost},
        {"samples_per_segment", o.cost.samples_per_segment}}},
      {"vehicle",
       {{"min_clearance_m", o.vehicle.min_clearance_m}, {"max_depth_m", o.vehicle.max_depth_m}}},
      {"operators",
       {{"excluding", o.operators.excluding},
        {"contracting", o.operators.contracting},
        {"resistance", o.operators.resistance},
        {"contracting_sweeps", o.operators.contracting_sweeps}}}};
  if (has_vehicle_extras(o.vehicle)) {
    j["vehicle"]["max_pitch_deg"] = o.vehicle.max_pitch_deg;
    j["vehicle"]["min_turn_radius_m"] = o.vehicle.min_turn_radius_m;
    j["vehicle"]["min_depth_m"] = o.vehicle.min_depth_m;
    j["vehicle"]["speed_m_s"] = o.vehicle.speed_m_s;
  }
  if (o.operators.contracting_rule != planning::ContractingRule::kPairSum) {
    j["operators"]["contracting_rule"] =
        std::get<std::string>(planning::operator_fields().at("contracting_rule").get(o.operators));
  }
  return j;
}

Json endpoint_json(const planning::EndpointCheck& e) {
  return {{"valid", e.valid},
          {"x", e.local.x},
          {"y", e.local.y},
          {"z", e.local.z},
          {"clearance_m", finite(e.clearance_m)},
          {"reason", e.reason}};
}

Json check_json(const planning::PathCheck& c) {
  return {{"collision_free", c.collision_free},
          {"hits_seabed", c.hits_seabed},
          {"samples", c.samples},
          {"violating_samples", c.violating_samples},
          {"step", c.step},
          {"min_clearance_m", finite(c.min_clearance_m)},
          {"min_clearance_at", local_json(c.min_clearance_at)},
          {"min_clearance_along", c.min_clearance_along},
          {"mean_clearance_m", finite(c.mean_clearance_m)},
          {"max_depth_m", finite(c.max_depth_m)},
          {"min_depth_m", finite(c.min_depth_m)}};
}

// A limit's extreme; an infinite value (a trajectory that never turns) as null.
Json extreme_json(const planning::LimitExtreme& e) {
  return {{"value", std::isfinite(e.value) ? Json(e.value) : Json(nullptr)},
          {"along_km", e.along_km},
          {"at", local_json(e.at)},
          {"limited", e.limited},
          {"holds", e.holds}};
}

// The trajectory of a run shaped by vehicle limits; its samples are in the run's trajectory.csv.
Json trajectory_json(const planning::RunPlan& r, double speed_m_s) {
  const planning::Trajectory& t = r.trajectory;
  const planning::TrajectoryCheck& c = r.trajectory_check;
  Json j = {{"waypoints", t.waypoint_index},
            {"fillet_radius_m", t.fillet_radius_m},
            {"samples", t.samples.size()},
            {"length_km", t.length_km()}};
  if (speed_m_s > 0.0) j["duration_s"] = t.length_km() * 1000.0 / speed_m_s;
  j["check"] = {{"feasible", c.feasible},
                {"pitch_deg", extreme_json(c.pitch)},
                {"turn_radius_m", extreme_json(c.turn)},
                {"shallowest_depth_m", extreme_json(c.shallowest)},
                {"deepest_depth_m", extreme_json(c.deepest)},
                {"clearance_m", extreme_json(c.clearance)}};
  return j;
}

Json run_json(const planning::RunPlan& r, double speed_m_s) {
  const std::string folder = run_folder(r.algorithm, r.run);
  Json j = {{"algorithm", r.algorithm},
            {"run", r.run},
            {"seed", r.seed},
            {"status", planning::to_string(r.status)},
            {"folder", folder},
            {"cost",
             {{"total", r.cost.total},
              {"length", r.cost.length},
              {"danger", r.cost.danger},
              {"route_points_inside", r.cost.route_points_inside},
              {"evaluating_points_inside", r.cost.evaluating_points_inside}}},
            {"length_planning", r.length_planning},
            {"length_km", r.length_km},
            {"evaluations", r.evaluations},
            {"trace_points", r.trace.size()},
            {"check", check_json(r.check)}};
  if (r.trajectory.shaped) {
    j["cost"]["steep_segments"] = r.cost.steep_segments;
    j["cost"]["cramped_segments"] = r.cost.cramped_segments;
    j["trajectory"] = trajectory_json(r, speed_m_s);
  }
  return j;
}

Json summary_json(const planning::AlgorithmSummary& s) {
  return {{"algorithm", s.algorithm},
          {"runs", s.runs},
          {"feasible_runs", s.feasible_runs},
          {"success_rate", s.success_rate},
          {"best_cost", s.best_cost},
          {"median_cost", s.median_cost},
          {"worst_cost", s.worst_cost},
          {"mean_cost", s.mean_cost},
          {"best_run", s.best_run},
          {"best_length_km", s.best_length_km},
          {"median_length_km", s.median_length_km},
          {"median_min_clearance_m", finite(s.median_min_clearance_m)}};
}

// ---- reading ------------------------------------------------------------------------------------

GeoPoint read_geo(const PlanJsonReader& r, const Json& j, const std::string& path) {
  return {r.number(j, "lon_deg", path), r.number(j, "lat_deg", path), r.number(j, "depth_m", path)};
}
LocalPoint read_local(const PlanJsonReader& r, const Json& j, const std::string& path) {
  return {r.number(j, "x", path), r.number(j, "y", path), r.number(j, "z", path)};
}

planning::PathOptions read_path_options(const PlanJsonReader& r, const Json& j,
                                        const std::string& p) {
  planning::PathOptions o;
  o.route_points = static_cast<int>(r.integer(j, "route_points", p));
  const Json& c = r.member(j, "cost", p);
  const std::string cp = p + ".cost";
  o.cost.length_weight = r.number(c, "length_weight", cp);
  o.cost.danger_weight = r.number(c, "danger_weight", cp);
  o.cost.collision_cost = r.number(c, "collision_cost", cp);
  o.cost.samples_per_segment = static_cast<int>(r.integer(c, "samples_per_segment", cp));
  const Json& v = r.member(j, "vehicle", p);
  const std::string vp = p + ".vehicle";
  o.vehicle.min_clearance_m = r.number(v, "min_clearance_m", vp);
  o.vehicle.max_depth_m = r.number(v, "max_depth_m", vp);
  if (v.contains("max_pitch_deg")) {
    o.vehicle.max_pitch_deg = r.number(v, "max_pitch_deg", vp);
    o.vehicle.min_turn_radius_m = r.number(v, "min_turn_radius_m", vp);
    o.vehicle.min_depth_m = r.number(v, "min_depth_m", vp);
    o.vehicle.speed_m_s = r.number(v, "speed_m_s", vp);
  }
  const Json& op = r.member(j, "operators", p);
  const std::string opp = p + ".operators";
  o.operators.excluding = r.boolean(op, "excluding", opp);
  o.operators.contracting = r.boolean(op, "contracting", opp);
  o.operators.resistance = r.number(op, "resistance", opp);
  o.operators.contracting_sweeps = static_cast<int>(r.integer(op, "contracting_sweeps", opp));
  if (op.contains("contracting_rule")) {
    const std::string id = r.string(op, "contracting_rule", opp);
    const auto& field = planning::operator_fields().at("contracting_rule");
    if (std::find(field.choices.begin(), field.choices.end(), id) == field.choices.end()) {
      r.fail(opp + ".contracting_rule",
             fmt::format("unknown value '{}' (expected one of: pair_sum, midpoint_fraction)", id));
    }
    field.set(o.operators, id);
  }
  return o;
}

planning::LimitExtreme read_extreme(const PlanJsonReader& r, const Json& j, const std::string& p);
void read_trajectory_csv(const std::filesystem::path& file, planning::RunPlan& run);

// A run's "trajectory" (written when vehicle limits shaped it) and its trajectory.csv; call after
// its path.csv is read (the waypoints are indices into the route).
void read_trajectory(const PlanJsonReader& r, const Json& jr, const std::string& p,
                     const std::filesystem::path& folder, planning::RunPlan& run) {
  const std::string tp = p + ".trajectory";
  const Json& t = r.member(jr, "trajectory", p);
  planning::Trajectory& tr = run.trajectory;
  tr.shaped = true;
  const Json& wp = r.array(t, "waypoints", tp);
  for (std::size_t i = 0; i < wp.size(); ++i) {
    if (!wp[i].is_number_unsigned() || wp[i].get<std::size_t>() >= run.path.size()) {
      r.fail(fmt::format("{}.waypoints[{}]", tp, i),
             fmt::format("expected a route point index below {}", run.path.size()));
    }
    tr.waypoint_index.push_back(wp[i].get<std::size_t>());
    tr.waypoints.push_back(run.path[tr.waypoint_index.back()]);
  }
  const Json& fr = r.array(t, "fillet_radius_m", tp);
  for (std::size_t i = 0; i < fr.size(); ++i) {
    if (!fr[i].is_number())
      r.fail(fmt::format("{}.fillet_radius_m[{}]", tp, i), "expected a number");
    tr.fillet_radius_m.push_back(fr[i].get<double>());
  }
  tr.horizontal_compression = 0.0;  // set by the caller from the frame
  const Json& c = r.member(t, "check", tp);
  const std::string cp = tp + ".check";
  auto& tc = run.trajectory_check;
  tc.feasible = r.boolean(c, "feasible", cp);
  tc.pitch = read_extreme(r, r.member(c, "pitch_deg", cp), cp + ".pitch_deg");
  tc.turn = read_extreme(r, r.member(c, "turn_radius_m", cp), cp + ".turn_radius_m");
  tc.shallowest =
      read_extreme(r, r.member(c, "shallowest_depth_m", cp), cp + ".shallowest_depth_m");
  tc.deepest = read_extreme(r, r.member(c, "deepest_depth_m", cp), cp + ".deepest_depth_m");
  tc.clearance = read_extreme(r, r.member(c, "clearance_m", cp), cp + ".clearance_m");
  tc.path = run.check;
  const Json& cost = r.member(jr, "cost", p);
  run.cost.steep_segments = static_cast<int>(r.integer(cost, "steep_segments", p + ".cost"));
  run.cost.cramped_segments = static_cast<int>(r.integer(cost, "cramped_segments", p + ".cost"));
  read_trajectory_csv(folder / "trajectory.csv", run);
  const std::uint64_t samples = r.unsigned_integer(t, "samples", tp);
  if (samples != tr.samples.size()) {
    throw InputError(fmt::format("{}: error: expected {} samples (result.json), got {}",
                                 (folder / "trajectory.csv").string(), samples, tr.samples.size()));
  }
}

planning::LimitExtreme read_extreme(const PlanJsonReader& r, const Json& j, const std::string& p) {
  planning::LimitExtreme e;
  const Json& v = r.member(j, "value", p);
  if (v.is_null()) {
    e.value = std::numeric_limits<double>::infinity();
  } else {
    e.value = r.number(j, "value", p);
  }
  e.along_km = r.number(j, "along_km", p);
  e.at = read_local(r, r.member(j, "at", p), p + ".at");
  e.limited = r.boolean(j, "limited", p);
  e.holds = r.boolean(j, "holds", p);
  return e;
}

planning::PathCheck read_check(const PlanJsonReader& r, const Json& j, const std::string& p) {
  planning::PathCheck c;
  c.collision_free = r.boolean(j, "collision_free", p);
  c.hits_seabed = r.boolean(j, "hits_seabed", p);
  c.samples = r.unsigned_integer(j, "samples", p);
  c.violating_samples = r.unsigned_integer(j, "violating_samples", p);
  c.step = r.number(j, "step", p);
  c.min_clearance_m = r.number(j, "min_clearance_m", p);
  c.min_clearance_at = read_local(r, r.member(j, "min_clearance_at", p), p + ".min_clearance_at");
  c.min_clearance_along = r.number(j, "min_clearance_along", p);
  c.mean_clearance_m = r.number(j, "mean_clearance_m", p);
  c.max_depth_m = r.number(j, "max_depth_m", p);
  c.min_depth_m = r.number(j, "min_depth_m", p);
  return c;
}

planning::EndpointCheck read_endpoint(const PlanJsonReader& r, const Json& j,
                                      const std::string& p) {
  planning::EndpointCheck e;
  e.valid = r.boolean(j, "valid", p);
  e.local = read_local(r, j, p);
  e.clearance_m = r.number(j, "clearance_m", p);
  e.reason = r.string(j, "reason", p);
  return e;
}

template <typename T>
T parse_field(const std::filesystem::path& file, std::size_t line, const std::string& s) {
  T value{};
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size()) {
    throw InputError(fmt::format("{}:{}: error: expected a number, got {}", file.string(), line,
                                 quoted_excerpt(s)));
  }
  return value;
}

// The data rows of a CSV file with their line numbers, after checking its header and that every
// row has `columns` fields.
std::vector<csv::Record> read_csv(const std::filesystem::path& file, const std::string& header,
                                  std::size_t columns) {
  std::vector<csv::Record> rows;
  try {
    const std::string text = read_file(file);
    check_csv_size(text, file.string());
    rows = csv::parse(text);
  } catch (const csv::ParseError& e) {
    throw InputError(
        fmt::format("{}:{}:{}: error: {}", file.string(), e.line(), e.column(), e.what()));
  }
  if (rows.empty()) throw InputError(fmt::format("{}: error: the file is empty", file.string()));
  std::string got;
  for (const auto& f : rows[0].fields) got += (got.empty() ? "" : ",") + f;
  if (got != header) {
    throw InputError(fmt::format("{}:{}: error: expected the header '{}', got {}", file.string(),
                                 rows[0].line, header, quoted_excerpt(got)));
  }
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].fields.size() != columns) {
      throw InputError(fmt::format("{}:{}: error: expected {} fields, got {}", file.string(),
                                   rows[i].line, columns, rows[i].fields.size()));
    }
  }
  rows.erase(rows.begin());
  return rows;
}

constexpr const char* kPathHeader = "index,lon_deg,lat_deg,depth_m,x,y,z";
constexpr const char* kTrajectoryHeader =
    "lon_deg,lat_deg,depth_m,distance_km,heading_deg,pitch_deg,turn_radius_m,clearance_m,time_s,x,"
    "y,z";
constexpr const char* kTraceHeader = "evaluations,best_cost";

void read_path_csv(const std::filesystem::path& file, planning::RunPlan& run) {
  const auto rows = read_csv(file, kPathHeader, 7);
  run.path.clear();
  run.geo_path.clear();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& f = rows[i].fields;
    const std::size_t line = rows[i].line;
    if (parse_field<std::size_t>(file, line, f[0]) != i) {
      throw InputError(fmt::format("{}:{}: error: expected index {}, got {}", file.string(), line,
                                   i, quoted_excerpt(f[0])));
    }
    run.geo_path.push_back({parse_field<double>(file, line, f[1]),
                            parse_field<double>(file, line, f[2]),
                            parse_field<double>(file, line, f[3])});
    run.path.push_back({parse_field<double>(file, line, f[4]),
                        parse_field<double>(file, line, f[5]),
                        parse_field<double>(file, line, f[6])});
  }
  if (run.path.size() < 2) {
    throw InputError(fmt::format("{}: error: a path needs at least 2 points, got {}", file.string(),
                                 run.path.size()));
  }
}

void read_trajectory_csv(const std::filesystem::path& file, planning::RunPlan& run) {
  const auto rows = read_csv(file, kTrajectoryHeader, 12);
  auto& samples = run.trajectory.samples;
  samples.clear();
  for (const auto& row : rows) {
    const auto& f = row.fields;
    auto number = [&](std::size_t k) { return parse_field<double>(file, row.line, f[k]); };
    planning::TrajectorySample t;
    t.geo = {number(0), number(1), number(2)};
    t.along_km = number(3);
    t.heading_deg = number(4);
    t.pitch_deg = number(5);
    t.turn_radius_m = f[6] == "inf" ? std::numeric_limits<double>::infinity() : number(6);
    t.clearance_m = number(7);
    t.p = {number(9), number(10), number(11)};
    samples.push_back(t);
  }
  if (samples.size() < 2) {
    throw InputError(fmt::format("{}: error: a trajectory needs at least 2 samples, got {}",
                                 file.string(), samples.size()));
  }
}

void read_trace_csv(const std::filesystem::path& file, planning::RunPlan& run) {
  const auto rows = read_csv(file, kTraceHeader, 2);
  run.trace.clear();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& f = rows[i].fields;
    run.trace.push_back({parse_field<std::uint64_t>(file, rows[i].line, f[0]),
                         parse_field<double>(file, rows[i].line, f[1])});
  }
}

}  // namespace

std::string scenario_folder_name(const std::string& scenario_name) {
  std::string out;
  for (const char c : scenario_name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    out.push_back(ok ? c : '-');
  }
  // "." and ".." would leave the report folder; "index.html"-like names cannot clash with a folder.
  if (out.empty() || out == "." || out == "..") out = "scenario";
  if (out.size() > 100) {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a of the whole name: distinct names stay so
    for (const char c : scenario_name) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    out = fmt::format("{}-{:016x}", out.substr(0, 83), h);
  }
  return out;
}

std::string run_folder(const std::string& algorithm, int run) {
  return fmt::format("runs/{}-{:03d}", algorithm, run);
}

std::vector<std::pair<std::string, std::string>> algorithm_parameters_json(
    const PlanRecord& record) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& id : record.request.algorithms) {
    PlanJson p = PlanJson::object();
    if (peers::is_peer_planner(id)) {
      p = ompl_settings_json(record.ompl);
    } else {
      const PlanJson block = algorithm_block_json(record.request.algorithm_options, id);
      if (!block.empty()) p["population"] = record.request.algorithm_options.population;
      for (const auto& [k, v] : block.items()) p[k] = v;
    }
    out.emplace_back(id, p.dump());
  }
  return out;
}

std::string plan_result_json(const PlanRecord& record) {
  const auto& q = record.request;
  const auto& res = record.result;
  const auto& prov = record.provenance;
  Json j;
  j["format"] = "auvplan.plan";
  j["format_version"] = kPlanFormatVersion;
  j["tool"] = {
      {"name", "auvplan"}, {"version", prov.tool_version}, {"git_commit", prov.git_commit}};
  j["scenario"] = {{"name", prov.scenario_name},
                   {"file", prov.scenario_file},
                   {"sha256", prov.scenario_sha256},
                   {"resolved_yaml", prov.scenario_yaml}};
  j["status"] = planning::to_string(res.status);
  j["message"] = res.message;
  j["request"] = {{"start", geo_json(q.start)},
                  {"goal", geo_json(q.goal)},
                  {"algorithms", q.algorithms},
                  {"runs", q.runs},
                  {"seed", q.seed},
                  {"max_evaluations", q.max_evaluations},
                  {"use_improve", q.use_improve},
                  {"check_step", q.check_step},
                  {"path", path_options_json(q.path)},
                  {"algorithm_options", algorithm_options_json(q.algorithm_options, q.algorithms)}};
  if (uses_ompl(q.algorithms)) j["request"]["ompl"] = ompl_settings_json(record.ompl);
  j["frame"] = {{"horizontal_compression", res.horizontal_compression},
                {"projection", to_string(res.projection)},
                {"scale_error", res.scale_error},
                {"search_box",
                 {{"x_lo", res.box.x_lo},
                  {"x_hi", res.box.x_hi},
                  {"y_lo", res.box.y_lo},
                  {"y_hi", res.box.y_hi},
                  {"z_lo", res.box.z_lo},
                  {"z_hi", res.box.z_hi}}}};
  j["endpoints"] = {{"start", endpoint_json(res.start)}, {"goal", endpoint_json(res.goal)}};
  j["collision_cost"] = res.collision_cost;
  if (res.best) {
    j["best_run"] = *res.best;
  } else {
    j["best_run"] = nullptr;
  }
  Json summaries = Json::array();
  for (const auto& s : res.summaries) summaries.push_back(summary_json(s));
  j["summary"] = std::move(summaries);
  Json runs = Json::array();
  for (const auto& r : res.runs) runs.push_back(run_json(r, q.path.vehicle.speed_m_s));
  j["runs"] = std::move(runs);
  Json run_seconds = Json::array();
  for (const auto& r : res.runs) run_seconds.push_back(r.seconds);
  j["timing"] = {{"threads", q.threads},
                 {"threads_used", res.threads},
                 {"total_seconds", res.seconds},
                 {"run_seconds", run_seconds}};
  return j.dump(2) + "\n";
}

std::string path_csv(const planning::RunPlan& run) {
  std::string out = std::string(kPathHeader) + "\n";
  for (std::size_t i = 0; i < run.path.size(); ++i) {
    const GeoPoint& g = run.geo_path[i];
    const LocalPoint& p = run.path[i];
    out += fmt::format("{},{},{},{},{},{},{}\n", i, g.lon_deg, g.lat_deg, g.depth_m, p.x, p.y, p.z);
  }
  return out;
}

std::string trace_csv(const planning::RunPlan& run) {
  std::string out = std::string(kTraceHeader) + "\n";
  for (const auto& t : run.trace) out += fmt::format("{},{}\n", t.evaluations, t.best);
  return out;
}

std::string path_geojson(const planning::RunPlan& run) {
  auto position = [](const GeoPoint& g) {
    return Json::array({normalized_lon(g.lon_deg), g.lat_deg, -g.depth_m});
  };
  Json depths = Json::array();
  for (const auto& g : run.geo_path) depths.push_back(g.depth_m);
  // RFC 7946 section 3.1.9: a line across the antimeridian is cut there into a MultiLineString.
  const std::vector<std::vector<GeoPoint>> pieces = split_at_antimeridian(run.geo_path);
  Json lines = Json::array();
  for (const auto& piece : pieces) {
    Json coords = Json::array();
    for (const auto& g : piece) coords.push_back(position(g));
    lines.push_back(std::move(coords));
  }
  const Json geometry = pieces.size() == 1
                            ? Json{{"type", "LineString"}, {"coordinates", lines[0]}}
                            : Json{{"type", "MultiLineString"}, {"coordinates", lines}};
  auto point = [&position](const GeoPoint& g, const char* role) {
    return Json{{"type", "Feature"},
                {"geometry", {{"type", "Point"}, {"coordinates", position(g)}}},
                {"properties", {{"role", role}, {"depth_m", g.depth_m}}}};
  };
  Json line = {{"type", "Feature"},
               {"geometry", geometry},
               {"properties",
                {{"role", "path"},
                 {"algorithm", run.algorithm},
                 {"run", run.run},
                 {"status", planning::to_string(run.status)},
                 {"cost", run.cost.total},
                 {"length_km", run.length_km},
                 {"min_clearance_m", finite(run.check.min_clearance_m)},
                 {"depth_m", depths}}}};
  Json features = Json::array({line});
  if (!run.geo_path.empty()) {
    features.push_back(point(run.geo_path.front(), "start"));
    features.push_back(point(run.geo_path.back(), "goal"));
  }
  return Json{{"type", "FeatureCollection"}, {"features", features}}.dump(2) + "\n";
}

std::string trajectory_csv(const planning::RunPlan& run, double speed_m_s) {
  std::string out = std::string(kTrajectoryHeader) + "\n";
  for (const auto& t : run.trajectory.samples) {
    const std::string radius =
        std::isfinite(t.turn_radius_m) ? fmt::format("{}", t.turn_radius_m) : std::string("inf");
    const std::string time =
        speed_m_s > 0.0 ? fmt::format("{}", t.along_km * 1000.0 / speed_m_s) : "";
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", t.geo.lon_deg, t.geo.lat_deg,
                       t.geo.depth_m, t.along_km, t.heading_deg, t.pitch_deg, radius, t.clearance_m,
                       time, t.p.x, t.p.y, t.p.z);
  }
  return out;
}

std::string trajectory_kml(const planning::RunPlan& run, const std::string& name) {
  // KML coordinates are lon,lat,altitude with altitude in metres above sea level (altitudeMode
  // absolute): a depth is a negative altitude. Longitudes in [-180, 180], and a trajectory across
  // the antimeridian cut there into one LineString per side (as path.geojson, RFC 7946 3.1.9).
  auto coords = [](const GeoPoint& g) {
    return fmt::format("{},{},{}", normalized_lon(g.lon_deg), g.lat_deg, -g.depth_m);
  };
  std::vector<GeoPoint> track;
  track.reserve(run.trajectory.samples.size());
  for (const auto& t : run.trajectory.samples) track.push_back(t.geo);
  std::string lines;
  for (const auto& piece : split_at_antimeridian(track)) {
    std::string line;
    for (const auto& g : piece) line += coords(g) + "\n";
    lines += fmt::format(
        "      <LineString>\n        <altitudeMode>absolute</altitudeMode>\n"
        "        <coordinates>\n{}        </coordinates>\n      </LineString>\n",
        line);
  }
  auto placemark = [&](const std::string& label, const GeoPoint& g, const std::string& style) {
    return fmt::format(
        "    <Placemark><name>{}</name><styleUrl>#{}</styleUrl><Point><altitudeMode>absolute"
        "</altitudeMode><coordinates>{}</coordinates></Point></Placemark>\n",
        html_escape(label), style, coords(g));
  };
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n";
  out += fmt::format("  <name>{}</name>\n", html_escape(name));
  out += fmt::format(
      "  <description>{} run {}, {}: {:.3f} km; depths are negative altitudes (metres)"
      "</description>\n",
      html_escape(run.algorithm), run.run, planning::to_string(run.status),
      run.trajectory.length_km());
  out +=
      "  <Style id=\"trajectory\"><LineStyle><color>ff0000ff</color><width>3</width></LineStyle>"
      "</Style>\n"
      "  <Style id=\"start\"><IconStyle><color>ff000000</color></IconStyle></Style>\n"
      "  <Style id=\"goal\"><IconStyle><color>ff0000ff</color></IconStyle></Style>\n"
      "  <Style id=\"route\"><IconStyle><scale>0.5</scale></IconStyle></Style>\n";
  out += fmt::format(
      "  <Placemark>\n    <name>trajectory</name>\n    <styleUrl>#trajectory</styleUrl>\n"
      "    <MultiGeometry>\n{}    </MultiGeometry>\n  </Placemark>\n",
      lines);
  if (!run.geo_path.empty()) {
    out += placemark("start", run.geo_path.front(), "start");
    out += placemark("goal", run.geo_path.back(), "goal");
    out += "  <Folder>\n    <name>route points</name>\n";
    for (std::size_t i = 1; i + 1 < run.geo_path.size(); ++i) {
      out += placemark(fmt::format("P{}", i), run.geo_path[i], "route");
    }
    out += "  </Folder>\n";
  }
  out += "</Document>\n</kml>\n";
  return out;
}

std::string mission_plan(const planning::RunPlan& run, double speed_m_s) {
  // QGroundControl's plan file (fileType "Plan", version 1) for ArduSub: firmware ArduPilot
  // (MAV_AUTOPILOT_ARDUPILOTMEGA = 3), vehicle a submarine (MAV_TYPE_SUBMARINE = 12), and one
  // MAV_CMD_NAV_WAYPOINT (16) per waypoint in MAV_FRAME_GLOBAL_RELATIVE_ALT (3): altitude relative
  // to the home position at the surface, so a depth is a negative altitude, as ArduSub takes it.
  const auto& samples = run.trajectory.samples;
  Json items = Json::array();
  int jump = 1;
  for (const std::size_t i : planning::simplify_samples(run.trajectory, kMissionToleranceM)) {
    const GeoPoint& g = samples[i].geo;
    items.push_back(
        {{"AMSLAltAboveTerrain", nullptr},
         {"Altitude", -g.depth_m},
         {"AltitudeMode", 1},
         {"autoContinue", true},
         {"command", 16},
         {"doJumpId", jump++},
         {"frame", 3},
         {"params", {0, 0, 0, nullptr, g.lat_deg, normalized_lon(g.lon_deg), -g.depth_m}},
         {"type", "SimpleItem"}});
  }
  const GeoPoint home = samples.empty() ? GeoPoint{} : samples.front().geo;
  const double speed = speed_m_s > 0.0 ? speed_m_s : 1.0;
  Json plan = {
      {"fileType", "Plan"},
      {"geoFence", {{"circles", Json::array()}, {"polygons", Json::array()}, {"version", 2}}},
      {"groundStation", "QGroundControl"},
      {"mission",
       {{"cruiseSpeed", speed},
        {"firmwareType", 3},
        {"globalPlanAltitudeMode", 1},
        {"hoverSpeed", speed},
        {"items", items},
        {"plannedHomePosition", {home.lat_deg, normalized_lon(home.lon_deg), 0}},
        {"vehicleType", 12},
        {"version", 2}}},
      {"rallyPoints", {{"points", Json::array()}, {"version", 2}}},
      {"version", 1}};
  return plan.dump(2) + "\n";
}

std::string summary_csv(const planning::PlanResult& result) {
  std::string out =
      "algorithm,runs,feasible_runs,success_rate,best_cost,median_cost,worst_cost,mean_cost,"
      "best_run,best_length_km,median_length_km,median_min_clearance_m\n";
  for (const auto& s : result.summaries) {
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", csv::quote(s.algorithm), s.runs,
                       s.feasible_runs, s.success_rate, s.best_cost, s.median_cost, s.worst_cost,
                       s.mean_cost, s.best_run, s.best_length_km, s.median_length_km,
                       s.median_min_clearance_m);
  }
  return out;
}

void write_plan_results(const std::filesystem::path& dir, const PlanRecord& record) {
  const auto& res = record.result;
  // Content first, then files: nothing is written if building any of them throws.
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  const double speed = record.request.path.vehicle.speed_m_s;
  for (const auto& run : res.runs) {
    const std::filesystem::path folder = dir / run_folder(run.algorithm, run.run);
    files.emplace_back(folder / "path.csv", path_csv(run));
    files.emplace_back(folder / "path.geojson", path_geojson(run));
    files.emplace_back(folder / "trace.csv", trace_csv(run));
    // A shaped trajectory is not the route: keep it for every run (figures draw them all).
    if (run.trajectory.shaped)
      files.emplace_back(folder / "trajectory.csv", trajectory_csv(run, speed));
  }
  if (res.best) {
    const auto& best = res.runs.at(*res.best);
    files.emplace_back(dir / "path.csv", path_csv(best));
    files.emplace_back(dir / "path.geojson", path_geojson(best));
    files.emplace_back(dir / "trace.csv", trace_csv(best));
    files.emplace_back(dir / "trajectory.csv", trajectory_csv(best, speed));
    files.emplace_back(dir / "trajectory.kml",
                       trajectory_kml(best, record.provenance.scenario_name));
    files.emplace_back(dir / "mission.plan", mission_plan(best, speed));
    files.emplace_back(dir / "summary.csv", summary_csv(res));
    files.emplace_back(dir / "metrics.csv", peers::metrics_csv(res));
    files.emplace_back(dir / "metrics.md", peers::metrics_markdown(res));
  }
  // result.json last: a reader that finds it finds every file it names.
  files.emplace_back(dir / "result.json", plan_result_json(record));
  for (const auto& [path, text] : files) write_file_atomically(path, text);
}

PlanRecord load_plan_results(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "result.json";
  const Json j = read_json_file<Json>(file);
  const PlanJsonReader r(file);
  if (!j.is_object() || !j.contains("format") || j["format"] != "auvplan.plan") {
    r.fail("format", "expected \"auvplan.plan\" (not an auvplan plan result)");
  }
  const std::int64_t version = r.integer(j, "format_version", "");
  if (version < 1 || version > kPlanFormatVersion) {
    r.fail("format_version", fmt::format("expected 1 to {}, got {}", kPlanFormatVersion, version));
  }

  PlanRecord rec;
  rec.legacy_geography = version < 3;
  const Json& tool = r.member(j, "tool", "");
  rec.provenance.tool_version = r.string(tool, "version", "tool");
  rec.provenance.git_commit = r.string(tool, "git_commit", "tool");
  const Json& sc = r.member(j, "scenario", "");
  rec.provenance.scenario_name = r.string(sc, "name", "scenario");
  rec.provenance.scenario_file = r.string(sc, "file", "scenario");
  rec.provenance.scenario_sha256 = r.string(sc, "sha256", "scenario");
  rec.provenance.scenario_yaml = r.string(sc, "resolved_yaml", "scenario");

  auto& q = rec.request;
  const Json& req = r.member(j, "request", "");
  q.start = read_geo(r, r.member(req, "start", "request"), "request.start");
  q.goal = read_geo(r, r.member(req, "goal", "request"), "request.goal");
  q.algorithms.clear();
  const Json& algos = r.array(req, "algorithms", "request");
  for (std::size_t i = 0; i < algos.size(); ++i) {
    if (!algos[i].is_string())
      r.fail(fmt::format("request.algorithms[{}]", i), "expected a string");
    q.algorithms.push_back(algos[i].get<std::string>());
  }
  q.runs = static_cast<int>(r.integer(req, "runs", "request"));
  q.seed = r.unsigned_integer(req, "seed", "request");
  q.max_evaluations = r.unsigned_integer(req, "max_evaluations", "request");
  q.use_improve = r.boolean(req, "use_improve", "request");
  q.check_step = r.number(req, "check_step", "request");
  q.path = read_path_options(r, r.member(req, "path", "request"), "request.path");
  q.algorithm_options =
      read_algorithm_options_json(r, r.member(req, "algorithm_options", "request"),
                                  "request.algorithm_options", static_cast<int>(version));
  if (req.contains("ompl")) {
    rec.ompl = read_ompl_settings_json(r, req["ompl"], "request.ompl");
  } else if (version >= 2 && uses_ompl(q.algorithms)) {
    r.fail("request.ompl", "missing (the request runs OMPL planners)");
  }

  auto& res = rec.result;
  res.status = [&] {
    const std::string id = r.string(j, "status", "");
    try {
      return planning::plan_status_from_string(id);
    } catch (const std::invalid_argument& e) {
      r.fail("status", e.what());
    }
  }();
  res.message = r.string(j, "message", "");
  const Json& frame = r.member(j, "frame", "");
  res.horizontal_compression = r.number(frame, "horizontal_compression", "frame");
  res.projection = Projection::kEquirectangular;
  res.scale_error = 0.0;  // not recorded before version 3
  if (version >= 3) {
    const std::string projection = r.string(frame, "projection", "frame");
    if (projection == to_string(Projection::kAzimuthalEquidistant)) {
      res.projection = Projection::kAzimuthalEquidistant;
    } else if (projection != to_string(Projection::kEquirectangular)) {
      r.fail(
          "frame.projection",
          fmt::format("expected azimuthal_equidistant or equirectangular, got \"{}\"", projection));
    }
    res.scale_error = r.number(frame, "scale_error", "frame");
  }
  const Json& box = r.member(frame, "search_box", "frame");
  res.box = {r.number(box, "x_lo", "frame.search_box"), r.number(box, "x_hi", "frame.search_box"),
             r.number(box, "y_lo", "frame.search_box"), r.number(box, "y_hi", "frame.search_box"),
             r.number(box, "z_lo", "frame.search_box"), r.number(box, "z_hi", "frame.search_box")};
  const Json& ends = r.member(j, "endpoints", "");
  res.start = read_endpoint(r, r.member(ends, "start", "endpoints"), "endpoints.start");
  res.goal = read_endpoint(r, r.member(ends, "goal", "endpoints"), "endpoints.goal");
  res.collision_cost = r.number(j, "collision_cost", "");

  const Json& summaries = r.array(j, "summary", "");
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    const std::string p = fmt::format("summary[{}]", i);
    const Json& s = summaries[i];
    planning::AlgorithmSummary out;
    out.algorithm = r.string(s, "algorithm", p);
    out.runs = static_cast<int>(r.integer(s, "runs", p));
    out.feasible_runs = static_cast<int>(r.integer(s, "feasible_runs", p));
    out.success_rate = r.number(s, "success_rate", p);
    out.best_cost = r.number(s, "best_cost", p);
    out.median_cost = r.number(s, "median_cost", p);
    out.worst_cost = r.number(s, "worst_cost", p);
    out.mean_cost = r.number(s, "mean_cost", p);
    out.best_run = static_cast<int>(r.integer(s, "best_run", p));
    out.best_length_km = r.number(s, "best_length_km", p);
    out.median_length_km = r.number(s, "median_length_km", p);
    out.median_min_clearance_m = r.number(s, "median_min_clearance_m", p);
    res.summaries.push_back(std::move(out));
  }

  const Json& runs = r.array(j, "runs", "");
  const Json& timing = r.member(j, "timing", "");
  q.threads = static_cast<unsigned>(r.unsigned_integer(timing, "threads", "timing"));
  // Files written before threads_used was recorded only say what was asked for.
  res.threads = timing.contains("threads_used")
                    ? static_cast<unsigned>(r.unsigned_integer(timing, "threads_used", "timing"))
                    : q.threads;
  res.seconds = r.number(timing, "total_seconds", "timing");
  const Json& run_seconds = r.array(timing, "run_seconds", "timing");
  if (run_seconds.size() != runs.size()) {
    r.fail("timing.run_seconds", fmt::format("expected {} values (one per run), got {}",
                                             runs.size(), run_seconds.size()));
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string p = fmt::format("runs[{}]", i);
    const Json& jr = runs[i];
    planning::RunPlan run;
    run.algorithm = r.string(jr, "algorithm", p);
    run.run = static_cast<int>(r.integer(jr, "run", p));
    run.seed = r.unsigned_integer(jr, "seed", p);
    const std::string status = r.string(jr, "status", p);
    try {
      run.status = planning::plan_status_from_string(status);
    } catch (const std::invalid_argument& e) {
      r.fail(p + ".status", e.what());
    }
    const std::string folder = r.string(jr, "folder", p);
    if (folder != run_folder(run.algorithm, run.run)) {
      r.fail(p + ".folder", fmt::format("expected '{}', got {}", run_folder(run.algorithm, run.run),
                                        quoted_excerpt(folder)));
    }
    const Json& c = r.member(jr, "cost", p);
    const std::string cp = p + ".cost";
    run.cost.total = r.number(c, "total", cp);
    run.cost.length = r.number(c, "length", cp);
    run.cost.danger = r.number(c, "danger", cp);
    run.cost.route_points_inside = static_cast<int>(r.integer(c, "route_points_inside", cp));
    run.cost.evaluating_points_inside =
        static_cast<int>(r.integer(c, "evaluating_points_inside", cp));
    run.length_planning = r.number(jr, "length_planning", p);
    run.length_km = r.number(jr, "length_km", p);
    run.evaluations = r.unsigned_integer(jr, "evaluations", p);
    run.check = read_check(r, r.member(jr, "check", p), p + ".check");
    if (!run_seconds[i].is_number())
      r.fail(fmt::format("timing.run_seconds[{}]", i), "expected a number");
    run.seconds = run_seconds[i].get<double>();
    read_path_csv(dir / folder / "path.csv", run);
    read_trace_csv(dir / folder / "trace.csv", run);
    if (jr.contains("trajectory")) read_trajectory(r, jr, p, dir / folder, run);
    const std::uint64_t trace_points = r.unsigned_integer(jr, "trace_points", p);
    if (trace_points != run.trace.size()) {
      throw InputError(fmt::format("{}: error: expected {} trace points (result.json), got {}",
                                   (dir / folder / "trace.csv").string(), trace_points,
                                   run.trace.size()));
    }
    run.trajectory.horizontal_compression = res.horizontal_compression;
    res.runs.push_back(std::move(run));
  }
  // Not stored (timing is kept apart from the deterministic summary): recomputed from the runs.
  for (auto& s : res.summaries) {
    double total = 0.0;
    for (const auto& run : res.runs) total += run.algorithm == s.algorithm ? run.seconds : 0.0;
    s.mean_seconds = s.runs > 0 ? total / s.runs : 0.0;
  }
  const Json& best = r.member(j, "best_run", "");
  if (!best.is_null()) {
    if (!best.is_number_unsigned() || best.get<std::size_t>() >= res.runs.size()) {
      r.fail("best_run",
             fmt::format("expected a run index below {}, got {}", res.runs.size(), best.dump()));
    }
    res.best = best.get<std::size_t>();
  }
  return rec;
}

}  // namespace auvplan::results
