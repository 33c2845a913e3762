// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/geo.h"

namespace auvplan::terrain {

/// A regular grid of seabed elevations in a region's planning frame (core/geo.h: x east, y north,
/// z up, metres; x and y divided by the frame's horizontal compression).
struct ElevationGrid {
  int nx = 0, ny = 0;         // nodes along x (east) and y (north), each >= 2
  double x0 = 0.0, y0 = 0.0;  // planning-frame position of node (0, 0), the south-west corner
  double dx = 1.0, dy = 1.0;  // node spacing, planning-frame units, > 0
  std::vector<double> z{};  // seabed elevation at node (i, j) = z[j * nx + i], metres, up positive

  double at(int i, int j) const { return z[static_cast<std::size_t>(j) * nx + i]; }
  double x_max() const { return x0 + dx * (nx - 1); }
  double y_max() const { return y0 + dy * (ny - 1); }
};

/// An axis-aligned rectangle of the planning frame, x east, y north (planning-frame units).
using Rect = PlaneRect;

/// Bytes of memory a Terrain takes per grid node while it is built from a read grid: the grid
/// read (8), its copy in the Terrain (8), the padded copy for the interpolant (8), the cell
/// coefficients (128) and the reader's nodata mask (1), rounded up; a projected frame's carried
/// copy is of the same order. For memory budgets.
inline constexpr std::uint64_t kTerrainBytesPerNode = 160;

/// The seabed interpolant of a regular grid, in the grid's own units (planning-frame metres for a
/// Terrain, degrees for a longitude/latitude grid being carried into a projected frame).
///
/// Interpolant: tensor-product Catmull–Rom bicubic (cubic convolution, Keys 1981, a = −1/2) of the
/// grid. It passes through every node, is C1 across cell borders, and reproduces planes (hence
/// constants) exactly: the ring of ghost nodes it needs beyond the grid is extrapolated linearly.
/// Outside the grid, (x, y) is clamped to the grid's edge, so the surface continues flat there
/// (the gradient's component across that edge is 0). Immutable and thread-safe after construction.
class BicubicSurface {
 public:
  /// Throws std::invalid_argument for a malformed grid (fewer than 2×2 nodes, wrong size,
  /// non-finite values or spacing).
  explicit BicubicSurface(ElevationGrid grid);

  const ElevationGrid& grid() const { return grid_; }
  /// Elevation at (x, y), metres.
  double elevation(double x, double y) const;
  /// Elevation and (∂z/∂x, ∂z/∂y) in one evaluation, metres per grid unit.
  double elevation_and_gradient(double x, double y, Eigen::Vector2d* gradient) const;
  /// Extremes over every node and a 5 × 5 sample of every cell (Catmull–Rom can overshoot the
  /// nodes slightly between them), metres.
  double min_elevation() const { return min_z_; }
  double max_elevation() const { return max_z_; }

 private:
  // Power-basis coefficients of one cell: z(t, s) = Σ c[4q + p] t^p s^q, t and s in [0, 1].
  using CellCoefficients = std::array<double, 16>;

  ElevationGrid grid_;
  std::vector<CellCoefficients> cells_;  // (nx − 1) × (ny − 1), row-major from the south
  double inv_dx_ = 1.0, inv_dy_ = 1.0;
  double u_max_ = 1.0, v_max_ = 1.0;  // nx − 1 and ny − 1, the clamp limits in node units
  double min_z_ = 0.0, max_z_ = 0.0;
};

/// The one seabed model every stage uses: the planner's obstacle test, the final path check and the
/// renderer all sample it through elevation(), so a figure cannot show a path through rock. The
/// surface is a BicubicSurface of a grid in the planning frame (a projected frame's grid is built
/// once at set-up, terrain/load_terrain.h, so evaluations never project).
class Terrain {
 public:
  /// Takes ownership of a grid; `frame` maps it to geography. Throws std::invalid_argument for a
  /// malformed grid (fewer than 2×2 nodes, wrong size, non-finite values).
  Terrain(LocalFrame frame, ElevationGrid grid);

