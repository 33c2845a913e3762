// SPDX-License-Identifier: MIT
// Image metrics, SSIM and verdicts on hand-made images (no GL).
#include "compare/image.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/rng.h"

namespace auvplan::compare {
namespace {

using render::Color;
using render::Image;

Image random_image(int w, int h, std::uint64_t seed) {
  Rng rng(seed);
  Image im(w, h);
  for (auto& v : im.pixels()) v = static_cast<std::uint8_t>(rng.below(256));
  return im;
}

Image grey(int w, int h, int level) { return Image(w, h, Color::rgb8(level, level, level)); }

// SSIM straight from the definition: for every window position, weighted sums over the full 2D
// Gaussian window (no separable shortcut), then the mean.
double reference_ssim(const std::vector<double>& x, const std::vector<double>& y, int w, int h,
                      int n, double sigma) {
  std::vector<double> g(static_cast<std::size_t>(n * n));
  double total = 0.0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double dx = i - n / 2, dy = j - n / 2;
      g[static_cast<std::size_t>(j * n + i)] = std::exp(-(dx * dx + dy * dy) / (2 * sigma * sigma));
      total += g[static_cast<std::size_t>(j * n + i)];
    }
  }
  const double c1 = std::pow(0.01 * 255, 2), c2 = std::pow(0.03 * 255, 2);
  double sum = 0.0;
  int count = 0;
  for (int oy = 0; oy + n <= h; ++oy) {
    for (int ox = 0; ox + n <= w; ++ox) {
      double mx = 0, my = 0, xx = 0, yy = 0, xy = 0;
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
          const double wt = g[static_cast<std::size_t>(j * n + i)] / total;
          const double a = x[static_cast<std::size_t>((oy + j) * w + ox + i)];
          const double b = y[static_cast<std::size_t>((oy + j) * w + ox + i)];
          mx += wt * a;
          my += wt * b;
          xx += wt * a * a;
          yy += wt * b * b;
          xy += wt * a * b;
        }
      }
      const double sx = xx - mx * mx, sy = yy - my * my, sxy = xy - mx * my;
      sum += (2 * mx * my + c1) * (2 * sxy + c2) / ((mx * mx + my * my + c1) * (sx + sy + c2));
      ++count;
    }
  }
  return sum / count;
}

TEST(Ssim, IdenticalImagesScoreOne) {
  const Image a = random_image(40, 30, 1);
  EXPECT_DOUBLE_EQ(ssim(a, a), 1.0);
  const Image flat = grey(16, 16, 77);
  EXPECT_DOUBLE_EQ(ssim(flat, flat), 1.0);
}

TEST(Ssim, ConstantImagesFollowTheLuminanceTerm) {
  // σ = 0 everywhere, so SSIM = (2ab + C1) / (a² + b² + C1) exactly.
  const double c1 = std::pow(0.01 * 255, 2);
  for (auto [a, b] : {std::pair{100, 140}, std::pair{0, 255}, std::pair{30, 31}}) {
    const double expected = (2.0 * a * b + c1) / (double(a) * a + double(b) * b + c1);
    EXPECT_NEAR(ssim(grey(20, 20, a), grey(20, 20, b)), expected, 1e-12) << a << " vs " << b;
  }
}

TEST(Ssim, MatchesTheDirectTwoDimensionalDefinition) {
  const Image a = random_image(23, 19, 2);
  Image b = a;
  Rng rng(3);
  for (auto& v : b.pixels())
    v = static_cast<std::uint8_t>(std::clamp<int>(v + int(rng.below(41)) - 20, 0, 255));
  const auto la = luminance(a), lb = luminance(b);
  EXPECT_NEAR(ssim(la, lb, 23, 19), reference_ssim(la, lb, 23, 19, 11, 1.5), 1e-10);
  EXPECT_NEAR(ssim(la, lb, 23, 19, {.window = 7, .sigma = 1.0}),
              reference_ssim(la, lb, 23, 19, 7, 1.0), 1e-10);
}

