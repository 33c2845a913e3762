// SPDX-License-Identifier: MIT
// auvplan check: validate scenario files and print each resolved (every default filled in).
#include <cstdio>
#include <string>

#include "cli/args.h"
#include "cli/commands.h"
#include "core/error.h"
#include "scenario/scenario_loader.h"

namespace auvplan::cli {

int run_check_command(std::span<const std::string> args) {
  const CommandSpec spec(
      "check", "auvplan check [--quiet] SCENARIO...",
      "Validates each scenario file and prints it resolved: every key with its value, defaults\n"
      "filled in, bathymetry paths made absolute (the output is itself a valid scenario file).\n"
      "With several files each is preceded by a '# FILE' line. Every file is checked, even after\n"
      "an invalid one; each error goes to stderr as FILE:LINE:COL: error: KEY: message.\n"
      "Writes no files. Exit status: 0 when every file is valid, 2 when any is not.",
      {{.name = "quiet",
        .short_name = 'q',
        .value_name = "",
        .help = "print only 'FILE: ok' for each valid file"}});
  const Args parsed = spec.parse(args, 1, static_cast<std::size_t>(-1));
  if (parsed.help_requested()) {
    std::fputs(spec.help().c_str(), stdout);
    return 0;
  }
  const bool quiet = parsed.flag("quiet");
  const auto& files = parsed.positionals();
  int status = 0;
  for (const auto& file : files) {
    std::string text;
    try {
      const scenario::Scenario s = scenario::load_scenario(file);
      if (quiet) {
        text = file + ": ok\n";
      } else {
        text = files.size() > 1 ? "# " + file + "\n" : "";
        text += scenario::to_yaml(s);
      }
    } catch (const InputError& e) {
      // Same form as main()'s report of an InputError, but the remaining files are still checked.
      std::fflush(stdout);
      std::fputs(error_line("check", e.what()).c_str(), stderr);
      status = 2;
      continue;
    }
    std::fputs(text.c_str(), stdout);
  }
  return status;
}

}  // namespace auvplan::cli
