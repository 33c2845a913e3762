// SPDX-License-Identifier: MIT
// Figure 2 of a plan: a map of the region with depth colours, contours and the path.
#pragma once

#include <string>

#include "figures/common.h"
#include "figures/spec.h"
#include "render/canvas.h"
#include "render/chart.h"
#include "terrain/terrain.h"

namespace auvplan::figures {

/// A built plan view: the canvas and the chart layout (lon/lat → pixels, for tests and callers).
struct PlanViewFigure {
  render::Canvas canvas;
  render::ChartLayout layout;  // x = longitude, y = latitude (degrees)
  render::Rect legend_box{};   // the legend row, above the map (never on it)
  std::string caption{};       // what the figure draws, in a sentence or two (for reports)
  double used_bottom = 0.0;    // the lowest pixel row the content needs (incl. margin, footer)
};

/// The region as a map: longitude and latitude axes in degrees (labels like 111.5°E, true
/// aspect), the seabed sampled through Terrain::elevation and coloured by depth (a flat seabed is
/// one colour; land on a scale of its own, the coast heavy, the colour bar then in elevation),
/// labelled contour lines, a single path coloured by its own depth on a white casing with a small
/// colour key (several paths: the featured one in its colour drawn last, the others thin and
/// dashed beneath), crosses where a failing featured path is too close to the seabed, start
/// (black) and goal (red; hollow when invalid), a scale bar in true kilometres, a north arrow, a
/// legend row above the map, the depth colour bar, a title and the spec's credit. The view is the
/// region, grown (grey outside it, the region outlined) when a path runs on or beyond its edge, so
/// no path is cut by the frame. The canvas is the spec's width and no taller than the map needs (a
/// wide region gets a wide figure). Throws std::invalid_argument for a bad spec or a path with
/// fewer than 2 points.
PlanViewFigure plan_view_figure(const terrain::Terrain& terrain, const PathFigureData& data,
                                const FigureSpec& spec = {});

}  // namespace auvplan::figures
