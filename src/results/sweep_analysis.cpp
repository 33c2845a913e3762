// SPDX-License-Identifier: MIT
#include "results/sweep_analysis.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "results/algorithm_json.h"
#include "stats/descriptive.h"
#include "stats/rank_tests.h"

namespace auvplan::results {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string number(double v) { return fmt::format("{}", v); }
std::string optional_number(const std::optional<double>& v) { return v ? number(*v) : ""; }

bool feasible(const SweepJobResult& j) { return j.status == planning::PlanStatus::kFeasible; }

// The jobs of a complete sweep by position: runs[s][a][r].
using JobTable = std::vector<std::vector<std::vector<const SweepJobResult*>>>;

JobTable index_jobs(const SweepManifest& m, const std::vector<SweepJobResult>& jobs) {
  JobTable t(m.scenarios.size(),
             std::vector<std::vector<const SweepJobResult*>>(
                 m.algorithms.size(),
                 std::vector<const SweepJobResult*>(static_cast<std::size_t>(m.runs), nullptr)));
  for (const SweepJobResult& j : jobs) {
    std::size_t s = 0, a = 0;
    while (s < m.scenarios.size() && m.scenarios[s].name != j.scenario) ++s;
    while (a < m.algorithms.size() && m.algorithms[a] != j.algorithm) ++a;
    if (s == m.scenarios.size() || a == m.algorithms.size() || j.run < 0 || j.run >= m.runs) {
      throw std::invalid_argument(fmt::format(
          "sweep analysis: job {} {} run {} is not in the sweep", j.scenario, j.algorithm, j.run));
    }
    auto& slot = t[s][a][static_cast<std::size_t>(j.run)];
    if (slot != nullptr) {
      throw std::invalid_argument(fmt::format("sweep analysis: job {} {} run {} appears twice",
                                              j.scenario, j.algorithm, j.run));
    }
    slot = &j;
  }
  for (std::size_t s = 0; s < t.size(); ++s) {
    for (std::size_t a = 0; a < t[s].size(); ++a) {
      for (std::size_t r = 0; r < t[s][a].size(); ++r) {
        if (t[s][a][r] == nullptr) {
          throw std::invalid_argument(fmt::format("sweep analysis: job {} {} run {} is missing",
                                                  m.scenarios[s].name, m.algorithms[a], r));
        }
      }
    }
  }
  return t;
}

double excess_pct(const SweepJobResult& j, double reference_km) {
  if (!feasible(j) || !(reference_km > 0.0)) return kInf;
  return 100.0 * (j.length_km / reference_km - 1.0);
}

}  // namespace

std::map<std::string, double> reference_lengths(const SweepManifest& m,
                                                const std::vector<SweepJobResult>& jobs) {
  std::map<std::string, double> out;
  for (const auto& s : m.scenarios) {
    if (s.best_known_km > 0.0) {
      out[s.name] = s.best_known_km;
      continue;
    }
    double best = kInf;
    for (const auto& j : jobs) {
      if (j.scenario == s.name && feasible(j)) best = std::min(best, j.length_km);
    }
    out[s.name] = std::isfinite(best) ? best : 0.0;
  }
  return out;
}

