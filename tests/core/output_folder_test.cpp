// SPDX-License-Identifier: MIT
#include "core/output_folder.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"

namespace auvplan {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Every entry under `root` but the manifest: relative path -> content ("<dir>" for folders,
// "-> TARGET" for symbolic links).
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> out;
  std::error_code ec;
  if (!fs::exists(root, ec)) return out;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string rel = it->path().lexically_relative(root).generic_string();
    if (rel == kManifestFileName) continue;
    if (it->is_symlink()) {
      out[rel] = "-> " + fs::read_symlink(it->path()).string();
      it.disable_recursion_pending();
    } else if (it->is_directory()) {
      out[rel] = "<dir>";
    } else {
      out[rel] = read_file(it->path());
    }
  }
  return out;
}

// Entries beside `folder` that are not `folder` itself (staging folders, lock files).
std::vector<std::string> beside(const fs::path& folder) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(folder.parent_path())) {
    if (e.path().filename() != folder.filename()) out.push_back(e.path().filename().string());
  }
  return out;
}

void put(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// Throws a WriteError (or kills the process) before the Nth file write_file_atomically creates.
class FailAt : public WriteObserver {
 public:
  FailAt(int n, bool kill) : n_(n), kill_(kill) { add_write_observer(this); }
  ~FailAt() override { remove_write_observer(this); }
  FailAt(const FailAt&) = delete;
  FailAt& operator=(const FailAt&) = delete;
  void before_create(const fs::path& path, bool is_folder) override {
    if (is_folder || count_++ != n_) return;
    if (kill_) ::raise(SIGKILL);
    throw WriteError(path.string() + ": error: cannot write: No space left on device (injected)");
  }

 private:
  int n_;
  bool kill_;
  int count_ = 0;
};

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("auvplan-output-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
    out_ = root_ / "w" / "out";
    fs::create_directories(out_.parent_path());
  }
  void TearDown() override {
    ::umount2((root_ / "tmpfs").c_str(), MNT_DETACH);  // AFullDiskIs…; harmless elsewhere
    std::error_code ec;
    fs::remove_all(root_, ec);
  }

  // The first plan: tool files a, b, runs/x-000/path.csv, runs/x-001/path.csv.
  void write_old() {
    auto tx = FolderTransaction::begin(out_);
    write_file_atomically(tx.staging() / "result.json", std::string_view("old result"));
    write_file_atomically(tx.staging() / "figure.png", std::string_view("old figure"));
    write_file_atomically(tx.staging() / "runs/x-000/path.csv", std::string_view("old 0"));
    write_file_atomically(tx.staging() / "runs/x-001/path.csv", std::string_view("old 1"));
    tx.commit();
  }

  // The second plan writes result.json and one run only.
  void write_new(FolderTransaction& tx) {
    write_file_atomically(tx.staging() / "result.json", std::string_view("new result"));
    write_file_atomically(tx.staging() / "runs/x-000/path.csv", std::string_view("new 0"));
  }

  fs::path root_, out_;
};

TEST_F(OutputFolderTest, ANewFolderHoldsWhatWasWrittenAndNothingIsLeftBeside) {
  write_old();
  EXPECT_EQ(snapshot(out_), (std::map<std::string, std::string>{{"figure.png", "old figure"},
                                                                {"result.json", "old result"},
                                                                {"runs", "<dir>"},
                                                                {"runs/x-000", "<dir>"},
                                                                {"runs/x-000/path.csv", "old 0"},
                                                                {"runs/x-001", "<dir>"},
                                                                {"runs/x-001/path.csv", "old 1"}}));
  EXPECT_THAT(beside(out_), ::testing::IsEmpty());
  const Manifest m = read_manifest(out_);
  EXPECT_TRUE(m.found);
  EXPECT_EQ(m.files, (std::set<std::string>{"figure.png", "result.json", "runs/x-000/path.csv",
                                            "runs/x-001/path.csv"}));
  EXPECT_EQ(m.folders, (std::set<std::string>{"runs", "runs/x-000", "runs/x-001"}));
}

TEST_F(OutputFolderTest, ReplacingDropsOldOutputsAndKeepsWhatTheUserPutThere) {
  write_old();
  put(out_ / "notes.txt", "mine");
  put(out_ / "runs/survey-2024/notes.txt", "survey");  // named like a run folder
  put(out_ / "runs/x-001/remark.txt", "inside a run folder");
  auto tx = FolderTransaction::begin(out_);
  write_new(tx);
  const auto kept = tx.commit();
  EXPECT_EQ(snapshot(out_),
            (std::map<std::string, std::string>{{"notes.txt", "mine"},
                                                {"result.json", "new result"},
                                                {"runs", "<dir>"},
                                                {"runs/survey-2024", "<dir>"},
                                                {"runs/survey-2024/notes.txt", "survey"},
                                                {"runs/x-000", "<dir>"},
                                                {"runs/x-000/path.csv", "new 0"},
                                                {"runs/x-001", "<dir>"},
                                                {"runs/x-001/remark.txt", "inside a run folder"}}));
  EXPECT_THAT(beside(out_), ::testing::IsEmpty());
  EXPECT_THAT(kept, ::testing::IsEmpty());
}

