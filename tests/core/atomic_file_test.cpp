// SPDX-License-Identifier: MIT
#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"

namespace auvplan {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("auvplan-atomic-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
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

}  // namespace
}  // namespace auvplan
