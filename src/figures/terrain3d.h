// SPDX-License-Identifier: MIT
// Figure 1 of a plan (the paper's Figures 17–18): the lit seabed in 3D with the path as a tube.
#pragma once

#include <memory>
#include <string>

#include "render/canvas.h"
#include "render/scene.h"
#include "figures/common.h"
#include "terrain/terrain.h"

namespace auvplan::figures {

/// Options of the 3D view (a scenario's render settings map onto them one to one).
struct Terrain3dOptions {
  int width_px = 1600;                 // image size, pixels, each in [16, 16384]
  int height_px = 1200;
  double azimuth_deg = 210.0;          // compass bearing from the scene centre to the camera,
                                       // clockwise from north; 210 = from the SSW looking NNE
  double elevation_deg = 35.0;         // camera angle above the horizontal, [0, 90] (90 is drawn
                                       // at 89.5, a plan view from straight above)
  double distance = 2.2;               // zoom, > 0: 2.2 (the scenario default) frames the whole
                                       // box with its labels; larger moves the camera away
  double vertical_exaggeration = 0.0;  // depth scale relative to true horizontal metres, >= 0;
                                       // 0 = automatic (the box's depth is ~30 % of its width)
  std::string colormap = "deep";       // depth_colormap() id
  double contour_interval_m = 0.0;     // depth between contour lines, metres, >= 0; 0 = automatic
  bool show_contours = true;           // draw depth contours on the surface
  int surface_nodes = 512;             // largest side of the resampled surface, [2, 2048]
  /// Throws std::invalid_argument naming the field ("terrain3d.distance must be > 0, got 0").
  void validate() const;
};

/// A built 3D figure: the canvas to render plus where things are (for tests and callers).
struct Terrain3dFigure {
  render::Canvas canvas;
  std::shared_ptr<const render::Scene> scene;  // in planning-frame data coordinates
  render::Rect viewport;                       // where the scene is drawn on the canvas
  double vertical_exaggeration = 1.0;          // the one used (relative to true metres)
};

/// The seabed of the terrain's region resampled through Terrain::elevation (the planner's exact
/// surface) on up to options.surface_nodes² nodes, lit and coloured by depth with optional
/// contours, closed by side walls down to the box floor; every path of `data` as a tube in its
/// colour (with a faint always-on-top trace, so parts behind a ridge are never lost), the start as
/// a black sphere and the goal as a red sphere; longitude/latitude/depth axes with ticks, a
/// colour bar in metres, a title, a legend and the data credit. Throws std::invalid_argument for
/// bad options or a path with fewer than 2 points.
Terrain3dFigure terrain3d_figure(const terrain::Terrain& terrain, const PathFigureData& data,
                                 const Terrain3dOptions& options = {});

}  // namespace auvplan::figures
