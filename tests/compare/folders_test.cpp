// SPDX-License-Identifier: MIT
// Folder pairing, outputs (diff images, HTML, compare.json) and blessing, on hand-made PNGs.
#include "compare/folders.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"

namespace auvplan::compare {
namespace {

namespace fs = std::filesystem;
using render::Color;
using render::Image;

// A temporary folder per test, removed afterwards.
class CompareFolders : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("auvplan-compare-" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(golden());
    fs::create_directories(fresh());
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(root_);
  }
  fs::path golden() const { return root_ / "golden"; }
  fs::path fresh() const { return root_ / "new"; }

  static Image picture(int dot_x) {
    Image im(40, 30, Color::rgb8(240, 240, 240));
    for (int y = 10; y < 16; ++y)
      for (int x = dot_x; x < dot_x + 6; ++x) im.set(x, y, Color::rgb8(200, 0, 0));
    return im;
  }
  static void put(const fs::path& file, const Image& im) { render::write_png(file, im); }
  static void put(const fs::path& file, const std::string& text) {
    write_file_atomically(file, text);
  }

  fs::path root_;
};

// Tags of a page written as XHTML-style HTML: every element closed, in order.
::testing::AssertionResult well_formed(const std::string& html) {
  std::vector<std::string> stack;
  const std::regex tag(R"(<(/?)([a-zA-Z][a-zA-Z0-9]*)([^>]*)>)");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), tag); it != std::sregex_iterator();
       ++it) {
    const std::string name = (*it)[2];
    const std::string rest = (*it)[3];
    if ((*it)[1] == "/") {
      if (stack.empty() || stack.back() != name) {
        return ::testing::AssertionFailure() << "unbalanced </" << name << ">";
      }
      stack.pop_back();
    } else if (rest.empty() || rest.back() != '/') {
      stack.push_back(name);
    }
  }
  if (!stack.empty()) return ::testing::AssertionFailure() << "unclosed <" << stack.back() << ">";
  return ::testing::AssertionSuccess();
}