  const LocalFrame& frame() const { return frame_; }
  const ElevationGrid& grid() const { return surface_.grid(); }

  /// Seabed elevation (z, metres, up positive; depth = -z) at planning-frame (x, y).
  double elevation(double x, double y) const;
  /// Unit normal of the seabed at (x, y) in the planning frame, pointing up out of the rock:
  /// (−∂z/∂x, −∂z/∂y, 1) normalised, with the derivatives of elevation() (z metres per
  /// planning-frame unit, so the compression of x and y tilts it as the planner sees it).
  Eigen::Vector3d normal(double x, double y) const;
  /// (∂z/∂x, ∂z/∂y) of elevation() at (x, y): metres per planning-frame unit.
  Eigen::Vector2d gradient(double x, double y) const;
  /// Elevation and gradient in one evaluation (what normal() and gradient() use).
  double elevation_and_gradient(double x, double y, Eigen::Vector2d* gradient) const;

  /// Deepest and shoalest seabed of the interpolated surface, metres: extremes over every node and
  /// a 5 × 5 sample of every cell (Catmull–Rom can overshoot the nodes slightly between them).
  double min_elevation() const { return surface_.min_elevation(); }  // deepest, metres (< 0)
  double max_elevation() const { return surface_.max_elevation(); }  // shoalest, metres

  /// The grid's extent in the planning frame (where data exist; the surface is flat beyond).
  Rect grid_extent() const {
    const ElevationGrid& g = grid();
    return {g.x0, g.x_max(), g.y0, g.y_max()};
  }
  /// The frame's region in the planning frame: LocalFrame::region_rect() (the grid extends a
  /// margin beyond it).
  Rect region() const { return frame_.region_rect(); }

 private:
  LocalFrame frame_;
  BicubicSurface surface_;
};

/// The surface sampled by elevation() on an nx × ny regular grid spanning `rect` (corner nodes on
/// its corners), so a renderer draws exactly the seabed the planner sees, only finer (e.g. 512²).
/// Throws std::invalid_argument if nx or ny < 2 or the rectangle is empty or not finite.
ElevationGrid resample(const Terrain& terrain, const Rect& rect, int nx, int ny);

/// The largest n × m sample of a w × h rectangle with max(n, m) = `max_nodes`, keeping the aspect
/// ratio (each side >= 2). Precondition: w, h > 0, max_nodes >= 2.
std::pair<int, int> sample_size(double width, double height, int max_nodes);

/// The surface on an nx × ny regular grid of longitudes and latitudes spanning the frame's region
/// box, corner nodes on its corners: x0 and dx in degrees of longitude (the region's convention),
/// y0 and dy in degrees of latitude. Every node goes through the frame (one bulk PROJ call), so a
/// map drawn in longitude and latitude shows the region itself in any projection. Throws
/// std::invalid_argument if nx or ny < 2.
ElevationGrid resample_geographic(const Terrain& terrain, int nx, int ny);

/// Shoalest and deepest seabed of a region, metres below the sea surface (a negative shoalest is
/// land above sea level).
struct DepthRange {
  double shoalest_m = 0.0;
  double deepest_m = 0.0;
};

/// Nodes along the longer side of the sample region_depth_range() takes (the maps' default).
inline constexpr int kRegionSampleNodes = 512;

/// The one depth range of the region that every message, table and figure shows: the surface over
/// the region only (not the grid's margin) on a sample_size(…, kRegionSampleNodes) sample, of the
/// frame's region rectangle in an axis-aligned (equirectangular) frame, which is the region, and of
/// the region's longitude/latitude box (resample_geographic) in a projected one.
DepthRange region_depth_range(const Terrain& terrain);

/// Extremes of a sampled grid as depths.
DepthRange depth_range(const ElevationGrid& grid);

}  // namespace auvplan::terrain
