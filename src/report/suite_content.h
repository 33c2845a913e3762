// SPDX-License-Identifier: MIT
// The suite section's tables as plain cells (rendered by page_html.h and page_markdown.h like the
// rest of the page): the scenarios with their reference lengths, every algorithm against the
// baseline per scenario, and the ranks over the suite.
#pragma once

#include <string>

#include "report/model.h"
#include "report/page_content.h"

namespace auvplan::report {

/// One row per scenario: straight line, best-known length, how much longer than the straight line
/// it is, how it was found, the sweep's own best run and its feasible runs.
PageTable suite_scenarios_table(const SuiteReport& suite);

/// What makes each scenario hard: its description, by name.
PageFacts suite_descriptions(const SuiteReport& suite);

/// Per scenario (rows spanning its algorithms) and algorithm: success rate, median excess and
/// its interquartile range, Holm-adjusted p-value and A12 against the baseline, and a verdict
/// ("better"/"worse" when p_holm < 0.05, styled ok/bad, else "—").
PageTable suite_stats_table(const SuiteReport& suite);

/// One row per algorithm in mean-rank order: Friedman mean rank, scenarios won (rank 1 on median
/// excess, ties shared), success over every run of the suite, the excess of its middle run (the
/// median of its ECDF over every run of the suite),
/// and the Nemenyi groups it belongs to; the note gives Friedman's χ², Iman–Davenport's F, their
/// p-values and the critical difference.
PageTable suite_ranks_table(const SuiteReport& suite);

/// The lede of the suite section: how many scenarios, algorithms and runs, and how the
/// statistics are read.
std::string suite_lede(const SuiteReport& suite);

/// An excess in percent for tables: "3.42" (two decimals), "∞" for a failure.
std::string format_excess(double pct);

}  // namespace auvplan::report
