// SPDX-License-Identifier: MIT
#include "optim/benchmark_functions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace auvplan::optim {
namespace {

// Independent references in long double with plain sequential loops and libm.
long double ref_sphere(const std::vector<double>& x) {
  long double s = 0;
  for (double v : x) s += static_cast<long double>(v) * v;
  return s;
}
long double ref_rosenbrock(const std::vector<double>& x) {
  long double s = 0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const long double a = static_cast<long double>(x[i]) * x[i] - x[i + 1];
    s += 100 * a * a + (x[i] - 1.0L) * (x[i] - 1.0L);
  }
  return s;
}
long double ref_rastrigin(const std::vector<double>& x) {
  long double s = 0;
  for (double v : x)
    s += static_cast<long double>(v) * v - 10 * std::cos(2 * std::numbers::pi_v<long double> * v) +
         10;
  return s;
}
long double ref_griewank(const std::vector<double>& x) {
  long double s = 0, p = 1;
  for (std::size_t i = 0; i < x.size(); ++i) {
    s += static_cast<long double>(x[i]) * x[i];
    p *= std::cos(x[i] / std::sqrt(static_cast<long double>(i + 1)));
  }
  return 1 + s / 4000 - p;
}
long double ref_ackley(const std::vector<double>& x) {
  long double s = 0, c = 0;
  const auto d = static_cast<long double>(x.size());
  for (double v : x) {
    s += static_cast<long double>(v) * v;
    c += std::cos(2 * std::numbers::pi_v<long double> * v);
  }
  return -20 * std::exp(-0.2L * std::sqrt(s / d)) - std::exp(c / d) + 20 +
         std::numbers::e_v<long double>;
}
long double ref_zakharov(const std::vector<double>& x) {
  long double s1 = 0, s2 = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    s1 += static_cast<long double>(x[i]) * x[i];
    s2 += 0.5L * static_cast<long double>(i + 1) * x[i];
  }
  return s1 + s2 * s2 + s2 * s2 * s2 * s2;
}

long double reference(TestFunction f, const std::vector<double>& x) {
  switch (f) {
    case TestFunction::kSphere:
      return ref_sphere(x);
    case TestFunction::kRosenbrock:
      return ref_rosenbrock(x);
    case TestFunction::kRastrigin:
      return ref_rastrigin(x);
    case TestFunction::kGriewank:
      return ref_griewank(x);
    case TestFunction::kAckley:
      return ref_ackley(x);
    case TestFunction::kZakharov:
      return ref_zakharov(x);
  }
  return 0;
}

TEST(TestFunctions, ExactlyZeroAtTheOptimum) {
  for (const TestFunction f : all_test_functions()) {
    for (std::size_t dim : {2u, 7u, 30u, 90u, 200u}) {
      const std::vector<double> x(dim, optimum_coordinate(f));
      EXPECT_EQ(evaluate_test_function(f, x), 0.0) << test_function_id(f) << " D=" << dim;
    }
  }
}

TEST(TestFunctions, KnownValuesAtSimplePoints) {
  // Hand-computed: D = 2, x = (1, 2).
  const std::vector<double> x = {1.0, 2.0};
  EXPECT_DOUBLE_EQ(evaluate_test_function(TestFunction::kSphere, x), 5.0);
  EXPECT_DOUBLE_EQ(evaluate_test_function(TestFunction::kRosenbrock, x), 100.0);  // 100(1−2)² + 0
  EXPECT_DOUBLE_EQ(evaluate_test_function(TestFunction::kRastrigin, x), 5.0);     // cos(2πk) = 1
  // Zakharov: s1 = 5, s2 = 0.5·1 + 0.5·2·2 = 2.5 → 5 + 6.25 + 39.0625.
  EXPECT_DOUBLE_EQ(evaluate_test_function(TestFunction::kZakharov, x), 50.3125);
  // Rastrigin at 0.5 per coordinate: 0.25 + 10 + 10 = 20.25 each.
  EXPECT_DOUBLE_EQ(evaluate_test_function(TestFunction::kRastrigin, std::vector<double>{0.5, 0.5}),
                   40.5);
}

TEST(TestFunctions, MatchIndependentLongDoubleReferences) {
  for (const TestFunction f : all_test_functions()) {
    for (std::size_t dim : {2u, 5u, 30u}) {
      for (int k = 0; k < 20; ++k) {
        std::vector<double> x(dim);
        for (std::size_t i = 0; i < dim; ++i) {
          // Deterministic, irregular points over several magnitudes.
          x[i] =
              std::sin(1.7 * static_cast<double>(i + 1) + 0.37 * k) * std::pow(10.0, (k % 5) - 2);
        }
        const double got = evaluate_test_function(f, x);
        const auto want = static_cast<double>(reference(f, x));
        EXPECT_NEAR(got, want, 1e-12 * std::max(1.0, std::fabs(want)))
            << test_function_id(f) << " D=" << dim << " k=" << k;
      }
    }
  }
}

