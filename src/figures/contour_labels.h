// SPDX-License-Identifier: MIT
// Where the plan view writes contour values: along the lines, upright, clear of each other and of
// the map furniture and the paths.
#pragma once

#include <string>
#include <vector>

#include "figures/contours.h"
#include "figures/style.h"
#include "render/canvas.h"
#include "render/chart.h"

namespace auvplan::figures {

/// A contour value placed on its line.
struct ContourLabel {
  render::Vec2 at;   // centre, pixels
  double angle_deg;  // counter-clockwise on screen, in (−80°, 100°]
  std::string text;
};

/// Label positions along contour lines: at the middle of each line long enough to carry one (two
/// on long lines, at most two per level), kept upright, skipping spots that would overlap a placed
/// label or a box of `taken` (which gains every placed label's box).
std::vector<ContourLabel> place_contour_labels(const render::Canvas& canvas,
                                               const render::ChartLayout& layout,
                                               const std::vector<ContourLine>& lines,
                                               double interval, const FigureStyle& style,
                                               std::vector<render::Rect>& taken);

/// Draws `labels` (each on a translucent backing) clipped to the plot.
void draw_contour_labels(render::Canvas& canvas, const render::Rect& plot,
                         const std::vector<ContourLabel>& labels, const FigureStyle& style);

}  // namespace auvplan::figures
