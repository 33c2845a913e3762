// SPDX-License-Identifier: MIT
// The report's tables and fact lists as plain cells, built once from a ReportModel and rendered by
// both the HTML page (page_html.h) and the Markdown summary (page_markdown.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "report/model.h"

namespace auvplan::report {

/// One table cell.
struct PageCell {
  std::string text{};  // plain text (renderers escape it)
  std::string
      href{};       // link target relative to the report folder ("#sc-x" for anchors); may be empty
  int rowspan = 1;  // rows covered (HTML); Markdown repeats nothing below the first row
  int colspan = 1;  // columns covered (HTML); Markdown fills the extra columns with blanks
  bool header = false;   // a row or column heading (th)
  bool numeric = false;  // right-aligned, tabular figures
  bool best = false;     // the best value of its row or column (bold)
  bool paper = false;    // a value printed in the paper, not ours (muted)
  std::string css{};     // extra class for HTML ("ok", "bad"); may be empty
};

/// A table: heading rows and body rows of cells (rowspan/colspan already accounted for: a row
/// lists only the cells that start in it).
struct PageTable {
  std::string id;       // HTML id, may be empty
  std::string caption;  // one line above the table, may be empty
  std::vector<std::vector<PageCell>> head;
  std::vector<std::vector<PageCell>> body;
  std::string note;  // one line below the table, may be empty
};

/// Label/value pairs ("Cost E", "892.81").
using PageFacts = std::vector<std::pair<std::string, std::string>>;

/// Overview: one row per scenario (name linked to its section, status, best cost, lengths,
/// clearance).
PageTable summary_table(const ReportModel& model);

/// The paper's Table 2 ("small") or Table 4 ("wide"): per function Best, Mean, STD, "0" times and
/// runs below 1e-8, ours beside the paper's for each algorithm; the best of ours per row in bold.
PageTable paper_table(const BenchReport& bench, const std::string& range);

/// The ablation in one range set ("small" or "wide"): one row per variant with what it changes,
/// one column per function with the mean final value and the runs below 1e-8; the lowest mean of
/// each column in bold.
PageTable ablation_table(const BenchReport& ablation, const std::string& range);

/// The pagmo2 cross-check in one range set: our PSO and GA and pagmo2's algorithms, one row each
/// with its implementation, one column per function as ablation_table() has them.
PageTable pagmo_table(const BenchReport& bench, const std::string& range);

/// Benchmark settings (dimension, population, evaluations, runs, seed, shift).
PageFacts bench_settings_facts(const BenchReport& bench);

/// Parameters of every algorithm of a benchmark (one row per algorithm).
PageTable bench_parameters_table(const BenchReport& bench);

/// The best path's result: status, cost and its terms, lengths, clearance, depths, evaluations.
PageFacts scenario_result_facts(const ScenarioReport& s);

/// The scenario's settings: region, endpoints, frame, path encoding, cost, vehicle, operators,
/// planner budget.
PageFacts scenario_settings_facts(const ScenarioReport& s);

/// Per-algorithm statistics over the runs (one row per algorithm).
PageTable algorithm_statistics_table(const ScenarioReport& s);

/// The metric set shared by every algorithm, ours and the peers' (peers/metrics.h): one row per
/// algorithm with runs, feasible runs, shortest feasible and median real length, median minimum
/// and mean clearance, median turning, median evaluations or states checked, median wall time.
PageTable shared_metrics_table(const ScenarioReport& s);

/// AMFA against the best OMPL planner of one scenario, on medians over runs.
struct PeerComparison {
  double amfa_median_km = 0.0;
  double amfa_median_seconds = 0.0;
  std::string peer;  // id of the OMPL planner with the shortest median length ("ompl-bitstar")
  double peer_median_km = 0.0;
  double peer_median_seconds = 0.0;
  double ratio = 0.0;  // amfa_median_km / peer_median_km
};

/// The comparison when the scenario ran AMFA and at least one OMPL planner whose runs were mostly
/// (more than half) feasible; nullopt otherwise.
std::optional<PeerComparison> peer_comparison(const ScenarioReport& s);

/// The peers section's introduction and its caveat on wall-time budgets (page and summary).
inline constexpr const char* kPeersLede =
    "The standard alternatives on exactly the same work: OMPL's sampling planners plan on the "
    "same seabed model with the same obstacle test (clearance and maximum depth), and every path "
    "goes through the same final dense check. Each scenario's section lists the shared metrics of "
    "every algorithm and plots path length against wall time for every run.";
inline constexpr const char* kPeersCaveat =
    "OMPL planners stop at a wall-time budget (here, where the scenario says so, AMFA's own wall "
    "time on the same run: equal time), so their results depend on the machine, its load and "
    "OMPL's process-wide seed sequence; AMFA, FA, PSO and GA are budgeted in evaluations and give "
    "the same path for a seed on every machine.";

inline constexpr const char* kPagmoLede =
    "A cross-check of our PSO and GA against a trusted library: pagmo2's PSO, SGA, DE and CMA-ES "
    "on "
    "the same six functions, ranges, dimension, population, evaluation budget and initial "
    "populations (a different implementation, labelled as such). The report runs few runs to stay "
    "within its time budget; docs/peers.md has the paper's 30 and the command that runs them.";

/// The peers section's table: one row per scenario with a peer_comparison().
PageTable peers_summary_table(const ReportModel& model);

/// Per-run results (algorithm, run, seed, status, cost, length, clearance, evaluations).
PageTable runs_table(const ScenarioReport& s);

/// Parameters of the algorithms the scenario ran (one row per algorithm).
PageTable scenario_parameters_table(const ScenarioReport& s);

/// Provenance of one scenario's results: file, hash, seed, tool, commit, reuse key.
PageFacts scenario_provenance_facts(const ScenarioReport& s);

/// Status as shown ("feasible", "infeasible", "invalid start", "invalid goal") and its CSS class.
std::pair<std::string, std::string> status_badge(planning::PlanStatus status);

/// Number formats used throughout: costs with 6 significant digits, km with 3 decimals, metres
/// with 1 decimal.
std::string format_cost(double v);
/// An integer with thousands separators ("60,000").
std::string thousands(std::uint64_t v);
std::string format_km(double v);
std::string format_m(double v);
/// A clearance in metres with 1 decimal, or as many more (up to 6) as it takes for the printed
/// value to fall on the same side of `required_m` as the value: 19.993 against 20 prints
/// "19.993", never "20.0" beside "infeasible".
std::string format_clearance(double clearance_m, double required_m);
/// A wall time with its unit: "12 µs" below a millisecond, "3.4 ms" below a second, else
/// "2.345 s" (three decimals would print every sub-millisecond time as 0.000).
std::string format_seconds(double seconds);
/// An algorithm parameter as the page shows it: GA's mutation_rate = 0 means 1/n ("1/n (n = the
/// dimension)"); every other value as written in result.json.
std::string parameter_text(const std::string& name, const std::string& value);

}  // namespace auvplan::report
