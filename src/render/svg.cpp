// SPDX-License-Identifier: MIT
#include "render/svg.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <variant>

#include <fmt/format.h>

#include "core/html.h"

namespace auvplan::render {
namespace {

// Numbers with two decimals at most and no trailing zeros: small files, stable text.
std::string num(double v) {
  if (!std::isfinite(v)) return "0";
  std::string s = fmt::format("{:.2f}", v);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string rgb(Color c) {
  auto b = [](float v) {
    return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  };
  return fmt::format("#{:02x}{:02x}{:02x}", b(c.r), b(c.g), b(c.b));
}

std::string fill_attr(Color c) {
  if (c.a <= 0.0f) return "fill=\"none\"";
  std::string s = fmt::format("fill=\"{}\"", rgb(c));
  if (c.a < 1.0f) s += fmt::format(" fill-opacity=\"{}\"", num(c.a));
  return s;
}

std::string stroke_attr(Color c, double width, const std::vector<double>& dash = {},
                        LineCap cap = LineCap::kButt) {
  std::string s = fmt::format("stroke=\"{}\" stroke-width=\"{}\"", rgb(c), num(width));
  if (c.a < 1.0f) s += fmt::format(" stroke-opacity=\"{}\"", num(c.a));
  if (!dash.empty()) {
    s += " stroke-dasharray=\"";
    for (std::size_t i = 0; i < dash.size(); ++i) {
      if (i > 0) s += ' ';
      s += num(dash[i]);
    }
    s += "\"";
  }
  if (cap == LineCap::kRound) s += " stroke-linecap=\"round\"";
  if (cap == LineCap::kSquare) s += " stroke-linecap=\"square\"";
  return s;
}

std::string points_attr(std::span<const Vec2> pts) {
  std::string s;
  for (const Vec2& p : pts) {
    if (!s.empty()) s += ' ';
    s += num(p.x);
    s += ',';
    s += num(p.y);
  }
  return s;
}

std::string image_element(const Rect& dst, const Image& image, ImageFilter filter) {
  const std::vector<std::uint8_t> png = encode_png(image, {.compression_level = 6});
  return fmt::format(
      "<image x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" preserveAspectRatio=\"none\"{} "
      "href=\"data:image/png;base64,{}\"/>\n",
      num(dst.x), num(dst.y), num(dst.width), num(dst.height),
      filter == ImageFilter::kNearest ? " style=\"image-rendering:pixelated\"" : "", base64(png));
}

class SvgWriter {
 public:
  SvgWriter(const Canvas& canvas, const SceneRasterizer& rasterize)
      : canvas_(canvas), rasterize_(rasterize) {}

  void operator()(const Canvas::LineCmd& c) {
    const LineStyle& st = c.style;
    if (c.colors.empty() || c.points.size() < 2) {
      out_ += fmt::format("<{} points=\"{}\" fill=\"none\" {} stroke-linejoin=\"miter\"/>\n",
                          c.closed ? "polygon" : "polyline", points_attr(c.points),
                          stroke_attr(st.color, st.width_px, st.dash, st.cap));
      return;
    }
    // Per-point colours: one segment each, in the mean of its ends' colours.
    for (std::size_t i = 0; i + 1 < c.points.size(); ++i) {
      const Color a = c.colors[i], b = c.colors[i + 1];
      const Color m{0.5f * (a.r + b.r), 0.5f * (a.g + b.g), 0.5f * (a.b + b.b), 0.5f * (a.a + b.a)};
      const Vec2 seg[2] = {c.points[i], c.points[i + 1]};
      out_ += fmt::format("<polyline points=\"{}\" fill=\"none\" {}/>\n", points_attr(seg),
                          stroke_attr(m, st.width_px, st.dash,
                                      st.cap == LineCap::kButt ? LineCap::kRound : st.cap));
    }
  }
  void operator()(const Canvas::PolygonCmd& c) {
    out_ += fmt::format("<polygon points=\"{}\" {} fill-rule=\"evenodd\"/>\n",
                        points_attr(c.points), fill_attr(c.color));
  }
  void operator()(const Canvas::RectCmd& c) {
    out_ += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" {}/>\n", num(c.rect.x),
                        num(c.rect.y), num(c.rect.width), num(c.rect.height), fill_attr(c.color));
  }
  void operator()(const Canvas::MarkerCmd& c) {
    for (const Vec2& p : c.centers) marker(p, c.style);
  }
  void operator()(const Canvas::ImageCmd& c) { out_ += image_element(c.dst, *c.image, c.filter); }
  void operator()(const Canvas::TextCmd& c) {
    const TextStyle& st = c.style;
    const TextMetrics m = canvas_.measure_text(c.text, st.size_px);
    // The baseline where the canvas puts it; the horizontal anchor as SVG's text-anchor.
    const double base = baseline_offset(st.valign, m);
    const char* anchor = st.halign == HAlign::kCenter  ? "middle"
                         : st.halign == HAlign::kRight ? "end"
                                                       : "start";
    std::string transform;
    if (st.rotation_deg != 0.0) {
      transform = fmt::format(" transform=\"rotate({} {} {})\"", num(-st.rotation_deg),
                              num(c.anchor.x), num(c.anchor.y));
    }
    out_ +=
        fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"{}\" text-anchor=\"{}\" {}{}>{}</text>\n",
                    num(c.anchor.x), num(c.anchor.y + base), num(st.size_px), anchor,
                    fill_attr(st.color), transform, html_escape(c.text));
  }
  void operator()(const Canvas::ClipCmd& c) {
    if (!c.push) {
      out_ += "</g>\n";
      return;
    }
    const int id = ++clips_;
    out_ += fmt::format(
        "<clipPath id=\"c{0}\"><rect x=\"{1}\" y=\"{2}\" width=\"{3}\" "
        "height=\"{4}\"/></clipPath><g "
        "clip-path=\"url(#c{0})\">\n",
        id, num(c.rect.x), num(c.rect.y), num(c.rect.width), num(c.rect.height));
  }
  void operator()(const Canvas::SceneCmd& c) {
    if (!rasterize_) throw std::invalid_argument("svg: a 3D scene needs a rasterizer");
    const int w = std::max(1, static_cast<int>(std::lround(c.viewport.width)));
    const int h = std::max(1, static_cast<int>(std::lround(c.viewport.height)));
    Canvas sub(w, h, canvas_.background(), canvas_.font_ptr());
    sub.scene(c.scene, {0.0, 0.0, static_cast<double>(w), static_cast<double>(h)});
    out_ += image_element(c.viewport, rasterize_(sub), ImageFilter::kLinear);
  }

