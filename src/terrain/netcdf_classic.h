// SPDX-License-Identifier: MIT
// The layout of a classic netCDF file (CDF-1, CDF-2 "64-bit offset", CDF-5) from its header, so a
// truncated file is caught: libnetcdf reads the values past the end of such a file as 0 without
// any error, and GDAL passes them on as data (a 4,000-byte cut of an 8,412-byte file turned 22 of
// 36 rows into 0 m).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace auvplan::terrain {

/// One variable of a classic netCDF file.
struct NetcdfVariable {
  std::string name;                     // "elevation", "lat"
  std::vector<std::string> dimensions;  // dimension names, slowest first ("lat", "lon")
  std::vector<std::uint64_t> shape;     // their lengths (the record dimension: the record count)
  int type = 0;                         // nc_type: 1 byte, 2 char, 3 short, 4 int, 5 float,
                                        // 6 double (CDF-5 adds 7–11); values are big-endian
  int type_size = 0;                    // bytes per value (1, 2, 4 or 8)
  bool record = false;                  // varies along the record (unlimited) dimension
  std::uint64_t begin = 0;              // file offset of its first value
  std::uint64_t end = 0;                // file offset just past its last value
};

/// What a classic netCDF header says about the file.
struct NetcdfClassicLayout {
  int version = 0;                        // 1, 2 or 5 (the byte after "CDF")
  std::vector<NetcdfVariable> variables;  // in header order
  std::uint64_t required_bytes = 0;       // the file must be at least this long
};

/// Parses the header at the start of a file (`head`: its first bytes, the whole header included).
/// Returns nullopt for anything that is not a complete classic header (netCDF-4 is HDF5; a
/// header longer than `head`; a streaming record count): no claim is made about such files.
std::optional<NetcdfClassicLayout> parse_netcdf_classic_header(std::span<const std::uint8_t> head);

}  // namespace auvplan::terrain
