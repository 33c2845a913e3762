// SPDX-License-Identifier: MIT
#include "figures/furniture.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

namespace auvplan::figures {

using render::Color;

namespace {

// `text` broken at spaces into lines no wider than `max_w` (a word wider than that keeps a line
// of its own).
std::vector<std::string> wrap_words(const render::Canvas& canvas, const std::string& text,
                                    double font_px, double max_w) {
  std::vector<std::string> lines{""};
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find(' ', pos);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(pos, end - pos);
    const std::string joined = lines.back().empty() ? word : lines.back() + " " + word;
    if (!lines.back().empty() && canvas.measure_text(joined, font_px).width > max_w) {
      lines.push_back(word);
    } else {
      lines.back() = joined;
    }
    pos = end + 1;
  }
  return lines;
}

// `line` shortened word by word until it and an ellipsis fit in `max_w`.
std::string with_ellipsis(const render::Canvas& canvas, std::string line, double font_px,
                          double max_w) {
  const std::string kEllipsis = "\u2026";
  while (!line.empty() && canvas.measure_text(line + kEllipsis, font_px).width > max_w) {
    const std::size_t space = line.rfind(' ');
    line.erase(space == std::string::npos ? 0 : space);
  }
  return line + kEllipsis;
}

}  // namespace

double draw_header(render::Canvas& canvas, const std::string& title, const std::string& subtitle,
                   const FigureStyle& style) {
  const double margin = style.px(style.page.margin);
  const double max_w = canvas.width() - 2.0 * margin;
  const double gap = style.px(style.page.header_line_gap);
  double y = margin;
  // Title and subtitle wrap at spaces onto further lines rather than run off the image. On a
  // small canvas the subtitle gets what is left of kMaxShare of the height after the title, its
  // last line ending in an ellipsis, so the data area keeps most of the figure (the caption
  // carries the full text).
  constexpr double kMaxShare = 0.34;
  const double budget = kMaxShare * canvas.height();
  const auto title_style =
      style.text(TextRole::kTitle, render::HAlign::kLeft, render::VAlign::kTop);
  if (!title.empty()) {
    for (const std::string& line : wrap_words(canvas, title, title_style.size_px, max_w)) {
      canvas.text({margin, y}, line, title_style);
      y += canvas.measure_text(line, title_style.size_px).height() + gap;
    }
  }
  if (!subtitle.empty()) {
    const auto ts = style.text(TextRole::kSubtitle, render::HAlign::kLeft, render::VAlign::kTop);
    const std::vector<std::string> lines = wrap_words(canvas, subtitle, ts.size_px, max_w);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const double h = canvas.measure_text(lines[i], ts.size_px).height() + gap;
      const bool last_that_fits = i + 1 < lines.size() && y + 2.0 * h > budget;
      if (i > 0 && y + h > budget) break;  // the first line always shows
      const std::string line =
          last_that_fits ? with_ellipsis(canvas, lines[i], ts.size_px, max_w) : lines[i];
      canvas.text({margin, y}, line, ts);
      y += h;
      if (last_that_fits) break;
    }
  }
  return y;
}

render::Rect draw_legend_row(render::Canvas& canvas, render::Vec2 at, double max_width,
                             const std::vector<LegendItem>& items, const FigureStyle& style,
                             bool draw) {
  const double font = style.font_px(TextRole::kLegend);
  const double row_h = canvas.measure_text("Ag", font).height();
  const double line_gap = style.px(style.legend.row_gap),
               item_gap = style.px(style.legend.item_gap);
  const double label_gap = style.px(style.legend.label_gap);
  auto swatch_width = [&](const LegendItem& it) {
    if (it.line || it.fill || it.gradient) return style.px(style.legend.swatch);
    return it.marker ? std::max(style.px(style.legend.min_marker_swatch), it.marker->size_px) : 0.0;
  };
  double x = at.x, y = at.y, right = at.x;
  bool row_used = false;
  for (const LegendItem& it : items) {
    const double sw = swatch_width(it);
    const double w = sw + label_gap + canvas.measure_text(it.label, font).width;
    if (row_used && x + w > at.x + max_width) {
      x = at.x;
      y += row_h + line_gap;
    }
    if (draw) {
      const double mid = y + 0.5 * row_h;
      if (it.fill)
        canvas.fill_rect({x, std::round(mid - 0.4 * font), sw, std::round(0.8 * font)}, *it.fill);
      if (it.line) canvas.line({x, mid}, {x + sw, mid}, *it.line);
      if (it.gradient) {
        const render::Rect r{x, std::round(mid - 0.3 * font), sw, std::round(0.6 * font)};
        canvas.image(r, it.gradient, render::ImageFilter::kLinear);
        canvas.stroke_rect({r.x - 0.5, r.y - 0.5, r.width + 1.0, r.height + 1.0},
                           {.color = style.ink.swatch_edge, .width_px = style.legend.ramp_edge_px});
      }
      if (it.marker) canvas.marker({x + 0.5 * sw, mid}, *it.marker);
      canvas.text({x + sw + label_gap, mid}, it.label,
                  style.text(TextRole::kLegend, render::HAlign::kLeft, render::VAlign::kMiddle));
    }
    right = std::max(right, x + w);
    x += w + item_gap;
    row_used = true;
  }
  if (items.empty()) return {at.x, at.y, 0.0, 0.0};
  return {at.x, at.y, right - at.x, y + row_h - at.y};
}

