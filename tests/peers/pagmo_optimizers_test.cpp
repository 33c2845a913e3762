// SPDX-License-Identifier: MIT
#include "peers/pagmo_optimizers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "core/rng.h"
#include "optim/benchmark_functions.h"
#include "optim/seeding.h"
#include "peers/peer_ids.h"

namespace auvplan::peers {
namespace {

using optim::BenchmarkFunction;
using optim::TestFunction;

BenchmarkFunction sphere10() {
  return BenchmarkFunction(TestFunction::kSphere, 10, {-100.0, 100.0});
}

class EveryPagmoAlgorithm : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPagmoAlgorithm, UsesExactlyTheBudgetAndReachesALooseTarget) {
  const BenchmarkFunction f = sphere10();
  const PagmoRun r = run_pagmo(GetParam(), f, {.max_evaluations = 20000, .population = 20}, 3);
  EXPECT_EQ(r.evaluations, 20000u);
  EXPECT_EQ(r.out_of_bounds, 0u);
  // From about 3e4 at random points in [-100, 100]^10 to below 10 (a loose target).
  EXPECT_LT(r.best_value, 10.0);
  EXPECT_EQ(f.evaluate(r.best_point), r.best_value);
  // A whole number of generations: pagmo returned its population, whose champion is our best.
  EXPECT_EQ(r.champion_f, r.best_value);
  ASSERT_FALSE(r.improvements.empty());
  EXPECT_EQ(r.improvements.front().evaluations, 1u);
  EXPECT_EQ(r.improvements.back().best, r.best_value);
  for (std::size_t i = 1; i < r.improvements.size(); ++i) {
    EXPECT_LT(r.improvements[i].best, r.improvements[i - 1].best);
    EXPECT_GT(r.improvements[i].evaluations, r.improvements[i - 1].evaluations);
  }
}

TEST_P(EveryPagmoAlgorithm, StopsMidGenerationAtAnOddBudget) {
  const BenchmarkFunction f = sphere10();
  for (const std::uint64_t budget : {1u, 13u, 20u, 1234u}) {
    const PagmoRun r = run_pagmo(GetParam(), f, {.max_evaluations = budget, .population = 20}, 3);
    EXPECT_EQ(r.evaluations, budget) << GetParam() << " budget " << budget;
    EXPECT_EQ(r.out_of_bounds, 0u);
    // Only a run that ends on a generation boundary has a final population to ask.
    EXPECT_EQ(std::isnan(r.champion_f), (budget - 20) % 20 != 0 || budget < 20) << budget;
  }
}

TEST_P(EveryPagmoAlgorithm, SameSeedSameRunAndOurInitialPopulation) {
  const BenchmarkFunction f = sphere10();
  const PagmoSettings s{.max_evaluations = 3000, .population = 20};
  const PagmoRun a = run_pagmo(GetParam(), f, s, 11);
  const PagmoRun b = run_pagmo(GetParam(), f, s, 11);
  const PagmoRun c = run_pagmo(GetParam(), f, s, 12);
  EXPECT_EQ(a.best_value, b.best_value);
  EXPECT_EQ(a.best_point, b.best_point);
  EXPECT_EQ(a.improvements.size(), b.improvements.size());
  EXPECT_NE(a.best_value, c.best_value);
  // The first evaluation is the first point our optimizers draw from Rng(11).
  Rng rng(11);
  std::vector<double> x0(10);
  for (double& v : x0) v = rng.uniform(-100.0, 100.0);
  EXPECT_EQ(a.improvements.front().best, f.evaluate(x0));
}

INSTANTIATE_TEST_SUITE_P(Algorithms, EveryPagmoAlgorithm,
                         ::testing::ValuesIn(pagmo_algorithm_ids()), [](const auto& param_info) {
                           std::string name = param_info.param;
                           for (char& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

TEST(PagmoRun, BadInputThrowsNamingTheField) {
  const BenchmarkFunction f = sphere10();
  auto message = [&](const std::string& id, PagmoSettings s) {
    try {
      (void)run_pagmo(id, f, s, 1);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_EQ(message("pagmo-gwo", {}),
            "unknown pagmo algorithm 'pagmo-gwo' (expected one of: pagmo-pso, pagmo-sga, "
            "pagmo-de, pagmo-cmaes)");
  EXPECT_EQ(message("pagmo-de", {.max_evaluations = 100, .population = 4}),
            "pagmo.population must be >= 5 for pagmo-de, got 4");
  EXPECT_EQ(message("pagmo-cmaes", {.max_evaluations = 100, .population = 4}),
            "pagmo.population must be >= 5 for pagmo-cmaes, got 4");
  EXPECT_EQ(message("pagmo-pso", {.max_evaluations = 100, .population = 1}),
            "pagmo.population must be >= 2 for pagmo-pso, got 1");
  EXPECT_EQ(message("pagmo-sga", {.max_evaluations = 0, .population = 10}),
            "pagmo.max_evaluations must be >= 1, got 0");
  EXPECT_EQ(message("pagmo-sga", {.max_evaluations = 100, .population = 2}), "no exception");
}

optim::ExperimentSpec small_spec(unsigned threads) {
  optim::ExperimentSpec spec;
  spec.algorithms = {{"pso", "pso", {}}};
  spec.problems = {
      {"sphere/small", std::make_shared<BenchmarkFunction>(sphere10())},
      {"rastrigin/small", std::make_shared<BenchmarkFunction>(BenchmarkFunction::paper(
                              TestFunction::kRastrigin, optim::RangeSet::kSmall, 10, false, 1))}};
  spec.runs = 3;
  spec.seed = 5;
  spec.settings.max_evaluations = 1000;
  spec.checkpoints = {1, 10, 100, 1000};
  spec.threads = threads;
  return spec;
}

TEST(PagmoExperiment, RecordsAppendToOurExperiment) {
  const optim::ExperimentSpec spec = small_spec(1);
  const std::vector<std::string> ids{"pagmo-pso", "pagmo-cmaes"};
  const PagmoExperiment e = run_pagmo_experiment(spec, ids, 20);
  ASSERT_EQ(e.algorithms.size(), 2u);
  EXPECT_EQ(e.algorithms[1].label, "pagmo-cmaes");
  EXPECT_EQ(e.algorithms[1].options.population, 20);
  ASSERT_EQ(e.records.size(), 2u * 2u * 3u);
  // Numbered after our one algorithm, in record_index order once appended.
  optim::ExperimentSpec merged = spec;
  merged.algorithms.insert(merged.algorithms.end(), e.algorithms.begin(), e.algorithms.end());
  std::vector<optim::RunRecord> records(spec.problems.size() * 3);  // stand-ins for ours
  records.insert(records.end(), e.records.begin(), e.records.end());
  for (std::size_t a = 1; a < 3; ++a) {
    for (std::size_t p = 0; p < 2; ++p) {
      for (int r = 0; r < 3; ++r) {
        const optim::RunRecord& rec = records[optim::record_index(merged, a, p, r)];
        EXPECT_EQ(rec.algorithm, a);
        EXPECT_EQ(rec.problem, p);
        EXPECT_EQ(rec.run, r);
        EXPECT_EQ(rec.seed,
                  optim::stream_seed(5, spec.problems[p].key, static_cast<std::uint64_t>(r)));
        EXPECT_EQ(rec.evaluations, 1000u);
        ASSERT_EQ(rec.trace.size(), 4u);
        EXPECT_EQ(rec.trace.back().best, rec.best_value);
      }
    }
  }
}

TEST(PagmoExperiment, SameResultsForAnyThreadCount) {
  const std::vector<std::string> ids{"pagmo-sga", "pagmo-de"};
  const PagmoExperiment one = run_pagmo_experiment(small_spec(1), ids, 10);
  const PagmoExperiment two = run_pagmo_experiment(small_spec(2), ids, 10);
  ASSERT_EQ(one.records.size(), two.records.size());
  for (std::size_t i = 0; i < one.records.size(); ++i) {
    EXPECT_EQ(one.records[i].best_value, two.records[i].best_value);
    EXPECT_EQ(one.records[i].best_point, two.records[i].best_point);
  }
}

TEST(PagmoExperiment, RejectsDuplicatesAndUnknownIds) {
  const optim::ExperimentSpec spec = small_spec(1);
  const std::vector<std::string> dup{"pagmo-pso", "pagmo-pso"};
  EXPECT_THROW((void)run_pagmo_experiment(spec, dup, 10), std::invalid_argument);
  const std::vector<std::string> ours{"pso"};
  EXPECT_THROW((void)run_pagmo_experiment(spec, ours, 10), std::invalid_argument);
  EXPECT_THROW((void)run_pagmo_experiment(spec, {}, 10), std::invalid_argument);
}

}  // namespace
}  // namespace auvplan::peers
