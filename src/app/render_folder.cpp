// SPDX-License-Identifier: MIT
#include "app/render_folder.h"

#include <fmt/format.h>

#include "core/error.h"
#include "core/output_folder.h"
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
  if (!fs::is_directory(dir))
    throw InputError(fmt::format("{}: error: not a folder", dir.string()));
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
                                       std::vector<std::string>* warnings,
                                       const std::string& command) {
  const ResultKind kind = result_kind(dir);
  // Locked before it is read, so no other writer changes it between the two; read from `dir`
  // itself (messages name it), written into the staging copy.
  FolderTransaction tx = FolderTransaction::begin(dir, {.carry_outputs = true, .command = command});
  auto note = [warnings](const std::vector<std::string>& lines) {
    if (warnings != nullptr) warnings->insert(warnings->end(), lines.begin(), lines.end());
  };
  note(tx.warnings());
  auto commit = [&tx, &note] { note(tx.commit()); };
  std::vector<std::string> written;
  if (kind == ResultKind::kBench) {
    render::Renderer renderer;
    written = figures::write_bench_figures(dir, figures::bench_figure_spec(flags), options,
                                           &renderer, tx.staging());
    commit();
    return written;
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
  note(info.warnings);
  render::Renderer renderer;
  written = figures::write_plan_figures(tx.staging(), record, terrain, spec, options, &renderer);
  commit();
  return written;
}

}  // namespace auvplan::app
