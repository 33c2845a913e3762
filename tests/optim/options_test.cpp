// SPDX-License-Identifier: MIT
#include "optim/algorithm_options.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "optim/optimizer.h"

namespace auvplan::optim {
namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(AlgorithmOptions, DefaultsAreThePapersAndValid) {
  const AlgorithmOptions o;
  EXPECT_NO_THROW(o.validate());
  EXPECT_EQ(o.population, 40);
  EXPECT_EQ(o.fa.beta0, 1.0);
  EXPECT_EQ(o.fa.gamma, 1.0);
  EXPECT_EQ(o.fa.alpha, 1.0);
  EXPECT_EQ(o.amfa.gamma_begin, 1.0);
  EXPECT_EQ(o.amfa.gamma_end, 2.0);
  EXPECT_EQ(o.amfa.alpha_begin, 2.0);
  EXPECT_EQ(o.amfa.alpha_end, 0.8);
  EXPECT_EQ(o.pso.inertia, 0.729);
  EXPECT_EQ(o.pso.cognitive, 1.494);
  EXPECT_EQ(o.ga.bits_per_variable, 20);
  EXPECT_EQ(o.ga.crossover_rate, 0.6);
  EXPECT_EQ(o.ga.mutation_rate, 0.0);  // 1/n
  EXPECT_EQ(o.ga.mutation, GaMutation::kPerVariable);
  EXPECT_EQ(o.pso.max_velocity_fraction, 1.0);
  EXPECT_EQ(o.pso.velocity_limit, PsoVelocityLimit::kMagnitude);
  EXPECT_EQ(o.pso.repair, RepairMemory::kLamarckian);
  EXPECT_EQ(o.amfa.repair, RepairMemory::kLamarckian);
}

TEST(AlgorithmOptions, MessagesNameTheFieldTheRuleAndTheValue) {
  auto check = [](const std::function<void(AlgorithmOptions&)>& edit) {
    AlgorithmOptions o;
    edit(o);
    return message_of([&] { o.validate(); });
  };
  EXPECT_EQ(check([](auto& o) { o.population = 1; }), "population must be >= 2, got 1");
  EXPECT_EQ(check([](auto& o) { o.pso.inertia = 1.3; }), "pso.inertia must be in [0, 1], got 1.3");
  EXPECT_EQ(check([](auto& o) { o.pso.max_velocity_fraction = 0; }),
            "pso.max_velocity_fraction must be > 0, got 0");
  EXPECT_EQ(check([](auto& o) { o.pso.social = -1; }), "pso.social must be >= 0, got -1");
  EXPECT_EQ(check([](auto& o) { o.fa.beta0 = 0; }), "fa.beta0 must be > 0, got 0");
  EXPECT_EQ(check([](auto& o) { o.fa.gamma = -0.5; }), "fa.gamma must be >= 0, got -0.5");
  EXPECT_EQ(check([](auto& o) { o.amfa.alpha_end = std::numeric_limits<double>::quiet_NaN(); }),
            "amfa.alpha_end must be a finite number, got nan");
  EXPECT_EQ(check([](auto& o) { o.amfa.gamma_begin = -1; }),
            "amfa.gamma_begin must be >= 0, got -1");
  EXPECT_EQ(check([](auto& o) { o.ga.bits_per_variable = 60; }),
            "ga.bits_per_variable must be in [2, 52], got 60");
  EXPECT_EQ(check([](auto& o) { o.ga.crossover_rate = 2; }),
            "ga.crossover_rate must be in [0, 1], got 2");
  EXPECT_EQ(check([](auto& o) { o.ga.mutation_rate = -0.1; }),
            "ga.mutation_rate must be in [0, 1], got -0.1");
}

TEST(MakeOptimizer, ValidatesOptionsAndIds) {
  AlgorithmOptions bad;
  bad.pso.inertia = 1.3;
  for (const auto& id : optimizer_ids()) {
    EXPECT_EQ(message_of([&] { make_optimizer(id, bad); }),
              "pso.inertia must be in [0, 1], got 1.3");
  }
  EXPECT_EQ(message_of([] { make_optimizer("psoo", AlgorithmOptions{}); }),
            "unknown optimizer 'psoo' (expected one of: amfa, fa, pso, ga)");
  for (const auto& id : optimizer_ids())
    EXPECT_EQ(make_optimizer(id, AlgorithmOptions{})->id(), id);
  EXPECT_EQ(optimizer_ids(), (std::vector<std::string>{"amfa", "fa", "pso", "ga"}));
  EXPECT_EQ(optimizer_display_name("fa"), "Basic FA");
  EXPECT_EQ(optimizer_display_name("amfa"), "AMFA");
}

}  // namespace
}  // namespace auvplan::optim
