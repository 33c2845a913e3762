// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <cstdint>

namespace auvplan::render {

/// A point or vector in a 2D pixel frame: x right, y down, origin at the image's top-left corner.
struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

/// A point or vector in 3D, in whatever frame the caller uses (scene data or world units).
struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

/// An axis-aligned rectangle in pixels: top-left corner (x, y), width and height >= 0.
struct Rect {
  double x = 0.0;
  double y = 0.0;
  double width = 0.0;
  double height = 0.0;

  double left() const { return x; }
  double right() const { return x + width; }
  double top() const { return y; }
  double bottom() const { return y + height; }
  Vec2 center() const { return {x + 0.5 * width, y + 0.5 * height}; }
  bool contains(Vec2 p) const {
    return p.x >= x && p.x <= x + width && p.y >= y && p.y <= y + height;
  }
  /// True when the two rectangles share interior area (touching edges do not count).
  bool overlaps(const Rect& o) const {
    return x < o.x + o.width && o.x < x + width && y < o.y + o.height && o.y < y + height;
  }
  /// This rectangle shrunk by `d` pixels on every side (never below zero size).
  Rect inset(double d) const {
    return {x + d, y + d, std::max(0.0, width - 2 * d), std::max(0.0, height - 2 * d)};
  }
};

/// An axis-aligned 3D box, min <= max per axis. A default box is empty (min > max).
struct Box3 {
  Vec3 min{1e300, 1e300, 1e300};
  Vec3 max{-1e300, -1e300, -1e300};

  bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
  /// Grows the box to hold `p`.
  void extend(const Vec3& p) {
    min = {std::min(min.x, p.x), std::min(min.y, p.y), std::min(min.z, p.z)};
    max = {std::max(max.x, p.x), std::max(max.y, p.y), std::max(max.z, p.z)};
  }
  void extend(const Box3& b) {
    if (!b.empty()) {
      extend(b.min);
      extend(b.max);
    }
  }
  Vec3 center() const {
    return {0.5 * (min.x + max.x), 0.5 * (min.y + max.y), 0.5 * (min.z + max.z)};
  }
};

/// A colour: gamma-encoded sRGB channels and alpha (opacity), each in [0, 1]. Blending happens in
/// sRGB space, as in most plotting tools.
struct Color {
  float r = 0.0f;
  float g = 0.0f;
  float b = 0.0f;
  float a = 1.0f;

  /// From 0xRRGGBB, opaque.
  static constexpr Color hex(std::uint32_t rgb, float alpha = 1.0f) {
    return {static_cast<float>((rgb >> 16) & 0xFF) / 255.0f,
            static_cast<float>((rgb >> 8) & 0xFF) / 255.0f, static_cast<float>(rgb & 0xFF) / 255.0f,
            alpha};
  }
  /// From 8-bit channels.
  static constexpr Color rgb8(int r8, int g8, int b8, float alpha = 1.0f) {
    return {static_cast<float>(r8) / 255.0f, static_cast<float>(g8) / 255.0f,
            static_cast<float>(b8) / 255.0f, alpha};
  }
  /// The same colour with opacity `alpha`.
  constexpr Color with_alpha(float alpha) const { return {r, g, b, alpha}; }
  friend constexpr bool operator==(const Color&, const Color&) = default;
};

namespace colors {
inline constexpr Color kBlack{0.0f, 0.0f, 0.0f, 1.0f};
inline constexpr Color kWhite{1.0f, 1.0f, 1.0f, 1.0f};
inline constexpr Color kRed = Color::hex(0xD00000);
inline constexpr Color kTransparent{0.0f, 0.0f, 0.0f, 0.0f};
inline constexpr Color kGrid = Color::hex(0xDDDDDD);
inline constexpr Color kDarkGray = Color::hex(0x333333);
}  // namespace colors

}  // namespace auvplan::render
