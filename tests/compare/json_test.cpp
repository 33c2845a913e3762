// SPDX-License-Identifier: MIT
// Numeric comparison of result files.
#include "compare/json.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace auvplan::compare {
namespace {

using ::testing::ElementsAre;
using ::testing::Field;

constexpr const char* kGolden = R"({
  "format": "auvplan.plan",
  "tool": {"name": "auvplan", "version": "0.1.0", "git_commit": "abc123"},
  "scenario": {"name": "tiny-ridge", "file": "/home/a/tiny.yaml", "sha256": "ff00"},
  "status": "ok",
  "summary": [{"algorithm": "amfa", "best_cost": 2593.125, "feasible_runs": 3, "seed": 18446744073709551615}],
  "runs": [{"cost": {"total": 10.0}, "check": {"collision_free": true}}],
  "timing": {"threads": 8, "total_seconds": 1.25, "run_seconds": [0.4, 0.5]}
})";

JsonComparison compare(const std::string& actual, const NumberTolerances& t = {}) {
  return compare_json(kGolden, actual, t);
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(CompareJson, IdenticalDocumentsPass) {
  const JsonComparison c = compare(kGolden);
  EXPECT_TRUE(c.pass());
  EXPECT_GT(c.compared, 8);
}

TEST(CompareJson, TimingsVersionsCommitsAndPathsAreIgnoredByDefault) {
  std::string changed = replaced(kGolden, R"("version": "0.1.0")", R"("version": "0.2.0")");
  changed = replaced(changed, "abc123", "def456");
  changed = replaced(changed, "/home/a/tiny.yaml", "/ci/tiny.yaml");
  changed = replaced(changed, R"("threads": 8, "total_seconds": 1.25, "run_seconds": [0.4, 0.5])",
                     R"("threads": 2, "total_seconds": 9.5, "run_seconds": [4.4])");
  const JsonComparison c = compare(changed);
  EXPECT_TRUE(c.pass()) << c.changes.front().path;
  EXPECT_EQ(c.ignored,
            4);  // tool.version, tool.git_commit, scenario.file, timing
}

TEST(CompareJson, ReportsTheKeyPathAndBothValues) {
  const JsonComparison c = compare(replaced(kGolden, "2593.125", "2601.75"));
  ASSERT_EQ(c.changes.size(), 1u);
  const ValueChange& v = c.changes[0];
  EXPECT_EQ(v.path, "summary[0].best_cost");
  EXPECT_EQ(v.kind, "changed");
  EXPECT_EQ(v.golden, "2593.125");
  EXPECT_EQ(v.actual, "2601.75");
  EXPECT_DOUBLE_EQ(v.abs_diff, 8.625);
  EXPECT_DOUBLE_EQ(v.rel_diff, 8.625 / 2601.75);
}

TEST(CompareJson, NumbersWithinTolerancePass) {
  // 2593.125 · (1 + 5e-7): inside the default rel_tol of 1e-6, outside a tighter one.
  const std::string close = replaced(kGolden, "2593.125", "2593.1262965625");
  EXPECT_TRUE(compare(close).pass());
  EXPECT_FALSE(compare(close, {.rel_tol = 1e-7, .abs_tol = 0.0}).pass());
  EXPECT_TRUE(
      compare(replaced(kGolden, "2593.125", "2593.5"), {.rel_tol = 0.0, .abs_tol = 0.5}).pass());
  EXPECT_FALSE(
      compare(replaced(kGolden, "2593.125", "2593.5"), {.rel_tol = 0.0, .abs_tol = 0.25}).pass());
}

TEST(CompareJson, IntegersAreComparedExactlyEvenBeyondDoublePrecision) {
  // 2^64 − 1 and 2^64 − 2 are the same double; a changed 64-bit seed must still be seen, and the
  // relative tolerance (1.8e13 at this size) does not apply to integers.
  const JsonComparison c =
      compare(replaced(kGolden, "18446744073709551615", "18446744073709551614"));
  ASSERT_EQ(c.changes.size(), 1u);
  EXPECT_EQ(c.changes[0].path, "summary[0].seed");
  EXPECT_EQ(c.changes[0].abs_diff, 1.0);
  // A count off by one fails under any tolerance; an integer against a float uses the tolerance.
  EXPECT_FALSE(compare(replaced(kGolden, R"("feasible_runs": 3)", R"("feasible_runs": 4)"),
                       {.rel_tol = 0.5, .abs_tol = 0.0})
                   .pass());
  EXPECT_TRUE(
      compare(replaced(kGolden, R"("feasible_runs": 3)", R"("feasible_runs": 3.0000001)")).pass());
}

TEST(CompareJson, StringsBooleansTypesMissingAndExtraKeys) {
  std::string changed = replaced(kGolden, R"("status": "ok")", R"("status": "no_feasible_path")");
  changed = replaced(changed, R"("collision_free": true)", R"("collision_free": false)");
  changed = replaced(changed, R"("feasible_runs": 3)", R"("feasible_runs": "3", "new_key": 1)");
  changed = replaced(changed, R"("sha256": "ff00")", R"("sha": "ff00")");
  const JsonComparison c = compare(changed);
  EXPECT_THAT(c.changes, ElementsAre(Field(&ValueChange::path, "scenario.sha256"),
                                     Field(&ValueChange::path, "scenario.sha"),
                                     Field(&ValueChange::path, "status"),
                                     Field(&ValueChange::path, "summary[0].feasible_runs"),
                                     Field(&ValueChange::path, "summary[0].new_key"),
                                     Field(&ValueChange::path, "runs[0].check.collision_free")));
  EXPECT_THAT(
      c.changes,
      ElementsAre(Field(&ValueChange::kind, "missing"), Field(&ValueChange::kind, "extra"),
                  Field(&ValueChange::kind, "changed"), Field(&ValueChange::kind, "type"),
                  Field(&ValueChange::kind, "extra"), Field(&ValueChange::kind, "changed")));
  EXPECT_EQ(c.changes[2].golden, R"("ok")");
  EXPECT_EQ(c.changes[2].actual, R"("no_feasible_path")");
}

TEST(CompareJson, ArrayLengthChangesAreReportedPerElement) {
  const JsonComparison c = compare(
      replaced(kGolden, R"("runs": [{"cost": {"total": 10.0}, "check": {"collision_free": true}}])",
               R"("runs": [{"cost": {"total": 10.0}, "check": {"collision_free": true}}, 7])"));
  ASSERT_EQ(c.changes.size(), 1u);
  EXPECT_EQ(c.changes[0].path, "runs[1]");
  EXPECT_EQ(c.changes[0].kind, "extra");
  EXPECT_EQ(c.changes[0].actual, "7");
}

TEST(CompareJson, IgnoreListIsConfigurable) {
  const std::string changed = replaced(kGolden, "2593.125", "2601.75");
  NumberTolerances t;
  t.ignore.push_back("summary[*].best_cost");
  EXPECT_TRUE(compare(changed, t).pass());
  t.ignore = {"best_cost"};
  EXPECT_TRUE(compare(changed, t).pass());
  // Without the defaults, timings and versions count.
  t.ignore.clear();
  const JsonComparison strict = compare(replaced(kGolden, "1.25", "1.5"), t);
  ASSERT_EQ(strict.changes.size(), 1u);
  EXPECT_EQ(strict.changes[0].path, "timing.total_seconds");
}

TEST(CompareJson, MalformedJsonIsBadInput) {
  EXPECT_THAT([] { compare_json("{\"a\": 1}", "{\"a\": ", {}, "g.json", "run/result.json"); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::StartsWith("run/result.json: error: not valid JSON: ")));
  EXPECT_THROW(compare_json("nope", "{}", {}, "g.json", "n.json"), InputError);
}

TEST(Glob, MatchesWholeText) {
  EXPECT_TRUE(glob_match("*seconds*", "total_seconds"));
  EXPECT_TRUE(glob_match("*seconds*", "seconds"));
  EXPECT_FALSE(glob_match("version", "format_version"));
  EXPECT_TRUE(glob_match("runs[*].seconds", "runs[12].seconds"));
  EXPECT_TRUE(glob_match("a?c", "abc"));
  EXPECT_FALSE(glob_match("a?c", "ac"));
  EXPECT_TRUE(glob_match("*", ""));
  EXPECT_TRUE(glob_match("*.png", "tiny/terrain.png"));
  EXPECT_FALSE(glob_match("*.png", "tiny/terrain.png.tmp"));
}

TEST(Glob, KeyNamesAndKeyPaths) {
  const std::vector<std::string> p = {"timing", "tool.version"};
  EXPECT_TRUE(key_ignored("timing", "timing", p));
  EXPECT_TRUE(key_ignored("bench.timing", "timing", p));
  EXPECT_TRUE(key_ignored("tool.version", "version", p));
  EXPECT_FALSE(key_ignored("request.version", "version", p));
}

TEST(Tolerances, NumberTolerancesValidate) {
  EXPECT_THAT([] { NumberTolerances{.rel_tol = -1.0}.validate(); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::StrEq("compare.rel_tol must be >= 0, got -1")));
}

}  // namespace
}  // namespace auvplan::compare
