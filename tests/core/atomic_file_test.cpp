// SPDX-License-Identifier: MIT
#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include <gmock/gmock.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace auvplan {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("auvplan-atomic-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(AtomicFileTest, WritesCreatesParentsAndLeavesNoTemporaries) {
  const fs::path file = dir_ / "a" / "b" / "out.txt";
  write_file_atomically(file, std::string_view("hello"));
  EXPECT_EQ(read_file(file), "hello");
  write_file_atomically(file, std::string_view("replaced"));
  EXPECT_EQ(read_file(file), "replaced");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(file.parent_path())) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST_F(AtomicFileTest, ReadingAMissingFileIsAnInputError) {
  EXPECT_THROW(read_file(dir_ / "missing.yaml"), InputError);
  fs::create_directories(dir_);
  EXPECT_THROW(read_file(dir_), InputError);
}

TEST_F(AtomicFileTest, FailureNamesThePath) {
  fs::create_directories(dir_);
  const fs::path blocked = dir_ / "file";
  write_file_atomically(blocked, std::string_view("x"));
  try {
    write_file_atomically(blocked / "child.txt", std::string_view("y"));  // parent is a file
    FAIL() << "expected an exception";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("child.txt"), std::string::npos) << e.what();
  }
}

TEST_F(AtomicFileTest, ReadingAFifoFailsAtOnceInsteadOfBlocking) {
  fs::create_directories(dir_);
  const fs::path fifo = dir_ / "scenario.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    read_file(fifo);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), fifo.string() + ": error: cannot read: not a regular file");
  }
  try {
    read_file(dir_);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir_.string() + ": error: cannot read: is a directory");
  }
}

TEST_F(AtomicFileTest, ReadingMoreThanTheLimitNamesBothSizes) {
  const fs::path file = dir_ / "big.json";
  write_file_atomically(file, std::string(3000, 'x'));
  EXPECT_EQ(read_file(file, 3000).size(), 3000u);
  try {
    read_file(file, 2048);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        file.string() + ": error: cannot read: 2.9 KiB, more than the 2.0 KiB this file may hold");
  }
}

TEST_F(AtomicFileTest, AWriteFailureIsAWriteError) {
  fs::create_directories(dir_);
  write_file_atomically(dir_ / "file", std::string_view("x"));
  EXPECT_THROW(write_file_atomically(dir_ / "file" / "child.txt", std::string_view("y")),
               WriteError);
}

// Observers hear of every missing folder and then the file, before they exist.
TEST_F(AtomicFileTest, ObserversHearOfFoldersAndFilesBeforeTheyExist) {
  struct Recorder : WriteObserver {
    std::vector<std::string> seen;
    void before_create(const fs::path& p, bool is_folder) override {
      seen.push_back((is_folder ? "dir " : "file ") + p.lexically_relative(root).string() +
                     (fs::exists(p) ? " (exists)" : ""));
    }
    fs::path root;
  } recorder;
  recorder.root = dir_;
  fs::create_directories(dir_);
  add_write_observer(&recorder);
  write_file_atomically(dir_ / "a" / "b" / "c.txt", std::string_view("x"));
  remove_write_observer(&recorder);
  write_file_atomically(dir_ / "a" / "d.txt", std::string_view("x"));
  EXPECT_EQ(recorder.seen, (std::vector<std::string>{"dir a", "dir a/b", "file a/b/c.txt"}));
}

}  // namespace
}  // namespace auvplan
