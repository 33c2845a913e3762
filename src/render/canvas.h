// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "render/font.h"
#include "render/image.h"
#include "render/scene.h"
#include "render/types.h"

namespace auvplan::render {

/// How the ends of an open line look.
enum class LineCap { kButt, kSquare, kRound };

/// Stroke of a 2D line: colour, width and optional dash pattern, all in output pixels.
struct LineStyle {
  Color color = colors::kBlack;
  double width_px = 1.0;       ///< > 0; lines are anti-aliased analytically at any width
  std::vector<double> dash{};  ///< on/off lengths in px (even count, each > 0); empty = solid
  LineCap cap = LineCap::kButt;
};

enum class MarkerShape { kCircle, kSquare, kDiamond, kTriangleUp, kTriangleDown, kCross, kPlus };

/// A 2D point marker: shape, diameter, fill and edge.
struct MarkerStyle {
  MarkerShape shape = MarkerShape::kCircle;
  double size_px = 8.0;               ///< outer diameter
  Color fill = colors::kBlack;        ///< ignored by kCross and kPlus
  Color edge = colors::kTransparent;  ///< outline (and the strokes of kCross and kPlus)
  double edge_width_px = 1.0;
};

enum class ImageFilter { kNearest, kLinear };

/// A recorded list of 2D drawing commands in output-pixel coordinates (x right, y down, origin at
/// the top-left corner), drawn in order (painter's algorithm), plus 3D scenes placed in viewports.
/// GL-free: a Renderer turns it into an Image. Text is measured here, so layout code (charts) can
/// size things before anything is drawn.
class Canvas {
 public:
  struct LineCmd {
    std::vector<Vec2> points;
    std::vector<Color> colors;
    LineStyle style;
    bool closed;
  };
  struct PolygonCmd {
    std::vector<Vec2> points;
    Color color;
  };
  struct RectCmd {
    Rect rect;
    Color color;
  };
  struct MarkerCmd {
    std::vector<Vec2> centers;
    MarkerStyle style;
  };
  struct ImageCmd {
    Rect dst;
    std::shared_ptr<const Image> image;
    ImageFilter filter;
  };
  struct TextCmd {
    Vec2 anchor;
    std::string text;
    TextStyle style;
  };
  struct ClipCmd {
    bool push;
    Rect rect;
  };
  struct SceneCmd {
    std::shared_ptr<const Scene> scene;
    Rect viewport;
  };
  using Command =
      std::variant<LineCmd, PolygonCmd, RectCmd, MarkerCmd, ImageCmd, TextCmd, ClipCmd, SceneCmd>;

  /// A width × height canvas (each in [1, 16384]) cleared to `background`. Throws
  /// std::invalid_argument for a bad size or a null font.
  Canvas(int width, int height, Color background = colors::kWhite,
         std::shared_ptr<const Font> font = Font::default_font());

  int width() const { return width_; }
  int height() const { return height_; }
  Rect bounds() const {
    return {0.0, 0.0, static_cast<double>(width_), static_cast<double>(height_)};
  }
  Color background() const { return background_; }
  const Font& font() const { return *font_; }
  const std::shared_ptr<const Font>& font_ptr() const { return font_; }

  /// A straight line segment.
  void line(Vec2 a, Vec2 b, const LineStyle& style);
  /// A polyline (>= 2 points; fewer draws nothing) with mitred joins; `colors` empty or one per
  /// point (interpolated along segments); `closed` joins the last point to the first.
  void polyline(std::span<const Vec2> points, const LineStyle& style,
                std::span<const Color> colors = {}, bool closed = false);
  /// A filled axis-aligned rectangle (alpha blends).
  void fill_rect(const Rect& rect, Color color);
  /// The outline of a rectangle, centred on its edges.
  void stroke_rect(const Rect& rect, const LineStyle& style);
  /// A filled polygon (>= 3 points), even–odd rule, concave and self-intersecting shapes allowed.
  void fill_polygon(std::span<const Vec2> points, Color color);
  /// One or many markers of one style.
  void marker(Vec2 center, const MarkerStyle& style);
  void markers(std::span<const Vec2> centers, const MarkerStyle& style);
  /// An image stretched over `dst`.
  void image(const Rect& dst, std::shared_ptr<const Image> image,
             ImageFilter filter = ImageFilter::kLinear);
  /// A run of UTF-8 text anchored at `anchor` (see TextStyle for alignment and rotation).
  void text(Vec2 anchor, std::string_view utf8, const TextStyle& style);
  /// Width and ascent/descent of text at `size_px`, as text() will draw it.
  TextMetrics measure_text(std::string_view utf8, double size_px) const;
  /// Axis-aligned box that text() with these arguments covers (advance width × ascent+descent,
  /// rotated about the anchor).
  Rect text_bounds(Vec2 anchor, std::string_view utf8, const TextStyle& style) const;
  /// Restricts the following commands to `rect` (intersected with the current clip) until the
  /// matching pop_clip(). Throws std::logic_error on an unmatched pop.
  void push_clip(const Rect& rect);
  void pop_clip();
  /// Draws a 3D scene into `viewport` (depth cleared first); its labels are drawn on top.
  void scene(Scene scene, const Rect& viewport);
  void scene(std::shared_ptr<const Scene> scene, const Rect& viewport);

  const std::vector<Command>& commands() const { return commands_; }

 private:
  int width_;
  int height_;
  Color background_;
  std::shared_ptr<const Font> font_;
  std::vector<Command> commands_{};
  int clip_depth_ = 0;
};

}  // namespace auvplan::render
