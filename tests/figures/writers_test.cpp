// SPDX-License-Identifier: MIT
// Figure files: names, provenance chunks, nothing written for bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "figures/writers.h"
#include "render/image.h"
#include "test_util.h"

namespace auvplan::figures {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& tag) {
  const fs::path dir = fs::path(AUVPLAN_BINARY_DIR) / "figure_test_output" / tag;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> pngs_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".png") out.push_back(e.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string text_chunk(const fs::path& png, const std::string& key) {
  const std::string bytes = read_file(png);
  const auto chunks = render::read_png_text(
      {reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()}, png.string());
  for (const auto& [k, v] : chunks) {
    if (k == key) return v;
  }
  return "<missing>";
}

const char* const kTraces =
    "algorithm,function,range,run,evaluations,best\n"
    "amfa,sphere,small,0,100,50\n"
    "amfa,sphere,small,0,200,0.5\n"
    "amfa,sphere,small,1,100,40\n"
    "amfa,sphere,small,1,200,0\n"
    "pso,sphere,small,0,100,80\n"
    "pso,sphere,small,0,200,8\n"
    "amfa,ackley,wide,0,100,20\n"
    "amfa,ackley,wide,0,200,3\n";

TEST(FigureNames, PaperOrder) {
  const auto& names = bench_figure_names();
  ASSERT_EQ(names.size(), 12u);
  EXPECT_EQ(names.front(), "fig05_sphere_small");
  EXPECT_EQ(names[4], "fig09_ackley_small");
  EXPECT_EQ(names[6], "fig11_sphere_wide");
  EXPECT_EQ(names.back(), "fig16_zakharov_wide");
  EXPECT_THAT(plan_figure_names(),
              ::testing::ElementsAre("terrain3d", "plan_view", "depth_profile", "convergence"));
}

TEST(BenchTraces, GroupsByFunctionRangeAlgorithmAndRun) {
  const fs::path dir = fresh_dir("traces");
  write_file_atomically(dir / "traces.csv", std::string(kTraces));
  const auto sets = load_bench_traces(dir / "traces.csv");
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].function, "sphere");  // small ranges first, then the paper's function order
  EXPECT_EQ(sets[1].function, "ackley");
  EXPECT_EQ(sets[1].range, "wide");
  ASSERT_EQ(sets[0].series.size(), 2u);
  EXPECT_EQ(sets[0].series[0].label, "AMFA");
  EXPECT_EQ(sets[0].series[1].label, "PSO");
  ASSERT_EQ(sets[0].series[0].runs.size(), 2u);
  EXPECT_EQ(sets[0].series[0].runs[1].back().best, 0.0);
  EXPECT_EQ(sets[0].series[0].end_evaluations, 200u);
}

