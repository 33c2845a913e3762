// SPDX-License-Identifier: MIT
#include "optim/pso.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "optim/population.h"

namespace auvplan::optim {

RunResult PsoOptimizer::minimize(const Problem& problem, const RunSettings& settings,
                                 Rng& rng) const {
  detail::check_settings(settings);
  Evaluator ev(problem, settings.max_evaluations, settings.use_improve);
  const Bounds& b = problem.bounds();
  const std::size_t m = static_cast<std::size_t>(population_);
  const std::size_t dim = b.dimension();
  // Lamarckian: the particle moves to the repaired point; Baldwinian: it keeps its own coordinates.
  const bool keep_repaired = options_.repair == RepairMemory::kLamarckian;
  std::vector<double> scratch;
  detail::Population pop;
  if (detail::initialize(pop, m, ev, rng, keep_repaired) < m) return detail::make_result(ev);

  std::vector<double> vmax(dim);
  for (std::size_t d = 0; d < dim; ++d) {
    const double reference = options_.velocity_limit == PsoVelocityLimit::kMagnitude
                                 ? std::max(std::fabs(b.lower[d]), std::fabs(b.upper[d]))
                                 : 0.5 * (b.upper[d] - b.lower[d]);
    vmax[d] = options_.max_velocity_fraction * reference;
  }
  std::vector<double> velocity(m * dim, 0.0);
  std::vector<double> pbest = pop.x;
  std::vector<double> pbest_value = pop.value;
  const auto best_it = std::min_element(pop.value.begin(), pop.value.end());
  const auto g_index = static_cast<std::size_t>(best_it - pop.value.begin());
  std::vector<double> gbest(pop.row(g_index), pop.row(g_index) + dim);
  double gbest_value = *best_it;

  const double w = options_.inertia, c1 = options_.cognitive, c2 = options_.social;
  while (true) {
    for (std::size_t i = 0; i < m; ++i) {
      if (ev.exhausted()) return detail::make_result(ev);
      double* x = pop.row(i);
      double* v = velocity.data() + i * dim;
      const double* p = pbest.data() + i * dim;
      for (std::size_t d = 0; d < dim; ++d) {
        const detail::UniformPair r = detail::uniform_pair(rng);
        double vd = w * v[d] + c1 * r.hi * (p[d] - x[d]) + c2 * r.lo * (gbest[d] - x[d]);
        vd = std::clamp(vd, -vmax[d], vmax[d]);
        double xd = x[d] + vd;
        if (xd < b.lower[d]) {
          xd = b.lower[d];
          vd = 0.0;
        } else if (xd > b.upper[d]) {
          xd = b.upper[d];
          vd = 0.0;
        }
        x[d] = xd;
        v[d] = vd;
      }
      const double f = detail::evaluate_point(ev, x, dim, keep_repaired, scratch);
      pop.value[i] = f;
      if (f < pbest_value[i]) {
        pbest_value[i] = f;
        std::copy_n(x, dim, pbest.data() + i * dim);
        if (f < gbest_value) {
          gbest_value = f;
          std::copy_n(x, dim, gbest.data());
        }
      }
    }
  }
}

}  // namespace auvplan::optim
