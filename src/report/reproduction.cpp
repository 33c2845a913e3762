// SPDX-License-Identifier: MIT
#include "report/reproduction.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>

#include "peers/metrics.h"
#include "peers/peer_ids.h"
#include "report/page_content.h"

namespace auvplan::report {
namespace {

// A number printed in the paper ("5.58E-13", "0", "51.3280"); nullopt for "—", empty or text.
std::optional<double> paper_number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);  // subnormals (1.5E-322) parse, with ERANGE
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

const results::BenchTableRow* row_of(const BenchReport& b, const results::BenchTableRow& like,
                                     const std::string& algorithm) {
  return find_table_row(b, like.range, like.function, algorithm);
}

std::optional<ReproductionPoint> exact_zeros_point(const BenchReport& b) {
  int ours = 0, runs = 0, cells = 0, paper_total = 0, paper_cells = 0;
  int paper_min = std::numeric_limits<int>::max(), paper_max = 0;
  for (const auto& r : b.rows) {
    if (r.algorithm != "amfa") continue;
    ours += r.exact_zeros;
    runs += r.runs;
    ++cells;
    if (const auto p = paper_number(r.paper_zero_runs)) {
      const int n = static_cast<int>(std::lround(*p));
      paper_total += n;
      paper_min = std::min(paper_min, n);
      paper_max = std::max(paper_max, n);
      ++paper_cells;
    }
  }
  if (cells == 0) return std::nullopt;
  std::string text =
      fmt::format("AMFA ended exactly at 0 in {} of its {} runs over {} (function, range) cell{}",
                  ours, runs, cells, cells == 1 ? "" : "s");
  if (paper_cells > 0) {
    text += paper_min == paper_max
                ? fmt::format("; the paper reports {} per cell ({} in all)", paper_min, paper_total)
                : fmt::format("; the paper reports {}–{} per cell ({} in all)", paper_min,
                              paper_max, paper_total);
  }
  return ReproductionPoint{"Exact zeros", text + "."};
}

std::optional<ReproductionPoint> against_pso_point(const BenchReport& b) {
  int worse = 0, cells = 0, paper_worse = 0, paper_cells = 0;
  for (const auto& r : b.rows) {
    if (r.algorithm != "amfa") continue;
    const results::BenchTableRow* pso = row_of(b, r, "pso");
    if (pso == nullptr) continue;
    ++cells;
    worse += r.mean > pso->mean ? 1 : 0;
    const auto pa = paper_number(r.paper_mean), pp = paper_number(pso->paper_mean);
    if (pa && pp) {
      ++paper_cells;
      paper_worse += *pa > *pp ? 1 : 0;
    }
  }
  if (cells == 0) return std::nullopt;
  std::string text = fmt::format(
      "AMFA's mean final value is worse than PSO's on {} of {} (function, range) cell{}", worse,
      cells, cells == 1 ? "" : "s");
  if (paper_cells > 0) text += fmt::format("; in the paper on {} of {}", paper_worse, paper_cells);
  return ReproductionPoint{"AMFA against PSO", text + "."};
}

std::optional<ReproductionPoint> against_ompl_point(const ScenarioReport& s) {
  const auto summaries = peers::summarize_metrics(s.record.result);
  const peers::MetricsSummary* amfa = nullptr;
  const peers::MetricsSummary* peer = nullptr;
  for (const auto& m : summaries) {
    if (m.algorithm == "amfa") amfa = &m;
    if (peers::is_peer_planner(m.algorithm) && m.feasible_runs > 0 &&
        (peer == nullptr || m.best_feasible_length_km < peer->best_feasible_length_km)) {
      peer = &m;
    }
  }
  if (amfa == nullptr || peer == nullptr) return std::nullopt;
  const std::string peer_name = algorithm_display_name(peer->algorithm);
  if (amfa->feasible_runs == 0) {
    return ReproductionPoint{
        "Path length against OMPL",
        fmt::format("{}: AMFA found no feasible path in {} run{}; {}'s shortest is {} km.", s.title,
                    amfa->runs, amfa->runs == 1 ? "" : "s", peer_name,
                    format_km(peer->best_feasible_length_km))};
  }
  const double excess =
      100.0 * (amfa->best_feasible_length_km / peer->best_feasible_length_km - 1.0);
  return ReproductionPoint{
      "Path length against OMPL",
      fmt::format("{}: AMFA's shortest feasible path is {} km, {}'s {} km (AMFA {:.1f} % {}).",
                  s.title, format_km(amfa->best_feasible_length_km), peer_name,
                  format_km(peer->best_feasible_length_km), std::abs(excess),
                  excess > 0.0 ? "longer" : "shorter")};
}

}  // namespace

std::vector<ReproductionPoint> reproduction_points(const ReportModel& model) {
  std::vector<ReproductionPoint> out;
  if (model.bench) {
    if (auto p = exact_zeros_point(*model.bench)) out.push_back(std::move(*p));
    if (auto p = against_pso_point(*model.bench)) out.push_back(std::move(*p));
  }
  for (const auto& s : model.scenarios) {
    if (auto p = against_ompl_point(s)) out.push_back(std::move(*p));
  }
  return out;
}

}  // namespace auvplan::report