TEST(BenchTraces, BadFilesNameTheLine) {
  const fs::path dir = fresh_dir("bad_traces");
  const fs::path f = dir / "traces.csv";
  auto message = [&](const std::string& text) {
    write_file_atomically(f, text);
    try {
      load_bench_traces(f);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("algo,function\n"),
            f.string() +
                ":1: error: expected the header 'algorithm,function,range,run,evaluations,best', "
                "got 'algo,function'");
  EXPECT_EQ(message("algorithm,function,range,run,evaluations,best\namfa,sphere,small,0,100\n"),
            f.string() + ":2: error: expected 6 fields, got 5");
  EXPECT_EQ(message("algorithm,function,range,run,evaluations,best\namfa,spheer,small,0,100,1\n"),
            f.string() + ":2: error: function: unknown value 'spheer'");
  EXPECT_EQ(message("algorithm,function,range,run,evaluations,best\namfa,sphere,small,0,100,x\n"),
            f.string() + ":2: error: best: expected a number, got 'x'");
  EXPECT_EQ(
      message("algorithm,function,range,run,evaluations,best\namfa,sphere,small,0,200,1\namfa,"
              "sphere,small,0,100,1\n"),
      f.string() + ":3: error: evaluations: expected >= 200 (rows of a run in order), got 100");
}

TEST(BenchFigures, WritesOnePngPerFunctionAndRangeWithProvenance) {
  const fs::path dir = fresh_dir("bench");
  write_file_atomically(dir / "traces.csv", std::string(kTraces));
  write_file_atomically(
      dir / "summary.json",
      std::string(R"({"version": "9.9.9", "commit": "abc1234", "settings": {"dimension": 30,
                        "runs": 2, "seed": 77, "population": 40},
                        "algorithms": [{"label": "amfa", "name": "AMFA", "options": {"population": 40, "beta0": 1.0}}]})"));
  FigureWriteOptions o;
  const FigureSpec spec = bench_figure_spec({.width_px = 400, .height_px = 300});
  const auto names = write_bench_figures(dir, spec, o, &testing::renderer());
  EXPECT_THAT(names, ::testing::ElementsAre("fig05_sphere_small.png", "fig15_ackley_wide.png"));
  EXPECT_THAT(pngs_in(dir),
              ::testing::ElementsAre("fig05_sphere_small.png", "fig15_ackley_wide.png"));
  const fs::path png = dir / "fig05_sphere_small.png";
  EXPECT_EQ(text_chunk(png, "auvplan:seed"), "77");
  EXPECT_EQ(text_chunk(png, "auvplan:result_version"), "9.9.9");
  EXPECT_EQ(text_chunk(png, "auvplan:result_commit"), "abc1234");
  EXPECT_EQ(text_chunk(png, "auvplan:function"), "sphere");
  EXPECT_EQ(text_chunk(png, "auvplan:params:amfa"), R"({"beta0":1.0,"population":40})");
  EXPECT_THAT(text_chunk(png, "Software"), ::testing::StartsWith("auvplan "));
  const render::Image img = render::read_png(png);
  EXPECT_EQ(img.width(), 400);
  EXPECT_EQ(img.height(), 300);

  // Same input, same bytes.
  const std::string first = read_file(png);
  write_bench_figures(dir, spec, o, &testing::renderer());
  EXPECT_EQ(read_file(png), first);

  o.only = {"fig15_ackley_wide"};
  fs::remove(dir / "fig15_ackley_wide.png");
  fs::remove(png);
  EXPECT_THAT(write_bench_figures(dir, spec, o, &testing::renderer()),
              ::testing::ElementsAre("fig15_ackley_wide.png"));
  EXPECT_FALSE(fs::exists(png));
  o.only = {"fig99"};
  EXPECT_THROW(write_bench_figures(dir, spec, o, &testing::renderer()), std::invalid_argument);
}

TEST(BenchFigures, BadTracesWriteNothing) {
  const fs::path dir = fresh_dir("bench_bad");
  write_file_atomically(dir / "traces.csv",
                        std::string("algorithm,function,range,run,evaluations,best\n"
                                    "amfa,sphere,small,0,100,1\namfa,sphere,small,0,200,oops\n"));
  EXPECT_THROW(write_bench_figures(dir, bench_figure_spec(), {}, &testing::renderer()), InputError);
  EXPECT_TRUE(pngs_in(dir).empty());
}

// A hand-made plan record over the seamount of the render tests: two algorithms, PSO's run best.
results::PlanRecord seamount_record(const terrain::Terrain& t) {
  results::PlanRecord rec;
  rec.provenance.scenario_name = "seamount";
  rec.provenance.scenario_sha256 = std::string(64, 'a');
  rec.provenance.tool_version = "1.2.3";
  rec.provenance.git_commit = "feedbee";
  rec.request.algorithms = {"amfa", "pso"};
  rec.request.seed = 5;
  rec.request.max_evaluations = 300;
  rec.request.path.vehicle.min_clearance_m = 40.0;
  const terrain::Rect r = t.region();
  const LocalPoint a{r.x_min + 2000.0, r.y_min + 3000.0, -400.0};
  const LocalPoint b{r.x_max - 2000.0, r.y_max - 3000.0, -450.0};
  rec.result.status = planning::PlanStatus::kFeasible;
  rec.result.start.local = a;
  rec.result.goal.local = b;
  rec.result.horizontal_compression = 1.0;
  for (const char* alg : {"amfa", "pso"}) {
    planning::RunPlan run;
    run.algorithm = alg;
    run.path = testing::straight_path(a, b, 6);
    run.path[3].z -= std::string(alg) == "amfa" ? 100.0 : -50.0;
    run.trace = {{1, 5000.0}, {100, 3000.0}, {250, 2000.0}};
    run.evaluations = 300;
    rec.result.runs.push_back(run);
    planning::AlgorithmSummary s;
    s.algorithm = alg;
    s.runs = 1;
    rec.result.summaries.push_back(s);
  }
  rec.result.best = 1;
  return rec;
}

