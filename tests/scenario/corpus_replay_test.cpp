// SPDX-License-Identifier: MIT
// Replays the fuzz corpus (tests/fuzz/corpus) through the loader in the ordinary test run: every
// input is either accepted or rejected with a well-formed InputError, never anything else.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/error.h"
#include "scenario/scenario_loader.h"

namespace auvplan::scenario {
namespace {

namespace fs = std::filesystem;

TEST(FuzzCorpus, EveryInputIsAcceptedOrCleanlyRejected) {
  const fs::path corpus = "tests/fuzz/corpus";
  std::size_t inputs = 0, accepted = 0;
  for (const auto& entry : fs::directory_iterator(corpus)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    ++inputs;
    SCOPED_TRACE(entry.path().string());
    try {
      const Scenario s = parse_scenario(text.str(), "input.yaml", "tests/data/scenarios/valid");
      const std::string yaml = to_yaml(s);
      EXPECT_EQ(to_yaml(parse_scenario(yaml, "resolved.yaml", "/")), yaml);
      ++accepted;
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind("input.yaml:", 0), 0u) << message;
      EXPECT_NE(message.find(": error: "), std::string::npos) << message;
      // yaml-cpp's own wording never reaches a user (unless the input itself spells it).
      for (const char* internal : {"bad conversion", "yaml-cpp"}) {
        if (text.str().find(internal) == std::string::npos) {
          EXPECT_EQ(message.find(internal), std::string::npos) << message;
        }
      }
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "escaped: " << e.what();
    }
  }
  EXPECT_GE(inputs, 40u);
  EXPECT_GE(accepted, 5u);
}

}  // namespace
}  // namespace auvplan::scenario
