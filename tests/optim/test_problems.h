// SPDX-License-Identifier: MIT
// Small problems for the optim tests.
#pragma once

#include <atomic>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "optim/problem.h"

namespace auvplan::optim::testing {

/// Sphere around `center` on given bounds that records every point it evaluates (thread-unsafe
/// recording is fine: each test uses its own instance from one thread).
class RecordingSphere : public Problem {
 public:
  RecordingSphere(Bounds bounds, std::vector<double> center)
      : bounds_(std::move(bounds)), center_(std::move(center)) {}
  std::string name() const override { return "recording-sphere"; }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(std::span<const double> x) const override {
    points_.emplace_back(x.begin(), x.end());
    double s = 0.0;
    for (std::size_t d = 0; d < x.size(); ++d) s += (x[d] - center_[d]) * (x[d] - center_[d]);
    return s;
  }
  const std::vector<std::vector<double>>& points() const { return points_; }

 private:
  Bounds bounds_;
  std::vector<double> center_;
  mutable std::vector<std::vector<double>> points_;
};

/// A problem whose improve() replaces every candidate by a fixed point P, and which records the
/// points handed to improve() (before repair) and to evaluate() (after).
class SnapToPoint : public Problem {
 public:
  SnapToPoint(Bounds bounds, std::vector<double> p)
      : bounds_(std::move(bounds)), p_(std::move(p)) {}
  std::string name() const override { return "snap"; }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(std::span<const double> x) const override {
    evaluated_.emplace_back(x.begin(), x.end());
    double s = 0.0;
    for (double v : x) s += (v - 3.0) * (v - 3.0);  // optimum at 3, away from P
    return s;
  }
  void improve(std::span<double> x) const override {
    proposed_.emplace_back(x.begin(), x.end());
    std::copy(p_.begin(), p_.end(), x.begin());
  }
  bool has_improve() const override { return true; }
  const std::vector<std::vector<double>>& proposed() const { return proposed_; }
  const std::vector<std::vector<double>>& evaluated() const { return evaluated_; }
  const std::vector<double>& point() const { return p_; }

 private:
  Bounds bounds_;
  std::vector<double> p_;
  mutable std::vector<std::vector<double>> proposed_, evaluated_;
};

}  // namespace auvplan::optim::testing
