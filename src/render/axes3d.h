// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "render/scene.h"

namespace auvplan::render {

/// One axis of a 3D axes box.
struct Axis3DOptions {
  std::string label{};          ///< axis title, e.g. "Longitude"
  int target_ticks = 5;         ///< about this many ticks (nice 1-2-5 steps), >= 2
  std::vector<double> ticks{};  ///< explicit tick values (data units); empty = automatic
  std::function<std::string(double)> format{};  ///< tick label from a data value; null = number
  /// Tick label from a data value and the tick step (automatic ticks: their nice step; explicit
  /// ones: the gap between the first two), for labels with the decimals the step needs. Takes
  /// precedence over `format`.
  std::function<std::string(double value, double step)> step_format{};
};

/// Look of a 3D axes box.
struct AxesBoxOptions {
  Axis3DOptions x{};
  Axis3DOptions y{};
  Axis3DOptions z{};
  Color color = Color::hex(0x444444);
  double line_width_px = 1.0;
  TextStyle tick_style{.size_px = 12.0,
                       .color = Color::hex(0x222222),
                       .halign = HAlign::kCenter,
                       .valign = VAlign::kMiddle};
  TextStyle label_style{.size_px = 14.0,
                        .color = Color::hex(0x222222),
                        .halign = HAlign::kCenter,
                        .valign = VAlign::kMiddle};
  double tick_fraction = 0.015;  ///< tick length, fraction of the box's horizontal size
  double label_fraction = 0.06;  ///< tick-label offset from the box, same unit
  double title_fraction = 0.17;  ///< axis-title offset from the box, same unit
  /// Put the z title above the top end of the vertical edge, centred on it, instead of beside
  /// its middle, where it meets the tick labels when the edge points away from the viewer.
  bool z_title_on_top = false;
};

/// Adds a MATLAB-style axes box around `data_box` to the scene: the bottom rectangle and one
/// vertical edge as depth-tested lines, ticks and tick labels along the bottom edges nearest the
/// camera (x and y) and along the vertical edge (z), and axis titles. Call it after setting the
/// camera's azimuth (which edges face the viewer depends on it). Throws std::invalid_argument for
/// an empty box or target_ticks < 2.
void add_axes_box(Scene& scene, const Box3& data_box, const AxesBoxOptions& options = {});

}  // namespace auvplan::render
