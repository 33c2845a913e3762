// SPDX-License-Identifier: MIT
#include "figures/relief.h"

#include <algorithm>

#include "figures/common.h"

namespace auvplan::figures {

ReliefColors::ReliefColors(const std::string& colormap, double shoalest_m, double deepest_m,
                           const FigureStyle& style)
    : colormap_(colormap),
      sea_(depth_colormap(colormap)),
      land_("land", style.land.ramp),
      shoalest_(shoalest_m),
      deepest_(deepest_m) {}

render::Color ReliefColors::at_depth(double depth_m) const {
  if (!has_land()) return sea_.map(depth_m, shoalest_, deepest_);
  if (depth_m < 0.0) return land_.map(-depth_m, 0.0, -shoalest_);
  return sea_.map(depth_m, 0.0, std::max(deepest_, 1e-9));
}

std::string ReliefColors::bar_label() const {
  return has_land() ? "Elevation (m)" : "Seabed depth (m)";
}

render::ColorBarOptions ReliefColors::color_bar(double width_px) const {
  if (!has_land()) {
    return {.colormap = depth_colormap_render_id(colormap_),
            .min = shoalest_,
            .max = deepest_,
            .min_at_top = true,
            .label = bar_label(),
            .width_px = width_px};
  }
  // Elevation, up positive: the bar reads like a hypsometric scale, land above the coast.
  render::ColorBarOptions bar{.colormap = depth_colormap_render_id(colormap_),
                              .min = -deepest_,
                              .max = -shoalest_,
                              .min_at_top = false,
                              .label = bar_label(),
                              .width_px = width_px};
  bar.color_of = [copy = *this](double elevation) { return copy.at_depth(-elevation); };
  return bar;
}

}  // namespace auvplan::figures
