// SPDX-License-Identifier: MIT
#include "core/output_folder.h"

#include <dirent.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>  // renameat2 (glibc >= 2.28)
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fstream>
#include <mutex>
#include <optional>
#include <utility>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/text.h"

namespace auvplan {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kManifestHeader = "auvplan-manifest 1";
constexpr std::uint64_t kMaxManifestBytes = std::uint64_t{64} << 20;

// A file descriptor closed on scope exit.
class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  Fd(Fd&& o) noexcept : fd_(std::exchange(o.fd_, -1)) {}
  Fd& operator=(Fd&& o) noexcept {
    if (this != &o) {
      reset();
      fd_ = std::exchange(o.fd_, -1);
    }
    return *this;
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() { reset(); }
  int get() const { return fd_; }
  bool ok() const { return fd_ >= 0; }
  int release() { return std::exchange(fd_, -1); }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_;
};

Fd open_dir_at(int dirfd, const char* name) {
  return Fd(::openat(dirfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
}

std::string errno_text(int err) { return std::strerror(err); }

[[noreturn]] void fail_write(const fs::path& folder, const std::string& what) {
  throw WriteError(folder.string() + ": error: cannot write: " + what);
}

// Names of a folder's entries, "." and ".." left out.
std::vector<std::string> list_dir(int dirfd) {
  std::vector<std::string> out;
  const int copy = ::dup(dirfd);
  if (copy < 0) return out;
  DIR* d = ::fdopendir(copy);
  if (d == nullptr) {
    ::close(copy);
    return out;
  }
  ::rewinddir(d);
  while (const dirent* e = ::readdir(d)) {
    const std::string_view n = e->d_name;
    if (n != "." && n != "..") out.emplace_back(n);
  }
  ::closedir(d);
  return out;
}

// Names beside the folder: ".NAME.auvplan-ROLE", with very long names hashed so the result stays
// within NAME_MAX.
std::string sibling_name(const std::string& name, std::string_view role) {
  std::string base = name;
  if (base.size() > 180) {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a
    for (const char c : name) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    base = fmt::format("{}-{:016x}", name.substr(0, 60), h);
  }
  return "." + base + ".auvplan-" + std::string(role);
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return buf;
}

std::string escape(std::string_view rel) {
  std::string out;
  for (const char c : rel) {
    if (c == '\\') {
      out += "\\\\";
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out;
}

std::optional<std::string> unescape(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\\') {
      out += text[i];
      continue;
    }
    if (++i == text.size()) return std::nullopt;
    if (text[i] == '\\') {
      out += '\\';
    } else if (text[i] == 'n') {
      out += '\n';
    } else {
      return std::nullopt;
    }
  }
  return out;
}

// A relative path of normal parts: no leading '/', no "", "." or ".." part, no NUL.
bool safe_relative(std::string_view rel) {
  if (rel.empty() || rel.front() == '/' || rel.find('\0') != std::string_view::npos) return false;
  std::size_t start = 0;
  while (start <= rel.size()) {
    const std::size_t slash = std::min(rel.find('/', start), rel.size());
    const std::string_view part = rel.substr(start, slash - start);
    if (part.empty() || part == "." || part == "..") return false;
    start = slash + 1;
  }
  return true;
}

// True for NAME.tmp-XXXXXX (write_file_atomically's temporary) of a recorded NAME.
bool temporary_of(const std::string& rel, const std::set<std::string>& files) {
  constexpr std::size_t kSuffix = 11;  // ".tmp-" + 6 characters of mkstemp
  if (rel.size() <= kSuffix || rel.compare(rel.size() - kSuffix, 5, ".tmp-") != 0) return false;
  return files.count(rel.substr(0, rel.size() - kSuffix)) > 0;
}

bool same_file(const struct stat& a, const struct stat& b) {
  return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

std::optional<struct stat> lstat_at(int dirfd, const char* name) {
  struct stat st {};
  if (dirfd < 0 || ::fstatat(dirfd, name, &st, AT_SYMLINK_NOFOLLOW) != 0) return std::nullopt;
  return st;
}

std::optional<struct stat> lstat_path(const fs::path& p) {
  struct stat st {};
  if (::lstat(p.c_str(), &st) != 0) return std::nullopt;
  return st;
}

mode_t current_umask() {
  // Reading it from /proc avoids umask()'s set-and-restore, which races with other threads.
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("Umask:", 0) == 0)
      return static_cast<mode_t>(std::stoul(line.substr(6), nullptr, 8));
  }
  return 022;
}

std::string manifest_text(const std::set<std::string>& folders,
                          const std::set<std::string>& files) {
  std::string text = std::string(kManifestHeader) + "\n";
  for (const auto& d : folders) text += "dir " + escape(d) + "\n";
  for (const auto& f : files) text += "file " + escape(f) + "\n";
  return text;
}

bool write_all(int fd, std::string_view text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// ---- retiring a folder
// ---------------------------------------------------------------------------

// Removes from a folder O what may go (see the header) given the folder T now at the target.
class Retirer {
 public:
  Retirer(const Manifest& own, const Manifest& target) : own_(own), target_(target) {}

  // Returns whether the folder is empty afterwards (but for the root's manifest).
  bool folder(int ofd, int tfd, const std::string& prefix) {
    bool empty = true;
    for (const std::string& name : list_dir(ofd)) {
      if (prefix.empty() &&
          (name == kManifestFileName || temporary_of(name, {std::string(kManifestFileName)}))) {
        continue;  // removed last by retire(), so a run killed now can finish the job later
      }
      const std::string rel = prefix + name;
      const auto st = lstat_at(ofd, name.c_str());
      if (!st) continue;  // gone meanwhile
      const auto tst = lstat_at(tfd, name.c_str());
      if (S_ISDIR(st->st_mode)) {
        const Fd sub = open_dir_at(ofd, name.c_str());
        const bool t_dir = tst && S_ISDIR(tst->st_mode);
        const Fd tsub = t_dir ? open_dir_at(tfd, name.c_str()) : Fd();
        const bool sub_empty = sub.ok() && folder(sub.get(), tsub.get(), rel + "/");
        if (sub_empty && (own_.folders.count(rel) > 0 || t_dir) &&
            ::unlinkat(ofd, name.c_str(), AT_REMOVEDIR) == 0) {
          continue;
        }
        if (sub_empty || !sub.ok()) kept_.push_back(rel + "/");
        empty = false;
        continue;
      }
      const bool removable = own_.files.count(rel) > 0 || temporary_of(rel, own_.files) ||
                             target_.files.count(rel) > 0 || temporary_of(rel, target_.files) ||
                             (tst && same_file(*st, *tst));
      if (removable && (::unlinkat(ofd, name.c_str(), 0) == 0 || errno == ENOENT)) continue;
      kept_.push_back(rel);
      empty = false;
    }
    return empty;
  }

  const std::vector<std::string>& kept() const { return kept_; }

 private:
  const Manifest& own_;
  const Manifest& target_;
  std::vector<std::string> kept_;
};

// Retires folder `old` against `target` (which may not exist); `replaced`, when given, adds files
// the new folder holds anew to those of the target's manifest (for a transaction that leaves no
// manifest). Returns warning lines.
std::vector<std::string> retire(const fs::path& old, const fs::path& target,
                                const std::set<std::string>* replaced = nullptr) {
  const Fd ofd(::open(old.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
  if (!ofd.ok()) return {};
  const Fd tfd(::open(target.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
  const Manifest own = read_manifest(old);
  Manifest tman = tfd.ok() ? read_manifest(target) : Manifest{};
  if (replaced != nullptr) tman.files.insert(replaced->begin(), replaced->end());
  Retirer r(own, tman);
  const bool empty = r.folder(ofd.get(), tfd.get(), "");
  for (const std::string& name : list_dir(ofd.get())) {
    if (name == kManifestFileName || temporary_of(name, {std::string(kManifestFileName)})) {
      ::unlinkat(ofd.get(), name.c_str(), 0);
    }
  }
  if (empty && ::rmdir(old.c_str()) == 0) return {};
  std::string list;
  const auto& kept = r.kept();
  for (std::size_t i = 0; i < kept.size() && i < 5; ++i)
    list += (i ? ", " : "") + quoted_excerpt(kept[i]);
  if (kept.size() > 5) list += fmt::format(" and {} more", kept.size() - 5);
  return {
      fmt::format("{}: warning: kept {} entr{} that auvplan did not write ({}); move {} back "
                  "into {} or delete the folder",
                  old.string(), kept.size(), kept.size() == 1 ? "y" : "ies", list,
                  kept.size() == 1 ? "it" : "them", target.string())};
}

// ---- carrying entries into the staging folder
// ------------------------------------------------------

enum class CarryMode { kAll, kForeign };

struct CarryAction {
  std::string rel;
  bool folder = false;
  mode_t mode = 0;
  bool recorded = false;  // an output of auvplan (recorded in the old folder's manifest)
};

// Lists what to carry from `tfd` (the folder at the target, relative `prefix`) into the staging
// folder, parents before children.
void plan_carry(int tfd, const std::string& prefix, const Manifest& tman, CarryMode mode,
                std::vector<CarryAction>& out) {
  for (const std::string& name : list_dir(tfd)) {
    const std::string rel = prefix + name;
    if (prefix.empty() &&
        (name == kManifestFileName || temporary_of(name, {std::string(kManifestFileName)}))) {
      continue;
    }
    if (temporary_of(rel, tman.files)) continue;  // our own debris: never carried
    const auto st = lstat_at(tfd, name.c_str());
    if (!st) continue;
    if (S_ISDIR(st->st_mode)) {
      const bool recorded = tman.folders.count(rel) > 0;
      const Fd sub = open_dir_at(tfd, name.c_str());
      if (!sub.ok()) continue;
      const std::size_t at = out.size();
      plan_carry(sub.get(), rel + "/", tman, mode, out);
      // A folder auvplan made is carried only for what it holds that must be kept; a user's
      // folder always, even empty.
      if (mode == CarryMode::kAll || !recorded || out.size() > at) {
        out.insert(out.begin() + static_cast<std::ptrdiff_t>(at),
                   CarryAction{rel, true, st->st_mode & 07777, recorded});
      }
      continue;
    }
    const bool recorded = tman.files.count(rel) > 0;
    if (recorded && mode == CarryMode::kForeign) continue;
    out.push_back({rel, false, 0, recorded});
  }
}

}  // namespace

// ---- FolderLock
// ------------------------------------------------------------------------------------

FolderLock FolderLock::acquire(const fs::path& folder, std::string_view command) {
  const fs::path parent = folder.parent_path();
  std::vector<fs::path> created;
  for (fs::path p = parent; !p.empty() && !lstat_path(p); p = p.parent_path()) {
    created.insert(created.begin(), p);
    if (p == p.parent_path()) break;
  }
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) fail_write(folder, "cannot create folder " + parent.string() + ": " + ec.message());
  const fs::path file = parent / sibling_name(folder.filename().string(), "lock");
  for (int attempt = 0; attempt < 100; ++attempt) {
    Fd fd(::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644));
    if (!fd.ok())
      fail_write(folder, "cannot create the lock file " + file.string() + ": " + errno_text(errno));
    if (::flock(fd.get(), LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      if (err != EWOULDBLOCK) {
        fail_write(folder, "cannot lock " + file.string() + ": " + errno_text(err));
      }
      char buf[4096];
      const ssize_t n = ::pread(fd.get(), buf, sizeof buf, 0);
      std::string pid, since, cmd;
      std::string text(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
      for (std::size_t start = 0; start < text.size();) {
        const std::size_t nl = std::min(text.find('\n', start), text.size());
        const std::string line = text.substr(start, nl - start);
        if (line.rfind("pid ", 0) == 0) pid = line.substr(4);
        if (line.rfind("since ", 0) == 0) since = line.substr(6);
        if (line.rfind("command ", 0) == 0) cmd = line.substr(8);
        start = nl + 1;
      }
      const std::string who = pid.empty()
                                  ? "another auvplan"
                                  : fmt::format("auvplan (pid {}, since {}: {})", excerpt(pid),
                                                excerpt(since), excerpt(cmd, 200));
      fail_write(folder, who + " is writing this folder; try again when it has finished");
    }
    // The holder before us may have removed the file after we opened it: then our lock is on a
    // file nobody else sees, and we start again with the new one.
    struct stat mine {
    }, now{};
    if (::fstat(fd.get(), &mine) != 0 || ::stat(file.c_str(), &now) != 0 || !same_file(mine, now)) {
      continue;
    }
    const std::string text = fmt::format("pid {}\nsince {}\ncommand {}\n", ::getpid(), utc_now(),
                                         excerpt(command, 1000));
    if (::ftruncate(fd.get(), 0) != 0 || ::pwrite(fd.get(), text.data(), text.size(), 0) < 0) {
      // Only the holder's description is lost; the lock itself stands.
    }
    return FolderLock(fd.release(), file, std::move(created));
  }
  fail_write(folder, "cannot lock " + file.string() + ": it keeps being replaced");
}

FolderLock::FolderLock(FolderLock&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      file_(std::move(other.file_)),
      created_(std::move(other.created_)) {}

FolderLock& FolderLock::operator=(FolderLock&& other) noexcept {
  if (this != &other) {
    this->~FolderLock();
    fd_ = std::exchange(other.fd_, -1);
    file_ = std::move(other.file_);
    created_ = std::move(other.created_);
  }
  return *this;
}

FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  // Unlinked while still held, so nobody can lock the old file after us (see acquire()).
  ::unlink(file_.c_str());
  ::close(fd_);
  fd_ = -1;
  // Innermost first; rmdir() leaves a folder that holds anything (the committed output).
  for (auto it = created_.rbegin(); it != created_.rend(); ++it) {
    if (::rmdir(it->c_str()) != 0) break;
  }
}

// ---- Manifest
// ------------------------------------------------------------------------------------

Manifest read_manifest(const fs::path& dir) {
  Manifest m;
  std::string text;
  try {
    text = read_file(dir / kManifestFileName, kMaxManifestBytes);
  } catch (const InputError&) {
    return m;
  }
  std::size_t start = 0;
  bool header = true;
  while (start < text.size()) {
    const std::size_t nl = text.find('\n', start);
    if (nl == std::string::npos) break;  // a line cut by a killed run: ignored
    const std::string_view line(text.data() + start, nl - start);
    start = nl + 1;
    if (header) {
      if (line != kManifestHeader) return m;
      m.found = true;
      header = false;
      continue;
    }
    const bool is_file = line.rfind("file ", 0) == 0;
    const bool is_dir = line.rfind("dir ", 0) == 0;
    if (!is_file && !is_dir) continue;
    const auto rel = unescape(line.substr(is_file ? 5 : 4));
    if (!rel || !safe_relative(*rel)) continue;
    (is_file ? m.files : m.folders).insert(*rel);
  }
  return m;
}

// ---- FolderTransaction
// -----------------------------------------------------------------------------

namespace {

// Journals every file and folder written under the staging folder into its manifest, before it
// is created (write_file_atomically calls it under its own lock).
class Journal : public WriteObserver {
 public:
  Journal(fs::path root, Fd fd) : root_(std::move(root)), fd_(std::move(fd)) {}

  void before_create(const fs::path& path, bool is_folder) override {
    const auto rel = inside(path);
    if (!rel) return;
    record(*rel, is_folder);
  }

  void record(const std::string& rel, bool is_folder) {
    const std::string line = (is_folder ? "dir " : "file ") + escape(rel) + "\n";
    if (!write_all(fd_.get(), line)) {
      const int err = errno;
      throw WriteError((root_ / rel).string() + ": error: cannot write: cannot record it in " +
                       (root_ / kManifestFileName).string() + ": " + errno_text(err));
    }
    (is_folder ? folders_ : files_).insert(rel);
  }

  std::set<std::string>& files() { return files_; }
  std::set<std::string>& folders() { return folders_; }
  void close() { fd_.reset(); }

 private:
  std::optional<std::string> inside(const fs::path& path) const {
    const fs::path p = path.lexically_normal();
    auto a = root_.begin();
    auto b = p.begin();
    for (; a != root_.end(); ++a, ++b) {
      if (b == p.end() || *a != *b) return std::nullopt;
    }
    fs::path rel;
    for (; b != p.end(); ++b) rel /= *b;
    const std::string s = rel.generic_string();
    if (!safe_relative(s)) return std::nullopt;
    return s;
  }

  fs::path root_;
  Fd fd_;
  std::set<std::string> files_, folders_;
};

}  // namespace

struct FolderTransaction::State {
  fs::path target, parent, staging;
  std::string name;
  FolderTransactionOptions options;
  std::optional<FolderLock> lock;
  std::unique_ptr<Journal> journal;
  std::vector<std::string> warnings;
  bool committed = false;

  void phase(std::string_view p) const {
    if (options.on_phase) options.on_phase(p);
  }

  void stop_journal() {
    if (!journal) return;
    remove_write_observer(journal.get());
    journal->close();
  }

  // Carries entries of the target into the staging folder (see plan_carry).
  void carry(CarryMode mode) {
    const Fd tfd(::open(target.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
    if (!tfd.ok()) return;
    const Manifest tman = read_manifest(target);
    std::vector<CarryAction> actions;
    plan_carry(tfd.get(), "", tman, mode, actions);
    std::vector<std::string> blocked;  // folders the new content holds a file in place of
    for (const auto& a : actions) {
      bool skip = false;
      for (const auto& b : blocked) skip = skip || a.rel.rfind(b, 0) == 0;
      if (skip) continue;
      const fs::path from = target / a.rel;
      const fs::path to = staging / a.rel;
      if (a.folder) {
        if (::mkdir(to.c_str(), a.mode) != 0) {
          const int err = errno;
          const auto st = lstat_path(to);
          if (err == EEXIST && st && S_ISDIR(st->st_mode)) continue;
          if (err == EEXIST) {
            blocked.push_back(a.rel + "/");
            continue;
          }
          fail_write(target, "cannot carry " + quoted_excerpt(a.rel, 200) +
                                 " into the new folder: " + errno_text(err));
        }
        ::chmod(to.c_str(), a.mode);  // mkdir applied the umask
        if (a.recorded && mode == CarryMode::kAll) journal->record(a.rel, true);
        continue;
      }
      if (a.recorded && mode == CarryMode::kAll) journal->record(a.rel, false);
      if (::linkat(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), 0) != 0) {
        const int err = errno;
        if (err == EEXIST || err == ENOENT) continue;  // replaced by new content, or gone
        fail_write(target, "cannot carry " + quoted_excerpt(a.rel, 200) +
                               " into the new folder: " + errno_text(err));
      }
    }
  }

  void write_manifest() {
    std::set<std::string> files, folders;
    for (const auto& f : journal->files()) {
      if (lstat_path(staging / f)) files.insert(f);
    }
    for (const auto& d : journal->folders()) {
      const auto st = lstat_path(staging / d);
      if (st && S_ISDIR(st->st_mode)) folders.insert(d);
    }
    const std::string text = manifest_text(folders, files);
    std::string tmp = (staging / kManifestFileName).string() + ".tmp-XXXXXX";
    const Fd fd(::mkstemp(tmp.data()));
    if (!fd.ok()) fail_write(target, "cannot write the manifest: " + errno_text(errno));
    if (!write_all(fd.get(), text) || ::fchmod(fd.get(), 0644) != 0 ||
        ::rename(tmp.c_str(), (staging / kManifestFileName).c_str()) != 0) {
      const int err = errno;
      ::unlink(tmp.c_str());
      fail_write(target, "cannot write the manifest: " + errno_text(err));
    }
  }

  // Swaps the staging folder into place; returns where the old folder went (empty: none).
  fs::path swap_in() {
    if (!lstat_path(target)) {
      if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, target.c_str(), RENAME_NOREPLACE) == 0) {
        return {};
      }
      if (errno == EINVAL || errno == ENOSYS) {
        if (::rename(staging.c_str(), target.c_str()) == 0) return {};
      }
      if (errno != EEXIST && errno != ENOTEMPTY) {
        fail_write(target, "cannot move the new folder into place: " + errno_text(errno));
      }
      // The folder appeared meanwhile: exchange with it below.
    }
    if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
      return staging;
    }
    if (errno != EINVAL && errno != ENOSYS) {
      fail_write(target, "cannot swap the new folder into place: " + errno_text(errno));
    }
    // A file system without RENAME_EXCHANGE: move the old folder aside, then the new one in. A run
    // killed in between leaves no folder at the target and the old one named "-old-", which the
    // next begin() moves back.
    std::string aside = (parent / (sibling_name(name, "old-") + "XXXXXX")).string();
    if (::mkdtemp(aside.data()) == nullptr) {
      fail_write(target, "cannot make room for the old folder: " + errno_text(errno));
    }
    if (::rename(target.c_str(), aside.c_str()) != 0) {
      const int err = errno;
      ::rmdir(aside.c_str());
      fail_write(target, "cannot move the old folder aside: " + errno_text(err));
    }
    if (::rename(staging.c_str(), target.c_str()) != 0) {
      const int err = errno;
      ::rename(aside.c_str(), target.c_str());
      fail_write(target, "cannot move the new folder into place: " + errno_text(err));
    }
    return aside;
  }

  // Retires what killed runs left beside the target (under the lock, so no live writer's).
  void clean_leftovers() {
    const Fd pfd(::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (!pfd.ok()) return;
    const std::string staging_prefix = sibling_name(name, "staging-");
    const std::string old_prefix = sibling_name(name, "old-");
    std::vector<std::string> leftovers;
    for (const std::string& entry : list_dir(pfd.get())) {
      if (entry.rfind(staging_prefix, 0) != 0 && entry.rfind(old_prefix, 0) != 0) continue;
      const auto st = lstat_at(pfd.get(), entry.c_str());
      if (st && S_ISDIR(st->st_mode)) leftovers.push_back(entry);
    }
    // An old folder moved aside with no new one in its place (see swap_in) goes back first.
    if (!lstat_path(target)) {
      for (const auto& entry : leftovers) {
        if (entry.rfind(old_prefix, 0) == 0 &&
            ::rename((parent / entry).c_str(), target.c_str()) == 0) {
          break;
        }
      }
    }
    for (const auto& entry : leftovers) {
      const fs::path p = parent / entry;
      if (!lstat_path(p)) continue;
      for (auto& w : retire(p, target)) warnings.push_back(std::move(w));
    }
  }
};

FolderTransaction::FolderTransaction(std::unique_ptr<State> state) : s_(std::move(state)) {}
FolderTransaction::FolderTransaction(FolderTransaction&&) noexcept = default;
FolderTransaction& FolderTransaction::operator=(FolderTransaction&&) noexcept = default;

fs::path resolve_output_folder(const fs::path& folder) {
  if (folder.empty()) throw InputError("error: expected an output folder, got ''");
  std::error_code ec;
  fs::path target = fs::weakly_canonical(fs::absolute(folder), ec);
  if (ec) target = fs::absolute(folder).lexically_normal();
  if (!target.has_filename()) target = target.parent_path();
  if (target == target.root_path() || !target.has_filename()) {
    throw InputError(folder.string() + ": error: cannot use the root folder as an output folder");
  }
  return target;
}

FolderTransaction FolderTransaction::begin(const fs::path& folder,
                                           FolderTransactionOptions options) {
  const fs::path target = resolve_output_folder(folder);
  const std::string shown = folder.string();
  std::error_code ec;
  const auto st = lstat_path(target);
  if (st && !S_ISDIR(st->st_mode)) {
    throw InputError(shown + ": error: the output path exists and is not a folder");
  }
  const fs::path cwd = fs::current_path(ec);
  if (!ec) {
    const auto rel = cwd.lexically_relative(target);
    if (!rel.empty() && *rel.begin() != "..") {
      throw InputError(shown + ": error: the output folder holds the working folder (" +
                       cwd.string() + "); run from elsewhere or choose another folder");
    }
  }
  if (target.filename().string().size() > NAME_MAX) {
    throw InputError(excerpt(shown, 200) + ": error: the folder's name is longer than " +
                     std::to_string(NAME_MAX) + " bytes");
  }
  auto s = std::make_unique<State>();
  s->target = target;
  s->parent = target.parent_path();
  s->name = target.filename().string();
  s->options = std::move(options);
  if (st) {
    const auto pst = lstat_path(s->parent);
    if (pst && pst->st_dev != st->st_dev) {
      throw InputError(shown +
                       ": error: the output folder is a mount point; choose a folder "
                       "inside it");
    }
  }
  s->lock.emplace(FolderLock::acquire(target, s->options.command));
  s->clean_leftovers();

  std::string staging = (s->parent / (sibling_name(s->name, "staging-") + "XXXXXX")).string();
  if (::mkdtemp(staging.data()) == nullptr) {
    fail_write(target, "cannot create the staging folder " + staging + ": " + errno_text(errno));
  }
  s->staging = staging;
  const auto now = lstat_path(target);
  ::chmod(staging.c_str(), now ? (now->st_mode & 07777) : (0777 & ~current_umask()));
  Fd jfd(::open((s->staging / kManifestFileName).c_str(),
                O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | O_NOFOLLOW, 0644));
  if (!jfd.ok() || !write_all(jfd.get(), std::string(kManifestHeader) + "\n")) {
    const int err = errno;
    const std::string msg = "cannot write the manifest: " + errno_text(err);
    retire(s->staging, target);
    fail_write(target, msg);
  }
  s->journal = std::make_unique<Journal>(s->staging, std::move(jfd));
  add_write_observer(s->journal.get());
  FolderTransaction tx(std::move(s));
  if (tx.s_->options.carry_outputs) tx.s_->carry(CarryMode::kAll);
  return tx;
}

FolderTransaction::~FolderTransaction() {
  if (!s_ || s_->committed) return;
  try {
    s_->stop_journal();
    retire(s_->staging, s_->target);
  } catch (...) {
    // Best effort: the next transaction on this folder retires what is left.
  }
}

const fs::path& FolderTransaction::staging() const { return s_->staging; }
const fs::path& FolderTransaction::target() const { return s_->target; }
const std::vector<std::string>& FolderTransaction::warnings() const { return s_->warnings; }

std::string FolderTransaction::to_target(std::string text) const {
  const std::string from = s_->staging.string(), to = s_->target.string();
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at)) {
    text.replace(at, from.size(), to);
    at += to.size();
  }
  return text;
}

void FolderTransaction::remove_outputs(const fs::path& relative) {
  const std::string prefix = relative.lexically_normal().generic_string();
  auto under = [&prefix](const std::string& rel) {
    return prefix.empty() || prefix == "." || rel == prefix ||
           (rel.size() > prefix.size() && rel.compare(0, prefix.size(), prefix) == 0 &&
            rel[prefix.size()] == '/');
  };
  auto& files = s_->journal->files();
  for (auto it = files.begin(); it != files.end();) {
    if (!under(*it)) {
      ++it;
      continue;
    }
    if (::unlink((s_->staging / *it).c_str()) != 0 && errno != ENOENT) {
      fail_write(s_->target,
                 "cannot remove " + quoted_excerpt(*it, 200) + ": " + errno_text(errno));
    }
    it = files.erase(it);
  }
  auto& folders = s_->journal->folders();
  // Deepest first (reverse lexicographic order puts "a/b" before "a"); a folder still holding
  // foreign entries stays.
  const std::vector<std::string> deepest_first(folders.rbegin(), folders.rend());
  for (const auto& rel : deepest_first) {
    if (under(rel) && ::rmdir((s_->staging / rel).c_str()) == 0) folders.erase(rel);
  }
}

std::vector<std::string> FolderTransaction::commit() {
  State& s = *s_;
  s.phase("staged");
  s.carry(CarryMode::kForeign);
  if (s.options.record_manifest) {
    s.write_manifest();
  } else if (::unlink((s.staging / kManifestFileName).c_str()) != 0) {
    fail_write(s.target, "cannot remove the journal: " + errno_text(errno));
  }
  s.phase("manifest");
  s.stop_journal();
  const std::set<std::string> written = s.journal->files();
  const fs::path old = s.swap_in();
  s.committed = true;
  s.phase("exchanged");
  std::vector<std::string> kept;
  if (!old.empty()) kept = retire(old, s.target, &written);
  s.phase("retired");
  s.lock.reset();
  return kept;
}

}  // namespace auvplan