TEST_F(OutputFolderTest, AFolderWithoutManifestLosesOnlyWhatIsReplaced) {
  put(out_ / "result.json", "legacy result");
  put(out_ / "metrics.md", "a user's file named like an output");
  put(out_ / "runs/survey-2024/notes.txt", "survey");
  auto tx = FolderTransaction::begin(out_);
  write_new(tx);
  tx.commit();
  const auto s = snapshot(out_);
  EXPECT_EQ(s.at("result.json"), "new result");
  EXPECT_EQ(s.at("metrics.md"), "a user's file named like an output");
  EXPECT_EQ(s.at("runs/survey-2024/notes.txt"), "survey");
  EXPECT_THAT(beside(out_), ::testing::IsEmpty());
}

TEST_F(OutputFolderTest, SymbolicLinksAndEmptyFoldersOfTheUserAreCarriedAsThey) {
  write_old();
  fs::create_directories(out_ / "empty");
  fs::create_symlink("/nonexistent/target", out_ / "link");
  auto tx = FolderTransaction::begin(out_);
  write_new(tx);
  tx.commit();
  const auto s = snapshot(out_);
  EXPECT_EQ(s.at("empty"), "<dir>");
  EXPECT_EQ(s.at("link"), "-> /nonexistent/target");
}

TEST_F(OutputFolderTest, AWriterFailingAtEveryFileLeavesTheOldFolderAsItWas) {
  write_old();
  put(out_ / "notes.txt", "mine");
  const auto before = snapshot(out_);
  for (int n = 0; n < 2; ++n) {
    {
      FailAt fail(n, false);
      auto tx = FolderTransaction::begin(out_);
      EXPECT_THROW(write_new(tx), WriteError);
    }
    EXPECT_EQ(snapshot(out_), before) << "failing at file " << n;
    EXPECT_THAT(beside(out_), ::testing::IsEmpty()) << "failing at file " << n;
  }
}

TEST_F(OutputFolderTest, ATransactionNotCommittedChangesNothing) {
  write_old();
  const auto before = snapshot(out_);
  {
    auto tx = FolderTransaction::begin(out_);
    write_new(tx);
  }
  EXPECT_EQ(snapshot(out_), before);
  EXPECT_THAT(beside(out_), ::testing::IsEmpty());
  {
    auto tx = FolderTransaction::begin(root_ / "never");
    write_file_atomically(tx.staging() / "a.txt", std::string_view("x"));
  }
  EXPECT_FALSE(fs::exists(root_ / "never"));
}

TEST_F(OutputFolderTest, CarryingOutputsKeepsThemRecordedAndRemoveOutputsSparesTheUsers) {
  write_old();
  put(out_ / "runs/x-001/remark.txt", "mine");
  auto tx = FolderTransaction::begin(out_, {.carry_outputs = true});
  EXPECT_EQ(read_file(tx.staging() / "figure.png"), "old figure");
  tx.remove_outputs("runs");
  EXPECT_FALSE(fs::exists(tx.staging() / "runs/x-000"));
  EXPECT_EQ(read_file(tx.staging() / "runs/x-001/remark.txt"), "mine");
  write_file_atomically(tx.staging() / "runs/x-002/path.csv", std::string_view("new 2"));
  tx.commit();
  const auto s = snapshot(out_);
  EXPECT_EQ(s.at("figure.png"), "old figure");
  EXPECT_EQ(s.at("runs/x-002/path.csv"), "new 2");
  EXPECT_EQ(s.at("runs/x-001/remark.txt"), "mine");
  EXPECT_EQ(s.count("runs/x-000"), 0u);
  EXPECT_EQ(s.count("runs/x-001/path.csv"), 0u);
  const Manifest m = read_manifest(out_);
  EXPECT_EQ(m.files, (std::set<std::string>{"figure.png", "result.json", "runs/x-002/path.csv"}));
}

