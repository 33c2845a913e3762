// SPDX-License-Identifier: MIT
#include "report/page_content.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <variant>

#include "core/geo_format.h"
#include "optim/optimizer.h"
#include "peers/metrics.h"
#include "peers/peer_ids.h"
#include "results/bench_results.h"

namespace auvplan::report {
namespace {

PageCell text(std::string t) { return {.text = std::move(t)}; }
PageCell num(std::string t) { return {.text = std::move(t), .numeric = true}; }
PageCell head(std::string t, int colspan = 1, int rowspan = 1) {
  return {.text = std::move(t), .rowspan = rowspan, .colspan = colspan, .header = true};
}

std::string on_off(bool b) { return b ? "on" : "off"; }

// Fixed decimals (4: 11 m), so 157.35°W stays 157.3500°W at any magnitude.
std::string lon_text(double lon) { return format_lon(lon, 4); }
std::string lat_text(double lat) { return format_lat(lat, 4); }
std::string point_text(const GeoPoint& p) {
  return fmt::format("{}, {}, {} m deep", lon_text(p.lon_deg), lat_text(p.lat_deg),
                     format_m(p.depth_m));
}

// The run shown as "the result": the overall best (feasible first), when there is one.
const planning::RunPlan* best_run(const ScenarioReport& s) {
  const auto& res = s.record.result;
  if (!res.best || *res.best >= res.runs.size()) return nullptr;
  return &res.runs[*res.best];
}

std::string bathymetry_text(const terrain::BathymetrySource& b) {
  if (std::holds_alternative<terrain::Etopo5Source>(b))
    return "ETOPO5, 5′ global relief (NOAA NGDC 1988)";
  if (const auto* g = std::get_if<terrain::GridFileSource>(&b)) {
    return g->variable.empty()
               ? g->path.filename().string()
               : fmt::format("{} (variable {})", g->path.filename().string(), g->variable);
  }
  const auto& syn = std::get<terrain::SyntheticSource>(b);
  const std::size_t features = syn.features.size() + static_cast<std::size_t>(syn.random_seamounts);
  return fmt::format("synthetic (seed {}, base depth {} m, {} feature{}, {} × {} nodes)", syn.seed,
                     format_m(syn.base_depth_m), features, features == 1 ? "" : "s", syn.resolution,
                     syn.resolution);
}

std::string options_text(const results::BenchAlgorithmInfo& a) {
  std::string out;
  for (const auto& [k, v] : a.options) {
    if (!out.empty()) out += ", ";
    out += k + " = " + parameter_text(k, v);
  }
  return out;
}

// The run of `algorithm` numbered `run` (a summary's best_run), or nullptr.
const planning::RunPlan* find_run(const ScenarioReport& s, const std::string& algorithm, int run) {
  for (const auto& r : s.record.result.runs) {
    if (r.algorithm == algorithm && r.run == run) return &r;
  }
  return nullptr;
}

double required_clearance(const ScenarioReport& s) {
  return s.record.request.path.vehicle.min_clearance_m;
}

// Marks the best cells of one row: the smallest (or, for counts, the largest non-zero) values.
void mark_best(std::vector<PageCell>& row, const std::vector<std::size_t>& cols,
               const std::vector<double>& values, bool larger_is_better) {
  if (values.empty()) return;
  double best = values[0];
  for (const double v : values) {
    if (std::isnan(v)) continue;
    best = larger_is_better ? std::max(best, v) : std::min(best, v);
  }
  if (larger_is_better && !(best > 0.0)) return;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (values[i] == best) row[cols[i]].best = true;
  }
}

}  // namespace

