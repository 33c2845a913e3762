// SPDX-License-Identifier: MIT
// End-to-end tests of `auvplan render`: re-rendering plan and benchmark folders, bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_cli.h"

namespace auvplan::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

std::vector<std::string> pngs(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".png") out.push_back(e.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void remove_pngs(const fs::path& dir) {
  for (const std::string& name : pngs(dir)) fs::remove(dir / name);
}

// Width and height from a PNG's IHDR chunk (big-endian at bytes 16–23).
std::pair<int, int> png_size(const fs::path& p) {
  const std::string b = slurp(p);
  if (b.size() < 24) return {0, 0};
  auto be = [&](std::size_t o) {
    return (static_cast<unsigned char>(b[o]) << 24) | (static_cast<unsigned char>(b[o + 1]) << 16) |
           (static_cast<unsigned char>(b[o + 2]) << 8) | static_cast<unsigned char>(b[o + 3]);
  };
  return {static_cast<int>(be(16)), static_cast<int>(be(20))};
}

// One small plan shared by the tests of this file (tiny-ridge: a couple of seconds).
const fs::path& plan_dir() {
  static const fs::path dir = [] {
    const fs::path d = fs::path(make_temp_dir("render-plan")) / "plan";
    const CliResult r = run_auvplan({"plan", "scenarios/tiny-ridge.yaml", "-o", d.string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return d;
  }();
  return dir;
}

TEST(RenderCommand, RerendersEveryPlanFigure) {
  const fs::path& dir = plan_dir();
  remove_pngs(dir);
  const CliResult r = run_auvplan({"render", dir.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(pngs(dir), ElementsAre("convergence.png", "depth_profile.png", "plan_view.png",
                                     "terrain3d.png"));
  EXPECT_THAT(r.out, HasSubstr((dir / "terrain3d.png").string()));
  // tiny-ridge asks for 640 × 480; the 3D view fits its canvas to the region's aspect (never taller
  // than asked), the profile is half as tall, the convergence plot 3/4.
  const auto [w3d, h3d] = png_size(dir / "terrain3d.png");
  EXPECT_EQ(w3d, 640);
  EXPECT_LE(h3d, 480);
  EXPECT_GE(h3d, 240);
  EXPECT_EQ(png_size(dir / "depth_profile.png"), std::make_pair(640, 240));
  EXPECT_EQ(png_size(dir / "convergence.png"), std::make_pair(640, 360));

  // Deterministic: the same folder renders to the same bytes.
  const std::string first = slurp(dir / "terrain3d.png");
  ASSERT_EQ(run_auvplan({"render", dir.string(), "--only", "terrain3d"}).exit_code, 0);
  EXPECT_EQ(slurp(dir / "terrain3d.png"), first);
}

TEST(RenderCommand, OnlyAndSize) {
  const fs::path& dir = plan_dir();
  remove_pngs(dir);
  const CliResult r = run_auvplan({"render", dir.string(), "--only", "plan_view,depth_profile",
                                   "--width", "320", "--height", "300"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(pngs(dir), ElementsAre("depth_profile.png", "plan_view.png"));
  const auto [w, h] = png_size(dir / "plan_view.png");  // the map's aspect, never taller than asked
  EXPECT_EQ(w, 320);
  EXPECT_LE(h, 300);
  EXPECT_GE(h, 150);
  EXPECT_EQ(png_size(dir / "depth_profile.png"), std::make_pair(320, 240));  // H/2, at least 240
}

TEST(RenderCommand, TimingFiguresOnlyWithTheFlag) {
  const fs::path& dir = plan_dir();
  remove_pngs(dir);
  CliResult r = run_auvplan({"render", dir.string(), "--timing-figures"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(pngs(dir), ElementsAre("convergence.png", "depth_profile.png", "length_time.png",
                                     "plan_view.png", "terrain3d.png"));
  EXPECT_THAT(r.out, HasSubstr((dir / "length_time.png").string()));
  EXPECT_EQ(png_size(dir / "length_time.png"), std::make_pair(640, 360));
  // Without the flag it is neither written nor replaced; named in --only it is written alone.
  fs::remove(dir / "length_time.png");
  ASSERT_EQ(run_auvplan({"render", dir.string()}).exit_code, 0);
  EXPECT_FALSE(fs::exists(dir / "length_time.png"));
  remove_pngs(dir);
  r = run_auvplan({"render", dir.string(), "--only", "length_time"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(pngs(dir), ElementsAre("length_time.png"));
  EXPECT_THAT(run_auvplan({"render", "--help"}).out, HasSubstr("--timing-figures"));
}

TEST(RenderCommand, BadOptionsExitTwoAndWriteNothing) {
  const fs::path& dir = plan_dir();
  remove_pngs(dir);
  CliResult r = run_auvplan({"render", dir.string(), "--only", "terrain"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err,
              HasSubstr("--only: unknown value 'terrain' (expected one of: terrain3d, plan_view, "
                        "depth_profile, convergence, length_time)"));
  r = run_auvplan({"render", dir.string(), "--width", "8"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--width: expected an integer in [16, 16384], got 8"));
  r = run_auvplan({"render"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(pngs(dir).empty());
}

TEST(RenderCommand, BadFoldersExitTwoAndWriteNothing) {
  const fs::path tmp = make_temp_dir("render-bad");
  CliResult r = run_auvplan({"render", (tmp / "missing").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("missing: error: not a folder"));
  r = run_auvplan({"render", tmp.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("error: not a result folder"));

  // A damaged result.json.
  const fs::path broken = tmp / "broken";
  fs::create_directories(broken);
  write(broken / "result.json", "{\"format\": \"auvplan.plan\"");
  r = run_auvplan({"render", broken.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("result.json: error:"));
  EXPECT_TRUE(pngs(broken).empty());

  // A damaged traces.csv.
  const fs::path bench = tmp / "bench";
  fs::create_directories(bench);
  write(bench / "traces.csv",
        "algorithm,function,range,run,evaluations,best\namfa,sphere,small,0,100,1\namfa,sphere\n");
  r = run_auvplan({"render", bench.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("traces.csv:3: error: expected 6 fields, got 2"));
  EXPECT_TRUE(pngs(bench).empty());
  fs::remove_all(tmp);
}

TEST(RenderCommand, BenchFolderGetsOneFigurePerFunctionAndRange) {
  const fs::path dir = fs::path(make_temp_dir("render-bench"));
  write(dir / "traces.csv",
        "algorithm,function,range,run,evaluations,best\n"
        "amfa,rastrigin,small,0,600,120\namfa,rastrigin,small,0,1200,3.5\n"
        "ga,rastrigin,small,0,600,200\nga,rastrigin,small,0,1200,80\n"
        "amfa,zakharov,wide,0,600,1e5\namfa,zakharov,wide,0,1200,0\n");
  const CliResult r = run_auvplan({"render", dir.string(), "--width", "480", "--height", "320"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(pngs(dir), ElementsAre("fig07_rastrigin_small.png", "fig16_zakharov_wide.png"));
  EXPECT_EQ(png_size(dir / "fig07_rastrigin_small.png"), std::make_pair(480, 320));
  const CliResult bad = run_auvplan({"render", dir.string(), "--only", "fig07_rastrigin_wide"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("--only: unknown value 'fig07_rastrigin_wide'"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace auvplan::testing
