// SPDX-License-Identifier: MIT
#include "cli/output.h"

#include <cstdio>

#include "core/error.h"

namespace auvplan::cli {
namespace {

void print(const std::vector<std::string>& lines) {
  for (const auto& line : lines) std::fprintf(stderr, "%s\n", line.c_str());
}

}  // namespace

FolderTransaction begin_output(const std::filesystem::path& dir, const std::string& command,
                               bool carry_outputs) {
  FolderTransaction tx =
      FolderTransaction::begin(dir, {.carry_outputs = carry_outputs, .command = command});
  print(tx.warnings());
  return tx;
}

void write_output(FolderTransaction& tx,
                  const std::function<void(const std::filesystem::path& dir)>& write) {
  try {
    write(tx.staging());
  } catch (const InputError& e) {
    throw InputError(tx.to_target(e.what()));
  } catch (const WriteError& e) {
    throw WriteError(tx.to_target(e.what()));
  }
  print(tx.commit());
}

}  // namespace auvplan::cli
