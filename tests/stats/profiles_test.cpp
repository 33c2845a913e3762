// SPDX-License-Identifier: MIT
#include "stats/profiles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace auvplan::stats {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(PerformanceProfiles, RatiosToTheBestPerProblem) {
  const auto r = performance_ratios({{1, 2}, {2, 2}, {kInf, 3}, {kInf, kInf}});
  EXPECT_EQ(r, (std::vector<std::vector<double>>{{1, 2}, {1, 1}, {kInf, 1}, {kInf, kInf}}));
}

TEST(PerformanceProfiles, ShareOfProblemsWithinTau) {
  // Solver 0 is best on problems 0 and 1 and fails on 2: ρ0 = 2/3 from τ = 1 on. Solver 1 ties
  // on 1, is best on 2 and twice the best on 0: ρ1 = 2/3 at τ = 1, 1 from τ = 2.
  const auto p = performance_profiles({{1, 2}, {2, 2}, {kInf, 3}});
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].x, (std::vector<double>{1}));
  EXPECT_EQ(p[0].y, (std::vector<double>{2.0 / 3.0}));
  EXPECT_EQ(p[1].x, (std::vector<double>{1, 2}));
  EXPECT_EQ(p[1].y, (std::vector<double>{2.0 / 3.0, 1.0}));
  EXPECT_EQ(p[1].at(0.5), 0.0);
  EXPECT_EQ(p[1].at(1.5), 2.0 / 3.0);
  EXPECT_EQ(p[1].at(2.0), 1.0);
  EXPECT_EQ(p[0].at(1e9), 2.0 / 3.0);
}

TEST(PerformanceProfiles, RejectsBadCosts) {
  EXPECT_THROW(performance_profiles({}), std::invalid_argument);
  EXPECT_THROW(performance_ratios({{1, 2}, {1}}), std::invalid_argument);
  EXPECT_THROW(performance_ratios({{0, 2}}), std::invalid_argument);
  EXPECT_THROW(performance_ratios({{-1, 2}}), std::invalid_argument);
  EXPECT_THROW(performance_ratios({{std::nan(""), 2}}), std::invalid_argument);
}

TEST(Ecdf, StepsAtDistinctValuesFailuresNeverCount) {
  const StepCurve c = ecdf(std::vector<double>{3, 1, 2, kInf, 2});
  EXPECT_EQ(c.x, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(c.y, (std::vector<double>{0.2, 0.6, 0.8}));
  EXPECT_EQ(c.at(0.0), 0.0);
  EXPECT_EQ(c.at(2.5), 0.6);
  EXPECT_EQ(c.at(kInf), 0.8);
  EXPECT_THROW(ecdf(std::vector<double>{}), std::invalid_argument);
  EXPECT_THROW(ecdf(std::vector<double>{std::nan("")}), std::invalid_argument);
}

}  // namespace
}  // namespace auvplan::stats
