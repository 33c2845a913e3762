// SPDX-License-Identifier: MIT
#include "app/run_bench.h"

#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "core/error.h"
#include "core/memory_budget.h"
#include "core/parallel.h"
#include "optim/benchmark_functions.h"
#include "optim/optimizer.h"
#include "peers/pagmo_optimizers.h"
#include "peers/peer_ids.h"

namespace auvplan::app {

BenchJob make_bench(const BenchSettings& s) {
  // Each worker holds one optimizer's population: positions, trial points, velocities or
  // offspring and personal bests, about four copies of population x dimension values.
  const std::uint64_t workers = std::max<std::uint64_t>(1, resolve_thread_count(s.threads));
  require_memory("bench",
                 fmt::format("populations of {} x {} values on {} thread(s)", s.population,
                             s.dimension, workers),
                 saturating_product(saturating_product(static_cast<std::uint64_t>(s.population),
                                                       s.dimension, 4 * sizeof(double)),
                                    workers));
  for (const auto& id : s.pagmo) {
    try {
      peers::PagmoSettings{.max_evaluations = s.evaluations, .population = s.population}.validate(
          id);
    } catch (const std::invalid_argument& e) {
      throw UsageError(fmt::format("--pagmo: {}", e.what()));
    }
  }
  BenchJob job;
  job.pagmo = s.pagmo;
  job.population = s.population;
  results::BenchData& d = job.data;
  d.dimension = s.dimension;
  d.shifted = s.shifted;
  d.ablation = s.ablation;
  optim::AlgorithmOptions base;
  base.population = s.population;
  if (s.ablation) {
    d.spec.algorithms = optim::amfa_ablation_variants(base);
  } else {
    for (const auto& id : s.algorithms.empty() ? optim::optimizer_ids() : s.algorithms)
      d.spec.algorithms.push_back({id, id, base});
  }
  std::vector<std::string> functions = s.functions;
  if (functions.empty()) {
    for (const auto f : optim::all_test_functions())
      functions.emplace_back(optim::test_function_id(f));
  }
  // Paper order: every function in the small ranges, then in the wide ones.
  for (const auto& r : s.ranges) {
    const optim::RangeSet range = *optim::parse_range_set(r);
    for (const auto& f : functions) {
      const optim::TestFunction fn = *optim::parse_test_function(f);
      auto problem = std::make_shared<optim::BenchmarkFunction>(
          optim::BenchmarkFunction::paper(fn, range, s.dimension, s.shifted, s.seed));
      d.cases.push_back({fn, range, optim::paper_range(fn, range), problem->shift()});
      std::string name = f;
      name += '/';
      name += r;
      d.spec.problems.push_back({std::move(name), std::move(problem)});
    }
  }
  d.spec.runs = s.runs;
  d.spec.seed = s.seed;
  d.spec.settings = {.max_evaluations = s.evaluations, .use_improve = false};
  d.spec.checkpoints = optim::trace_checkpoints(s.evaluations);
  d.spec.keep_best_points = false;
  d.spec.threads = s.threads;
  return job;
}

std::string bench_settings_text(const BenchJob& job) {
  const results::BenchData& d = job.data;
  std::string text = fmt::format(
      "dimension={} population={} evaluations={} runs={} seed={} shifted={}\n", d.dimension,
      job.population, d.spec.settings.max_evaluations, d.spec.runs, d.spec.seed, d.shifted ? 1 : 0);
  for (const auto& a : d.spec.algorithms) text += fmt::format("algorithm {} = {}\n", a.label, a.id);
  for (const auto& id : job.pagmo) text += fmt::format("pagmo {}\n", id);
  for (const auto& p : d.spec.problems) text += fmt::format("problem {}\n", p.key);
  return text;
}

void run_bench(BenchJob& job, const optim::ExperimentProgress& on_run) {
  results::BenchData& d = job.data;
  d.records = optim::run_experiment(d.spec, on_run);
  if (job.pagmo.empty()) return;
  auto extra = peers::run_pagmo_experiment(d.spec, job.pagmo, job.population);
  for (auto& a : extra.algorithms) {
    a.label = peers::algorithm_display_name(a.id);
    d.spec.algorithms.push_back(std::move(a));
  }
  d.records.insert(d.records.end(), extra.records.begin(), extra.records.end());
}

}  // namespace auvplan::app
