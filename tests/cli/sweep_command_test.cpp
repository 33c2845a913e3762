// SPDX-License-Identifier: MIT
// End-to-end tests of `auvplan sweep`, `auvplan merge` and `auvplan report --suite` on the tiny
// scenario with a few hundred evaluations per run.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "run_cli.h"

namespace auvplan::testing {
namespace {

namespace fs = std::filesystem;

TEST(SweepCommand, ShardsMergeAndReport) {
  const fs::path dir = make_temp_dir("sweep-cli");
  const std::vector<std::string> common = {"scenarios/tiny-ridge.yaml",
                                           "--algorithms",
                                           "amfa,ga",
                                           "--runs",
                                           "2",
                                           "--evaluations",
                                           "400"};
  auto sweep = [&](const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"sweep"};
    args.insert(args.end(), common.begin(), common.end());
    args.insert(args.end(), extra.begin(), extra.end());
    return run_auvplan(args);
  };
  const auto s1 = sweep({"--shard", "1/2", "-o", (dir / "s1").string()});
  ASSERT_EQ(s1.exit_code, 0) << s1.err;
  EXPECT_NE(s1.out.find("sweep 1/2: 1 scenarios x 2 algorithms x 2 runs = 4 jobs; this shard 2: 2 "
                        "run, 0 already done"),
            std::string::npos)
      << s1.out;
  EXPECT_NE(s1.out.find("2 of 4 jobs in"), std::string::npos) << s1.out;
  // Merging one shard leaves jobs missing: exit 1, no statistics.
  const auto partial = run_auvplan({"merge", (dir / "s1").string(), "-o", (dir / "m").string()});
  EXPECT_EQ(partial.exit_code, 1) << partial.err;
  EXPECT_NE(partial.out.find("2 jobs missing"), std::string::npos) << partial.out;
  EXPECT_FALSE(fs::exists(dir / "m/stats.csv"));
  const auto incomplete = run_auvplan({"report", "--suite", (dir / "m").string()});
  EXPECT_EQ(incomplete.exit_code, 2);
  EXPECT_EQ(incomplete.err, (dir / "m").string() +
                                ": error: the sweep is incomplete (2 of 4 jobs): run its missing "
                                "shards into it, or merge them first\n");
  const auto s2 = sweep({"--shard", "2/2", "-o", (dir / "s2").string()});
  ASSERT_EQ(s2.exit_code, 0) << s2.err;
  const auto merged = run_auvplan(
      {"merge", (dir / "s1").string(), (dir / "s2").string(), "-o", (dir / "m").string()});
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_NE(merged.out.find("merge: 4 of 4 jobs from 2 folder(s), 2 copied"), std::string::npos)
      << merged.out;
  EXPECT_TRUE(fs::exists(dir / "m/stats.csv"));
  // Run again into a finished folder: nothing to do.
  const auto again = sweep({"-o", (dir / "m").string()});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("this shard 4: 0 run, 4 already done"), std::string::npos) << again.out;
  const auto page = run_auvplan({"report", "--suite", (dir / "m").string(), "--baseline", "ga"});
  ASSERT_EQ(page.exit_code, 0) << page.err;
  for (const char* f : {"index.html", "report.md", "performance_profile.png", "excess_ecdf.png",
                        "suite_overview.png"}) {
    EXPECT_TRUE(fs::exists(dir / "m" / f)) << f;
  }
  EXPECT_NE(slurp(dir / "m/report.md").find("### Every algorithm against GA, per scenario"),
            std::string::npos);
  fs::remove_all(dir);
}

TEST(SweepCommand, BadUsageIsExitTwoWithTheReason) {
  const fs::path dir = make_temp_dir("sweep-cli-bad");
  struct Case {
    std::vector<std::string> args;
    std::string err;
  };
  const Case cases[] = {
      {{"sweep", "scenarios/tiny-ridge.yaml", "--shard", "3/2"},
       "auvplan sweep: --shard: expected K/N with 1 <= K <= N, got '3/2'\n"},
      {{"sweep", "scenarios/tiny-ridge.yaml", "--shard", "1"},
       "auvplan sweep: --shard: expected K/N with 1 <= K <= N, got '1'\n"},
      {{"sweep", "scenarios/tiny-ridge.yaml", "--algorithms", "amfa", "--baseline", "ga"},
       "auvplan sweep: --baseline: 'ga' is not one of the sweep's algorithms (amfa)\n"},
      {{"sweep", "scenarios/no-such.yaml"},
       "scenarios/no-such.yaml: error: cannot read: No such file or directory\n"},
      {{"merge", "scenarios"}, "auvplan merge: --output: expected a folder (required)\n"},
      {{"merge", "scenarios", "-o", (dir / "m").string()},
       "scenarios: error: not a sweep folder (no sweep.json)\n"},
      {{"report", "--baseline", "ga", "scenarios/tiny-ridge.yaml"},
       "auvplan report: --baseline: only with --suite\n"},
  };
  for (const Case& c : cases) {
    const auto r = run_auvplan(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args[0] << " " << c.args[1];
    EXPECT_EQ(r.err, c.err);
    EXPECT_EQ(r.out, "");
  }
  EXPECT_FALSE(fs::exists(dir / "m"));
  EXPECT_FALSE(fs::exists("reports/sweep"));
  fs::remove_all(dir);
}

TEST(SweepCommand, HelpNamesTheOptions) {
  const auto r = run_auvplan({"sweep", "--help"});
  ASSERT_EQ(r.exit_code, 0);
  for (const char* o : {"--algorithms", "--runs", "--seed", "--shard", "--output", "--threads",
                        "--evaluations", "--ompl-time", "--baseline"}) {
    EXPECT_NE(r.out.find(o), std::string::npos) << o;
  }
  const auto m = run_auvplan({"merge", "--help"});
  ASSERT_EQ(m.exit_code, 0);
  EXPECT_NE(m.out.find("auvplan merge DIR... -o DIR"), std::string::npos);
  const auto h = run_auvplan({"help"});
  EXPECT_NE(h.out.find("  sweep "), std::string::npos) << h.out;
  EXPECT_NE(h.out.find("  merge "), std::string::npos) << h.out;
}

}  // namespace
}  // namespace auvplan::testing