std::string thousands(std::uint64_t v) {
  std::string digits = std::to_string(v), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

std::string format_cost(double v) { return fmt::format("{:.6g}", v); }
std::string format_km(double v) { return fmt::format("{:.3f}", v); }
std::string format_m(double v) { return fmt::format("{:.1f}", v); }

std::string format_clearance(double clearance_m, double required_m) {
  for (int decimals = 1; decimals < 6; ++decimals) {
    std::string text = fmt::format("{:.{}f}", clearance_m, decimals);
    if ((std::stod(text) < required_m) == (clearance_m < required_m)) return text;
  }
  // Closer than a micrometre: round away from the limit, so the side still shows.
  const double scaled = clearance_m * 1e6;
  return fmt::format("{:.6f}",
                     (clearance_m < required_m ? std::floor(scaled) : std::ceil(scaled)) / 1e6);
}

std::string format_seconds(double seconds) {
  if (seconds < 1e-3) return fmt::format("{:.0f} µs", seconds * 1e6);
  if (seconds < 1.0) return fmt::format("{:.1f} ms", seconds * 1e3);
  return fmt::format("{:.3f} s", seconds);
}

std::string parameter_text(const std::string& name, const std::string& value) {
  if (name == "mutation_rate") {
    try {
      if (std::stod(value) == 0.0) return "1/n (n = the dimension)";
    } catch (const std::exception&) {
      // not a number: shown as written
    }
  }
  return value;
}

std::pair<std::string, std::string> status_badge(planning::PlanStatus status) {
  switch (status) {
    case planning::PlanStatus::kFeasible:
      return {"feasible", "ok"};
    case planning::PlanStatus::kInfeasible:
      return {"infeasible", "bad"};
    case planning::PlanStatus::kInvalidStart:
      return {"invalid start", "bad"};
    case planning::PlanStatus::kInvalidGoal:
      return {"invalid goal", "bad"};
  }
  return {"?", "bad"};
}

PageTable summary_table(const ReportModel& model) {
  PageTable t;
  t.id = "summary-table";
  t.head.push_back({head("Scenario"), head("Status"), head("Algorithms × runs"),
                    head("Best cost E"), head("Length (planning m)"), head("Length (km)"),
                    head("Min clearance (m)"), head("Feasible runs")});
  for (const auto& s : model.scenarios) {
    const auto& res = s.record.result;
    const auto [status, css] = status_badge(res.status);
    std::vector<PageCell> row;
    row.push_back({.text = s.title, .href = "#sc-" + s.id});
    row.push_back({.text = status, .css = css});
    row.push_back(
        text(fmt::format("{} × {}", s.record.request.algorithms.size(), s.record.request.runs)));
    if (const auto* b = best_run(s)) {
      row.push_back(num(format_cost(b->cost.total)));
      row.push_back(num(format_cost(b->length_planning)));
      row.push_back(num(format_km(b->length_km)));
      row.push_back(num(format_clearance(b->check.min_clearance_m, required_clearance(s))));
      int feasible = 0;
      for (const auto& r : res.runs)
        feasible += r.status == planning::PlanStatus::kFeasible ? 1 : 0;
      row.push_back(num(fmt::format("{} / {}", feasible, res.runs.size())));
    } else {
      for (int i = 0; i < 5; ++i) row.push_back(num("—"));
    }
    t.body.push_back(std::move(row));
  }
  return t;
}

PageTable paper_table(const BenchReport& bench, const std::string& range) {
  const bool small = range == "small";
  PageTable t;
  t.id = small ? "table2-data" : "table4-data";
  const auto& algs = bench.summary.algorithms;
  std::vector<PageCell> h1 = {head("Function", 1, 2), head("Term", 1, 2)}, h2;
  for (const auto& a : algs) {
    const bool in_paper = a.label == a.id;
    h1.push_back(head(a.name, in_paper ? 2 : 1));
    h2.push_back(head("ours"));
    if (in_paper) h2.push_back({.text = "paper", .header = true, .paper = true});
  }
  t.head = {h1, h2};
  struct Term {
    const char* title;
    bool larger_is_better;
  };
  const Term terms[] = {
      {"Best", false}, {"Mean", false}, {"STD", false}, {"\"0\" times", true}, {"< 1e-8", true}};
  for (const auto& fn : bench_functions(bench)) {
    const results::BenchTableRow* any = nullptr;
    for (const auto& a : algs) any = any ? any : find_table_row(bench, range, fn, a.label);
    if (!any) continue;
    for (int ti = 0; ti < 5; ++ti) {
      std::vector<PageCell> row;
      if (ti == 0) {
        row.push_back(head(
            fmt::format("{} [{}, {}]", function_display_name(fn), any->lower, any->upper), 1, 5));
      }
      row.push_back(head(terms[ti].title));
      std::vector<std::size_t> cols;
      std::vector<double> values;
      for (const auto& a : algs) {
        const results::BenchTableRow* r = find_table_row(bench, range, fn, a.label);
        std::string ours = "—", paper = "—";
        double v = std::nan("");
        if (r) {
          switch (ti) {
            case 0:
              v = r->best;
              ours = results::format_table_value(v);
              paper = r->paper_best;
              break;
            case 1:
              v = r->mean;
              ours = results::format_table_value(v);
              paper = r->paper_mean;
              break;
            case 2:
              v = r->std;
              ours = results::format_table_value(v);
              paper = r->paper_std;
              break;
            case 3:
              v = r->exact_zeros;
              ours = std::to_string(r->exact_zeros);
              paper = r->paper_zero_runs;
              break;
            default:
              v = r->below_threshold;
              ours = std::to_string(r->below_threshold);
              paper = "—";
              break;
          }
        }
        cols.push_back(row.size());
        values.push_back(v);
        row.push_back(num(ours));
        if (a.label == a.id) {
          PageCell p = num(paper.empty() ? "—" : paper);
          p.paper = true;
          row.push_back(std::move(p));
        }
      }
      // STD is not a merit; only Best, Mean and the counts get a winner.
      if (ti != 2) mark_best(row, cols, values, terms[ti].larger_is_better);
      t.body.push_back(std::move(row));
    }
  }
  const auto& s = bench.summary;
  t.note = fmt::format(
      "Ours: {} runs of {} evaluations each, D = {}, population {}, seed {}{}; \"0\" times = runs "
      "ending "
      "exactly at 0.0, < 1e-8 = runs below 1e-8. Paper: Liu et al. 2015, Table {}, as printed. "
      "Bold: best "
      "of ours in the row.",
      s.runs, thousands(s.evaluations), s.dimension, s.population, s.seed,
      s.shifted ? ", optima shifted away from the origin (not the paper's setting)" : "",
      small ? 2 : 4);
  return t;
}

namespace {

// One row per algorithm of `bench` (its label, or its display name with `display_names`, then
// `describe(algorithm)`), one column per function
// with the mean final value and the runs below 1e-8; the lowest mean of each column in bold.
PageTable means_table(
    const BenchReport& bench, const std::string& range, std::string id,
    const std::string& row_heading, const std::string& describe_heading,
    const std::function<std::string(const results::BenchAlgorithmInfo&)>& describe,
    bool display_names) {
  PageTable t;
  t.id = std::move(id);
  const auto& algs = bench.summary.algorithms;
  const auto functions = bench_functions(bench);
  std::vector<PageCell> h = {head(row_heading), head(describe_heading)};
  for (const auto& fn : functions) {
    const results::BenchTableRow* any = nullptr;
    for (const auto& a : algs) any = any ? any : find_table_row(bench, range, fn, a.label);
    h.push_back(
        head(any ? fmt::format("{} [{}, {}]", function_display_name(fn), any->lower, any->upper)
                 : function_display_name(fn)));
  }
  t.head = {h};
  std::vector<double> best(functions.size(), std::numeric_limits<double>::infinity());
  for (std::size_t f = 0; f < functions.size(); ++f) {
    for (const auto& a : algs) {
      if (const auto* r = find_table_row(bench, range, functions[f], a.label))
        best[f] = std::min(best[f], r->mean);
    }
  }
  for (const auto& a : algs) {
    std::vector<PageCell> row = {head(display_names ? a.name : a.label), text(describe(a))};
    for (std::size_t f = 0; f < functions.size(); ++f) {
      const results::BenchTableRow* r = find_table_row(bench, range, functions[f], a.label);
      PageCell c =
          num(r ? fmt::format("{} ({})", results::format_table_value(r->mean), r->below_threshold)
                : "—");
      c.best = r != nullptr && r->mean == best[f];
      row.push_back(std::move(c));
    }
    t.body.push_back(std::move(row));
  }
  const auto& s = bench.summary;
  t.note = fmt::format(
      "{} ranges. Mean of the final best values over {} runs of {} evaluations (D = {}, population "
      "{}, seed {}); in brackets the runs that ended below 1e-8. Bold: lowest mean of the column.",
      range == "small" ? "Small" : "Wide", s.runs, thousands(s.evaluations), s.dimension,
      s.population, s.seed);
  return t;
}

}  // namespace

PageTable ablation_table(const BenchReport& ablation, const std::string& range) {
  return means_table(
      ablation, range, fmt::format("ablation-{}", range), "Variant", "Changes",
      [&](const results::BenchAlgorithmInfo& a) {
        return variant_description(ablation.summary, a);
      },
      false);
}

PageTable pagmo_table(const BenchReport& bench, const std::string& range) {
  PageTable t = means_table(
      bench, range, fmt::format("pagmo-{}", range), "Algorithm", "Implementation",
      [](const results::BenchAlgorithmInfo& a) {
        return peers::is_pagmo_algorithm(a.id) ? std::string("pagmo2 2.18")
                                               : std::string("auvplan (this tool)");
      },
      true);
  t.caption = fmt::format("Our PSO and GA beside pagmo2's algorithms, {} ranges", range);
  return t;
}

PageFacts bench_settings_facts(const BenchReport& bench) {
  const auto& s = bench.summary;
  std::vector<std::string> names;
  for (const auto& a : s.algorithms) names.push_back(a.name);
  std::string algs;
  for (const auto& n : names) algs += (algs.empty() ? "" : ", ") + n;
  return {{"Algorithms", algs},
          {"Dimension D", std::to_string(s.dimension)},
          {"Population", std::to_string(s.population)},
          {"Evaluations per run", thousands(s.evaluations)},
          {"Runs per algorithm and function", std::to_string(s.runs)},
          {"Base seed", std::to_string(s.seed)},
          {"Optima", s.shifted ? "shifted to a random point per function (CEC style)"
                               : "at the origin (as in the paper)"},
          {"Written by", fmt::format("auvplan {} ({})", s.version, s.commit)}};
}

PageTable bench_parameters_table(const BenchReport& bench) {
  PageTable t;
  t.head = {{head("Algorithm"), head("Parameters")}};
  for (const auto& a : bench.summary.algorithms)
    t.body.push_back({head(a.name), text(options_text(a))});
  return t;
}

PageFacts scenario_result_facts(const ScenarioReport& s) {
  const auto& res = s.record.result;
  PageFacts f;
  f.emplace_back("Status", status_badge(res.status).first);
  f.emplace_back("Message", res.message);
  const auto* b = best_run(s);
  if (!b) {
    if (!res.start.valid) f.emplace_back("Start", res.start.reason);
    if (!res.goal.valid) f.emplace_back("Goal", res.goal.reason);
    return f;
  }
  f.emplace_back("Best run", fmt::format("{} run {} (seed {})",
                                         algorithm_display_name(b->algorithm), b->run, b->seed));
  f.emplace_back("Cost E = ω1·E_L + ω2·E_D", format_cost(b->cost.total));
  f.emplace_back("Length term E_L (planning m)", format_cost(b->cost.length));
  f.emplace_back("Danger term E_D",
                 fmt::format("{} ({} route points and {} evaluating points inside obstacles)",
                             format_cost(b->cost.danger), b->cost.route_points_inside,
                             b->cost.evaluating_points_inside));
  f.emplace_back("Length, planning frame",
                 fmt::format("{} m (horizontal compression {}×)", format_cost(b->length_planning),
                             res.horizontal_compression));
  f.emplace_back("Length, real", fmt::format("{} km", format_km(b->length_km)));
  f.emplace_back("Minimum clearance",
                 fmt::format("{} m above the seabed (required {} m)",
                             format_clearance(b->check.min_clearance_m, required_clearance(s)),
                             format_m(s.record.request.path.vehicle.min_clearance_m)));
  f.emplace_back("Mean clearance", fmt::format("{} m", format_m(b->check.mean_clearance_m)));
  f.emplace_back("Depth along the path", fmt::format("{} to {} m", format_m(b->check.min_depth_m),
                                                     format_m(b->check.max_depth_m)));
  f.emplace_back(
      "Final check",
      fmt::format("{}; {} samples at most {} planning m apart, {} inside an obstacle",
                  b->check.collision_free ? "collision-free" : "collides", b->check.samples,
                  format_m(b->check.step), b->check.violating_samples));
  f.emplace_back("Evaluations", thousands(b->evaluations));
  return f;
}

PageFacts scenario_settings_facts(const ScenarioReport& s) {
  const auto& q = s.record.request;
  PageFacts f;
  if (s.scenario) {
    const auto& r = s.scenario->region;
    f.emplace_back("Region", fmt::format("{} to {}, {} to {}", lon_text(r.lon_min_deg),
                                         lon_text(r.lon_max_deg), lat_text(r.lat_min_deg),
                                         lat_text(r.lat_max_deg)));
    f.emplace_back("Bathymetry", bathymetry_text(s.scenario->bathymetry));
  }
  f.emplace_back("Start", point_text(q.start));
  f.emplace_back("Goal", point_text(q.goal));
  f.emplace_back("Horizontal compression",
                 fmt::format("{}× (1 = true metres)", s.record.result.horizontal_compression));
  f.emplace_back("Route points n", std::to_string(q.path.route_points));
  f.emplace_back("Cost weights", fmt::format("ω1 = {}, ω2 = {}", q.path.cost.length_weight,
                                             q.path.cost.danger_weight));
  f.emplace_back("Collision cost C",
                 fmt::format("{}{}", format_cost(s.record.result.collision_cost),
                             q.path.cost.collision_cost == 0.0 ? " (automatic)" : ""));
  f.emplace_back("Evaluating points per segment m",
                 std::to_string(q.path.cost.samples_per_segment));
  f.emplace_back(
      "Vehicle",
      fmt::format("clearance ≥ {} m, {}", format_m(q.path.vehicle.min_clearance_m),
                  q.path.vehicle.max_depth_m > 0
                      ? fmt::format("max depth {} m", format_m(q.path.vehicle.max_depth_m))
                      : "no depth limit"));
  f.emplace_back(
      "Operators",
      q.use_improve
          ? fmt::format("excluding {}, contracting {} (k = {}, {} sweep{})",
                        on_off(q.path.operators.excluding), on_off(q.path.operators.contracting),
                        q.path.operators.resistance, q.path.operators.contracting_sweeps,
                        q.path.operators.contracting_sweeps == 1 ? "" : "s")
          : "off");
  std::string algs;
  for (const auto& a : q.algorithms) algs += (algs.empty() ? "" : ", ") + algorithm_display_name(a);
  f.emplace_back("Algorithms", algs);
  f.emplace_back("Population", std::to_string(q.algorithm_options.population));
  f.emplace_back("Evaluations per run", thousands(q.max_evaluations));
  f.emplace_back("Runs per algorithm", std::to_string(q.runs));
  f.emplace_back("Base seed", fmt::format("{} (run r uses derive_seed(seed, r))", q.seed));
  return f;
}

PageTable algorithm_statistics_table(const ScenarioReport& s) {
  PageTable t;
  t.head = {{head("Algorithm"), head("Runs"), head("Feasible"), head("Best run"),
             head("Best run cost"), head("Best run length (km)"), head("Median cost"),
             head("Worst cost"), head("Mean cost"), head("Median length (km)"),
             head("Median min clearance (m)")}};
  std::vector<std::size_t> cols = {4, 6, 8};
  std::vector<std::vector<double>> values(3);
  for (const auto& a : s.record.result.summaries) {
    // Cost and length of one run, the algorithm's best (feasible first, then lowest cost), so
    // the two cells never mix an infeasible run's lower cost with a feasible run's length.
    const planning::RunPlan* best = find_run(s, a.algorithm, a.best_run);
    const double best_cost = best ? best->cost.total : a.best_cost;
    t.body.push_back(
        {head(algorithm_display_name(a.algorithm)), num(std::to_string(a.runs)),
         num(fmt::format("{} ({:.0f}%)", a.feasible_runs, 100.0 * a.success_rate)),
         num(best ? fmt::format("{} ({})", a.best_run, status_badge(best->status).first)
                  : std::to_string(a.best_run)),
         num(format_cost(best_cost)), num(format_km(a.best_length_km)),
         num(format_cost(a.median_cost)), num(format_cost(a.worst_cost)),
         num(format_cost(a.mean_cost)), num(format_km(a.median_length_km)),
         num(format_clearance(a.median_min_clearance_m, required_clearance(s)))});
    values[0].push_back(best_cost);
    values[1].push_back(a.median_cost);
    values[2].push_back(a.mean_cost);
  }
  // Column-wise best: the lowest best-run, median and mean cost over algorithms.
  if (t.body.size() > 1) {
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const double best = *std::min_element(values[c].begin(), values[c].end());
      for (std::size_t r = 0; r < t.body.size(); ++r) {
        if (values[c][r] == best) t.body[r][cols[c]].best = true;
      }
    }
  }
  t.note =
      "Statistics over the runs of each algorithm; feasible = passed the final collision check. "
      "Best run: the algorithm's feasible run of lowest cost (the lowest-cost run when none is "
      "feasible); its cost and length are of that one run. Bold: lowest best-run, median and mean "
      "cost.";
  return t;
}

