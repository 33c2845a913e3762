// SPDX-License-Identifier: MIT
// One contract suite run over every optimizer (and the AMFA variants of the ablation).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/rng.h"
#include "optim/benchmark_functions.h"
#include "optim/optimizer.h"
#include "test_problems.h"

namespace auvplan::optim {
namespace {

using testing::RecordingSphere;
using testing::SnapToPoint;

struct Case {
  std::string name;
  std::string id;
  AlgorithmOptions options;
  // Loose target on the 10-D sphere after 20,000 evaluations (a random point has E f ≈ 87, the
  // best of the initial 40 is ~40): variants known to be weak get a looser one.
  double sphere_target = 1.0;
  // RepairMemory::kLamarckian: the optimizer keeps repaired points (else it keeps its own).
  bool keeps_repaired = true;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const auto& id : optimizer_ids()) out.push_back({id, id, AlgorithmOptions{}});
  AlgorithmOptions o;
  o.amfa.autonomous_flight = false;
  out.push_back({"amfa_no_afs", "amfa", o});
  o = {};
  o.amfa.step = AmfaStep::kLiteral;
  o.amfa.attraction = AttractionSign::kLiteral;
  out.push_back({"amfa_literal", "amfa", o, 10.0});  // eq. (3) literally barely moves
  o = {};
  o.amfa.step = AmfaStep::kRootD;
  o.amfa.distance = DistanceMetric::kNormalized;
  o.amfa.brightest = BrightestMove::kStay;
  out.push_back({"amfa_rootd_normalized_stay", "amfa", o});
  o = {};
  o.amfa.evaluation = FireflyEvaluation::kEachSweep;
  out.push_back({"amfa_sweep", "amfa", o});
  o = {};
  o.fa.evaluation = FireflyEvaluation::kEachSweep;
  o.fa.distance = DistanceMetric::kNormalized;
  out.push_back({"fa_sweep_normalized", "fa", o});
  o = {};
  o.ga.elitism = false;
  o.ga.fitness = GaFitness::kInverse;
  o.ga.mutation_rate = 0.3;  // the per-bit mutation path
  out.push_back({"ga_inverse_no_elitism", "ga", o, 30.0});
  o = {};
  o.ga.mutation = GaMutation::kPerBit;
  out.push_back({"ga_per_bit", "ga", o, 5.0});  // pm = 1/D per bit: ~20 of 600 bits per child
  o = {};
  o.ga.mutation = GaMutation::kPerVariable;
  out.push_back({"ga_per_variable", "ga", o});
  o = {};
  o.pso.velocity_limit = PsoVelocityLimit::kHalfRange;
  o.pso.max_velocity_fraction = 0.2;
  out.push_back({"pso_half_range", "pso", o});
  o = {};
  o.pso.repair = RepairMemory::kBaldwinian;
  out.push_back({"pso_baldwinian", "pso", o, 1.0, false});
  o = {};
  o.amfa.repair = RepairMemory::kBaldwinian;
  out.push_back({"amfa_baldwinian", "amfa", o, 1.0, false});
  return out;
}

class OptimizerContract : public ::testing::TestWithParam<Case> {
 protected:
  std::unique_ptr<Optimizer> make(int population = 10) const {
    AlgorithmOptions o = GetParam().options;
    o.population = population;
    return make_optimizer(GetParam().id, o);
  }
};

// Asymmetric, per-dimension bounds with the optimum in a corner region, so clamping is exercised.
Bounds odd_bounds() {
  return Bounds{{-5.0, 0.0, -1.0, 10.0, -100.0}, {10.0, 1.0, 1.0, 12.0, -99.0}};
}

TEST_P(OptimizerContract, SameSeedSameResult) {
  const auto opt = make();
  const auto f = BenchmarkFunction::paper(TestFunction::kRastrigin, RangeSet::kSmall, 8, false, 1);
  const RunSettings s{.max_evaluations = 3000};
  Rng a(123), b(123), c(124);
  const RunResult ra = opt->minimize(f, s, a);
  const RunResult rb = opt->minimize(f, s, b);
  const RunResult rc = opt->minimize(f, s, c);
  EXPECT_EQ(ra.best_value, rb.best_value);
  EXPECT_EQ(ra.best_point, rb.best_point);
  ASSERT_EQ(ra.improvements.size(), rb.improvements.size());
  for (std::size_t k = 0; k < ra.improvements.size(); ++k) {
    EXPECT_EQ(ra.improvements[k].evaluations, rb.improvements[k].evaluations);
    EXPECT_EQ(ra.improvements[k].best, rb.improvements[k].best);
  }
  EXPECT_NE(ra.best_point, rc.best_point);
}

TEST_P(OptimizerContract, UsesExactlyTheBudget) {
  const auto opt = make(10);
  for (std::uint64_t budget : {1u, 7u, 10u, 11u, 57u, 1000u, 1234u}) {
    RecordingSphere p(odd_bounds(), {9.0, 0.5, 0.0, 11.0, -99.5});
    Rng rng(budget);
    const RunResult r = opt->minimize(p, RunSettings{.max_evaluations = budget}, rng);
    EXPECT_EQ(r.evaluations, budget);
    EXPECT_EQ(p.points().size(), budget);
    EXPECT_EQ(r.termination, Termination::kMaxEvaluations);
  }
}

TEST_P(OptimizerContract, EveryEvaluatedPointIsInsideTheBounds) {
  const auto opt = make(10);
  const Bounds b = odd_bounds();
  RecordingSphere p(b, {-50.0, 5.0, 3.0, 0.0, 0.0});  // optimum outside: pushes against the walls
  Rng rng(9);
  opt->minimize(p, RunSettings{.max_evaluations = 5000}, rng);
  ASSERT_EQ(p.points().size(), 5000u);
  for (const auto& x : p.points()) {
    for (std::size_t d = 0; d < x.size(); ++d) {
      ASSERT_GE(x[d], b.lower[d]);
      ASSERT_LE(x[d], b.upper[d]);
    }
  }
}

TEST_P(OptimizerContract, ResultIsTheBestEvaluatedPoint) {
  const auto opt = make(10);
  RecordingSphere p(Bounds::uniform(4, -3.0, 3.0), {1.0, 1.0, 1.0, 1.0});
  Rng rng(5);
  const RunResult r = opt->minimize(p, RunSettings{.max_evaluations = 800}, rng);
  double best = 1e300;
  for (const auto& x : p.points()) {
    double s = 0;
    for (double v : x) s += (v - 1.0) * (v - 1.0);
    best = std::min(best, s);
  }
  EXPECT_EQ(r.best_value, best);
  double s = 0;
  for (double v : r.best_point) s += (v - 1.0) * (v - 1.0);
  EXPECT_EQ(s, r.best_value);
  ASSERT_FALSE(r.improvements.empty());
  EXPECT_EQ(r.improvements.front().evaluations, 1u);
  EXPECT_EQ(r.improvements.back().best, r.best_value);
}

TEST_P(OptimizerContract, ImproveHookIsHonouredAndKept) {
  // improve() snaps every candidate to P; an optimizer that keeps the repaired points (Lamarckian)
  // proposes points near P once its population has been repaired; a Baldwinian one does not.
  AlgorithmOptions o = GetParam().options;
  o.population = 10;
  o.fa.alpha = 1e-4;          // FA's fixed random step would otherwise keep it ±0.5 from P
  o.amfa.alpha_begin = 1e-4;  // (for the fixed-step ablation variant)
  o.amfa.alpha_end = 1e-4;
  o.ga.mutation_rate = 1e-3;
  const auto opt = make_optimizer(GetParam().id, o);
  const Bounds b = Bounds::uniform(6, -5.0, 5.0);
  const std::vector<double> p_point(6, -2.0);
  SnapToPoint p(b, p_point);
  Rng rng(77);
  const RunResult r =
      opt->minimize(p, RunSettings{.max_evaluations = 4000, .use_improve = true}, rng);
  ASSERT_EQ(p.proposed().size(), 4000u);  // once per evaluation
  for (const auto& x : p.evaluated()) ASSERT_EQ(x, p_point);
  EXPECT_EQ(r.best_point, p_point);
  std::size_t close = 0, total = 0;
  for (std::size_t k = 2000; k < p.proposed().size(); ++k) {
    for (double v : p.proposed()[k]) {
      close += std::fabs(v + 2.0) < 1e-3 ? 1 : 0;
      ++total;
    }
  }
  if (GetParam().keeps_repaired) {
    EXPECT_GT(static_cast<double>(close) / static_cast<double>(total), 0.9) << GetParam().name;
  } else {
    EXPECT_LT(static_cast<double>(close) / static_cast<double>(total), 0.01) << GetParam().name;
  }

  // Disabled: improve() is never called and the optimizer goes for the real optimum at 3.
  SnapToPoint q(b, p_point);
  Rng rng2(77);
  opt->minimize(q, RunSettings{.max_evaluations = 500, .use_improve = false}, rng2);
  EXPECT_TRUE(q.proposed().empty());
}

TEST_P(OptimizerContract, ReachesALooseTargetOnTenDimensionalSphere) {
  AlgorithmOptions o = GetParam().options;
  // Basic FA with the paper's γ = 1 on raw distances is a random walk in 10-D (β ≈ e^(−175));
  // the contract is checked with normalised distances (docs/algorithms.md has the numbers).
  o.fa.distance = DistanceMetric::kNormalized;
  const auto opt = make_optimizer(GetParam().id, o);
  const auto f = BenchmarkFunction::paper(TestFunction::kSphere, RangeSet::kSmall, 10, false, 1);
  // A random point has E f = 10·5.12²/3 ≈ 87; the best of 40 random points is ~40.
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Rng rng(seed);
    const RunResult r = opt->minimize(f, RunSettings{.max_evaluations = 20000}, rng);
    EXPECT_LT(r.best_value, GetParam().sphere_target) << GetParam().name << " seed " << seed;
  }
}

TEST_P(OptimizerContract, ZeroBudgetIsRejected) {
  const auto opt = make();
  RecordingSphere p(Bounds::uniform(2, -1, 1), {0, 0});
  Rng rng(1);
  EXPECT_THROW(opt->minimize(p, RunSettings{.max_evaluations = 0}, rng), std::invalid_argument);
}

std::string case_name(const ::testing::TestParamInfo<Case>& c) { return c.param.name; }

INSTANTIATE_TEST_SUITE_P(AllOptimizers, OptimizerContract, ::testing::ValuesIn(cases()), case_name);

}  // namespace
}  // namespace auvplan::optim
