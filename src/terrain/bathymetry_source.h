// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace auvplan::terrain {

/// Sign convention of a raster's values.
enum class ValueSign {
  kElevation,  // positive up: sea floor is negative (ETOPO, GEBCO)
  kDepth,      // positive down: sea floor is positive
};

/// Any raster GDAL reads: netCDF (GEBCO, ETOPO), GeoTIFF, ESRI ASCII grid, …
struct GridFileSource {
  std::filesystem::path path;   // absolute, or resolved against the scenario's folder by the loader
  std::string variable;         // netCDF/HDF subdataset variable ("ROSE", "elevation"); empty = the file
  ValueSign sign = ValueSign::kElevation;
};

/// ETOPO5 (NOAA NGDC 1988, 5 arc-minute) as Debian's ferret-datasets ships it.
struct Etopo5Source {};

/// A seamount, ridge or canyon of the synthetic generator, in fractions of the region (0..1).
struct SyntheticFeature {
  enum class Kind { kSeamount, kRidge, kCanyon };
  Kind kind = Kind::kSeamount;
  double u = 0.5, v = 0.5;     // centre (seamount) or first end (ridge, canyon), fraction of the box
  double u2 = 0.5, v2 = 0.5;   // second end (ridge, canyon); unused for a seamount
  double height_m = 1000.0;    // rise above the base depth (canyon: cut below it), metres
  double width = 0.1;          // Gaussian half-width as a fraction of the box diagonal
};

/// A seeded synthetic seabed: base depth, smooth noise and optional features.
struct SyntheticSource {
  std::uint64_t seed = 1;
  double base_depth_m = 1500.0;    // mean seabed depth, metres, > 0
  double roughness_m = 100.0;      // amplitude of the smooth noise, metres, >= 0
  int random_seamounts = 0;        // extra seamounts placed from the seed
  std::vector<SyntheticFeature> features;
  int resolution = 129;            // grid nodes along each side, >= 2
};

using BathymetrySource = std::variant<Etopo5Source, GridFileSource, SyntheticSource>;

}  // namespace auvplan::terrain
