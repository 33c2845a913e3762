// SPDX-License-Identifier: MIT
// The report page in a real browser (issue 15): headless Chromium loads a small report and the
// test checks that every figure loaded and shows something where it sits on the page.
//
// How: the report of scenarios/tiny-ridge.yaml (one run, a second or so) is built into a temporary
// folder. A probe copy of index.html beside it differs only in loading every image eagerly and in
// one inline script that, on the load event, lists each image's src, complete flag, natural size
// and its box on the page in a <pre id="auvplan-browser-check">. Chromium's --dump-dom gives that
// list: each figure must be complete with the natural size of its PNG. A --screenshot of the same
// probe at the same window size must not be blank inside each figure's box: at least
// kMinInkFraction of its pixels darker than near-white. Missing chromium is a failure, not a skip
// (scripts/setup.sh installs Debian's chromium). A control page with a missing image checks that
// the probe does report a broken one.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/build_report.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "render/image.h"

namespace auvplan::app {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = AUVPLAN_SOURCE_DIR;

// A figure's box counts as drawn when this share of its pixels is not near-white. Every figure has
// a header, axes and data; the sparsest, the timing chart of a single run, measured 4.4 %. A
// blank image has none, and a broken-image icon (16 px) covers under 0.3 % of a figure's box.
constexpr double kMinInkFraction = 0.01;
// The browser window: wide enough for the two-column figure grid, tall enough that every figure
// of the tiny report is inside the screenshot.
constexpr int kWindowWidth = 1200, kWindowHeight = 3000;

// Lists every image once the page has loaded (see the file comment).
constexpr const char* kProbeScript = R"js(<script>
window.addEventListener("load", () => {
  const rows = [];
  for (const img of document.images) {
    const r = img.getBoundingClientRect();
    rows.push([img.getAttribute("src"), img.complete, img.naturalWidth, img.naturalHeight,
               Math.round(r.left + scrollX), Math.round(r.top + scrollY),
               Math.round(r.width), Math.round(r.height)].join(" "));
  }
  const pre = document.createElement("pre");
  pre.id = "auvplan-browser-check";
  pre.textContent = rows.join("\n");
  document.body.appendChild(pre);
});
</script>
)js";

struct ImageProbe {
  std::string src;
  bool complete = false;
  int natural_width = 0, natural_height = 0;
  int x = 0, y = 0, width = 0, height = 0;  // CSS px of the page (device scale 1)
};

bool have_chromium() { return std::system("chromium --version > /dev/null 2>&1") == 0; }

// Runs headless Chromium on `page` with `what` (--dump-dom or --screenshot=FILE); stdout to
// `out`. Returns the exit status.
int chromium(const fs::path& page, const std::string& what, const fs::path& out,
             const fs::path& profile) {
  const std::string cmd = fmt::format(
      "timeout 120 chromium --headless --disable-gpu --no-sandbox --hide-scrollbars "
      "--user-data-dir='{}' --window-size={},{} --virtual-time-budget=10000 {} 'file://{}' "
      "> '{}' 2> '{}.log'",
      profile.string(), kWindowWidth, kWindowHeight, what, page.string(), out.string(),
      out.string());
  return std::system(cmd.c_str());
}

// The probe's list from a dumped DOM.
std::vector<ImageProbe> parse_probe(const std::string& dom) {
  const std::string open = "<pre id=\"auvplan-browser-check\">";
  const auto at = dom.find(open);
  if (at == std::string::npos) return {};
  const auto end = dom.find("</pre>", at);
  std::istringstream in(dom.substr(at + open.size(), end - at - open.size()));
  std::vector<ImageProbe> out;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    ImageProbe p;
    std::string complete;
    row >> p.src >> complete >> p.natural_width >> p.natural_height >> p.x >> p.y >> p.width >>
        p.height;
    if (!row.fail()) {
      p.complete = complete == "true";
      out.push_back(p);
    }
  }
  return out;
}

// index.html with eager images and the probe script.
std::string probe_page(std::string html) {
  for (auto at = html.find("loading=\"lazy\""); at != std::string::npos;
       at = html.find("loading=\"lazy\"", at)) {
    html.replace(at, 14, "loading=\"eager\"");
  }
  const auto body = html.rfind("</body>");
  if (body != std::string::npos) html.insert(body, kProbeScript);
  return html;
}

