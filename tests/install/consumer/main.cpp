// SPDX-License-Identifier: MIT
// Uses an installed auvplan through its public headers only: an optimizer on a benchmark function,
// and a plan over a scenario's seabed. Prints one line each; exits non-zero when either fails.
#include <cstdio>

#include "app/run_plan.h"
#include "core/rng.h"
#include "optim/benchmark_functions.h"
#include "optim/optimizer.h"

int main(int argc, char** argv) {
  using namespace auvplan;
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer SCENARIO\n");
    return 2;
  }
  const auto sphere = optim::BenchmarkFunction::paper(optim::TestFunction::kSphere,
                                                      optim::RangeSet::kSmall, 10, false, 1);
  const auto amfa = optim::make_optimizer("amfa", optim::AlgorithmOptions{});
  Rng rng(derive_seed(1, 0));
  const optim::RunResult run = amfa->minimize(sphere, {.max_evaluations = 4000}, rng);
  std::printf("amfa sphere-10: best %.3g after %llu evaluations\n", run.best_value,
              static_cast<unsigned long long>(run.evaluations));

  app::PlanOverrides overrides;
  overrides.runs = 1;
  overrides.evaluations = 2000;
  const app::PlanJob job = app::prepare_plan(argv[1], overrides, 1);
  const terrain::Terrain seabed = app::load_plan_terrain(job);
  const results::PlanRecord record = app::run_plan(job, seabed, {.style = ProgressStyle::kSilent});
  std::printf("plan %s: %s, %.3f km\n", job.scenario.name.c_str(),
              planning::to_string(record.result.status).data(), record.result.runs.at(0).length_km);
  return run.best_value < 1.0 && record.result.status == planning::PlanStatus::kFeasible ? 0 : 1;
}
