// SPDX-License-Identifier: MIT
// Throughput of the seabed model (the planner calls elevation() millions of times per run) and the
// load time of the paper's region from ETOPO5.
//   build/benchmarks/auvplan_bench_terrain
#include <benchmark/benchmark.h>

#include <vector>

#include "core/rng.h"
#include "terrain/load_terrain.h"

namespace {

using namespace auvplan;
using namespace auvplan::terrain;

const GeoBox kPaperRegion{111.0, 113.0, 15.5, 17.5};

const Terrain& paper_terrain() {
  static const Terrain t = load_terrain(
      Etopo5Source{.georeferencing = Etopo5Georeferencing::kFileAxis}, kPaperRegion, 111.12);
  return t;
}

// Random query points inside the region, drawn once, so the loop measures the model only.
std::vector<Eigen::Vector2d> queries(const Terrain& t, int n) {
  const Rect r = t.region();
  Rng rng(1);
  std::vector<Eigen::Vector2d> q(static_cast<std::size_t>(n));
  for (auto& p : q) p = {rng.uniform(r.x_min, r.x_max), rng.uniform(r.y_min, r.y_max)};
  return q;
}

void BM_Elevation(benchmark::State& state) {
  const Terrain& t = paper_terrain();
  const auto q = queries(t, 4096);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& p = q[k++ & 4095];
    benchmark::DoNotOptimize(t.elevation(p.x(), p.y()));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Elevation);

// Points along a line, as the cost's evaluating points on a segment are: neighbouring cells.
void BM_ElevationAlongSegments(benchmark::State& state) {
  const Terrain& t = paper_terrain();
  const Rect r = t.region();
  constexpr int kSteps = 1000;
  for (auto _ : state) {
    double sum = 0.0;
    for (int i = 0; i < kSteps; ++i) {
      const double f = i / (kSteps - 1.0);
      sum += t.elevation(r.x_min + f * (r.x_max - r.x_min), r.y_min + f * (r.y_max - r.y_min));
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * kSteps);
}
BENCHMARK(BM_ElevationAlongSegments);

void BM_Normal(benchmark::State& state) {
  const Terrain& t = paper_terrain();
  const auto q = queries(t, 4096);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& p = q[k++ & 4095];
    benchmark::DoNotOptimize(t.normal(p.x(), p.y()));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Normal);

// Argument 0: the paper mode (equirectangular, the file's axis); 1: the azimuthal equidistant
// frame on the true grid, which adds carrying the seabed onto the frame's grid at set-up.
void BM_LoadPaperRegionFromEtopo5(benchmark::State& state) {
  const bool projected = state.range(0) != 0;
  const LocalFrame frame(
      kPaperRegion, 111.12,
      projected ? Projection::kAzimuthalEquidistant : Projection::kEquirectangular);
  const Etopo5Source source{.georeferencing = projected ? Etopo5Georeferencing::kTrueGrid
                                                        : Etopo5Georeferencing::kFileAxis};
  for (auto _ : state) benchmark::DoNotOptimize(load_terrain(source, frame));
}
BENCHMARK(BM_LoadPaperRegionFromEtopo5)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_SyntheticSeamountField129(benchmark::State& state) {
  const SyntheticSource s{.seed = 5, .random_seamounts = 12, .resolution = 129};
  for (auto _ : state) benchmark::DoNotOptimize(load_terrain(s, kPaperRegion, 111.12));
}
BENCHMARK(BM_SyntheticSeamountField129)->Unit(benchmark::kMillisecond);

void BM_Resample512(benchmark::State& state) {
  const Terrain& t = paper_terrain();
  for (auto _ : state) benchmark::DoNotOptimize(resample(t, t.region(), 512, 512));
}
BENCHMARK(BM_Resample512)->Unit(benchmark::kMillisecond);

}  // namespace
