// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace auvplan::testing
