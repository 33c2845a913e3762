// SPDX-License-Identifier: MIT
// auvplan render: re-render the figures of a saved plan result folder or benchmark folder, without
// planning or benchmarking again.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "app/render_folder.h"
#include "cli/args.h"
#include "cli/commands.h"
#include "cli/figure_flags.h"
#include "core/error.h"

namespace auvplan::cli {

namespace fs = std::filesystem;
int run_render_command(std::span<const std::string> args) {
  const CommandSpec spec(
      "render",
      "auvplan render RESULT_DIR [--only NAME[,NAME...]] [--width W] [--height H] "
      "[--timing-figures]",
      "Re-renders the figures of a result folder from its saved files, without planning or\n"
      "benchmarking again. A plan folder (with result.json, from 'auvplan plan') gets\n"
      "terrain3d.png, plan_view.png, depth_profile.png and convergence.png; the terrain is "
      "rebuilt\n"
      "from the scenario recorded in result.json. A benchmark folder (with traces.csv, from\n"
      "'auvplan bench') gets one convergence figure per function and range, "
      "fig05_sphere_small.png\n"
      "... fig16_zakharov_wide.png (the paper's Figures 5-16). Existing figures are replaced.\n"
      "With --timing-figures a plan folder also gets length_time.png (path length against wall\n"
      "time per run), which depends on the machine's speed and is left out by default.\n"
      "Exit status: 0 on success, 2 for bad input (nothing is written), 1 when rendering fails.",
      with_figure_flags(
          {{.name = "only",
            .short_name = 0,
            .value_name = "NAME[,NAME...]",
            .help = "figures to write, by file name without .png (default: all)"},
           {.name = "width",
            .short_name = 'W',
            .value_name = "W",
            .help = "image width in pixels (default: the scenario's, 1200 for benchmark figures)"},
           {.name = "height",
            .short_name = 'H',
            .value_name = "H",
            .help = "image height in pixels (default: the scenario's, 800 for benchmark figures)"},
           {.name = "timing-figures",
            .help = "plan folders: also write the wall-clock figures (length_time)"},
           max_memory_option()}));
  const Args parsed = spec.parse(args, 1, 1);
  if (parsed.help_requested()) {
    std::fputs(spec.help().c_str(), stdout);
    return 0;
  }
  const fs::path dir = parsed.positionals()[0];
  apply_max_memory(parsed);
  figures::FigureFlags flags = figure_flags(parsed);
  flags.width_px = static_cast<int>(parsed.get_int("width", 0, 16, 16384));
  flags.height_px = static_cast<int>(parsed.get_int("height", 0, 16, 16384));
  figures::FigureWriteOptions options;
  options.only = parsed.get_list("only", {}, app::figure_stems(app::result_kind(dir)));
  options.timing_figures = parsed.flag("timing-figures");

  std::vector<std::string> warnings;
  const std::vector<std::string> written =
      app::render_folder(dir, flags, options, &warnings, command_line("render", args));
  for (const auto& w : warnings) std::fprintf(stderr, "%s\n", w.c_str());
  std::string text;
  for (const std::string& name : written) text += (dir / name).string() + "\n";
  if (written.empty()) text = "no figures to write\n";
  std::fputs(text.c_str(), stdout);
  return 0;
}

}  // namespace auvplan::cli
