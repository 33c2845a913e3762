// SPDX-License-Identifier: MIT
#include "terrain/terrain.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace auvplan::terrain {
namespace {

// Catmull–Rom basis in power form: p(t) = ½ [1 t t² t³] M [p₋₁ p₀ p₁ p₂]ᵀ.
constexpr double kBasis[4][4] = {
    {0.0, 2.0, 0.0, 0.0},
    {-1.0, 0.0, 1.0, 0.0},
    {2.0, -5.0, 4.0, -1.0},
    {-1.0, 3.0, -3.0, 1.0},
};

void check_grid(const ElevationGrid& g) {
  if (g.nx < 2 || g.ny < 2) {
    throw std::invalid_argument("terrain grid needs at least 2 x 2 nodes, got " +
                                std::to_string(g.nx) + " x " + std::to_string(g.ny));
  }
  const auto expected = static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny);
  if (g.z.size() != expected) {
    throw std::invalid_argument("terrain grid has " + std::to_string(g.z.size()) +
                                " values, expected nx * ny = " + std::to_string(expected));
  }
  if (!(g.dx > 0.0) || !(g.dy > 0.0) || !std::isfinite(g.dx) || !std::isfinite(g.dy) ||
      !std::isfinite(g.x0) || !std::isfinite(g.y0)) {
    throw std::invalid_argument("terrain grid spacing must be positive and finite, origin finite");
  }
  for (std::size_t k = 0; k < g.z.size(); ++k) {
    if (!std::isfinite(g.z[k])) {
      throw std::invalid_argument(
          "terrain grid value at node (" + std::to_string(k % static_cast<std::size_t>(g.nx)) +
          ", " + std::to_string(k / static_cast<std::size_t>(g.nx)) + ") is not finite");
    }
  }
}

// The grid with one ring of ghost nodes, extrapolated linearly (first along x, then along y, so
// the corners are consistent): keeps planes exact up to the edge, where clamping the index would
// flatten the slope of the outer cells.
std::vector<double> padded_grid(const ElevationGrid& g) {
  const int px = g.nx + 2, py = g.ny + 2;
  std::vector<double> p(static_cast<std::size_t>(px) * py);
  auto at = [&](int i, int j) -> double& {
    return p[static_cast<std::size_t>(j + 1) * px + i + 1];
  };
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) at(i, j) = g.at(i, j);
    at(-1, j) = 2.0 * at(0, j) - at(1, j);
    at(g.nx, j) = 2.0 * at(g.nx - 1, j) - at(g.nx - 2, j);
  }
  for (int i = -1; i <= g.nx; ++i) {
    at(i, -1) = 2.0 * at(i, 0) - at(i, 1);
    at(i, g.ny) = 2.0 * at(i, g.ny - 1) - at(i, g.ny - 2);
  }
  return p;
}

// Evaluates a cell's bicubic and its derivatives in cell coordinates (t, s).
inline double eval_cell(const double* c, double t, double s, double* dz_dt, double* dz_ds) {
  double row[4], drow[4];
  for (std::size_t q = 0; q < 4; ++q) {
    const double* r = c + 4 * q;
    row[q] = ((r[3] * t + r[2]) * t + r[1]) * t + r[0];
    drow[q] = (3.0 * r[3] * t + 2.0 * r[2]) * t + r[1];
  }
  *dz_dt = ((drow[3] * s + drow[2]) * s + drow[1]) * s + drow[0];
  *dz_ds = (3.0 * row[3] * s + 2.0 * row[2]) * s + row[1];
  return ((row[3] * s + row[2]) * s + row[1]) * s + row[0];
}

// Clamps a node-unit coordinate to [0, max] (NaN goes to 0, so an index is always valid) and
// splits it into a cell index in [0, max − 1] and a local coordinate in [0, 1]. Returns whether
// the coordinate was inside, which decides whether the derivative across the edge is kept.
inline bool split(double u, double max, int* cell, double* t) {
  bool inside = true;
  if (!(u > 0.0)) {
    inside = u == 0.0;
    u = 0.0;
  } else if (u > max) {
    inside = false;
    u = max;
  }
  int c = static_cast<int>(u);
  if (c > static_cast<int>(max) - 1) c = static_cast<int>(max) - 1;
  *cell = c;
  *t = u - c;
  return inside;
}

// nx × ny nodes spanning `rect` (values zero).
ElevationGrid spanning_grid(const Rect& rect, int nx, int ny) {
  ElevationGrid g;
  g.nx = nx;
  g.ny = ny;
  g.x0 = rect.x_min;
  g.y0 = rect.y_min;
  g.dx = (rect.x_max - rect.x_min) / (nx - 1);
  g.dy = (rect.y_max - rect.y_min) / (ny - 1);
  g.z.assign(static_cast<std::size_t>(nx) * ny, 0.0);
  return g;
}

