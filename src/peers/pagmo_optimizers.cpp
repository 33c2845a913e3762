// SPDX-License-Identifier: MIT
#include "peers/pagmo_optimizers.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>
#include <set>
#include <stdexcept>
#include <utility>

#include "core/parallel.h"
#include "core/rng.h"
#include "optim/seeding.h"
#include "peers/peer_ids.h"

namespace auvplan::peers {
namespace {

// Thrown by the wrapper when pagmo asks for evaluation number budget + 1. Not a std::exception, so
// nothing inside pagmo that catches those can swallow it.
struct BudgetExhausted {};

// The run's counter and best-so-far, shared by every copy of the wrapper pagmo makes.
struct Tally {
  const optim::Problem* problem = nullptr;
  std::uint64_t budget = 0;
  std::uint64_t used = 0;
  std::uint64_t out_of_bounds = 0;
  double best_value = std::numeric_limits<double>::infinity();
  std::vector<double> best_point;
  std::vector<optim::TracePoint> improvements;
  std::vector<double> scratch;
};

// A pagmo user-defined problem around an optim::Problem. pagmo needs it default-constructible and
// copyable; the state lives in the shared Tally.
class CountingProblem {
 public:
  CountingProblem() = default;
  explicit CountingProblem(std::shared_ptr<Tally> tally) : tally_(std::move(tally)) {}

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    Tally& t = *tally_;
    if (t.used >= t.budget) throw BudgetExhausted{};
    const optim::Bounds& b = t.problem->bounds();
    t.scratch.assign(x.begin(), x.end());
    bool outside = false;
    for (std::size_t d = 0; d < t.scratch.size(); ++d) {
      const double c = std::clamp(t.scratch[d], b.lower[d], b.upper[d]);
      outside = outside || c != t.scratch[d];
      t.scratch[d] = c;
    }
    if (outside) ++t.out_of_bounds;
    const double f = t.problem->evaluate(t.scratch);
    ++t.used;
    if (f < t.best_value) {
      t.best_value = f;
      t.best_point = t.scratch;
      t.improvements.push_back({t.used, f});
    }
    return {f};
  }

  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    const optim::Bounds& b = tally_->problem->bounds();
    return {b.lower, b.upper};
  }

  std::string get_name() const { return "auvplan:" + tally_->problem->name(); }

 private:
  std::shared_ptr<Tally> tally_;
};

pagmo::algorithm make_algorithm(std::string_view id, unsigned generations, unsigned seed) {
  if (id == "pagmo-pso") {
    // gbest topology (neighb_type 1) as our PSO; the rest are pagmo's defaults.
    return pagmo::algorithm(
        pagmo::pso(generations, 0.7298, 2.05, 2.05, 0.5, 5u, 1u, 4u, false, seed));
  }
  if (id == "pagmo-sga") {
    return pagmo::algorithm(pagmo::sga(generations, 0.9, 1.0, 0.02, 1.0, 2u, "exponential",
                                       "polynomial", "tournament", seed));
  }
  if (id == "pagmo-de") {
    return pagmo::algorithm(pagmo::de(generations, 0.8, 0.9, 2u, 0.0, 0.0, seed));
  }
  if (id == "pagmo-cmaes") {
    return pagmo::algorithm(
        pagmo::cmaes(generations, -1.0, -1.0, -1.0, -1.0, 0.5, 0.0, 0.0, false, true, seed));
  }
  throw std::invalid_argument(
      fmt::format("unknown pagmo algorithm '{}' (expected one of: pagmo-pso, pagmo-sga, pagmo-de, "
                  "pagmo-cmaes)",
                  id));
}

}  // namespace

void PagmoSettings::validate(std::string_view id) const {
  if (max_evaluations < 1) throw std::invalid_argument("pagmo.max_evaluations must be >= 1, got 0");
  const int min_population = (id == "pagmo-de" || id == "pagmo-cmaes") ? 5 : 2;
  if (population < min_population) {
    throw std::invalid_argument(fmt::format("pagmo.population must be >= {} for {}, got {}",
                                            min_population, id, population));
  }
}

