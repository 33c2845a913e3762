// SPDX-License-Identifier: MIT
#include "terrain/synthetic.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/rng.h"

namespace auvplan::terrain {
namespace {

constexpr int kOctaves = 4;
constexpr int kBaseCells = 4;  // lattice cells across the region at the coarsest octave

struct Lattice {
  int cells = 0;
  std::vector<double> values;  // cells × cells, periodic
  double at(int i, int j) const {
    i = ((i % cells) + cells) % cells;
    j = ((j % cells) + cells) % cells;
    return values[static_cast<std::size_t>(j) * cells + i];
  }
};

double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

double value_noise(const Lattice& l, double u, double v) {
  const double x = u * l.cells, y = v * l.cells;
  const double fx = std::floor(x), fy = std::floor(y);
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const double tx = fade(x - fx), ty = fade(y - fy);
  const double a = l.at(i, j) + tx * (l.at(i + 1, j) - l.at(i, j));
  const double b = l.at(i, j + 1) + tx * (l.at(i + 1, j + 1) - l.at(i, j + 1));
  return a + ty * (b - a);
}

// Distance from p to segment ab, all in true-metre-proportional coordinates.
double segment_distance(double px, double py, double ax, double ay, double bx, double by) {
  const double ux = bx - ax, uy = by - ay;
  const double len2 = ux * ux + uy * uy;
  double t = len2 > 0.0 ? ((px - ax) * ux + (py - ay) * uy) / len2 : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  const double dx = px - (ax + t * ux), dy = py - (ay + t * uy);
  return std::sqrt(dx * dx + dy * dy);
}

void require(bool ok, const std::string& field, const std::string& rule, double value) {
  if (!ok) throw std::invalid_argument(fmt::format("{} must be {}, got {:g}", field, rule, value));
}

}  // namespace

const char* to_string(SyntheticFeature::Kind kind) {
  switch (kind) {
    case SyntheticFeature::Kind::kSeamount: return "seamount";
    case SyntheticFeature::Kind::kRidge: return "ridge";
    case SyntheticFeature::Kind::kCanyon: return "canyon";
  }
  return "unknown";
}

void SyntheticSource::validate() const {
  require(std::isfinite(base_depth_m) && base_depth_m > 0.0, "synthetic.base_depth_m", "> 0",
          base_depth_m);
  require(std::isfinite(roughness_m) && roughness_m >= 0.0, "synthetic.roughness_m", ">= 0",
          roughness_m);
  require(random_seamounts >= 0 && random_seamounts <= 10000, "synthetic.random_seamounts",
          "in [0, 10000]", random_seamounts);
  require(resolution >= 2 && resolution <= 8193, "synthetic.resolution", "in [2, 8193]",
          resolution);
  for (std::size_t k = 0; k < features.size(); ++k) {
    const SyntheticFeature& f = features[k];
    const std::string name = fmt::format("synthetic.features[{}]", k);
    for (auto [field, value] : {std::pair{"u", f.u}, {"v", f.v}, {"u2", f.u2}, {"v2", f.v2}}) {
      require(std::isfinite(value), name + "." + field, "a finite number", value);
    }
    require(std::isfinite(f.height_m) && f.height_m >= 0.0, name + ".height_m", ">= 0", f.height_m);
    require(std::isfinite(f.width) && f.width > 0.0, name + ".width", "> 0", f.width);
  }
}

ElevationGrid synthetic_grid(const SyntheticSource& source, const LocalFrame& frame) {
  source.validate();
  const PlaneRect region = frame.region_rect();
  const LocalPoint sw{region.x_min, region.y_min, 0.0};
  const double width = region.x_max - region.x_min;  // planning-frame units
  const double height = region.y_max - region.y_min;
  const double diagonal = std::sqrt(width * width + height * height);

  std::vector<Lattice> octaves(kOctaves);
  Rng noise_rng(derive_seed(source.seed, 0));
  for (int o = 0; o < kOctaves; ++o) {
    octaves[o].cells = kBaseCells << o;
    octaves[o].values.resize(static_cast<std::size_t>(octaves[o].cells) * octaves[o].cells);
    for (double& value : octaves[o].values) value = noise_rng.uniform(-1.0, 1.0);
  }
  double amplitude_sum = 0.0;
  for (int o = 0; o < kOctaves; ++o) amplitude_sum += std::ldexp(1.0, -o);

  std::vector<SyntheticFeature> features = source.features;
  Rng mount_rng(derive_seed(source.seed, 1));
  for (int k = 0; k < source.random_seamounts; ++k) {
    SyntheticFeature f;
    f.kind = SyntheticFeature::Kind::kSeamount;
    f.u = mount_rng.uniform(0.1, 0.9);
    f.v = mount_rng.uniform(0.1, 0.9);
    f.u2 = f.u;
    f.v2 = f.v;
    f.height_m = source.base_depth_m * mount_rng.uniform(0.2, 0.6);
    f.width = mount_rng.uniform(0.03, 0.08);
    features.push_back(f);
  }

  const int n = source.resolution;
  ElevationGrid g;
  g.nx = g.ny = n + 2;
  g.dx = width / (n - 1);
  g.dy = height / (n - 1);
  g.x0 = sw.x - g.dx;
  g.y0 = sw.y - g.dy;
  g.z.resize(static_cast<std::size_t>(g.nx) * g.ny);
  for (int j = 0; j < g.ny; ++j) {
    const double v = static_cast<double>(j - 1) / (n - 1);
    for (int i = 0; i < g.nx; ++i) {
      const double u = static_cast<double>(i - 1) / (n - 1);
      double noise = 0.0;
      for (int o = 0; o < kOctaves; ++o) noise += std::ldexp(1.0, -o) * value_noise(octaves[o], u, v);
      double z = -source.base_depth_m + source.roughness_m * noise / amplitude_sum;
      for (const SyntheticFeature& f : features) {
        const bool point = f.kind == SyntheticFeature::Kind::kSeamount;
        const double d = segment_distance(u * width, v * height, f.u * width, f.v * height,
                                          (point ? f.u : f.u2) * width,
                                          (point ? f.v : f.v2) * height);
        const double r = d / (f.width * diagonal);
        const double bump = f.height_m * std::exp2(-r * r);
        z += f.kind == SyntheticFeature::Kind::kCanyon ? -bump : bump;
      }
      g.z[static_cast<std::size_t>(j) * g.nx + i] = z;
    }
  }
  return g;
}

}  // namespace auvplan::terrain
