// SPDX-License-Identifier: MIT
#include "figures/common.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "render/ticks.h"
#include "peers/peer_ids.h"

namespace auvplan::figures {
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
  // The equator, the prime meridian and the antimeridian have no hemisphere.
  if (shown == 0.0 || (std::string_view(positive) == "E" && std::abs(shown) == 180.0)) {
    return number + "\u00B0";
  }
  return number + "\u00B0" + (shown > 0 ? positive : negative);
}

}  // namespace

Color algorithm_color(std::string_view id, std::size_t index) {
  if (id == "amfa") return kPalette[0];
  if (id == "fa") return kPalette[1];
  if (id == "pso") return kPalette[2];
  if (id == "ga") return kPalette[3];
  // The OMPL peers get fixed colours too, none close to our four (a report shows all eight).
  if (id == "ompl-rrtconnect") return Color::hex(0x222222);
  if (id == "ompl-rrtstar") return Color::hex(0xF0027F);
  if (id == "ompl-informedrrtstar") return Color::hex(0x6A3D9A);
  if (id == "ompl-bitstar") return Color::hex(0x8C510A);
  return kPalette[4 + index % (kPaletteSize - 4)];
}

std::string algorithm_label(std::string_view id) {
  // The names the report's tables use (OMPL planners included), so legend and table match;
  // variants keep their label.
  return peers::algorithm_display_name(id);
}

render::Colormap depth_colormap(std::string_view id) {
  return render::Colormap::named(depth_colormap_render_id(id));
}

