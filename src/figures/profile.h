// SPDX-License-Identifier: MIT
// Figure 3 of a plan: the depth profile along the path with the seabed under it.
#pragma once

#include <span>
#include <vector>

#include "core/geo.h"
#include "figures/common.h"
#include "figures/spec.h"
#include "render/canvas.h"
#include "render/chart.h"
#include "terrain/terrain.h"

namespace auvplan::figures {

/// The path and the seabed under it, sampled along the track.
struct DepthProfile {
  std::vector<double> along_km{};         // horizontal (geodesic) distance from the start, km
  std::vector<double> path_depth_m{};     // depth of the path, metres (positive down)
  std::vector<double> seabed_depth_m{};   // depth of the seabed under it (Terrain::elevation)
  std::vector<double> vertex_along_km{};  // along_km of every path vertex (start, P1…Pn, goal)
  double length_km = 0.0;                 // horizontal (geodesic) length, kilometres
  double min_clearance_m = 0.0;           // smallest path-to-seabed height over the samples
  double min_clearance_along_km = 0.0;    // where it occurs
  double min_clearance_depth_m = 0.0;     // the path's depth there
};

/// Samples `path` (planning frame, >= 2 points) at about `samples` points spread evenly over its
/// horizontal length, plus every vertex, and the seabed under each through Terrain::elevation, the
/// same surface the planner and the final check use. Distances are real: the geodesic between each
/// leg's ends on the WGS84 ellipsoid (as length_km), so the frame's compression and scale error do
/// not enter. A vertical segment appears as two samples at the same along-track distance.
/// Throws std::invalid_argument for fewer than 2 points or samples < 2.
DepthProfile depth_profile(const terrain::Terrain& terrain, std::span<const LocalPoint> path,
                           int samples = 1200);

/// A built profile figure: the canvas, the chart layout (km/depth → pixels) and the profile.
struct ProfileFigure {
  render::Canvas canvas;
  render::ChartLayout layout;
  DepthProfile profile;
  render::Rect legend_box{};  // where the legend went: beside or above the plot, never on it
  std::string caption{};      // what the figure draws (for reports)
};

/// The depth profile of data.paths[0] (the primary path): along-track distance (km) on x, depth
/// (m, increasing downwards) on y; the seabed filled, the band closer than data.min_clearance_m to
/// it shaded, start and goal marked, the minimum clearance given in the subtitle and bracketed
/// in the plot (with its value beside the bracket where that covers no data),
/// the legend in a column right of the plot (or a row above it when the column does not fit).
/// Only the primary path is drawn: another path lies over a different seabed. Sampled at
/// spec.profile_samples points. Throws std::invalid_argument for a bad spec or when data.paths is
/// empty or its first path has fewer than 2 points.
ProfileFigure profile_figure(const terrain::Terrain& terrain, const PathFigureData& data,
                             const FigureSpec& spec = FigureSpec{}.sized(1600, 750));

}  // namespace auvplan::figures
