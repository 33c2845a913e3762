// SPDX-License-Identifier: MIT
#include "optim/benchmark_functions.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "optim/seeding.h"

namespace auvplan::optim {
namespace {

constexpr std::array kFunctions = {TestFunction::kSphere,    TestFunction::kRosenbrock,
                                   TestFunction::kRastrigin, TestFunction::kGriewank,
                                   TestFunction::kAckley,    TestFunction::kZakharov};

// Adding and subtracting 1.5·2^52 rounds to the nearest integer (ties to even) for |t| < 2^51 in
// the default rounding mode; unlike std::nearbyint it vectorises with plain SSE2.
constexpr double kRoundMagic = 0x1.8p52;

// cos(2π t), branch-free so that the loops calling it vectorise. Reduction in turns is exact
// (Sterbenz): r = t − round(t) ∈ [−1/2, 1/2], q = round(4r), s = r − q/4 ∈ [−1/8, 1/8]; then
// cos(2πr) = cos(θ + qπ/2) with θ = 2πs ∈ [−π/4, π/4], from Taylor polynomials whose truncation
// error (< 3e-18) is below an ulp.
inline double cos_turns(double t) {
  const double r = t - ((t + kRoundMagic) - kRoundMagic);
  const double q = (4.0 * r + kRoundMagic) - kRoundMagic;
  const double s = r - 0.25 * q;
  const double th = s * (2.0 * std::numbers::pi);
  const double t2 = th * th;
  const double c =
      1.0 +
      t2 * (-1.0 / 2 +
            t2 * (1.0 / 24 +
                  t2 * (-1.0 / 720 +
                        t2 * (1.0 / 40320 + t2 * (-1.0 / 3628800 +
                                                  t2 * (1.0 / 479001600 +
                                                        t2 * (-1.0 / 87178291200.0 +
                                                              t2 * (1.0 / 20922789888000.0))))))));
  const double sn =
      th * (1.0 + t2 * (-1.0 / 6 +
                        t2 * (1.0 / 120 +
                              t2 * (-1.0 / 5040 +
                                    t2 * (1.0 / 362880 +
                                          t2 * (-1.0 / 39916800 +
                                                t2 * (1.0 / 6227020800.0 +
                                                      t2 * (-1.0 / 1307674368000.0 +
                                                            t2 * (1.0 / 355687428096000.0)))))))));
  // |q| = 0 → c, 2 → −c, 1 → −q·sin θ; the coefficients are exact small integers, so this
  // selects without rounding.
  const double a = std::fabs(q);
  return (1.0 - a) * c + (1.0 - std::fabs(1.0 - a)) * (-q) * sn;
}

// Sum in a fixed order (four interleaved partial sums), the same whether or not the compiler
// vectorises, and without -ffast-math reassociation.
inline double sum_fixed(const double* v, std::size_t n) {
  double a0 = 0.0, a1 = 0.0, a2 = 0.0, a3 = 0.0;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    a0 += v[i];
    a1 += v[i + 1];
    a2 += v[i + 2];
    a3 += v[i + 3];
  }
  for (; i < n; ++i) a0 += v[i];
  return (a0 + a1) + (a2 + a3);
}

inline double product_fixed(const double* v, std::size_t n) {
  double a0 = 1.0, a1 = 1.0, a2 = 1.0, a3 = 1.0;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    a0 *= v[i];
    a1 *= v[i + 1];
    a2 *= v[i + 2];
    a3 *= v[i + 3];
  }
  for (; i < n; ++i) a0 *= v[i];
  return (a0 * a1) * (a2 * a3);
}

// Scratch space on the stack for the usual dimensions, on the heap beyond.
class Scratch {
 public:
  explicit Scratch(std::size_t n) {
    if (n > stack_.size()) heap_.resize(n);
    data_ = n > stack_.size() ? heap_.data() : stack_.data();
  }
  double* data() { return data_; }

 private:
  std::array<double, 128> stack_;
  std::vector<double> heap_;
  double* data_;
};

