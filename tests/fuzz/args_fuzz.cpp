// SPDX-License-Identifier: MIT
// libFuzzer target for command-line parsing (cli/args.h). The input is a list of words separated
// by NUL bytes. Parsing and every getter must either succeed or throw a UsageError whose message
// is one line and short (a 900 KB value is echoed as an excerpt); anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli/args.h"
#include "core/error.h"

namespace {

[[noreturn]] void bug(const char* what, const std::string& detail) {
  std::fprintf(stderr, "args_fuzz: %s\n%s\n", what, detail.c_str());
  std::abort();
}

void check_message(const auvplan::UsageError& e) {
  const std::string message = e.what();
  if (message.find('\n') != std::string::npos || message.size() > 1024) {
    bug("malformed usage message", message.substr(0, 2000));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auvplan::cli;
  std::vector<std::string> words(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      words.emplace_back();
    } else {
      words.back().push_back(static_cast<char>(data[i]));
    }
  }
  static const CommandSpec spec("fuzz", "auvplan fuzz [A [B]]", "the fuzz target's command",
                                {{.name = "runs", .short_name = 'n', .value_name = "N"},
                                 {.name = "seed", .short_name = 's', .value_name = "S"},
                                 {.name = "ompl-time", .value_name = "SECONDS"},
                                 {.name = "algorithm", .short_name = 'a', .value_name = "IDS"},
                                 {.name = "output", .short_name = 'o', .value_name = "DIR"},
                                 {.name = "no-figures"}});
  Args args;
  try {
    args = spec.parse(words, 0, 2);
  } catch (const auvplan::UsageError& e) {
    check_message(e);
    return 0;
  }
  auto getter = [](auto&& f) {
    try {
      f();
    } catch (const auvplan::UsageError& e) {
      check_message(e);
    }
  };
  getter([&] { (void)args.get_int("runs", 1, 1, 10000); });
  getter([&] { (void)args.get_u64("seed", 1); });
  getter([&] { (void)args.get_double("ompl-time", 1.0); });
  getter([&] { (void)args.get_list("algorithm", {"amfa"}, {"amfa", "fa", "pso", "ga"}); });
  (void)args.get("output", "");
  (void)args.flag("no-figures");
  (void)spec.help();
  return 0;
}
