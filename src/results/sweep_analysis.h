// SPDX-License-Identifier: MIT
// The statistics of a finished sweep (every job present), as plain values and as the tables a
// sweep folder holds. Path quality is the excess length over the scenario's reference,
// 100·(length / reference − 1) %, where the reference is the scenario's best-known length (or,
// without one, the shortest feasible run of the sweep); a run that fails the final check has an
// excess of +inf, worse than any path that passes.
//
//   suite.csv     per scenario: straight line, best known, reference, the sweep's best run
//   stats.csv     per scenario and algorithm against the baseline: runs, success rate, median
//                 and quartiles of the excess, the two-sided Mann–Whitney U test of the excess
//                 (p_value), Holm's adjustment over every comparison of the table (p_holm), and
//                 the Vargha–Delaney A of "a run of the algorithm is shorter than a run of the
//                 baseline" (a12: 0.5 = no difference, above = the algorithm better)
//   ranks.csv     per algorithm: Friedman mean rank over the scenarios (rank 1 = lowest median
//                 excess in a scenario) and its Nemenyi critical-difference group(s)
//   profiles.csv  Dolan–Moré performance profiles on the median length of each (scenario,
//                 algorithm): algorithm,tau,share step points
//   ecdf.csv      the ECDF of the excess over all (scenario, run) pairs: algorithm,excess_pct,share
//   analysis.json the baseline, the Holm family size, Friedman's χ² and Iman–Davenport's F with
//                 their p-values, the critical difference and its groups
// Every value depends only on the jobs' deterministic results, never on timings.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "results/sweep_results.h"
#include "stats/friedman.h"
#include "stats/profiles.h"

namespace auvplan::results {

/// One scenario's row of suite.csv.
struct SuiteRow {
  std::string scenario{};
  double straight_km = 0.0;    // straight line start–goal, real km
  double best_known_km = 0.0;  // 0 = none recorded
  std::string best_known_by{};
  double reference_km = 0.0;        // what the excess is measured against (+inf: nothing feasible)
  std::string reference{};          // "best_known" or "sweep_best"
  double best_found_km = 0.0;       // shortest feasible run of the sweep; +inf when none
  std::string best_found_by{};      // "ga run 3"; empty when none
  int runs = 0, feasible_runs = 0;  // over every algorithm
};

/// One row of stats.csv.
struct StatsRow {
  std::string scenario{}, algorithm{}, baseline{};
  int runs = 0;
  int feasible_runs = 0;
  double success = 0.0;        // feasible_runs / runs
  double median_excess = 0.0;  // percent over the reference; +inf when half or more failed
  double q25_excess = 0.0, q75_excess = 0.0;         // quartiles (type 7), percent
  double median_length_km = 0.0;                     // +inf when half or more failed
  double best_length_km = 0.0;                       // shortest feasible; +inf when none
  std::optional<double> p_value{}, p_holm{}, a12{};  // against the baseline; unset in its row
  std::string test{};  // "exact" or "asymptotic" (stats::MwuMethod), empty in the baseline's row
};

/// Everything analyze_sweep() computes.
struct SweepAnalysis {
  std::string baseline;                             // the algorithm the others are tested against
  std::vector<std::string> algorithms;              // the sweep's, in order
  std::vector<std::string> scenarios;               // the sweep's, in order
  std::vector<SuiteRow> suite;                      // one per scenario
  std::vector<StatsRow> stats;                      // scenario-major, algorithms in order
  std::size_t holm_family = 0;                      // comparisons Holm's adjustment ran over
  std::optional<stats::FriedmanResult> friedman;    // with >= 2 algorithms
  double alpha = 0.05;                              // level of the critical difference
  std::optional<double> critical_difference;        // Nemenyi CD (2 to 10 algorithms)
  std::vector<std::vector<std::string>> cd_groups;  // algorithms not told apart, by mean rank
  std::vector<stats::StepCurve> profiles;           // per algorithm, on median lengths
  std::vector<stats::StepCurve> ecdfs;              // per algorithm, of the excess over every run
  std::map<std::string, double> reference_km;  // scenario → reference length (runs.csv's excess)
};

/// The reference length of every scenario of `manifest`: its best-known length, or the shortest
/// feasible run among `jobs` when it has none (0 when no run of it is feasible).
std::map<std::string, double> reference_lengths(const SweepManifest& manifest,
                                                const std::vector<SweepJobResult>& jobs);

/// The statistics of a complete sweep: `jobs` holds every job of `manifest` (any order).
/// `baseline` must be one of its algorithms ("" = the first). Throws std::invalid_argument for a
/// missing or extra job, or an unknown baseline.
SweepAnalysis analyze_sweep(const SweepManifest& manifest, const std::vector<SweepJobResult>& jobs,
                            const std::string& baseline);

/// The files described above, as text (header line first; numbers with the shortest digits that
/// read back exactly, "inf" for +inf, empty fields for unset values).
std::string suite_csv(const SweepAnalysis& analysis);
std::string stats_csv(const SweepAnalysis& analysis);
std::string ranks_csv(const SweepAnalysis& analysis);
std::string profiles_csv(const SweepAnalysis& analysis);
std::string ecdf_csv(const SweepAnalysis& analysis);
std::string analysis_json(const SweepAnalysis& analysis);

/// Reads the baseline from `dir`/analysis.json, or nullopt when the file is missing or
/// unreadable (the report then uses the sweep's first algorithm).
std::optional<std::string> read_analysis_baseline(const std::filesystem::path& dir);

}  // namespace auvplan::results