// `griewank_turns[i]` = 1 / (2π·sqrt(i + 1)), or null to compute it here.
double evaluate_impl(TestFunction f, const double* z, std::size_t n, const double* griewank_turns) {
  Scratch scratch(n);
  double* t = scratch.data();
  switch (f) {
    case TestFunction::kSphere:
      for (std::size_t i = 0; i < n; ++i) t[i] = z[i] * z[i];
      return sum_fixed(t, n);
    case TestFunction::kRosenbrock:
      for (std::size_t i = 0; i + 1 < n; ++i) {
        const double a = z[i] * z[i] - z[i + 1];
        const double b = z[i] - 1.0;
        t[i] = 100.0 * (a * a) + b * b;
      }
      return sum_fixed(t, n - 1);
    case TestFunction::kRastrigin:
      for (std::size_t i = 0; i < n; ++i) t[i] = (z[i] * z[i] - 10.0 * cos_turns(z[i])) + 10.0;
      return sum_fixed(t, n);
    case TestFunction::kGriewank: {
      for (std::size_t i = 0; i < n; ++i) t[i] = z[i] * z[i];
      const double squares = sum_fixed(t, n);
      if (griewank_turns != nullptr) {
        for (std::size_t i = 0; i < n; ++i) t[i] = cos_turns(z[i] * griewank_turns[i]);
      } else {
        for (std::size_t i = 0; i < n; ++i) {
          const double k = 1.0 / (2.0 * std::numbers::pi * std::sqrt(static_cast<double>(i + 1)));
          t[i] = cos_turns(z[i] * k);
        }
      }
      return (1.0 + squares / 4000.0) - product_fixed(t, n);
    }
    case TestFunction::kAckley: {
      for (std::size_t i = 0; i < n; ++i) t[i] = z[i] * z[i];
      const double squares = sum_fixed(t, n);
      for (std::size_t i = 0; i < n; ++i) t[i] = cos_turns(z[i]);
      const double cosines = sum_fixed(t, n);
      const auto d = static_cast<double>(n);
      // The printed order: −20·e^(…) − e^(…) + (20 + e), exactly 0 at the origin.
      return (-20.0 * std::exp(-0.2 * std::sqrt(squares / d)) - std::exp(cosines / d)) +
             (20.0 + std::numbers::e);
    }
    case TestFunction::kZakharov: {
      for (std::size_t i = 0; i < n; ++i) t[i] = z[i] * z[i];
      const double squares = sum_fixed(t, n);
      for (std::size_t i = 0; i < n; ++i) t[i] = 0.5 * static_cast<double>(i + 1) * z[i];
      const double s = sum_fixed(t, n);
      const double s2 = s * s;
      return squares + s2 + s2 * s2;
    }
  }
  throw std::logic_error("unknown test function");
}

}  // namespace

const std::vector<TestFunction>& all_test_functions() {
  static const std::vector<TestFunction> all(kFunctions.begin(), kFunctions.end());
  return all;
}

std::string_view test_function_id(TestFunction f) {
  switch (f) {
    case TestFunction::kSphere:
      return "sphere";
    case TestFunction::kRosenbrock:
      return "rosenbrock";
    case TestFunction::kRastrigin:
      return "rastrigin";
    case TestFunction::kGriewank:
      return "griewank";
    case TestFunction::kAckley:
      return "ackley";
    case TestFunction::kZakharov:
      return "zakharov";
  }
  return "?";
}

std::string_view test_function_display_name(TestFunction f) {
  switch (f) {
    case TestFunction::kSphere:
      return "Sphere";
    case TestFunction::kRosenbrock:
      return "Rosenbrock";
    case TestFunction::kRastrigin:
      return "Rastrigin";
    case TestFunction::kGriewank:
      return "Griewank";
    case TestFunction::kAckley:
      return "Ackley";
    case TestFunction::kZakharov:
      return "Zakharov";
  }
  return "?";
}

std::optional<TestFunction> parse_test_function(std::string_view id) {
  for (const TestFunction f : kFunctions) {
    if (test_function_id(f) == id) return f;
  }
  return std::nullopt;
}

std::string_view range_set_id(RangeSet r) { return r == RangeSet::kSmall ? "small" : "wide"; }

std::optional<RangeSet> parse_range_set(std::string_view id) {
  if (id == "small") return RangeSet::kSmall;
  if (id == "wide") return RangeSet::kWide;
  return std::nullopt;
}