SweepAnalysis analyze_sweep(const SweepManifest& m, const std::vector<SweepJobResult>& jobs,
                            const std::string& baseline) {
  SweepAnalysis a;
  a.algorithms = m.algorithms;
  for (const auto& s : m.scenarios) a.scenarios.push_back(s.name);
  a.baseline = baseline.empty() && !m.algorithms.empty() ? m.algorithms.front() : baseline;
  const auto base_it = std::find(m.algorithms.begin(), m.algorithms.end(), a.baseline);
  if (base_it == m.algorithms.end()) {
    throw std::invalid_argument(fmt::format("baseline '{}' is not an algorithm of the sweep ({})",
                                            a.baseline, fmt::join(m.algorithms, ", ")));
  }
  const auto base = static_cast<std::size_t>(base_it - m.algorithms.begin());
  const JobTable t = index_jobs(m, jobs);
  a.reference_km = reference_lengths(m, jobs);

  const std::size_t n_alg = m.algorithms.size();
  // excess[s][a]: the runs' excess in run order; median lengths for the profiles.
  std::vector<std::vector<std::vector<double>>> excess(m.scenarios.size());
  std::vector<std::vector<double>> median_length(m.scenarios.size());
  std::vector<std::vector<double>> median_excess(m.scenarios.size());
  std::vector<double> p_values;
  std::vector<std::size_t> p_rows;
  for (std::size_t s = 0; s < m.scenarios.size(); ++s) {
    const SweepScenario& sc = m.scenarios[s];
    const double ref = a.reference_km.at(sc.name);
    SuiteRow row{.scenario = sc.name,
                 .straight_km = sc.straight_km,
                 .best_known_km = sc.best_known_km,
                 .best_known_by = sc.best_known_by,
                 .reference_km = ref > 0.0 ? ref : kInf,  // NOLINT(bugprone-narrowing-conversions)
                 .reference = sc.best_known_km > 0.0 ? "best_known" : "sweep_best",
                 .best_found_km = kInf};
    for (std::size_t al = 0; al < n_alg; ++al) {
      std::vector<double> ex, lengths;
      for (const SweepJobResult* j : t[s][al]) {
        ex.push_back(excess_pct(*j, ref));
        lengths.push_back(feasible(*j) ? j->length_km : kInf);
        ++row.runs;
        if (feasible(*j)) {
          ++row.feasible_runs;
          // Ties keep the earlier job (algorithm order, then run order).
          if (j->length_km < row.best_found_km) {
            row.best_found_km = j->length_km;
            row.best_found_by = fmt::format("{} run {}", j->algorithm, j->run);
          }
        }
      }
      excess[s].push_back(ex);
      median_length[s].push_back(stats::median_of(lengths));
      median_excess[s].push_back(stats::median_of(ex));
    }
    a.suite.push_back(row);
    for (std::size_t al = 0; al < n_alg; ++al) {
      const std::vector<double>& ex = excess[s][al];
      StatsRow r{.scenario = sc.name,
                 .algorithm = m.algorithms[al],
                 .baseline = a.baseline,
                 .runs = static_cast<int>(ex.size())};
      double best = kInf;
      for (const SweepJobResult* j : t[s][al]) {
        if (feasible(*j)) {
          ++r.feasible_runs;
          best = std::min(best, j->length_km);
        }
      }
      r.success = r.runs > 0 ? static_cast<double>(r.feasible_runs) / r.runs : 0.0;
      r.median_excess = median_excess[s][al];
      r.q25_excess = stats::quantile(ex, 0.25);
      r.q75_excess = stats::quantile(ex, 0.75);
      r.median_length_km = median_length[s][al];
      r.best_length_km = best;
      if (al != base) {
        const auto mw = stats::mann_whitney_u(ex, excess[s][base]);
        r.p_value = mw.p_value;
        r.test = std::string(stats::to_string(mw.method));
        // P(a run of the algorithm is shorter than one of the baseline), ties ½.
        r.a12 = stats::vargha_delaney_a(excess[s][base], ex);
        p_values.push_back(mw.p_value);
        p_rows.push_back(a.stats.size());
      }
      a.stats.push_back(std::move(r));
    }
  }
  const std::vector<double> holm = stats::holm_adjust(p_values);
  for (std::size_t i = 0; i < holm.size(); ++i) a.stats[p_rows[i]].p_holm = holm[i];
  a.holm_family = holm.size();

  if (n_alg >= 2 && !m.scenarios.empty()) {
    a.friedman = stats::friedman(median_excess);
    if (n_alg <= 10) {
      a.critical_difference = stats::nemenyi_critical_difference(
          static_cast<int>(n_alg), static_cast<int>(m.scenarios.size()), a.alpha);
      for (const auto& g :
           stats::critical_difference_groups(a.friedman->mean_ranks, *a.critical_difference)) {
        std::vector<std::string> ids;
        ids.reserve(g.size());
        for (const int i : g) ids.push_back(m.algorithms[static_cast<std::size_t>(i)]);
        a.cd_groups.push_back(ids);
      }
    }
  }
  if (!m.scenarios.empty()) a.profiles = stats::performance_profiles(median_length);
  for (std::size_t al = 0; al < n_alg; ++al) {
    std::vector<double> all;
    for (std::size_t s = 0; s < m.scenarios.size(); ++s) {
      all.insert(all.end(), excess[s][al].begin(), excess[s][al].end());
    }
    if (!all.empty()) a.ecdfs.push_back(stats::ecdf(all));
  }
  return a;
}

