// SPDX-License-Identifier: MIT
// The figures of a benchmark suite's sweep (results/sweep_analysis.h): Dolan–Moré performance
// profiles, the empirical CDF of the excess length over every (scenario, run), and an overview of
// small maps, one per scenario, with its obstacles and best path.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/geo.h"
#include "render/canvas.h"
#include "render/chart.h"
#include "render/renderer.h"
#include "results/sweep_analysis.h"
#include "terrain/terrain.h"

namespace auvplan::figures {

/// Size and titles of a suite chart.
struct SuiteChartOptions {
  int width_px = 1400;  // image size, pixels, each in [16, 16384]
  int height_px = 900;
  std::string title{};     // "" = the figure's own
  std::string subtitle{};  // appended to the figure's own second line
  /// Throws std::invalid_argument naming the field ("suite_chart.width_px must be …").
  void validate() const;
};

/// A drawn suite chart.
struct SuiteChartFigure {
  render::Canvas canvas;
  render::ChartLayout layout;
};

/// Performance profiles of `analysis` (Dolan & Moré 2002): for each algorithm, the share of
/// scenarios whose median length is within a factor τ of the best algorithm's median there,
/// against τ on a log axis from 1 to a little beyond the largest finite ratio, as step lines in
/// the algorithm's colour. A curve's height at τ = 1 is the share of scenarios the algorithm wins;
/// where it levels off is the share it solves at all (median run feasible). Throws
/// std::invalid_argument for bad options or an analysis without scenarios.
SuiteChartFigure performance_profile_figure(const results::SweepAnalysis& analysis,
                                            const SuiteChartOptions& options = {});

/// The empirical CDF of the excess length (percent over each scenario's reference) over every
/// (scenario, run) pair, one step line per algorithm, excess on a log axis (runs within 0.1 % of
/// the reference, or shorter, drawn at 0.1 %, and the subtitle says how many). A curve never
/// reaches 1 when runs failed: its final height is the algorithm's success rate over the suite.
/// Throws std::invalid_argument for bad options or an analysis without runs.
SuiteChartFigure excess_ecdf_figure(const results::SweepAnalysis& analysis,
                                    const SuiteChartOptions& options = {});

/// One small map of the overview.
struct SuiteMap {
  std::string title{};     // the scenario's name
  std::string subtitle{};  // e.g. "239 km straight · best 257 km (+7.8 %) · GA"
  const terrain::Terrain* terrain = nullptr;  // its seabed (not owned, must outlive the call)
  double obstacle_depth_m = 0.0;              // seabed shallower than this is drawn as an obstacle
  std::vector<GeoPoint> path{};               // the best path, start to goal; empty = none feasible
  render::Color path_color{};                 // its algorithm's colour
  GeoPoint start{}, goal{};                   // end points
};

/// Options of the overview.
struct SuiteOverviewOptions {
  int columns = 4;          // maps per row, [1, 16]
  int tile_width_px = 460;  // size of one map with its title, pixels, [120, 4096]
  int tile_height_px = 400;
  std::string colormap = "deep";  // depth_colormap() id
  std::string title = "Benchmark suite: every scenario with its best path";
  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

/// A grid of small maps, one per scenario in the order given: the seabed in depth colours
/// (each map its own range, shallow light, deep dark), the obstacles (seabed shallower than
/// obstacle_depth_m) in grey, the straight line from start to goal dashed, the best path in its
/// algorithm's colour on a white casing, start (black) and goal (red); title and subtitle above
/// each map, and one legend row under the figure's title. Throws std::invalid_argument for bad
/// options, no maps, or a map without terrain.
render::Canvas suite_overview_figure(const std::vector<SuiteMap>& maps,
                                     const SuiteOverviewOptions& options = {});

/// Stems of the suite figures: performance_profile, excess_ecdf, suite_overview.
const std::vector<std::string>& suite_figure_names();

/// Renders the three suite figures (maps as in suite_overview_figure()) and writes them into
/// `dir` as STEM.png with provenance tEXt chunks (title, software, the sweep id). Every image is
/// rendered before the first is written. Uses `renderer` when given. Returns the file names.
/// Throws as the figures do, std::runtime_error when rendering or writing fails.
std::vector<std::string> write_suite_figures(const std::filesystem::path& dir,
                                             const results::SweepAnalysis& analysis,
                                             const std::vector<SuiteMap>& maps,
                                             const std::string& sweep_id,
                                             render::Renderer* renderer = nullptr);

}  // namespace auvplan::figures
