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
  c.title = fmt::format("{}: convergence of the path cost", record.provenance.scenario_name);
  c.subtitle = fmt::format("{} evaluations per run, seed {}", record.request.max_evaluations,
                           record.request.seed);
  const bool peers_left_out =
      std::any_of(record.request.algorithms.begin(), record.request.algorithms.end(),
                  [](const std::string& id) { return peers::is_peer_planner(id); });
  if (peers_left_out)
    c.subtitle += "; OMPL planners not shown (they count states checked, not evaluations)";
  c.y_label = "Best path cost E (eq. 6)";
  return c;
}

}  // namespace

const std::vector<std::string>& plan_figure_names() {
  static const std::vector<std::string> kNames = {"terrain3d", "plan_view", "depth_profile", "convergence"};
  return kNames;
}

const std::vector<std::string>& timing_figure_names() {
  static const std::vector<std::string> kNames = {"length_time"};
  return kNames;
}

PathFigureData plan_figure_data(const results::PlanRecord& record) {
  const planning::PlanResult& res = record.result;
  PathFigureData d;
  d.title = record.provenance.scenario_name;
  d.start = res.start.local;
  d.goal = res.goal.local;
  d.min_clearance_m = record.request.path.vehicle.min_clearance_m;
  // Colours by the algorithm's place in the request, as in the convergence and timing figures
  // (not by the order the paths are drawn in, which puts the best first).
  auto add = [&](const planning::RunPlan& run) {
    const auto& ids = record.request.algorithms;
    const auto at = static_cast<std::size_t>(std::find(ids.begin(), ids.end(), run.algorithm) - ids.begin());
    FigurePath p;
    p.label = algorithm_label(run.algorithm);
    p.color = algorithm_color(run.algorithm, at);
    p.points = run.path;
    if (p.points.size() >= 2) d.paths.push_back(std::move(p));
  };
  std::optional<std::string> primary;
  if (res.best && *res.best < res.runs.size()) {
    add(res.runs[*res.best]);
    primary = res.runs[*res.best].algorithm;
  }
  for (std::size_t a = 0; a < res.summaries.size(); ++a) {
    const planning::AlgorithmSummary& s = res.summaries[a];
    if (primary && s.algorithm == *primary) continue;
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
    ConvergenceSeries s{g.label, g.color, {}, 0};
    for (const planning::RunPlan* run : g.runs) {
      s.runs.push_back(run->trace);
      s.end_evaluations = std::max(s.end_evaluations, run->evaluations);
    }
    if (!s.runs.empty()) out.push_back(std::move(s));
  }
  return out;
}

std::vector<std::string> write_plan_figures(const fs::path& result_dir,
                                            const results::PlanRecord& record,
                                            const terrain::Terrain& terrain, const FigureSpec& spec,
                                            const FigureWriteOptions& options,
                                            render::Renderer* renderer) {
  std::vector<std::string> known = plan_figure_names();
  known.insert(known.end(), timing_figure_names().begin(), timing_figure_names().end());
  detail::check_only(options, known);
  const PathFigureData data = plan_figure_data(record);
  std::optional<render::Renderer> own;
  if (renderer == nullptr) renderer = &own.emplace();
  const std::vector<render::PngText> provenance = plan_provenance(record);
  const std::string& name = record.provenance.scenario_name;
  auto add = [&](std::vector<detail::PendingPng>& pending, const std::string& stem,
                 const render::Canvas& canvas, const std::string& title) {
    std::vector<render::PngText> text = detail::common_text(title);
    text.insert(text.end(), provenance.begin(), provenance.end());
    pending.push_back({stem + ".png", renderer->render(canvas), std::move(text)});
  };

  std::vector<detail::PendingPng> pending;
  const int w = spec.width_px, h = spec.height_px;
  if (detail::wanted(options, "terrain3d"))
    add(pending, "terrain3d", terrain3d_figure(terrain, data, spec).canvas, name + ": 3D view");
  if (detail::wanted(options, "plan_view"))
    add(pending, "plan_view", plan_view_figure(terrain, data, spec).canvas, name + ": plan view");
  if (!data.paths.empty() && detail::wanted(options, "depth_profile")) {
    // Half the height, but not under 240 px (or H): below that, a title, a legend row and the
    // axis labels leave no room for the profile itself.
    const FigureSpec sized = spec.sized(w, std::max({16, h / 2, std::min(h, 240)}));
    add(pending, "depth_profile", profile_figure(terrain, data, sized).canvas,
        name + ": depth profile");
  }
  const std::vector<ConvergenceSeries> series = plan_convergence_series(record);
  const bool any_trace = std::any_of(series.begin(), series.end(), [](const ConvergenceSeries& s) {
    return std::any_of(s.runs.begin(), s.runs.end(), [](const auto& r) { return !r.empty(); });
  });
  if (any_trace && detail::wanted(options, "convergence")) {
    const ConvergenceContent content = plan_convergence_content(record);
    add(pending, "convergence",
        convergence_figure(series, content, spec.sized(w, std::max(16, h * 3 / 4))).canvas,
        content.title);
  }
  const bool named = std::find(options.only.begin(), options.only.end(), "length_time") != options.only.end();
  if (!record.result.runs.empty() && (named || (options.timing_figures && options.only.empty()))) {
    const LengthTimeContent content{
        .title = length_time_title(record),
        .subtitle =
            fmt::format("{} runs per algorithm, {} evaluations per run, seed {}",
                        record.request.runs, record.request.max_evaluations, record.request.seed)};
    const LengthTimeFigure fig =
        length_time_figure(plan_length_time_series(record), straight_line_km(record), content,
                           spec.sized(w, std::max(16, h * 3 / 4)));
    add(pending, "length_time", fig.canvas, content.title);
  }
  return detail::write_all(result_dir, pending);
}

}  // namespace auvplan::figures
