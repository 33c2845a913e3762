// SPDX-License-Identifier: MIT
#include "results/result_inputs.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <system_error>

#include "core/atomic_file.h"
#include "core/input_limits.h"
#include "core/sha256.h"

namespace auvplan::results {

namespace fs = std::filesystem;

std::string ResultInputs::key() const {
  // Length-prefixed fields, so that moving text from one field into the next changes the key.
  Sha256 h;
  for (const std::string* field : {&kind, &source_sha256, &settings, &tool_version, &git_commit}) {
    h.update(fmt::format("{}:", field->size()));
    h.update(*field);
  }
  return h.hex_digest();
}

std::string result_inputs_json(const ResultInputs& inputs) {
  nlohmann::ordered_json j;
  j["format"] = "auvplan.report-inputs";
  j["format_version"] = 1;
  j["key"] = inputs.key();
  j["kind"] = inputs.kind;
  j["source_file"] = inputs.source_file;
  j["source_sha256"] = inputs.source_sha256;
  j["tool_version"] = inputs.tool_version;
  j["git_commit"] = inputs.git_commit;
  j["settings"] = inputs.settings;
  return j.dump(2) + "\n";
}

void write_result_inputs(const fs::path& dir, const ResultInputs& inputs) {
  write_file_atomically(dir / kInputsFileName, result_inputs_json(inputs));
}

std::optional<ResultInputs> read_result_inputs(const fs::path& dir) {
  const fs::path file = dir / kInputsFileName;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  try {
    const auto j = read_json_file<nlohmann::json>(file);
    if (j.at("format").get<std::string>() != "auvplan.report-inputs" ||
        !j.at("format_version").is_number_integer() || j.at("format_version").get<int>() != 1) {
      return std::nullopt;
    }
    ResultInputs in;
    in.kind = j.at("kind").get<std::string>();
    in.source_file = j.at("source_file").get<std::string>();
    in.source_sha256 = j.at("source_sha256").get<std::string>();
    in.settings = j.at("settings").get<std::string>();
    in.tool_version = j.at("tool_version").get<std::string>();
    in.git_commit = j.at("git_commit").get<std::string>();
    // A record edited by hand (or half-copied) whose key no longer matches is not trusted.
    if (j.at("key").get<std::string>() != in.key()) return std::nullopt;
    return in;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string reuse_blocker(const fs::path& dir, const ResultInputs& wanted,
                          const std::vector<std::string>& required) {
  const auto have = read_result_inputs(dir);
  if (!have) {
    std::error_code ec;
    return fs::exists(dir / kInputsFileName, ec) ? fmt::format("unreadable {}", kInputsFileName)
                                                 : std::string("no earlier results");
  }
  if (have->key() != wanted.key()) {
    // Name the first differing input, so the user sees why work is redone.
    std::string what = "settings";
    if (have->kind != wanted.kind) {
      what = "kind";
    } else if (have->source_sha256 != wanted.source_sha256) {
      what = "scenario file";
    } else if (have->tool_version != wanted.tool_version || have->git_commit != wanted.git_commit) {
      what = "tool version";
    }
    return fmt::format("inputs changed ({})", what);
  }
  for (const auto& name : required) {
    std::error_code ec;
    if (!fs::is_regular_file(dir / name, ec)) return fmt::format("missing {}", name);
  }
  return {};
}

}  // namespace auvplan::results