  std::string take() { return std::move(out_); }

 private:
  void marker(Vec2 c, const MarkerStyle& s) {
    const double r = 0.5 * s.size_px;
    const bool edged = s.edge.a > 0.0f && s.edge_width_px > 0.0;
    const std::string edge =
        edged ? stroke_attr(s.edge, s.edge_width_px) : std::string("stroke=\"none\"");
    std::vector<Vec2> shape;
    switch (s.shape) {
      case MarkerShape::kCircle:
        out_ += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" {} {}/>\n", num(c.x), num(c.y),
                            num(edged ? r - 0.5 * s.edge_width_px : r), fill_attr(s.fill), edge);
        return;
      case MarkerShape::kCross:
      case MarkerShape::kPlus: {
        const double a = s.shape == MarkerShape::kCross ? r * std::sqrt(0.5) : r;
        const Color color = edged ? s.edge : s.fill;
        const double w = edged ? s.edge_width_px : std::max(1.5, 0.18 * s.size_px);
        const bool x = s.shape == MarkerShape::kCross;
        out_ +=
            fmt::format("<path d=\"M{} {}L{} {}M{} {}L{} {}\" fill=\"none\" {}/>\n", num(c.x - a),
                        num(x ? c.y - a : c.y), num(c.x + a), num(x ? c.y + a : c.y),
                        num(x ? c.x - a : c.x), num(x ? c.y + a : c.y - a), num(x ? c.x + a : c.x),
                        num(x ? c.y - a : c.y + a), stroke_attr(color, w));
        return;
      }
      case MarkerShape::kSquare: {
        const double h = r * 0.886;
        shape = {{c.x - h, c.y - h}, {c.x + h, c.y - h}, {c.x + h, c.y + h}, {c.x - h, c.y + h}};
        break;
      }
      case MarkerShape::kDiamond:
        shape = {{c.x, c.y - r}, {c.x + r, c.y}, {c.x, c.y + r}, {c.x - r, c.y}};
        break;
      case MarkerShape::kTriangleUp:
        shape = {
            {c.x, c.y - r}, {c.x + 0.866 * r, c.y + 0.5 * r}, {c.x - 0.866 * r, c.y + 0.5 * r}};
        break;
      case MarkerShape::kTriangleDown:
        shape = {
            {c.x, c.y + r}, {c.x - 0.866 * r, c.y - 0.5 * r}, {c.x + 0.866 * r, c.y - 0.5 * r}};
        break;
    }
    out_ += fmt::format("<polygon points=\"{}\" {} {}/>\n", points_attr(shape), fill_attr(s.fill),
                        edge);
  }

  const Canvas& canvas_;
  const SceneRasterizer& rasterize_;
  std::string out_;
  int clips_ = 0;
};

}  // namespace

std::string base64(std::span<const std::uint8_t> bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n =
        (static_cast<std::uint32_t>(bytes[i]) << 16) |
        (i + 1 < bytes.size() ? static_cast<std::uint32_t>(bytes[i + 1]) << 8 : 0U) |
        (i + 2 < bytes.size() ? static_cast<std::uint32_t>(bytes[i + 2]) : 0U);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[n & 63] : '=';
  }
  return out;
}

std::string svg_document(const Canvas& canvas, const SceneRasterizer& rasterize,
                         const SvgOptions& options) {
  const double w = canvas.width(), h = canvas.height();
  const std::string size =
      options.dpi > 0.0 ? fmt::format("width=\"{}mm\" height=\"{}mm\"", num(w / options.dpi * 25.4),
                                      num(h / options.dpi * 25.4))
                        : fmt::format("width=\"{}\" height=\"{}\"", num(w), num(h));
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" {} viewBox=\"0 0 {} {}\" "
      "font-family=\"DejaVu Sans, Verdana, sans-serif\">\n",
      size, num(w), num(h));
  if (!options.title.empty()) out += "<title>" + html_escape(options.title) + "</title>\n";
  if (!options.description.empty())
    out += "<desc>" + html_escape(options.description) + "</desc>\n";
  out += fmt::format("<rect width=\"{}\" height=\"{}\" {}/>\n", num(w), num(h),
                     fill_attr(canvas.background()));
  SvgWriter writer(canvas, rasterize);
  for (const Canvas::Command& c : canvas.commands()) std::visit(writer, c);
  return out + writer.take() + "</svg>\n";
}

}  // namespace auvplan::render
