// SPDX-License-Identifier: MIT
// `auvplan report`: runs what a report needs (plans, the benchmark experiment, the AMFA ablation,
// their figures) or reuses result folders whose inputs are unchanged, then writes index.html and
// report.md.
//
// Report folder layout:
//   DIR/index.html, DIR/report.md     the page and its Markdown summary
//   DIR/bench/                        --paper: `auvplan bench` outputs and Figures 5–16
//   DIR/ablation/                     --paper: `auvplan bench --ablation` outputs
//   DIR/peers-bench/                  --paper: our PSO and GA beside pagmo2's four (bench --pagmo)
//   DIR/<scenario name>/              a plan result folder (results/plan_results.h) and its figures
//   DIR/performance_profile.png, excess_ecdf.png, suite_overview.png
//                                     --suite: the suite figures (figures/suite.h); the sweep's
//                                     tables stay in its folder, which may be DIR itself
// Every result folder also holds report-inputs.json (results/result_inputs.h), written last.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/progress.h"
#include "figures/spec.h"
#include "report/model.h"
#include "scenario/scenario.h"

namespace auvplan::app {

/// What `--paper` runs when the user does not override it (Liu et al. 2015, section 5).
struct PaperReportSettings {
  int bench_runs = 30;     // runs per algorithm and function of Tables 2 and 4 (the paper's 30)
  int ablation_runs = 10;  // runs per AMFA variant and function of the ablation (fewer than the
                           // tables' 30 to keep the paper report within its time budget)
  int plan_runs = 5;       // runs per algorithm of each path-planning experiment
  int pagmo_runs = 3;      // runs per algorithm and function of the pagmo2 cross-check: pagmo2's
                           // CMA-ES costs ~0.2 s per run, so 30 runs would take minutes
                           // (docs/peers.md has the 30-run comparison and its command)
  std::vector<std::string> pagmo_algorithms = {
      "pagmo-pso", "pagmo-sga", "pagmo-de", "pagmo-cmaes"};  // beside our PSO and GA; empty = none
  // Compared on the paths: the paper's four, then the OMPL peers at AMFA's wall time (simplified).
  std::vector<std::string> plan_algorithms = {
      "amfa",        "fa", "pso", "ga", "ompl-rrtconnect", "ompl-rrtstar", "ompl-informedrrtstar",
      "ompl-bitstar"};
  scenario::OmplSettings plan_ompl = {.match_time_of = "amfa", .simplify = true};
};

/// What to report.
struct ReportOptions {
  std::vector<std::filesystem::path> scenarios;  // scenario files, in page order (may be empty
                                                 // with `paper`)
  bool paper = false;  // add the paper's benchmark tables, Figures 5–16,
                       // the ablation and experiments 1 and 2
  std::filesystem::path paper_scenario_dir = "scenarios";  // holds paper-exp1.yaml, paper-exp2.yaml
  PaperReportSettings paper_settings;                      // see PaperReportSettings
  std::filesystem::path output_dir;     // report folder, created if missing; non-empty
  unsigned threads = 0;                 // worker threads, 0 = all cores; never changes results
  int runs = 0;                         // runs per algorithm of every plan and benchmark,
                                        // >= 0; 0 = each one's default
  bool force = false;                   // recompute even when a folder could be reused
  figures::FigureFlags figure_flags{};  // --format, --width-mm, --dpi of every figure
  std::filesystem::path suite_dir{};    // a complete sweep folder (app/sweep.h) to put on the page:
                                        // its statistics, tables and suite figures; empty = none
  std::string suite_baseline{};         // the suite's baseline; "" = the sweep's (analysis.json),
                                        // else its first algorithm
  ProgressOptions progress;             // where and how progress is shown
  std::string command;                  // the command line, shown on the page
  /// Throws UsageError: no scenario, no `paper` and no suite, an empty output folder, negative
  /// runs.
  void validate() const;
};

/// One piece of work of a report and what happened to it.
struct ReportStep {
  std::string kind{};       // "bench", "ablation" or "plan"
  std::string folder{};     // result folder, relative to the report folder
  bool reused = false;      // results were reused (figures may still have been rendered)
  std::string reason{};     // why it was recomputed ("inputs changed (scenario file)") or reused
  int figures_written = 0;  // PNGs rendered in this step
  double seconds = 0.0;     // wall-clock time of the step
};

/// What build_report() did.
struct ReportOutcome {
  report::ReportModel model;         // what the page shows
  std::vector<ReportStep> steps;     // in the order they ran
  std::vector<std::string> written;  // every file written, relative to the report folder
  double seconds = 0.0;              // wall-clock time of everything
};

/// Builds the report. Every scenario is loaded and every setting validated before anything is
/// written (bad input leaves no output). Folders are reused when their report-inputs.json key
/// matches and their files are present (missing figures alone are re-rendered from the saved
/// results); otherwise the work is redone. Throws InputError for bad input (a scenario error, two
/// scenarios with the same name, an output path that is a file), UsageError for bad options, and
/// std::runtime_error when planning, rendering or writing fails.
ReportOutcome build_report(const ReportOptions& options);

}  // namespace auvplan::app
