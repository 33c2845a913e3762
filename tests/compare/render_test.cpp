// SPDX-License-Identifier: MIT
// The default tolerances against real renders (OSMesa): purpose-made changes fail, an identical
// render and trivially perturbed ones pass. CompareCalibration.Table prints the numbers quoted in
// docs/nightly.md; with AUVPLAN_CALIBRATION_DIR set it also writes every render there as PNG.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "compare/image.h"
#include "core/rng.h"
#include "render/renderer.h"
#include "test_figures.h"

namespace auvplan::compare {
namespace {

using render::Antialiasing;
using render::Image;
using testing::FigureKnobs;

render::Renderer& renderer(Antialiasing aa = Antialiasing::kSupersample2x) {
  static render::Renderer ss({.antialiasing = Antialiasing::kSupersample2x});
  static render::Renderer msaa({.antialiasing = Antialiasing::kMsaa4x});
  static render::Renderer none({.antialiasing = Antialiasing::kNone});
  return aa == Antialiasing::kMsaa4x ? msaa : aa == Antialiasing::kNone ? none : ss;
}

using FigureFn = std::function<render::Canvas(const FigureKnobs&)>;

struct Figure {
  const char* name;
  FigureFn draw;
};

const std::vector<Figure>& figures() {
  static const std::vector<Figure> f = {{"terrain", testing::terrain_figure},
                                        {"plan_view", testing::plan_view_figure},
                                        {"convergence", testing::convergence_figure}};
  return f;
}

Image render_with(const Figure& fig, const std::function<void(FigureKnobs&)>& change,
                  Antialiasing aa = Antialiasing::kSupersample2x) {
  FigureKnobs k;
  if (change) change(k);
  return renderer(aa).render(fig.draw(k));
}

const Image& reference(const Figure& fig) {
  static std::map<std::string, Image> cache;
  auto it = cache.find(fig.name);
  if (it == cache.end()) it = cache.emplace(fig.name, render_with(fig, nullptr)).first;
  return it->second;
}

ImageVerdict verdict(const Image& golden, const Image& actual) {
  const ImageTolerances t;
  return judge(compare_images(golden, actual, t.pixel_threshold), t);
}

// Per-channel noise of ±amplitude on every pixel plus `flips` isolated pixels (none touching
// another) set to a random colour: what a different rasteriser's rounding and a few edge pixels
// look like.
Image perturbed(const Image& im, int amplitude, int flips, std::uint64_t seed) {
  Image out = im;
  Rng rng(seed);
  for (auto& v : out.pixels()) {
    const int d =
        static_cast<int>(rng.below(static_cast<std::uint64_t>(2 * amplitude + 1))) - amplitude;
    v = static_cast<std::uint8_t>(std::clamp(v + d, 0, 255));
  }
  for (int i = 0; i < flips; ++i) {
    // One pixel per 4×4 cell of a coarse grid, so no two touch.
    const int cells_x = im.width() / 4;
    const int cell =
        static_cast<int>(rng.below(static_cast<std::uint64_t>(cells_x * (im.height() / 4))));
    out.set((cell % cells_x) * 4 + 1, (cell / cells_x) * 4 + 1,
            render::Color::rgb8(static_cast<int>(rng.below(256)), static_cast<int>(rng.below(256)),
                                static_cast<int>(rng.below(256))));
  }
  return out;
}

Image cropped(const Image& im, int dw, int dh) {
  Image out(im.width() - dw, im.height() - dh);
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x) out.set(x, y, im.color_at(x, y));
  return out;
}

TEST(CompareRender, IdenticalRenderPasses) {
  for (const auto& fig : figures()) {
    const Image again = render_with(fig, nullptr);
    EXPECT_EQ(again, reference(fig)) << fig.name << ": the same canvas renders byte-identically";
    EXPECT_TRUE(verdict(reference(fig), again).pass) << fig.name;
  }
}

TEST(CompareRender, TriviallyPerturbedRendersPass) {
  for (const auto& fig : figures()) {
    const Image& golden = reference(fig);
    const ImageVerdict noisy = verdict(golden, perturbed(golden, 2, 40, 11));
    EXPECT_TRUE(noisy.pass) << fig.name << ": " << (noisy.reasons.empty() ? "" : noisy.reasons[0]);
    // A camera turned by 0.001°: geometry moves by a small fraction of a pixel.
    const ImageVerdict turned =
        verdict(golden, render_with(fig, [](FigureKnobs& k) { k.azimuth_deg += 0.001; }));
    EXPECT_TRUE(turned.pass) << fig.name << ": "
                             << (turned.reasons.empty() ? "" : turned.reasons[0]);
  }
}

struct Change {
  const char* what;
  std::function<void(FigureKnobs&)> apply;
  std::vector<const char*> figures;  // figures it shows in
};

const std::vector<Change>& changes() {
  static const std::vector<Change> c = {
      {"moved goal marker", [](FigureKnobs& k) { k.goal_dx = 0.02; }, {"terrain", "plan_view"}},
      {"shifted path", [](FigureKnobs& k) { k.path_dy = 0.01; }, {"terrain", "plan_view"}},
      {"different colormap",
       [](FigureKnobs& k) { k.colormap = "viridis"; },
       {"terrain", "plan_view"}},
      {"missing goal label",
       [](FigureKnobs& k) { k.goal_label = false; },
       {"terrain", "plan_view"}},
      {"missing title",
       [](FigureKnobs& k) { k.title = false; },
       {"terrain", "plan_view", "convergence"}},
      {"path colour",
       [](FigureKnobs& k) { k.path_color = render::Color::hex(0x0072B2); },
       {"terrain", "plan_view", "convergence"}},
      {"curve 3% higher", [](FigureKnobs& k) { k.curve_scale = 1.03; }, {"convergence"}},
      {"smaller canvas",
       [](FigureKnobs& k) { k.height -= 10; },
       {"terrain", "plan_view", "convergence"}},
  };
  return c;
}

TEST(CompareRender, PurposeMadeChangesFail) {
  for (const auto& fig : figures()) {
    for (const auto& change : changes()) {
      if (std::find_if(change.figures.begin(), change.figures.end(), [&](const char* f) {
            return std::string(f) == fig.name;
          }) == change.figures.end()) {
        continue;
      }
      const Image changed = render_with(fig, change.apply);
      ASSERT_NE(changed, reference(fig))
          << fig.name << ": " << change.what << " changes the render";
      EXPECT_FALSE(verdict(reference(fig), changed).pass) << fig.name << ": " << change.what;
    }
  }
}

TEST(CompareRender, CroppedImageFails) {
  for (const auto& fig : figures()) {
    const Image c = cropped(reference(fig), 0, 12);
    const ImageVerdict v = verdict(reference(fig), c);
    EXPECT_FALSE(v.pass) << fig.name;
    ASSERT_FALSE(v.reasons.empty());
    EXPECT_EQ(v.reasons[0].rfind("size ", 0), 0u) << v.reasons[0];
  }
}

// Prints every metric for the perturbations and changes of docs/nightly.md ("Calibration").
// Informational rows (anti-aliasing mode, camera jitter of 1/100° and of whole pixels) are not
// asserted: they are the borderline the defaults were placed against.
TEST(CompareCalibration, Table) {
  struct Row {
    const char* kind;
    const char* what;
    std::function<void(FigureKnobs&)> apply;
    Antialiasing aa = Antialiasing::kSupersample2x;
    int noise = 0;
  };
  const std::vector<Row> rows = {
      {"noise", "+-2 levels, 40 isolated pixels", nullptr, Antialiasing::kSupersample2x, 2},
      {"noise", "azimuth +0.001 deg", [](FigureKnobs& k) { k.azimuth_deg += 0.001; }},
      {"info", "azimuth +0.01 deg", [](FigureKnobs& k) { k.azimuth_deg += 0.01; }},
      {"info", "view shifted 0.5 px", [](FigureKnobs& k) { k.view_dx_px = 0.5; }},
      {"info", "view shifted 1 px", [](FigureKnobs& k) { k.view_dx_px = 1.0; }},
      {"info", "4x MSAA instead of 2x SSAA", nullptr, Antialiasing::kMsaa4x},
      {"change", "moved goal marker", [](FigureKnobs& k) { k.goal_dx = 0.02; }},
      {"change", "shifted path", [](FigureKnobs& k) { k.path_dy = 0.01; }},
      {"change", "different colormap", [](FigureKnobs& k) { k.colormap = "viridis"; }},
      {"change", "missing goal label", [](FigureKnobs& k) { k.goal_label = false; }},
      {"change", "missing title", [](FigureKnobs& k) { k.title = false; }},
      {"change", "path colour",
       [](FigureKnobs& k) { k.path_color = render::Color::hex(0x0072B2); }},
      {"change", "curve 3% higher", [](FigureKnobs& k) { k.curve_scale = 1.03; }},
  };
  const char* dir = std::getenv("AUVPLAN_CALIBRATION_DIR");
  const ImageTolerances t;
  std::printf("%-11s %-6s %-32s %4s %8s %7s %6s %6s %8s  %s\n", "figure", "kind", "variant", "max",
              "differ%", "cluster", "mean", "rms", "ssim", "verdict");
  for (const auto& fig : figures()) {
    if (dir)
      render::write_png(std::filesystem::path(dir) / (std::string(fig.name) + ".png"),
                        reference(fig));
    for (const auto& row : rows) {
      Image img = row.noise > 0 ? perturbed(reference(fig), row.noise, 40, 11)
                                : render_with(fig, row.apply, row.aa);
      const ImageMetrics m = compare_images(reference(fig), img, t.pixel_threshold);
      if (m.max_diff == 0) continue;  // the change does not show in this figure
      const ImageVerdict v = judge(m, t);
      std::printf("%-11s %-6s %-32s %4d %8.4f %7lld %6.3f %6.3f %8.5f  %s\n", fig.name, row.kind,
                  row.what, m.max_diff, 100.0 * m.share, m.largest_cluster, m.mean, m.rms, m.ssim,
                  v.pass ? "pass" : "FAIL");
      if (dir) {
        std::string file = std::string(fig.name) + "-" + row.what + ".png";
        for (auto& c : file) c = (c == ' ' || c == '%' || c == '/') ? '_' : c;
        render::write_png(std::filesystem::path(dir) / file, img);
      }
      if (std::string(row.kind) == "noise") {
        EXPECT_TRUE(v.pass) << fig.name << ": " << row.what;
      }
      if (std::string(row.kind) == "change") {
        EXPECT_FALSE(v.pass) << fig.name << ": " << row.what;
      }
    }
  }
}

}  // namespace
}  // namespace auvplan::compare
