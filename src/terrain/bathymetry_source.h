// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "core/schema.h"

namespace auvplan::terrain {

/// Sign convention of a raster's values.
enum class ValueSign {
  kElevation,  // positive up: sea floor is negative (ETOPO, GEBCO)
  kDepth,      // positive down: sea floor is positive
};

/// What the reader does with nodes that hold the raster's nodata value (or NaN) in the region cut.
enum class NodataPolicy {
  kReject,  // InputError naming the file, the count and the first such node (default)
  kFill,    // fill each hole from its valid neighbours (repeated 4-neighbour averaging)
};

/// Any raster GDAL reads: netCDF (GEBCO, ETOPO), GeoTIFF, ESRI ASCII grid, …, in geographic
/// longitude/latitude coordinates (a projected raster is rejected).
struct GridFileSource {
  std::filesystem::path
      path{};              // absolute, or resolved against the scenario's folder by the loader
  std::string variable{};  // netCDF/HDF subdataset variable ("ROSE", "elevation"); empty = the file
  ValueSign sign = ValueSign::kElevation;
  NodataPolicy nodata = NodataPolicy::kReject;  // how holes in the region cut are handled
};

/// Where ETOPO5's nodes are placed. Debian's etopo5.cdf declares its longitude axis as 0 …
/// 359.92° in 4320 steps of 0.0833341°, but the data are the 1/12° grid from 0°E: read as written,
/// node i sits i × 7.8e-7° east of its true place (0.001° at 112°E, 0.0034° near 360°).
enum class Etopo5Georeferencing {
  kTrueGrid,  // node i at i/12 °E (the default)
  kFileAxis,  // node i where the file's axis says (the paper mode's legacy reading)
};

/// Stable lowercase id: "true_grid", "file_axis".
const char* to_string(Etopo5Georeferencing georeferencing);

/// ETOPO5 (NOAA NGDC 1988, 5 arc-minute) as Debian's ferret-datasets ships it.
struct Etopo5Source {
  Etopo5Georeferencing georeferencing = Etopo5Georeferencing::kTrueGrid;
};

/// A seamount, ridge or canyon of the synthetic generator, in fractions of the region (0..1).
/// The profile across a feature is h·2^(−(d/w)²): half its height at distance w = width·diagonal
/// from the centre (seamount) or from the segment (ridge, canyon), measured in true metres.
struct SyntheticFeature {
  enum class Kind { kSeamount, kRidge, kCanyon };
  Kind kind = Kind::kSeamount;
  double u = 0.5, v = 0.5;    // centre (seamount) or first end (ridge, canyon), fraction of the box
  double u2 = 0.5, v2 = 0.5;  // second end (ridge, canyon); unused for a seamount
  double height_m = 1000.0;   // rise above the base depth (canyon: cut below it), metres
  double width = 0.1;         // Gaussian half-width as a fraction of the box diagonal
};

/// Stable lowercase id of a feature kind ("seamount", "ridge", "canyon").
const char* to_string(SyntheticFeature::Kind kind);

/// A seeded synthetic seabed: base depth, smooth noise and optional features. The same source and
/// region give the same grid on every machine (noise and seamounts come from core/rng.h).
/// See terrain/synthetic.h for the model.
struct SyntheticSource {
  std::uint64_t seed = 1;
  double base_depth_m = 1500.0;              // mean seabed depth, metres, > 0
  double roughness_m = 100.0;                // amplitude of the smooth noise, metres, >= 0
  int random_seamounts = 0;                  // extra seamounts placed from the seed
  std::vector<SyntheticFeature> features{};  // explicit seamounts, ridges and canyons
  int resolution = 129;                      // grid nodes along each side, >= 2
                         // (the generator adds one node of margin beyond each edge)

  /// Throws std::invalid_argument naming the field, the rule and the value
  /// ("synthetic.base_depth_m must be > 0, got -3").
  void validate() const;
};

using BathymetrySource = std::variant<Etopo5Source, GridFileSource, SyntheticSource>;

// Field tables (core/schema.h): key, member, range, meaning; the member's initialiser is the
// default. validate() walks them, and so do the scenario loader and its printer (bathymetry with
// source synthetic). `in_files` ranges are the scenario file's stricter typo guards.

/// The fields of Etopo5Source in files: georeferencing.
const schema::Table<Etopo5Source>& etopo5_fields();
/// The fields of GridFileSource in files: path (required; the loader resolves it), variable, sign.
const schema::Table<GridFileSource>& grid_file_fields();
/// The spellings of a feature kind in files: seamount, ridge, canyon.
const schema::Spellings<SyntheticFeature::Kind>& feature_kind_spellings();
/// The scalar fields of SyntheticSource (features aside), named "synthetic".
const schema::Table<SyntheticSource>& synthetic_fields();
/// The fields of SyntheticFeature but its kind; u2 and v2 belong to ridges and canyons only.
const schema::Table<SyntheticFeature>& feature_fields();

}  // namespace auvplan::terrain
