// SPDX-License-Identifier: MIT
// Image comparison for visual regression: per-figure metrics (size, maximum channel difference,
// share of differing pixels, the largest cluster of differing pixels, mean and RMS difference,
// SSIM), a pass/fail verdict against tolerances, and a diff image for people to look at.
//
// The default tolerances are calibrated in docs/nightly.md ("Calibration"): they absorb the
// anti-aliasing noise of llvmpipe on another CPU (isolated pixels at triangle edges) but catch a
// moved marker, a shifted path, a changed colormap, a missing label and a cropped image.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/image.h"

namespace auvplan::compare {

/// Tolerances of one figure's comparison. A figure passes when its sizes match and every enabled
/// limit holds.
struct ImageTolerances {
  /// A pixel "differs" when the largest of its three channel differences exceeds this, 0–255.
  int pixel_threshold = 24;
  /// Largest allowed channel difference anywhere, 0–255; 255 disables the check.
  int max_diff = 255;
  /// Largest allowed share of differing pixels, [0, 1].
  double max_share = 0.001;
  /// Largest allowed 8-connected cluster of differing pixels, in pixels; >= 0. Anti-aliasing noise
  /// is scattered along edges, a real change (a marker, a glyph, a path) is a solid blob.
  int max_cluster = 12;
  /// Smallest allowed SSIM of the luminance, [-1, 1]; -1 disables the check.
  double min_ssim = 0.97;
  /// Largest allowed mean absolute channel difference, 0–255: catches a faint change everywhere (a
  /// slightly different colormap or shading) that stays under pixel_threshold. Unlike RMS it is not
  /// dominated by a few stray pixels. 255 disables the check.
  double max_mean = 2.0;
  /// Largest allowed RMS channel difference, 0–255; 255 (the default) disables the check.
  double max_rms = 255.0;

  /// Throws std::invalid_argument naming the field ("compare.max_share must be in [0, 1], got 2").
  void validate() const;
};

/// Options of the SSIM computation (Wang, Bovik, Sheikh, Simoncelli 2004, "Image quality
/// assessment: from error visibility to structural similarity", IEEE TIP 13(4)).
struct SsimOptions {
  int window = 11;     ///< side of the Gaussian window, odd, >= 1; shrunk for smaller images
  double sigma = 1.5;  ///< Gaussian standard deviation in pixels, > 0
  double k1 = 0.01;    ///< C1 = (k1·L)², L = 255
  double k2 = 0.03;    ///< C2 = (k2·L)²

  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

/// Metrics of a pair of images. When the sizes differ only the sizes are meaningful (`size_match`
/// false, the rest zero and `ssim` 0).
struct ImageMetrics {
  int golden_width = 0, golden_height = 0;
  int actual_width = 0, actual_height = 0;
  bool size_match = false;
  int max_diff = 0;                ///< largest channel difference, 0–255
  long long differing_pixels = 0;  ///< pixels whose max channel difference > pixel_threshold
  double share = 0.0;              ///< differing_pixels / pixel count
  long long largest_cluster = 0;   ///< pixels in the largest 8-connected cluster of differing ones
  double mean = 0.0;               ///< mean absolute channel difference, 0–255
  double rms = 0.0;                ///< root mean square of all channel differences, 0–255
  double ssim = 1.0;               ///< mean SSIM of the luminance (Rec. 601 weights)
};

/// The reasons a comparison failed, one short sentence each ("size 640×480 != 640×470").
struct ImageVerdict {
  bool pass = true;
  std::vector<std::string> reasons{};
};

/// Luminance Y = 0.299 R + 0.587 G + 0.114 B (0–255) of every pixel, row-major.
std::vector<double> luminance(const render::Image& image);

/// Mean SSIM of two equally sized luminance planes (0–255), computed as in Wang et al. 2004: a
/// normalised Gaussian window slid over every position where it lies inside the image ("valid"
/// region), SSIM = (2 μx μy + C1)(2 σxy + C2) / ((μx² + μy² + C1)(σx² + σy² + C2)), averaged.
/// Images smaller than the window use a window of the largest odd size that fits (same sigma).
/// Preconditions: width, height >= 1 and both planes of width × height values. Throws
/// std::invalid_argument when the plane sizes do not match width × height.
double ssim(const std::vector<double>& golden, const std::vector<double>& actual, int width,
            int height, const SsimOptions& options = {});

/// SSIM of two equally sized images' luminance. Throws std::invalid_argument on a size mismatch.
double ssim(const render::Image& golden, const render::Image& actual,
            const SsimOptions& options = {});

/// Bytes per pixel that compare_images() takes at its peak (its planes and masks; the images
/// themselves aside). For the memory budget.
inline constexpr std::uint64_t kCompareBytesPerPixel = 128;

/// Every metric of `actual` against `golden`; `pixel_threshold` (0–255) decides which pixels count
/// as differing. Never throws for a size mismatch (it is a metric); throws InputError when
/// kCompareBytesPerPixel per pixel exceed the memory budget (core/memory_budget.h).
ImageMetrics compare_images(const render::Image& golden, const render::Image& actual,
                            int pixel_threshold, const SsimOptions& ssim_options = {});

/// Applies `tolerances` to `metrics`. Precondition: the metrics were computed with
/// tolerances.pixel_threshold.
ImageVerdict judge(const ImageMetrics& metrics, const ImageTolerances& tolerances);

/// A diff image for people: the golden image as a faded grey, with every pixel whose max channel
/// difference is non-zero painted over it in a heat colour (pale yellow for differences at or below
/// `pixel_threshold`, orange to dark red above it by magnitude). When the sizes differ the image
/// covers both extents and the part only one image covers is painted as fully different. An empty
/// golden image is treated as all background.
render::Image diff_image(const render::Image& golden, const render::Image& actual,
                         int pixel_threshold);

}  // namespace auvplan::compare
