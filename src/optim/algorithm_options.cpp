// SPDX-License-Identifier: MIT
#include "optim/algorithm_options.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string_view>

namespace auvplan::optim {
namespace {

// Messages follow "<algo>.<field> must be <rule>, got <value>"; NaN fails every rule.
void require_finite(std::string_view field, double value) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(fmt::format("{} must be a finite number, got {}", field, value));
  }
}

void require_positive(std::string_view field, double value) {
  require_finite(field, value);
  if (!(value > 0.0)) throw std::invalid_argument(fmt::format("{} must be > 0, got {}", field, value));
}

void require_non_negative(std::string_view field, double value) {
  require_finite(field, value);
  if (!(value >= 0.0)) {
    throw std::invalid_argument(fmt::format("{} must be >= 0, got {}", field, value));
  }
}

void require_in(std::string_view field, double value, double lo, double hi) {
  require_finite(field, value);
  if (!(value >= lo && value <= hi)) {
    throw std::invalid_argument(fmt::format("{} must be in [{}, {}], got {}", field, lo, hi, value));
  }
}

}  // namespace

void FaOptions::validate() const {
  require_positive("fa.beta0", beta0);
  require_non_negative("fa.gamma", gamma);
  require_non_negative("fa.alpha", alpha);
}

void AmfaOptions::validate() const {
  require_positive("amfa.beta0", beta0);
  require_non_negative("amfa.gamma_begin", gamma_begin);
  require_non_negative("amfa.gamma_end", gamma_end);
  require_non_negative("amfa.alpha_begin", alpha_begin);
  require_non_negative("amfa.alpha_end", alpha_end);
}

void PsoOptions::validate() const {
  require_in("pso.inertia", inertia, 0.0, 1.0);
  require_non_negative("pso.cognitive", cognitive);
  require_non_negative("pso.social", social);
  require_positive("pso.max_velocity_fraction", max_velocity_fraction);
}

void GaOptions::validate() const {
  if (bits_per_variable < 2 || bits_per_variable > 52) {
    throw std::invalid_argument(
        fmt::format("ga.bits_per_variable must be in [2, 52], got {}", bits_per_variable));
  }
  require_in("ga.crossover_rate", crossover_rate, 0.0, 1.0);
  require_in("ga.mutation_rate", mutation_rate, 0.0, 1.0);
}

void AlgorithmOptions::validate() const {
  if (population < 2) {
    throw std::invalid_argument(fmt::format("population must be >= 2, got {}", population));
  }
  amfa.validate();
  fa.validate();
  pso.validate();
  ga.validate();
}

}  // namespace auvplan::optim
