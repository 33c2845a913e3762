// SPDX-License-Identifier: MIT
#pragma once

#include <span>
#include <string>

namespace auvplan::cli {

// One function per subcommand, one file each (<name>_command.cpp). Each receives the words after
// the command name, prints to stdout/stderr and returns the exit status; bad input is thrown as
// InputError/UsageError and mapped to exit 2 by main.
int run_check_command(std::span<const std::string> args);
int run_plan_command(std::span<const std::string> args);
int run_bench_command(std::span<const std::string> args);
int run_render_command(std::span<const std::string> args);
int run_report_command(std::span<const std::string> args);
int run_compare_command(std::span<const std::string> args);
int run_sweep_command(std::span<const std::string> args);
int run_merge_command(std::span<const std::string> args);

}  // namespace auvplan::cli
