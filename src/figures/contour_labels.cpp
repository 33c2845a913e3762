// SPDX-License-Identifier: MIT
#include "figures/contour_labels.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "render/ticks.h"

namespace auvplan::figures {
namespace {

using render::Rect;
using render::Vec2;

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Corners of a text run centred on `at`, rotated by `angle_deg` (counter-clockwise on screen),
// grown by `pad` pixels.
std::vector<Vec2> rotated_box(Vec2 at, double w, double h, double angle_deg, double pad) {
  const double a = angle_deg * kDegToRad;
  const Vec2 u{std::cos(a), -std::sin(a)}, v{std::sin(a), std::cos(a)};
  const double hw = 0.5 * w + pad, hh = 0.5 * h + pad;
  std::vector<Vec2> out;
  for (const auto& [su, sv] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
    out.push_back({at.x + su * hw * u.x + sv * hh * v.x, at.y + su * hw * u.y + sv * hh * v.y});
  }
  return out;
}

Rect bounds_of(const std::vector<Vec2>& pts) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Vec2& p : pts) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

// Pixel polyline of a contour line and its cumulative length.
struct PixelLine {
  std::vector<Vec2> px;
  std::vector<double> cum{0.0};

  Vec2 point_at(double d) const {
    d = std::clamp(d, 0.0, cum.back());
    const auto j = std::clamp<std::size_t>(
        static_cast<std::size_t>(std::lower_bound(cum.begin(), cum.end(), d) - cum.begin()), 1,
        px.size() - 1);
    const double tt = (d - cum[j - 1]) / std::max(cum[j] - cum[j - 1], 1e-9);
    return Vec2{px[j - 1].x + tt * (px[j].x - px[j - 1].x),
                px[j - 1].y + tt * (px[j].y - px[j - 1].y)};
  }
};

PixelLine pixel_line(const render::ChartLayout& layout, const ContourLine& line) {
  PixelLine out;
  for (std::size_t i = 0; i < line.x.size(); ++i)
    out.px.push_back(layout.to_px(line.x[i], line.y[i]));
  if (line.closed && !out.px.empty()) out.px.push_back(out.px.front());
  for (std::size_t i = 1; i < out.px.size(); ++i) {
    out.cum.push_back(out.cum.back() +
                      std::hypot(out.px[i].x - out.px[i - 1].x, out.px[i].y - out.px[i - 1].y));
  }
  return out;
}

// A label centred at distance `target` along the line, if it fits inside `inner` and clashes with
// nothing in `taken` (to which its box is then added).
std::optional<ContourLabel> try_label(const render::Canvas& canvas, const PixelLine& line,
                                      double target, double w, const std::string& text, double font,
                                      const Rect& inner, const FigureStyle& style,
                                      std::vector<Rect>& taken) {
  const Vec2 at = line.point_at(target);
  // Direction over about a label's width, for a steady angle on wiggly lines.
  const Vec2 a = line.point_at(target - w), b = line.point_at(target + w);
  double angle = -std::atan2(b.y - a.y, b.x - a.x) / kDegToRad;
  // Upright text, angles in (−80°, 100°]: near-vertical lines all read bottom to top instead of
  // flipping with the sign of a small tilt.
  if (angle > 100.0) angle -= 180.0;
  if (angle <= -80.0) angle += 180.0;
  const double h = canvas.measure_text(text, font).height();
  const Rect box = bounds_of(rotated_box(at, w, h, angle, style.px(style.map.contour_label_room)));
  if (!inner.contains({box.left(), box.top()}) || !inner.contains({box.right(), box.bottom()})) {
    return std::nullopt;
  }
  for (const Rect& r : taken) {
    if (r.overlaps(box.inset(-style.px(style.map.contour_label_gap)))) return std::nullopt;
  }
  taken.push_back(box);
  return ContourLabel{at, angle, text};
}

}  // namespace

std::vector<ContourLabel> place_contour_labels(const render::Canvas& canvas,
                                               const render::ChartLayout& layout,
                                               const std::vector<ContourLine>& lines,
                                               double interval, const FigureStyle& style,
                                               std::vector<Rect>& taken) {
  std::vector<ContourLabel> out;
  const double font = style.font_px(TextRole::kContourLabel);
  const Rect inner = layout.plot.inset(style.px(style.map.contour_label_inset));
  std::map<double, int> per_level;  // labels so far per level: two are enough to read a map
  for (const ContourLine& contour : lines) {
    if (per_level[contour.level] >= 2) continue;
    const PixelLine line = pixel_line(layout, contour);
    const double length = line.cum.back();
    // The coast (0 m) needs no label; land contours read as heights, "+500".
    if (contour.level == 0.0) continue;
    const std::string text =
        contour.level < 0.0 ? fmt::format("+{}", render::format_number(-contour.level, interval))
                            : render::format_number(contour.level, interval);
    const double w = canvas.measure_text(text, font).width;
    if (length < std::max(style.px(style.map.contour_label_min_line), 4.0 * w)) continue;
    const int count = length > style.px(style.map.contour_label_long_line) ? 2 : 1;
    // Try the middle of each of `count` stretches first, then spots further out along the line.
    static constexpr double kShifts[] = {0.0, -0.15, 0.15, -0.3, 0.3, -0.4, 0.4};
    for (int c = 0; c < count; ++c) {
      for (double shift : kShifts) {
        const double target = length * (c + 0.5 + shift) / count;
        if (target < w || target > length - w) continue;
        if (auto label = try_label(canvas, line, target, w, text, font, inner, style, taken)) {
          out.push_back(*label);
          ++per_level[contour.level];
          break;
        }
      }
    }
  }
  return out;
}

void draw_contour_labels(render::Canvas& canvas, const Rect& plot,
                         const std::vector<ContourLabel>& labels, const FigureStyle& style) {
  const double font = style.font_px(TextRole::kContourLabel);
  canvas.push_clip(plot);
  for (const ContourLabel& l : labels) {
    const render::TextMetrics m = canvas.measure_text(l.text, font);
    canvas.fill_polygon(
        rotated_box(l.at, m.width, m.height(), l.angle_deg, style.px(style.map.contour_label_pad)),
        style.map.contour_label_backing);
    render::TextStyle ts =
        style.text(TextRole::kContourLabel, render::HAlign::kCenter, render::VAlign::kMiddle);
    ts.rotation_deg = l.angle_deg;
    canvas.text(l.at, l.text, ts);
  }
  canvas.pop_clip();
}

}  // namespace auvplan::figures
