// SPDX-License-Identifier: MIT
// auvplan: plan AUV paths over real bathymetry and turn every run into figures and a report.
#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <new>
#include <span>
#include <string>
#include <vector>

#include "cli/args.h"
#include "cli/commands.h"
#include "core/error.h"
#include "core/memory_budget.h"
#include "core/text.h"
#include "core/version.h"

namespace {

struct Command {
  const char* name;
  const char* summary;
  int (*run)(std::span<const std::string>);
};

// Exit status: 0 success, 1 failure, 2 bad input or usage, 3 an output could not be written
// (auvplan::kWriteErrorExitStatus; the output folder is left as it was).
constexpr Command kCommands[] = {
    {"check", "validate scenario files and print them with every default filled in",
     auvplan::cli::run_check_command},
    {"plan", "plan a path for a scenario and write results and figures",
     auvplan::cli::run_plan_command},
    {"bench", "run the paper's benchmark-function experiment (Tables 2 and 4)",
     auvplan::cli::run_bench_command},
    {"render", "re-render the figures of a saved result folder", auvplan::cli::run_render_command},
    {"report", "build an HTML report (the paper's, with --paper)",
     auvplan::cli::run_report_command},
    {"compare", "compare figures and results against golden ones",
     auvplan::cli::run_compare_command},
    {"sweep", "run a benchmark suite's (scenario, algorithm, run) jobs, or a shard of them",
     auvplan::cli::run_sweep_command},
    {"merge", "combine the shard folders of a sweep", auvplan::cli::run_merge_command},
};

void print_help() {
  std::string text = fmt::format(
      "auvplan {} - 3D path planning for an AUV with the modified firefly algorithm\n\n"
      "usage: auvplan <command> [options]\n\ncommands:\n",
      auvplan::version());
  for (const auto& c : kCommands) text += fmt::format("  {:<9} {}\n", c.name, c.summary);
  text += "  help      show this help\n\nRun 'auvplan <command> --help' for a command's options.\n";
  std::fputs(text.c_str(), stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty()) {
    print_help();
    return 2;
  }
  const std::string& name = words[0];
  if (name == "help" || name == "--help" || name == "-h") {
    print_help();
    return 0;
  }
  if (name == "--version") {
    std::printf("auvplan %s (%s)\n", std::string(auvplan::version()).c_str(),
                std::string(auvplan::git_commit()).c_str());
    return 0;
  }
  for (const auto& command : kCommands) {
    if (name != command.name) continue;
    try {
      return command.run(std::span(words).subspan(1));
    } catch (const auvplan::InputError& e) {
      std::fputs(auvplan::cli::error_line(command.name, e.what()).c_str(), stderr);
      return 2;
    } catch (const auvplan::WriteError& e) {
      std::fputs(auvplan::cli::error_line(command.name, e.what()).c_str(), stderr);
      return auvplan::kWriteErrorExitStatus;
    } catch (const std::bad_alloc&) {
      // What ran out was not sized beforehand (grids, frame buffers and images are): say so in
      // words, never as "std::bad_alloc".
      std::fprintf(stderr,
                   "auvplan %s: error: out of memory (the memory budget is %s; --max-memory "
                   "lowers it, smaller inputs need less)\n",
                   command.name, auvplan::fmt_byte_size(auvplan::memory_budget_bytes()).c_str());
      return 1;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "auvplan %s: error: %s\n", command.name, e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "auvplan: unknown command %s (run 'auvplan help' for the list)\n",
               auvplan::quoted_excerpt(name).c_str());
  return 2;
}
