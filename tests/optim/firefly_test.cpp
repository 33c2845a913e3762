// SPDX-License-Identifier: MIT
// AMFA-specific behaviour: the brightest firefly's move, AFS, and the step variants; basic FA's
// two step scales.
#include "optim/firefly.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>
#include <vector>

#include "core/rng.h"
#include "optim/benchmark_functions.h"
#include "test_problems.h"

namespace auvplan::optim {
namespace {

// Every point costs the same: with AFS no move is ever accepted, nobody is brighter than anybody,
// and every firefly does the "nobody to follow" move from its initial position, generation after
// generation, in index order.
class Flat : public Problem {
 public:
  explicit Flat(std::size_t dim) : Flat(Bounds::uniform(dim, 0.0, 100.0)) {}
  explicit Flat(Bounds bounds) : bounds_(std::move(bounds)) {}
  std::string name() const override { return "flat"; }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(std::span<const double> x) const override {
    points_.emplace_back(x.begin(), x.end());
    return 1.0;
  }
  mutable std::vector<std::vector<double>> points_;

 private:
  Bounds bounds_;
};

// Checks that candidate c is a random walk from x[i] with per-coordinate half-width
// alpha/2 · mean_{k≠i} |x_i,d − x_k,d| (the default per-coordinate step).
bool is_walk_of(const std::vector<double>& c, const std::vector<std::vector<double>>& x,
                std::size_t i, double alpha) {
  bool moved = false;
  for (std::size_t d = 0; d < c.size(); ++d) {
    double scale = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) scale += k == i ? 0.0 : std::fabs(x[i][d] - x[k][d]);
    scale /= static_cast<double>(x.size() - 1);
    if (std::fabs(c[d] - x[i][d]) > 0.5 * alpha * scale + 1e-12) return false;
    moved = moved || c[d] != x[i][d];
  }
  return moved;
}

AmfaOptions small_alpha() {
  AmfaOptions o;
  o.alpha_begin = 0.1;
  o.alpha_end = 0.1;
  return o;
}

TEST(Amfa, BrightestRandomWalkIsScaledByTheMeanDistanceToTheSwarm) {
  constexpr std::size_t m = 4, dim = 3;
  Flat p(dim);
  Rng rng(3);
  AmfaOptimizer(small_alpha(), m).minimize(p, RunSettings{.max_evaluations = m + 5 * m}, rng);
  const std::vector<std::vector<double>> init(p.points_.begin(), p.points_.begin() + m);
  for (std::size_t k = m; k < p.points_.size(); ++k) {
    EXPECT_TRUE(is_walk_of(p.points_[k], init, (k - m) % m, 0.1)) << "evaluation " << k;
  }
}

TEST(Amfa, BrightestStaysWhenAskedAndOthersStillMove) {
  constexpr std::size_t m = 4, dim = 3;
  Flat p(dim);
  Rng rng(3);
  AmfaOptions o = small_alpha();
  o.brightest = BrightestMove::kStay;
  AmfaOptimizer(o, m).minimize(p, RunSettings{.max_evaluations = m + 5 * (m - 1)}, rng);
  const std::vector<std::vector<double>> init(p.points_.begin(), p.points_.begin() + m);
  for (std::size_t k = m; k < p.points_.size(); ++k) {
    const std::size_t i = 1 + (k - m) % (m - 1);  // firefly 0 (the brightest) never moves
    EXPECT_TRUE(is_walk_of(p.points_[k], init, i, 0.1)) << "evaluation " << k;
  }
}

TEST(Amfa, WithoutAfsRejectedMovesAreKept) {
  // Same flat problem without AFS: every walk is kept, so fireflies drift away from their initial
  // points and later candidates leave the one-step neighbourhood.
  constexpr std::size_t m = 4, dim = 3;
  Flat p(dim);
  Rng rng(3);
  AmfaOptions o = small_alpha();
  o.autonomous_flight = false;
  AmfaOptimizer(o, m).minimize(p, RunSettings{.max_evaluations = m + 200 * m}, rng);
  const std::vector<std::vector<double>> init(p.points_.begin(), p.points_.begin() + m);
  std::size_t outside = 0;
  for (std::size_t k = m; k < p.points_.size(); ++k) {
    outside += is_walk_of(p.points_[k], init, (k - m) % m, 0.1) ? 0 : 1;
  }
  EXPECT_GT(outside, 100u);
}

TEST(Amfa, EvaluationModesDiffer) {
  // The two evaluation modes are different algorithms (budget and determinism of both are in the
  // contract suite).
  const auto f = BenchmarkFunction::paper(TestFunction::kSphere, RangeSet::kSmall, 5, false, 1);
  AmfaOptions sweep;
  sweep.evaluation = FireflyEvaluation::kEachSweep;
  Rng a(1), b(1);
  const auto ra =
      AmfaOptimizer(AmfaOptions{}, 10).minimize(f, RunSettings{.max_evaluations = 2000}, a);
  const auto rb = AmfaOptimizer(sweep, 10).minimize(f, RunSettings{.max_evaluations = 2000}, b);
  EXPECT_NE(ra.best_value, rb.best_value);
}

TEST(Amfa, DefaultReadingGoesFarBeyondTheLiteralOneIn30D) {
  // DESIGN item 2, measured: eq. (3) read literally (step α·r_ij·ε) barely leaves the initial
  // population in 30-D (best stays ~170); the per-coordinate reading gets to ~4e-2.
  const auto f = BenchmarkFunction::paper(TestFunction::kSphere, RangeSet::kSmall, 30, false, 1);
  AmfaOptions literal;
  literal.step = AmfaStep::kLiteral;
  Rng a(11), b(11);
  const auto def =
      AmfaOptimizer(AmfaOptions{}, 40).minimize(f, RunSettings{.max_evaluations = 20000}, a);
  const auto lit = AmfaOptimizer(literal, 40).minimize(f, RunSettings{.max_evaluations = 20000}, b);
  EXPECT_LT(def.best_value, 1.0);
  EXPECT_GT(lit.best_value, 50.0);
}

// One generation of AMFA without noise (α = 0) and with constant attraction (γ = 0, so β = β0):
// every candidate is x_i + β0·(x_j − x_i) for each j brighter than i, where x_j and "brighter"
// come from the generation's start (Jacobi) or from the fireflies as already moved (Gauss–Seidel).
std::vector<std::vector<double>> reference_generation(std::vector<std::vector<double>> x,
                                                      std::vector<double> f, double beta0,
                                                      bool jacobi) {
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return f[a] < f[b]; });
  std::vector<std::vector<double>> xs;
  std::vector<double> fs;
  for (auto k : order) xs.push_back(x[k]), fs.push_back(f[k]);
  const auto snap_x = xs;
  const auto snap_f = fs;
  std::vector<std::vector<double>> candidates;
  for (std::size_t i = 1; i < xs.size(); ++i) {  // the brightest stays (BrightestMove::kStay)
    for (std::size_t j = 0; j < xs.size(); ++j) {
      const auto& xj = jacobi ? snap_x[j] : xs[j];
      const double fj = jacobi ? snap_f[j] : fs[j];
      if (j == i || !(fj < fs[i])) continue;
      std::vector<double> c(xs[i].size());
      for (std::size_t d = 0; d < c.size(); ++d) c[d] = xs[i][d] + beta0 * (xj[d] - xs[i][d]);
      double fc = 0.0;
      for (double v : c) fc += v * v;
      candidates.push_back(c);
      if (fc < fs[i]) xs[i] = c, fs[i] = fc;
    }
  }
  return candidates;
}

