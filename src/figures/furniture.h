// SPDX-License-Identifier: MIT
// Page furniture every figure shares, drawn in the theme: the title block, legend rows, the
// credit line and boxed callouts.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "figures/common.h"
#include "figures/style.h"
#include "render/canvas.h"

namespace auvplan::figures {

/// Draws a figure's title and an optional subtitle (grey), each wrapped at spaces onto further
/// lines when wider than the canvas, left-aligned at the top of `canvas`; returns the y below
/// them where the content may start.
double draw_header(render::Canvas& canvas, const std::string& title, const std::string& subtitle,
                   const FigureStyle& style);

/// One entry of a legend row: a line swatch, a marker, a filled box, a colour ramp, or a line
/// with a marker.
struct LegendItem {
  std::string label;                                // text beside the swatch
  std::optional<render::LineStyle> line{};          // drawn as a short horizontal line
  std::optional<render::MarkerStyle> marker{};      // drawn centred on the swatch
  std::optional<render::Color> fill{};              // a filled box (areas such as the seabed)
  std::shared_ptr<const render::Image> gradient{};  // a colour ramp, left to right (a line
                                                    // coloured by value)
};

/// Draws `items` left to right from `at` (top-left of the first row), wrapping onto further
/// rows so no row is wider than `max_width` px. Legends outside the data area never hide data,
/// which an in-plot legend box can. With `draw` false only measures. Returns the box the rows
/// cover (zero height for no items).
render::Rect draw_legend_row(render::Canvas& canvas, render::Vec2 at, double max_width,
                             const std::vector<LegendItem>& items, const FigureStyle& style,
                             bool draw = true);

/// The legend row of a figure: under the header at `top`, the page margin on both sides.
/// Returns its box.
render::Rect draw_page_legend(render::Canvas& canvas, double top,
                              const std::vector<LegendItem>& items, const FigureStyle& style);

/// The legend of the plan figures: one line per labelled path in its colour (the featured one
/// first, marked "(best)" when there are several), then the start and goal markers.
std::vector<LegendItem> path_legend_items(const PathFigureData& data, const FigureStyle& style);

/// Height the credit line takes at the bottom of the page (0 for no credit).
double credit_height(const render::Canvas& canvas, const std::string& credit,
                     const FigureStyle& style);

/// Draws the data credit at the bottom right, inside `margin` px of the edges.
void draw_credit(render::Canvas& canvas, const std::string& credit, double margin,
                 const FigureStyle& style);

/// Height the bottom line (credit at the right, provenance `footer` at the left) takes; 0 when
/// both are empty.
double footer_height(const render::Canvas& canvas, const std::string& credit,
                     const std::string& footer, const FigureStyle& style);

/// Draws the credit at the bottom right and the provenance footer at the bottom left.
void draw_footer(render::Canvas& canvas, const std::string& credit, const std::string& footer,
                 double margin, const FigureStyle& style);

/// A boxed callout label's box when its text is centred at `center`.
render::Rect callout_box(const render::Canvas& canvas, render::Vec2 center, const std::string& text,
                         const FigureStyle& style);

/// Draws a callout: a leader from the box edge nearest `target` to `target`, then the boxed text
/// centred at `center`.
void draw_callout(render::Canvas& canvas, render::Vec2 center, render::Vec2 target,
                  const std::string& text, const FigureStyle& style);

}  // namespace auvplan::figures
