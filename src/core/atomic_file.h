// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace auvplan {

/// Writes `bytes` to `path` atomically: into a temporary file in the same folder, flushed, then
/// renamed over `path`. An interrupted run leaves either the old file or the new one, never half a
/// file. Creates missing parent folders. Throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::filesystem::path& path, std::span<const unsigned char> bytes);
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

/// Reads a whole file. Throws InputError ("PATH: cannot read: REASON") when it cannot.
std::string read_file(const std::filesystem::path& path);

}  // namespace auvplan