// Calls f(index, x, y) for every node of a spanning_grid of `rect`, row by row from the south.
template <typename F>
void for_each_node(const ElevationGrid& g, const Rect& rect, F&& f) {
  for (int j = 0; j < g.ny; ++j) {
    // The last row and column sit exactly on the rectangle's edge, not a rounding short of it.
    const double y = j == g.ny - 1 ? rect.y_max : rect.y_min + g.dy * j;
    for (int i = 0; i < g.nx; ++i) {
      const double x = i == g.nx - 1 ? rect.x_max : rect.x_min + g.dx * i;
      f(static_cast<std::size_t>(j) * g.nx + i, x, y);
    }
  }
}

}  // namespace

BicubicSurface::BicubicSurface(ElevationGrid grid) : grid_(std::move(grid)) {
  check_grid(grid_);
  const int nx = grid_.nx, ny = grid_.ny;
  inv_dx_ = 1.0 / grid_.dx;
  inv_dy_ = 1.0 / grid_.dy;
  u_max_ = nx - 1;
  v_max_ = ny - 1;

  const std::vector<double> p = padded_grid(grid_);
  const int px = nx + 2;
  cells_.resize(static_cast<std::size_t>(nx - 1) * (ny - 1));
  for (int j = 0; j < ny - 1; ++j) {
    for (int i = 0; i < nx - 1; ++i) {
      // Patch P[a][b] = node (i − 1 + a, j − 1 + b); coefficients C = ¼ M P Mᵀ, C[p][q] of t^p s^q.
      double patch[4][4];
      for (int a = 0; a < 4; ++a) {
        for (int b = 0; b < 4; ++b) patch[a][b] = p[static_cast<std::size_t>(j + b) * px + i + a];
      }
      double mp[4][4];  // M P
      for (int r = 0; r < 4; ++r) {
        for (int b = 0; b < 4; ++b) {
          double sum = 0.0;
          for (int a = 0; a < 4; ++a) sum += kBasis[r][a] * patch[a][b];
          mp[r][b] = sum;
        }
      }
      CellCoefficients& c = cells_[static_cast<std::size_t>(j) * (nx - 1) + i];
      for (int r = 0; r < 4; ++r) {
        for (int q = 0; q < 4; ++q) {
          double sum = 0.0;
          for (int b = 0; b < 4; ++b) sum += mp[r][b] * kBasis[q][b];
          c[4 * q + r] = 0.25 * sum;
        }
      }
      // The constant term is exactly the node, so elevation() at a node returns it bit for bit.
      c[0] = grid_.at(i, j);
    }
  }

  min_z_ = max_z_ = grid_.z[0];
  for (double z : grid_.z) {
    min_z_ = std::min(min_z_, z);
    max_z_ = std::max(max_z_, z);
  }
  constexpr int kSamples = 5;
  for (const CellCoefficients& c : cells_) {
    for (int b = 0; b < kSamples; ++b) {
      for (int a = 0; a < kSamples; ++a) {
        double dt = 0.0, ds = 0.0;
        const double z = eval_cell(c.data(), a / (kSamples - 1.0), b / (kSamples - 1.0), &dt, &ds);
        min_z_ = std::min(min_z_, z);
        max_z_ = std::max(max_z_, z);
      }
    }
  }
}

double BicubicSurface::elevation(double x, double y) const {
  int ci = 0, cj = 0;
  double t = 0.0, s = 0.0;
  split((x - grid_.x0) * inv_dx_, u_max_, &ci, &t);
  split((y - grid_.y0) * inv_dy_, v_max_, &cj, &s);
  const double* c = cells_[static_cast<std::size_t>(cj) * (grid_.nx - 1) + ci].data();
  const double r0 = ((c[3] * t + c[2]) * t + c[1]) * t + c[0];
  const double r1 = ((c[7] * t + c[6]) * t + c[5]) * t + c[4];
  const double r2 = ((c[11] * t + c[10]) * t + c[9]) * t + c[8];
  const double r3 = ((c[15] * t + c[14]) * t + c[13]) * t + c[12];
  return ((r3 * s + r2) * s + r1) * s + r0;
}

double BicubicSurface::elevation_and_gradient(double x, double y, Eigen::Vector2d* gradient) const {
  int ci = 0, cj = 0;
  double t = 0.0, s = 0.0;
  const bool inside_x = split((x - grid_.x0) * inv_dx_, u_max_, &ci, &t);
  const bool inside_y = split((y - grid_.y0) * inv_dy_, v_max_, &cj, &s);
  const double* c = cells_[static_cast<std::size_t>(cj) * (grid_.nx - 1) + ci].data();
  double dz_dt = 0.0, dz_ds = 0.0;
  const double z = eval_cell(c, t, s, &dz_dt, &dz_ds);
  if (gradient != nullptr) {
    *gradient = {inside_x ? dz_dt * inv_dx_ : 0.0, inside_y ? dz_ds * inv_dy_ : 0.0};
  }
  return z;
}