TEST(Amfa, UpdateOrderDecidesWhichPositionsAttract) {
  constexpr std::size_t m = 5, dim = 2;
  AmfaOptions o;
  o.alpha_begin = o.alpha_end = 0.0;
  o.gamma_begin = o.gamma_end = 0.0;
  o.beta0 = 0.5;
  o.brightest = BrightestMove::kStay;
  std::vector<std::vector<std::vector<double>>> generation;
  for (const AmfaUpdate update : {AmfaUpdate::kGaussSeidel, AmfaUpdate::kJacobi}) {
    o.update = update;
    testing::RecordingSphere p(Bounds::uniform(dim, -10.0, 10.0), std::vector<double>(dim, 0.0));
    Rng rng(11);
    // Enough for the initial population and one generation of both orders (at most m·(m−1)/2).
    AmfaOptimizer(o, m).minimize(p, RunSettings{.max_evaluations = m + m * (m - 1) / 2}, rng);
    const std::vector<std::vector<double>> init(p.points().begin(), p.points().begin() + m);
    std::vector<double> f;
    for (const auto& x : init) f.push_back(x[0] * x[0] + x[1] * x[1]);
    const auto expected = reference_generation(init, f, o.beta0, update == AmfaUpdate::kJacobi);
    ASSERT_LE(m + expected.size(), p.points().size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
      EXPECT_EQ(p.points()[m + k], expected[k]) << "candidate " << k;
    }
    generation.emplace_back(p.points().begin() + m,
                            p.points().begin() + static_cast<std::ptrdiff_t>(m + expected.size()));
  }
  // The seed is one where the two orders propose different candidates, so each check above could
  // have failed had the order been the other one.
  EXPECT_NE(generation[0], generation[1]);
}

// Largest |candidate − its firefly's initial point| per coordinate over FA's first generation on
// the flat problem (nobody is brighter, so every firefly takes its random step from where it is).
std::vector<double> first_generation_steps(const FaOptions& o, const Bounds& bounds) {
  constexpr std::size_t m = 6;
  Flat p(bounds);
  Rng rng(5);
  FaOptimizer(o, m).minimize(p, RunSettings{.max_evaluations = 2 * m}, rng);
  std::vector<double> steps(bounds.dimension(), 0.0);
  for (std::size_t k = m; k < 2 * m; ++k) {
    for (std::size_t d = 0; d < steps.size(); ++d) {
      steps[d] = std::max(steps[d], std::fabs(p.points_[k][d] - p.points_[k - m][d]));
    }
  }
  return steps;
}

TEST(Fa, FixedStepIsInTheCoordinatesUnitsAndRangeStepInFractionsOfEachRange) {
  // One coordinate 100 wide, one 100,000 wide (a route point's depth and its easting, say).
  const Bounds bounds{{0.0, 0.0}, {100.0, 100000.0}};
  FaOptions fixed;
  fixed.alpha = 1.0;
  const std::vector<double> f = first_generation_steps(fixed, bounds);
  for (const double step : f) {
    EXPECT_LE(step, 0.5);  // α·(rand − 0.5) with α = 1, whatever the range
    EXPECT_GT(step, 0.1);
  }
  FaOptions range;
  range.step = FaStep::kRange;
  range.alpha = 0.04;
  const std::vector<double> r = first_generation_steps(range, bounds);
  EXPECT_LE(r[0], 0.02 * 100.0);
  EXPECT_GT(r[0], 0.5);  // beyond any step the fixed scale could take
  EXPECT_LE(r[1], 0.02 * 100000.0);
  EXPECT_GT(r[1], 0.5 * 0.02 * 100000.0);
}

}  // namespace
}  // namespace auvplan::optim