FunctionRange paper_range(TestFunction f, RangeSet r) {
  const bool small = r == RangeSet::kSmall;
  switch (f) {
    case TestFunction::kSphere:
      return small ? FunctionRange{-5.12, 5.12} : FunctionRange{-100, 100};
    case TestFunction::kRosenbrock:
      return small ? FunctionRange{-2.048, 2.048} : FunctionRange{-100, 100};
    case TestFunction::kRastrigin:
      return small ? FunctionRange{-5.12, 5.12} : FunctionRange{-100, 100};
    case TestFunction::kGriewank:
      return small ? FunctionRange{-8, 8} : FunctionRange{-600, 600};
    // Table 3 prints ±23.768 (the usual range is ±32.768); we run what is printed.
    case TestFunction::kAckley:
      return small ? FunctionRange{-2.768, 2.768} : FunctionRange{-23.768, 23.768};
    case TestFunction::kZakharov:
      return small ? FunctionRange{-5, 10} : FunctionRange{-50, 100};
  }
  throw std::logic_error("unknown test function");
}

double optimum_coordinate(TestFunction f) { return f == TestFunction::kRosenbrock ? 1.0 : 0.0; }

double evaluate_test_function(TestFunction f, std::span<const double> z) {
  if (z.empty() || (f == TestFunction::kRosenbrock && z.size() < 2)) {
    throw std::invalid_argument(
        fmt::format("{}: dimension {} is too small", test_function_id(f), z.size()));
  }
  return evaluate_impl(f, z.data(), z.size(), nullptr);
}

double cos_2pi(double t) { return cos_turns(t); }

BenchmarkFunction::BenchmarkFunction(TestFunction function, std::size_t dimension,
                                     FunctionRange range, std::vector<double> shift)
    : function_(function),
      bounds_(Bounds::uniform(dimension, range.lower, range.upper)),
      shift_(std::move(shift)) {
  const std::size_t min_dimension = function == TestFunction::kRosenbrock ? 2 : 1;
  if (dimension < min_dimension) {
    throw std::invalid_argument(fmt::format("{}: dimension must be >= {}, got {}",
                                            test_function_id(function), min_dimension, dimension));
  }
  if (!(std::isfinite(range.lower) && std::isfinite(range.upper) && range.lower < range.upper)) {
    throw std::invalid_argument(
        fmt::format("{}: range must be finite with lower < upper, got [{}, {}]",
                    test_function_id(function), range.lower, range.upper));
  }
  if (!shift_.empty() && shift_.size() != dimension) {
    throw std::invalid_argument(fmt::format("{}: shift has {} coordinates, expected {}",
                                            test_function_id(function), shift_.size(), dimension));
  }
  griewank_turns_.resize(dimension);
  for (std::size_t i = 0; i < dimension; ++i) {
    griewank_turns_[i] = 1.0 / (2.0 * std::numbers::pi * std::sqrt(static_cast<double>(i + 1)));
  }
}

BenchmarkFunction BenchmarkFunction::paper(TestFunction function, RangeSet range,
                                           std::size_t dimension, bool shifted,
                                           std::uint64_t shift_seed) {
  const FunctionRange r = paper_range(function, range);
  std::vector<double> shift;
  if (shifted) {
    const std::string key =
        fmt::format("shift/{}/{}", test_function_id(function), range_set_id(range));
    Rng rng(stream_seed(shift_seed, key, 0));
    const double width = r.upper - r.lower;
    shift.resize(dimension);
    for (double& o : shift) o = r.lower + width * (0.1 + 0.8 * rng.uniform01());
  }
  return BenchmarkFunction(function, dimension, r, std::move(shift));
}

double BenchmarkFunction::evaluate(std::span<const double> x) const {
  const std::size_t n = x.size();
  if (shift_.empty()) return evaluate_impl(function_, x.data(), n, griewank_turns_.data());
  Scratch z(n);
  const double s = optimum_coordinate(function_);
  for (std::size_t i = 0; i < n; ++i) z.data()[i] = (x[i] - shift_[i]) + s;
  return evaluate_impl(function_, z.data(), n, griewank_turns_.data());
}

std::vector<double> BenchmarkFunction::optimum() const {
  if (!shift_.empty()) return shift_;
  return std::vector<double>(bounds_.dimension(), optimum_coordinate(function_));
}

}  // namespace auvplan::optim