PagmoRun run_pagmo(std::string_view id, const optim::Problem& problem,
                   const PagmoSettings& settings, std::uint64_t seed) {
  if (!is_pagmo_algorithm(id)) (void)make_algorithm(id, 1, 0);  // throws naming the valid ids
  settings.validate(id);
  auto tally = std::make_shared<Tally>();
  tally->problem = &problem;
  tally->budget = settings.max_evaluations;
  const optim::Bounds& b = problem.bounds();
  const std::size_t dim = b.dimension();
  const auto pop_size = static_cast<std::uint64_t>(settings.population);

  PagmoRun out;
  out.champion_f = std::numeric_limits<double>::quiet_NaN();
  pagmo::population pop{pagmo::problem(CountingProblem(tally))};
  bool stopped = false;
  try {
    // The initial population exactly as optim draws its own (optim/population.h, draw_initial):
    // coordinate by coordinate, point by point, from Rng(seed).
    Rng rng(seed);
    std::vector<std::vector<double>> initial(static_cast<std::size_t>(pop_size),
                                             std::vector<double>(dim));
    for (auto& x : initial) {
      for (std::size_t d = 0; d < dim; ++d) {
        x[d] = std::clamp(rng.uniform(b.lower[d], b.upper[d]), b.lower[d], b.upper[d]);
      }
    }
    for (const auto& x : initial) pop.push_back(x);
    // pagmo's own random numbers: one 32-bit seed per evolve call, from the run seed.
    std::uint64_t seed_state = seed ^ 0x7061676d6fULL;  // "pagmo"
    while (tally->used < tally->budget) {
      // Every generation of these four evaluates one population's worth; ask for enough of them
      // to use the rest of the budget, and stop pagmo mid-generation when it runs out.
      const std::uint64_t remaining = tally->budget - tally->used;
      const std::uint64_t generations = (remaining + pop_size - 1) / pop_size;
      const auto algo_seed = static_cast<unsigned>(splitmix64(seed_state) >> 32);
      pagmo::algorithm algo =
          make_algorithm(id,
                         static_cast<unsigned>(std::min<std::uint64_t>(
                             generations, std::numeric_limits<unsigned>::max())),
                         algo_seed);
      const std::uint64_t before = tally->used;
      pop = algo.evolve(pop);
      if (tally->used == before) break;  // pagmo asks for nothing more: report what was used
    }
  } catch (const BudgetExhausted&) {
    stopped = true;
  }
  if (!stopped && pop.size() > 0) out.champion_f = pop.champion_f()[0];
  out.best_point = std::move(tally->best_point);
  out.best_value = tally->best_value;
  out.evaluations = tally->used;
  out.out_of_bounds = tally->out_of_bounds;
  out.improvements = std::move(tally->improvements);
  return out;
}

PagmoExperiment run_pagmo_experiment(const optim::ExperimentSpec& spec,
                                     std::span<const std::string> ids, int population,
                                     const optim::ExperimentProgress& progress) {
  if (ids.empty()) throw std::invalid_argument("pagmo experiment: ids must not be empty");
  if (spec.problems.empty()) throw std::invalid_argument("experiment.problems must not be empty");
  if (spec.runs < 1) {
    throw std::invalid_argument(fmt::format("experiment.runs must be >= 1, got {}", spec.runs));
  }
  if (!std::is_sorted(spec.checkpoints.begin(), spec.checkpoints.end())) {
    throw std::invalid_argument("experiment.checkpoints must be ascending");
  }
  const PagmoSettings settings{.max_evaluations = spec.settings.max_evaluations,
                               .population = population};
  PagmoExperiment out;
  std::set<std::string> seen;
  for (const auto& a : spec.algorithms) seen.insert(a.label);
  for (const auto& id : ids) {
    if (!is_pagmo_algorithm(id)) (void)make_algorithm(id, 1, 0);  // throws naming the valid ids
    settings.validate(id);
    if (!seen.insert(id).second) {
      throw std::invalid_argument(fmt::format("experiment.algorithms: duplicate label '{}'", id));
    }
    optim::AlgorithmEntry entry{.label = id, .id = id, .options = {}};
    entry.options.population = population;
    out.algorithms.push_back(std::move(entry));
  }
  for (const auto& p : spec.problems) {
    if (!p.problem) {
      throw std::invalid_argument(fmt::format("experiment.problems: '{}' is null", p.key));
    }
  }

  const auto runs = static_cast<std::size_t>(spec.runs);
  const std::size_t total = ids.size() * spec.problems.size() * runs;
  out.records.resize(total);
  std::mutex progress_mutex;
  std::size_t done = 0;
  parallel_for(total, spec.threads, [&](std::size_t job) {
    optim::RunRecord& rec = out.records[job];
    const std::size_t a = job / (spec.problems.size() * runs);
    rec.algorithm = spec.algorithms.size() + a;
    rec.problem = (job / runs) % spec.problems.size();
    rec.run = static_cast<int>(job % runs);
    rec.seed = optim::stream_seed(spec.seed, spec.problems[rec.problem].key,
                                  static_cast<std::uint64_t>(rec.run));
    PagmoRun r = run_pagmo(ids[a], *spec.problems[rec.problem].problem, settings, rec.seed);
    rec.best_value = r.best_value;
    rec.evaluations = r.evaluations;
    rec.trace = optim::sample_trace(r.improvements, spec.checkpoints);
    if (spec.keep_best_points) rec.best_point = std::move(r.best_point);
    if (spec.keep_improvements) rec.improvements = std::move(r.improvements);
    if (progress) {
      std::lock_guard lock(progress_mutex);
      progress(rec, ++done, total);
    }
  });
  return out;
}

}  // namespace auvplan::peers
