// SPDX-License-Identifier: MIT
#include "stats/descriptive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace auvplan::stats {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(AverageRanks, TiesShareTheMeanOfTheirRanks) {
  // scipy.stats.rankdata([3, 1, 3]) = [2.5, 1, 2.5].
  EXPECT_EQ(average_ranks(std::vector<double>{3, 1, 3}), (std::vector<double>{2.5, 1, 2.5}));
  EXPECT_EQ(average_ranks(std::vector<double>{5, 4, 3, 2}), (std::vector<double>{4, 3, 2, 1}));
  EXPECT_TRUE(average_ranks(std::vector<double>{}).empty());
}

TEST(AverageRanks, InfinitiesTieWithEachOtherAtTheTop) {
  EXPECT_EQ(average_ranks(std::vector<double>{kInf, 2, kInf, 1}),
            (std::vector<double>{3.5, 2, 3.5, 1}));
}

TEST(AverageRanks, RejectsNan) {
  EXPECT_THROW(average_ranks(std::vector<double>{1, std::nan("")}), std::invalid_argument);
}

TEST(TieTerm, SumsCubesOfGroupSizes) {
  // Groups of 2 and 3: (8 − 2) + (27 − 3) = 30.
  EXPECT_EQ(tie_term(std::vector<double>{1, 2, 1, 2, 3, 2}), 30.0);
  EXPECT_EQ(tie_term(std::vector<double>{1, 2, 3}), 0.0);
  EXPECT_EQ(tie_term(std::vector<double>{kInf, kInf}), 6.0);
}

TEST(Quantile, InterpolatesLinearlyLikeNumpy) {
  // numpy.percentile([1, 2, 3, 4], [25, 50, 75]) = [1.75, 2.5, 3.25].
  const std::vector<double> v{4, 1, 3, 2};
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(median_of(v), 2.5);
  EXPECT_DOUBLE_EQ(quantile(v, 0.75), 3.25);
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(median_of(std::vector<double>{7}), 7.0);
}

TEST(Quantile, InfinityOnlyWhereItHasWeight) {
  const std::vector<double> v{1, 2, 3, kInf};
  EXPECT_DOUBLE_EQ(median_of(v), 2.5);
  EXPECT_DOUBLE_EQ(quantile(v, 2.0 / 3.0), 3.0);  // position exactly 2: no weight on +inf
  EXPECT_EQ(quantile(v, 0.75), kInf);
  EXPECT_EQ(median_of(std::vector<double>{kInf, kInf, 1}), kInf);
}

TEST(Quantile, RejectsBadInput) {
  EXPECT_THROW(quantile(std::vector<double>{}, 0.5), std::invalid_argument);
  EXPECT_THROW(quantile(std::vector<double>{1}, 1.5), std::invalid_argument);
  EXPECT_THROW(quantile(std::vector<double>{1, std::nan("")}, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace auvplan::stats
