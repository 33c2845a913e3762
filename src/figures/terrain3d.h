// SPDX-License-Identifier: MIT
// Figure 1 of a plan (the paper's Figures 17–18): the lit seabed in 3D with the path as a tube.
#pragma once

#include <memory>
#include <string>

#include "figures/common.h"
#include "figures/spec.h"
#include "render/canvas.h"
#include "render/scene.h"
#include "terrain/terrain.h"

namespace auvplan::figures {

/// A built 3D figure: the canvas to render plus where things are (for tests and callers).
struct Terrain3dFigure {
  render::Canvas canvas;
  std::shared_ptr<const render::Scene> scene;  // in planning-frame data coordinates
  render::Rect viewport;                       // where the scene is drawn on the canvas
  double vertical_exaggeration = 1.0;          // the one used (relative to true metres)
  std::string caption{};                       // what the figure draws (for reports)
  double used_bottom = 0.0;                    // the lowest pixel row the content needs
};

/// The seabed of the terrain's region resampled through Terrain::elevation (the planner's exact
/// surface) on up to spec.surface_nodes² nodes, seen from spec.camera, lit and coloured by depth
/// with optional contours, closed by side walls down to the box floor; every path of `data` as a
/// tube in its colour (with a faint always-on-top trace, so parts behind a ridge are never lost),
/// the start as a black sphere and the goal as a red sphere; longitude/latitude/depth axes with
/// ticks, a colour bar in metres, a title, a legend and the spec's credit. Throws
/// std::invalid_argument for a bad spec or a path with fewer than 2 points.
Terrain3dFigure terrain3d_figure(const terrain::Terrain& terrain, const PathFigureData& data,
                                 const FigureSpec& spec = {});

}  // namespace auvplan::figures