TEST(Ssim, IsSymmetricAndDropsWithMoreNoise) {
  const Image a = random_image(32, 32, 4);
  auto noisy = [&](int amplitude) {
    Image b = a;
    Rng rng(5);
    for (auto& v : b.pixels()) {
      v = static_cast<std::uint8_t>(
          std::clamp<int>(v + int(rng.below(2 * amplitude + 1)) - amplitude, 0, 255));
    }
    return b;
  };
  const Image b5 = noisy(5), b40 = noisy(40);
  EXPECT_DOUBLE_EQ(ssim(a, b5), ssim(b5, a));
  EXPECT_GT(ssim(a, b5), ssim(a, b40));
  EXPECT_LT(ssim(a, b40), ssim(a, b5) - 0.03);
}

TEST(Ssim, InvertedStructureScoresNegative) {
  // Horizontal stripes 0/255 against their negative: equal means where a window is balanced,
  // perfectly anti-correlated structure.
  Image a(24, 24), b(24, 24);
  for (int y = 0; y < 24; ++y) {
    for (int x = 0; x < 24; ++x) {
      const int v = (y % 2) ? 255 : 0;
      a.set(x, y, Color::rgb8(v, v, v));
      b.set(x, y, Color::rgb8(255 - v, 255 - v, 255 - v));
    }
  }
  EXPECT_LT(ssim(a, b), -0.9);
}

TEST(Ssim, SmallImagesShrinkTheWindow) {
  const Image a = random_image(5, 4, 6);
  EXPECT_DOUBLE_EQ(ssim(a, a), 1.0);
  const auto la = luminance(a);
  const auto lb = luminance(random_image(5, 4, 7));
  EXPECT_NEAR(ssim(la, lb, 5, 4), reference_ssim(la, lb, 5, 4, 3, 1.5), 1e-10);
}

TEST(Ssim, RejectsBadInput) {
  EXPECT_THROW(ssim(grey(4, 4, 0), grey(4, 5, 0)), std::invalid_argument);
  EXPECT_THAT([] { ssim(grey(4, 4, 0), grey(4, 4, 0), {.window = 4}); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::StrEq("ssim.window must be odd and >= 1, got 4")));
}

TEST(CompareImages, CountsDifferingPixelsClustersAndRms) {
  const Image golden = grey(10, 10, 200);
  Image actual = golden;
  actual.set(1, 1, Color::rgb8(0, 200, 200));    // diff 200
  actual.set(2, 2, Color::rgb8(200, 150, 200));  // diff 50, touches (1, 1) diagonally
  actual.set(7, 7, Color::rgb8(200, 200, 175));  // diff 25: one over a threshold of 24
  actual.set(5, 0, Color::rgb8(224, 200, 200));  // diff 24: not over it
  const ImageMetrics m = compare_images(golden, actual, 24);
  EXPECT_TRUE(m.size_match);
  EXPECT_EQ(m.max_diff, 200);
  EXPECT_EQ(m.differing_pixels, 3);
  EXPECT_DOUBLE_EQ(m.share, 0.03);
  EXPECT_EQ(m.largest_cluster, 2);
  const double expected_rms = std::sqrt((200.0 * 200 + 50.0 * 50 + 25.0 * 25 + 24.0 * 24) / 300.0);
  EXPECT_NEAR(m.rms, expected_rms, 1e-12);
  EXPECT_NEAR(m.mean, (200.0 + 50 + 25 + 24) / 300.0, 1e-12);
  EXPECT_LT(m.ssim, 1.0);
}

TEST(CompareImages, IdenticalImagesHaveZeroMetrics) {
  const Image a = random_image(30, 20, 8);
  const ImageMetrics m = compare_images(a, a, 24);
  EXPECT_EQ(m.max_diff, 0);
  EXPECT_EQ(m.differing_pixels, 0);
  EXPECT_EQ(m.largest_cluster, 0);
  EXPECT_EQ(m.rms, 0.0);
  EXPECT_EQ(m.mean, 0.0);
  EXPECT_EQ(m.ssim, 1.0);
  EXPECT_TRUE(judge(m, {}).pass);
}

