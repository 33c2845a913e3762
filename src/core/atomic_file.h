// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace auvplan {

/// Writes `bytes` to `path` atomically: into a temporary file PATH.tmp-XXXXXX in the same folder,
/// then renamed over `path`. An interrupted run leaves either the old file or the new one, never
/// half a file (and perhaps the temporary, which the next run into the same output folder removes:
/// core/output_folder.h). Creates missing parent folders. Every WriteObserver is told about each
/// folder and the file before they are created. Throws WriteError ("PATH: error: cannot write:
/// REASON") on failure, after removing its temporary file.
void write_file_atomically(const std::filesystem::path& path, std::span<const unsigned char> bytes);
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

/// Default cap of read_file(): larger than any file auvplan writes (a paper report's biggest
/// result file is a few MiB), small enough that a hostile file cannot exhaust memory.
inline constexpr std::uint64_t kMaxReadBytes = std::uint64_t{256} << 20;

/// Reads a whole regular file of at most `max_bytes`. Throws InputError naming the path:
/// "PATH: error: cannot read: REASON" when it is missing, unreadable, a directory or not a regular
/// file (a FIFO or a device is never opened for reading, so the call cannot block), or
/// "PATH: error: cannot read: SIZE, more than the LIMIT this file may hold" when it is larger.
std::string read_file(const std::filesystem::path& path, std::uint64_t max_bytes = kMaxReadBytes);

/// Told by write_file_atomically about every folder and file it is about to create, before it
/// creates it, from any thread (calls are serialised). The output-folder journal records them
/// (core/output_folder.h); tests inject faults (throw a WriteError at the Nth file, or kill the
/// process). An observer that throws stops the write before anything is created.
class WriteObserver {
 public:
  virtual ~WriteObserver() = default;
  /// `path` as given to write_file_atomically (or one of its missing parent folders).
  virtual void before_create(const std::filesystem::path& path, bool is_folder) = 0;
};

/// Adds `observer` (not owned; it must stay alive until removed) to the process-wide set.
void add_write_observer(WriteObserver* observer);
/// Removes `observer`; a no-op when it is not in the set.
void remove_write_observer(WriteObserver* observer);

}  // namespace auvplan
