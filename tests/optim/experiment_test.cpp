// SPDX-License-Identifier: MIT
#include "optim/experiment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "optim/benchmark_functions.h"
#include "optim/seeding.h"

namespace auvplan::optim {
namespace {

ProblemEntry entry(TestFunction f, RangeSet r) {
  return {std::string(test_function_id(f)) + "/" + std::string(range_set_id(r)),
          std::make_shared<BenchmarkFunction>(BenchmarkFunction::paper(f, r, 6, false, 1))};
}

ExperimentSpec small_spec() {
  ExperimentSpec s;
  for (const auto& id : optimizer_ids()) {
    AlgorithmOptions o;
    o.population = 8;
    s.algorithms.push_back({id, id, o});
  }
  s.problems = {entry(TestFunction::kRastrigin, RangeSet::kSmall),
                entry(TestFunction::kZakharov, RangeSet::kWide)};
  s.runs = 3;
  s.seed = 99;
  s.settings.max_evaluations = 700;
  s.checkpoints = trace_checkpoints(700, 5, 7);
  return s;
}

void expect_same(const RunRecord& a, const RunRecord& b) {
  EXPECT_EQ(a.algorithm, b.algorithm);
  EXPECT_EQ(a.problem, b.problem);
  EXPECT_EQ(a.run, b.run);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.best_value, b.best_value);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.best_point, b.best_point);
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t k = 0; k < a.trace.size(); ++k) {
    EXPECT_EQ(a.trace[k].evaluations, b.trace[k].evaluations);
    EXPECT_EQ(a.trace[k].best, b.trace[k].best);
  }
}

TEST(Experiment, IdenticalForAnyThreadCount) {
  ExperimentSpec spec = small_spec();
  spec.threads = 1;
  const auto one = run_experiment(spec);
  ASSERT_EQ(one.size(), 4u * 2u * 3u);
  for (unsigned threads : {2u, 3u, 7u}) {
    spec.threads = threads;
    const auto many = run_experiment(spec);
    ASSERT_EQ(many.size(), one.size());
    for (std::size_t k = 0; k < one.size(); ++k) expect_same(one[k], many[k]);
  }
}

TEST(Experiment, RecordsComeInAFixedOrderWithStreamSeeds) {
  const ExperimentSpec spec = small_spec();
  const auto recs = run_experiment(spec);
  for (std::size_t a = 0; a < spec.algorithms.size(); ++a) {
    for (std::size_t p = 0; p < spec.problems.size(); ++p) {
      for (int r = 0; r < spec.runs; ++r) {
        const RunRecord& rec = recs[record_index(spec, a, p, r)];
        EXPECT_EQ(rec.algorithm, a);
        EXPECT_EQ(rec.problem, p);
        EXPECT_EQ(rec.run, r);
        EXPECT_EQ(rec.seed, stream_seed(99, spec.problems[p].key, static_cast<std::uint64_t>(r)));
        EXPECT_EQ(rec.evaluations, 700u);
        EXPECT_EQ(rec.trace.back().evaluations, 700u);
        EXPECT_EQ(rec.trace.back().best, rec.best_value);
      }
    }
  }
}

TEST(Experiment, AResultDoesNotDependOnWhatElseWasSelected) {
  ExperimentSpec full = small_spec();
  const auto all = run_experiment(full);
  ExperimentSpec part = small_spec();
  part.algorithms = {full.algorithms[2]};  // pso alone
  part.problems = {full.problems[1]};      // zakharov/wide alone
  const auto some = run_experiment(part);
  for (int r = 0; r < 3; ++r) {
    RunRecord want = all[record_index(full, 2, 1, r)];
    want.algorithm = 0;
    want.problem = 0;
    expect_same(some[record_index(part, 0, 0, r)], want);
  }
}