TEST(CompareImages, SizeMismatchIsAMetricNotAnError) {
  const ImageMetrics m = compare_images(grey(10, 10, 0), grey(10, 9, 0), 24);
  EXPECT_FALSE(m.size_match);
  const ImageVerdict v = judge(m, {});
  EXPECT_FALSE(v.pass);
  EXPECT_THAT(v.reasons, ::testing::ElementsAre("size 10×9 != golden 10×10"));
}

TEST(Judge, EachLimitFailsWithItsReason) {
  ImageMetrics m;
  m.size_match = true;
  m.max_diff = 90;
  m.differing_pixels = 50;
  m.share = 0.005;
  m.largest_cluster = 40;
  m.mean = 2.5;
  m.rms = 5.0;
  m.ssim = 0.95;
  const ImageTolerances t{.pixel_threshold = 24,
                          .max_diff = 80,
                          .max_share = 0.001,
                          .max_cluster = 12,
                          .min_ssim = 0.98,
                          .max_mean = 2.0,
                          .max_rms = 4.0};
  EXPECT_THAT(judge(m, t).reasons,
              ::testing::ElementsAre(
                  "max diff 90 > 80", "0.5000% of pixels differ by > 24 (limit 0.1000%)",
                  "a cluster of 40 differing pixels (limit 12)", "SSIM 0.95000 < 0.98000",
                  "mean diff 2.500 > 2.000", "RMS 5.000 > 4.000"));
  const ImageTolerances loose{.pixel_threshold = 24,
                              .max_diff = 255,
                              .max_share = 0.01,
                              .max_cluster = 40,
                              .min_ssim = 0.9,
                              .max_mean = 2.5,
                              .max_rms = 5.0};
  EXPECT_TRUE(judge(m, loose).pass);
}

TEST(Tolerances, ValidateNamesTheField) {
  EXPECT_NO_THROW(ImageTolerances{}.validate());
  EXPECT_THAT([] { ImageTolerances{.max_share = 2.0}.validate(); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::StrEq("compare.max_share must be in [0, 1], got 2")));
  EXPECT_THAT([] { ImageTolerances{.pixel_threshold = 255}.validate(); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::StrEq("compare.pixel_threshold must be in [0, 254], got 255")));
  EXPECT_THROW(ImageTolerances{.min_ssim = 1.5}.validate(), std::invalid_argument);
  EXPECT_THROW(ImageTolerances{.max_cluster = -1}.validate(), std::invalid_argument);
  EXPECT_THROW(ImageTolerances{.max_mean = -0.5}.validate(), std::invalid_argument);
}

TEST(DiffImage, FadedGreyWhereEqualHeatWhereDifferent) {
  Image golden = random_image(12, 8, 9);
  golden.set(3, 4, Color::rgb8(0, 0, 0));
  Image actual = golden;
  actual.set(3, 4, Color::rgb8(255, 255, 255));
  const Image d = diff_image(golden, actual, 24);
  ASSERT_EQ(d.width(), 12);
  ASSERT_EQ(d.height(), 8);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 12; ++x) {
      const std::uint8_t* p = d.at(x, y);
      if (x == 3 && y == 4) {
        EXPECT_GT(p[0], p[1] + 80) << "a large difference is a deep red";
        EXPECT_GT(p[0], p[2] + 40);
        continue;
      }
      EXPECT_EQ(p[0], p[1]);
      EXPECT_EQ(p[1], p[2]);
      EXPECT_GE(p[0], 178) << "the original is faded to a light grey";
    }
  }
}

TEST(DiffImage, SizeMismatchCoversBothAndMarksTheMissingPart) {
  const Image golden = grey(10, 10, 255);
  const Image actual = grey(10, 7, 255);
  const Image d = diff_image(golden, actual, 24);
  ASSERT_EQ(d.width(), 10);
  ASSERT_EQ(d.height(), 10);
  EXPECT_EQ(d.at(5, 3)[0], d.at(5, 3)[2]) << "shared part: no difference";
  EXPECT_GT(d.at(5, 8)[0], d.at(5, 8)[1] + 80) << "cropped part: painted as different";
}

}  // namespace
}  // namespace auvplan::compare
