// SPDX-License-Identifier: MIT
// libFuzzer target for every reader of auvplan's own result files, which a user may hand back
// edited, truncated or hostile: result.json (results::load_plan_results), the bench's tables.csv,
// traces.csv and summary.json, report-inputs.json, and compare's JSON diff. The first byte picks
// the reader, the rest is the file. Every reader must succeed or throw a one-line InputError
// naming the file (report-inputs.json: give up quietly); a crash, a sanitizer report (a float cast
// out of range, a stack overflow on deep nesting) or a hang is a bug.
#include <stdlib.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "compare/json.h"
#include "core/error.h"
#include "core/memory_budget.h"
#include "results/bench_readers.h"
#include "results/plan_results.h"
#include "results/result_inputs.h"

namespace {

namespace fs = std::filesystem;

[[noreturn]] void bug(const char* what, const std::string& detail) {
  std::fprintf(stderr, "result_readers_fuzz: %s\n%s\n", what, detail.substr(0, 4000).c_str());
  std::abort();
}

const fs::path& fuzz_dir() {
  static const fs::path dir = [] {
    std::string d = "/tmp/auvplan-readers-fuzz-XXXXXX";
    if (::mkdtemp(d.data()) == nullptr) bug("mkdtemp failed", d);
    auvplan::set_memory_budget_bytes(std::uint64_t{256} << 20);
    return fs::path(d);
  }();
  return dir;
}

void check(const auvplan::InputError& e, const fs::path& file) {
  const std::string message = e.what();
  if (message.rfind(file.string(), 0) != 0 || message.find(": error: ") == std::string::npos ||
      message.find('\n') != std::string::npos || message.size() > 4096) {
    bug("malformed error message", message);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auvplan;
  if (size < 1) return 0;
  const fs::path& dir = fuzz_dir();
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  const char* names[] = {"result.json",  "tables.csv",         "traces.csv",
                         "summary.json", "report-inputs.json", "compare.json"};
  const int which = data[0] % 6;
  const fs::path file = dir / names[which];
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << text;
  }
  try {
    switch (which) {
      case 0:
        (void)results::load_plan_results(dir);
        break;
      case 1:
        (void)results::read_bench_tables(file);
        break;
      case 2:
        (void)results::read_bench_traces(file);
        break;
      case 3:
        (void)results::read_bench_summary(file);
        break;
      case 4:
        (void)results::read_result_inputs(dir);
        break;
      default: {
        const auto diff = compare::compare_json(text, text, {}, file.string(), file.string());
        if (!diff.changes.empty()) bug("a document differs from itself", text);
        (void)compare::compare_json("{}", text, {}, "golden.json", file.string());
      }
    }
  } catch (const InputError& e) {
    // result.json names the run files it lists: any file of the folder may be the one named.
    check(e, which == 0 ? dir : file);
  }
  fs::remove(file);
  return 0;
}
