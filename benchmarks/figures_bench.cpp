// SPDX-License-Identifier: MIT
// Figure speed on the paper's region (ETOPO5, scenarios/paper-exp1.yaml): each figure built,
// rendered and PNG-encoded at the scenario's 1600 × 1200, and the four together with one Renderer.
//   build/benchmarks/auvplan_bench_figures --benchmark_repetitions=5
//   --benchmark_report_aggregates_only
// Targets (issue 5): 3D view of a 512² surface under 0.5 s, the four figures under 1.5 s.
#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>

#include "figures/convergence.h"
#include "figures/plan_view.h"
#include "figures/profile.h"
#include "figures/terrain3d.h"
#include "render/image.h"
#include "render/renderer.h"
#include "terrain/load_terrain.h"

namespace {

using namespace auvplan;

// scenarios/paper-exp1.yaml's region, compression and endpoints.
const GeoBox kPaperRegion{111.0, 113.0, 15.5, 17.5};

struct Fixture {
  terrain::Terrain terrain = terrain::load_terrain(
      terrain::Etopo5Source{.georeferencing = terrain::Etopo5Georeferencing::kFileAxis},
      kPaperRegion, 111.12);
  figures::PathFigureData data;
  figures::FigureSpec spec = figures::FigureSpec{.credit = "Bathymetry: ETOPO5 (NOAA NGDC 1988)"};
  std::vector<figures::ConvergenceSeries> series;
  render::Renderer renderer;

  Fixture() {
    const LocalFrame& f = terrain.frame();
    data.title = "paper-exp1";
    data.start = f.local_from_geo({111.10, 17.07, 300.0});
    data.goal = f.local_from_geo({112.50, 16.69, 300.0});
    data.min_clearance_m = 20.0;
    // A 30-point route with some wiggle in plan and depth, like a planned path.
    figures::FigurePath p{"AMFA", figures::algorithm_color("amfa", 0), {}};
    for (int k = 0; k <= 31; ++k) {
      const double t = k / 31.0;
      LocalPoint q{data.start.x + t * (data.goal.x - data.start.x),
                   data.start.y + t * (data.goal.y - data.start.y),
                   data.start.z + t * (data.goal.z - data.start.z)};
      if (k > 0 && k < 31) {
        q.y += 60.0 * std::sin(6.0 * t);
        q.z += 40.0 * std::sin(11.0 * t);
      }
      p.points.push_back(q);
    }
    data.paths.push_back(std::move(p));
    // Four algorithms × 30 runs of 60,000 evaluations with ~300 improvements each.
    for (const char* id : {"amfa", "fa", "pso", "ga"}) {
      figures::ConvergenceSeries s{
          figures::algorithm_label(id), figures::algorithm_color(id, 0), {}, 60000};
      for (int r = 0; r < 30; ++r) {
        std::vector<optim::TracePoint> trace;
        for (int i = 0; i < 300; ++i) {
          const auto e = static_cast<std::uint64_t>(1 + i * 200 + r);
          trace.push_back({e, 1e6 * std::exp(-0.03 * i) + 1500.0 + r});
        }
        s.runs.push_back(std::move(trace));
      }
      series.push_back(std::move(s));
    }
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// CPU seconds of the whole process (llvmpipe renders on its own threads, which the benchmark's
// CPU column does not count): on a busy machine this, not wall time, says what a figure costs.
double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

class ProcessCpu {
 public:
  explicit ProcessCpu(benchmark::State& state) : state_(state), start_(process_cpu_seconds()) {}
  ~ProcessCpu() {
    state_.counters["process_cpu_ms"] = benchmark::Counter(
        1e3 * (process_cpu_seconds() - start_) /
        static_cast<double>(std::max<benchmark::IterationCount>(state_.iterations(), 1)));
  }

 private:
  benchmark::State& state_;
  double start_;
};

std::size_t render_and_encode(const render::Canvas& canvas) {
  return render::encode_png(fixture().renderer.render(canvas)).size();
}

void BM_Terrain3d(benchmark::State& state) {
  Fixture& f = fixture();
  ProcessCpu cpu(state);
  figures::FigureSpec o = f.spec;
  o.surface_nodes = static_cast<int>(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(
        render_and_encode(figures::terrain3d_figure(f.terrain, f.data, o).canvas));
}
BENCHMARK(BM_Terrain3d)->Arg(256)->Arg(512)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PlanView(benchmark::State& state) {
  Fixture& f = fixture();
  ProcessCpu cpu(state);
  for (auto _ : state)
    benchmark::DoNotOptimize(
        render_and_encode(figures::plan_view_figure(f.terrain, f.data, f.spec).canvas));
}
BENCHMARK(BM_PlanView)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DepthProfile(benchmark::State& state) {
  Fixture& f = fixture();
  ProcessCpu cpu(state);
  const figures::FigureSpec o = f.spec.sized(1600, 600);
  for (auto _ : state)
    benchmark::DoNotOptimize(
        render_and_encode(figures::profile_figure(f.terrain, f.data, o).canvas));
}
BENCHMARK(BM_DepthProfile)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Convergence(benchmark::State& state) {
  Fixture& f = fixture();
  ProcessCpu cpu(state);
  const figures::ConvergenceContent c{.title = "convergence"};
  const figures::FigureSpec o = f.spec.sized(1600, 900);
  for (auto _ : state)
    benchmark::DoNotOptimize(render_and_encode(figures::convergence_figure(f.series, c, o).canvas));
}
BENCHMARK(BM_Convergence)->Unit(benchmark::kMillisecond)->UseRealTime();

// What `auvplan plan` adds for its figures (file writes aside).
void BM_FourPlanFigures(benchmark::State& state) {
  Fixture& f = fixture();
  ProcessCpu cpu(state);
  const figures::FigureSpec po = f.spec.sized(1600, 600);
  const figures::FigureSpec co = f.spec.sized(1600, 900);
  for (auto _ : state) {
    std::size_t bytes =
        render_and_encode(figures::terrain3d_figure(f.terrain, f.data, f.spec).canvas);
    bytes += render_and_encode(figures::plan_view_figure(f.terrain, f.data, f.spec).canvas);
    bytes += render_and_encode(figures::profile_figure(f.terrain, f.data, po).canvas);
    bytes += render_and_encode(figures::convergence_figure({f.series.front()}, {}, co).canvas);
    benchmark::DoNotOptimize(bytes);
  }
}
BENCHMARK(BM_FourPlanFigures)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
