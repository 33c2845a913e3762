// SPDX-License-Identifier: MIT
#include "compare/image.h"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

#include "core/memory_budget.h"

namespace auvplan::compare {
namespace {

constexpr double kDynamicRange = 255.0;  // L of Wang et al. for 8-bit channels

// Largest channel difference of pixel i (byte offset 3·i) of two equally sized images.
int pixel_diff(const std::uint8_t* a, const std::uint8_t* b) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int{a[c]} - int{b[c]}));
  return d;
}

// Normalised 1D Gaussian weights of odd size `n`.
std::vector<double> gaussian_weights(int n, double sigma) {
  std::vector<double> w(static_cast<std::size_t>(n));
  const int half = n / 2;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = i - half;
    w[static_cast<std::size_t>(i)] = std::exp(-(x * x) / (2.0 * sigma * sigma));
    sum += w[static_cast<std::size_t>(i)];
  }
  for (double& v : w) v /= sum;
  return w;
}

// Separable "valid" filtering of a width × height plane with `w` along both axes: the result is
// (width − n + 1) × (height − n + 1).
std::vector<double> filter_valid(const std::vector<double>& plane, int width, int height,
                                 const std::vector<double>& w) {
  const int n = static_cast<int>(w.size());
  const int ow = width - n + 1, oh = height - n + 1;
  std::vector<double> rows(static_cast<std::size_t>(ow) * static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    const double* in = plane.data() + static_cast<std::size_t>(y) * width;
    double* out = rows.data() + static_cast<std::size_t>(y) * ow;
    for (int x = 0; x < ow; ++x) {
      double s = 0.0;
      for (int k = 0; k < n; ++k) s += w[static_cast<std::size_t>(k)] * in[x + k];
      out[x] = s;
    }
  }
  std::vector<double> result(static_cast<std::size_t>(ow) * static_cast<std::size_t>(oh));
  for (int y = 0; y < oh; ++y) {
    double* out = result.data() + static_cast<std::size_t>(y) * ow;
    for (int x = 0; x < ow; ++x) {
      double s = 0.0;
      for (int k = 0; k < n; ++k) {
        s += w[static_cast<std::size_t>(k)] * rows[static_cast<std::size_t>(y + k) * ow + x];
      }
      out[x] = s;
    }
  }
  return result;
}

// Size of the largest 8-connected component of `mask` (width × height, non-zero = set).
long long largest_component(std::vector<std::uint8_t> mask, int width, int height) {
  long long best = 0;
  std::vector<int> stack;
  for (int start = 0; start < width * height; ++start) {
    if (!mask[static_cast<std::size_t>(start)]) continue;
    mask[static_cast<std::size_t>(start)] = 0;
    stack.assign(1, start);
    long long size = 0;
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      ++size;
      const int px = p % width, py = p / width;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int qx = px + dx, qy = py + dy;
          if (qx < 0 || qy < 0 || qx >= width || qy >= height) continue;
          const int q = qy * width + qx;
          if (!mask[static_cast<std::size_t>(q)]) continue;
          mask[static_cast<std::size_t>(q)] = 0;
          stack.push_back(q);
        }
      }
    }
    best = std::max(best, size);
  }
  return best;
}

std::uint8_t to_byte(double v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
}

struct Rgb {
  double r, g, b;
};

Rgb mix(Rgb a, Rgb b, double t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

// Heat colour of a difference above the threshold: t in [0, 1] from orange through red to a dark
// crimson, so large differences stand out from small ones.
Rgb heat(double t) {
  constexpr Rgb kOrange{255, 150, 0}, kRed{225, 0, 0}, kDark{110, 0, 50};
  return t < 0.5 ? mix(kOrange, kRed, t * 2.0) : mix(kRed, kDark, (t - 0.5) * 2.0);
}

}  // namespace

void ImageTolerances::validate() const {
  if (pixel_threshold < 0 || pixel_threshold > 254) {
    throw std::invalid_argument(
        fmt::format("compare.pixel_threshold must be in [0, 254], got {}", pixel_threshold));
  }
  if (max_diff < 0 || max_diff > 255) {
    throw std::invalid_argument(
        fmt::format("compare.max_diff must be in [0, 255], got {}", max_diff));
  }
  if (!(max_share >= 0.0 && max_share <= 1.0)) {
    throw std::invalid_argument(
        fmt::format("compare.max_share must be in [0, 1], got {}", max_share));
  }
  if (max_cluster < 0) {
    throw std::invalid_argument(
        fmt::format("compare.max_cluster must be >= 0, got {}", max_cluster));
  }
  if (!(min_ssim >= -1.0 && min_ssim <= 1.0)) {
    throw std::invalid_argument(
        fmt::format("compare.min_ssim must be in [-1, 1], got {}", min_ssim));
  }
  if (!(max_mean >= 0.0 && max_mean <= 255.0)) {
    throw std::invalid_argument(
        fmt::format("compare.max_mean must be in [0, 255], got {}", max_mean));
  }
  if (!(max_rms >= 0.0 && max_rms <= 255.0)) {
    throw std::invalid_argument(
        fmt::format("compare.max_rms must be in [0, 255], got {}", max_rms));
  }
}

