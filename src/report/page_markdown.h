// SPDX-License-Identifier: MIT
// The report as a Markdown summary (report.md), from the same content as the HTML page: readable
// as plain text, and rendered by any Markdown viewer (GitHub, an editor) with working links.
#pragma once

#include <string>

#include "report/model.h"
#include "report/page_content.h"

namespace auvplan::report {

/// A PageTable as a GitHub-flavoured Markdown table: heading rows merged into one (a spanning
/// heading is repeated over its columns: "AMFA ours", "AMFA paper"), body cells that a rowspan
/// covers left empty, '|' escaped, links as [text](href), best values in bold, paper values in
/// italics. Ends with the note, if any, as a paragraph.
std::string markdown_table(const PageTable& table);

/// The report.md text of `model`: the same sections as the HTML page, figures as links.
/// Deterministic (no timestamps or timings).
std::string render_markdown_summary(const ReportModel& model);

}  // namespace auvplan::report
