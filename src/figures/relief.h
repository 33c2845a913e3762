// SPDX-License-Identifier: MIT
// How the figures colour relief: the scenario's depth colour map for the sea and, when the region
// holds land (negative depths), a land scale of its own above 0 m, with a colour bar that reads
// elevation (up positive) instead of printing land as a negative depth.
#pragma once

#include <string>

#include "figures/style.h"
#include "render/chart.h"
#include "render/colormap.h"

namespace auvplan::figures {

/// Colours of relief spanning depths [shoalest_m, deepest_m] (negative = above the sea surface).
class ReliefColors {
 public:
  /// `colormap` is a depth_colormap() id. Throws std::invalid_argument for an unknown id.
  ReliefColors(const std::string& colormap, double shoalest_m, double deepest_m,
               const FigureStyle& style);

  /// Whether any of the relief is above the sea surface.
  bool has_land() const { return shoalest_ < 0.0; }
  /// The colour of relief at `depth_m` (negative: land at that height). Without land the depth
  /// map spans [shoalest, deepest]; with land it spans [0, deepest] (the coast is its shallow
  /// end) and land takes the land ramp over [0, highest].
  render::Color at_depth(double depth_m) const;
  /// A colour bar for it, `width_px` wide: "Seabed depth (m)", shallow at the top; with land
  /// "Elevation (m)" from the deepest seabed (bottom, negative) to the highest land (top).
  render::ColorBarOptions color_bar(double width_px) const;
  /// The colour bar's label, as above.
  std::string bar_label() const;

 private:
  std::string colormap_;
  render::Colormap sea_;
  render::Colormap land_;
  double shoalest_, deepest_;
};

}  // namespace auvplan::figures