std::vector<std::string> image_sources(const std::string& html) {
  std::vector<std::string> out;
  const std::regex src(R"re(<img src="([^"]+)")re");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), src); it != std::sregex_iterator();
       ++it) {
    out.push_back((*it)[1]);
  }
  return out;
}

TEST_F(CompareFolders, PairsByRelativePathAndClassifies) {
  put(golden() / "a" / "same.png", picture(5));
  put(fresh() / "a" / "same.png", picture(5));
  put(golden() / "a" / "moved.png", picture(5));
  put(fresh() / "a" / "moved.png", picture(20));
  put(golden() / "gone.png", picture(5));
  put(fresh() / "b" / "new.png", picture(5));
  put(golden() / "a" / "result.json",
      std::string(R"({"cost": 1.0, "timing": {"total_seconds": 3}})"));
  put(fresh() / "a" / "result.json",
      std::string(R"({"cost": 1.5, "timing": {"total_seconds": 9}})"));
  put(fresh() / "notes.txt", std::string("not compared"));
  put(fresh() / "half.png.tmp-abc123", std::string("an interrupted write"));

  const CompareReport r = compare_folders(golden(), fresh(), {});
  ASSERT_EQ(r.figures.size(), 4u);
  EXPECT_EQ(r.figures[0].name, "a/moved.png");
  EXPECT_EQ(r.figures[0].status, EntryStatus::kFail);
  EXPECT_EQ(r.figures[0].diff_file, "diff/a/moved.diff.png");
  EXPECT_EQ(r.figures[0].diff.width(), 40);
  EXPECT_EQ(r.figures[1].name, "a/same.png");
  EXPECT_EQ(r.figures[1].status, EntryStatus::kPass);
  EXPECT_TRUE(r.figures[1].diff.empty());
  EXPECT_EQ(r.figures[2].name, "b/new.png");
  EXPECT_EQ(r.figures[2].status, EntryStatus::kExtra);
  EXPECT_EQ(r.figures[3].name, "gone.png");
  EXPECT_EQ(r.figures[3].status, EntryStatus::kMissing);
  ASSERT_EQ(r.results.size(), 1u);
  EXPECT_EQ(r.results[0].status, EntryStatus::kFail);
  ASSERT_EQ(r.results[0].comparison.changes.size(), 1u);
  EXPECT_EQ(r.results[0].comparison.changes[0].path, "cost");
  EXPECT_EQ(r.failures(), 4);

  const std::string table = compare_table(r);
  EXPECT_THAT(table, ::testing::HasSubstr("FAIL     a/moved.png"));
  EXPECT_THAT(table, ::testing::HasSubstr("MISSING  gone.png"));
  EXPECT_THAT(table, ::testing::HasSubstr("EXTRA    b/new.png"));
  EXPECT_THAT(table, ::testing::HasSubstr("cost: 1.0 -> 1.5"));
  EXPECT_THAT(table, ::testing::HasSubstr("compare: 4 figures (1 pass, 1 fail, 1 missing, 1 "
                                          "extra), 1 result files (0 pass, 1 fail"));
}

TEST_F(CompareFolders, WritesDiffImagesPageAndSummary) {
  put(golden() / "x" / "fig one.png", picture(5));
  put(fresh() / "x" / "fig one.png", picture(25));
  put(golden() / "ok.png", picture(5));
  put(fresh() / "ok.png", picture(5));
  put(fresh() / "extra.png", picture(5));
  const fs::path out = fresh() / "compare";
  CompareOptions options;
  options.exclude.push_back(out);
  const CompareReport r = compare_folders(golden(), fresh(), options);
  write_compare_outputs(r, out);

  const Image diff = render::read_png(out / "diff" / "x" / "fig one.diff.png");
  EXPECT_EQ(diff.width(), 40);
  const std::string html = read_file(out / "index.html");
  EXPECT_TRUE(well_formed(html));
  EXPECT_THAT(html, ::testing::Not(::testing::HasSubstr("http")));
  const auto sources = image_sources(html);
  // golden + new + diff of the failing figure, new of the extra one.
  ASSERT_EQ(sources.size(), 4u);
  for (const auto& s : sources) {
    std::string path = std::regex_replace(s, std::regex("%20"), " ");
    EXPECT_TRUE(fs::is_regular_file(out / path)) << s;
    EXPECT_FALSE(fs::path(s).is_absolute()) << s;
  }
  const auto j = nlohmann::json::parse(read_file(out / "compare.json"));
  EXPECT_EQ(j["format"], "auvplan.compare");
  EXPECT_EQ(j["pass"], false);
  EXPECT_EQ(j["failures"], 2);
  ASSERT_EQ(j["figures"].size(), 3u);
  EXPECT_EQ(j["figures"][1]["name"], "ok.png");
  EXPECT_EQ(j["figures"][1]["status"], "pass");
  EXPECT_EQ(j["figures"][2]["diff"], "diff/x/fig one.diff.png");
  EXPECT_GT(j["figures"][2]["metrics"]["largest_cluster"].get<int>(), 12);

  // A second comparison sees the first one's output folder as output, not as new figures, and
  // clears the stale heat map when the figure now passes.
  put(fresh() / "x" / "fig one.png", picture(5));
  const CompareReport again = compare_folders(golden(), fresh(), {});
  EXPECT_EQ(again.figures.size(), 3u);
  write_compare_outputs(again, out);
  EXPECT_FALSE(fs::exists(out / "diff" / "x" / "fig one.diff.png"));
}

TEST_F(CompareFolders, BadInputIsReportedBeforeAnythingIsWritten) {
  put(golden() / "a.png", picture(5));
  EXPECT_THAT([&] { compare_folders(golden(), root_ / "nope", {}); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::HasSubstr("nope: error: new folder does not exist")));
  EXPECT_THAT([&] { compare_folders(golden(), golden() / ".." / "golden", {}); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::HasSubstr("golden and new are the same folder")));
  put(fresh() / "a.png", std::string("this is not a PNG"));
  EXPECT_THAT([&] { compare_folders(golden(), fresh(), {}); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("a.png: error:")));
  put(fresh() / "a.png", picture(5));
  put(fresh() / "result.json", std::string("{ broken"));
  EXPECT_THAT([&] { compare_folders(golden(), fresh(), {}); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::HasSubstr("result.json: error: not valid JSON")));
  fs::remove(fresh() / "result.json");
  fs::remove(fresh() / "a.png");
  fs::remove(golden() / "a.png");
  EXPECT_THAT([&] { compare_folders(golden(), fresh(), {}); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("nothing to compare")));
}

TEST_F(CompareFolders, UpdateCopiesOnlyTheSelectedFiles) {
  put(golden() / "a.png", picture(5));
  put(fresh() / "a.png", picture(20));
  put(golden() / "b.png", picture(5));
  put(fresh() / "b.png", picture(22));
  put(golden() / "same.png", picture(5));
  put(fresh() / "same.png", picture(5));
  put(golden() / "gone.png", picture(5));
  CompareReport r = compare_folders(golden(), fresh(), {});
  EXPECT_THAT(select_for_update(r, {}), ::testing::ElementsAre("a.png", "b.png"));
  EXPECT_THAT(select_for_update(r, {"b.png"}), ::testing::ElementsAre("b.png"));
  EXPECT_THAT(select_for_update(r, {"*"}), ::testing::ElementsAre("a.png", "b.png", "same.png"));
  EXPECT_THAT([&] { select_for_update(r, {"c.png"}); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::StrEq("--update: 'c.png' matches no compared figure or result file")));
  EXPECT_THAT([&] { select_for_update(r, {"gone.png"}); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::HasSubstr("exists only in the golden folder")));

  r.updated = {"b.png"};
  const fs::path out = root_ / "out";
  write_compare_outputs(r, out);
  CompareReport copy = r;
  copy.updated.clear();
  update_golden(copy, {"b.png"});
  EXPECT_THAT(copy.updated, ::testing::ElementsAre("b.png"));
  EXPECT_EQ(read_file(golden() / "b.png"), read_file(fresh() / "b.png"));
  EXPECT_NE(read_file(golden() / "a.png"), read_file(fresh() / "a.png"));
  // The page shows the replaced golden image from its own copy.
  EXPECT_EQ(render::read_png(out / "replaced" / "b.png"), picture(5));
  EXPECT_THAT(read_file(out / "index.html"), ::testing::HasSubstr("src=\"replaced/b.png\""));
  const CompareReport after = compare_folders(golden(), fresh(), {});
  EXPECT_EQ(after.figures[1].status, EntryStatus::kPass);
}

TEST(CompareOptions, DiffFileNames) {
  EXPECT_EQ(diff_file_name("a/b.png"), "diff/a/b.diff.png");
  EXPECT_EQ(diff_file_name("C.PNG"), "diff/C.diff.png");
  EXPECT_EQ(to_string(EntryStatus::kMissing), "missing");
}

}  // namespace
}  // namespace auvplan::compare