// Share of the pixels inside the box (inset by 2 px, clipped to the image) that are not
// near-white.
double ink_fraction(const render::Image& shot, const ImageProbe& p) {
  long ink = 0, all = 0;
  for (int y = std::max(0, p.y + 2); y < std::min(shot.height(), p.y + p.height - 2); ++y) {
    for (int x = std::max(0, p.x + 2); x < std::min(shot.width(), p.x + p.width - 2); ++x) {
      const std::uint8_t* px = shot.at(x, y);
      ++all;
      ink += (px[0] < 235 || px[1] < 235 || px[2] < 235) ? 1 : 0;
    }
  }
  return all > 0 ? static_cast<double>(ink) / static_cast<double>(all) : 0.0;
}

class ReportInBrowser : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("auvplan-browser-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ReportInBrowser, EveryFigureLoadsAndIsDrawnWhereItSits) {
  ASSERT_TRUE(have_chromium())
      << "chromium not found: this test needs Debian's chromium package (scripts/setup.sh)";
  ReportOptions o;
  o.scenarios = {kSource / "scenarios/tiny-ridge.yaml"};
  o.output_dir = dir_ / "report";
  o.threads = 2;
  o.runs = 1;
  o.progress = {.style = ProgressStyle::kSilent, .out = nullptr};
  o.command = "auvplan report scenarios/tiny-ridge.yaml --runs 1";
  const ReportOutcome outcome = build_report(o);
  ASSERT_EQ(outcome.model.scenarios.size(), 1u);
  const auto& figures = outcome.model.scenarios[0].figures;
  ASSERT_GE(figures.size(), 4u);

  const fs::path probe = o.output_dir / "browser-probe.html";
  write_file_atomically(probe, probe_page(read_file(o.output_dir / "index.html")));
  ASSERT_EQ(chromium(probe, "--dump-dom", dir_ / "dom.html", dir_ / "profile"), 0)
      << read_file(dir_ / "dom.html.log");
  const std::vector<ImageProbe> images = parse_probe(read_file(dir_ / "dom.html"));
  ASSERT_EQ(images.size(), figures.size()) << "the probe script did not run or missed images";

  ASSERT_EQ(chromium(probe, fmt::format("--screenshot='{}'", (dir_ / "shot.png").string()),
                     dir_ / "screenshot.out", dir_ / "profile"),
            0)
      << read_file(dir_ / "screenshot.out.log");
  const render::Image shot = render::read_png(dir_ / "shot.png");
  ASSERT_EQ(shot.width(), kWindowWidth);
  ASSERT_EQ(shot.height(), kWindowHeight);

  for (std::size_t i = 0; i < figures.size(); ++i) {
    const report::FigureRef& f = figures[i];
    const ImageProbe& p = images[i];
    SCOPED_TRACE(f.file);
    EXPECT_EQ(p.src, f.file);
    EXPECT_TRUE(p.complete);
    EXPECT_EQ(p.natural_width, f.width_px);
    EXPECT_EQ(p.natural_height, f.height_px);
    EXPECT_GT(p.width, 100);  // laid out at a readable size
    ASSERT_LE(p.y + p.height, kWindowHeight) << "figure below the screenshot";
    EXPECT_GE(ink_fraction(shot, p), kMinInkFraction) << "blank where the figure sits";
  }
}

TEST_F(ReportInBrowser, TheProbeReportsABrokenImage) {
  ASSERT_TRUE(have_chromium())
      << "chromium not found: this test needs Debian's chromium package (scripts/setup.sh)";
  const fs::path page = dir_ / "broken.html";
  write_file_atomically(
      page, probe_page("<!DOCTYPE html><html><body><img src=\"no-such.png\" width=\"200\" "
                       "height=\"100\" loading=\"lazy\"></body></html>"));
  ASSERT_EQ(chromium(page, "--dump-dom", dir_ / "dom.html", dir_ / "profile"), 0);
  const std::vector<ImageProbe> images = parse_probe(read_file(dir_ / "dom.html"));
  ASSERT_EQ(images.size(), 1u);
  EXPECT_EQ(images[0].natural_width, 0);
}

}  // namespace
}  // namespace auvplan::app
