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

}  // namespace auvplan
