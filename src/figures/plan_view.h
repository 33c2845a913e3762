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
};

/// The region as a map: longitude and latitude axes in degrees (labels like 111.5°E, true
/// aspect), the seabed sampled through Terrain::elevation and coloured by depth (a flat seabed is
/// one colour), labelled contour lines, a single path coloured by its own depth on a white casing
/// with a small colour key (several paths: each in its colour, the primary on top), start (black)
/// and goal (red), a scale bar in true kilometres, a north arrow, a legend row above the map, the
/// depth colour bar, a title and the spec's credit. The view is the region, grown (grey outside it,
/// the region outlined) when a path runs on or beyond its edge, so no path is cut by the frame.
/// Throws std::invalid_argument for a bad spec or a path with fewer than 2 points.
PlanViewFigure plan_view_figure(const terrain::Terrain& terrain, const PathFigureData& data,
                                const FigureSpec& spec = {});

}  // namespace auvplan::figures
