// SPDX-License-Identifier: MIT
// The output folder of a command: one FolderTransaction (core/output_folder.h) per command, begun
// once every input is validated and committed when everything is written, so the folder a user
// named changes as a whole or not at all; what the clean-up kept goes to stderr as warnings.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "core/output_folder.h"

namespace auvplan::cli {

/// Begins the transaction on `dir` (locking it and retiring what a killed run left) and prints
/// its warnings. Throws as FolderTransaction::begin().
FolderTransaction begin_output(const std::filesystem::path& dir, const std::string& command,
                               bool carry_outputs = false);

/// Runs `write` with the staging folder, then commits `tx` and prints what retiring the old folder
/// kept. An InputError or WriteError from `write` is rethrown naming the target folder instead of
/// the staging one (the folder is then left as it was).
void write_output(FolderTransaction& tx,
                  const std::function<void(const std::filesystem::path& dir)>& write);

}  // namespace auvplan::cli
