// SPDX-License-Identifier: MIT
// Runs the real auvplan binary for end-to-end tests of the command line.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace auvplan::testing {

struct CliResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

/// Runs `auvplan ARGS...` (the binary built beside the tests) with the repository root as working
/// directory; arguments are passed without a shell, so no quoting is needed.
CliResult run_auvplan(const std::vector<std::string>& args);

/// A fresh empty temporary folder for one test, removed by the caller or left for inspection.
std::string make_temp_dir(const std::string& tag);

/// The bytes of a file, or "" when it cannot be read (tests then fail on the content).
std::string slurp(const std::filesystem::path& path);

}  // namespace auvplan::testing
