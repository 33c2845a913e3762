// SPDX-License-Identifier: MIT
// "What reproduces and what does not": a short list at the top of the report page, every number
// computed from the report's own model (never written in by hand), so the page cannot claim more
// than its results hold.
#pragma once

#include <string>
#include <vector>

#include "report/model.h"

namespace auvplan::report {

/// One line of the list: a short topic ("Exact zeros") and a statement with numbers.
struct ReproductionPoint {
  std::string topic;
  std::string text;
};

/// The list, in this order, each line only when the model holds its data:
/// - "Exact zeros": AMFA's runs ending exactly at 0.0 over the (function, range) cells of the
///   benchmark, against the paper's "0" times row (needs the benchmark with AMFA);
/// - "AMFA against PSO": on how many (function, range) cells AMFA's mean final value is worse
///   than PSO's, ours and (where both printed means parse) the paper's (needs AMFA and PSO rows);
/// - "Path length against OMPL", one line per scenario that ran AMFA and an OMPL planner with a
///   feasible run: AMFA's shortest feasible real length against the shortest of the best OMPL
///   planner (or that AMFA found none).
/// Empty when nothing applies (a report of scenarios without OMPL planners).
std::vector<ReproductionPoint> reproduction_points(const ReportModel& model);

/// The list's heading: "What reproduces and what does not" on the paper's report, "How AMFA
/// compares" elsewhere (a report of scenarios reproduces nothing of the paper).
inline const char* reproduction_heading(const ReportModel& model) {
  return model.paper ? "What reproduces and what does not" : "How AMFA compares";
}

/// The sentence after the list, pointing to docs/results.md (`model.results_doc_href` when the
/// sources were found beside the report's scenarios).
inline constexpr const char* kReproductionDocText =
    "docs/results.md discusses every difference from the paper and what causes it.";

}  // namespace auvplan::report
