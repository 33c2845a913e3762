// SPDX-License-Identifier: MIT
// Writes the figures of a plan result folder and of a benchmark folder as PNG files (atomically,
// with provenance tEXt chunks), from values in memory or read back from the folders' files.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "render/renderer.h"
#include "figures/common.h"
#include "figures/convergence.h"
#include "results/plan_results.h"
#include "scenario/scenario.h"
#include "terrain/terrain.h"

namespace auvplan::figures {

/// What to write and at what size.
struct FigureWriteOptions {
  std::vector<std::string> only{};  // file stems to write (see plan_figure_names() and
                                    // bench_figure_names()); empty = all of them
  int width_px = 0;                 // image width, pixels, 0 or [16, 16384]; 0 = the scenario's
                                    // render.width_px for plans, 1200 for benchmark figures
  int height_px = 0;                // image height, pixels, as width_px (bench default 800)
  bool timing_figures = false;      // plans: also write timing_figure_names() (wall-clock
                                    // based, not deterministic); a stem named in `only` is
                                    // written either way
  /// Throws std::invalid_argument naming the field ("figures.width_px must be …").
  void validate() const;
};

/// Stems of the plan figures, in writing order: terrain3d, plan_view, depth_profile, convergence.
const std::vector<std::string>& plan_figure_names();

/// Stems of the plan figures drawn from wall-clock times: {"length_time"} (path length against
/// run time, figure_length_time.h). Their pixels change from run to run, so they are kept out of
/// plan_figure_names() and the golden comparison; see FigureWriteOptions::timing_figures.
const std::vector<std::string>& timing_figure_names();

/// Stems of the benchmark figures in the paper's order: fig05_sphere_small … fig10_zakharov_small
/// (Figures 5–10, small ranges), fig11_sphere_wide … fig16_zakharov_wide (Figures 11–16).
const std::vector<std::string>& bench_figure_names();

/// The figure inputs of a plan record: the overall best run first (primary), then the best run of
/// every other algorithm; endpoints from the endpoint checks; title, clearance and `credit`.
PathFigureData plan_figure_data(const results::PlanRecord& record, const std::string& credit = {});

/// One convergence series per optimizer of a plan record (every run's improvement trace); OMPL
/// planners are left out, as their traces count states checked rather than cost evaluations.
std::vector<ConvergenceSeries> plan_convergence_series(const results::PlanRecord& record);

/// A data credit line for a bathymetry source ("Bathymetry: ETOPO5 (NOAA NGDC 1988)").
std::string bathymetry_credit(const terrain::BathymetrySource& source);

/// Renders the plan figures of `record` over `terrain` (the seabed the plan used) with the
/// scenario's `settings` (camera, exaggeration, colour map, contours, size) and writes them into
/// `result_dir` as STEM.png: terrain3d (W×H), plan_view (W×H), depth_profile (W × H/2, but at
/// least min(H, 240) px tall) and
/// convergence (W × 3H/4), plus length_time (W × 3H/4) when options.timing_figures is set or
/// options.only names it. With an invalid start or goal (no runs) only terrain3d and plan_view
/// are written. Each PNG carries provenance tEXt chunks: title, software version and commit,
/// scenario name and SHA-256, seed, algorithms, result version and commit, and one
/// "auvplan:params:ID" chunk per algorithm with its parameters as compact JSON (as recorded in
/// result.json's request.algorithm_options, population included; "{}" when none are recorded). Every image is rendered before the first file is written. Uses `renderer` when
/// given (one Renderer for all figures), else makes one. Returns the file names written, in
/// order. Throws std::invalid_argument for bad options or an unknown stem in options.only,
/// std::runtime_error when rendering or writing fails.
std::vector<std::string> write_plan_figures(const std::filesystem::path& result_dir,
                                            const results::PlanRecord& record,
                                            const terrain::Terrain& terrain,
                                            const scenario::RenderSettings& settings,
                                            const FigureWriteOptions& options = {},
                                            render::Renderer* renderer = nullptr);

/// The convergence traces of one benchmark function and range (a traces.csv group).
struct BenchTraceSet {
  std::string function;                   // "sphere" …
  std::string range;                      // "small" | "wide"
  std::vector<ConvergenceSeries> series;  // one per algorithm label, in file order
};

/// Reads a `auvplan bench` traces.csv (algorithm,function,range,run,evaluations,best) into one set
/// per (function, range) in the paper's order. Throws InputError "PATH:LINE: error: …" for a
/// missing file, a wrong header, a malformed row or an unknown function or range.
std::vector<BenchTraceSet> load_bench_traces(const std::filesystem::path& traces_csv);

/// Renders the convergence figure of every (function, range) in `bench_dir`/traces.csv and writes
/// them into `output_dir` (empty: `bench_dir`) as bench_figure_names() stems (.png); settings,
/// algorithm names and provenance come from `bench_dir`/summary.json when it is there. Every image is rendered
/// before the first file is written. Returns the file names written. Throws InputError for
/// unreadable input files, std::invalid_argument for bad options, std::runtime_error when
/// rendering or writing fails.
std::vector<std::string> write_bench_figures(const std::filesystem::path& bench_dir,
                                             const FigureWriteOptions& options = {},
                                             render::Renderer* renderer = nullptr,
                                             const std::filesystem::path& output_dir = {});

}  // namespace auvplan::figures