// Golden folders under version control: files are replaced, nothing else changes, no manifest.
TEST_F(OutputFolderTest, WithoutAManifestOnlyReplacedFilesChange) {
  put(out_ / "a.png", "old a");
  put(out_ / "b.png", "old b");
  auto tx = FolderTransaction::begin(out_, {.carry_outputs = true, .record_manifest = false});
  write_file_atomically(tx.staging() / "a.png", std::string_view("new a"));
  const auto kept = tx.commit();
  EXPECT_EQ(snapshot(out_),
            (std::map<std::string, std::string>{{"a.png", "new a"}, {"b.png", "old b"}}));
  EXPECT_FALSE(fs::exists(out_ / kManifestFileName));
  EXPECT_THAT(beside(out_), ::testing::IsEmpty());
  EXPECT_THAT(kept, ::testing::IsEmpty());
}

// A run that fails before committing leaves not even the parent folders the lock needed.
TEST_F(OutputFolderTest, AFailedRunLeavesNoNewParentFolders) {
  {
    auto tx = FolderTransaction::begin(root_ / "new" / "deep" / "out");
    write_file_atomically(tx.staging() / "a.txt", std::string_view("x"));
  }
  EXPECT_FALSE(fs::exists(root_ / "new"));
  {
    auto tx = FolderTransaction::begin(root_ / "new" / "deep" / "out");
    write_file_atomically(tx.staging() / "a.txt", std::string_view("x"));
    tx.commit();
  }
  EXPECT_EQ(read_file(root_ / "new" / "deep" / "out" / "a.txt"), "x");
}

TEST_F(OutputFolderTest, TemporariesOfAKilledWriteAreRemovedOnlyForRecordedNames) {
  write_old();
  // What a run killed inside write_file_atomically leaves: a staging folder with a temporary.
  const fs::path staging = out_.parent_path() / ".out.auvplan-staging-AbC123";
  put(staging / kManifestFileName, "auvplan-manifest 1\nfile result.json\nfile half");
  put(staging / "result.json.tmp-Zx81Qa", "half a file");
  put(staging / "half", "the journal line was cut, so this was never created by auvplan");
  put(out_ / "figure.png.tmp-q1w2e3", "debris of a recorded name");
  put(out_ / "mine.tmp-q1w2e3", "a user's file named like debris");
  auto tx = FolderTransaction::begin(out_);
  EXPECT_FALSE(fs::exists(staging / "result.json.tmp-Zx81Qa"));
  EXPECT_TRUE(fs::exists(staging / "half"));
  ASSERT_EQ(tx.warnings().size(), 1u);
  EXPECT_THAT(tx.warnings()[0], HasSubstr("kept 1 entry that auvplan did not write ('half')"));
  write_new(tx);
  tx.commit();
  const auto s = snapshot(out_);
  EXPECT_EQ(s.count("figure.png.tmp-q1w2e3"), 0u);
  EXPECT_EQ(s.at("mine.tmp-q1w2e3"), "a user's file named like debris");
}

TEST_F(OutputFolderTest, AHostileManifestCannotReachOutsideTheFolder) {
  put(root_ / "victim.txt", "outside");
  put(root_ / "elsewhere/victim.txt", "behind a link");
  fs::create_directories(out_);
  fs::create_directory_symlink(root_ / "elsewhere", out_ / "link");
  put(out_ / kManifestFileName,
      "auvplan-manifest 1\nfile ../victim.txt\nfile " + (root_ / "victim.txt").string() +
          "\nfile link/victim.txt\nfile ./x/../../victim.txt\ndir link\n");
  auto tx = FolderTransaction::begin(out_);
  write_new(tx);
  tx.commit();
  EXPECT_EQ(read_file(root_ / "victim.txt"), "outside");
  EXPECT_EQ(read_file(root_ / "elsewhere/victim.txt"), "behind a link");
  EXPECT_TRUE(fs::is_symlink(out_ / "link"));
}

TEST_F(OutputFolderTest, TheLockSaysWhoHoldsItAndGoesWithTheHolder) {
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      const FolderLock lock = FolderLock::acquire(out_, "auvplan plan a.yaml -o out");
      const char c = 'x';
      if (::write(ready[1], &c, 1) != 1) ::_exit(3);
      ::pause();
    } catch (...) {
      ::_exit(2);
    }
    ::_exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  try {
    auto tx = FolderTransaction::begin(out_);
    FAIL() << "expected the lock to be held";
  } catch (const WriteError& e) {
    EXPECT_THAT(e.what(), HasSubstr(out_.string() + ": error: cannot write: auvplan (pid " +
                                    std::to_string(child) + ", since "));
    EXPECT_THAT(e.what(),
                HasSubstr("auvplan plan a.yaml -o out) is writing this folder; try again when "
                          "it has finished"));
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ::close(ready[0]);
  ::close(ready[1]);
  // The kernel released the dead holder's lock: the folder can be written now.
  auto tx = FolderTransaction::begin(out_);
  write_new(tx);
  tx.commit();
  EXPECT_EQ(read_file(out_ / "result.json"), "new result");
  EXPECT_THAT(beside(out_), ::testing::IsEmpty());
}