TEST(Experiment, ReportsProgressForEveryRun) {
  ExperimentSpec spec = small_spec();
  spec.threads = 2;
  std::size_t calls = 0, last = 0;
  run_experiment(spec, [&](const RunRecord&, std::size_t done, std::size_t total) {
    ++calls;
    EXPECT_EQ(done, last + 1);
    last = done;
    EXPECT_EQ(total, 24u);
  });
  EXPECT_EQ(calls, 24u);
}

TEST(Experiment, RejectsBadSpecs) {
  ExperimentSpec spec = small_spec();
  spec.runs = 0;
  EXPECT_THROW(run_experiment(spec), std::invalid_argument);
  spec = small_spec();
  spec.algorithms.push_back(spec.algorithms[0]);
  EXPECT_THROW(run_experiment(spec), std::invalid_argument);
  spec = small_spec();
  spec.algorithms[0].options.population = 1;
  EXPECT_THROW(run_experiment(spec), std::invalid_argument);
}

TEST(TraceCheckpoints, LogAndLinearAscendingUnique) {
  const auto c = trace_checkpoints(60000);
  ASSERT_FALSE(c.empty());
  EXPECT_EQ(c.front(), 1u);
  EXPECT_EQ(c.back(), 60000u);
  for (std::size_t k = 1; k < c.size(); ++k) EXPECT_LT(c[k - 1], c[k]);
  // 10 per decade up to 10^4.7 plus 50 linear points (a few coincide).
  EXPECT_GT(c.size(), 90u);
  EXPECT_LT(c.size(), 110u);
  EXPECT_NE(std::find(c.begin(), c.end(), 1000u), c.end());
  EXPECT_NE(std::find(c.begin(), c.end(), 1200u), c.end());
}

TEST(Summarize, PaperTermsAndZeroCounts) {
  const std::vector<double> v = {0.0, 0.0, 1e-9, 3.0, 1.0};
  const RunStatistics s = summarize(v);
  EXPECT_EQ(s.runs, 5u);
  EXPECT_EQ(s.best, 0.0);
  EXPECT_EQ(s.worst, 3.0);
  EXPECT_DOUBLE_EQ(s.mean, (1e-9 + 4.0) / 5.0);
  EXPECT_EQ(s.median, 1e-9);
  EXPECT_EQ(s.exact_zeros, 2u);
  EXPECT_EQ(s.below_threshold, 3u);
  const double m = s.mean;
  const double ss = 2 * m * m + (1e-9 - m) * (1e-9 - m) + (3 - m) * (3 - m) + (1 - m) * (1 - m);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(ss / 4.0));
  EXPECT_EQ(summarize(std::vector<double>{2.0}).std, 0.0);
}

TEST(Experiment, EveryAblationVariantChangesTheResultOfTheDefaultAmfa) {
  AlgorithmOptions base;
  base.population = 8;
  ExperimentSpec spec;
  spec.algorithms = amfa_ablation_variants(base);
  ASSERT_GE(spec.algorithms.size(), 2u);
  EXPECT_EQ(spec.algorithms.front().label, "amfa");
  std::set<std::string> labels;
  for (const auto& a : spec.algorithms) {
    EXPECT_EQ(a.id, "amfa");
    EXPECT_EQ(a.options.population, base.population) << a.label;
    EXPECT_TRUE(labels.insert(a.label).second) << "duplicate label " << a.label;
  }
  spec.problems = {entry(TestFunction::kRastrigin, RangeSet::kSmall)};
  spec.runs = 1;
  spec.seed = 5;
  spec.settings.max_evaluations = 600;
  spec.checkpoints = trace_checkpoints(600, 5, 7);
  spec.threads = 1;
  const auto records = run_experiment(spec);
  ASSERT_EQ(records.size(), spec.algorithms.size());
  // Same initial population (common random numbers), so only the changed ingredient can make a
  // variant end elsewhere: a variant that reproduces the default bit for bit changes nothing.
  for (std::size_t k = 1; k < records.size(); ++k) {
    EXPECT_NE(records[k].best_value, records[0].best_value) << spec.algorithms[k].label;
  }
}

}  // namespace
}  // namespace auvplan::optim
