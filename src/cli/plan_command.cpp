// SPDX-License-Identifier: MIT
#include <stdexcept>

#include "cli/commands.h"

namespace auvplan::cli {

// Placeholder: replaced by the module that brings this command.
int run_plan_command(std::span<const std::string>) {
  throw std::runtime_error("'plan' is not available in this build yet");
}

}  // namespace auvplan::cli
