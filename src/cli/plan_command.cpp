// SPDX-License-Identifier: MIT
// auvplan plan: plan a path for a scenario and write its result folder (report/plan_results.h).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "app/run_plan.h"
#include "cli/args.h"
#include "cli/commands.h"
#include "cli/figure_flags.h"
#include "cli/output.h"
#include "core/error.h"
#include "core/geo_format.h"
#include "core/parallel.h"
#include "core/progress.h"
#include "core/text.h"
#include "core/version.h"
#include "peers/peer_ids.h"
#include "results/plan_results.h"
#include "scenario/scenario.h"
#include "terrain/terrain.h"

namespace auvplan::cli {
namespace {

namespace fs = std::filesystem;

void progress_line(const std::string& line) {
  std::fprintf(stderr, "plan: %s\n", line.c_str());
  std::fflush(stderr);
}

// What will run: "amfa,ga x 5 run(s), 60000 evaluations each; ompl-rrtstar x 5 run(s), the wall
// time of amfa's run each; 2 thread(s)". OMPL planners have a time budget, not an evaluation one,
// and run one at a time.
std::string runs_line(const app::PlanJob& job, unsigned threads) {
  const planning::PlanRequest& q = job.request;
  std::vector<std::string> ours, omplids;
  for (const auto& id : q.algorithms) (peers::is_peer_planner(id) ? omplids : ours).push_back(id);
  std::vector<std::string> parts;
  if (!ours.empty()) {
    parts.push_back(fmt::format("{} x {} run(s), {} evaluations each", fmt::join(ours, ","), q.runs,
                                q.max_evaluations));
  }
  if (!omplids.empty()) {
    const auto& ompl = job.scenario.planner.ompl;
    const std::string budget = ompl.match_time_of.empty()
                                   ? fmt::format("{:g} s wall time", ompl.time_limit_s)
                                   : fmt::format("the wall time of {}'s run", ompl.match_time_of);
    parts.push_back(
        fmt::format("{} x {} run(s), {} each", fmt::join(omplids, ","), q.runs, budget));
  }
  const std::size_t parallel_runs = ours.size() * static_cast<std::size_t>(q.runs);
  parts.push_back(fmt::format(
      "{} thread(s)", std::max<std::size_t>(
                          1, std::min<std::size_t>(resolve_thread_count(threads), parallel_runs))));
  return fmt::format("{}", fmt::join(parts, "; "));
}

}  // namespace

int run_plan_command(std::span<const std::string> args) {
  const CommandSpec spec(
      "plan",
      "auvplan plan SCENARIO [-o DIR] [--algorithm ID[,ID...]] [--runs N] [--seed S] "
      "[--threads T] [--evaluations N]",
      "Plans a path for SCENARIO with each algorithm, N runs each, turns every route into a\n"
      "trajectory that respects the vehicle's limits (the route itself when none is set), checks\n"
      "it against the seabed and the limits at fine resolution, and writes DIR/result.json\n"
      "(status, cost and its terms, lengths, clearance, each limit, parameters, provenance),\n"
      "DIR/summary.csv, the best route as DIR/path.csv and DIR/path.geojson, its trajectory as\n"
      "DIR/trajectory.csv, DIR/trajectory.kml and the ArduSub mission DIR/mission.plan\n"
      "(QGroundControl), its convergence trace as DIR/trace.csv, path.csv, path.geojson and\n"
      "trace.csv (and trajectory.csv, with vehicle limits) for every run under\n"
      "DIR/runs/ALGO-NNN/, every run's metrics as DIR/metrics.csv and DIR/metrics.md, and the\n"
      "figures terrain3d.png, plan_view.png, depth_profile.png and convergence.png. DIR changes\n"
      "as a whole: it is locked, the new folder is written beside it and swapped in, and what an\n"
      "earlier plan wrote there goes while anything else in it stays. Options override the\n"
      "scenario's planner settings. Progress goes to stderr, a summary to stdout. Results do not\n"
      "depend on "
      "--threads.\n"
      "Exit status: 0 when the best path is collision-free; 1 when no collision-free path was\n"
      "found or the start or goal is invalid (result.json says which); 2 for bad input and 3\n"
      "when DIR cannot be written (disk full, locked by another auvplan), in both cases DIR is\n"
      "left as it was.",
      with_figure_flags(
          {{.name = "output",
            .short_name = 'o',
            .value_name = "DIR",
            .help = "result folder (default reports/<scenario name>)"},
           {.name = "algorithm",
            .short_name = 'a',
            .value_name = "ID[,ID...]",
            .help = "optimizers to run: amfa, fa, pso, ga, or OMPL peers ompl-rrtconnect, "
                    "ompl-rrtstar, ompl-informedrrtstar, ompl-bitstar (default: the scenario's)"},
           {.name = "runs",
            .short_name = 'n',
            .value_name = "N",
            .help = "runs per algorithm (default: the scenario's)"},
           {.name = "seed",
            .short_name = 's',
            .value_name = "S",
            .help = "base seed; run r uses derive_seed(S, r) (default: the scenario's)"},
           {.name = "threads",
            .short_name = 'j',
            .value_name = "T",
            .help = "worker threads, 0 = all cores (default 0)"},
           {.name = "evaluations",
            .short_name = 'e',
            .value_name = "N",
            .help = "objective evaluations per run (default: the scenario's)"},
           {.name = "ompl-time",
            .value_name = "SECONDS",
            .help = "wall-time budget of each OMPL run (default: the scenario's "
                    "planner.ompl.time_limit_s, 1)"},
           {.name = "ompl-match",
            .value_name = "ID",
            .help = "give OMPL run r the wall time of optimizer ID's run r (equal-time comparison; "
                    "default: the scenario's planner.ompl.match_time_of)"},
           {.name = "ompl-simplify",
            .help = "apply OMPL's path simplifier to OMPL paths (planner.ompl.simplify: true)"},
           {.name = "no-figures",
            .help = "write results only; render later with 'auvplan render DIR'"},
           profile_option(),
           max_memory_option()}));
  const Args parsed = spec.parse(args, 1, 1);
  if (parsed.help_requested()) {
    std::fputs(spec.help().c_str(), stdout);
    return 0;
  }
  const std::string scenario_file = parsed.positionals()[0];
  apply_max_memory(parsed);
  const figures::FigureFlags figure_options = figure_flags(parsed);

  // --- all input is read and validated before anything is written
  // ---------------------------------
  app::PlanOverrides overrides;
  overrides.profile = get_profile(parsed);
  if (parsed.has("algorithm"))
    overrides.algorithms = parsed.get_list("algorithm", {}, scenario::algorithm_ids());
  if (parsed.has("ompl-time")) overrides.ompl_time_limit_s = parsed.get_double("ompl-time", 0.0);
  overrides.ompl_simplify = parsed.flag("ompl-simplify");
  if (parsed.has("ompl-match")) overrides.ompl_match_time_of = parsed.get("ompl-match", "");
  if (parsed.has("runs")) overrides.runs = static_cast<int>(parsed.get_int("runs", 0, 1, 10000));
  if (parsed.has("seed")) overrides.seed = parsed.get_u64("seed", 0);
  if (parsed.has("evaluations")) overrides.evaluations = parsed.get_u64("evaluations", 0);
  const auto threads = static_cast<unsigned>(parsed.get_int("threads", 0, 0, 1024));
  const app::PlanJob job = app::prepare_plan(scenario_file, overrides, threads);
  const scenario::Scenario& sc = job.scenario;
  const fs::path out_dir = parsed.has("output")
                               ? fs::path(parsed.get("output", ""))
                               : fs::path("reports") / results::scenario_folder_name(sc.name);
  if (out_dir.empty()) throw UsageError("--output: expected a folder, got ''");
  // Locked before the seabed is read and the runs start, so a second writer is turned away at
  // once; a failure from here on leaves the folder as it was.
  FolderTransaction out = begin_output(out_dir, command_line("plan", args));

  progress_line(fmt::format("scenario {} ({})", excerpt(sc.name), scenario_file));
  terrain::GridInfo info;
  const auto t0 = std::chrono::steady_clock::now();
  const terrain::Terrain terrain = app::load_plan_terrain(job, &info);
  for (const auto& w : info.warnings) std::fprintf(stderr, "%s\n", w.c_str());
  // The region's one depth range, as the figures show it (not the grid's margin).
  const terrain::DepthRange range = terrain::region_depth_range(terrain);
  progress_line(
      fmt::format("terrain {} x {} nodes, {}, loaded in {:.2f} s{}", terrain.grid().nx,
                  terrain.grid().ny, format_depth_range(range.shoalest_m, range.deepest_m),
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                  info.description.empty() ? "" : " (" + info.description + ")"));
  progress_line(runs_line(job, threads));

  // --- plan, write the new folder beside the old one, swap it in
  // ----------------------------------------------------------------------------
  const results::PlanRecord record = app::run_plan(job, terrain);
  const auto t_fig = std::chrono::steady_clock::now();
  const bool figures = !parsed.flag("no-figures");
  std::vector<std::string> written;
  write_output(out, [&](const fs::path& dir) {
    written = app::write_plan_outputs(dir, record, terrain,
                                      app::plan_figure_spec(job, figure_options), figures);
  });
  if (figures) {
    progress_line(fmt::format(
        "figures {} in {:.2f} s", fmt::join(written, ", "),
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_fig).count()));
  }

  // --- summary on stdout
  // ---------------------------------------------------------------------------
  const auto& res = record.result;
  std::string text = fmt::format("{}: {}\n", planning::to_string(res.status), res.message);
  std::size_t width = 0;
  for (const auto& s : res.summaries) width = std::max(width, s.algorithm.size());
  for (const auto& s : res.summaries) {
    text += fmt::format(
        "  {:<{}} {} run(s): {} feasible; cost best {:.6g}, median {:.6g}, worst {:.6g}; "
        "best length {:.3f} km\n",
        s.algorithm, width, s.runs, s.feasible_runs, s.best_cost, s.median_cost, s.worst_cost,
        s.best_length_km);
  }
  text += fmt::format("results in {}\n", out_dir.string());
  std::fputs(text.c_str(), stdout);
  return res.status == planning::PlanStatus::kFeasible ? 0 : 1;
}

}  // namespace auvplan::cli
