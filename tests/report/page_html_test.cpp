// SPDX-License-Identifier: MIT
// Unit tests of the page pieces: Markdown tables, number formatting, figure references.
#include "report/page_html.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <span>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "report/model.h"
#include "report/page_content.h"
#include "report/page_markdown.h"

namespace auvplan::report {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& tag) {
  const fs::path dir =
      fs::temp_directory_path() / ("auvplan-page-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}
TEST(MarkdownTable, MergesHeadingRowsAndLeavesRowspansEmpty) {
  PageTable t;
  t.head = {{{.text = "Function", .rowspan = 2, .header = true},
             {.text = "AMFA", .colspan = 2, .header = true}},
            {{.text = "ours", .header = true}, {.text = "paper", .header = true, .paper = true}}};
  t.body = {{{.text = "Sphere", .rowspan = 2, .header = true},
             {.text = "1e-3", .best = true},
             {.text = "0", .paper = true}},
            {{.text = "a|b"}, {.text = "x", .href = "dir/f.png"}}};
  t.note = "A note.";
  EXPECT_EQ(markdown_table(t),
            "| Function | AMFA ours | AMFA paper |\n"
            "|---|---|---|\n"
            "| Sphere | **1e-3** | *0* |\n"
            "|  | a\\|b | [x](dir/f.png) |\n"
            "\n"
            "A note.\n\n");
}

TEST(Thousands, GroupsDigits) {
  EXPECT_EQ(thousands(0), "0");
  EXPECT_EQ(thousands(999), "999");
  EXPECT_EQ(thousands(60000), "60,000");
  EXPECT_EQ(thousands(1234567), "1,234,567");
}

TEST(VariantDescription, NamesTheOptionsThatDifferFromTheBase) {
  results::BenchSummaryInfo s;
  s.algorithms.push_back(
      {.label = "amfa",
       .id = "amfa",
       .name = "AMFA",
       .options = {
           {"population", "40"}, {"step", "per_coordinate"}, {"autonomous_flight", "true"}}});
  s.algorithms.push_back(
      {.label = "amfa-no-afs",
       .id = "amfa",
       .name = "amfa-no-afs",
       .options = {
           {"population", "40"}, {"step", "per_coordinate"}, {"autonomous_flight", "false"}}});
  EXPECT_EQ(variant_description(s, s.algorithms[0]), "the default AMFA");
  EXPECT_EQ(variant_description(s, s.algorithms[1]), "autonomous_flight = false");
}

TEST(ScenarioSettingsFacts, CountsSyntheticFeaturesInGoodEnglish) {
  auto bathymetry_fact = [](int random_seamounts) {
    ScenarioReport s;
    s.scenario.emplace();
    s.scenario->bathymetry = terrain::SyntheticSource{.random_seamounts = random_seamounts};
    for (const auto& [label, value] : scenario_settings_facts(s))
      if (label == "Bathymetry") return value;
    return std::string("no Bathymetry fact");
  };
  EXPECT_NE(bathymetry_fact(1).find(", 1 feature, "), std::string::npos) << bathymetry_fact(1);
  EXPECT_NE(bathymetry_fact(3).find(", 3 features, "), std::string::npos) << bathymetry_fact(3);
}

TEST(PngSize, ReadsTheHeaderAndRejectsOtherFiles) {
  const fs::path dir = fresh_dir("png");
  // The 8-byte signature, then an IHDR chunk header with width 640 and height 480.
  const unsigned char png[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13,
                               'I',  'H', 'D', 'R', 0,    0,    2,    0x80, 0, 0, 1, 0xe0};
  write_file_atomically(dir / "a.png", std::span<const unsigned char>(png, sizeof png));
  const auto size = png_size(dir / "a.png");
  ASSERT_TRUE(size);
  EXPECT_EQ(size->first, 640);
  EXPECT_EQ(size->second, 480);
  write_file_atomically(dir / "b.png", std::string("not a png at all, really not"));
  EXPECT_FALSE(png_size(dir / "b.png"));
  EXPECT_FALSE(png_size(dir / "missing.png"));
  const FigureRef f = make_figure_ref(dir, "missing.png", "T", "C");
  EXPECT_FALSE(f.exists);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace auvplan::report
