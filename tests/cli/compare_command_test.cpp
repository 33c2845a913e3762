// SPDX-License-Identifier: MIT
// End-to-end tests of `auvplan compare` on the fixtures in tests/data/compare/ (small renders:
// tiny/plot.png with a path, a marker and a label; tiny/bars.png; tiny/result.json; variants with a
// moved marker, a missing label, and ±2 levels of noise plus three stray pixels).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "run_cli.h"

namespace auvplan::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const fs::path kData = fs::path(AUVPLAN_SOURCE_DIR) / "tests" / "data" / "compare";

void spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// Fresh copies of the golden fixture as GOLDEN and NEW (tests change and bless copies only).
class CompareCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = make_temp_dir("compare");
    fs::copy(kData / "golden", golden(), fs::copy_options::recursive);
    fs::copy(kData / "golden", fresh(), fs::copy_options::recursive);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(root_);
  }
  fs::path golden() const { return fs::path(root_) / "golden"; }
  fs::path fresh() const { return fs::path(root_) / "new"; }
  void use_variant(const std::string& variant, const std::string& as) {
    fs::copy_file(kData / "variants" / variant, fresh() / as, fs::copy_options::overwrite_existing);
  }
  CliResult compare(std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"compare", golden().string(), fresh().string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_auvplan(args);
  }

  std::string root_;
};

TEST_F(CompareCommand, IdenticalFoldersPass) {
  const CliResult r = compare();
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("pass     tiny/plot.png"));
  EXPECT_THAT(r.out, HasSubstr("pass     tiny/result.json"));
  EXPECT_THAT(r.out, HasSubstr("compare: 2 figures (2 pass, 0 fail, 0 missing, "
                               "0 extra), 1 result files (1 pass"));
  EXPECT_TRUE(fs::is_regular_file(fresh() / "compare" / "index.html"));
  EXPECT_TRUE(fs::is_regular_file(fresh() / "compare" / "compare.json"));
  EXPECT_FALSE(fs::exists(fresh() / "compare" / "diff"));
  // Running again: the compare folder inside NEW is output, not new figures.
  const CliResult again = compare();
  EXPECT_EQ(again.exit_code, 0) << again.out;
  EXPECT_THAT(again.out, Not(HasSubstr("EXTRA")));
}

TEST_F(CompareCommand, TrivialNoisePasses) {
  use_variant("plot-noisy.png", "tiny/plot.png");
  const CliResult r = compare();
  EXPECT_EQ(r.exit_code, 0) << r.out;
}

TEST_F(CompareCommand, MovedMarkerFailsWithDiffImageAndPage) {
  use_variant("plot-moved.png", "tiny/plot.png");
  const fs::path out = fs::path(root_) / "report";
  const CliResult r = compare({"-o", out.string()});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("FAIL     tiny/plot.png"));
  EXPECT_THAT(r.out, HasSubstr("a cluster of"));
  EXPECT_THAT(r.out, HasSubstr("report: " + (out / "index.html").string()));
  EXPECT_TRUE(fs::is_regular_file(out / "diff" / "tiny" / "plot.diff.png"));
  const std::string html = slurp(out / "index.html");
  EXPECT_THAT(html, HasSubstr("<!DOCTYPE html>"));
  EXPECT_THAT(html, HasSubstr("</html>"));
  const std::regex src(R"re(<img src="([^"]+)")re");
  int images = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), src); it != std::sregex_iterator();
       ++it) {
    ++images;
    EXPECT_TRUE(fs::is_regular_file(out / std::string((*it)[1]))) << (*it)[1];
  }
  EXPECT_EQ(images, 3) << "golden | new | diff";
  EXPECT_THAT(slurp(out / "compare.json"), HasSubstr(R"("status": "fail")"));
}

TEST_F(CompareCommand, MissingLabelFails) {
  use_variant("plot-unlabelled.png", "tiny/plot.png");
  const CliResult r = compare();
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("FAIL     tiny/plot.png"));
}

TEST_F(CompareCommand, MissingAndExtraFiguresFail) {
  fs::rename(fresh() / "tiny" / "bars.png", fresh() / "tiny" / "bars2.png");
  const CliResult r = compare();
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("MISSING  tiny/bars.png"));
  EXPECT_THAT(r.out, HasSubstr("EXTRA    tiny/bars2.png"));
}

TEST_F(CompareCommand, ChangedNumbersFailAndIgnoredKeysDoNot) {
  const std::string json = slurp(fresh() / "tiny" / "result.json");
  spit(fresh() / "tiny" / "result.json",
       replaced(replaced(json, R"("total_seconds": 0.125)", R"("total_seconds": 7.5)"),
                R"("git_commit": "1111111")", R"("git_commit": "2222222")"));
  EXPECT_EQ(compare().exit_code, 0) << "timing and commit are ignored";

  spit(fresh() / "tiny" / "result.json",
       replaced(json, R"("best_cost": 2593.125)", R"("best_cost": 2601.75)"));
  const CliResult r = compare();
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("FAIL     tiny/result.json"));
  EXPECT_THAT(r.out, HasSubstr("summary[0].best_cost: 2593.125 -> 2601.75"));
  EXPECT_EQ(compare({"--rel-tol", "0.01"}).exit_code, 0);
  EXPECT_EQ(compare({"--ignore", "best_cost"}).exit_code, 0);
}

