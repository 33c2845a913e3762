// SPDX-License-Identifier: MIT
#include "figures/writers.h"

#include <algorithm>
#include <optional>

#include <fmt/format.h>

#include "figures/common.h"
#include "figures/figure_files.h"
#include "figures/length_time.h"
#include "figures/plan_view.h"
#include "figures/profile.h"
#include "figures/terrain3d.h"
#include "peers/peer_ids.h"

namespace auvplan::figures {
namespace {

namespace fs = std::filesystem;

using detail::ascii;

// The provenance chunks of a plan's figures after the title and software: scenario, seed,
// algorithms and their parameters, and the result's version and commit.
std::vector<render::PngText> plan_provenance(const results::PlanRecord& record) {
  const results::PlanProvenance& pv = record.provenance;
  std::string algorithms;
  for (const std::string& a : record.request.algorithms)
    algorithms += (algorithms.empty() ? "" : ",") + a;
  std::vector<render::PngText> t;
  t.emplace_back("auvplan:scenario", ascii(pv.scenario_name));
  t.emplace_back("auvplan:scenario_sha256", ascii(pv.scenario_sha256));
  t.emplace_back("auvplan:seed", std::to_string(record.request.seed));
  t.emplace_back("auvplan:algorithms", ascii(algorithms));
  for (const auto& [id, json] : results::algorithm_parameters_json(record)) {
    t.emplace_back(ascii("auvplan:params:" + id), ascii(json));
  }
  t.emplace_back("auvplan:result_version", ascii(pv.tool_version));
  t.emplace_back("auvplan:result_commit", ascii(pv.git_commit));
  return t;
}

ConvergenceContent plan_convergence_content(const results::PlanRecord& record) {
  ConvergenceContent c;
  c.title = fmt::format("{}: convergence of the path length", record.provenance.scenario_name);
  c.subtitle = fmt::format("{} evaluations per run, seed {}", record.request.max_evaluations,
                           record.request.seed);
  const bool peers_left_out =
      std::any_of(record.request.algorithms.begin(), record.request.algorithms.end(),
                  [](const std::string& id) { return peers::is_peer_planner(id); });
  if (peers_left_out)
    c.subtitle += "; OMPL planners not shown (they count states checked, not evaluations)";
  c.y_label = "Excess length over the straight line (%)";
  c.y_short_label = "Excess length (%)";
  c.what =
      "The best path's excess length over the straight start\u2013goal line (from its cost E, eq. "
      "6)";
  c.ceiling_label = "cost includes a collision penalty (infeasible)";
  return c;
}

}  // namespace

const std::vector<std::string>& plan_figure_names() {
  static const std::vector<std::string> kNames = {"terrain3d", "plan_view", "depth_profile",
                                                  "convergence"};
  return kNames;
}

const std::vector<std::string>& timing_figure_names() {
  static const std::vector<std::string> kNames = {"length_time"};
  return kNames;
}

PathFigureData plan_figure_data(const results::PlanRecord& record, const FigureSpec& spec) {
  const planning::PlanResult& res = record.result;
  PathFigureData d;
  d.title = record.provenance.scenario_name;
  d.start = res.start.local;
  d.goal = res.goal.local;
  d.min_clearance_m = record.request.path.vehicle.min_clearance_m;
  if (!res.start.valid) d.start_problem = res.start.reason.empty() ? "invalid" : res.start.reason;
  if (!res.goal.valid) d.goal_problem = res.goal.reason.empty() ? "invalid" : res.goal.reason;
  d.footer = fmt::format("{} run{} per algorithm, {} evaluations per run, seed {}",
                         record.request.runs, record.request.runs == 1 ? "" : "s",
                         record.request.max_evaluations, record.request.seed);
  if (!spec.inputs_key.empty())
    d.footer += fmt::format("; report inputs {}", spec.inputs_key.substr(0, 12));
  // Looks by the algorithm's place in the request, as in the convergence and timing figures
  // (not by the order the paths are drawn in).
  auto add = [&](const planning::RunPlan& run) {
    const auto& ids = record.request.algorithms;
    const auto at =
        static_cast<std::size_t>(std::find(ids.begin(), ids.end(), run.algorithm) - ids.begin());
    const SeriesLook look = spec.style.palette.look(run.algorithm, at);
    FigurePath p{.label = algorithm_label(run.algorithm),
                 .color = look.color,
                 .points = run.path,
                 .dash = look.dash,
                 .feasible = run.status == planning::PlanStatus::kFeasible};
    // What the vehicle flies: with vehicle limits the trajectory, its route points as markers.
    if (run.trajectory.shaped && run.trajectory.samples.size() >= 2) {
      p.points = run.trajectory.points();
      p.route = run.path;
    }
    if (p.points.size() >= 2) d.paths.push_back(std::move(p));
  };
  // The featured run: the named algorithm's best (the paper's AMFA for its Figures 17–18), else
  // the overall best.
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t featured = res.best && *res.best < res.runs.size() ? *res.best : kNone;
  const std::size_t best = featured;
  if (spec.featured != "best") {
    for (const planning::AlgorithmSummary& s : res.summaries) {
      if (s.algorithm != spec.featured) continue;
      for (std::size_t i = 0; i < res.runs.size(); ++i) {
        if (res.runs[i].algorithm == s.algorithm && res.runs[i].run == s.best_run) {
          featured = i;
          d.featured_note = i == best ? "featured, best" : "featured";
        }
      }
    }
  }
  if (featured != kNone) add(res.runs[featured]);
  if (!spec.other_paths) return d;
  for (const planning::AlgorithmSummary& s : res.summaries) {
    if (featured != kNone && s.algorithm == res.runs[featured].algorithm) continue;
    for (const planning::RunPlan& run : res.runs) {
      if (run.algorithm == s.algorithm && run.run == s.best_run) add(run);
    }
  }
  return d;
}

std::vector<ConvergenceSeries> plan_convergence_series(const results::PlanRecord& record) {
  std::vector<ConvergenceSeries> out;
  for (const AlgorithmRuns& g : runs_by_algorithm(record.request.algorithms, record.result)) {
    // OMPL planners count checked states, not cost evaluations: on one axis with the
    // optimizers' budgets (hundreds of thousands against thousands) they would flatten them.
    if (peers::is_peer_planner(g.id)) continue;
    ConvergenceSeries s{g.label, g.color, {}, 0, g.dash};
    for (const planning::RunPlan* run : g.runs) {
      s.runs.push_back(run->trace);
      s.end_evaluations = std::max(s.end_evaluations, run->evaluations);
    }
    if (!s.runs.empty()) out.push_back(std::move(s));
  }
  return out;
}

std::vector<ConvergenceSeries> excess_length_series(const results::PlanRecord& record,
                                                    std::vector<ConvergenceSeries> series,
                                                    double* ceiling) {
  // E = ω1·E_L + ω2·C·(k1 + k2), eq. (6)–(8): without a collision E/ω1 is the path's length in the
  // planning frame. A cost of at least ω2·C carries a collision penalty: drawn on the ceiling.
  const double w1 = record.request.path.cost.length_weight,
               w2 = record.request.path.cost.danger_weight;
  const LocalPoint& a = record.result.start.local;
  const LocalPoint& b = record.result.goal.local;
  const double straight = std::hypot(b.x - a.x, b.y - a.y, b.z - a.z);
  const double penalty = w2 * record.result.collision_cost;
  double worst = 1.0;
  auto excess = [&](double cost) { return std::max(1e-3, (cost / (w1 * straight) - 1.0) * 100.0); };
  for (auto& s : series) {
    for (auto& run : s.runs) {
      for (auto& t : run) {
        if (t.best < penalty) worst = std::max(worst, excess(t.best));
      }
    }
  }
  *ceiling = std::pow(10.0, std::ceil(std::log10(worst) + 0.5));
  for (auto& s : series) {
    for (auto& run : s.runs) {
      for (auto& t : run) t.best = t.best >= penalty ? *ceiling * 10.0 : excess(t.best);
    }
  }
  return series;
}

std::vector<std::string> write_plan_figures(const fs::path& result_dir,
                                            const results::PlanRecord& record,
                                            const terrain::Terrain& terrain, const FigureSpec& spec,
                                            const FigureWriteOptions& options,
                                            render::Renderer* renderer) {
  std::vector<std::string> known = plan_figure_names();
  known.insert(known.end(), timing_figure_names().begin(), timing_figure_names().end());
  detail::check_only(options, known);
  const PathFigureData data = plan_figure_data(record, spec);
  std::optional<render::Renderer> own;
  if (renderer == nullptr) renderer = &own.emplace();
  const std::vector<render::PngText> provenance = plan_provenance(record);
  const std::string& name = record.provenance.scenario_name;
  std::vector<detail::PendingFigure> pending;
  auto add = [&](const std::string& stem, const render::Canvas& canvas, const std::string& title,
                 const std::string& caption, const FigureSpec& sized) {
    std::vector<render::PngText> text = detail::common_text(title);
    text.insert(text.end(), provenance.begin(), provenance.end());
    pending.push_back(
        detail::render_figure(stem, canvas, sized, std::move(text), caption, *renderer));
  };

  const int w = spec.width_px, h = spec.height_px;
  if (detail::wanted(options, "terrain3d")) {
    const Terrain3dFigure fig = terrain3d_figure(terrain, data, spec);
    add("terrain3d", fig.canvas, name + ": 3D view", fig.caption, spec);
  }
  if (detail::wanted(options, "plan_view")) {
    const PlanViewFigure fig = plan_view_figure(terrain, data, spec);
    add("plan_view", fig.canvas, name + ": plan view", fig.caption, spec);
  }
  if (!data.paths.empty() && detail::wanted(options, "depth_profile")) {
    // Half the height, but not under 240 px (or H): below that, a title, a legend row and the
    // axis labels leave no room for the profile itself.
    const FigureSpec sized = spec.sized(w, std::max({16, h / 2, std::min(h, 240)}));
    const ProfileFigure fig = profile_figure(terrain, data, sized);
    add("depth_profile", fig.canvas, name + ": depth profile", fig.caption, sized);
  }
  const std::vector<ConvergenceSeries> series = plan_convergence_series(record);
  const bool any_trace = std::any_of(series.begin(), series.end(), [](const ConvergenceSeries& s) {
    return std::any_of(s.runs.begin(), s.runs.end(), [](const auto& r) { return !r.empty(); });
  });
  const FigureSpec chart_spec = spec.sized(w, std::max(16, h * 3 / 4));
  if (any_trace && detail::wanted(options, "convergence")) {
    ConvergenceContent content = plan_convergence_content(record);
    double ceiling = 0.0;
    const std::vector<ConvergenceSeries> excess = excess_length_series(record, series, &ceiling);
    content.ceiling = ceiling;
    const ConvergenceFigure fig = convergence_figure(excess, content, chart_spec);
    add("convergence", fig.canvas, content.title, fig.caption, chart_spec);
  }
  const bool named =
      std::find(options.only.begin(), options.only.end(), "length_time") != options.only.end();
  if (!record.result.runs.empty() && (named || (options.timing_figures && options.only.empty()))) {
    const LengthTimeContent content{
        .title = length_time_title(record),
        .subtitle =
            fmt::format("{} runs per algorithm, {} evaluations per run, seed {}",
                        record.request.runs, record.request.max_evaluations, record.request.seed)};
    const LengthTimeFigure fig = length_time_figure(plan_length_time_series(record),
                                                    straight_line_km(record), content, chart_spec);
    add("length_time", fig.canvas, content.title, fig.caption, chart_spec);
  }
  return detail::write_all(result_dir, pending);
}

}  // namespace auvplan::figures
