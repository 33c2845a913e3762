// SPDX-License-Identifier: MIT
#include "cli/figure_flags.h"

#include <fmt/format.h>

#include "core/error.h"

namespace auvplan::cli {

std::vector<OptionSpec> figure_flag_options() {
  return {
      {.name = "format",
       .value_name = "png,svg",
       .help =
           "figure files to write: png, svg or both (default: the scenario's render.formats, png)"},
      {.name = "width-mm",
       .value_name = "MM",
       .help = "print width of the figures in millimetres, text sized in points (default: "
               "render.width_mm; 0 = pixels as given)"},
      {.name = "dpi",
       .value_name = "DPI",
       .help =
           "print resolution, dots per inch, written into every PNG (default: render.dpi, 300)"}};
}

std::vector<OptionSpec> with_figure_flags(std::vector<OptionSpec> options) {
  for (OptionSpec& o : figure_flag_options()) options.push_back(std::move(o));
  return options;
}

figures::FigureFlags figure_flags(const Args& parsed) {
  figures::FigureFlags f;
  f.formats = parsed.get_list("format", {}, {"png", "svg"});
  f.width_mm = parsed.get_double("width-mm", 0.0);
  f.dpi = parsed.get_double("dpi", 0.0);
  if (f.width_mm != 0.0 && !(f.width_mm >= 10.0 && f.width_mm <= 2000.0)) {
    throw UsageError(
        fmt::format("--width-mm: expected 0 or a number in [10, 2000], got {}", f.width_mm));
  }
  if (f.dpi != 0.0 && !(f.dpi >= 50.0 && f.dpi <= 2400.0)) {
    throw UsageError(fmt::format("--dpi: expected a number in [50, 2400], got {}", f.dpi));
  }
  return f;
}

}  // namespace auvplan::cli
