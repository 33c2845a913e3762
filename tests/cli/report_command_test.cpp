// SPDX-License-Identifier: MIT
// End-to-end tests of `auvplan report`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "run_cli.h"

namespace auvplan::testing {
namespace {

namespace fs = std::filesystem;

TEST(ReportCommand, WritesThePageThenReusesTheResults) {
  const std::string dir = make_temp_dir("report");
  const std::string out = dir + "/r";
  const CliResult first =
      run_auvplan({"report", "scenarios/tiny-ridge.yaml", "-o", out, "--threads", "2"});
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.out.find("report: wrote " + out + "/index.html and " + out + "/report.md"),
            std::string::npos)
      << first.out;
  EXPECT_NE(first.out.find("computed no earlier results, 5 figures"), std::string::npos)
      << first.out;
  EXPECT_NE(first.out.find("report: done in"), std::string::npos);
  // Progress goes to stderr as plain lines (stderr is not a terminal here).
  EXPECT_NE(first.err.find("plan tiny-ridge: 1/1 (100%)"), std::string::npos) << first.err;
  EXPECT_EQ(first.err.find('\r'), std::string::npos);
  const std::string page = slurp(out + "/index.html");
  EXPECT_NE(page.find("auvplan report scenarios/tiny-ridge.yaml -o " + out + " --threads 2"),
            std::string::npos);
  EXPECT_TRUE(fs::is_regular_file(out + "/tiny-ridge/terrain3d.png"));

  const CliResult second = run_auvplan({"report", "scenarios/tiny-ridge.yaml", "-o", out});
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_NE(second.out.find("reused   inputs unchanged"), std::string::npos) << second.out;
  EXPECT_NE(second.err.find("reusing"), std::string::npos) << second.err;

  const CliResult forced =
      run_auvplan({"report", "scenarios/tiny-ridge.yaml", "-o", out, "--force"});
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_NE(forced.out.find("computed --force"), std::string::npos) << forced.out;
  fs::remove_all(dir);
}

TEST(ReportCommand, UsageAndInputErrorsExitWithTwoAndWriteNothing) {
  const std::string dir = make_temp_dir("report-bad");
  const CliResult none = run_auvplan({"report", "-o", dir + "/r"});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("expected at least one SCENARIO, --paper or --suite DIR"),
            std::string::npos)
      << none.err;

  const CliResult missing = run_auvplan({"report", "no/such.yaml", "-o", dir + "/r"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("no/such.yaml: error: cannot read"), std::string::npos) << missing.err;

  const CliResult runs =
      run_auvplan({"report", "scenarios/tiny-ridge.yaml", "--runs", "0", "-o", dir + "/r"});
  EXPECT_EQ(runs.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir + "/r"));

  const CliResult help = run_auvplan({"report", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--paper"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace auvplan::testing
