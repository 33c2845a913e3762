// SPDX-License-Identifier: MIT
// `auvplan bench`: the paper's benchmark-function experiment (Tables 2 and 4).
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>

#include "app/run_bench.h"
#include "cli/args.h"
#include "cli/commands.h"
#include "cli/figure_flags.h"
#include "cli/output.h"
#include "core/error.h"
#include "core/parallel.h"
#include "figures/writers.h"
#include "optim/benchmark_functions.h"
#include "optim/optimizer.h"
#include "peers/peer_ids.h"
#include "results/bench_results.h"

namespace auvplan::cli {
namespace {

const CommandSpec& bench_spec() {
  static const CommandSpec spec(
      "bench", "auvplan bench [options]",
      "Runs AMFA, basic FA, PSO and GA on the paper's six test functions (Liu et al. 2015, section "
      "5.1)\n"
      "and writes runs.csv, traces.csv, tables.csv, table2.md, table4.md and summary.json with "
      "the\n"
      "paper's values beside ours, and one convergence figure per function and range (the paper's\n"
      "Figures 5-16: fig05_sphere_small.png ... fig16_zakharov_wide.png). Results are identical "
      "for\n"
      "any --threads. The output folder changes as a whole (written beside it, then swapped in);\n"
      "exit status 3 when it cannot be written, and it is then left as it was.",
      with_figure_flags({
          {"functions", 0, "LIST",
           "comma-separated: sphere,rosenbrock,rastrigin,griewank,ackley,zakharov (default: all)"},
          {"ranges", 0, "LIST", "small (Table 1), wide (Table 3) or both (default: small,wide)"},
          {"algorithms", 0, "LIST", "comma-separated: amfa,fa,pso,ga (default: all)"},
          {"runs", 0, "N", "independent runs per algorithm and function (default: 30)"},
          {"evaluations", 0, "N", "objective evaluations per run (default: 60000)"},
          {"dimension", 0, "D", "dimension of the test functions (default: 30)"},
          {"population", 0, "M", "fireflies / particles / individuals (default: 40)"},
          {"seed", 0, "S", "base seed (default: 1)"},
          {"threads", 0, "T", "worker threads, 0 = all cores (default: 0)"},
          {"shift", 0, "", "move every optimum to a random point inside the range (CEC style)"},
          {"ablation", 0, "", "run AMFA and its variants instead of the four algorithms"},
          {"pagmo", 0, "LIST",
           "also run pagmo2 algorithms as extra columns (a different implementation, "
           "docs/peers.md): "
           "pagmo-pso,pagmo-sga,pagmo-de,pagmo-cmaes (default: none)"},
          {"output", 'o', "DIR", "output folder (default: reports/bench)"},
          {"no-figures", 0, "",
           "write tables and traces only; render later with 'auvplan render DIR'"},
          max_memory_option(),
      }));
  return spec;
}

}  // namespace

int run_bench_command(std::span<const std::string> words) {
  const CommandSpec& spec = bench_spec();
  const Args args = spec.parse(words, 0, 0);
  if (args.help_requested()) {
    std::fputs(spec.help().c_str(), stdout);
    return 0;
  }
  apply_max_memory(args);
  const figures::FigureSpec bench_spec = figures::bench_figure_spec(figure_flags(args));

  app::BenchSettings settings;
  std::vector<std::string> function_ids;
  for (const auto f : optim::all_test_functions())
    function_ids.emplace_back(optim::test_function_id(f));
  settings.functions = args.get_list("functions", function_ids, function_ids);
  settings.ranges = args.get_list("ranges", {"small", "wide"}, {"small", "wide"});
  settings.ablation = args.flag("ablation");
  if (settings.ablation && args.has("algorithms")) {
    throw UsageError("--ablation runs the AMFA variants; it cannot be combined with --algorithms");
  }
  settings.algorithms = args.get_list("algorithms", optim::optimizer_ids(), optim::optimizer_ids());
  settings.runs = static_cast<int>(args.get_int("runs", 30, 1, 100000));
  settings.evaluations =
      static_cast<std::uint64_t>(args.get_int("evaluations", 60000, 1, 1'000'000'000'000));
  settings.dimension = static_cast<std::size_t>(args.get_int("dimension", 30, 2, 100000));
  settings.population = static_cast<int>(args.get_int("population", 40, 2, 1000000));
  settings.seed = args.get_u64("seed", 1);
  settings.threads = static_cast<unsigned>(args.get_int("threads", 0, 0, 4096));
  settings.shifted = args.flag("shift");
  settings.pagmo = args.get_list("pagmo", {}, peers::pagmo_algorithm_ids());
  app::BenchJob job = app::make_bench(settings);
  const std::filesystem::path out_dir = args.get("output", "reports/bench");
  if (std::filesystem::exists(out_dir) && !std::filesystem::is_directory(out_dir)) {
    throw InputError(
        fmt::format("{}: error: output path exists and is not a folder", out_dir.string()));
  }

  // Locked before the runs, so a second writer is turned away at once, not after the experiment.
  FolderTransaction out = begin_output(out_dir, command_line("bench", words));
  results::BenchData& data = job.data;
  const int runs = settings.runs;
  const std::size_t groups = data.spec.algorithms.size() * data.spec.problems.size();
  std::fprintf(
      stderr,
      "bench: %zu algorithms x %zu functions x %d runs x %llu evaluations, D=%zu, %u threads%s\n",
      data.spec.algorithms.size(), data.spec.problems.size(), runs,
      static_cast<unsigned long long>(settings.evaluations), settings.dimension,
      resolve_thread_count(settings.threads), settings.shifted ? ", shifted optima" : "");
  std::map<std::size_t, int> done_per_group;
  std::size_t groups_done = 0;
  const auto start = std::chrono::steady_clock::now();
  app::run_bench(job, [&](const optim::RunRecord& rec, std::size_t, std::size_t) {
    const std::size_t group = rec.algorithm * data.spec.problems.size() + rec.problem;
    if (++done_per_group[group] < runs) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "[%zu/%zu] %s %s done (%.1f s)\n", ++groups_done, groups,
                 data.spec.algorithms[rec.algorithm].label.c_str(),
                 data.spec.problems[rec.problem].key.c_str(), elapsed);
  });
  if (!job.pagmo.empty()) {
    std::fprintf(stderr, "bench: pagmo2 %zu algorithms done (%.1f s)\n", job.pagmo.size(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::vector<std::string> files;
  write_output(out, [&](const std::filesystem::path& dir) {
    files = results::write_bench_outputs(dir, data);
    if (!args.flag("no-figures")) {
      for (const auto& f : figures::write_bench_figures(dir, bench_spec)) files.push_back(f);
    }
  });
  std::printf("bench: %zu runs in %.2f s wall\n", data.records.size(), seconds);
  for (const auto& f : files) std::printf("wrote %s\n", (out_dir / f).string().c_str());
  return 0;
}

}  // namespace auvplan::cli
