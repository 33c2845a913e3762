// SPDX-License-Identifier: MIT
// The figure flags every command that draws figures shares: --format, --width-mm, --dpi.
#pragma once

#include <vector>

#include "cli/args.h"
#include "figures/spec.h"

namespace auvplan::cli {

/// The OptionSpecs of --format, --width-mm and --dpi (for plan, bench, render and report).
std::vector<OptionSpec> figure_flag_options();

/// `options` followed by figure_flag_options().
std::vector<OptionSpec> with_figure_flags(std::vector<OptionSpec> options);

/// The figure flags given on the command line (width/height are left to each command). Throws
/// UsageError for a bad value.
figures::FigureFlags figure_flags(const Args& parsed);

}  // namespace auvplan::cli
