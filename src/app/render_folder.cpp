// SPDX-License-Identifier: MIT
#include "app/render_folder.h"

#include <fmt/format.h>

#include "core/error.h"
#include "render/renderer.h"
#include "results/plan_results.h"
#include "scenario/scenario_loader.h"
#include "scenario/scenario_request.h"
#include "terrain/load_terrain.h"

namespace auvplan::app {
namespace {

namespace fs = std::filesystem;

// The scenario a plan used: the resolved copy stored in result.json, else the file it names.
scenario::Scenario plan_scenario(const fs::path& dir, const results::PlanRecord& record) {
  const auto& pv = record.provenance;
  if (!pv.scenario_yaml.empty()) {
    return scenario::parse_scenario(pv.scenario_yaml,
                                    (dir / "result.json").string() + " (scenario)", dir);
  }
  if (pv.scenario_file.empty()) {
    throw InputError(
        fmt::format("{}: error: provenance: no scenario recorded, cannot rebuild the terrain",
                    (dir / "result.json").string()));
  }
  return scenario::load_scenario(pv.scenario_file);
}

}  // namespace

ResultKind result_kind(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(fmt::format("{}: error: not a folder", dir.string()));
  if (fs::exists(dir / "result.json")) return ResultKind::kPlan;
  if (fs::exists(dir / "traces.csv")) return ResultKind::kBench;
  throw InputError(fmt::format(
      "{}: error: not a result folder (expected result.json from 'auvplan plan' or traces.csv "
      "from 'auvplan bench')",
      dir.string()));
}

std::vector<std::string> figure_stems(ResultKind kind) {
  if (kind == ResultKind::kBench) return figures::bench_figure_names();
  std::vector<std::string> stems = figures::plan_figure_names();
  stems.insert(stems.end(), figures::timing_figure_names().begin(),
               figures::timing_figure_names().end());
  return stems;
}

std::vector<std::string> render_folder(const fs::path& dir, const figures::FigureFlags& flags,
                                       const figures::FigureWriteOptions& options,
                                       std::vector<std::string>* warnings) {
  if (result_kind(dir) == ResultKind::kBench) {
    const figures::FigureSpec spec = figures::bench_figure_spec(flags);
    render::Renderer renderer;
    return figures::write_bench_figures(dir, spec, options, &renderer);
  }
  const results::PlanRecord record = results::load_plan_results(dir);
  scenario::Scenario sc = plan_scenario(dir, record);
  if (record.legacy_geography) {
    // Planned before frame.projection and ETOPO5 georeferencing existed: in the legacy frame.
    sc.projection = Projection::kEquirectangular;
    if (auto* etopo5 = std::get_if<terrain::Etopo5Source>(&sc.bathymetry)) {
      etopo5->georeferencing = terrain::Etopo5Georeferencing::kFileAxis;
    }
  }
  const figures::FigureSpec spec = figures::plan_figure_spec(sc.render, sc.bathymetry, flags);
  if (sc.horizontal_compression != record.result.horizontal_compression) {
    throw InputError(fmt::format(
        "{}: error: the recorded scenario's horizontal compression {} differs from the result's "
        "{}",
        (dir / "result.json").string(), sc.horizontal_compression,
        record.result.horizontal_compression));
  }
  terrain::GridInfo info;
  const terrain::Terrain terrain =
      terrain::load_terrain(sc.bathymetry, scenario::planning_frame(sc), &info);
  if (warnings != nullptr) warnings->insert(warnings->end(), info.warnings.begin(), info.warnings.end());
  render::Renderer renderer;
  return figures::write_plan_figures(dir, record, terrain, spec, options, &renderer);
}

}  // namespace auvplan::app