TEST_F(OutputFolderTest, TwoLocksInOneProcessExcludeEachOther) {
  const FolderLock a = FolderLock::acquire(out_, "first");
  EXPECT_THROW(FolderLock::acquire(out_, "second"), WriteError);
  EXPECT_NO_THROW(FolderLock::acquire(root_ / "other", "third"));
}

TEST_F(OutputFolderTest, RefusesPathsItMustNotSwap) {
  put(root_ / "file", "x");
  EXPECT_THROW(FolderTransaction::begin(root_ / "file"), InputError);
  EXPECT_THROW(FolderTransaction::begin("/"), InputError);
  const fs::path cwd = fs::current_path();
  fs::create_directories(out_ / "inner");
  fs::current_path(out_ / "inner");
  EXPECT_THROW(FolderTransaction::begin(out_), InputError);
  fs::current_path(cwd);
}

// Kills a child process at every file and every phase of a second transaction; the folder must be
// wholly old or wholly new afterwards, the user's files intact, and the next transaction must
// leave nothing beside it.
TEST_F(OutputFolderTest, KilledAtAnyPointTheFolderIsWhollyOldOrWhollyNew) {
  write_old();
  put(out_ / "notes.txt", "mine");
  put(out_ / "runs/survey-2024/notes.txt", "survey");
  const auto old_state = snapshot(out_);
  std::map<std::string, std::string> new_state;
  {
    // The expected new state, made in a copy.
    const fs::path copy = root_ / "expected" / "w" / "out";
    fs::create_directories(copy.parent_path());
    fs::copy(out_, copy, fs::copy_options::recursive);
    auto tx = FolderTransaction::begin(copy);
    write_new(tx);
    tx.commit();
    new_state = snapshot(copy);
  }
  const std::vector<std::string> phases = {"", "staged", "manifest", "exchanged", "retired"};
  int saw_old = 0, saw_new = 0;
  for (int point = 0; point < 2 + static_cast<int>(phases.size()); ++point) {
    const int file = point < 2 ? point : -1;
    const std::string phase = point < 2 ? "" : phases[point - 2];
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      FailAt fail(file, true);
      FolderTransactionOptions o;
      o.on_phase = [&phase](std::string_view p) {
        if (p == phase) ::raise(SIGKILL);
      };
      auto tx = FolderTransaction::begin(out_, o);
      write_new(tx);
      tx.commit();
      ::_exit(0);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    const bool killed = WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
    EXPECT_TRUE(killed || phase.empty()) << "point " << point;
    const auto now = snapshot(out_);
    const bool is_old = now == old_state, is_new = now == new_state;
    EXPECT_TRUE(is_old || is_new) << "killed at point " << point << " (file " << file << ", phase '"
                                  << phase << "')";
    saw_old += is_old;
    saw_new += is_new;
    {
      auto cleanup = FolderTransaction::begin(out_);
      EXPECT_THAT(cleanup.warnings(), ::testing::IsEmpty()) << "point " << point;
    }
    EXPECT_EQ(snapshot(out_), now) << "point " << point;
    EXPECT_THAT(beside(out_), ::testing::IsEmpty()) << "point " << point;
    // Back to the old state for the next point.
    if (is_new) {
      fs::remove_all(out_);
      write_old();
      put(out_ / "notes.txt", "mine");
      put(out_ / "runs/survey-2024/notes.txt", "survey");
      ASSERT_EQ(snapshot(out_), old_state);
    }
  }
  EXPECT_GT(saw_old, 0);
  EXPECT_GT(saw_new, 0);
}

// A full disk: a tmpfs of 64 KiB (needs root to mount; skipped otherwise).
TEST_F(OutputFolderTest, AFullDiskIsAWriteErrorAndTheOldFolderStays) {
  const fs::path mnt = root_ / "tmpfs";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=64k") != 0) {
    GTEST_SKIP() << "cannot mount a tmpfs (not root?)";
  }
  const fs::path out = mnt / "out";
  {
    auto tx = FolderTransaction::begin(out);
    write_file_atomically(tx.staging() / "result.json", std::string(20000, 'o'));
    tx.commit();
  }
  const auto before = snapshot(out);
  try {
    auto tx = FolderTransaction::begin(out);
    for (int i = 0; i < 10; ++i) {
      write_file_atomically(tx.staging() / fmt::format("f{}", i), std::string(20000, 'n'));
    }
    tx.commit();
    ADD_FAILURE() << "expected the disk to fill";
  } catch (const WriteError& e) {
    EXPECT_THAT(e.what(), HasSubstr("No space left on device"));
  }
  EXPECT_EQ(snapshot(out), before);
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(mnt)) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"out"});
}

}  // namespace
}  // namespace auvplan
