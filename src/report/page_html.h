// SPDX-License-Identifier: MIT
// The report as one static HTML page: inline CSS, no scripts, no external assets; figures are
// relative links to the PNGs beside it, so the folder can be copied or zipped and opened anywhere.
#pragma once

#include <string>
#include <string_view>

#include "report/model.h"

namespace auvplan::report {

/// The index.html text of `model`. Deterministic (no timestamps, no timings), UTF-8, HTML5.
/// Sections, in order: summary, the paper's Tables 2 and 4, Figures 5–16, the ablation (each only
/// when present), one section per scenario, provenance.
std::string render_html_page(const ReportModel& model);

}  // namespace auvplan::report
