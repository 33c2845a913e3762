// SPDX-License-Identifier: MIT
// Upper tail probabilities of the distributions the tests in this module refer to: the standard
// normal, chi-square and F. Written here (regularized incomplete gamma and beta functions by
// series and Lentz continued fractions, Numerical Recipes 3rd ed. §6.2 and §6.4) so the tool
// needs no statistics library; accurate to about 1e-12 relative.
#pragma once

namespace auvplan::stats {

/// P(Z > z) for a standard normal Z.
double normal_sf(double z);

/// Regularized upper incomplete gamma function Q(a, x) = Γ(a, x)/Γ(a). Preconditions: a > 0,
/// x >= 0; throws std::invalid_argument otherwise.
double gamma_q(double a, double x);

/// Regularized incomplete beta function I_x(a, b). Preconditions: a, b > 0, x in [0, 1]; throws
/// std::invalid_argument otherwise.
double beta_i(double a, double b, double x);

/// P(X > x) for X chi-square with `df` degrees of freedom (> 0); 1 for x <= 0.
double chi_square_sf(double x, double df);

/// P(X > x) for X F-distributed with (d1, d2) degrees of freedom (both > 0); 1 for x <= 0, 0 for
/// x = +inf.
double f_sf(double x, double d1, double d2);

}  // namespace auvplan::stats
