// SPDX-License-Identifier: MIT
// libFuzzer target for the scenario loader (scripts/fuzz.sh). Any input must either load, print and
// load again to the same text, or be rejected with an InputError naming the input; anything else
// escaping, a crash, a sanitizer report or a hang is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/error.h"
#include "scenario/scenario_loader.h"

namespace {

[[noreturn]] void bug(const char* what, const std::string& detail) {
  std::fprintf(stderr, "scenario_loader_fuzz: %s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // Relative bathymetry paths resolve next to the valid fixtures, so the corpus's file-source
  // scenario is accepted and the file checks get exercised.
  const std::string base_dir = AUVPLAN_SOURCE_DIR "/tests/data/scenarios/valid";
  std::string yaml;
  try {
    yaml =
        auvplan::scenario::to_yaml(auvplan::scenario::parse_scenario(text, "fuzz.yaml", base_dir));
  } catch (const auvplan::InputError& e) {
    const std::string message = e.what();
    // (No check for yaml-cpp's "bad conversion": the loader never calls Node::as<>(), the only
    // source of it, and a message may legitimately quote input that spells it.)
    if (message.rfind("fuzz.yaml:", 0) != 0 || message.find(": error: ") == std::string::npos ||
        message.find('\n') != std::string::npos) {
      bug("malformed error message", message);
    }
    return 0;
  }
  try {
    const std::string again =
        auvplan::scenario::to_yaml(auvplan::scenario::parse_scenario(yaml, "resolved.yaml", "/"));
    if (again != yaml) bug("round trip changed the scenario", yaml + "\n---\n" + again);
  } catch (const auvplan::InputError& e) {
    bug("resolved scenario does not load again", yaml + "\n---\n" + e.what());
  }
  return 0;
}