TEST_F(CompareCommand, TolerancesAreOptions) {
  use_variant("plot-moved.png", "tiny/plot.png");
  EXPECT_EQ(compare({"--max-cluster", "100000", "--max-share", "1", "--min-ssim", "-1",
                     "--max-mean", "255"})
                .exit_code,
            0);
  use_variant("plot-noisy.png", "tiny/plot.png");
  EXPECT_EQ(compare({"--max-diff", "3"}).exit_code, 1) << "the stray pixels differ by more than 3";
  EXPECT_EQ(compare({"--pixel-threshold", "0", "--max-share", "0.01"}).exit_code, 1);
}

TEST_F(CompareCommand, BadInputExitsTwoAndWritesNothing) {
  CliResult r = run_auvplan({"compare", golden().string(), (fs::path(root_) / "nope").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("nope: error: new folder does not exist"));

  r = run_auvplan({"compare", golden().string(), golden().string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("golden and new are the same folder"));

  use_variant("not-a-png.png", "tiny/plot.png");
  r = compare();
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("plot.png: error:"));
  EXPECT_FALSE(fs::exists(fresh() / "compare")) << "no partial output";

  r = compare({"--max-share", "2"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--max-share: expected a number in [0, 1], got 2"));
  r = run_auvplan({"compare", golden().string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("missing argument"));
  EXPECT_EQ(compare({"-o", golden().string()}).exit_code, 2);
}

TEST_F(CompareCommand, UpdateBlessesOnlyWhatIsNamedAndSaysSo) {
  use_variant("plot-moved.png", "tiny/plot.png");
  fs::copy_file(kData / "variants" / "plot-unlabelled.png", fresh() / "tiny" / "bars.png",
                fs::copy_options::overwrite_existing);
  const std::string before = slurp(golden() / "tiny" / "bars.png");

  CliResult r = compare({"--update=nothing.png"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err,
              HasSubstr("--update: 'nothing.png' matches no compared figure or result file"));
  EXPECT_FALSE(fs::exists(fresh() / "compare"));

  r = compare({"--update", "tiny/plot.png"});
  EXPECT_EQ(r.exit_code, 1) << "bars.png still regresses\n" << r.out;
  EXPECT_THAT(r.out, HasSubstr("updated: " + (golden() / "tiny" / "plot.png").string()));
  EXPECT_THAT(r.out, Not(HasSubstr("updated: " + (golden() / "tiny" / "bars.png").string())));
  EXPECT_EQ(slurp(golden() / "tiny" / "plot.png"), slurp(fresh() / "tiny" / "plot.png"));
  EXPECT_EQ(slurp(golden() / "tiny" / "bars.png"), before);

  r = compare({"--update"});
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("updated: " + (golden() / "tiny" / "bars.png").string()));
  EXPECT_EQ(compare().exit_code, 0);
}

TEST_F(CompareCommand, Help) {
  const CliResult r = run_auvplan({"compare", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.out, HasSubstr("usage: auvplan compare GOLDEN_DIR NEW_DIR"));
  EXPECT_THAT(r.out, HasSubstr("--min-ssim"));
}

// The CI visual regression: every scenario of tests/golden/scenarios.txt is planned and rendered
// by the real binary exactly as scripts/nightly.sh does, then compared with its golden folder.
// Bless intended changes with scripts/nightly.sh -- --update (docs/nightly.md).
TEST(GoldenScenarios, RenderedFiguresAndResultsMatchTheGoldens) {
  const fs::path golden = fs::path(AUVPLAN_SOURCE_DIR) / "tests" / "golden";
  std::ifstream manifest(golden / "scenarios.txt");
  ASSERT_TRUE(manifest) << "no tests/golden/scenarios.txt";
  const std::string root = make_temp_dir("golden");
  int scenarios = 0;
  for (std::string line; std::getline(manifest, line);) {
    std::istringstream words(line);
    std::string name, scenario;
    if (!(words >> name) || name[0] == '#' || !(words >> scenario)) continue;
    ++scenarios;
    const std::string dir = (fs::path(root) / name).string();
    std::vector<std::string> plan = {"plan", scenario, "-o", dir};
    std::vector<std::string> render = {"render", dir};
    bool after_separator = false;
    for (std::string w; words >> w;) {
      if (w == "--") {
        after_separator = true;
        continue;
      }
      (after_separator ? render : plan).push_back(w);
    }
    const CliResult planned = run_auvplan(plan);
    ASSERT_TRUE(planned.exit_code == 0 || planned.exit_code == 1) << name << ": " << planned.err;
    if (after_separator) {
      const CliResult rendered = run_auvplan(render);
      ASSERT_EQ(rendered.exit_code, 0) << name << ": " << rendered.err;
    }
    const CliResult compared = run_auvplan({"compare", (golden / name).string(), dir, "-o",
                                            (fs::path(root) / ("compare-" + name)).string()});
    EXPECT_EQ(compared.exit_code, 0)
        << name << " drifted from tests/golden/" << name << " (page in " << root << "/compare-"
        << name << "/index.html):\n"
        << compared.out << compared.err;
  }
  EXPECT_GE(scenarios, 1);
  if (!HasFailure()) fs::remove_all(root);
}

// The help's example names a figure the golden folders really have.
TEST(CompareHelp, ExampleNamesARealGoldenFigure) {
  const auto r = run_auvplan({"compare", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  const std::string example = "--update=tiny-ridge/terrain3d.png";
  EXPECT_NE(r.out.find(example), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::is_regular_file(std::string(AUVPLAN_SOURCE_DIR) +
                                               "/tests/golden/tiny-ridge/terrain3d.png"));
}

}  // namespace
}  // namespace auvplan::testing