PageTable shared_metrics_table(const ScenarioReport& s) {
  PageTable t;
  t.head = {{head("Algorithm"), head("Runs"), head("Feasible"), head("Shortest feasible (km)"),
             head("Median length (km)"), head("Median min clearance (m)"),
             head("Median mean clearance (m)"), head("Median turning (rad)"),
             head("Median evaluations / states checked"), head("Median wall time")}};
  const auto summaries = peers::summarize_metrics(s.record.result);
  std::vector<double> shortest, median_km, turning;
  for (const auto& m : summaries) {
    t.body.push_back(
        {head(algorithm_display_name(m.algorithm)), num(std::to_string(m.runs)),
         num(std::to_string(m.feasible_runs)),
         num(m.feasible_runs > 0 ? format_km(m.best_feasible_length_km) : "–"),
         num(format_km(m.median_length_km)),
         num(format_clearance(m.median_min_clearance_m, required_clearance(s))),
         num(format_m(m.median_mean_clearance_m)), num(fmt::format("{:.2f}", m.median_turning_rad)),
         num(thousands(static_cast<std::uint64_t>(std::llround(m.median_evaluations)))),
         num(format_seconds(m.median_seconds))});
    shortest.push_back(m.best_feasible_length_km);
    median_km.push_back(m.median_length_km);
    turning.push_back(m.median_turning_rad);
  }
  if (t.body.size() > 1) {
    const std::pair<std::size_t, const std::vector<double>*> best_columns[] = {
        {3, &shortest}, {4, &median_km}, {7, &turning}};
    for (const auto& [col, values] : best_columns) {
      const double best = *std::min_element(values->begin(), values->end());
      if (!std::isfinite(best)) continue;
      for (std::size_t r = 0; r < t.body.size(); ++r) {
        if ((*values)[r] == best) t.body[r][col].best = true;
      }
    }
  }
  t.note =
      "The metric set every algorithm is measured on (peers/metrics.h), from each run's path and "
      "final check: lengths in real km, clearance above the seabed, turning = sum of turning "
      "angles "
      "at the path's vertices (planning frame). Wall times depend on the machine and its load. "
      "Bold: shortest lengths and smoothest paths.";
  return t;
}

