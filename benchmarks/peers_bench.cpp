// SPDX-License-Identifier: MIT
// The peers side by side (issue 8).
//   build/benchmarks/auvplan_bench_peers --benchmark_filter=EqualTime
// runs, for the paper's experiments 1 and 2 (scenarios/paper-exp{1,2}.yaml: same region, ETOPO5,
// 111.12× compression, 30 route points, k = 0.9553, 40 fireflies, 60,000 evaluations, 20 m
// clearance), AMFA for 5 seeded runs on one thread, then each OMPL planner once per AMFA run with
// that run's wall time as its budget, and prints the metric table; the counters give AMFA's median
// length / the best OMPL planner's median length (ratio < 1: AMFA's paths are shorter).
//   build/benchmarks/auvplan_bench_peers --benchmark_filter='Pagmo|Ours'
// times pagmo2's runs against ours on the 30-D Sphere and Rastrigin (60,000 evaluations, m = 40).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "core/rng.h"
#include "optim/benchmark_functions.h"
#include "optim/optimizer.h"
#include "peers/metrics.h"
#include "peers/pagmo_optimizers.h"
#include "peers/peer_ids.h"
#include "peers/peer_planner.h"
#include "planning/planner.h"
#include "terrain/load_terrain.h"

namespace {

using namespace auvplan;

const GeoBox kPaperRegion{111.0, 113.0, 15.5, 17.5};

const terrain::Terrain& paper_terrain() {
  static const terrain::Terrain t = terrain::load_terrain(
      terrain::Etopo5Source{.georeferencing = terrain::Etopo5Georeferencing::kFileAxis},
      kPaperRegion, 111.12);
  return t;
}

planning::PlanRequest paper_request(int experiment) {
  planning::PlanRequest q;
  if (experiment == 1) {
    q.start = {111.10, 17.07, 300.0};
    q.goal = {112.50, 16.69, 300.0};
  } else {
    q.start = {111.30, 15.87, 230.0};
    q.goal = {112.80, 17.11, 450.0};
  }
  q.path.route_points = 30;
  q.path.operators.resistance = 0.9553;
  q.algorithm_options.population = 40;
  q.max_evaluations = 60000;
  q.runs = 5;
  q.seed = 1;
  q.threads = 1;  // one run at a time, so a run's wall time is what one core gives it
  return q;
}

double median_feasible_km(const planning::PlanResult& r, const std::string& id) {
  std::vector<double> km;
  for (const auto& run : r.runs) {
    if (run.algorithm == id && run.status == planning::PlanStatus::kFeasible) {
      km.push_back(run.length_km);
    }
  }
  return km.empty() ? std::numeric_limits<double>::quiet_NaN() : planning::median(km);
}

// AMFA, then every OMPL planner at AMFA's wall time (run r gets AMFA run r's seconds).
void BM_EqualTime(benchmark::State& state) {
  const int experiment = static_cast<int>(state.range(0));
  const bool simplify = state.range(1) != 0;
  planning::PlanRequest q = paper_request(experiment);
  q.algorithms = {"amfa"};
  for (const auto& id : peers::ompl_planner_ids()) q.algorithms.push_back(id);
  peers::PeerPlanOptions o;
  o.match_time_of = "amfa";
  o.ompl.simplify = simplify;
  peers::PeerPlanResult out;
  for (auto _ : state) out = peers::plan_with_peers(paper_terrain(), q, o);
  const planning::PlanResult& r = out.result;
  const double amfa = median_feasible_km(r, "amfa");
  double best = std::numeric_limits<double>::infinity();
  std::string best_id;
  for (const auto& id : peers::ompl_planner_ids()) {
    const double km = median_feasible_km(r, id);
    state.counters[id + "_km"] = km;
    if (km < best) best = km, best_id = id;
  }
  std::vector<double> amfa_s;
  for (const auto& run : r.runs) {
    if (run.algorithm == "amfa") amfa_s.push_back(run.seconds);
  }
  state.counters["amfa_km"] = amfa;
  state.counters["amfa_s"] = planning::median(amfa_s);
  state.counters["ratio"] = amfa / best;
  std::printf("\npaper experiment %d, OMPL simplify %s, OMPL budget = AMFA run's wall time\n%s",
              experiment, simplify ? "on" : "off", peers::metrics_markdown(r).c_str());
  std::printf("AMFA median / best OMPL median (%s) = %.4f / %.4f = %.4f\n", best_id.c_str(), amfa,
              best, amfa / best);
}
BENCHMARK(BM_EqualTime)->ArgsProduct({{1, 2}, {0, 1}})->Unit(benchmark::kSecond)->Iterations(1);

// Each OMPL planner with a fixed 1 s or 5 s budget and the simplifier (what OMPL gets without the
// matched budget), 5 runs.
void BM_FixedTime(benchmark::State& state) {
  const int experiment = static_cast<int>(state.range(0));
  planning::PlanRequest q = paper_request(experiment);
  q.algorithms = peers::ompl_planner_ids();
  peers::PeerPlanOptions o;
  o.ompl.time_limit_s = static_cast<double>(state.range(1));
  o.ompl.simplify = true;
  peers::PeerPlanResult out;
  for (auto _ : state) out = peers::plan_with_peers(paper_terrain(), q, o);
  for (const auto& id : peers::ompl_planner_ids()) {
    state.counters[id + "_km"] = median_feasible_km(out.result, id);
  }
  std::printf("\npaper experiment %d, OMPL %d s budget, simplify on\n%s", experiment,
              static_cast<int>(state.range(1)), peers::metrics_markdown(out.result).c_str());
}
BENCHMARK(BM_FixedTime)->ArgsProduct({{1, 2}, {1, 5}})->Unit(benchmark::kSecond)->Iterations(1);

// pagmo2 against ours on the same function, budget and population.
void BM_PagmoRun(benchmark::State& state, const char* id, optim::TestFunction f) {
  const auto problem = optim::BenchmarkFunction::paper(f, optim::RangeSet::kSmall, 30, false, 1);
  const peers::PagmoSettings s{.max_evaluations = 60000, .population = 40};
  std::uint64_t seed = 1;
  double best = 0.0;
  for (auto _ : state) best = peers::run_pagmo(id, problem, s, derive_seed(1, seed++)).best_value;
  state.counters["best"] = best;
}
BENCHMARK_CAPTURE(BM_PagmoRun, pso_sphere, "pagmo-pso", optim::TestFunction::kSphere)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PagmoRun, pso_rastrigin, "pagmo-pso", optim::TestFunction::kRastrigin)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PagmoRun, cmaes_sphere, "pagmo-cmaes", optim::TestFunction::kSphere)
    ->Unit(benchmark::kMillisecond);

void BM_OursRun(benchmark::State& state, const char* id, optim::TestFunction f) {
  const auto problem = optim::BenchmarkFunction::paper(f, optim::RangeSet::kSmall, 30, false, 1);
  const auto opt = optim::make_optimizer(id, optim::AlgorithmOptions{});
  const optim::RunSettings s{.max_evaluations = 60000, .use_improve = false};
  std::uint64_t seed = 1;
  double best = 0.0;
  for (auto _ : state) {
    Rng rng(derive_seed(1, seed++));
    best = opt->minimize(problem, s, rng).best_value;
  }
  state.counters["best"] = best;
}
BENCHMARK_CAPTURE(BM_OursRun, pso_sphere, "pso", optim::TestFunction::kSphere)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OursRun, pso_rastrigin, "pso", optim::TestFunction::kRastrigin)
    ->Unit(benchmark::kMillisecond);

}  // namespace
