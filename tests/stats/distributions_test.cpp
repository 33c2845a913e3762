// SPDX-License-Identifier: MIT
#include "stats/distributions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace auvplan::stats {
namespace {

// Closed forms and published table values; none of them goes through the code under test.

TEST(Distributions, NormalTail) {
  EXPECT_DOUBLE_EQ(normal_sf(0.0), 0.5);
  EXPECT_NEAR(normal_sf(1.959963984540054), 0.025, 1e-15);  // the two-sided 5 % point
  EXPECT_NEAR(normal_sf(-1.959963984540054), 0.975, 1e-15);
}

TEST(Distributions, IncompleteGammaClosedForms) {
  for (const double x : {0.01, 0.5, 1.0, 3.0, 10.0, 40.0}) {
    EXPECT_NEAR(gamma_q(1.0, x), std::exp(-x), 1e-14 * std::exp(-x) + 1e-300) << x;
    EXPECT_NEAR(gamma_q(0.5, x), std::erfc(std::sqrt(x)), 1e-13 * std::erfc(std::sqrt(x))) << x;
  }
  EXPECT_EQ(gamma_q(2.0, 0.0), 1.0);
  EXPECT_THROW(gamma_q(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(gamma_q(1.0, -1.0), std::invalid_argument);
}

TEST(Distributions, IncompleteBetaClosedForms) {
  for (const double x : {0.0, 0.1, 0.5, 0.9, 1.0}) {
    EXPECT_NEAR(beta_i(1.0, 1.0, x), x, 1e-14);
    EXPECT_NEAR(beta_i(3.0, 1.0, x), x * x * x, 1e-14);
    EXPECT_NEAR(beta_i(1.0, 2.5, x), 1.0 - std::pow(1.0 - x, 2.5), 1e-14);
  }
  EXPECT_THROW(beta_i(1.0, 1.0, 1.5), std::invalid_argument);
}

TEST(Distributions, ChiSquareTail) {
  // df = 2: exp(−x/2); df = 1: 2·P(Z > √x); df = 3: 2·P(Z > √x) + √(2x/π)·exp(−x/2).
  EXPECT_NEAR(chi_square_sf(3.0, 2.0), std::exp(-1.5), 1e-15);
  EXPECT_NEAR(chi_square_sf(3.841458820694124, 1.0), 0.05, 1e-13);  // table: 3.841
  const double x = 7.814727903251178;                               // table: 7.815 (df 3, 5 %)
  EXPECT_NEAR(
      chi_square_sf(x, 3.0),
      std::erfc(std::sqrt(x / 2.0)) + std::sqrt(2.0 * x / std::numbers::pi) * std::exp(-x / 2.0),
      1e-13);
  EXPECT_NEAR(chi_square_sf(x, 3.0), 0.05, 1e-12);
  EXPECT_EQ(chi_square_sf(0.0, 4.0), 1.0);
  EXPECT_EQ(chi_square_sf(-1.0, 4.0), 1.0);
}

TEST(Distributions, FTail) {
  // F(2, 2): 1/(1 + x); F(2, d): (d/(d + 2x))^(d/2).
  for (const double x : {0.1, 1.0, 5.0}) {
    EXPECT_NEAR(f_sf(x, 2.0, 2.0), 1.0 / (1.0 + x), 1e-14);
    EXPECT_NEAR(f_sf(x, 2.0, 39.0), std::pow(39.0 / (39.0 + 2.0 * x), 19.5), 1e-13);
  }
  // Demšar 2006, section 3.2.2: the 5 % critical value of F(3, 39) is 2.85 (table, 3 digits).
  EXPECT_NEAR(f_sf(2.85, 3.0, 39.0), 0.05, 5e-4);
  EXPECT_EQ(f_sf(0.0, 3.0, 39.0), 1.0);
  EXPECT_EQ(f_sf(std::numeric_limits<double>::infinity(), 3.0, 39.0), 0.0);
  EXPECT_THROW(f_sf(1.0, 0.0, 3.0), std::invalid_argument);
}

}  // namespace
}  // namespace auvplan::stats
