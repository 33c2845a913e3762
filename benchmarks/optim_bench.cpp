// SPDX-License-Identifier: MIT
// Speed of the test functions and the optimizers (docs/performance.md has the numbers and method).
//   build/benchmarks/auvplan_bench_optim --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/rng.h"
#include "optim/benchmark_functions.h"
#include "optim/optimizer.h"

namespace {

using auvplan::Rng;
using namespace auvplan::optim;

constexpr std::size_t kDim = 30;
constexpr std::uint64_t kEvaluations = 60000;

// 1,000 random points in the small range, cycled: 60,000 evaluations per iteration, like one run.
std::vector<double> random_points(TestFunction f) {
  const FunctionRange r = paper_range(f, RangeSet::kSmall);
  Rng rng(7);
  std::vector<double> x(1000 * kDim);
  for (double& v : x) v = rng.uniform(r.lower, r.upper);
  return x;
}

void BM_BareEvaluations(benchmark::State& state) {
  const auto f = static_cast<TestFunction>(state.range(0));
  const auto problem = BenchmarkFunction::paper(f, RangeSet::kSmall, kDim, false, 1);
  const std::vector<double> x = random_points(f);
  for (auto _ : state) {
    double sum = 0.0;
    for (std::uint64_t k = 0; k < kEvaluations; ++k) {
      sum += problem.evaluate(std::span<const double>(x.data() + (k % 1000) * kDim, kDim));
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetLabel(std::string(test_function_id(f)) + ", 60000 evaluations");
  state.counters["ns_per_eval"] = benchmark::Counter(
      static_cast<double>(kEvaluations),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BareEvaluations)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);

// The same Rastrigin with scalar libm cos, to show what the project's vectorisable cos buys.
void BM_BareRastriginLibm(benchmark::State& state) {
  const std::vector<double> x = random_points(TestFunction::kRastrigin);
  for (auto _ : state) {
    double sum = 0.0;
    for (std::uint64_t k = 0; k < kEvaluations; ++k) {
      const double* z = x.data() + (k % 1000) * kDim;
      double s = 0.0;
      for (std::size_t i = 0; i < kDim; ++i)
        s += z[i] * z[i] - 10.0 * std::cos(2.0 * std::numbers::pi * z[i]) + 10.0;
      sum += s;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetLabel("rastrigin with std::cos, 60000 evaluations");
}
BENCHMARK(BM_BareRastriginLibm)->Unit(benchmark::kMillisecond);

// One full run (60,000 evaluations, population 40, D = 30) per iteration.
void BM_Run(benchmark::State& state) {
  const std::string id = optimizer_ids()[static_cast<std::size_t>(state.range(0))];
  const auto f = static_cast<TestFunction>(state.range(1));
  const auto problem = BenchmarkFunction::paper(f, RangeSet::kSmall, kDim, false, 1);
  const auto opt = make_optimizer(id, AlgorithmOptions{});
  std::uint64_t seed = 1;
  for (auto _ : state) {
    Rng rng(seed++);
    benchmark::DoNotOptimize(
        opt->minimize(problem, RunSettings{.max_evaluations = kEvaluations}, rng));
  }
  state.SetLabel(id + " on " + std::string(test_function_id(f)));
  state.counters["ns_per_eval"] = benchmark::Counter(
      static_cast<double>(kEvaluations),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Run)
    ->ArgsProduct({{0, 1, 2, 3},
                   {static_cast<int>(TestFunction::kSphere),
                    static_cast<int>(TestFunction::kRastrigin)}})
    ->Unit(benchmark::kMillisecond);

// GA with one expected bit flip per child (pm = 1/L per bit, L = 600 bits; the default per-variable
// pm = 1/D also flips ~1 bit per child) instead of pm = 1/D per bit (~20 flips per child): shows
// what the mutation rate costs.
void BM_RunGaOneFlip(benchmark::State& state) {
  const auto problem =
      BenchmarkFunction::paper(TestFunction::kSphere, RangeSet::kSmall, kDim, false, 1);
  AlgorithmOptions o;
  o.ga.mutation = GaMutation::kPerBit;
  o.ga.mutation_rate = 1.0 / (20.0 * kDim);
  const auto opt = make_optimizer("ga", o);
  std::uint64_t seed = 1;
  for (auto _ : state) {
    Rng rng(seed++);
    benchmark::DoNotOptimize(
        opt->minimize(problem, RunSettings{.max_evaluations = kEvaluations}, rng));
  }
  state.SetLabel("ga, pm = 1/600, on sphere");
}
BENCHMARK(BM_RunGaOneFlip)->Unit(benchmark::kMillisecond);

}  // namespace
