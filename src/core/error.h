// SPDX-License-Identifier: MIT
#pragma once

#include <stdexcept>
#include <string>

namespace auvplan {

/// Bad user input: a malformed scenario, an unknown option, an unreadable input file.
/// The message is complete and user-facing ("file:line:col: error: key: expected …, got …").
/// The CLI maps it to exit status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// Wrong command-line usage (unknown command or option, missing argument). Exit status 2.
class UsageError : public InputError {
 public:
  explicit UsageError(const std::string& message) : InputError(message) {}
};

/// An output could not be written: the disk is full, a folder is read-only, the output folder is
/// locked by another auvplan. The input was fine and the work may have been done; the output folder
/// is left as it was (core/output_folder.h). The message is complete and user-facing
/// ("PATH: error: cannot write: No space left on device"). The CLI maps it to exit status 3
/// (kWriteErrorExitStatus).
class WriteError : public std::runtime_error {
 public:
  explicit WriteError(const std::string& message) : std::runtime_error(message) {}
};

/// Exit status of a command that failed with a WriteError.
inline constexpr int kWriteErrorExitStatus = 3;

}  // namespace auvplan
