// SPDX-License-Identifier: MIT
#include "report/figure_common.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "optim/optimizer.h"
#include "render/ticks.h"

namespace auvplan::report {
namespace {

using render::Color;

// Okabe–Ito colours first (the four base algorithms), then further distinct ones for ablation
// variants. Yellow and sky blue are left out: they vanish on white charts and on the light
// (shallow) end of the depth maps.
constexpr Color kPalette[] = {
    Color::hex(0xD55E00),  // vermillion: amfa
    Color::hex(0x0072B2),  // blue: fa
    Color::hex(0x009E73),  // bluish green: pso
    Color::hex(0xCC79A7),  // reddish purple: ga
    Color::hex(0xE69F00),  // orange
    Color::hex(0x56B4E9),  // sky blue
    Color::hex(0x6A3D9A),  // purple
    Color::hex(0x8C510A),  // brown
    Color::hex(0x222222),  // near black
    Color::hex(0xF0027F),  // magenta
    Color::hex(0x1B9E77),  // teal
    Color::hex(0x808000),  // olive
    Color::hex(0x888888),  // grey
    Color::hex(0x1F3A93),  // navy
    Color::hex(0xC9A400),  // gold
};
constexpr std::size_t kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);

std::string hemisphere_label(double value, double step, const char* positive, const char* negative) {
  // format_number prints the sign with U+2212; a hemisphere letter replaces it.
  const double shown = std::abs(value) <= std::abs(step) * 1e-9 ? 0.0 : value;
  std::string number = render::format_number(std::abs(shown), step);
  if (shown == 0.0) return number + "\u00B0";
  return number + "\u00B0" + (shown > 0 ? positive : negative);
}

}  // namespace

Color algorithm_color(std::string_view id, std::size_t index) {
  if (id == "amfa") return kPalette[0];
  if (id == "fa") return kPalette[1];
  if (id == "pso") return kPalette[2];
  if (id == "ga") return kPalette[3];
  return kPalette[4 + index % (kPaletteSize - 4)];
}

std::string algorithm_label(std::string_view id) {
  // Variants keep their label, as the benchmark tables print them, so legend and table match.
  return optim::optimizer_display_name(id);
}

render::Colormap depth_colormap(std::string_view id) {
  if (id == "deep") return render::Colormap::named("deep");
  // viridis and cividis run dark → light; shallow water is drawn light, as on nautical charts.
  if (id == "viridis") return render::Colormap::named("viridis_r");
  if (id == "cividis") return render::Colormap::named("cividis_r");
  if (id == "haxby") return render::Colormap::named("batlow_r");
  if (id == "gray") {
    return render::Colormap("gray", {Color::hex(0xF2F2F2), Color::hex(0x303030)});
  }
  throw std::invalid_argument(
      fmt::format("unknown colormap '{}' (expected one of: deep, viridis, cividis, haxby, gray)", id));
}

std::string depth_colormap_render_id(std::string_view id) {
  if (id == "deep") return "deep";
  if (id == "viridis") return "viridis_r";
  if (id == "cividis") return "cividis_r";
  if (id == "haxby") return "batlow_r";
  if (id == "gray") return "";
  throw std::invalid_argument(
      fmt::format("unknown colormap '{}' (expected one of: deep, viridis, cividis, haxby, gray)", id));
}

render::Rect draw_gradient_bar(render::Canvas& canvas, const render::Rect& bar,
                               const render::Colormap& map, double lo, double hi,
                               const std::string& label, bool low_first, double scale) {
  const bool vertical = bar.height >= bar.width;
  const int n = std::max(2, static_cast<int>(std::lround(vertical ? bar.height : bar.width)));
  auto img = std::make_shared<render::Image>(vertical ? 1 : n, vertical ? n : 1);
  // Fraction along the bar (0 at the top or left) of a value.
  auto frac = [&](double v) {
    const double t = hi > lo ? (v - lo) / (hi - lo) : 0.5;
    return (vertical && !low_first) ? 1.0 - t : t;
  };
  for (int k = 0; k < n; ++k) {
    const double f = (k + 0.5) / n;
    const double t = (vertical && !low_first) ? 1.0 - f : f;
    const Color c = map.map(lo + t * (hi - lo), lo, hi);
    if (vertical) {
      img->set(0, k, c);
    } else {
      img->set(k, 0, c);
    }
  }
  canvas.image(bar, img, render::ImageFilter::kNearest);
  const render::LineStyle edge{.color = Color::hex(0x444444), .width_px = 1.0};
  canvas.stroke_rect({bar.x - 0.5, bar.y - 0.5, bar.width + 1.0, bar.height + 1.0}, edge);
  const double font = 12.0 * scale, tick = 4.0 * scale;
  render::Rect covered = bar;
  auto grow = [&](const render::Rect& r) {
    const double x0 = std::min(covered.left(), r.left()), y0 = std::min(covered.top(), r.top());
    const double x1 = std::max(covered.right(), r.right()), y1 = std::max(covered.bottom(), r.bottom());
    covered = {x0, y0, x1 - x0, y1 - y0};
  };
  std::vector<render::Tick> ticks;
  if (hi > lo) ticks = render::linear_ticks(lo, hi, vertical ? 5 : 3);
  const Color text = Color::hex(0x222222);
  for (const render::Tick& t : ticks) {
    const double f = frac(t.value);
    if (vertical) {
      const double y = bar.top() + f * bar.height;
      canvas.line({bar.right(), y}, {bar.right() + tick, y}, edge);
      const render::TextStyle ts{.size_px = font, .color = text, .valign = render::VAlign::kMiddle};
      canvas.text({bar.right() + tick + 2.0 * scale, y}, t.label, ts);
      grow(canvas.text_bounds({bar.right() + tick + 2.0 * scale, y}, t.label, ts));
    } else {
      const double x = bar.left() + f * bar.width;
      canvas.line({x, bar.bottom()}, {x, bar.bottom() + tick}, edge);
      const render::TextStyle ts{.size_px = font, .color = text, .halign = render::HAlign::kCenter,
                                 .valign = render::VAlign::kTop};
      canvas.text({x, bar.bottom() + tick + 1.0 * scale}, t.label, ts);
      grow(canvas.text_bounds({x, bar.bottom() + tick + 1.0 * scale}, t.label, ts));
    }
  }
  if (!label.empty()) {
    if (vertical) {
      const render::TextStyle ts{.size_px = 13.0 * scale, .color = text, .halign = render::HAlign::kCenter,
                                 .valign = render::VAlign::kTop, .rotation_deg = 90.0};
      const render::Vec2 at{covered.right() + 4.0 * scale, bar.center().y};
      canvas.text(at, label, ts);
      grow(canvas.text_bounds(at, label, ts));
    } else {
      const render::TextStyle ts{.size_px = 12.0 * scale, .color = text, .valign = render::VAlign::kBottom};
      const render::Vec2 at{bar.left(), bar.top() - 3.0 * scale};
      canvas.text(at, label, ts);
      grow(canvas.text_bounds(at, label, ts));
    }
  }
  return covered;
}