render::Rect draw_page_legend(render::Canvas& canvas, double top,
                              const std::vector<LegendItem>& items, const FigureStyle& style) {
  const double margin = style.px(style.page.margin);
  return draw_legend_row(canvas, {margin, top + style.px(style.page.legend_offset)},
                         canvas.width() - 2.0 * margin, items, style);
}

std::vector<LegendItem> path_legend_items(const PathFigureData& data, const FigureStyle& style) {
  std::vector<LegendItem> items;
  for (std::size_t k = 0; k < data.paths.size(); ++k) {
    const FigurePath& p = data.paths[k];
    if (p.label.empty()) continue;
    std::string label = p.label;
    if (k == 0 && data.paths.size() > 1) label += " (" + data.featured_note + ")";
    if (!p.feasible) label += k == 0 ? ", fails the final check" : " (fails)";
    const PathRole role = k == 0 ? PathRole::kFeatured : PathRole::kMuted;
    items.push_back({.label = label, .line = style.legend_path_line(role, p.color, p.dash)});
  }
  if (!data.paths.empty() && !data.paths.front().route.empty()) {
    items.push_back(
        {.label = "Route points", .marker = style.route_point_marker(data.paths.front().color)});
  }
  for (const auto& [end, name, problem] :
       {std::tuple{Endpoint::kStart, "Start", data.start_problem},
        std::tuple{Endpoint::kGoal, "Goal", data.goal_problem}}) {
    if (problem.empty()) {
      items.push_back({.label = name, .marker = style.endpoint_marker(end, MarkerPlace::kLegend)});
    } else {
      items.push_back({.label = std::string(name) + " (invalid: " + problem + ")",
                       .marker = style.invalid_endpoint_marker(end, MarkerPlace::kLegend)});
    }
  }
  return items;
}

double credit_height(const render::Canvas& canvas, const std::string& credit,
                     const FigureStyle& style) {
  if (credit.empty()) return 0.0;
  return canvas.measure_text("Ag", style.font_px(TextRole::kCredit)).height() +
         style.px(style.page.credit_gap);
}

void draw_credit(render::Canvas& canvas, const std::string& credit, double margin,
                 const FigureStyle& style) {
  if (credit.empty()) return;
  canvas.text({canvas.width() - margin, canvas.height() - margin}, credit,
              style.text(TextRole::kCredit, render::HAlign::kRight, render::VAlign::kBottom));
}

double footer_height(const render::Canvas& canvas, const std::string& credit,
                     const std::string& footer, const FigureStyle& style) {
  return credit_height(canvas, credit.empty() ? footer : credit, style);
}

void draw_footer(render::Canvas& canvas, const std::string& credit, const std::string& footer,
                 double margin, const FigureStyle& style) {
  draw_credit(canvas, credit, margin, style);
  if (footer.empty()) return;
  // Shortened with an ellipsis rather than run into the credit.
  const double room =
      canvas.width() - 2.0 * margin -
      (credit.empty()
           ? 0.0
           : canvas.measure_text(credit, style.font_px(TextRole::kCredit)).width + 2.0 * margin);
  std::string text = footer;
  while (text.size() > 4 &&
         canvas.measure_text(text, style.font_px(TextRole::kCredit)).width > room) {
    text.resize(text.size() - 4);
    while (!text.empty() && (static_cast<unsigned char>(text.back()) & 0xC0) == 0x80)
      text.pop_back();
    text += "\u2026";
  }
  canvas.text({margin, canvas.height() - margin}, text,
              style.text(TextRole::kCredit, render::HAlign::kLeft, render::VAlign::kBottom));
}

render::Rect callout_box(const render::Canvas& canvas, render::Vec2 center, const std::string& text,
                         const FigureStyle& style) {
  const render::TextMetrics tm = canvas.measure_text(text, style.font_px(TextRole::kCallout));
  const double px = style.px(style.callout.pad_x), py = style.px(style.callout.pad_y);
  return {center.x - 0.5 * tm.width - px, center.y - 0.5 * tm.height() - py, tm.width + 2.0 * px,
          tm.height() + 2.0 * py};
}

void draw_callout(render::Canvas& canvas, render::Vec2 center, render::Vec2 target,
                  const std::string& text, const FigureStyle& style) {
  const render::Rect box = callout_box(canvas, center, text, style);
  const render::Vec2 from{std::clamp(target.x, box.left(), box.right()),
                          std::clamp(target.y, box.top(), box.bottom())};
  canvas.line(from, target,
              {.color = style.callout.leader, .width_px = style.px(style.callout.leader_width)});
  canvas.fill_rect(box, style.callout.fill);
  canvas.stroke_rect(box,
                     {.color = style.callout.edge, .width_px = style.px(style.callout.edge_width)});
  canvas.text(center, text,
              style.text(TextRole::kCallout, render::HAlign::kCenter, render::VAlign::kMiddle));
}

}  // namespace auvplan::figures
