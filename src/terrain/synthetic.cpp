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

constexpr double kMaxDepthM = 11000.0;  // deeper than the Challenger Deep: a file's typo guard

}  // namespace

const schema::Table<Etopo5Source>& etopo5_fields() {
  using O = Etopo5Source;
  static const schema::Spellings<Etopo5Georeferencing> kGeoreferencings = {
      {"true_grid", Etopo5Georeferencing::kTrueGrid},
      {"file_axis", Etopo5Georeferencing::kFileAxis}};
  static const schema::Table<O> kTable{
      "",
      {schema::choice("georeferencing", &O::georeferencing, kGeoreferencings,
                      "true_grid: nodes on ETOPO5's 1/12° grid; file_axis: where the file's "
                      "longitude axis says (the paper mode's reading)")}};
  return kTable;
}

const schema::Table<GridFileSource>& grid_file_fields() {
  using O = GridFileSource;
  static const schema::Spellings<ValueSign> kSigns = {{"elevation", ValueSign::kElevation},
                                                      {"depth", ValueSign::kDepth}};
  static const schema::Spellings<NodataPolicy> kNodata = {{"reject", NodataPolicy::kReject},
                                                          {"fill", NodataPolicy::kFill}};
  static const schema::Table<O> kTable = [] {
    schema::Field<O> path;
    path.key = "path";
    path.kind = schema::Kind::kString;
    path.required = true;
    path.meaning = "the raster file";
    path.get = [](const O& o) { return schema::Value(o.path.string()); };
    path.set = [](O& o, const schema::Value& v) { o.path = std::get<std::string>(v); };
    return schema::Table<O>{
        "",
        {std::move(path),
         schema::text("variable", &O::variable, "netCDF/HDF subdataset variable; empty = the file"),
         schema::choice("sign", &O::sign, kSigns, "elevation: positive up; depth: positive down"),
         schema::choice("nodata", &O::nodata, kNodata,
                        "reject: stop at the first nodata node of the cut; fill: fill it from its "
                        "valid neighbours")}};
  }();
  return kTable;
}

const schema::Spellings<SyntheticFeature::Kind>& feature_kind_spellings() {
  using K = SyntheticFeature::Kind;
  static const schema::Spellings<K> kSpellings = {
      {"seamount", K::kSeamount}, {"ridge", K::kRidge}, {"canyon", K::kCanyon}};
  return kSpellings;
}

const schema::Table<SyntheticSource>& synthetic_fields() {
  using O = SyntheticSource;
  using schema::closed;
  using schema::number;
  static const schema::Table<O> kTable{
      "synthetic",
      {number("seed", &O::seed, schema::kAny, "seed of the noise and the random seamounts"),
       number("base_depth_m", &O::base_depth_m, schema::above(0), "mean seabed depth")
           .in_files(schema::left_open(0, kMaxDepthM))
           .with_unit("m"),
       number("roughness_m", &O::roughness_m, schema::at_least(0), "amplitude of the noise")
           .in_files(closed(0, kMaxDepthM))
           .with_unit("m"),
       number("random_seamounts", &O::random_seamounts, closed(0, 10000),
              "extra seamounts placed from the seed")
           .in_files(closed(0, 1000)),
       number("resolution", &O::resolution, closed(2, 8193), "grid nodes along each side")
           .in_files(closed(2, 4097))}};
  return kTable;
}

const schema::Table<SyntheticFeature>& feature_fields() {
  using O = SyntheticFeature;
  using schema::closed;
  using schema::number;
  static const schema::Table<O> kTable{
      "",
      {number("u", &O::u, schema::kAny, "seamount centre or first end, west (0) to east (1)")
           .in_files(closed(0, 1)),
       number("v", &O::v, schema::kAny, "seamount centre or first end, south (0) to north (1)")
           .in_files(closed(0, 1)),
       number("u2", &O::u2, schema::kAny, "second end of a ridge or canyon").in_files(closed(0, 1)),
       number("v2", &O::v2, schema::kAny, "second end of a ridge or canyon").in_files(closed(0, 1)),
       number("height_m", &O::height_m, schema::at_least(0),
              "rise above the base depth (canyon: cut below it)")
           .in_files(schema::left_open(0, kMaxDepthM))
           .with_unit("m"),
       number("width", &O::width, schema::above(0),
              "Gaussian half-width, fraction of the region's diagonal")
           .in_files(schema::left_open(0, 10))}};
  return kTable;
}

const char* to_string(SyntheticFeature::Kind kind) {
  for (const auto& [name, value] : feature_kind_spellings()) {
    if (value == kind) return name.c_str();
  }
  return "unknown";
}

void SyntheticSource::validate() const {
  schema::validate(synthetic_fields(), *this);
  for (std::size_t k = 0; k < features.size(); ++k) {
    const auto& table = feature_fields();
    const std::string name = fmt::format("synthetic.features[{}]", k);
    for (const auto& f : table.fields) {
      schema::check_value(f, name + "." + f.key, f.get(features[k]));
    }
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
      for (int o = 0; o < kOctaves; ++o)
        noise += std::ldexp(1.0, -o) * value_noise(octaves[o], u, v);
      double z = -source.base_depth_m + source.roughness_m * noise / amplitude_sum;
      for (const SyntheticFeature& f : features) {
        const bool point = f.kind == SyntheticFeature::Kind::kSeamount;
        const double d =
            segment_distance(u * width, v * height, f.u * width, f.v * height,
                             (point ? f.u : f.u2) * width, (point ? f.v : f.v2) * height);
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
