// SPDX-License-Identifier: MIT
// The six test functions of Liu et al. 2015, section 5.1, with the ranges of Tables 1 and 3.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "optim/problem.h"

namespace auvplan::optim {

/// The paper's test functions (standard definitions; the paper prints Griewank with Rosenbrock's
/// formula, a misprint: Griewank here is 1 + Σx²/4000 − Π cos(x_i/√i)).
enum class TestFunction { kSphere, kRosenbrock, kRastrigin, kGriewank, kAckley, kZakharov };

/// Range sets: kSmall is Table 1, kWide is Table 3 (Ackley's wide range as printed, ±23.768).
enum class RangeSet { kSmall, kWide };

/// Search interval of one coordinate.
struct FunctionRange {
  double lower = 0.0;
  double upper = 0.0;
};

/// Every test function, in the paper's order.
const std::vector<TestFunction>& all_test_functions();
/// Stable lowercase id ("sphere", "rosenbrock", "rastrigin", "griewank", "ackley", "zakharov").
std::string_view test_function_id(TestFunction f);
/// Name for tables and legends ("Sphere", ..., "Zakharov").
std::string_view test_function_display_name(TestFunction f);
/// The function with that id, or nullopt.
std::optional<TestFunction> parse_test_function(std::string_view id);
/// Stable id of a range set ("small", "wide") and its parser.
std::string_view range_set_id(RangeSet r);
std::optional<RangeSet> parse_range_set(std::string_view id);
/// The paper's range of `f` in range set `r` (Tables 1 and 3).
FunctionRange paper_range(TestFunction f, RangeSet r);
/// Where the unshifted function has its global minimum f* = 0 (1 for Rosenbrock, else 0), per
/// coordinate.
double optimum_coordinate(TestFunction f);

/// f(z) of the unshifted function; z may be any finite point (no bounds). The formulas are
/// evaluated in the order the paper prints them, which gives exactly 0 at the optimum (Ackley in
/// the other usual order gives 4.4e-16). Sums run in a fixed order, so the value is the same on
/// every machine and for any compiler vectorisation.
double evaluate_test_function(TestFunction f, std::span<const double> z);

/// cos(2π·t) for |t| < 2^50, computed in the project (range reduction in turns, exact, then
/// polynomials on [−π/4, π/4]; within 2 ulp of the true value), so the cosine-heavy functions are
/// the same with every libm and vectorise. Exposed for the tests.
double cos_2pi(double t);

/// A test function as a Problem on the box [lower, upper]^D, optionally shifted: with shift o the
/// problem is f(x − o + s*) (s* = optimum_coordinate), so its optimum is at x = o instead of the
/// origin, as in the CEC benchmarks.
class BenchmarkFunction final : public Problem {
 public:
  /// Throws std::invalid_argument for dimension < 1 (2 for Rosenbrock), lower >= upper, or a shift
  /// of the wrong size.
  BenchmarkFunction(TestFunction function, std::size_t dimension, FunctionRange range,
                    std::vector<double> shift = {});

  /// The function on the paper's range; with `shifted`, its optimum is moved to a point drawn
  /// uniformly from the middle 80% of the range, fixed by (shift_seed, function, range set).
  static BenchmarkFunction paper(TestFunction function, RangeSet range, std::size_t dimension,
                                 bool shifted, std::uint64_t shift_seed);

  std::string name() const override { return std::string(test_function_id(function_)); }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(std::span<const double> x) const override;

  TestFunction function() const { return function_; }
  /// Shift vector o (empty when unshifted).
  const std::vector<double>& shift() const { return shift_; }
  /// The global minimiser (value 0): o when shifted, else s* in every coordinate.
  std::vector<double> optimum() const;

 private:
  TestFunction function_;
  Bounds bounds_;
  std::vector<double> shift_;
  std::vector<double> griewank_turns_;  // 1 / (2π·sqrt(i + 1)): Griewank's cos(x_i/√i) in turns
};

}  // namespace auvplan::optim