TEST(PlanFigures, ConvergenceLeavesOutOmplPlanners) {
  const auto t = testing::flat_terrain(1500.0);
  results::PlanRecord rec = seamount_record(t);
  rec.request.algorithms = {"amfa", "ompl-rrtstar"};
  rec.result.runs[1].algorithm = "ompl-rrtstar";
  rec.result.runs[1].trace = {{1, 4000.0}, {480000, 2500.0}};  // states checked, not evaluations
  const auto series = plan_convergence_series(rec);
  ASSERT_EQ(series.size(), 1u);
  EXPECT_EQ(series[0].label, "AMFA");
  // The plan view still shows the OMPL path, under the report's name for it, in the colour of
  // its place in the request (the same as in the timing figure).
  const PathFigureData d = plan_figure_data(rec);
  ASSERT_EQ(d.paths.size(), 2u);
  EXPECT_EQ(d.paths[0].label, "OMPL RRT*");
  EXPECT_EQ(d.paths[0].color, algorithm_color("ompl-rrtstar", 1));
}

TEST(PlanFigures, TimingFiguresOnlyWhenAskedFor) {
  EXPECT_THAT(timing_figure_names(), ::testing::ElementsAre("length_time"));
  for (const std::string& n : timing_figure_names()) {
    EXPECT_EQ(std::count(plan_figure_names().begin(), plan_figure_names().end(), n), 0) << n;
  }
  const auto t = testing::make_terrain([](double x, double y) {
    return -1500.0 + 900.0 * std::exp(-(x * x + y * y) / (2.0 * 3000.0 * 3000.0));
  });
  results::PlanRecord rec = seamount_record(t);
  rec.result.runs[0].seconds = 0.25;
  rec.result.runs[1].seconds = 0.0004;
  const FigureSpec settings = FigureSpec{}.sized(400, 300);
  const fs::path dir = fresh_dir("plan_timing");
  FigureWriteOptions o;
  o.timing_figures = true;
  EXPECT_THAT(write_plan_figures(dir, rec, t, settings, o, &testing::renderer()),
              ::testing::ElementsAre("terrain3d.png", "plan_view.png", "depth_profile.png",
                                     "convergence.png", "length_time.png"));
  EXPECT_EQ(render::read_png(dir / "length_time.png").height(), 225);
  EXPECT_EQ(text_chunk(dir / "length_time.png", "auvplan:seed"), "5");
  // Named in `only`, it is written without the flag; with the flag and another name, it is not.
  o = {};
  o.only = {"length_time"};
  EXPECT_THAT(write_plan_figures(dir, rec, t, settings, o, &testing::renderer()),
              ::testing::ElementsAre("length_time.png"));
  o.timing_figures = true;
  o.only = {"convergence"};
  EXPECT_THAT(write_plan_figures(dir, rec, t, settings, o, &testing::renderer()),
              ::testing::ElementsAre("convergence.png"));
}

