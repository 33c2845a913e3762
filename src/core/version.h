// SPDX-License-Identifier: MIT
#pragma once

#include <string_view>

namespace auvplan {

/// Tool version ("0.1.0"), from the CMake project.
std::string_view version();
/// Git commit the binary was built from ("3f2a9c1", with "-dirty" for uncommitted changes), or
/// "unknown" outside a git checkout.
std::string_view git_commit();

}  // namespace auvplan