std::string format_longitude(double lon_deg, double step_deg) {
  // Longitudes beyond 180 (0–360 rasters) are shown as the usual east/west value.
  double lon = lon_deg;
  if (lon > 180.0) lon -= 360.0;
  return hemisphere_label(lon, step_deg, "E", "W");
}

std::string format_latitude(double lat_deg, double step_deg) {
  return hemisphere_label(lat_deg, step_deg, "N", "S");
}

double figure_scale(int width_px, int height_px) {
  // Never below 0.8: small figures (tests, thumbnails) still need legible 10 px text.
  return std::max(0.8, std::sqrt(static_cast<double>(width_px) * height_px / (1000.0 * 750.0)));
}

std::pair<int, int> grid_size_for(double width, double height, int max_nodes) {
  if (width >= height) {
    const int m = static_cast<int>(std::lround(max_nodes * height / width));
    return {max_nodes, std::max(2, m)};
  }
  const int n = static_cast<int>(std::lround(max_nodes * width / height));
  return {std::max(2, n), max_nodes};
}

double draw_header(render::Canvas& canvas, const std::string& title, const std::string& subtitle,
                   double scale) {
  const double margin = 14.0 * scale;
  double y = margin;
  if (!title.empty()) {
    const render::TextStyle ts{.size_px = 18.0 * scale, .color = Color::hex(0x111111),
                               .valign = render::VAlign::kTop};
    canvas.text({margin, y}, title, ts);
    y += canvas.measure_text(title, ts.size_px).height() + 4.0 * scale;
  }
  if (!subtitle.empty()) {
    const render::TextStyle ts{.size_px = 13.0 * scale, .color = Color::hex(0x555555),
                               .valign = render::VAlign::kTop};
    canvas.text({margin, y}, subtitle, ts);
    y += canvas.measure_text(subtitle, ts.size_px).height() + 4.0 * scale;
  }
  return y;
}

void chunk_band(const std::vector<double>& x, const std::vector<double>& lower,
                const std::vector<double>& upper, std::size_t chunk, std::vector<double>* out_x,
                std::vector<double>* out_lower, std::vector<double>* out_upper) {
  out_x->clear();
  out_lower->clear();
  out_upper->clear();
  const std::size_t step = std::max<std::size_t>(chunk, 2) - 1;
  for (std::size_t start = 0; start + 1 < x.size(); start += step) {
    if (start > 0) {
      out_x->push_back(std::nan(""));
      out_lower->push_back(std::nan(""));
      out_upper->push_back(std::nan(""));
    }
    const std::size_t end = std::min(x.size() - 1, start + step);
    for (std::size_t i = start; i <= end; ++i) {
      out_x->push_back(x[i]);
      out_lower->push_back(lower[i]);
      out_upper->push_back(upper[i]);
    }
  }
}

void chunk_fill_to(const std::vector<double>& x, const std::vector<double>& y, double base, std::size_t chunk,
                   std::vector<double>* out_x, std::vector<double>* out_y) {
  out_x->clear();
  out_y->clear();
  const std::size_t step = std::max<std::size_t>(chunk, 2) - 1;
  for (std::size_t start = 0; start + 1 < x.size(); start += step) {
    if (start > 0) {
      out_x->push_back(std::nan(""));
      out_y->push_back(std::nan(""));
    }
    const std::size_t end = std::min(x.size() - 1, start + step);
    for (std::size_t i = start; i <= end; ++i) {
      out_x->push_back(x[i]);
      out_y->push_back(y[i]);
    }
    out_x->push_back(x[end]);
    out_y->push_back(base);
    out_x->push_back(x[start]);
    out_y->push_back(base);
  }
}

double nice_contour_interval(double lo, double hi, int target_lines) {
  const double span = hi - lo;
  if (!(span > 0.0) || !std::isfinite(span)) return 0.0;
  const double raw = span / std::max(1, target_lines);
  const double base = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * base >= raw * (1.0 - 1e-9)) return m * base;
  }
  return 10.0 * base;
}

}  // namespace auvplan::report
