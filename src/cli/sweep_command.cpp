// SPDX-License-Identifier: MIT
// auvplan sweep: every (scenario, algorithm, run) job of a benchmark suite, or one shard of them,
// into a sweep folder (app/sweep.h, results/sweep_results.h).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <charconv>
#include <cstdio>
#include <string>

#include "app/sweep.h"
#include "cli/args.h"
#include "cli/commands.h"
#include "core/error.h"
#include "core/progress.h"
#include "scenario/scenario.h"

namespace auvplan::cli {
namespace {

// "K/N" with 1 <= K <= N.
std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  int k = 0, n = 0;
  bool ok = slash != std::string::npos;
  if (ok) {
    const char* b = text.data();
    const auto r1 = std::from_chars(b, b + slash, k);
    const auto r2 = std::from_chars(b + slash + 1, b + text.size(), n);
    ok = r1.ec == std::errc() && r1.ptr == b + slash && r2.ec == std::errc() &&
         r2.ptr == b + text.size() && n >= 1 && k >= 1 && k <= n;
  }
  if (!ok) {
    throw UsageError(fmt::format("--shard: expected K/N with 1 <= K <= N, got '{}'", text));
  }
  return {k, n};
}

}  // namespace

int run_sweep_command(std::span<const std::string> args) {
  const CommandSpec spec(
      "sweep",
      "auvplan sweep SCENARIO_OR_DIR... [--algorithms ID[,ID...]] [--runs N] [--seed S] "
      "[--shard K/N] [-o DIR] [--threads T] [--evaluations N] [--ompl-time SECONDS] "
      "[--baseline ID] [--profile NAME] [--only ID[,ID...]]",
      "Runs every (scenario, algorithm, run) job of the scenarios named (a folder stands for\n"
      "every *.yaml file directly inside it, by name), or with --shard K/N the K-th of N\n"
      "deterministic slices of them, and saves each job as DIR/jobs/SCENARIO/ALGO-NNN.json as it\n"
      "finishes. Jobs already in DIR are not run again, so an interrupted sweep resumes where it\n"
      "stopped. Then writes DIR/runs.csv (one row per job) and DIR/timings.csv and, once DIR\n"
      "holds every job of the sweep, the statistics: suite.csv, stats.csv (each algorithm\n"
      "against the baseline: success rate, median excess length over the best known, Mann-\n"
      "Whitney U with Holm's correction, Vargha-Delaney A12), ranks.csv (Friedman mean ranks,\n"
      "Nemenyi groups), profiles.csv, ecdf.csv and analysis.json. A reference.csv beside the\n"
      "scenario files gives their best-known lengths. Results do not depend on --threads or\n"
      "--shard (OMPL planners aside, budgeted in wall time); 'auvplan merge' combines shards.\n"
      "Exit status: 0 when the shard's jobs are done; 1 on failure (finished jobs are kept);\n"
      "2 for bad input, in which case nothing is written.",
      {{.name = "algorithms",
        .short_name = 'a',
        .value_name = "ID[,ID...]",
        .help = "algorithms to run: amfa, fa, pso, ga, ompl-rrtconnect, ompl-rrtstar, "
                "ompl-informedrrtstar, ompl-bitstar (default amfa,fa,pso,ga)"},
       {.name = "runs",
        .short_name = 'n',
        .value_name = "N",
        .help = "runs per scenario and algorithm (default 30)"},
       {.name = "seed",
        .short_name = 's',
        .value_name = "S",
        .help = "base seed of every scenario (default: each scenario's planner.seed)"},
       {.name = "shard",
        .value_name = "K/N",
        .help = "run the K-th of N slices of the jobs "
                "(default 1/1, all of them)"},
       {.name = "output",
        .short_name = 'o',
        .value_name = "DIR",
        .help = "sweep folder (default reports/sweep)"},
       {.name = "threads",
        .short_name = 'j',
        .value_name = "T",
        .help = "jobs run at once, 0 = all cores (default 0)"},
       {.name = "evaluations",
        .short_name = 'e',
        .value_name = "N",
        .help = "objective evaluations per run (default: each scenario's)"},
       {.name = "ompl-time",
        .value_name = "SECONDS",
        .help = "wall-time budget of each OMPL run (default: each scenario's "
                "planner.ompl.time_limit_s)"},
       {.name = "baseline",
        .value_name = "ID",
        .help = "algorithm the others are tested against (default: the first)"},
       {.name = "only",
        .value_name = "ID[,ID...]",
        .help = "run only these algorithms' jobs now, the rest of the sweep later into the same "
                "folder (e.g. the wall-time budgeted OMPL planners alone on a quiet machine)"},
       profile_option()});
  const Args parsed = spec.parse(args, 1, 100000);
  if (parsed.help_requested()) {
    std::fputs(spec.help().c_str(), stdout);
    return 0;
  }
  app::SweepOptions o;
  for (const auto& p : parsed.positionals()) o.inputs.emplace_back(p);
  if (parsed.has("algorithms")) {
    o.algorithms = parsed.get_list("algorithms", {}, scenario::algorithm_ids());
  }
  o.runs = static_cast<int>(parsed.get_int("runs", 30, 1, 10000));
  if (parsed.has("seed")) o.seed = parsed.get_u64("seed", 0);
  if (parsed.has("evaluations")) o.evaluations = parsed.get_u64("evaluations", 0);
  if (parsed.has("ompl-time")) o.ompl_time_limit_s = parsed.get_double("ompl-time", 0.0);
  if (parsed.has("shard"))
    std::tie(o.shard_index, o.shard_count) = parse_shard(parsed.get("shard", ""));
  o.output_dir = parsed.get("output", "reports/sweep");
  o.threads = static_cast<unsigned>(parsed.get_int("threads", 0, 0, 1024));
  o.baseline = parsed.get("baseline", "");
  o.profile = get_profile(parsed);
  if (parsed.has("only")) o.only = parsed.get_list("only", {}, scenario::algorithm_ids());
  o.progress = {.style = ProgressStyle::kAuto, .out = stderr};

  const app::SweepOutcome out = app::run_sweep(o);
  const auto& m = out.manifest;
  std::string text = fmt::format(
      "sweep {}/{}: {} scenarios x {} algorithms x {} runs = {} jobs; this shard {}: {} run, {} "
      "already done\n",
      o.shard_index, o.shard_count, m.scenarios.size(), m.algorithms.size(), m.runs, m.job_count(),
      out.jobs_in_shard, out.jobs_run, out.jobs_reused);
  text +=
      fmt::format("  time {:.1f} s (set-up {:.1f} s); planning {:.1f} s, jobs {:.1f} s in all\n",
                  out.seconds, out.setup_seconds, out.plan_seconds, out.job_seconds);
  text += out.complete
              ? fmt::format("  every job is in {}: statistics written ({})\n",
                            o.output_dir.string(), fmt::join(out.written, ", "))
              : fmt::format("  {} of {} jobs in {} (merge the shards for the statistics)\n",
                            out.jobs_present, m.job_count(), o.output_dir.string());
  std::fputs(text.c_str(), stdout);
  return 0;
}

}  // namespace auvplan::cli