std::optional<PeerComparison> peer_comparison(const ScenarioReport& s) {
  const auto summaries = peers::summarize_metrics(s.record.result);
  const peers::MetricsSummary* amfa = nullptr;
  const peers::MetricsSummary* best_peer = nullptr;
  for (const auto& m : summaries) {
    if (m.algorithm == "amfa") amfa = &m;
    if (peers::is_peer_planner(m.algorithm) && m.feasible_runs * 2 > m.runs &&
        (best_peer == nullptr || m.median_length_km < best_peer->median_length_km)) {
      best_peer = &m;
    }
  }
  if (amfa == nullptr || best_peer == nullptr) return std::nullopt;
  return PeerComparison{.amfa_median_km = amfa->median_length_km,
                        .amfa_median_seconds = amfa->median_seconds,
                        .peer = best_peer->algorithm,
                        .peer_median_km = best_peer->median_length_km,
                        .peer_median_seconds = best_peer->median_seconds,
                        .ratio = amfa->median_length_km / best_peer->median_length_km};
}

PageTable peers_summary_table(const ReportModel& model) {
  PageTable t;
  t.head = {{head("Scenario"), head("AMFA median length (km)"), head("AMFA median time"),
             head("Best OMPL planner"), head("Its median length (km)"), head("Its median time"),
             head("AMFA / best OMPL length")}};
  for (const auto& s : model.scenarios) {
    const auto c = peer_comparison(s);
    if (!c) continue;
    t.body.push_back({{.text = s.title, .href = "#sc-" + s.id, .header = true},
                      num(format_km(c->amfa_median_km)),
                      num(format_seconds(c->amfa_median_seconds)),
                      text(algorithm_display_name(c->peer)),
                      num(format_km(c->peer_median_km)),
                      num(format_seconds(c->peer_median_seconds)),
                      {.text = fmt::format("{:.3f}", c->ratio),
                       .numeric = true,
                       .css = c->ratio <= 1.0 ? "ok" : "bad"}});
  }
  t.note =
      "Medians over each algorithm's runs. Best OMPL planner: the OMPL planner with the shortest "
      "median real length among those whose runs were mostly feasible. A ratio above 1 means "
      "AMFA's paths are longer.";
  return t;
}

