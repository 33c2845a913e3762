// SPDX-License-Identifier: MIT
#include "report/suite_content.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace auvplan::report {
namespace {

PageCell text(std::string t) { return {.text = std::move(t)}; }
PageCell num(std::string t) { return {.text = std::move(t), .numeric = true}; }
PageCell head(std::string t, int rowspan = 1) {
  return {.text = std::move(t), .rowspan = rowspan, .header = true};
}

std::string p_text(const std::optional<double>& p) {
  if (!p) return "";
  if (*p < 1e-4) return fmt::format("{:.1e}", *p);
  return fmt::format("{:.4f}", *p);
}

constexpr double kAlpha = 0.05;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The excess of the middle run from an ECDF: the smallest value reached by half of the runs (+inf
// when half or more failed).
double ecdf_median(const stats::StepCurve& c) {
  for (std::size_t k = 0; k < c.x.size(); ++k) {
    if (c.y[k] >= 0.5) return c.x[k];
  }
  return kInf;
}

}  // namespace

std::string format_excess(double pct) {
  return std::isfinite(pct) ? fmt::format("{:.2f}", pct) : "∞";
}

std::string suite_lede(const SuiteReport& s) {
  const auto& m = s.manifest;
  return fmt::format(
      "{} scenarios × {} algorithms × {} runs = {} jobs. Path quality is the excess length over "
      "each scenario's best-known length, 100·(length / best known − 1) %; a run whose path fails "
      "the final check counts as infinitely long. Each algorithm is tested against {} per "
      "scenario with the two-sided Mann–Whitney U test, Holm-adjusted over all {} comparisons; "
      "A12 is the probability that a run of the algorithm is shorter than a run of {} (0.5 = no "
      "difference).",
      m.scenarios.size(), m.algorithms.size(), m.runs, m.job_count(),
      algorithm_display_name(s.analysis.baseline), s.analysis.holm_family,
      algorithm_display_name(s.analysis.baseline));
}

PageTable suite_scenarios_table(const SuiteReport& s) {
  PageTable t;
  t.id = "suite-scenarios";
  t.head.push_back({head("Scenario"), head("Straight (km)"), head("Best known (km)"),
                    head("Over straight (%)"), head("Found by"), head("Sweep's best (km)"),
                    head("by"), head("Feasible runs")});
  for (std::size_t i = 0; i < s.analysis.suite.size(); ++i) {
    const results::SuiteRow& r = s.analysis.suite[i];
    std::vector<PageCell> row;
    row.push_back(head(r.scenario));
    row.push_back(num(format_km(r.straight_km)));
    row.push_back(num(r.best_known_km > 0.0 ? format_km(r.best_known_km) : "—"));
    row.push_back(num(std::isfinite(r.reference_km)
                          ? fmt::format("{:.1f}", 100.0 * (r.reference_km / r.straight_km - 1.0))
                          : "—"));
    row.push_back(text(r.best_known_km > 0.0 ? r.best_known_by : "(none: the sweep's best)"));
    row.push_back(num(std::isfinite(r.best_found_km) ? format_km(r.best_found_km) : "—"));
    row.push_back(text(r.best_found_by));
    row.push_back(num(fmt::format("{} / {}", r.feasible_runs, r.runs)));
    t.body.push_back(std::move(row));
  }
  t.note =
      "Over straight: how much longer than the straight line the reference path is. A sweep's "
      "best below the best known means the sweep found a shorter path than the recorded one.";
  return t;
}

PageFacts suite_descriptions(const SuiteReport& s) {
  PageFacts f;
  for (const auto& sc : s.manifest.scenarios) {
    f.emplace_back(sc.name, sc.description.empty() ? "—" : sc.description);
  }
  return f;
}

PageTable suite_stats_table(const SuiteReport& s) {
  PageTable t;
  t.id = "suite-stats";
  const std::string base = algorithm_display_name(s.analysis.baseline);
  t.head.push_back({head("Scenario"), head("Algorithm"), head("Success"), head("Median excess (%)"),
                    head("IQR (%)"), head("p (Holm)"), head("A12"),
                    head(fmt::format("vs {}", base))});
  const std::size_t n_alg = s.analysis.algorithms.size();
  for (std::size_t i = 0; i < s.analysis.stats.size(); ++i) {
    const results::StatsRow& r = s.analysis.stats[i];
    std::vector<PageCell> row;
    if (i % n_alg == 0) row.push_back(head(r.scenario, static_cast<int>(n_alg)));
    row.push_back(text(algorithm_display_name(r.algorithm)));
    row.push_back(num(fmt::format("{:.0f} %", 100.0 * r.success)));
    row.push_back(num(format_excess(r.median_excess)));
    row.push_back(
        num(fmt::format("{}–{}", format_excess(r.q25_excess), format_excess(r.q75_excess))));
    row.push_back(num(p_text(r.p_holm)));
    row.push_back(num(r.a12 ? fmt::format("{:.2f}", *r.a12) : ""));
    if (!r.p_holm) {
      row.push_back(text("baseline"));
    } else if (*r.p_holm < kAlpha) {
      const bool better = *r.a12 > 0.5;
      row.push_back({.text = better ? "better" : "worse", .css = better ? "ok" : "bad"});
    } else {
      row.push_back(text("—"));
    }
    t.body.push_back(std::move(row));
  }
  t.note = fmt::format(
      "better / worse: the difference from {} is significant at α = {} after Holm's correction, "
      "in the direction A12 gives; — : not significant. ∞: more than the quantile's share of the "
      "runs failed.",
      base, kAlpha);
  return t;
}

PageTable suite_ranks_table(const SuiteReport& s) {
  const results::SweepAnalysis& a = s.analysis;
  PageTable t;
  t.id = "suite-ranks";
  t.head.push_back({head("Algorithm"), head("Mean rank"), head("Scenarios won"),
                    head("Success (all runs)"), head("Middle run's excess (%)"),
                    head("Nemenyi group")});
  if (!a.friedman) return t;
  const std::size_t n_alg = a.algorithms.size();
  std::vector<std::size_t> order(n_alg);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return a.friedman->mean_ranks[x] < a.friedman->mean_ranks[y];
  });
  // Wins: rank 1 on median excess in a scenario, a tie of k shared as 1/k each.
  std::vector<double> wins(n_alg, 0.0);
  for (std::size_t sc = 0; sc < a.scenarios.size(); ++sc) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t al = 0; al < n_alg; ++al) {
      best = std::min(best, a.stats[sc * n_alg + al].median_excess);
    }
    std::size_t tied = 0;
    for (std::size_t al = 0; al < n_alg; ++al)
      tied += a.stats[sc * n_alg + al].median_excess == best;
    for (std::size_t al = 0; al < n_alg; ++al) {
      if (a.stats[sc * n_alg + al].median_excess == best)
        wins[al] += 1.0 / static_cast<double>(tied);
    }
  }
  for (const std::size_t al : order) {
    int runs = 0, feasible = 0;
    for (std::size_t sc = 0; sc < a.scenarios.size(); ++sc) {
      runs += a.stats[sc * n_alg + al].runs;
      feasible += a.stats[sc * n_alg + al].feasible_runs;
    }
    std::string groups;
    for (std::size_t g = 0; g < a.cd_groups.size(); ++g) {
      const auto& ids = a.cd_groups[g];
      if (std::find(ids.begin(), ids.end(), a.algorithms[al]) == ids.end()) continue;
      if (!groups.empty()) groups += ", ";
      groups += std::to_string(g + 1);
    }
    const double w = wins[al];
    std::vector<PageCell> row;
    row.push_back(head(algorithm_display_name(a.algorithms[al])));
    row.push_back(num(fmt::format("{:.2f}", a.friedman->mean_ranks[al])));
    row.push_back(num(w == std::floor(w) ? fmt::format("{:.0f}", w) : fmt::format("{:.2f}", w)));
    row.push_back(num(runs > 0 ? fmt::format("{:.1f} %", 100.0 * feasible / runs) : "—"));
    row.push_back(num(format_excess(al < a.ecdfs.size() ? ecdf_median(a.ecdfs[al]) : kInf)));
    row.push_back(text(groups.empty() ? "(alone)" : groups));
    t.body.push_back(std::move(row));
  }
  const auto& f = *a.friedman;
  t.note = fmt::format(
      "Ranks by median excess within each scenario (1 = shortest), averaged over the {} scenarios. "
      "Friedman χ² = {:.2f} (p = {}), Iman–Davenport F = {} (p = {}).",
      f.blocks, f.chi_square, p_text(f.p_value),
      std::isfinite(f.iman_davenport_f) ? fmt::format("{:.2f}", f.iman_davenport_f) : "∞",
      p_text(f.f_p_value));
  if (a.critical_difference) {
    t.note += fmt::format(
        " Nemenyi critical difference at α = {}: {:.2f} ranks; algorithms in one group are not "
        "told apart.",
        a.alpha, *a.critical_difference);
  }
  return t;
}

}  // namespace auvplan::report