void SsimOptions::validate() const {
  if (window < 1 || window % 2 == 0) {
    throw std::invalid_argument(fmt::format("ssim.window must be odd and >= 1, got {}", window));
  }
  if (!(sigma > 0.0) || !std::isfinite(sigma)) {
    throw std::invalid_argument(fmt::format("ssim.sigma must be > 0, got {}", sigma));
  }
  if (!(k1 > 0.0 && k1 < 1.0))
    throw std::invalid_argument(fmt::format("ssim.k1 must be in (0, 1), got {}", k1));
  if (!(k2 > 0.0 && k2 < 1.0))
    throw std::invalid_argument(fmt::format("ssim.k2 must be in (0, 1), got {}", k2));
}

std::vector<double> luminance(const render::Image& image) {
  const auto px = image.pixels();
  std::vector<double> y(px.size() / 3);
  for (std::size_t i = 0; i < y.size(); ++i) {
    y[i] = 0.299 * px[3 * i] + 0.587 * px[3 * i + 1] + 0.114 * px[3 * i + 2];
  }
  return y;
}

double ssim(const std::vector<double>& golden, const std::vector<double>& actual, int width,
            int height, const SsimOptions& options) {
  options.validate();
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (width < 1 || height < 1 || golden.size() != n || actual.size() != n) {
    throw std::invalid_argument(
        fmt::format("ssim: planes must both hold {}×{} values, got {} and {}", width, height,
                    golden.size(), actual.size()));
  }
  int win = std::min({options.window, width, height});
  if (win % 2 == 0) --win;
  const std::vector<double> w = gaussian_weights(win, options.sigma);

  std::vector<double> xx(n), yy(n), xy(n);
  for (std::size_t i = 0; i < n; ++i) {
    xx[i] = golden[i] * golden[i];
    yy[i] = actual[i] * actual[i];
    xy[i] = golden[i] * actual[i];
  }
  const auto mu_x = filter_valid(golden, width, height, w);
  const auto mu_y = filter_valid(actual, width, height, w);
  const auto e_xx = filter_valid(xx, width, height, w);
  const auto e_yy = filter_valid(yy, width, height, w);
  const auto e_xy = filter_valid(xy, width, height, w);

  const double c1 = (options.k1 * kDynamicRange) * (options.k1 * kDynamicRange);
  const double c2 = (options.k2 * kDynamicRange) * (options.k2 * kDynamicRange);
  double sum = 0.0;
  for (std::size_t i = 0; i < mu_x.size(); ++i) {
    const double mx = mu_x[i], my = mu_y[i];
    const double sxx = e_xx[i] - mx * mx, syy = e_yy[i] - my * my, sxy = e_xy[i] - mx * my;
    sum +=
        ((2.0 * mx * my + c1) * (2.0 * sxy + c2)) / ((mx * mx + my * my + c1) * (sxx + syy + c2));
  }
  return sum / static_cast<double>(mu_x.size());
}

double ssim(const render::Image& golden, const render::Image& actual, const SsimOptions& options) {
  if (golden.width() != actual.width() || golden.height() != actual.height()) {
    throw std::invalid_argument(fmt::format("ssim: sizes differ: {}×{} and {}×{}", golden.width(),
                                            golden.height(), actual.width(), actual.height()));
  }
  return ssim(luminance(golden), luminance(actual), golden.width(), golden.height(), options);
}

