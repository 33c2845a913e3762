// SPDX-License-Identifier: MIT
// Speed of the path cost (evaluations per second), the operators, the final check, one whole
// AMFA run of the paper's experiment 1 (40 fireflies × 30 route points, 60,000 evaluations), and
// the trajectory stage with its final check on both paper experiments.
//   build/benchmarks/auvplan_bench_planning
// Targets: one AMFA run under 0.5 s on one core (issue 4; issue 12: also with the recommended
// profile and the vehicle limits); building and checking a trajectory under 50 ms (issue 12).
// Paper-problem benchmarks: argument 0 is the paper mode
// (equirectangular frame, ETOPO5 on the file's axis), 1 the same region in the default azimuthal
// equidistant frame on ETOPO5's true grid (issue 13: the projection must cost nothing per
// evaluation, since the seabed is carried into the frame once at set-up).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "core/rng.h"
#include "optim/optimizer.h"
#include "planning/path_check.h"
#include "planning/path_problem.h"
#include "planning/profile.h"
#include "planning/trajectory.h"
#include "terrain/load_terrain.h"

namespace {

using namespace auvplan;
using namespace auvplan::planning;

const GeoBox kPaperRegion{111.0, 113.0, 15.5, 17.5};

const terrain::Terrain& paper_terrain(bool projected) {
  static const terrain::Terrain paper = terrain::load_terrain(
      terrain::Etopo5Source{.georeferencing = terrain::Etopo5Georeferencing::kFileAxis},
      LocalFrame(kPaperRegion, 111.12, Projection::kEquirectangular));
  static const terrain::Terrain aeqd = terrain::load_terrain(
      terrain::Etopo5Source{}, LocalFrame(kPaperRegion, 111.12, Projection::kAzimuthalEquidistant));
  return projected ? aeqd : paper;
}

PathOptions paper_options() {
  PathOptions o;
  o.route_points = 30;
  o.operators.resistance = 0.9553;
  return o;
}

// The vehicle of issue 12's targets: 20° pitch, 1 km turns, at least 30 m deep.
VehicleLimits issue12_vehicle() {
  VehicleLimits v;
  v.max_pitch_deg = 20.0;
  v.min_turn_radius_m = 1000.0;
  v.min_depth_m = 30.0;
  return v;
}

// A paper experiment with the recommended profile and the vehicle limits.
struct Recommended {
  PathOptions path = paper_options();
  optim::AlgorithmOptions options;
  std::unique_ptr<PathProblem> problem;
  Recommended(GeoPoint start, GeoPoint goal) {
    path.vehicle = issue12_vehicle();
    apply_profile(PlannerProfile::kRecommended, path, options);
    const auto& t = paper_terrain(false);
    problem = std::make_unique<PathProblem>(t, t.frame().local_from_geo(start),
                                            t.frame().local_from_geo(goal), path);
  }
};

const Recommended& recommended(int experiment) {
  static const Recommended exp1({111.10, 17.07, 300.0}, {112.50, 16.69, 300.0});
  static const Recommended exp2({111.30, 15.87, 230.0}, {112.80, 17.11, 450.0});
  return experiment == 1 ? exp1 : exp2;
}

// The best route of one recommended AMFA run (seed 1), what the trajectory stage is handed.
const std::vector<LocalPoint>& amfa_route(int experiment) {
  static std::vector<LocalPoint> routes[2];
  auto& route = routes[experiment - 1];
  if (route.empty()) {
    const Recommended& r = recommended(experiment);
    const auto amfa = optim::make_optimizer("amfa", r.options);
    Rng rng(derive_seed(1, 0));
    const auto run =
        amfa->minimize(*r.problem, {.max_evaluations = 60000, .use_improve = true}, rng);
    route = r.problem->decode(run.best_point);
  }
  return route;
}

// Experiment 1 of the paper: (111.10°E, 17.07°N, 300 m) to (112.50°E, 16.69°N, 300 m).
PathProblem make_problem(bool projected) {
  const auto& t = paper_terrain(projected);
  return PathProblem(t, t.frame().local_from_geo({111.10, 17.07, 300.0}),
                     t.frame().local_from_geo({112.50, 16.69, 300.0}), paper_options());
}

const PathProblem& paper_problem(const benchmark::State& state) {
  static const PathProblem paper = make_problem(false);
  static const PathProblem aeqd = make_problem(true);
  return state.range(0) != 0 ? aeqd : paper;
}

// Random candidates inside the bounds, drawn once (what an optimizer's first generation looks
// like).
std::vector<std::vector<double>> candidates(const PathProblem& p, int count) {
  Rng rng(5);
  const auto& b = p.bounds();
  std::vector<std::vector<double>> xs(static_cast<std::size_t>(count));
  for (auto& x : xs) {
    x.resize(b.dimension());
    for (std::size_t d = 0; d < x.size(); ++d) x[d] = rng.uniform(b.lower[d], b.upper[d]);
  }
  return xs;
}

// Candidates near the straight line (what a converging swarm evaluates).
std::vector<std::vector<double>> near_line(const PathProblem& p, int count) {
  Rng rng(6);
  const auto& b = p.bounds();
  const auto line = p.straight_line();
  std::vector<std::vector<double>> xs(static_cast<std::size_t>(count), line);
  for (auto& x : xs) {
    for (std::size_t d = 0; d < x.size(); ++d) {
      x[d] = std::clamp(x[d] + rng.uniform(-20.0, 20.0), b.lower[d], b.upper[d]);
    }
  }
  return xs;
}

// Setting up the obstacle test (seabed bounds per patch and their max-pyramid), once per plan.
void BM_ObstaclesBuild(benchmark::State& state) {
  const terrain::Terrain& terrain = paper_terrain(state.range(0) != 0);
  const VehicleLimits limits;
  for (auto _ : state) {
    const Obstacles obstacles(terrain, limits);
    benchmark::DoNotOptimize(obstacles.z_ceiling());
  }
}
BENCHMARK(BM_ObstaclesBuild)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_PathCostRandom(benchmark::State& state) {
  const auto& p = paper_problem(state);
  const auto xs = candidates(p, 256);
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(p.evaluate(xs[k++ & 255]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PathCostRandom)->Arg(0)->Arg(1);

void BM_PathCostNearLine(benchmark::State& state) {
  const auto& p = paper_problem(state);
  const auto xs = near_line(p, 256);
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(p.evaluate(xs[k++ & 255]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PathCostNearLine)->Arg(0)->Arg(1);

// improve() = excluding + contracting on a fresh copy of a random candidate each time.
void BM_ImproveRandom(benchmark::State& state) {
  const auto& p = paper_problem(state);
  const auto xs = candidates(p, 256);
  std::vector<double> x;
  std::size_t k = 0;
  for (auto _ : state) {
    x = xs[k++ & 255];
    p.improve(x);
    benchmark::DoNotOptimize(x.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ImproveRandom)->Arg(0)->Arg(1);

void BM_FinalCheck(benchmark::State& state) {
  const auto& p = paper_problem(state);
  const auto path = p.decode(p.straight_line());
  std::size_t samples = 0;
  for (auto _ : state) {
    const PathCheck c = check_path(paper_terrain(state.range(0) != 0), path, p.options().vehicle);
    samples = c.samples;
    benchmark::DoNotOptimize(c.min_clearance_m);
  }
  state.counters["samples"] = static_cast<double>(samples);
}
BENCHMARK(BM_FinalCheck)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// One whole run as `auvplan plan scenarios/paper-exp1.yaml` does it (operators on).
void BM_AmfaRunPaperExp1(benchmark::State& state) {
  const auto& p = paper_problem(state);
  const auto amfa = optim::make_optimizer("amfa", optim::AlgorithmOptions{});
  const optim::RunSettings settings{.max_evaluations = 60000, .use_improve = true};
  std::uint64_t seed = 1;
  for (auto _ : state) {
    Rng rng(derive_seed(1, seed++));
    const auto r = amfa->minimize(p, settings, rng);
    benchmark::DoNotOptimize(r.best_value);
  }
  state.SetItemsProcessed(state.iterations() * 60000);
}
BENCHMARK(BM_AmfaRunPaperExp1)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(5);

// One AMFA run with the recommended profile and the vehicle limits of issue 12 (the limit terms
// of the cost on), as `auvplan plan` runs it for such a scenario. Argument: the experiment.
void BM_AmfaRecommendedRun(benchmark::State& state) {
  const Recommended& r = recommended(static_cast<int>(state.range(0)));
  const auto amfa = optim::make_optimizer("amfa", r.options);
  const optim::RunSettings settings{.max_evaluations = 60000, .use_improve = true};
  std::uint64_t seed = 1;
  for (auto _ : state) {
    Rng rng(derive_seed(1, seed++));
    const auto run = amfa->minimize(*r.problem, settings, rng);
    benchmark::DoNotOptimize(run.best_value);
  }
  state.SetItemsProcessed(state.iterations() * 60000);
}
BENCHMARK(BM_AmfaRecommendedRun)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(5);

// The trajectory stage (shortcut, fillets, depth profile) and its final check on the best route of
// a recommended AMFA run. Argument: the experiment.
void BM_TrajectoryBuildAndCheck(benchmark::State& state) {
  const int experiment = static_cast<int>(state.range(0));
  const Recommended& r = recommended(experiment);
  const auto& route = amfa_route(experiment);
  const VehicleLimits& v = r.path.vehicle;
  std::size_t samples = 0;
  bool feasible = false;
  for (auto _ : state) {
    const Trajectory t = build_trajectory(r.problem->obstacles(), route, v);
    const TrajectoryCheck c = check_trajectory(paper_terrain(false), t, v);
    samples = t.samples.size();
    feasible = c.feasible;
    benchmark::DoNotOptimize(c.pitch.value);
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["feasible"] = feasible ? 1.0 : 0.0;
}
BENCHMARK(BM_TrajectoryBuildAndCheck)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
