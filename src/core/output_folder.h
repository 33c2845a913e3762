// SPDX-License-Identifier: MIT
// Output folders that change as a whole: every file a user or a reader opens in a result folder
// comes from one run, whatever happens to the run (killed, disk full, a second writer).
//
// A FolderTransaction on DIR
//   1. locks DIR (FolderLock: flock() on PARENT/.NAME.auvplan-lock, which says who holds it);
//   2. cleans up what a killed run left beside DIR (its staging folders, see retire below);
//   3. creates an empty staging folder PARENT/.NAME.auvplan-staging-XXXXXX, where the run writes
//      its files with write_file_atomically (every name is journalled into the staging folder's
//      manifest, .auvplan-manifest, before the file is created);
//   4. on commit(), hard-links into the staging folder every entry of DIR that auvplan did not
//   write
//      (a user's notes, a folder of their own: "foreign" entries; with carry_outputs also, at the
//      start, the files auvplan wrote before), writes the final manifest, swaps the two folders in
//      one step with renameat2(RENAME_EXCHANGE) (rename() when DIR does not exist yet), and retires
//      the old folder.
//
// Retiring a folder O against the folder T now at DIR removes from O only
//   - what O's manifest records auvplan writing there (and their PATH.tmp-XXXXXX temporaries),
//   - entries that are the same file (device and inode) as the entry at the same place in T (the
//     carried links: their data lives on in T),
//   - entries T's manifest records (files auvplan has replaced with new ones),
// then the folders this leaves empty (those O's manifest records or T also has). Nothing is ever
// removed by its name alone; whatever remains is kept, with a warning naming it.
// A run that dies before the swap leaves DIR untouched; one that dies after it leaves the new DIR;
// either way the next transaction on DIR retires the leftover staging folder.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace auvplan {

/// Name of the manifest file inside an output folder (one "file REL" or "dir REL" line each).
inline constexpr const char* kManifestFileName = ".auvplan-manifest";

/// The path an output folder is locked and written under: absolute, symbolic links resolved as far
/// as they exist, no trailing slash ("out/" and "./out" are "out"), so every writer of one folder
/// takes the same lock. Throws InputError for an empty path or the root folder.
std::filesystem::path resolve_output_folder(const std::filesystem::path& folder);

/// An exclusive, advisory lock on an output folder (which need not exist yet), held by this
/// process until destroyed; the kernel releases it when the process dies, so a killed run never
/// leaves a stale lock. Move-only.
class FolderLock {
 public:
  /// Locks `folder` (an absolute, normalised path with a parent) through flock() on
  /// PARENT/.NAME.auvplan-lock and writes into that file who holds it: pid, `command` and the UTC
  /// time. Does not wait: throws WriteError "FOLDER: error: cannot write: auvplan (pid P, since
  /// TIME: COMMAND) is writing this folder; try again when it has finished" when another process
  /// holds it, and WriteError for a lock file that cannot be created. Creates missing parents.
  static FolderLock acquire(const std::filesystem::path& folder, std::string_view command);

  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  /// Removes the lock file, releases the lock, and removes the parent folders acquire() created
  /// if they are still empty (a run that wrote nothing leaves nothing).
  ~FolderLock();

  /// The lock file's path.
  const std::filesystem::path& file() const { return file_; }

 private:
  FolderLock(int fd, std::filesystem::path file, std::vector<std::filesystem::path> created)
      : fd_(fd), file_(std::move(file)), created_(std::move(created)) {}
  int fd_ = -1;
  std::filesystem::path file_;
  std::vector<std::filesystem::path> created_;  // parent folders acquire() made, outermost first
};

/// The files and folders a manifest records auvplan writing, as relative paths with '/'.
struct Manifest {
  bool found = false;               // the folder has a manifest of this format
  std::set<std::string> files{};    // "result.json", "runs/amfa-000/path.csv"
  std::set<std::string> folders{};  // "runs", "runs/amfa-000"
};

/// Reads DIR/.auvplan-manifest. A missing, unreadable or foreign file gives found = false; lines
/// that are not a safe relative path (absolute, "..", empty parts) are ignored, so a hostile
/// manifest cannot name anything outside DIR.
Manifest read_manifest(const std::filesystem::path& dir);

/// Settings of a FolderTransaction.
struct FolderTransactionOptions {
  /// Also carry the files auvplan wrote into the folder before (they stay recorded as its own),
  /// at begin(), so the run can read and keep them (re-rendering figures, a report reusing
  /// results). Off: the new folder holds only what this run writes plus foreign entries.
  bool carry_outputs = false;
  /// Who is writing, for the lock file ("auvplan plan s.yaml -o out").
  std::string command{};
  /// Leave the manifest in the folder. Off for folders kept under version control (golden images
  /// that `compare --update` refreshes), where nothing is ever removed but what is replaced.
  bool record_manifest = true;
  /// Test seam: called at "staged" (before the final carry), "manifest" (manifest written),
  /// "exchanged" (folders swapped, old one not yet retired) and "retired". May throw or kill.
  std::function<void(std::string_view phase)> on_phase{};
};

/// One run's change of an output folder, as a whole (see the top of this file). Move-only.
class FolderTransaction {
 public:
  /// Starts replacing `folder` (created by commit() if missing): locks it, retires staging
  /// folders a killed run left beside it, and makes an empty staging folder (with the old
  /// outputs carried in when options.carry_outputs). Throws InputError when `folder` exists and
  /// is not a folder, is the root, a mount point, holds the working folder or has a name longer
  /// than NAME_MAX; WriteError when the lock is held or the staging folder cannot be made.
  static FolderTransaction begin(const std::filesystem::path& folder,
                                 FolderTransactionOptions options = {});

  FolderTransaction(FolderTransaction&&) noexcept;
  FolderTransaction& operator=(FolderTransaction&&) noexcept;
  FolderTransaction(const FolderTransaction&) = delete;
  FolderTransaction& operator=(const FolderTransaction&) = delete;
  /// Without commit(): retires the staging folder (the folder is left as it was); never throws.
  ~FolderTransaction();

  /// Where the run writes: the staging folder (absolute). Every file must be written with
  /// write_file_atomically (core/atomic_file.h), which journals it.
  const std::filesystem::path& staging() const;
  /// The folder being replaced (absolute, normalised).
  const std::filesystem::path& target() const;

  /// Removes every file and folder under `relative` (a path inside the staging folder, "" for
  /// all) that the manifest records auvplan writing, leaving foreign entries. For a run that
  /// replaces a part of a carried folder (a report re-planning one scenario).
  void remove_outputs(const std::filesystem::path& relative);

  /// Carries the foreign entries of the folder into the staging folder, writes the manifest and
  /// swaps the staging folder into place, then retires the old folder and releases the lock.
  /// Returns what retiring kept ("PATH: warning: kept …" lines). Throws WriteError when a step
  /// before the swap fails (the folder is then unchanged) or when the swap fails.
  std::vector<std::string> commit();

  /// `text` (a message) with the staging folder's path replaced by the target's, so a user reads
  /// the folder they named.
  std::string to_target(std::string text) const;

  /// What retiring a killed run's leftovers at begin() kept: "PATH: warning: kept …" lines for the
  /// user.
  const std::vector<std::string>& warnings() const;

 private:
  struct State;
  explicit FolderTransaction(std::unique_ptr<State> state);
  std::unique_ptr<State> s_;
};

}  // namespace auvplan
