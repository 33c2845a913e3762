// SPDX-License-Identifier: MIT
#include "optim/evaluator.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <vector>

#include "test_problems.h"

namespace auvplan::optim {
namespace {

using testing::RecordingSphere;
using testing::SnapToPoint;

RecordingSphere sphere2() { return RecordingSphere(Bounds::uniform(2, -1.0, 1.0), {0.0, 0.0}); }

TEST(Evaluator, CountsAndTracksTheBest) {
  const auto p = sphere2();
  Evaluator ev(p, 4, true);
  std::vector<double> a = {1.0, 0.0}, b = {0.5, 0.0}, c = {1.0, 1.0}, d = {0.0, 0.0};
  EXPECT_EQ(ev.evaluate(a), 1.0);
  EXPECT_EQ(ev.evaluate(b), 0.25);
  EXPECT_EQ(ev.evaluate(c), 2.0);
  EXPECT_FALSE(ev.exhausted());
  EXPECT_EQ(ev.remaining(), 1u);
  EXPECT_EQ(ev.evaluate(d), 0.0);
  EXPECT_TRUE(ev.exhausted());
  EXPECT_EQ(ev.used(), 4u);
  EXPECT_EQ(ev.best_value(), 0.0);
  EXPECT_EQ(ev.best_point(), d);
  ASSERT_EQ(ev.improvements().size(), 3u);
  EXPECT_EQ(ev.improvements()[0].evaluations, 1u);
  EXPECT_EQ(ev.improvements()[1].evaluations, 2u);
  EXPECT_EQ(ev.improvements()[2].evaluations, 4u);
  EXPECT_EQ(ev.improvements()[2].best, 0.0);
}

TEST(Evaluator, BudgetOverrunIsALogicError) {
  const auto p = sphere2();
  Evaluator ev(p, 1, false);
  std::vector<double> x = {0.1, 0.1};
  ev.evaluate(x);
  EXPECT_THROW(ev.evaluate(x), std::logic_error);
}

TEST(Evaluator, WrongDimensionAndOutOfBoundsAreLogicErrors) {
  const auto p = sphere2();
  Evaluator ev(p, 10, false);
  std::vector<double> three = {0.0, 0.0, 0.0};
  EXPECT_THROW(ev.evaluate(three), std::logic_error);
  std::vector<double> outside = {0.0, 1.5};
  try {
    ev.evaluate(outside);
    FAIL();
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "optimizer evaluated x[1] = 1.5 outside [-1, 1] on 'recording-sphere'");
  }
  std::vector<double> nan = {std::numeric_limits<double>::quiet_NaN(), 0.0};
  EXPECT_THROW(ev.evaluate(nan), std::logic_error);
  EXPECT_EQ(ev.used(), 0u);
}

TEST(Evaluator, AppliesImproveInPlaceOnlyWhenEnabled) {
  const SnapToPoint p(Bounds::uniform(2, -5.0, 5.0), {1.0, -1.0});
  {
    Evaluator ev(p, 3, true);
    EXPECT_TRUE(ev.improves());
    std::vector<double> x = {4.0, 4.0};
    EXPECT_EQ(ev.evaluate(x), 4.0 + 16.0);
    EXPECT_EQ(x, p.point());  // the caller keeps the repaired point
    EXPECT_EQ(ev.best_point(), p.point());
  }
  {
    Evaluator ev(p, 3, false);
    EXPECT_FALSE(ev.improves());
    std::vector<double> x = {4.0, 4.0};
    EXPECT_EQ(ev.evaluate(x), 2.0);
    EXPECT_EQ(x, (std::vector<double>{4.0, 4.0}));
  }
}

TEST(Evaluator, RejectsBadBounds) {
  const RecordingSphere p(Bounds{{0.0, 1.0}, {1.0, 0.5}}, {0.0, 0.0});
  EXPECT_THROW(Evaluator(p, 1, false), std::invalid_argument);
}

TEST(SampleTrace, StepFunctionAtCheckpoints) {
  const std::vector<TracePoint> imp = {{1, 10.0}, {5, 4.0}, {9, 1.0}};
  const std::vector<std::uint64_t> cps = {1, 4, 5, 8, 9, 100};
  const auto t = sample_trace(imp, cps);
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[0].best, 10.0);
  EXPECT_EQ(t[1].best, 10.0);
  EXPECT_EQ(t[2].best, 4.0);
  EXPECT_EQ(t[3].best, 4.0);
  EXPECT_EQ(t[4].best, 1.0);
  EXPECT_EQ(t[5].best, 1.0);
  EXPECT_EQ(t[5].evaluations, 100u);
  const std::vector<std::uint64_t> none = {0};
  EXPECT_EQ(sample_trace(imp, none)[0].best, std::numeric_limits<double>::infinity());
  const std::vector<std::uint64_t> descending = {5, 1};
  EXPECT_THROW(sample_trace(imp, descending), std::invalid_argument);
}

}  // namespace
}  // namespace auvplan::optim
