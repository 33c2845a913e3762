// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geo.h"

namespace auvplan::terrain {

/// A regular grid of seabed elevations in a region's planning frame (core/geo.h: x east, y north,
/// z up, metres; x and y divided by the frame's horizontal compression).
struct ElevationGrid {
  int nx = 0, ny = 0;          // nodes along x (east) and y (north), each >= 2
  double x0 = 0.0, y0 = 0.0;   // planning-frame position of node (0, 0), the south-west corner
  double dx = 1.0, dy = 1.0;   // node spacing, planning-frame units, > 0
  std::vector<double> z;       // seabed elevation at node (i, j) = z[j * nx + i], metres, up positive

  double at(int i, int j) const { return z[static_cast<std::size_t>(j) * nx + i]; }
  double x_max() const { return x0 + dx * (nx - 1); }
  double y_max() const { return y0 + dy * (ny - 1); }
};

/// The one seabed model every stage uses: the planner's obstacle test, the final path check and the
/// renderer all sample it through elevation(), so a figure cannot show a path through rock.
/// The surface is C1-smooth (see the implementation for the interpolant) and clamped at the grid's
/// edges. Immutable and thread-safe after construction.
class Terrain {
 public:
  /// Takes ownership of a grid; `frame` maps it to geography. Throws std::invalid_argument for a
  /// malformed grid (fewer than 2×2 nodes, wrong size, non-finite values).
  Terrain(LocalFrame frame, ElevationGrid grid);

  const LocalFrame& frame() const { return frame_; }
  const ElevationGrid& grid() const { return grid_; }

  /// Seabed elevation (z, metres, up positive; depth = -z) at planning-frame (x, y).
  double elevation(double x, double y) const;
  /// Unit normal of the seabed at (x, y) in the planning frame, pointing up out of the rock.
  Eigen::Vector3d normal(double x, double y) const;

  double min_elevation() const { return min_z_; }  // deepest seabed, metres (most negative)
  double max_elevation() const { return max_z_; }  // shoalest seabed, metres

 private:
  LocalFrame frame_;
  ElevationGrid grid_;
  double min_z_ = 0.0, max_z_ = 0.0;
};

}  // namespace auvplan::terrain
