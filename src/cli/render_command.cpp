// SPDX-License-Identifier: MIT
// auvplan render: re-render the figures of a saved plan result folder or benchmark folder, without
// planning or benchmarking again.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "cli/args.h"
#include "cli/commands.h"
#include "core/error.h"
#include "render/renderer.h"
#include "report/figure_writers.h"
#include "report/plan_results.h"
#include "scenario/scenario_loader.h"
#include "terrain/load_terrain.h"

namespace auvplan::cli {
namespace {

namespace fs = std::filesystem;

// The scenario a plan used: the resolved copy stored in result.json (CLI overrides included,
// bathymetry paths absolute), else the file it names.
scenario::Scenario plan_scenario(const fs::path& dir, const report::PlanRecord& record) {
  const auto& pv = record.provenance;
  if (!pv.scenario_yaml.empty()) {
    return scenario::parse_scenario(pv.scenario_yaml, (dir / "result.json").string() + " (scenario)", dir);
  }
  if (pv.scenario_file.empty()) {
    throw InputError(fmt::format("{}: error: provenance: no scenario recorded, cannot rebuild the terrain",
                                 (dir / "result.json").string()));
  }
  return scenario::load_scenario(pv.scenario_file);
}

}  // namespace

int run_render_command(std::span<const std::string> args) {
  const CommandSpec spec(
      "render",
      "auvplan render RESULT_DIR [--only NAME[,NAME...]] [--width W] [--height H] [--timing-figures]",
      "Re-renders the figures of a result folder from its saved files, without planning or\n"
      "benchmarking again. A plan folder (with result.json, from 'auvplan plan') gets\n"
      "terrain3d.png, plan_view.png, depth_profile.png and convergence.png; the terrain is rebuilt\n"
      "from the scenario recorded in result.json. A benchmark folder (with traces.csv, from\n"
      "'auvplan bench') gets one convergence figure per function and range, fig05_sphere_small.png\n"
      "... fig16_zakharov_wide.png (the paper's Figures 5-16). Existing figures are replaced.\n"
      "With --timing-figures a plan folder also gets length_time.png (path length against wall\n"
      "time per run), which depends on the machine's speed and is left out by default.\n"
      "Exit status: 0 on success, 2 for bad input (nothing is written), 1 when rendering fails.",
      {{.name = "only", .short_name = 0, .value_name = "NAME[,NAME...]",
        .help = "figures to write, by file name without .png (default: all)"},
       {.name = "width", .short_name = 'W', .value_name = "W",
        .help = "image width in pixels (default: the scenario's, 1200 for benchmark figures)"},
       {.name = "height", .short_name = 'H', .value_name = "H",
        .help = "image height in pixels (default: the scenario's, 800 for benchmark figures)"},
       {.name = "timing-figures",
        .help = "plan folders: also write the wall-clock figures (length_time)"}});
  const Args parsed = spec.parse(args, 1, 1);
  if (parsed.help_requested()) {
    std::fputs(spec.help().c_str(), stdout);
    return 0;
  }
  const fs::path dir = parsed.positionals()[0];
  report::FigureWriteOptions options;
  options.width_px = static_cast<int>(parsed.get_int("width", 0, 16, 16384));
  options.height_px = static_cast<int>(parsed.get_int("height", 0, 16, 16384));

  if (!fs::is_directory(dir)) {
    throw InputError(fmt::format("{}: error: not a folder", dir.string()));
  }
  const bool is_plan = fs::exists(dir / "result.json");
  const bool is_bench = !is_plan && fs::exists(dir / "traces.csv");
  if (!is_plan && !is_bench) {
    throw InputError(fmt::format(
        "{}: error: not a result folder (expected result.json from 'auvplan plan' or traces.csv "
        "from 'auvplan bench')",
        dir.string()));
  }
  std::vector<std::string> known = is_plan ? report::plan_figure_names() : report::bench_figure_names();
  if (is_plan) {
    known.insert(known.end(), report::timing_figure_names().begin(), report::timing_figure_names().end());
  }
  options.only = parsed.get_list("only", {}, known);
  options.timing_figures = parsed.flag("timing-figures");

  std::vector<std::string> written;
  if (is_plan) {
    // --- all input is read and validated before anything is rendered or written ---------------
    const report::PlanRecord record = report::load_plan_results(dir);
    const scenario::Scenario sc = plan_scenario(dir, record);
    if (sc.horizontal_compression != record.result.horizontal_compression) {
      throw InputError(fmt::format(
          "{}: error: the recorded scenario's horizontal compression {} differs from the result's {}",
          (dir / "result.json").string(), sc.horizontal_compression, record.result.horizontal_compression));
    }
    terrain::GridInfo info;
    const terrain::Terrain terrain =
        terrain::load_terrain(sc.bathymetry, sc.region, sc.horizontal_compression, &info);
    for (const auto& w : info.warnings) std::fprintf(stderr, "%s\n", w.c_str());
    render::Renderer renderer;
    written = report::write_plan_figures(dir, record, terrain, sc.render, options, &renderer);
  } else {
    render::Renderer renderer;
    written = report::write_bench_figures(dir, options, &renderer);
  }
  std::string text;
  for (const std::string& name : written) text += (dir / name).string() + "\n";
  if (written.empty()) text = "no figures to write\n";
  std::fputs(text.c_str(), stdout);
  return 0;
}

}  // namespace auvplan::cli