PageTable runs_table(const ScenarioReport& s) {
  PageTable t;
  t.head = {{head("Algorithm"), head("Run"), head("Seed"), head("Status"), head("Cost E"),
             head("Length (km)"), head("Min clearance (m)"), head("Evaluations"), head("Files")}};
  for (const auto& r : s.record.result.runs) {
    const auto [status, css] = status_badge(r.status);
    const std::string folder = s.folder + "/" + results::run_folder(r.algorithm, r.run);
    t.body.push_back({text(algorithm_display_name(r.algorithm)),
                      num(std::to_string(r.run)),
                      num(std::to_string(r.seed)),
                      {.text = status, .css = css},
                      num(format_cost(r.cost.total)),
                      num(format_km(r.length_km)),
                      num(format_clearance(r.check.min_clearance_m, required_clearance(s))),
                      num(thousands(r.evaluations)),
                      {.text = "path.csv", .href = folder + "/path.csv"}});
  }
  return t;
}

PageTable scenario_parameters_table(const ScenarioReport& s) {
  PageTable t;
  t.head = {{head("Algorithm"), head("Parameters")}};
  for (const auto& a : s.algorithm_parameters)
    t.body.push_back({head(a.name), text(options_text(a))});
  return t;
}

PageFacts scenario_provenance_facts(const ScenarioReport& s) {
  const auto& p = s.record.provenance;
  return {{"Scenario file", p.scenario_file},
          {"Scenario SHA-256", p.scenario_sha256},
          {"Base seed", std::to_string(s.record.request.seed)},
          {"Tool version", p.tool_version},
          {"Git commit", p.git_commit},
          {"Inputs key", s.inputs_key.empty() ? "—" : s.inputs_key},
          {"Results", s.reused ? "reused from an earlier run with the same inputs"
                               : "computed for this report"}};
}

}  // namespace auvplan::report
