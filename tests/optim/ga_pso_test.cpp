// SPDX-License-Identifier: MIT
// GA- and PSO-specific behaviour: the two readings of GA's pm, PSO's Vmax
// reference, and what PSO and AMFA keep of a repaired candidate.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/rng.h"
#include "optim/optimizer.h"
#include "test_problems.h"

namespace auvplan::optim {
namespace {

using testing::RecordingSphere;
using testing::SnapToPoint;

// GA with 8-bit genes on [0, 255]: a decoded coordinate is its gene exactly.
constexpr int kBits = 8;
Bounds byte_bounds() { return Bounds::uniform(5, 0.0, 255.0); }

std::vector<std::uint64_t> genes_of(const std::vector<double>& x) {
  std::vector<std::uint64_t> g;
  for (double v : x) g.push_back(static_cast<std::uint64_t>(std::llround(v)));
  return g;
}

double cost(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += (v - 100.0) * (v - 100.0);
  return s;
}

// Runs a GA without crossover and records every evaluated point. With
// population 2 and elitism, every generation keeps the best individual so far
// and evaluates one child of a roulette parent; windowing gives the worse of
// the two weight 0, so the parent is the best individual so far.
std::vector<std::vector<double>> ga_points(GaMutation mutation, double rate, std::uint64_t seed) {
  AlgorithmOptions o;
  o.population = 2;
  o.ga.bits_per_variable = kBits;
  o.ga.crossover_rate = 0.0;
  o.ga.mutation = mutation;
  o.ga.mutation_rate = rate;
  RecordingSphere p(byte_bounds(), std::vector<double>(5, 100.0));
  Rng rng(seed);
  make_optimizer("ga", o)->minimize(p, RunSettings{.max_evaluations = 400}, rng);
  return p.points();
}

// For every child whose parent is known, the XOR of its genes with its
// parent's, per variable. The population is {best so far, last child}; when
// both cost the same, selection is uniform and the parent ambiguous, so that
// child is skipped.
std::vector<std::vector<std::uint64_t>> flips_from_parent(
    const std::vector<std::vector<double>>& pts) {
  std::vector<std::vector<std::uint64_t>> out;
  std::size_t best = cost(pts[0]) <= cost(pts[1]) ? 0 : 1;
  std::size_t other = 1 - best;
  for (std::size_t k = 2; k < pts.size(); ++k) {
    if (cost(pts[best]) < cost(pts[other])) {
      const auto c = genes_of(pts[k]), p = genes_of(pts[best]);
      std::vector<std::uint64_t> x;
      for (std::size_t d = 0; d < c.size(); ++d) x.push_back(c[d] ^ p[d]);
      out.push_back(x);
    }
    if (cost(pts[k]) < cost(pts[best])) {
      other = best;
      best = k;
    } else {
      other = k;
    }
  }
  return out;
}

TEST(Ga, PerVariableMutationFlipsExactlyOneBitOfEveryMutatedVariable) {
  // pm = 1 per variable: every variable of every child differs from its parent
  // by exactly one bit, and which bit is uniform over the variable's bits
  // (every bit position gets used).
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto pts = ga_points(GaMutation::kPerVariable, 1.0, seed);
    ASSERT_EQ(pts.size(), 400u);
    const auto flips = flips_from_parent(pts);
    ASSERT_GT(flips.size(), 300u);
    std::uint64_t used = 0;
    for (const auto& child : flips) {
      for (const std::uint64_t x : child) {
        ASSERT_EQ(std::popcount(x), 1) << "seed " << seed;
        used |= x;
      }
    }
    EXPECT_EQ(used, (std::uint64_t{1} << kBits) - 1) << "seed " << seed;
  }
}

TEST(Ga, PerVariableMutationMutatesAboutDTimesPmVariables) {
  // pm = 0.2 per variable, D = 5: one mutated variable per child on average,
  // each by one bit.
  std::size_t children = 0, mutated = 0;
  for (std::uint64_t seed : {4u, 5u, 6u, 7u}) {
    for (const auto& child : flips_from_parent(ga_points(GaMutation::kPerVariable, 0.2, seed))) {
      ++children;
      for (const std::uint64_t x : child) {
        ASSERT_LE(std::popcount(x), 1);
        mutated += static_cast<std::size_t>(std::popcount(x));
      }
    }
  }
  ASSERT_GT(children, 1000u);
  EXPECT_NEAR(static_cast<double>(mutated) / static_cast<double>(children), 1.0, 0.15);
}

TEST(Ga, PerBitMutationFlipsSeveralBitsOfAVariable) {
  // The other reading at the same nominal rate, per bit: ~L·pm = 8 flips per
  // child, several bits of one variable at a time.
  int most = 0;
  for (const auto& child : flips_from_parent(ga_points(GaMutation::kPerBit, 0.2, 4))) {
    for (const std::uint64_t x : child) most = std::max(most, std::popcount(x));
  }
  EXPECT_GE(most, 3);
}

// PSO on one asymmetric dimension [10, 20] (max |bound| 20, half range 5) with
// the optimum outside, so velocities saturate: returns the largest move of a
// particle between its consecutive points.
double largest_pso_step(PsoVelocityLimit limit) {
  AlgorithmOptions o;
  o.population = 4;
  o.pso.max_velocity_fraction = 0.1;
  o.pso.velocity_limit = limit;
  RecordingSphere p(Bounds{{10.0, -1.0}, {20.0, 1.0}}, {100.0, 0.0});
  Rng rng(3);
  make_optimizer("pso", o)->minimize(p, RunSettings{.max_evaluations = 400}, rng);
  double largest = 0.0;
  const auto& pts = p.points();
  for (std::size_t k = 4; k < pts.size(); ++k) {
    largest = std::max(largest, std::fabs(pts[k][0] - pts[k - 4][0]));  // particle k mod 4
  }
  return largest;
}

TEST(Pso, VmaxIsAFractionOfTheBoundMagnitudeOrOfHalfTheRange) {
  const double magnitude = largest_pso_step(PsoVelocityLimit::kMagnitude);   // Vmax = 0.1·20 = 2
  const double half_range = largest_pso_step(PsoVelocityLimit::kHalfRange);  // Vmax = 0.1·5 = 0.5
  EXPECT_LE(magnitude, 2.0 + 1e-12);
  EXPECT_GT(magnitude, 1.0);
  EXPECT_LE(half_range, 0.5 + 1e-12);
  EXPECT_GT(half_range, 0.25);
}

// improve() snaps every candidate to P (cost is then constant). Lamarckian
// optimizers propose points near P once repaired (contract test
// ImproveHookIsHonouredAndKept); Baldwinian ones keep their own coordinates,
// while the run's best point is still the repaired one.
TEST(RepairMemory, BaldwinianOptimizersKeepTheirOwnCoordinates) {
  for (const char* id : {"pso", "amfa"}) {
    AlgorithmOptions o;
    o.population = 10;
    o.pso.repair = RepairMemory::kBaldwinian;
    o.amfa.repair = RepairMemory::kBaldwinian;
    const Bounds b = Bounds::uniform(6, -5.0, 5.0);
    const std::vector<double> p_point(6, -2.0);
    SnapToPoint p(b, p_point);
    Rng rng(77);
    const RunResult r = make_optimizer(id, o)->minimize(
        p, RunSettings{.max_evaluations = 2000, .use_improve = true}, rng);
    ASSERT_EQ(p.proposed().size(), 2000u) << id;
    for (const auto& x : p.evaluated()) ASSERT_EQ(x, p_point) << id;
    EXPECT_EQ(r.best_point, p_point) << id;
    std::size_t close = 0, total = 0;
    for (std::size_t k = 1000; k < p.proposed().size(); ++k) {
      for (double v : p.proposed()[k]) {
        close += std::fabs(v + 2.0) < 1e-3 ? 1 : 0;
        ++total;
      }
    }
    EXPECT_LT(static_cast<double>(close) / static_cast<double>(total), 0.01) << id;
  }
}

TEST(RepairMemory, BaldwinianIsTheSameAsLamarckianWithoutARepairHook) {
  for (const char* id : {"pso", "amfa"}) {
    AlgorithmOptions lamarck, baldwin;
    lamarck.population = baldwin.population = 10;
    baldwin.pso.repair = baldwin.amfa.repair = RepairMemory::kBaldwinian;
    RecordingSphere p(Bounds::uniform(4, -3.0, 3.0), {1.0, 1.0, 1.0, 1.0});
    Rng a(5), c(5);
    const RunSettings s{.max_evaluations = 1500, .use_improve = true};  // the sphere has no hook
    const RunResult ra = make_optimizer(id, lamarck)->minimize(p, s, a);
    const RunResult rb = make_optimizer(id, baldwin)->minimize(p, s, c);
    EXPECT_EQ(ra.best_point, rb.best_point) << id;
    EXPECT_EQ(ra.best_value, rb.best_value) << id;
  }
}

}  // namespace
}  // namespace auvplan::optim
