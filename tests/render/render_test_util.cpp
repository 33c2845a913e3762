// SPDX-License-Identifier: MIT
#include "render_test_util.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace auvplan::render::testing {
namespace {

std::filesystem::path output_dir() {
  return std::filesystem::path(AUVPLAN_BINARY_DIR) / "render_test_output";
}

}  // namespace

Renderer& shared_renderer() {
  static Renderer renderer;
  return renderer;
}

Image render(const Canvas& canvas) { return shared_renderer().render(canvas); }

ImageDiff diff_images(const Image& a, const Image& b) {
  ImageDiff d;
  d.diff = Image(a.width(), a.height(), colors::kBlack);
  const auto pa = a.pixels(), pb = b.pixels();
  auto pd = d.diff.pixels();
  double sum = 0.0;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    const int v = std::abs(int{pa[i]} - int{pb[i]});
    d.max = std::max(d.max, v);
    sum += v;
    pd[i] = static_cast<std::uint8_t>(std::min(255, 4 * v));
  }
  d.mean = pa.empty() ? 0.0 : sum / static_cast<double>(pa.size());
  return d;
}

void save_output(const Image& image, const std::string& name) {
  write_png(output_dir() / (name + ".png"), image);
}

void expect_matches_golden(const Image& actual, const std::string& name, int max_channel_diff,
                           double max_mean_diff) {
  const auto golden_path =
      std::filesystem::path(AUVPLAN_SOURCE_DIR) / "tests/data/render" / (name + ".png");
  const char* update = std::getenv("AUVPLAN_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    write_png(golden_path, actual, {.compression_level = 9});
    return;
  }
  if (!std::filesystem::exists(golden_path)) {
    save_output(actual, name + ".actual");
    ADD_FAILURE() << "missing golden " << golden_path << "; actual written to "
                  << output_dir() / (name + ".actual.png")
                  << " (AUVPLAN_UPDATE_GOLDEN=1 creates it)";
    return;
  }
  const Image golden = read_png(golden_path);
  if (golden.width() != actual.width() || golden.height() != actual.height()) {
    save_output(actual, name + ".actual");
    ADD_FAILURE() << fmt::format("{}: size {}x{} differs from golden {}x{}", name, actual.width(),
                                 actual.height(), golden.width(), golden.height());
    return;
  }
  const ImageDiff d = diff_images(actual, golden);
  if (d.max > max_channel_diff || d.mean > max_mean_diff) {
    save_output(actual, name + ".actual");
    save_output(d.diff, name + ".diff");
    ADD_FAILURE() << fmt::format(
        "{}: max channel difference {} (allowed {}), mean {:.4f} (allowed {}); see {}", name, d.max,
        max_channel_diff, d.mean, max_mean_diff, (output_dir() / (name + ".diff.png")).string());
  }
}

int count_non_background(const Image& image, const Rect& rect, Color background, int tolerance) {
  const int x0 = std::max(0, static_cast<int>(std::floor(rect.left())));
  const int y0 = std::max(0, static_cast<int>(std::floor(rect.top())));
  const int x1 = std::min(image.width(), static_cast<int>(std::ceil(rect.right())));
  const int y1 = std::min(image.height(), static_cast<int>(std::ceil(rect.bottom())));
  const int br = static_cast<int>(std::lround(background.r * 255.0f));
  const int bg = static_cast<int>(std::lround(background.g * 255.0f));
  const int bb = static_cast<int>(std::lround(background.b * 255.0f));
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* p = image.at(x, y);
      if (std::abs(p[0] - br) > tolerance || std::abs(p[1] - bg) > tolerance ||
          std::abs(p[2] - bb) > tolerance) {
        ++n;
      }
    }
  }
  return n;
}

}  // namespace auvplan::render::testing
