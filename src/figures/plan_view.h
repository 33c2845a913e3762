// SPDX-License-Identifier: MIT
// Figure 2 of a plan: a map of the region with depth colours, contours and the path.
#pragma once

#include <string>

#include "render/canvas.h"
#include "render/chart.h"
#include "figures/common.h"
#include "terrain/terrain.h"

namespace auvplan::figures {

/// Options of the plan view.
struct PlanViewOptions {
  int width_px = 1600;               // image size, pixels, each in [16, 16384]
  int height_px = 1200;
  std::string colormap = "deep";     // depth_colormap() id
  double contour_interval_m = 0.0;   // depth between contour lines, metres, >= 0; 0 = automatic
  bool show_contours = true;         // draw (and label) depth contours
  bool hillshade = true;             // shade the depth colours by a light from the north-west
  int raster_nodes = 512;            // largest side of the resampled depth raster, [2, 4096]
  /// Throws std::invalid_argument naming the field ("plan_view.raster_nodes must be …").
  void validate() const;
};

/// A built plan view: the canvas and the chart layout (lon/lat → pixels, for tests and callers).
struct PlanViewFigure {
  render::Canvas canvas;
  render::ChartLayout layout;  // x = longitude, y = latitude (degrees)
  render::Rect legend_box{};   // the legend row, above the map (never on it)
};

/// The region as a map: longitude and latitude axes in degrees (labels like 111.5°E, true
/// aspect), the seabed sampled through Terrain::elevation and coloured by depth (a flat seabed is
/// one colour), labelled contour lines, a single path coloured by its own depth on a white casing
/// with a small colour key (several paths: each in its colour, the primary on top), start (black) and goal
/// (red), a scale bar in true kilometres, a north arrow, a legend row above the map, the depth
/// colour bar and a title. The view is the region, grown (grey outside it, the region outlined)
/// when a path runs on or beyond its edge, so no path is cut by the frame. Throws std::invalid_argument for bad options or a path with fewer than 2 points.
PlanViewFigure plan_view_figure(const terrain::Terrain& terrain, const PathFigureData& data,
                                const PlanViewOptions& options = {});

}  // namespace auvplan::figures