Terrain::Terrain(LocalFrame frame, ElevationGrid grid)
    : frame_(std::move(frame)), surface_(std::move(grid)) {}

// Same translation unit as the surface's, so the call inlines: the cost evaluates it ~400 times.
double Terrain::elevation(double x, double y) const { return surface_.elevation(x, y); }

double Terrain::elevation_and_gradient(double x, double y, Eigen::Vector2d* gradient) const {
  return surface_.elevation_and_gradient(x, y, gradient);
}

Eigen::Vector2d Terrain::gradient(double x, double y) const {
  Eigen::Vector2d g;
  elevation_and_gradient(x, y, &g);
  return g;
}

Eigen::Vector3d Terrain::normal(double x, double y) const {
  Eigen::Vector2d g;
  elevation_and_gradient(x, y, &g);
  return Eigen::Vector3d(-g.x(), -g.y(), 1.0).normalized();
}

ElevationGrid resample(const Terrain& terrain, const Rect& rect, int nx, int ny) {
  if (nx < 2 || ny < 2) {
    throw std::invalid_argument("resample needs at least 2 x 2 nodes, got " + std::to_string(nx) +
                                " x " + std::to_string(ny));
  }
  if (!std::isfinite(rect.x_min) || !std::isfinite(rect.x_max) || !std::isfinite(rect.y_min) ||
      !std::isfinite(rect.y_max) || !(rect.x_min < rect.x_max) || !(rect.y_min < rect.y_max)) {
    throw std::invalid_argument("resample needs a non-empty finite rectangle");
  }
  ElevationGrid g = spanning_grid(rect, nx, ny);
  for_each_node(g, rect,
                [&](std::size_t k, double x, double y) { g.z[k] = terrain.elevation(x, y); });
  return g;
}

std::pair<int, int> sample_size(double width, double height, int max_nodes) {
  if (width >= height) {
    const int m = static_cast<int>(std::lround(max_nodes * height / width));
    return {max_nodes, std::max(2, m)};
  }
  const int n = static_cast<int>(std::lround(max_nodes * width / height));
  return {std::max(2, n), max_nodes};
}

ElevationGrid resample_geographic(const Terrain& terrain, int nx, int ny) {
  if (nx < 2 || ny < 2) {
    throw std::invalid_argument("resample_geographic needs at least 2 x 2 nodes, got " +
                                std::to_string(nx) + " x " + std::to_string(ny));
  }
  const GeoBox& box = terrain.frame().box();
  const Rect lonlat{box.lon_min_deg, box.lon_max_deg, box.lat_min_deg, box.lat_max_deg};
  ElevationGrid g = spanning_grid(lonlat, nx, ny);
  std::vector<GeoPoint> nodes(g.z.size());
  for_each_node(g, lonlat, [&](std::size_t k, double lon, double lat) {
    nodes[k] = {lon, lat, 0.0};
  });
  const std::vector<LocalPoint> local = terrain.frame().local_from_geo(nodes);
  for (std::size_t k = 0; k < local.size(); ++k) g.z[k] = terrain.elevation(local[k].x, local[k].y);
  return g;
}

DepthRange depth_range(const ElevationGrid& grid) {
  DepthRange r{.shoalest_m = 1e300, .deepest_m = -1e300};
  for (const double z : grid.z) {
    r.shoalest_m = std::min(r.shoalest_m, -z);
    r.deepest_m = std::max(r.deepest_m, -z);
  }
  return r;
}

DepthRange region_depth_range(const Terrain& terrain) {
  const LocalFrame& frame = terrain.frame();
  if (frame.axis_aligned()) {
    const Rect r = terrain.region();
    const auto [nx, ny] = sample_size(r.x_max - r.x_min, r.y_max - r.y_min, kRegionSampleNodes);
    return depth_range(resample(terrain, r, nx, ny));
  }
  // The region's shape on the ground: its width at the centre latitude and its height.
  const GeoBox& box = frame.box();
  const LocalPoint w = frame.local_from_geo({box.lon_min_deg, box.center_lat_deg(), 0.0});
  const LocalPoint e = frame.local_from_geo({box.lon_max_deg, box.center_lat_deg(), 0.0});
  const LocalPoint s = frame.local_from_geo({box.center_lon_deg(), box.lat_min_deg, 0.0});
  const LocalPoint n = frame.local_from_geo({box.center_lon_deg(), box.lat_max_deg, 0.0});
  const auto [nx, ny] = sample_size(std::hypot(e.x - w.x, e.y - w.y),
                                    std::hypot(n.x - s.x, n.y - s.y), kRegionSampleNodes);
  return depth_range(resample_geographic(terrain, nx, ny));
}

}  // namespace auvplan::terrain
