// SPDX-License-Identifier: MIT
#include "optim/optimizer.h"

#include <fmt/format.h>

#include <stdexcept>

#include "optim/firefly.h"
#include "optim/ga.h"
#include "optim/pso.h"

namespace auvplan::optim {

const std::vector<std::string>& optimizer_ids() {
  static const std::vector<std::string> ids = {"amfa", "fa", "pso", "ga"};
  return ids;
}

std::string optimizer_display_name(std::string_view id) {
  if (id == "amfa") return "AMFA";
  if (id == "fa") return "Basic FA";
  if (id == "pso") return "PSO";
  if (id == "ga") return "GA";
  return std::string(id);
}

std::unique_ptr<Optimizer> make_optimizer(std::string_view id, const AlgorithmOptions& options) {
  options.validate();
  if (id == "amfa") return std::make_unique<AmfaOptimizer>(options.amfa, options.population);
  if (id == "fa") return std::make_unique<FaOptimizer>(options.fa, options.population);
  if (id == "pso") return std::make_unique<PsoOptimizer>(options.pso, options.population);
  if (id == "ga") return std::make_unique<GaOptimizer>(options.ga, options.population);
  throw std::invalid_argument(
      fmt::format("unknown optimizer '{}' (expected one of: amfa, fa, pso, ga)", id));
}

}  // namespace auvplan::optim
