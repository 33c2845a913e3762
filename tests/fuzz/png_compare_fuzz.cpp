// SPDX-License-Identifier: MIT
// libFuzzer target for PNG decoding (render::decode_png, stb_image under it, sized from IHDR first)
// and the image comparison that `auvplan compare` runs on what it decodes. Any input must decode
// or be rejected with a one-line InputError; a decoded image compared with itself must match
// exactly, and with a changed copy give finite metrics.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>

#include "compare/image.h"
#include "core/error.h"
#include "core/memory_budget.h"
#include "render/image.h"

namespace {

[[noreturn]] void bug(const char* what, const std::string& detail) {
  std::fprintf(stderr, "png_compare_fuzz: %s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auvplan;
  static const bool budget = [] {
    set_memory_budget_bytes(std::uint64_t{256} << 20);
    return true;
  }();
  (void)budget;
  const std::span<const std::uint8_t> bytes(data, size);
  try {
    (void)render::read_png_text(bytes, "fuzz.png");
  } catch (const InputError&) {
  }
  render::Image img;
  try {
    img = render::decode_png(bytes, "fuzz.png");
  } catch (const InputError& e) {
    const std::string message = e.what();
    if (message.rfind("fuzz.png: error: ", 0) != 0 || message.find('\n') != std::string::npos) {
      bug("malformed error message", message);
    }
    return 0;
  }
  if (img.empty()) bug("decoded an empty image", "");
  if (static_cast<std::uint64_t>(img.width()) * img.height() > (std::uint64_t{1} << 22)) return 0;
  const compare::ImageMetrics same = compare::compare_images(img, img, 24);
  if (!same.size_match || same.max_diff != 0 || same.differing_pixels != 0 ||
      !(std::fabs(same.ssim - 1.0) < 1e-9)) {
    bug("an image differs from itself", std::to_string(same.ssim));
  }
  render::Image changed = img;
  changed.pixels()[0] = static_cast<std::uint8_t>(changed.pixels()[0] ^ 0xFF);
  const compare::ImageMetrics m = compare::compare_images(img, changed, 24);
  if (!std::isfinite(m.ssim) || !std::isfinite(m.mean) || !std::isfinite(m.rms) ||
      m.differing_pixels > 1) {
    bug("bad metrics for a one-pixel change", std::to_string(m.ssim));
  }
  const render::Image diff = compare::diff_image(img, changed, 24);
  if (diff.width() != img.width() || diff.height() != img.height()) bug("diff image size", "");
  return 0;
}