std::string depth_colormap_render_id(std::string_view id) {
  // Index 0 is the shallow end. viridis, cividis and gray run dark → light and haxby deep →
  // high, so they are reversed: shallow water is drawn light (warm for haxby), as on charts.
  if (id == "deep") return "deep";
  if (id == "viridis") return "viridis_r";
  if (id == "cividis") return "cividis_r";
  if (id == "haxby") return "haxby_r";
  if (id == "gray") return "gray_r";
  throw std::invalid_argument(
      fmt::format("unknown colormap '{}' (expected one of: deep, viridis, cividis, haxby, gray)", id));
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

SeabedRaster resample_seabed(const terrain::Terrain& terrain, int max_nodes) {
  const terrain::Rect region = terrain.region();
  const auto [nx, ny] =
      terrain::sample_size(region.x_max - region.x_min, region.y_max - region.y_min, max_nodes);
  SeabedRaster out{.grid = terrain::resample(terrain, region, nx, ny)};
  // One depth range for the region in every output: at the default size this raster is the
  // sample region_depth_range() takes, so it is not taken twice.
  const terrain::DepthRange range =
      max_nodes == terrain::kRegionSampleNodes && terrain.frame().axis_aligned()
          ? terrain::depth_range(out.grid)
          : terrain::region_depth_range(terrain);
  out.shoalest_m = range.shoalest_m;
  out.deepest_m = range.deepest_m;
  return out;
}

void require_drawable_paths(const std::vector<FigurePath>& paths, const std::string& figure) {
  for (const FigurePath& p : paths) {
    if (p.points.size() < 2) {
      throw std::invalid_argument(fmt::format("{}: path '{}' has {} points, needs >= 2", figure,
                                              p.label, p.points.size()));
    }
  }
}

double draw_header(render::Canvas& canvas, const std::string& title, const std::string& subtitle,
                   double scale) {
  const double margin = 14.0 * scale;
  const double max_w = canvas.width() - 2.0 * margin;
  double y = margin;
  // Title and subtitle wrap at spaces onto further lines rather than run off the image.
  auto draw_wrapped = [&](const std::string& text, const render::TextStyle& ts) {
    std::vector<std::string> lines{""};
    std::size_t pos = 0;
    while (pos <= text.size()) {
      std::size_t end = text.find(' ', pos);
      if (end == std::string::npos) end = text.size();
      const std::string word = text.substr(pos, end - pos);
      const std::string joined = lines.back().empty() ? word : lines.back() + " " + word;
      if (!lines.back().empty() && canvas.measure_text(joined, ts.size_px).width > max_w) {
        lines.push_back(word);
      } else {
        lines.back() = joined;
      }
      pos = end + 1;
    }
    for (const std::string& line : lines) {
      canvas.text({margin, y}, line, ts);
      y += canvas.measure_text(line, ts.size_px).height() + 4.0 * scale;
    }
  };
  if (!title.empty()) {
    draw_wrapped(title, {.size_px = 18.0 * scale, .color = Color::hex(0x111111), .valign = render::VAlign::kTop});
  }
  if (!subtitle.empty()) {
    draw_wrapped(subtitle, {.size_px = 13.0 * scale, .color = Color::hex(0x555555), .valign = render::VAlign::kTop});
  }
  return y;
}

render::Rect draw_legend_row(render::Canvas& canvas, render::Vec2 at, double max_width,
                             const std::vector<LegendItem>& items, double scale, bool draw) {
  const double font = 13.0 * scale;
  const double row_h = canvas.measure_text("Ag", font).height();
  const double line_gap = 6.0 * scale, item_gap = 18.0 * scale;
  auto swatch_width = [&](const LegendItem& it) {
    if (it.line || it.fill || it.gradient) return 28.0 * scale;
    return it.marker ? std::max(12.0 * scale, it.marker->size_px) : 0.0;
  };
  double x = at.x, y = at.y, right = at.x;
  bool row_used = false;
  for (const LegendItem& it : items) {
    const double sw = swatch_width(it);
    const double w = sw + 6.0 * scale + canvas.measure_text(it.label, font).width;
    if (row_used && x + w > at.x + max_width) {
      x = at.x;
      y += row_h + line_gap;
    }
    if (draw) {
      const double mid = y + 0.5 * row_h;
      if (it.fill) canvas.fill_rect({x, std::round(mid - 0.4 * font), sw, std::round(0.8 * font)}, *it.fill);
      if (it.line) canvas.line({x, mid}, {x + sw, mid}, *it.line);
      if (it.gradient) {
        const render::Rect r{x, std::round(mid - 0.3 * font), sw, std::round(0.6 * font)};
        canvas.image(r, it.gradient, render::ImageFilter::kLinear);
        canvas.stroke_rect({r.x - 0.5, r.y - 0.5, r.width + 1.0, r.height + 1.0},
                           {.color = Color::hex(0x666666), .width_px = 1.0});
      }
      if (it.marker) canvas.marker({x + 0.5 * sw, mid}, *it.marker);
      canvas.text({x + sw + 6.0 * scale, mid}, it.label,
                  {.size_px = font, .color = Color::hex(0x222222), .valign = render::VAlign::kMiddle});
    }
    right = std::max(right, x + w);
    x += w + item_gap;
    row_used = true;
  }
  if (items.empty()) return {at.x, at.y, 0.0, 0.0};
  return {at.x, at.y, right - at.x, y + row_h - at.y};
}

render::MarkerStyle route_marker_style(Color color, double scale) {
  return {.shape = render::MarkerShape::kCircle, .size_px = 5.0 * scale, .fill = render::colors::kWhite,
          .edge = color, .edge_width_px = 1.3 * scale};
}

std::vector<LegendItem> path_legend_items(const PathFigureData& data, double scale) {
  std::vector<LegendItem> items;
  for (std::size_t k = 0; k < data.paths.size(); ++k) {
    const FigurePath& p = data.paths[k];
    if (p.label.empty()) continue;
    const Color c = p.color;
    const std::string label = k == 0 && data.paths.size() > 1 ? p.label + " (best)" : p.label;
    items.push_back({.label = label,
                     .line = render::LineStyle{.color = c, .width_px = (k == 0 ? 4.0 : 3.0) * scale,
                                               .cap = render::LineCap::kRound}});
  }
  if (!data.paths.empty() && !data.paths.front().route.empty()) {
    items.push_back({.label = "Route points", .marker = route_marker_style(data.paths.front().color, scale)});
  }
  for (const auto& [label, color] : {std::pair{"Start", render::colors::kBlack}, std::pair{"Goal", render::colors::kRed}}) {
    items.push_back({.label = label,
                     .marker = render::MarkerStyle{.shape = render::MarkerShape::kCircle, .size_px = 11.0 * scale,
                                                   .fill = color, .edge = Color::hex(0x666666),
                                                   .edge_width_px = 0.8 * scale}});
  }
  return items;
}

std::vector<AlgorithmRuns> runs_by_algorithm(const std::vector<std::string>& algorithms,
                                             const planning::PlanResult& result) {
  std::vector<AlgorithmRuns> out;
  for (std::size_t a = 0; a < algorithms.size(); ++a) {
    AlgorithmRuns g{algorithms[a], algorithm_label(algorithms[a]), algorithm_color(algorithms[a], a), {}};
    for (const planning::RunPlan& run : result.runs) {
      if (run.algorithm == algorithms[a]) g.runs.push_back(&run);
    }
    out.push_back(std::move(g));
  }
  return out;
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

}  // namespace auvplan::figures
