// SPDX-License-Identifier: MIT
// Contour lines of a regular grid (marching squares), joined into polylines for plan views.
#pragma once

#include <span>
#include <vector>

#include "terrain/terrain.h"

namespace auvplan::figures {

/// One iso-line: a polyline of grid-frame points (x, y) at one level.
struct ContourLine {
  double level = 0.0;
  std::vector<double> x{};
  std::vector<double> y{};
  bool closed = false;  // the last point joins the first
};

/// Iso-lines of `grid` (node (i, j) at (x0 + i·dx, y0 + j·dy) with value z[j·nx + i]) at each of
/// `levels`, by marching squares with linear interpolation along cell edges. A node counts as
/// above a level when its value is >= the level; saddle cells are resolved by the mean of their
/// four corners. Segments are joined into the longest polylines possible; the output order is
/// deterministic (by level, then by the first cell a line passes through, scanning rows from the
/// south). Precondition: grid.nx, grid.ny >= 2 and z of size nx·ny; non-finite values make their
/// cells empty.
std::vector<ContourLine> contour_lines(const terrain::ElevationGrid& grid,
                                       std::span<const double> levels);

/// Levels k·interval (integer k) strictly inside (lo, hi), in increasing order; empty when
/// interval <= 0 or the range is empty.
std::vector<double> contour_levels(double lo, double hi, double interval);

}  // namespace auvplan::figures