ImageMetrics compare_images(const render::Image& golden, const render::Image& actual,
                            int pixel_threshold, const SsimOptions& ssim_options) {
  ImageMetrics m;
  m.golden_width = golden.width();
  m.golden_height = golden.height();
  m.actual_width = actual.width();
  m.actual_height = actual.height();
  m.size_match = golden.width() == actual.width() && golden.height() == actual.height();
  if (!m.size_match || golden.empty()) {
    m.ssim = m.size_match ? 1.0 : 0.0;
    return m;
  }
  const int width = golden.width(), height = golden.height();
  // Two luminance planes, SSIM's three products and five filtered planes (and a row pass), the
  // differing-pixel mask and its copy and stack in largest_component(): sized before allocating.
  require_memory("compare", fmt::format("comparing two {} x {} images", width, height),
                 saturating_product(static_cast<std::uint64_t>(width),
                                    static_cast<std::uint64_t>(height), kCompareBytesPerPixel));
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const std::uint8_t* a = golden.pixels().data();
  const std::uint8_t* b = actual.pixels().data();
  std::vector<std::uint8_t> mask(count, 0);
  double sum_sq = 0.0, sum_abs = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const int d = pixel_diff(a + 3 * i, b + 3 * i);
    m.max_diff = std::max(m.max_diff, d);
    if (d > pixel_threshold) {
      mask[i] = 1;
      ++m.differing_pixels;
    }
    for (std::size_t c = 0; c < 3; ++c) {
      const double e = static_cast<double>(a[3 * i + c]) - static_cast<double>(b[3 * i + c]);
      sum_sq += e * e;
      sum_abs += std::fabs(e);
    }
  }
  m.share = static_cast<double>(m.differing_pixels) / static_cast<double>(count);
  m.mean = sum_abs / static_cast<double>(3 * count);
  m.rms = std::sqrt(sum_sq / static_cast<double>(3 * count));
  m.largest_cluster =
      m.differing_pixels > 0 ? largest_component(std::move(mask), width, height) : 0;
  m.ssim = m.max_diff == 0 ? 1.0 : ssim(golden, actual, ssim_options);
  return m;
}

ImageVerdict judge(const ImageMetrics& m, const ImageTolerances& t) {
  ImageVerdict v;
  auto fail = [&v](std::string reason) {
    v.pass = false;
    v.reasons.push_back(std::move(reason));
  };
  if (!m.size_match) {
    fail(fmt::format("size {}×{} != golden {}×{}", m.actual_width, m.actual_height, m.golden_width,
                     m.golden_height));
    return v;
  }
  if (m.max_diff > t.max_diff) fail(fmt::format("max diff {} > {}", m.max_diff, t.max_diff));
  if (m.share > t.max_share) {
    fail(fmt::format("{:.4f}% of pixels differ by > {} (limit {:.4f}%)", 100.0 * m.share,
                     t.pixel_threshold, 100.0 * t.max_share));
  }
  if (m.largest_cluster > t.max_cluster) {
    fail(fmt::format("a cluster of {} differing pixels (limit {})", m.largest_cluster,
                     t.max_cluster));
  }
  if (m.ssim < t.min_ssim) fail(fmt::format("SSIM {:.5f} < {:.5f}", m.ssim, t.min_ssim));
  if (m.mean > t.max_mean) fail(fmt::format("mean diff {:.3f} > {:.3f}", m.mean, t.max_mean));
  if (m.rms > t.max_rms) fail(fmt::format("RMS {:.3f} > {:.3f}", m.rms, t.max_rms));
  return v;
}

render::Image diff_image(const render::Image& golden, const render::Image& actual,
                         int pixel_threshold) {
  const int width = std::max(golden.width(), actual.width());
  const int height = std::max(golden.height(), actual.height());
  render::Image out(width, height);
  if (width == 0 || height == 0) return out;
  auto inside = [](const render::Image& im, int x, int y) {
    return x < im.width() && y < im.height();
  };
  const double above_range = std::max(1.0, 255.0 - pixel_threshold);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const bool in_g = inside(golden, x, y), in_a = inside(actual, x, y);
      // Faded grey of the golden image (or of the new one where only it has pixels): light enough
      // that every heat colour reads on top of it.
      const std::uint8_t* base = in_g ? golden.at(x, y) : actual.at(x, y);
      const double lum = 0.299 * base[0] + 0.587 * base[1] + 0.114 * base[2];
      const double grey = 255.0 - (255.0 - lum) * 0.3;
      Rgb c{grey, grey, grey};
      const int d = (in_g && in_a) ? pixel_diff(golden.at(x, y), actual.at(x, y)) : 255;
      if (d > pixel_threshold) {
        c = heat((d - pixel_threshold) / above_range);
      } else if (d > 0) {
        c = mix(c, Rgb{255, 225, 90}, 0.45 + 0.35 * d / std::max(1, pixel_threshold));
      }
      std::uint8_t* p = out.at(x, y);
      p[0] = to_byte(c.r);
      p[1] = to_byte(c.g);
      p[2] = to_byte(c.b);
    }
  }
  return out;
}

}  // namespace auvplan::compare