TEST(PlanFigures, PrimaryIsTheBestRunAndAllFourAreWritten) {
  const auto t = testing::make_terrain([](double x, double y) {
    return -1500.0 + 900.0 * std::exp(-(x * x + y * y) / (2.0 * 3000.0 * 3000.0));
  });
  const results::PlanRecord rec = seamount_record(t);
  const PathFigureData d = plan_figure_data(rec);
  ASSERT_EQ(d.paths.size(), 2u);
  EXPECT_EQ(d.paths[0].label, "PSO");
  EXPECT_EQ(d.paths[1].label, "AMFA");
  EXPECT_EQ(d.min_clearance_m, 40.0);

  const fs::path dir = fresh_dir("plan");
  const FigureSpec settings = FigureSpec{}.sized(400, 300);
  const auto names = write_plan_figures(dir, rec, t, settings, {}, &testing::renderer());
  EXPECT_THAT(names, ::testing::ElementsAre("terrain3d.png", "plan_view.png", "depth_profile.png",
                                            "convergence.png"));
  EXPECT_EQ(render::read_png(dir / "depth_profile.png").height(), 240);  // H/2 = 150 is too flat
  EXPECT_EQ(render::read_png(dir / "convergence.png").height(), 225);
  EXPECT_EQ(text_chunk(dir / "terrain3d.png", "auvplan:scenario_sha256"), std::string(64, 'a'));
  EXPECT_EQ(text_chunk(dir / "terrain3d.png", "auvplan:algorithms"), "amfa,pso");
  EXPECT_EQ(text_chunk(dir / "plan_view.png", "auvplan:seed"), "5");
  EXPECT_EQ(text_chunk(dir / "convergence.png", "auvplan:result_commit"), "feedbee");
  // Each algorithm's parameters, as result.json records them, in every figure.
  const std::string amfa = text_chunk(dir / "plan_view.png", "auvplan:params:amfa");
  EXPECT_THAT(amfa, ::testing::HasSubstr("\"beta0\":1.0"));
  EXPECT_THAT(amfa, ::testing::HasSubstr("\"population\":"));
  EXPECT_THAT(text_chunk(dir / "terrain3d.png", "auvplan:params:pso"),
              ::testing::HasSubstr("\"inertia\":"));
  // The wall-clock figure is not written unless asked for.
  EXPECT_FALSE(fs::exists(dir / "length_time.png"));

  // No runs (invalid start): only the two map figures.
  results::PlanRecord invalid = rec;
  invalid.result.runs.clear();
  invalid.result.best.reset();
  const fs::path dir2 = fresh_dir("plan_invalid");
  EXPECT_THAT(write_plan_figures(dir2, invalid, t, settings, {}, &testing::renderer()),
              ::testing::ElementsAre("terrain3d.png", "plan_view.png"));
  FigureWriteOptions bad;
  bad.only = {"terrain"};
  EXPECT_THROW(write_plan_figures(dir2, rec, t, settings, bad, &testing::renderer()),
               std::invalid_argument);
  EXPECT_THROW(write_plan_figures(dir2, rec, t, settings.sized(8, 300), {}, &testing::renderer()),
               std::invalid_argument);
}

TEST(FigureSpec, ResolvedOnceFromRenderSettingsFlagsAndBathymetry) {
  scenario::RenderSettings render;
  render.width_px = 800;
  render.height_px = 600;
  render.camera = {.azimuth_deg = 135.0, .elevation_deg = 50.0, .distance = 3.0};
  render.vertical_exaggeration = 12.0;
  render.colormap = "haxby";
  render.contour_interval_m = 250.0;
  render.show_contours = false;
  const FigureSpec spec = plan_figure_spec(render, terrain::Etopo5Source{});
  EXPECT_EQ(spec.width_px, 800);
  EXPECT_EQ(spec.height_px, 600);
  EXPECT_EQ(spec.camera.azimuth_deg, 135.0);
  EXPECT_EQ(spec.camera.elevation_deg, 50.0);
  EXPECT_EQ(spec.camera.distance, 3.0);
  EXPECT_EQ(spec.vertical_exaggeration, 12.0);
  EXPECT_EQ(spec.colormap, "haxby");
  EXPECT_EQ(spec.contour_interval_m, 250.0);
  EXPECT_FALSE(spec.show_contours);
  EXPECT_EQ(spec.credit, "Bathymetry: ETOPO5 (NOAA NGDC 1988)");
  // Flags override the size only where set.
  const FigureSpec wide =
      plan_figure_spec(render, terrain::SyntheticSource{.seed = 9}, {.width_px = 400});
  EXPECT_EQ(wide.width_px, 400);
  EXPECT_EQ(wide.height_px, 600);
  EXPECT_EQ(wide.credit, "Synthetic seabed (seed 9)");
  EXPECT_EQ(bench_figure_spec().width_px, 1200);
  EXPECT_EQ(bench_figure_spec().height_px, 800);
  EXPECT_EQ(bench_figure_spec({.height_px = 500}).height_px, 500);
  EXPECT_THROW(plan_figure_spec(render, terrain::Etopo5Source{}, {.width_px = 8}),
               std::invalid_argument);
  EXPECT_THROW(bench_figure_spec({.height_px = 20000}), std::invalid_argument);
}

}  // namespace
}  // namespace auvplan::figures
