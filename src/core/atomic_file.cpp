// SPDX-License-Identifier: MIT
#include "core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/text.h"

namespace auvplan {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const char* what, int err) {
  throw WriteError(path.string() + ": error: " + what + ": " + std::strerror(err));
}

struct Observers {
  std::mutex mutex;
  std::vector<WriteObserver*> list;
};

Observers& observers() {
  static Observers o;
  return o;
}

// Creates the missing parent folders of `path` top-down, telling the observers about each first.
void create_parents(const std::filesystem::path& path, const std::vector<WriteObserver*>& list) {
  std::vector<std::filesystem::path> missing;
  for (std::filesystem::path p = path.parent_path(); !p.empty(); p = p.parent_path()) {
    std::error_code ec;
    const auto st = std::filesystem::symlink_status(p, ec);
    if (!ec && std::filesystem::exists(st)) break;
    missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  std::reverse(missing.begin(), missing.end());
  for (const auto& dir : missing) {
    for (WriteObserver* o : list) o->before_create(dir, true);
    if (::mkdir(dir.c_str(), 0777) != 0 && errno != EEXIST) {
      const int err = errno;
      throw WriteError(path.string() + ": error: cannot write: cannot create folder " +
                       dir.string() + ": " + std::strerror(err));
    }
  }
}

}  // namespace

void add_write_observer(WriteObserver* observer) {
  std::lock_guard lock(observers().mutex);
  observers().list.push_back(observer);
}

void remove_write_observer(WriteObserver* observer) {
  std::lock_guard lock(observers().mutex);
  auto& list = observers().list;
  list.erase(std::remove(list.begin(), list.end(), observer), list.end());
}

void write_file_atomically(const std::filesystem::path& path,
                           std::span<const unsigned char> bytes) {
  {
    // Observers (the output-folder journal) must record a name before it exists on disk, so a run
    // killed at any point leaves nothing unrecorded.
    std::lock_guard lock(observers().mutex);
    const auto& list = observers().list;
    create_parents(path, list);
    for (WriteObserver* o : list) o->before_create(path, false);
  }
  std::string tmp = path.string() + ".tmp-XXXXXX";
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) fail(path, "cannot write: cannot create a temporary file", errno);
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int saved = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      fail(path, "cannot write", saved);
    }
    written += static_cast<std::size_t>(n);
  }
  // mkstemp creates 0600; results are meant to be shared like any file the user writes.
  ::fchmod(fd, 0644);
  if (::close(fd) != 0) {
    const int saved = errno;
    ::unlink(tmp.c_str());
    fail(path, "cannot write: cannot close", saved);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int saved = errno;
    ::unlink(tmp.c_str());
    fail(path, "cannot write: cannot rename the temporary file into place", saved);
  }
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text) {
  write_file_atomically(
      path, std::span(reinterpret_cast<const unsigned char*>(text.data()), text.size()));
}

std::string read_file(const std::filesystem::path& path, std::uint64_t max_bytes) {
  auto fail_read = [&path](const std::string& why) -> InputError {
    return InputError(path.string() + ": error: cannot read: " + why);
  };
  // O_NONBLOCK: opening a FIFO without a writer must not hang; the descriptor is checked to be a
  // regular file before anything is read from it.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    throw fail_read(err == EISDIR ? "is a directory" : std::strerror(err));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    throw fail_read(std::strerror(err));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    throw fail_read(S_ISDIR(st.st_mode) ? "is a directory" : "not a regular file");
  }
  auto too_large = [&](std::uint64_t size) {
    return fail_read(fmt_byte_size(size) + ", more than the " + fmt_byte_size(max_bytes) +
                     " this file may hold");
  };
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    ::close(fd);
    throw too_large(static_cast<std::uint64_t>(st.st_size));
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  std::string out;
  out.reserve(static_cast<std::size_t>(st.st_size));
  char buffer[65536];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      throw fail_read(std::strerror(err));
    }
    if (n == 0) break;
    out.append(buffer, static_cast<std::size_t>(n));
    if (out.size() > max_bytes) {  // grew while being read
      ::close(fd);
      throw too_large(out.size());
    }
  }
  ::close(fd);
  return out;
}

}  // namespace auvplan
