// SPDX-License-Identifier: MIT
// auvplan report: plans and benchmarks what a report needs (or reuses earlier results) and writes
// an HTML page and a Markdown summary (report/report_build.h).
#include <fmt/format.h>

#include <cstdio>
#include <string>

#include "app/build_report.h"
#include "cli/args.h"
#include "cli/commands.h"
#include "cli/figure_flags.h"
#include "core/error.h"
#include "core/progress.h"

namespace auvplan::cli {

int run_report_command(std::span<const std::string> args) {
  const CommandSpec spec(
      "report",
      "auvplan report [SCENARIO...] [--paper] [--suite SWEEP_DIR [--baseline ID]] [-o DIR] "
      "[--threads T] [--runs N] [--force]",
      "Plans every SCENARIO (and with --paper runs the paper's benchmark experiment, its AMFA\n"
      "ablation and path-planning experiments 1 and 2), renders the figures, and writes a static\n"
      "page DIR/index.html (inline CSS, no scripts or external assets; thumbnails link to the\n"
      "PNGs) and a Markdown summary DIR/report.md. Result folders in DIR whose inputs are\n"
      "unchanged (same scenario file, settings and tool version, recorded in\n"
      "report-inputs.json) are reused instead of recomputed; --force recomputes everything.\n"
      "--paper defaults: Tables 2 and 4 with 30 runs, the ablation with 10, and AMFA, FA, PSO\n"
      "and GA with 5 runs each on both experiments, read from scenarios/paper-exp1.yaml and\n"
      "scenarios/paper-exp2.yaml under the current folder (the repository root).\n"
      "--suite SWEEP_DIR puts a complete sweep ('auvplan sweep', 'auvplan merge') on the page:\n"
      "its scenarios and reference lengths, every algorithm against the baseline, Friedman ranks\n"
      "and Nemenyi groups, and the figures performance_profile.png, excess_ecdf.png and\n"
      "suite_overview.png, written into the report folder (default: the sweep folder itself).\n"
      "Progress goes to stderr, a summary to stdout.\n"
      "Exit status: 0 when the report was written (whatever the plans found; the page says),\n"
      "1 on failure, 2 for bad input, in which case nothing is written.",
      with_figure_flags(
          {{.name = "paper",
            .short_name = 0,
            .value_name = "",
            .help = "add the paper's Tables 2 and 4, Figures 5-18 and the AMFA ablation"},
           {.name = "output",
            .short_name = 'o',
            .value_name = "DIR",
            .help = "report folder (default reports/paper with --paper, else reports/report)"},
           {.name = "threads",
            .short_name = 'j',
            .value_name = "T",
            .help = "worker threads, 0 = all cores (default 0); results do not depend on it"},
           {.name = "runs",
            .short_name = 'n',
            .value_name = "N",
            .help = "runs per algorithm of every plan and benchmark (default: each one's own)"},
           {.name = "suite",
            .short_name = 0,
            .value_name = "SWEEP_DIR",
            .help = "a complete sweep folder to report (statistics and suite figures)"},
           {.name = "baseline",
            .short_name = 0,
            .value_name = "ID",
            .help = "with --suite: the algorithm the others are tested against (default: the "
                    "sweep's)"},
           {.name = "force",
            .short_name = 0,
            .value_name = "",
            .help = "recompute everything, even folders whose inputs are unchanged"},
           max_memory_option()}));
  const Args parsed = spec.parse(args, 0, 1000);
  if (parsed.help_requested()) {
    std::fputs(spec.help().c_str(), stdout);
    return 0;
  }

  app::ReportOptions options;
  for (const auto& s : parsed.positionals()) options.scenarios.emplace_back(s);
  options.paper = parsed.flag("paper");
  options.suite_dir = parsed.get("suite", "");
  options.suite_baseline = parsed.get("baseline", "");
  if (parsed.has("baseline") && options.suite_dir.empty()) {
    throw UsageError("--baseline: only with --suite");
  }
  const std::string default_output = options.paper ? "reports/paper"
                                     : !options.suite_dir.empty() && options.scenarios.empty()
                                         ? options.suite_dir.string()
                                         : "reports/report";
  options.output_dir = parsed.get("output", default_output);
  options.threads = static_cast<unsigned>(parsed.get_int("threads", 0, 0, 1024));
  options.runs = static_cast<int>(parsed.get_int("runs", 0, 1, 10000));
  options.force = parsed.flag("force");
  options.figure_flags = figure_flags(parsed);
  options.progress = {.style = ProgressStyle::kAuto, .out = stderr};
  options.command = command_line("report", args);
  apply_max_memory(parsed);

  const app::ReportOutcome outcome = app::build_report(options);

  // --- summary on stdout
  // ---------------------------------------------------------------------------
  const std::string dir = options.output_dir.string();
  std::string text = fmt::format("report: wrote {}/index.html and {}/report.md ({} files in all)\n",
                                 dir, dir, outcome.written.size());
  for (const auto& s : outcome.steps) {
    text += fmt::format(
        "  {:<11} {:<22} {:<8} {}{}, {}\n", s.kind, s.folder, s.reused ? "reused" : "computed",
        s.reason,
        s.figures_written > 0 ? fmt::format(", {} figures", s.figures_written) : std::string(),
        format_duration(s.seconds));
  }
  for (const auto& sc : outcome.model.scenarios) {
    const auto& res = sc.record.result;
    text += fmt::format("  {}: {}\n", sc.folder, res.message);
  }
  text += fmt::format("report: done in {}\n", format_duration(outcome.seconds));
  std::fputs(text.c_str(), stdout);
  return 0;
}

}  // namespace auvplan::cli
