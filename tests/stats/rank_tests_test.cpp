// SPDX-License-Identifier: MIT
#include "stats/rank_tests.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "core/rng.h"

namespace auvplan::stats {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The example of scipy.stats.mannwhitneyu's documentation (after Conover): ages of male and
// female employees.
const std::vector<double> kMales{19, 22, 16, 29, 24};
const std::vector<double> kFemales{20, 11, 17, 12};

TEST(MannWhitney, ExactMatchesScipysExample) {
  // U1 = 17 of 20 pairs. By hand: with n1 = 5, n2 = 4 there are C(9, 4) = 126 equally likely
  // arrangements, of which 1 + 1 + 2 + 3 = 7 have U <= 3 (partitions of 0..3 into at most 4
  // parts of at most 5), so P(U >= 17) = 7/126 and p = 14/126 = 0.1111 (scipy: 0.1111111).
  const MannWhitneyResult r = mann_whitney_u(kMales, kFemales);
  EXPECT_EQ(r.method, MwuMethod::kExact);
  EXPECT_DOUBLE_EQ(r.u1, 17.0);
  EXPECT_DOUBLE_EQ(r.u2, 3.0);
  EXPECT_NEAR(r.p_value, 14.0 / 126.0, 1e-15);
  EXPECT_NEAR(mann_whitney_u(kFemales, kMales).p_value, 14.0 / 126.0, 1e-15);
}

TEST(MannWhitney, AsymptoticMatchesScipysExample) {
  // z = (17 − 10 − ½)/√(5·4·10/12) = 1.592168, p = 2·P(Z > z) = 0.111347 (scipy:
  // 0.11134688653314041 with method="asymptotic").
  const MannWhitneyResult r = mann_whitney_u(kMales, kFemales, MwuMethod::kAsymptotic);
  EXPECT_EQ(r.method, MwuMethod::kAsymptotic);
  EXPECT_NEAR(r.z, 1.5921683328090657, 1e-12);
  EXPECT_NEAR(r.p_value, 0.11134688653314048, 1e-12);
}

TEST(MannWhitney, TiesCorrectTheVariance) {
  // Pooled 1 2 2 2 3 3 4 4 with x = {1, 2, 2, 3}: ranks 1, 3, 3, 5.5 sum to 12.5, U1 = 2.5,
  // U2 = 13.5; ties Σ(t³ − t) = 24 + 6 + 6 = 36, σ² = 16/12·(9 − 36/56) = 11.142857,
  // z = (13.5 − 8 − ½)/σ = 1.497862, p = 0.134169. Ties make "auto" asymptotic.
  const std::vector<double> x{1, 2, 2, 3}, y{2, 3, 4, 4};
  const MannWhitneyResult r = mann_whitney_u(x, y);
  EXPECT_EQ(r.method, MwuMethod::kAsymptotic);
  EXPECT_DOUBLE_EQ(r.u1, 2.5);
  EXPECT_DOUBLE_EQ(r.u2, 13.5);
  EXPECT_NEAR(r.z, 1.4978617237881953, 1e-12);
  EXPECT_NEAR(r.p_value, 0.13416918012812581, 1e-12);
}

TEST(MannWhitney, FailuresAsInfinityRankLast) {
  // Two failed runs (+inf) in y rank above every finite value, tied with each other.
  const std::vector<double> x{1, 2, 3}, y{4, kInf, kInf};
  const MannWhitneyResult r = mann_whitney_u(x, y);
  EXPECT_DOUBLE_EQ(r.u1, 0.0);
  EXPECT_DOUBLE_EQ(r.u2, 9.0);
}

TEST(MannWhitney, AllTiedGivesOne) {
  const std::vector<double> x{kInf, kInf}, y{kInf, kInf, kInf};
  EXPECT_EQ(mann_whitney_u(x, y).p_value, 1.0);
}

TEST(MannWhitney, ExactTailSmallCases) {
  EXPECT_NEAR(mann_whitney_exact_sf(5, 4, 17.0), 7.0 / 126.0, 1e-15);
  EXPECT_NEAR(mann_whitney_exact_sf(1, 1, 1.0), 0.5, 1e-15);
  EXPECT_EQ(mann_whitney_exact_sf(3, 3, 0.0), 1.0);
  EXPECT_EQ(mann_whitney_exact_sf(3, 3, 10.0), 0.0);
  // Symmetry of the null distribution about n1·n2/2: P(U >= u) = P(U <= n1·n2 − u).
  EXPECT_NEAR(mann_whitney_exact_sf(6, 7, 30.0), 1.0 - mann_whitney_exact_sf(6, 7, 13.0), 1e-14);
}

TEST(MannWhitney, ExactAndAsymptoticAgreeForLargerSamples) {
  Rng rng(7);
  std::vector<double> x, y;
  for (int i = 0; i < 20; ++i) x.push_back(rng.uniform01());
  for (int i = 0; i < 20; ++i) y.push_back(rng.uniform01() + 0.2);
  const double exact = mann_whitney_u(x, y, MwuMethod::kExact).p_value;
  const double approx = mann_whitney_u(x, y, MwuMethod::kAsymptotic).p_value;
  EXPECT_LT(exact, 0.2);
  EXPECT_NEAR(exact, approx, 0.01);
}

TEST(MannWhitney, RejectsEmptySamples) {
  EXPECT_THROW(mann_whitney_u(std::vector<double>{}, kMales), std::invalid_argument);
}

TEST(VarghaDelaney, ProbabilityOfSuperiority) {
  EXPECT_DOUBLE_EQ(vargha_delaney_a(std::vector<double>{1, 2, 3}, std::vector<double>{1, 2, 3}),
                   0.5);
  EXPECT_DOUBLE_EQ(vargha_delaney_a(std::vector<double>{4, 5}, std::vector<double>{1, 2}), 1.0);
  EXPECT_DOUBLE_EQ(vargha_delaney_a(std::vector<double>{1, 2}, std::vector<double>{4, 5}), 0.0);
  // 17 of 20 pairs: A = 0.85.
  EXPECT_DOUBLE_EQ(vargha_delaney_a(kMales, kFemales), 0.85);
  // By counting: of 16 pairs x > y in 1 (3 > 2), ties in 3 (2 = 2, 2 = 2, 3 = 3): (1 + 1.5)/16.
  EXPECT_DOUBLE_EQ(
      vargha_delaney_a(std::vector<double>{1, 2, 2, 3}, std::vector<double>{2, 3, 4, 4}),
      2.5 / 16.0);
}

TEST(Holm, StepDownAdjustment) {
  // Sorted 0.005, 0.01, 0.03, 0.04 → 4·0.005, 3·0.01, 2·0.03, max(0.06, 1·0.04) (statsmodels
  // multipletests(method="holm") gives the same).
  const std::vector<double> adjusted = holm_adjust(std::vector<double>{0.01, 0.04, 0.03, 0.005});
  ASSERT_EQ(adjusted.size(), 4u);
  EXPECT_DOUBLE_EQ(adjusted[0], 0.03);
  EXPECT_DOUBLE_EQ(adjusted[1], 0.06);
  EXPECT_DOUBLE_EQ(adjusted[2], 0.06);
  EXPECT_DOUBLE_EQ(adjusted[3], 0.02);
  EXPECT_EQ(holm_adjust(std::vector<double>{0.5, 0.9}), (std::vector<double>{1.0, 1.0}));
  EXPECT_TRUE(holm_adjust(std::vector<double>{}).empty());
  EXPECT_THROW(holm_adjust(std::vector<double>{1.5}), std::invalid_argument);
}

}  // namespace
}  // namespace auvplan::stats
