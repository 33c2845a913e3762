// SPDX-License-Identifier: MIT
#include "render/font.h"

#include <atomic>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>
#include <stb/stb_rect_pack.h>
#include <stb/stb_truetype.h>

#include "core/atomic_file.h"
#include "core/error.h"

#ifndef AUVPLAN_FONT_FILE
#error "AUVPLAN_FONT_FILE must be defined by the build"
#endif

namespace auvplan::render {
namespace {

// Code point ranges (inclusive) baked into atlases; glyphs the font lacks are skipped.
constexpr std::pair<std::uint32_t, std::uint32_t> kRanges[] = {
    {0x20, 0x7E},     {0xA0, 0xFF},     {0x391, 0x3C9},   {0x2010, 0x2027},
    {0x2070, 0x209F}, {0x2212, 0x2212}, {0x2248, 0x2248}, {0x2264, 0x2265}};
constexpr std::uint32_t kFallback = '?';

// Horizontal oversampling of the atlas: glyphs can sit at half-pixel x positions without blur.
constexpr unsigned kHOversample = 2;

std::atomic<std::uint64_t> g_next_atlas_id{1};

}  // namespace

struct Font::Impl {
  std::string data;
  stbtt_fontinfo info{};
  int ascent = 0, descent = 0, line_gap = 0;  // font units; descent < 0
  std::map<std::uint32_t, int> glyph_index;   // supported code points
  std::vector<std::uint32_t> codepoints;      // same, in order
  mutable std::mutex mutex;
  mutable std::map<long, std::unique_ptr<GlyphAtlas>> atlases;  // key: size in 1/4 px

  std::uint32_t supported(std::uint32_t cp) const {
    return glyph_index.count(cp) != 0 ? cp : kFallback;
  }
};

std::vector<std::uint32_t> decode_utf8(std::string_view s) {
  std::vector<std::uint32_t> out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int extra = 0;
    std::uint32_t cp = 0;
    if (c < 0x80) {
      cp = c;
    } else if ((c & 0xE0) == 0xC0) {
      cp = c & 0x1FU;
      extra = 1;
    } else if ((c & 0xF0) == 0xE0) {
      cp = c & 0x0FU;
      extra = 2;
    } else if ((c & 0xF8) == 0xF0) {
      cp = c & 0x07U;
      extra = 3;
    } else {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    if (i + static_cast<std::size_t>(extra) >= s.size()) {  // truncated sequence
      out.push_back(0xFFFD);
      break;
    }
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      if ((cc & 0xC0) != 0x80) {
        ok = false;
        break;
      }
      cp = (cp << 6) | (cc & 0x3FU);
    }
    if (!ok) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    out.push_back(cp);
    i += 1 + static_cast<std::size_t>(extra);
  }
  return out;
}

