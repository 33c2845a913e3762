// SPDX-License-Identifier: MIT
// What a report shows, as plain values gathered from result folders on disk. The HTML page
// (page_html.h) and the Markdown summary (page_markdown.h) are both rendered from it, so they
// always agree, and a report can be rebuilt from existing folders without re-running anything.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "results/bench_readers.h"
#include "results/plan_results.h"
#include "results/sweep_analysis.h"
#include "scenario/scenario.h"

namespace auvplan::report {

/// One figure of the report.
struct FigureRef {
  std::string
      file;  // path relative to the report folder, '/'-separated ("paper-exp1/plan_view.png")
  std::string title;     // "Figure 17: terrain and path in 3D"
  std::string caption;   // what it shows: the figure's own Description (written from what it
                         // draws), else a fixed sentence
  std::string alt;       // the image's alt text, naming the figure and its subject
  bool has_svg = false;  // a vector copy (same stem, .svg) lies beside it
  int width_px = 0;      // the PNG's size (from its header); 0 when the file is missing
  int height_px = 0;
  bool exists =
      false;  // the file is there (a missing figure is shown as such, not as a broken image)
};

/// One planned scenario.
struct ScenarioReport {
  std::string id;      // folder name, also the page anchor ("paper-exp1")
  std::string folder;  // result folder relative to the report folder ("paper-exp1")
  std::string title;   // section heading ("Experiment 1 (paper Figure 17)" or the scenario name)
  std::string description;     // the scenario's description, may be empty
  std::string inputs_key;      // the reuse key of the folder (report_inputs.h)
  bool reused = false;         // results taken from an earlier run rather than recomputed
  results::PlanRecord record;  // the result folder's content
  std::optional<scenario::Scenario> scenario;  // the resolved scenario of result.json, parsed
                                               // (nullopt if it no longer parses)
  std::vector<results::BenchAlgorithmInfo>
      algorithm_parameters;        // the algorithms run, with their
                                   // parameters as result.json lists them
  std::vector<FigureRef> figures;  // terrain3d, plan_view, depth_profile, convergence
  std::vector<std::string> files;  // data files of the best run, relative to the report folder
};

/// One benchmark folder (the paper's experiment or the AMFA ablation).
struct BenchReport {
  std::string folder;      // relative to the report folder ("bench", "ablation")
  std::string inputs_key;  // the reuse key of the folder
  bool reused = false;
  results::BenchSummaryInfo summary;         // settings and algorithms
  std::vector<results::BenchTableRow> rows;  // tables.csv
  std::vector<FigureRef> figures;            // Figures 5–16 (empty for the ablation)
  std::vector<std::string> files;  // data files in the folder, relative to the report folder
};

/// A benchmark suite's sweep (`auvplan report --suite DIR`).
struct SuiteReport {
  std::string folder;               // the sweep folder relative to the report folder, '/'-
                                    // separated ("" when the page is written into it)
  results::SweepManifest manifest;  // its sweep.json
  results::SweepAnalysis analysis;  // the statistics of its jobs
  std::vector<FigureRef> figures;   // performance profile, excess ECDF, overview
  std::vector<std::string> files;   // its tables, relative to the report folder
};

/// The whole report.
struct ReportModel {
  std::string title;             // page title
  bool paper = false;            // the paper's report (Tables 2 and 4, Figures 5–18, ablation)
  std::string tool_version;      // auvplan version
  std::string git_commit;        // commit the binary was built from
  std::string command;           // the command that made the report, for the reader to re-run
  std::string results_doc_href;  // docs/results.md relative to the report folder, when the
                                 // sources were found beside the scenarios; empty = not linked
  std::optional<BenchReport> bench;        // paper: Tables 2 and 4, Figures 5–16
  std::optional<BenchReport> ablation;     // paper: the AMFA ablation
  std::optional<BenchReport> pagmo_bench;  // paper: our PSO and GA beside pagmo2's algorithms
  std::optional<SuiteReport> suite;        // --suite: a benchmark suite's sweep
  std::vector<ScenarioReport> scenarios;
};

/// Reads the plan result folder `report_dir`/`folder` (load_plan_results plus the algorithm
/// parameters of result.json) and refers to its figures (plan_figure_names(), present or not).
/// `paper_figure` > 0 names the paper figure its 3D view reproduces (17, 18). Throws InputError
/// for an unreadable folder.
ScenarioReport load_scenario_report(const std::filesystem::path& report_dir,
                                    const std::string& folder, std::string title,
                                    int paper_figure = 0);

/// Reads the benchmark folder `report_dir`/`folder` (tables.csv, summary.json) and, when
/// `with_figures`, refers to its Figures 5–16 (bench_figure_names()). Throws InputError for an
/// unreadable folder.
BenchReport load_bench_report(const std::filesystem::path& report_dir, const std::string& folder,
                              bool with_figures);

/// Size of a PNG from its IHDR chunk, or nullopt when the file is missing or not a PNG.
std::optional<std::pair<int, int>> png_size(const std::filesystem::path& file);

/// A FigureRef for `file` (relative to `report_dir`), with its size and existence filled in.
FigureRef make_figure_ref(const std::filesystem::path& report_dir, const std::string& file,
                          std::string title, std::string caption);

/// Display name of an algorithm id or label ("AMFA", "Basic FA", "PSO", "GA"; other labels as
/// written).
std::string algorithm_display_name(const std::string& id);

/// The table rows of one range set ("small" or "wide") and one algorithm label, or nullptr.
const results::BenchTableRow* find_table_row(const BenchReport& bench, const std::string& range,
                                             const std::string& function,
                                             const std::string& algorithm);

/// What distinguishes an ablation variant from the first (base) algorithm of `summary`: the
/// options that differ, as "autonomous_flight = false"; "the default AMFA" for the base itself.
std::string variant_description(const results::BenchSummaryInfo& summary,
                                const results::BenchAlgorithmInfo& variant);

/// Functions of a benchmark in the paper's order, as they appear in its rows.
std::vector<std::string> bench_functions(const BenchReport& bench);

/// Display name of a test function id ("Sphere"), or the id itself when unknown.
std::string function_display_name(const std::string& id);

}  // namespace auvplan::report
