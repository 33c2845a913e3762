// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "render/types.h"

namespace auvplan::render {

/// A colour map: a table of sRGB colours, row 0 the low end. Continuous maps interpolate linearly
/// between rows; categorical palettes (okabe_ito, tab10) are indexed. The tables are embedded in
/// the binary at build time from data/colormaps/ (licences in data/colormaps/README.md).
class Colormap {
 public:
  enum class Kind { kContinuous, kCategorical };

  /// A map from explicit entries (at least 2 for continuous maps, 1 for categorical).
  /// Throws std::invalid_argument when there are too few.
  Colormap(std::string name, std::vector<Color> entries, Kind kind = Kind::kContinuous);

  /// An embedded map by id: "deep", "topo", "viridis", "cividis", "batlow", "thermal", "haline",
  /// "ice", "okabe_ito", "tab10"; or one built in code: "diverging" (blue–white–red, by
  /// interpolating in CIELAB between three anchors), "haxby" (W. F. Haxby's bathymetry palette
  /// as GMT's haxby.cpt defines it: 32 slices, deep dark blue → high white, low end first) and
  /// "gray" (a linear sRGB ramp from dark grey 0.12 to near-white 0.95). A "_r" suffix gives the
  /// reversed map ("ice_r"). Throws std::invalid_argument naming the known ids for an unknown one.
  static const Colormap& named(std::string_view id);
  /// Ids accepted by named() (without "_r" variants), in a stable order.
  static std::vector<std::string> names();

  const std::string& name() const { return name_; }
  Kind kind() const { return kind_; }
  std::size_t size() const { return entries_.size(); }
  const std::vector<Color>& entries() const { return entries_; }

  /// Colour at t in [0, 1] (clamped; NaN gives the low end) by linear interpolation between rows
  /// at t·(N − 1).
  Color at(double t) const;
  /// Colour of `value` on the range [lo, hi] (lo == hi maps to the middle). lo > hi reverses.
  Color map(double value, double lo, double hi) const;
  /// Hinged maps (topo): values below `hinge` use rows [0, N/2) scaled over [lo, hinge], values at
  /// or above use rows [N/2, N) scaled over [hinge, hi], so the break always falls on the hinge.
  Color map_hinged(double value, double lo, double hinge, double hi) const;
  /// Categorical entry i, cycling (i mod N).
  Color category(std::size_t i) const { return entries_[i % entries_.size()]; }
  /// The map with its rows in reverse order, named NAME_r.
  Colormap reversed() const;

 private:
  std::string name_;
  std::vector<Color> entries_{};
  Kind kind_;
};

/// Parses a colormap CSV ("r,g,b" header, then one row of floats in [0, 1] per entry). Throws
/// std::invalid_argument naming `label` and the line on malformed data.
std::vector<Color> parse_colormap_csv(std::string_view text, std::string_view label);

}  // namespace auvplan::render
