// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_cli.h"

namespace auvplan::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> small_bench(const std::string& dir, const std::string& threads) {
  return {"bench",
          "--functions",
          "sphere,rastrigin",
          "--ranges",
          "small",
          "--runs",
          "3",
          "--evaluations",
          "500",
          "--dimension",
          "5",
          "--population",
          "10",
          "--threads",
          threads,
          "-o",
          dir};
}

TEST(BenchCommand, WritesEveryOutputAndIsIdenticalForAnyThreadCount) {
  const std::string a = make_temp_dir("bench-a"), b = make_temp_dir("bench-b");
  const auto ra = run_auvplan(small_bench(a, "1"));
  ASSERT_EQ(ra.exit_code, 0) << ra.err;
  const auto rb = run_auvplan(small_bench(b, "2"));
  ASSERT_EQ(rb.exit_code, 0) << rb.err;
  for (const char* f : {"runs.csv", "traces.csv", "tables.csv", "table2.md", "summary.json"}) {
    ASSERT_TRUE(fs::exists(fs::path(a) / f)) << f;
    EXPECT_EQ(slurp(fs::path(a) / f), slurp(fs::path(b) / f)) << f;
  }
  EXPECT_FALSE(fs::exists(fs::path(a) / "table4.md"));  // no wide ranges asked for
  // 4 algorithms × 2 functions × 3 runs + header.
  const std::string runs = slurp(fs::path(a) / "runs.csv");
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 25);
  EXPECT_NE(ra.err.find("[8/8]"), std::string::npos) << ra.err;
  EXPECT_NE(ra.out.find("wrote "), std::string::npos);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(BenchCommand, ShiftAndAblation) {
  const std::string dir = make_temp_dir("bench-ablation");
  const auto r = run_auvplan({"bench", "--functions", "ackley", "--ranges", "wide", "--runs", "2",
                              "--evaluations", "300", "--dimension", "4", "--population", "6",
                              "--shift", "--ablation", "-o", dir});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string ab = slurp(fs::path(dir) / "ablation.md");
  EXPECT_NE(ab.find("amfa-no-afs"), std::string::npos);
  EXPECT_NE(ab.find("amfa-literal-sign"), std::string::npos);
  EXPECT_NE(ab.find("amfa-fixed-step"), std::string::npos);
  const std::string summary = slurp(fs::path(dir) / "summary.json");
  EXPECT_NE(summary.find("\"shifted\": true"), std::string::npos);
  EXPECT_NE(summary.find("\"shift\": ["), std::string::npos);
  fs::remove_all(dir);
}

TEST(BenchCommand, BadOptionsExitTwoAndWriteNothing) {
  const std::string dir = make_temp_dir("bench-bad");
  const fs::path out = fs::path(dir) / "out";
  auto r = run_auvplan({"bench", "--functions", "sphear", "-o", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "auvplan bench: --functions: unknown value 'sphear' (expected one of: sphere, "
            "rosenbrock, rastrigin, "
            "griewank, ackley, zakharov)\n");
  r = run_auvplan({"bench", "--runs", "0", "-o", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "auvplan bench: --runs: expected an integer in [1, 100000], got 0\n");
  r = run_auvplan({"bench", "--ablation", "--algorithms", "pso", "-o", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  r = run_auvplan({"bench", "--algorithms", "amfa,psoo", "-o", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

TEST(BenchCommand, HelpListsTheOptions) {
  const auto r = run_auvplan({"bench", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  for (const char* o :
       {"--functions", "--ranges", "--algorithms", "--runs", "--evaluations", "--dimension",
        "--population", "--seed", "--threads", "--shift", "--ablation", "--output"}) {
    EXPECT_NE(r.out.find(o), std::string::npos) << o;
  }
}

}  // namespace
}  // namespace auvplan::testing
