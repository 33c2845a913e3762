// SPDX-License-Identifier: MIT
// The report as one static HTML page: inline CSS, no scripts, no external assets; figures are
// relative links to the PNGs beside it, so the folder can be copied or zipped and opened anywhere.
#pragma once

#include <string>
#include <string_view>

#include "report/report_model.h"

namespace auvplan::report {

/// Escapes text for HTML element content and double-quoted attribute values (& < > " ').
std::string html_escape(std::string_view text);

/// A relative path as an href/src value: each segment percent-encoded where it holds anything but
/// [A-Za-z0-9._~-], segments joined by '/'. "paper exp1/a b.png" → "paper%20exp1/a%20b.png".
std::string url_path(std::string_view relative_path);

/// The index.html text of `model`. Deterministic (no timestamps, no timings), UTF-8, HTML5.
/// Sections, in order: summary, the paper's Tables 2 and 4, Figures 5–16, the ablation (each only
/// when present), one section per scenario, provenance.
std::string render_html_page(const ReportModel& model);

}  // namespace auvplan::report
