// SPDX-License-Identifier: MIT
// auvplan merge: the shard folders of one sweep into one folder, byte for byte the one a
// single-process sweep writes (app/sweep.h).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cstdio>
#include <string>

#include "app/sweep.h"
#include "cli/args.h"
#include "cli/commands.h"
#include "core/error.h"

namespace auvplan::cli {

int run_merge_command(std::span<const std::string> args) {
  const CommandSpec spec(
      "merge", "auvplan merge DIR... -o DIR [--baseline ID]",
      "Combines the folders of shards of one sweep ('auvplan sweep --shard K/N') into the\n"
      "output folder: every job file is copied (the first folder holding a job wins), then\n"
      "sweep.json, runs.csv, timings.csv and, when every job of the sweep is there, the\n"
      "statistics are written, so the folder equals a single-process sweep's (timings aside).\n"
      "The output folder may be one of the inputs, or hold jobs of the same sweep already.\n"
      "Exit status: 0 when every job was found; 1 when jobs are missing (the folder is written\n"
      "without statistics; run the missing shards into it, or merge again); 2 for bad input (a\n"
      "folder that is not a sweep or holds another one), in which case nothing is written.",
      {{.name = "output",
        .short_name = 'o',
        .value_name = "DIR",
        .help = "merged folder (required)"},
       {.name = "baseline",
        .value_name = "ID",
        .help = "algorithm the others are tested against (default: the first)"}});
  const Args parsed = spec.parse(args, 1, 100000);
  if (parsed.help_requested()) {
    std::fputs(spec.help().c_str(), stdout);
    return 0;
  }
  if (!parsed.has("output")) throw UsageError("--output: expected a folder (required)");
  app::MergeOptions o;
  for (const auto& p : parsed.positionals()) o.inputs.emplace_back(p);
  o.output_dir = parsed.get("output", "");
  o.baseline = parsed.get("baseline", "");
  const app::MergeOutcome out = app::merge_sweeps(o);
  std::string text =
      fmt::format("merge: {} of {} jobs from {} folder(s), {} copied, in {:.2f} s\n",
                  out.jobs_present, out.jobs_total, o.inputs.size(), out.jobs_copied, out.seconds);
  text += out.complete ? fmt::format("  complete: {} written to {}\n", fmt::join(out.written, ", "),
                                     o.output_dir.string())
                       : fmt::format("  {} jobs missing: no statistics written to {}\n",
                                     out.jobs_total - out.jobs_present, o.output_dir.string());
  std::fputs(text.c_str(), stdout);
  return out.complete ? 0 : 1;
}

}  // namespace auvplan::cli
