// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "render/types.h"

namespace auvplan::render {

/// Horizontal anchor of a text run relative to its position.
enum class HAlign { kLeft, kCenter, kRight };
/// Vertical anchor: the font's ascent line, the middle between ascent and descent, the baseline,
/// or the descent line. Font-wide (not per-string) so labels in a row line up.
enum class VAlign { kTop, kMiddle, kBaseline, kBottom };

/// How a text run looks and where it sits relative to its anchor point.
struct TextStyle {
  double size_px = 12.0;              ///< em size in output pixels (CSS-like font-size), > 0
  Color color = colors::kBlack;       ///< fill colour (alpha multiplies coverage)
  HAlign halign = HAlign::kLeft;      ///< horizontal anchor
  VAlign valign = VAlign::kBaseline;  ///< vertical anchor
  double rotation_deg = 0.0;  ///< counter-clockwise rotation about the anchor; 90 for y labels
};

/// Size of a text run in pixels: advance width, and the font's ascent/descent at that size.
struct TextMetrics {
  double width = 0.0;
  double ascent = 0.0;   ///< above the baseline, > 0
  double descent = 0.0;  ///< below the baseline, > 0
  double height() const { return ascent + descent; }
};

/// How far below the anchor's y the baseline of text measured `m` sits for vertical anchor `v`
/// (pixels, y down): the one rule the raster canvas and the SVG writer share.
inline double baseline_offset(VAlign v, const TextMetrics& m) {
  switch (v) {
    case VAlign::kTop:
      return m.ascent;
    case VAlign::kMiddle:
      return 0.5 * (m.ascent - m.descent);
    case VAlign::kBaseline:
      return 0.0;
    case VAlign::kBottom:
      return -m.descent;
  }
  return 0.0;
}

/// One glyph of a laid-out text run: its four corners in output pixels (counter-clockwise from the
/// top-left of the unrotated glyph: top-left, bottom-left, bottom-right, top-right) and its
/// texture rectangle in the atlas (normalised).
struct GlyphQuad {
  Vec2 corners[4];
  float s0 = 0, t0 = 0, s1 = 0, t1 = 0;
};

/// A packed 8-bit coverage atlas of the font's glyphs at one pixel size. Internal to rendering,
/// but GL-free: the backend uploads `coverage` as a texture.
struct GlyphAtlas {
  struct Glyph {
    std::uint16_t x0, y0, x1, y1;    ///< atlas pixel rectangle
    float xoff, yoff, xoff2, yoff2;  ///< quad relative to the pen, in atlas pixels
  };
  double pixel_size = 0.0;  ///< em size the glyphs were rasterised at
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> coverage{};   ///< width × height, row 0 at the top
  std::map<std::uint32_t, Glyph> glyphs;  ///< by Unicode code point
  std::uint64_t id = 0;                   ///< process-unique, for texture caches
};

/// A TrueType font (stb_truetype): measures text and lays it out as glyph quads. Covers ASCII,
/// Latin-1, Greek, general punctuation (– — …), super/subscript digits, − ≈ ≤ ≥; other code
/// points render as '?'. Thread-safe; atlases are built lazily per size and cached.
class Font {
 public:
  /// Loads a .ttf file. Throws InputError ("PATH: error: not a TrueType font") when unreadable.
  static std::shared_ptr<const Font> load(const std::filesystem::path& path);
  /// DejaVu Sans from AUVPLAN_FONT_FILE (configured at build time), loaded once per process.
  static std::shared_ptr<const Font> default_font();

  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// Width and ascent/descent of `utf8` at `size_px` (em size). Precondition: size_px > 0.
  TextMetrics measure(std::string_view utf8, double size_px) const;

  /// Lays out `utf8` with `style` anchored at `anchor` (output pixels). `oversample` is the
  /// renderer's supersampling factor: glyphs come from the atlas at size_px × oversample and the
  /// baseline snaps to that pixel grid for crisp text. `atlas` receives the atlas used.
  std::vector<GlyphQuad> layout(std::string_view utf8, const TextStyle& style, Vec2 anchor,
                                int oversample, const GlyphAtlas** atlas) const;

  /// The glyph atlas at `pixel_size` (rounded to 1/4 px), built on first use.
  const GlyphAtlas& atlas(double pixel_size) const;

 private:
  struct Impl;
  explicit Font(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Decodes UTF-8 into code points; malformed bytes become U+FFFD.
std::vector<std::uint32_t> decode_utf8(std::string_view utf8);

}  // namespace auvplan::render