TEST(TestFunctions, CosTwoPiIsAccurate) {
  double worst = 0.0;
  for (int k = -200000; k <= 200000; ++k) {
    const double t = k * 0.000731 + 1e-7 * (k % 13);
    const long double want = std::cos(2 * std::numbers::pi_v<long double> * t);
    worst = std::max(worst, std::fabs(cos_2pi(t) - static_cast<double>(want)));
  }
  EXPECT_LT(worst, 4e-16);
  EXPECT_EQ(cos_2pi(0.0), 1.0);
  EXPECT_EQ(cos_2pi(3.0), 1.0);
  EXPECT_EQ(cos_2pi(0.5), -1.0);
  EXPECT_EQ(cos_2pi(1e-12), 1.0);  // rounds to 1 as libm does
}

TEST(TestFunctions, PaperRanges) {
  EXPECT_EQ(paper_range(TestFunction::kSphere, RangeSet::kSmall).upper, 5.12);
  EXPECT_EQ(paper_range(TestFunction::kRosenbrock, RangeSet::kSmall).lower, -2.048);
  EXPECT_EQ(paper_range(TestFunction::kGriewank, RangeSet::kWide).upper, 600.0);
  EXPECT_EQ(paper_range(TestFunction::kAckley, RangeSet::kWide).upper, 23.768);  // as printed
  EXPECT_EQ(paper_range(TestFunction::kZakharov, RangeSet::kSmall).lower, -5.0);
  EXPECT_EQ(paper_range(TestFunction::kZakharov, RangeSet::kWide).upper, 100.0);
}

TEST(TestFunctions, IdsRoundTrip) {
  for (const TestFunction f : all_test_functions())
    EXPECT_EQ(parse_test_function(test_function_id(f)), f);
  EXPECT_FALSE(parse_test_function("sphear").has_value());
  EXPECT_EQ(parse_range_set("wide"), RangeSet::kWide);
  EXPECT_FALSE(parse_range_set("medium").has_value());
}

TEST(BenchmarkFunction, ShiftMovesTheOptimumInsideTheRange) {
  for (const TestFunction f : all_test_functions()) {
    const auto p = BenchmarkFunction::paper(f, RangeSet::kSmall, 30, true, 42);
    const auto range = paper_range(f, RangeSet::kSmall);
    const std::vector<double> o = p.optimum();
    ASSERT_EQ(o.size(), 30u);
    for (double v : o) {
      EXPECT_GE(v, range.lower + 0.1 * (range.upper - range.lower) - 1e-12);
      EXPECT_LE(v, range.upper - 0.1 * (range.upper - range.lower) + 1e-12);
    }
    EXPECT_EQ(p.evaluate(o), 0.0) << test_function_id(f);
    // The origin is no longer optimal.
    EXPECT_GT(p.evaluate(std::vector<double>(30, optimum_coordinate(f))), 1e-3)
        << test_function_id(f);
    // Fixed per seed, different for another seed.
    EXPECT_EQ(BenchmarkFunction::paper(f, RangeSet::kSmall, 30, true, 42).shift(), p.shift());
    EXPECT_NE(BenchmarkFunction::paper(f, RangeSet::kSmall, 30, true, 43).shift(), p.shift());
  }
}

TEST(BenchmarkFunction, ShiftedValueIsTheFunctionAtTheShiftedPoint) {
  const auto p = BenchmarkFunction::paper(TestFunction::kRosenbrock, RangeSet::kSmall, 5, true, 7);
  const std::vector<double> x = {0.1, -0.2, 0.3, 1.0, -1.5};
  std::vector<double> z(5);
  for (std::size_t i = 0; i < 5; ++i) z[i] = x[i] - p.shift()[i] + 1.0;
  EXPECT_NEAR(p.evaluate(x), static_cast<double>(ref_rosenbrock(z)),
              1e-12 * static_cast<double>(ref_rosenbrock(z)));
}

TEST(BenchmarkFunction, UnshiftedMatchesFreeFunctionAndHasPaperBounds) {
  const auto p = BenchmarkFunction::paper(TestFunction::kGriewank, RangeSet::kWide, 30, false, 1);
  EXPECT_EQ(p.name(), "griewank");
  EXPECT_EQ(p.bounds().dimension(), 30u);
  EXPECT_EQ(p.bounds().lower[3], -600.0);
  std::vector<double> x(30);
  for (int i = 0; i < 30; ++i) x[i] = 17.0 * std::sin(i);
  // Precomputed 1/(2π√i) may differ from the on-the-fly one by an ulp; values agree closely.
  EXPECT_NEAR(p.evaluate(x), evaluate_test_function(TestFunction::kGriewank, x), 1e-13);
}

TEST(BenchmarkFunction, RejectsBadConstruction) {
  EXPECT_THROW(BenchmarkFunction(TestFunction::kRosenbrock, 1, {-1, 1}), std::invalid_argument);
  EXPECT_THROW(BenchmarkFunction(TestFunction::kSphere, 3, {1, 1}), std::invalid_argument);
  EXPECT_THROW(BenchmarkFunction(TestFunction::kSphere, 3, {-1, 1}, {0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace auvplan::optim
