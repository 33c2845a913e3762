// SPDX-License-Identifier: MIT
#include "render/canvas.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace auvplan::render {
namespace {

void check_line_style(const LineStyle& s) {
  if (!(s.width_px > 0.0))
    throw std::invalid_argument(fmt::format("line width_px must be > 0, got {}", s.width_px));
  if (s.dash.size() % 2 != 0)
    throw std::invalid_argument("line dash needs an even number of lengths");
  for (double d : s.dash) {
    if (!(d > 0.0))
      throw std::invalid_argument(fmt::format("line dash lengths must be > 0, got {}", d));
  }
}

}  // namespace

Canvas::Canvas(int width, int height, Color background, std::shared_ptr<const Font> font)
    : width_(width), height_(height), background_(background), font_(std::move(font)) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384) {
    throw std::invalid_argument(
        fmt::format("canvas size must be in [1, 16384], got {}x{}", width, height));
  }
  if (!font_) throw std::invalid_argument("canvas font must not be null");
}

void Canvas::line(Vec2 a, Vec2 b, const LineStyle& style) {
  const Vec2 pts[2] = {a, b};
  polyline(pts, style);
}

void Canvas::polyline(std::span<const Vec2> points, const LineStyle& style,
                      std::span<const Color> colors, bool closed) {
  check_line_style(style);
  if (!colors.empty() && colors.size() != points.size()) {
    throw std::invalid_argument(
        fmt::format("polyline colors: expected {} values, got {}", points.size(), colors.size()));
  }
  if (points.size() < 2) return;
  commands_.emplace_back(
      LineCmd{{points.begin(), points.end()}, {colors.begin(), colors.end()}, style, closed});
}

void Canvas::fill_rect(const Rect& rect, Color color) {
  if (rect.width <= 0.0 || rect.height <= 0.0) return;
  commands_.emplace_back(RectCmd{rect, color});
}

void Canvas::stroke_rect(const Rect& r, const LineStyle& style) {
  const Vec2 pts[4] = {
      {r.left(), r.top()}, {r.right(), r.top()}, {r.right(), r.bottom()}, {r.left(), r.bottom()}};
  polyline(pts, style, {}, true);
}

void Canvas::fill_polygon(std::span<const Vec2> points, Color color) {
  if (points.size() < 3) return;
  commands_.emplace_back(PolygonCmd{{points.begin(), points.end()}, color});
}

void Canvas::marker(Vec2 center, const MarkerStyle& style) { markers({&center, 1}, style); }

void Canvas::markers(std::span<const Vec2> centers, const MarkerStyle& style) {
  if (!(style.size_px > 0.0)) throw std::invalid_argument("marker size_px must be > 0");
  if (centers.empty()) return;
  commands_.emplace_back(MarkerCmd{{centers.begin(), centers.end()}, style});
}

void Canvas::image(const Rect& dst, std::shared_ptr<const Image> image, ImageFilter filter) {
  if (!image || image->empty()) throw std::invalid_argument("canvas image must not be empty");
  commands_.emplace_back(ImageCmd{dst, std::move(image), filter});
}

void Canvas::text(Vec2 anchor, std::string_view utf8, const TextStyle& style) {
  if (!(style.size_px > 0.0))
    throw std::invalid_argument(fmt::format("text size_px must be > 0, got {}", style.size_px));
  if (utf8.empty()) return;
  commands_.emplace_back(TextCmd{anchor, std::string(utf8), style});
}

TextMetrics Canvas::measure_text(std::string_view utf8, double size_px) const {
  return font_->measure(utf8, size_px);
}

Rect Canvas::text_bounds(Vec2 anchor, std::string_view utf8, const TextStyle& style) const {
  const TextMetrics m = measure_text(utf8, style.size_px);
  double x0 = 0.0;
  if (style.halign == HAlign::kCenter) x0 = -0.5 * m.width;
  if (style.halign == HAlign::kRight) x0 = -m.width;
  const double base = baseline_offset(style.valign, m);
  const double theta = style.rotation_deg * std::numbers::pi / 180.0;
  const double c = std::cos(theta), s = std::sin(theta);
  const Vec2 local[4] = {{x0, base - m.ascent},
                         {x0 + m.width, base - m.ascent},
                         {x0 + m.width, base + m.descent},
                         {x0, base + m.descent}};
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const Vec2& p : local) {
    const double x = anchor.x + p.x * c + p.y * s, y = anchor.y - p.x * s + p.y * c;
    xmin = std::min(xmin, x);
    xmax = std::max(xmax, x);
    ymin = std::min(ymin, y);
    ymax = std::max(ymax, y);
  }
  return {xmin, ymin, xmax - xmin, ymax - ymin};
}

void Canvas::push_clip(const Rect& rect) {
  ++clip_depth_;
  commands_.emplace_back(ClipCmd{true, rect});
}

void Canvas::pop_clip() {
  if (clip_depth_ == 0) throw std::logic_error("Canvas::pop_clip without push_clip");
  --clip_depth_;
  commands_.emplace_back(ClipCmd{false, {}});
}

void Canvas::scene(Scene s, const Rect& viewport) {
  scene(std::make_shared<const Scene>(std::move(s)), viewport);
}

void Canvas::scene(std::shared_ptr<const Scene> s, const Rect& viewport) {
  if (!s) throw std::invalid_argument("canvas scene must not be null");
  if (viewport.width < 1.0 || viewport.height < 1.0) {
    throw std::invalid_argument("scene viewport must be at least 1x1 pixels");
  }
  commands_.emplace_back(SceneCmd{std::move(s), viewport});
}

}  // namespace auvplan::render