Font::Font(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Font::~Font() = default;

std::shared_ptr<const Font> Font::load(const std::filesystem::path& path) {
  auto impl = std::make_unique<Impl>();
  impl->data = read_file(path);
  const auto* bytes = reinterpret_cast<const unsigned char*>(impl->data.data());
  const int offset = stbtt_GetFontOffsetForIndex(bytes, 0);
  if (offset < 0 || stbtt_InitFont(&impl->info, bytes, offset) == 0) {
    throw InputError(fmt::format("{}: error: not a TrueType font", path.string()));
  }
  stbtt_GetFontVMetrics(&impl->info, &impl->ascent, &impl->descent, &impl->line_gap);
  for (const auto& [lo, hi] : kRanges) {
    for (std::uint32_t cp = lo; cp <= hi; ++cp) {
      const int g = stbtt_FindGlyphIndex(&impl->info, static_cast<int>(cp));
      if (g != 0 || cp == ' ') {
        impl->glyph_index[cp] = g;
        impl->codepoints.push_back(cp);
      }
    }
  }
  if (impl->glyph_index.count(kFallback) == 0) {
    throw InputError(fmt::format("{}: error: font has no '?' glyph", path.string()));
  }
  return std::shared_ptr<const Font>(new Font(std::move(impl)));
}

std::shared_ptr<const Font> Font::default_font() {
  static const std::shared_ptr<const Font> font = load(AUVPLAN_FONT_FILE);
  return font;
}

TextMetrics Font::measure(std::string_view utf8, double size_px) const {
  const Impl& f = *impl_;
  const double scale =
      static_cast<double>(stbtt_ScaleForMappingEmToPixels(&f.info, static_cast<float>(size_px)));
  TextMetrics m;
  m.ascent = f.ascent * scale;
  m.descent = -f.descent * scale;
  int units = 0;
  int prev = -1;
  for (std::uint32_t cp : decode_utf8(utf8)) {
    const int g = f.glyph_index.at(f.supported(cp));
    if (prev >= 0) units += stbtt_GetGlyphKernAdvance(&f.info, prev, g);
    int advance = 0, lsb = 0;
    stbtt_GetGlyphHMetrics(&f.info, g, &advance, &lsb);
    units += advance;
    prev = g;
  }
  m.width = units * scale;
  return m;
}

const GlyphAtlas& Font::atlas(double pixel_size) const {
  const Impl& f = *impl_;
  const long key = std::lround(pixel_size * 4.0);
  std::lock_guard lock(f.mutex);
  if (auto it = f.atlases.find(key); it != f.atlases.end()) return *it->second;

  auto atlas = std::make_unique<GlyphAtlas>();
  atlas->pixel_size = static_cast<double>(key) / 4.0;
  const float em = static_cast<float>(atlas->pixel_size);
  std::vector<int> cps(f.codepoints.begin(), f.codepoints.end());
  std::vector<stbtt_packedchar> packed(cps.size());
  int width = 512, height = 256;
  for (;;) {
    atlas->coverage.assign(static_cast<std::size_t>(width) * height, 0);
    stbtt_pack_context ctx;
    if (stbtt_PackBegin(&ctx, atlas->coverage.data(), width, height, 0, 1, nullptr) == 0) {
      throw std::runtime_error("stbtt_PackBegin failed");
    }
    stbtt_PackSetOversampling(&ctx, kHOversample, 1);
    stbtt_pack_range range{};
    range.font_size = STBTT_POINT_SIZE(em);
    range.array_of_unicode_codepoints = cps.data();
    range.num_chars = static_cast<int>(cps.size());
    range.chardata_for_range = packed.data();
    const int ok = stbtt_PackFontRanges(&ctx, reinterpret_cast<const unsigned char*>(f.data.data()),
                                        0, &range, 1);
    stbtt_PackEnd(&ctx);
    if (ok != 0) break;
    if (height < width) {
      height *= 2;
    } else {
      width *= 2;
    }
    if (width > 8192) throw std::runtime_error(fmt::format("font atlas too large at {} px", em));
  }
  atlas->width = width;
  atlas->height = height;
  for (std::size_t i = 0; i < cps.size(); ++i) {
    const stbtt_packedchar& p = packed[i];
    atlas->glyphs[static_cast<std::uint32_t>(cps[i])] = {p.x0,   p.y0,   p.x1,    p.y1,
                                                         p.xoff, p.yoff, p.xoff2, p.yoff2};
  }
  atlas->id = g_next_atlas_id.fetch_add(1);
  const GlyphAtlas& ref = *atlas;
  f.atlases.emplace(key, std::move(atlas));
  return ref;
}

std::vector<GlyphQuad> Font::layout(std::string_view utf8, const TextStyle& style, Vec2 anchor,
                                    int oversample, const GlyphAtlas** atlas_out) const {
  const Impl& f = *impl_;
  const double ss = static_cast<double>(std::max(1, oversample));
  const GlyphAtlas& atlas = this->atlas(style.size_px * ss);
  if (atlas_out != nullptr) *atlas_out = &atlas;
  const TextMetrics m = measure(utf8, style.size_px);
  // Pen advances use the exact size (as measure() does); the atlas size is rounded to 1/4 px.
  const double scale = static_cast<double>(
      stbtt_ScaleForMappingEmToPixels(&f.info, static_cast<float>(style.size_px)));
  const double to_out = 1.0 / ss;  // atlas pixels -> output pixels

  double dx = 0.0;
  if (style.halign == HAlign::kCenter) dx = -0.5 * m.width;
  if (style.halign == HAlign::kRight) dx = -m.width;
  const double dy = baseline_offset(style.valign, m);  // y down
  const double theta = style.rotation_deg * std::numbers::pi / 180.0;
  const double c = std::cos(theta), s = std::sin(theta);
  // Local (u right along the text, v down) -> screen (x right, y down), counter-clockwise.
  auto rotate = [&](double u, double v) { return Vec2{u * c + v * s, -u * s + v * c}; };
  Vec2 origin = rotate(dx, dy);
  origin = {anchor.x + origin.x, anchor.y + origin.y};
  // Snap the pen origin to the supersampled pixel grid when the text is axis-aligned, so the
  // baseline lands on a pixel row (v is not oversampled) and small text stays crisp.
  const double quarter = std::remainder(style.rotation_deg, 90.0);
  if (std::abs(quarter) < 1e-9) {
    origin = {std::round(origin.x * ss) / ss, std::round(origin.y * ss) / ss};
  }

  std::vector<GlyphQuad> quads;
  const float iw = 1.0f / static_cast<float>(atlas.width);
  const float ih = 1.0f / static_cast<float>(atlas.height);
  double pen = 0.0;
  int prev = -1;
  for (std::uint32_t cp : decode_utf8(utf8)) {
    const std::uint32_t sc = f.supported(cp);
    const int g = f.glyph_index.at(sc);
    if (prev >= 0) pen += stbtt_GetGlyphKernAdvance(&f.info, prev, g) * scale;
    const GlyphAtlas::Glyph& gl = atlas.glyphs.at(sc);
    if (gl.x1 > gl.x0 && gl.y1 > gl.y0) {
      const double u0 = pen + gl.xoff * to_out, u1 = pen + gl.xoff2 * to_out;
      const double v0 = gl.yoff * to_out, v1 = gl.yoff2 * to_out;
      GlyphQuad q;
      const Vec2 local[4] = {{u0, v0}, {u0, v1}, {u1, v1}, {u1, v0}};
      for (int k = 0; k < 4; ++k) {
        const Vec2 r = rotate(local[k].x, local[k].y);
        q.corners[k] = {origin.x + r.x, origin.y + r.y};
      }
      q.s0 = static_cast<float>(gl.x0) * iw;
      q.t0 = static_cast<float>(gl.y0) * ih;
      q.s1 = static_cast<float>(gl.x1) * iw;
      q.t1 = static_cast<float>(gl.y1) * ih;
      quads.push_back(q);
    }
    int advance = 0, lsb = 0;
    stbtt_GetGlyphHMetrics(&f.info, g, &advance, &lsb);
    pen += advance * scale;
    prev = g;
  }
  return quads;
}

}  // namespace auvplan::render
