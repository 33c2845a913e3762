// SPDX-License-Identifier: MIT
#include "stats/friedman.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <vector>

namespace auvplan::stats {
namespace {

// Demšar 2006, Table 6: AUC of C4.5, C4.5+m, C4.5+cf and C4.5+m+cf on 14 data sets, as
// transcribed here; negated, since a higher AUC is better and friedman() ranks low scores first.
// Its ranks reproduce the paper's average ranks 3.143, 2.000, 2.893, 1.964.
std::vector<std::vector<double>> demsar_table6() {
  const std::vector<std::vector<double>> auc = {
      {0.763, 0.768, 0.771, 0.798}, {0.599, 0.591, 0.590, 0.569}, {0.954, 0.971, 0.968, 0.967},
      {0.628, 0.661, 0.654, 0.654}, {0.882, 0.888, 0.886, 0.898}, {0.936, 0.931, 0.916, 0.931},
      {0.661, 0.668, 0.609, 0.685}, {0.583, 0.583, 0.563, 0.625}, {0.775, 0.838, 0.866, 0.875},
      {1.000, 1.000, 1.000, 1.000}, {0.940, 0.962, 0.965, 0.962}, {0.619, 0.666, 0.614, 0.669},
      {0.972, 0.981, 0.975, 0.975}, {0.957, 0.978, 0.946, 0.970}};
  std::vector<std::vector<double>> scores;
  for (const auto& row : auc) {
    std::vector<double> s;
    for (const double v : row) s.push_back(-v);
    scores.push_back(s);
  }
  return scores;
}

TEST(Friedman, ReproducesDemsarsWorkedExample) {
  // Demšar section 3.2.2: χ²_F = 9.28, F_F = 3.69 (without the tie correction), and the 5 %
  // critical value of F(3, 39) is 2.85, so the null hypothesis is rejected.
  const FriedmanResult r = friedman(demsar_table6(), /*correct_ties=*/false);
  EXPECT_EQ(r.blocks, 14);
  EXPECT_EQ(r.treatments, 4);
  ASSERT_EQ(r.mean_ranks.size(), 4u);
  EXPECT_NEAR(r.mean_ranks[0], 3.143, 5e-4);
  EXPECT_NEAR(r.mean_ranks[1], 2.000, 5e-4);
  EXPECT_NEAR(r.mean_ranks[2], 2.893, 5e-4);
  EXPECT_NEAR(r.mean_ranks[3], 1.964, 5e-4);
  EXPECT_NEAR(r.chi_square, 9.28, 5e-3);
  EXPECT_NEAR(r.iman_davenport_f, 3.69, 5e-3);
  EXPECT_LT(r.f_p_value, 0.05);
  EXPECT_LT(r.p_value, 0.05);
}

TEST(Friedman, TieCorrectionAsScipy) {
  // Ties Σ(t³ − t) = 60 (four equal AUCs) + 5·6 = 90: the statistic divides by
  // 1 − 90/(14·4·15) = 0.892857, 9.278571/0.892857 = 10.392.
  const FriedmanResult r = friedman(demsar_table6());
  EXPECT_NEAR(r.chi_square, 10.392, 1e-9);
}

TEST(Friedman, PerfectAgreementAndNoDifference) {
  const FriedmanResult same_order = friedman({{1, 2, 3}, {1, 2, 3}, {10, 20, 30}});
  EXPECT_EQ(same_order.mean_ranks, (std::vector<double>{1, 2, 3}));
  // 12/(3·3·4)·(9 + 36 + 81) − 3·3·4 = 6 = N(k − 1): F_F is infinite.
  EXPECT_DOUBLE_EQ(same_order.chi_square, 6.0);
  EXPECT_EQ(same_order.iman_davenport_f, std::numeric_limits<double>::infinity());
  EXPECT_EQ(same_order.f_p_value, 0.0);
  const FriedmanResult tied = friedman({{1, 1}, {2, 2}});
  EXPECT_EQ(tied.chi_square, 0.0);
  EXPECT_EQ(tied.p_value, 1.0);
}

TEST(Friedman, RejectsBadTables) {
  EXPECT_THROW(friedman({}), std::invalid_argument);
  EXPECT_THROW(friedman({{1}}), std::invalid_argument);
  EXPECT_THROW(friedman({{1, 2}, {1}}), std::invalid_argument);
}

TEST(Nemenyi, CriticalDifferenceAsDemsar) {
  // Demšar section 3.2.2: k = 4, N = 14: CD = 2.569·√(4·5/(6·14)) = 1.25.
  EXPECT_NEAR(nemenyi_critical_difference(4, 14), 1.2535436437023908, 1e-12);
  EXPECT_NEAR(nemenyi_critical_difference(2, 1), 1.960 * 1.0, 1e-12);
  EXPECT_NEAR(nemenyi_critical_difference(4, 14, 0.10), 2.291 * 0.48795003647426655, 1e-12);
  EXPECT_THROW(nemenyi_critical_difference(11, 14), std::invalid_argument);
  EXPECT_THROW(nemenyi_critical_difference(4, 0), std::invalid_argument);
  EXPECT_THROW(nemenyi_critical_difference(4, 14, 0.01), std::invalid_argument);
}

TEST(Nemenyi, GroupsAreMaximalRunsWithinTheDifference) {
  // Demšar's example: with CD 1.25, C4.5+m+cf (1.964) and C4.5+m (2.000) join C4.5+cf (2.893),
  // which joins C4.5 (3.143); C4.5+m+cf and C4.5 differ by 1.18 < 1.25, so all four are one group.
  EXPECT_EQ(critical_difference_groups({3.143, 2.000, 2.893, 1.964}, 1.25),
            (std::vector<std::vector<int>>{{3, 1, 2, 0}}));
  // Ranks 1, 1.5, 2.8, 3.2 with CD 1: {0, 1} and {2, 3}, nothing spans 1.5..2.8.
  EXPECT_EQ(critical_difference_groups({1.0, 1.5, 2.8, 3.2}, 1.0),
            (std::vector<std::vector<int>>{{0, 1}, {2, 3}}));
  // Overlapping groups: 1, 1.8, 2.6 with CD 1: {0, 1} and {1, 2}.
  EXPECT_EQ(critical_difference_groups({1.0, 1.8, 2.6}, 1.0),
            (std::vector<std::vector<int>>{{0, 1}, {1, 2}}));
  EXPECT_TRUE(critical_difference_groups({1.0, 3.0}, 1.0).empty());
}

}  // namespace
}  // namespace auvplan::stats
