// SPDX-License-Identifier: MIT
// `auvplan bench --pagmo`: pagmo2's algorithms as extra, clearly labelled columns (issue 8).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_cli.h"

namespace auvplan::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> pagmo_bench(const std::string& dir, const std::string& threads) {
  return {"bench",        "--functions", "sphere,rastrigin",
          "--ranges",     "small",       "--algorithms",
          "pso",          "--pagmo",     "pagmo-pso,pagmo-cmaes",
          "--runs",       "2",           "--evaluations",
          "437",          "--dimension", "5",
          "--population", "10",          "--threads",
          threads,        "-o",          dir};
}

TEST(BenchPagmo, ExtraColumnsWithTheExactBudgetForAnyThreadCount) {
  const std::string a = make_temp_dir("bench-pagmo-a"), b = make_temp_dir("bench-pagmo-b");
  const auto ra = run_auvplan(pagmo_bench(a, "1"));
  ASSERT_EQ(ra.exit_code, 0) << ra.err;
  const auto rb = run_auvplan(pagmo_bench(b, "2"));
  ASSERT_EQ(rb.exit_code, 0) << rb.err;
  for (const char* f : {"runs.csv", "traces.csv", "tables.csv", "table2.md", "summary.json"}) {
    EXPECT_EQ(slurp(fs::path(a) / f), slurp(fs::path(b) / f)) << f;
  }
  const std::string table = slurp(fs::path(a) / "table2.md");
  EXPECT_NE(table.find("| PSO | paper | pagmo2 PSO (different implementation) | pagmo2 CMA-ES "
                       "(different implementation) |"),
            std::string::npos)
      << table;
  // 3 algorithms × 2 functions × 2 runs, every run with exactly the 437 evaluations asked for (not
  // a whole number of generations of 10).
  std::istringstream runs(slurp(fs::path(a) / "runs.csv"));
  std::string line;
  std::getline(runs, line);
  int rows = 0, pagmo_rows = 0;
  while (std::getline(runs, line)) {
    ++rows;
    if (line.rfind("pagmo2", 0) == 0) ++pagmo_rows;
    EXPECT_NE(line.find(",437,"), std::string::npos) << line;
  }
  EXPECT_EQ(rows, 12);
  EXPECT_EQ(pagmo_rows, 8);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(BenchPagmo, BadListsAreUsageErrors) {
  const std::string dir = make_temp_dir("bench-pagmo-bad");
  const fs::path out = fs::path(dir) / "out";
  auto r = run_auvplan({"bench", "--pagmo", "pagmo-gwo", "-o", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "auvplan bench: --pagmo: unknown value 'pagmo-gwo' (expected one of: pagmo-pso, "
            "pagmo-sga, pagmo-de, pagmo-cmaes)\n");
  r = run_auvplan({"bench", "--pagmo", "pagmo-de", "--population", "4", "-o", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "auvplan bench: --pagmo: pagmo.population must be >= 5 for pagmo-de, got 4\n");
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace auvplan::testing
