// SPDX-License-Identifier: MIT
// Writes the figures of a plan result folder and of a benchmark folder as PNG files (atomically,
// with provenance tEXt chunks), from values in memory or read back from the folders' files, as a
// FigureSpec resolved once by the caller says.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "figures/common.h"
#include "figures/convergence.h"
#include "figures/spec.h"
#include "render/renderer.h"
#include "results/plan_results.h"
#include "terrain/terrain.h"

namespace auvplan::figures {

/// Which figures to write (how they look is the FigureSpec's).
struct FigureWriteOptions {
  std::vector<std::string> only{};  // file stems to write (see plan_figure_names() and
                                    // bench_figure_names()); empty = all of them
  bool timing_figures = false;      // plans: also write timing_figure_names() (wall-clock
                                    // based, not deterministic); a stem named in `only` is
                                    // written either way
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

/// The figure inputs of a plan record: the featured run first (spec.featured's best run, else the
/// overall best), then — unless spec.other_paths is false — the best run of every other
/// algorithm, each in its series look; endpoints and their problems from the endpoint checks;
/// title, clearance and the provenance footer (runs, evaluations, seed, spec.inputs_key).
PathFigureData plan_figure_data(const results::PlanRecord& record, const FigureSpec& spec = {});

/// One convergence series per optimizer of a plan record (every run's improvement trace); OMPL
/// planners are left out, as their traces count states checked rather than cost evaluations.
std::vector<ConvergenceSeries> plan_convergence_series(const results::PlanRecord& record);

/// Renders the plan figures of `record` over `terrain` (the seabed the plan used) as `spec` says
/// (plan_figure_spec(): camera, exaggeration, colour map, contours, credit, size W × H) and writes
/// them into `result_dir` as STEM.png: terrain3d (W×H), plan_view (W×H), depth_profile (W × H/2,
/// but at least min(H, 240) px tall) and convergence (W × 3H/4), plus length_time (W × 3H/4) when
/// options.timing_figures is set or options.only names it. With an invalid start or goal (no runs)
/// only terrain3d and plan_view are written. Each PNG carries provenance tEXt chunks: title,
/// software version and commit, scenario name and SHA-256, seed, algorithms, result version and
/// commit, and one "auvplan:params:ID" chunk per algorithm with its parameters as compact JSON (as
/// recorded in result.json's request.algorithm_options, population included; "{}" when none are
/// recorded). Every image is rendered before the first file is written. Uses `renderer` when given
/// (one Renderer for all figures), else makes one. Returns the file names written, in order. Throws
/// std::invalid_argument for a bad spec or an unknown stem in options.only, std::runtime_error
/// when rendering or writing fails.
std::vector<std::string> write_plan_figures(const std::filesystem::path& result_dir,
                                            const results::PlanRecord& record,
                                            const terrain::Terrain& terrain, const FigureSpec& spec,
                                            const FigureWriteOptions& options = {},
                                            render::Renderer* renderer = nullptr);

/// `series` with each best cost E turned into the path's excess length over the straight
/// start–goal line in % ((E / (ω1 · |goal − start|) − 1) · 100, eq. 6 with E_D = 0); a cost
/// carrying a collision penalty (E ≥ ω2 · C) is set above `*ceiling`, a power of ten over every
/// feasible value, where the convergence figure draws it on its ceiling line.
std::vector<ConvergenceSeries> excess_length_series(const results::PlanRecord& record,
                                                    std::vector<ConvergenceSeries> series,
                                                    double* ceiling);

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

/// Renders the convergence figure of every (function, range) in `bench_dir`/traces.csv as `spec`
/// says (bench_figure_spec()) and writes them into `output_dir` (empty: `bench_dir`) as
/// bench_figure_names() stems (.png); settings, algorithm names and provenance come from
/// `bench_dir`/summary.json when it is there. Every image is rendered before the first file is
/// written. Returns the file names written. Throws InputError for unreadable input files,
/// std::invalid_argument for a bad spec or stem, std::runtime_error when rendering or writing
/// fails.
std::vector<std::string> write_bench_figures(const std::filesystem::path& bench_dir,
                                             const FigureSpec& spec = bench_figure_spec(),
                                             const FigureWriteOptions& options = {},
                                             render::Renderer* renderer = nullptr,
                                             const std::filesystem::path& output_dir = {});

}  // namespace auvplan::figures
