// SPDX-License-Identifier: MIT
// Reuse of result folders by `auvplan report`: each folder it fills (a plan result, a benchmark)
// gets a small report-inputs.json naming what it was made from. A later report reuses the folder
// only when the inputs it would use now hash to the same key and every expected file is there.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace auvplan::results {

/// What the results in one folder were made from. Two runs with equal keys give the same results
/// (the tool is deterministic for a given input, settings and binary).
struct ResultInputs {
  std::string kind;           // "plan", "bench" or "ablation"
  std::string source_file;    // the scenario file as given (empty for a benchmark); not hashed,
                              // so a folder stays valid when the same file is named differently
  std::string source_sha256;  // SHA-256 of the scenario file's bytes; empty for a benchmark
  std::string settings;       // every setting that changes results, as canonical text (the
                              // resolved scenario with overrides, or the benchmark settings)
  std::string tool_version;   // auvplan version
  std::string git_commit;     // commit the binary was built from

  /// SHA-256 (lowercase hex) over kind, source_sha256, settings, tool_version and git_commit.
  std::string key() const;
};

/// File name of the inputs record inside a result folder.
inline constexpr const char* kInputsFileName = "report-inputs.json";

/// The JSON text of an inputs record (the key and every field; 2-space indented).
std::string result_inputs_json(const ResultInputs& inputs);

/// Writes `dir`/report-inputs.json atomically. Write it last, after every result file, so that an
/// interrupted run never leaves a folder that looks complete. Throws std::runtime_error on failure.
void write_result_inputs(const std::filesystem::path& dir, const ResultInputs& inputs);

/// The record in `dir`, or nullopt when it is missing, unreadable or malformed (a folder without a
/// valid record is simply not reused, never an error).
std::optional<ResultInputs> read_result_inputs(const std::filesystem::path& dir);

/// Why `dir` cannot be reused for `wanted`: "no earlier results", "unreadable report-inputs.json",
/// "inputs changed (…)", "missing FILE"; an empty string when it can. `required` are file names
/// relative to `dir`.
std::string reuse_blocker(const std::filesystem::path& dir, const ResultInputs& wanted,
                          const std::vector<std::string>& required);

}  // namespace auvplan::results
