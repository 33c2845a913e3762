// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "run_cli.h"

namespace auvplan::testing {
namespace {

TEST(Cli, HelpListsCommandsAndExitsZero) {
  const auto r = run_auvplan({"help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("commands:"), std::string::npos);
  EXPECT_NE(r.out.find("check"), std::string::npos);
}

TEST(Cli, NoArgumentsPrintsHelpAndExitsTwo) {
  const auto r = run_auvplan({});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("usage: auvplan"), std::string::npos);
}

TEST(Cli, UnknownCommandSaysHowToListCommands) {
  const auto r = run_auvplan({"plna"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "auvplan: unknown command 'plna' (run 'auvplan help' for the list)\n");
}

TEST(Cli, VersionPrintsProjectVersion) {
  const auto r = run_auvplan({"--version"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("auvplan 0.1.0 (", 0), 0u) << r.out;
}

// The commit is read at build time, not only when CMake configures: an incremental build after a
// commit must report the new one. (The binary is built from the tree the tests run in.)
TEST(Cli, VersionNamesTheCommitOfTheCheckout) {
  std::string head;
  if (FILE* p =
          ::popen("git -C \"" AUVPLAN_SOURCE_DIR "\" rev-parse --short=10 HEAD 2>/dev/null", "r")) {
    char buf[64] = {};
    if (std::fgets(buf, sizeof buf, p) != nullptr) head = buf;
    ::pclose(p);
  }
  while (!head.empty() && (head.back() == '\n' || head.back() == '\r')) head.pop_back();
  if (head.empty()) GTEST_SKIP() << "not a git checkout";
  const auto r = run_auvplan({"--version"});
  EXPECT_NE(r.out.find("(" + head), std::string::npos) << r.out << " vs HEAD " << head;
}

}  // namespace
}  // namespace auvplan::testing
