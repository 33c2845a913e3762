// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "render/canvas.h"
#include "render/image.h"
#include "render/renderer.h"

namespace auvplan::render::testing {

/// One renderer per test process (2× supersampling, the default), reused by every test.
Renderer& shared_renderer();

/// Renders with shared_renderer().
Image render(const Canvas& canvas);

/// Per-channel differences of two equally sized images.
struct ImageDiff {
  int max = 0;        ///< largest channel difference, 0–255
  double mean = 0.0;  ///< mean channel difference
  Image diff;         ///< |a − b| per channel, amplified ×4 for viewing
};
ImageDiff diff_images(const Image& a, const Image& b);

/// Compares `actual` with tests/data/render/NAME.png under the thresholds; on failure (or when the
/// golden is missing) writes NAME.actual.png and NAME.diff.png into BUILD/render_test_output/ and
/// fails the test with where and how much. AUVPLAN_UPDATE_GOLDEN=1 rewrites the golden instead.
void expect_matches_golden(const Image& actual, const std::string& name, int max_channel_diff,
                           double max_mean_diff);

/// Writes `image` to BUILD/render_test_output/NAME.png (for looking at renders).
void save_output(const Image& image, const std::string& name);

/// Number of pixels inside `rect` (clamped to the image) that differ from `background` by more
/// than `tolerance` in any channel.
int count_non_background(const Image& image, const Rect& rect, Color background, int tolerance = 8);

}  // namespace auvplan::render::testing