std::string suite_csv(const SweepAnalysis& a) {
  std::string out =
      "scenario,straight_km,best_known_km,best_known_by,reference,reference_km,"
      "reference_over_straight_pct,best_found_km,best_found_by,runs,feasible_runs\n";
  for (const auto& r : a.suite) {
    out += csv::row(
        {r.scenario, number(r.straight_km), r.best_known_km > 0.0 ? number(r.best_known_km) : "",
         r.best_known_by, r.reference, number(r.reference_km),
         number(100.0 * (r.reference_km / r.straight_km - 1.0)), number(r.best_found_km),
         r.best_found_by, std::to_string(r.runs), std::to_string(r.feasible_runs)});
  }
  return out;
}

std::string stats_csv(const SweepAnalysis& a) {
  std::string out =
      "scenario,algorithm,baseline,runs,success,median_excess,q25_excess,q75_excess,p_value,"
      "p_holm,a12,test,feasible_runs,median_length_km,best_length_km\n";
  for (const auto& r : a.stats) {
    out += csv::row({r.scenario, r.algorithm, r.baseline, std::to_string(r.runs), number(r.success),
                     number(r.median_excess), number(r.q25_excess), number(r.q75_excess),
                     optional_number(r.p_value), optional_number(r.p_holm), optional_number(r.a12),
                     r.test, std::to_string(r.feasible_runs), number(r.median_length_km),
                     number(r.best_length_km)});
  }
  return out;
}

std::string ranks_csv(const SweepAnalysis& a) {
  std::string out = "algorithm,mean_rank,cd_groups\n";
  if (!a.friedman) return out;
  for (std::size_t i = 0; i < a.algorithms.size(); ++i) {
    // The groups are numbered from 1 in order of their best mean rank.
    std::string groups;
    for (std::size_t g = 0; g < a.cd_groups.size(); ++g) {
      const auto& ids = a.cd_groups[g];
      if (std::find(ids.begin(), ids.end(), a.algorithms[i]) == ids.end()) continue;
      if (!groups.empty()) groups += ' ';
      groups += std::to_string(g + 1);
    }
    out += csv::row({a.algorithms[i], number(a.friedman->mean_ranks[i]), groups});
  }
  return out;
}

std::string profiles_csv(const SweepAnalysis& a) {
  std::string out = "algorithm,tau,share\n";
  for (std::size_t i = 0; i < a.profiles.size(); ++i) {
    const auto& c = a.profiles[i];
    for (std::size_t k = 0; k < c.x.size(); ++k) {
      out += csv::row({a.algorithms[i], number(c.x[k]), number(c.y[k])});
    }
  }
  return out;
}

std::string ecdf_csv(const SweepAnalysis& a) {
  std::string out = "algorithm,excess_pct,share\n";
  for (std::size_t i = 0; i < a.ecdfs.size(); ++i) {
    const auto& c = a.ecdfs[i];
    for (std::size_t k = 0; k < c.x.size(); ++k) {
      out += csv::row({a.algorithms[i], number(c.x[k]), number(c.y[k])});
    }
  }
  return out;
}

std::string analysis_json(const SweepAnalysis& a) {
  PlanJson j = {{"format", "auvplan.sweep-analysis"},
                {"format_version", kSweepFormatVersion},
                {"baseline", a.baseline},
                {"excess",
                 "100 * (length_km / reference_km - 1); +inf for a run that fails the "
                 "final check"},
                {"holm_family", a.holm_family},
                {"alpha", a.alpha}};
  if (a.friedman) {
    const auto& f = *a.friedman;
    // JSON has no infinity: an infinite F (every scenario ranks alike) is written as null.
    auto finite_or_null = [](double v) { return std::isfinite(v) ? PlanJson(v) : PlanJson(); };
    j["friedman"] = {
        {"scenarios", f.blocks},    {"algorithms", f.treatments},
        {"score", "median excess"}, {"chi_square", f.chi_square},
        {"p_value", f.p_value},     {"iman_davenport_f", finite_or_null(f.iman_davenport_f)},
        {"f_p_value", f.f_p_value}};
  }
  if (a.critical_difference) {
    j["nemenyi"] = {{"critical_difference", *a.critical_difference}, {"groups", a.cd_groups}};
  }
  return j.dump(2) + "\n";
}

std::optional<std::string> read_analysis_baseline(const std::filesystem::path& dir) {
  try {
    const std::string text = read_file(dir / "analysis.json");
    const PlanJson j = PlanJson::parse(text);
    if (j.is_object() && j.contains("baseline") && j["baseline"].is_string()) {
      return j["baseline"].get<std::string>();
    }
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

}  // namespace auvplan::results
