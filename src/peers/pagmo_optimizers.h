// SPDX-License-Identifier: MIT
// pagmo2 optimizers (PSO, SGA, DE, CMA-ES) as peers of ours on the paper's benchmark functions: a
// different, widely used implementation run on the same problems, ranges, dimension, population and
// evaluation budget, as a cross-check of our PSO and GA.
//
// The wrapper, not pagmo, counts evaluations (as optim::Evaluator does for ours): evaluation number
// budget + 1 is refused, so every run uses exactly the budget (a budget that is not a whole number
// of generations stops pagmo in the middle of its last one). The initial population is drawn
// with our Rng exactly as our optimizers draw theirs, so run r of every algorithm, ours and
// pagmo's, starts from the same points. pagmo's own random numbers come from a seed derived from
// the run's seed, so a run is deterministic for any thread count.
//
// Settings (pagmo's defaults unless noted): pso: ω = 0.7298 constriction with η1 = η2 = 2.05
// (≈ our inertia 0.729 and c1 = c2 = 1.494), max velocity 0.5 of the range, gbest topology (as
// ours; pagmo's default is lbest). sga: exponential crossover 0.9, polynomial mutation 0.02,
// tournament of 2. de: rand/1/exp, F = 0.8, CR = 0.9, ftol = xtol = 0 (pagmo's 1e-6 would stop
// early). cmaes: σ0 = 0.5, ftol = xtol = 0, force_bounds = true (else it evaluates outside the
// box).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "optim/evaluator.h"
#include "optim/experiment.h"
#include "optim/problem.h"

namespace auvplan::peers {

/// Budget and size of one pagmo run.
struct PagmoSettings {
  std::uint64_t max_evaluations =
      60000;            // objective evaluations, initial population included, >= 1
  int population = 40;  // individuals, >= 2 (>= 5 for pagmo-de and pagmo-cmaes)
  /// Throws std::invalid_argument naming the field; `id` selects the population rule.
  void validate(std::string_view id) const;
};

/// One pagmo run.
struct PagmoRun {
  std::vector<double> best_point;  // best point evaluated
  double best_value = 0.0;         // its value: the minimum over every evaluation of the run
  /// pagmo's champion_f() of the final population; NaN when the budget ran out in the middle of
  /// a generation (pagmo is stopped by an exception and returns no population). When present it
  /// equals best_value (a test checks it).
  double champion_f = 0.0;
  std::uint64_t evaluations = 0;    // evaluations made: the budget, unless pagmo stopped asking
  std::uint64_t out_of_bounds = 0;  // points pagmo asked for outside the bounds (clamped first)
  std::vector<optim::TracePoint> improvements;  // every improvement of the best-so-far value
};

/// Runs pagmo algorithm `id` (one of pagmo_algorithm_ids()) on `problem` with run seed `seed`.
/// Throws std::invalid_argument for an unknown id or bad settings, and whatever the problem throws.
PagmoRun run_pagmo(std::string_view id, const optim::Problem& problem,
                   const PagmoSettings& settings, std::uint64_t seed);

/// pagmo columns for an experiment of ours.
struct PagmoExperiment {
  std::vector<optim::AlgorithmEntry> algorithms;  // label = id = the pagmo id, one per requested id
  std::vector<optim::RunRecord> records;          // algorithm-major, then problem, then run
};

/// Runs every (pagmo id, problem, run) of `spec` — its problems, runs, seed, budget
/// (spec.settings.max_evaluations; the improve hook is not applied), checkpoints, keep_* switches
/// and threads — with `population` individuals. Run r on problem p uses the same seed as our
/// optimizers' run (optim::stream_seed(spec.seed, key, r)). Records number their algorithms from
/// spec.algorithms.size(), so appending `algorithms` to spec.algorithms and `records` to
/// run_experiment(spec)'s records gives one consistent experiment (optim::record_index works).
/// spec.algorithms may be empty. Results are identical for any thread count. Throws
/// std::invalid_argument for unknown ids, duplicates, bad settings or an empty problem list.
PagmoExperiment run_pagmo_experiment(const optim::ExperimentSpec& spec,
                                     std::span<const std::string> ids, int population,
                                     const optim::ExperimentProgress& progress = {});

}  // namespace auvplan::peers
