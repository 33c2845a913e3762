// SPDX-License-Identifier: MIT
// Region cuts of GDAL rasters. Everything GDAL touches stays in this file.
#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_string.h>
#include <fmt/format.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/memory_budget.h"
#include "core/text.h"
#include "terrain/geo_grid.h"
#include "terrain/netcdf_classic.h"
#include "terrain/terrain.h"

#ifndef AUVPLAN_ETOPO5_FILE
#error "AUVPLAN_ETOPO5_FILE must be defined by the build (CMake cache variable of the same name)"
#endif

namespace auvplan::terrain {
namespace {

struct DatasetCloser {
  void operator()(GDALDataset* ds) const { GDALClose(GDALDataset::ToHandle(ds)); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

// Routes GDAL's messages (and those of the libraries under it: libtiff, libnetcdf, HDF5) into ours
// for the scope, per thread as GDAL's handler stack is: nothing goes raw onto stderr. Warnings are
// kept for the user ("PATH: warning: GDAL: …", GridInfo::warnings); failures are counted, so a
// read GDAL reported as failed is never taken for data even when the call itself returned success.
class GdalMessages {
 public:
  GdalMessages() {
    CPLPushErrorHandlerEx(&GdalMessages::handle, this);
    CPLErrorReset();
  }
  ~GdalMessages() { CPLPopErrorHandler(); }
  GdalMessages(const GdalMessages&) = delete;
  GdalMessages& operator=(const GdalMessages&) = delete;

  int failures() const { return failures_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// The last failure's text (GDAL keeps it per thread whatever the handler does).
  static std::string last_message() {
    const char* msg = CPLGetLastErrorMsg();
    return (msg != nullptr && *msg != '\0') ? excerpt(msg, 300)
                                            : std::string("GDAL gave no reason");
  }

 private:
  static void CPL_STDCALL handle(CPLErr level, CPLErrorNum, const char* msg) {
    auto* self = static_cast<GdalMessages*>(CPLGetErrorHandlerUserData());
    if (self == nullptr) return;
    if (level >= CE_Failure) {
      ++self->failures_;
    } else if (level == CE_Warning && msg != nullptr) {
      // The same warning comes once per block from some drivers: keep each once, and a few only.
      const std::string text = excerpt(msg, 300);
      if (self->warnings_.size() < 10 && std::find(self->warnings_.begin(), self->warnings_.end(),
                                                   text) == self->warnings_.end()) {
        self->warnings_.push_back(text);
      }
    }
  }

  int failures_ = 0;
  std::vector<std::string> warnings_;
};

void register_gdal_once() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw InputError(where + ": error: " + what);
}

DatasetPtr open_raster(const std::string& name) {
  return DatasetPtr(GDALDataset::FromHandle(
      GDALOpenEx(name.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
}

// Names after the last ':' of the subdatasets' GDAL names: NETCDF:"f.nc":elevation -> elevation.
std::vector<std::pair<std::string, std::string>> subdatasets(GDALDataset& ds) {
  std::vector<std::pair<std::string, std::string>> out;  // (variable, GDAL name)
  char** md = ds.GetMetadata("SUBDATASETS");
  for (int k = 0; md != nullptr && md[k] != nullptr; ++k) {
    const std::string entry = md[k];
    const auto eq = entry.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = entry.substr(0, eq);
    if (key.size() < 5 || key.compare(key.size() - 5, 5, "_NAME") != 0) continue;
    const std::string name = entry.substr(eq + 1);
    const auto colon = name.rfind(':');
    std::string var = colon == std::string::npos ? name : name.substr(colon + 1);
    if (!var.empty() && var.front() == '"' && var.back() == '"' && var.size() >= 2) {
      var = var.substr(1, var.size() - 2);
    }
    out.emplace_back(var, name);
  }
  return out;
}

std::string band_variable(GDALDataset& ds) {
  if (ds.GetRasterCount() < 1) return {};
  const char* v = ds.GetRasterBand(1)->GetMetadataItem("NETCDF_VARNAME");
  return v != nullptr ? std::string(v) : std::string();
}

bool looks_like_gdal_name(const std::string& s) {
  // /vsizip/…, NETCDF:"…":VAR, HDF5:…: names GDAL understands that are not plain files.
  if (s.rfind("/vsi", 0) == 0) return true;
  const auto colon = s.find(':');
  if (colon == std::string::npos || colon < 2) return false;
  return std::all_of(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(colon),
                     [](char c) { return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); });
}

struct Opened {
  DatasetPtr ds;
  std::string gdal_name;
};

Opened open_source(const GridFileSource& source, const std::string& where) {
  register_gdal_once();
  const std::string path = source.path.string();
  if (path.empty()) fail("<bathymetry>", "no bathymetry file given");
  if (!looks_like_gdal_name(path)) {
    std::error_code ec;
    if (!std::filesystem::exists(source.path, ec)) fail(where, "bathymetry file not found");
    if (std::filesystem::is_directory(source.path, ec)) {
      fail(where, "expected a bathymetry file, got a directory");
    }
  }
  Opened o{open_raster(path), path};
  if (!o.ds) fail(where, "cannot read as a raster: " + GdalMessages::last_message());

  const auto subs = subdatasets(*o.ds);
  if (source.variable.empty()) {
    if (o.ds->GetRasterCount() >= 1) return o;
    std::string list;
    for (const auto& [var, name] : subs) list += (list.empty() ? "" : ", ") + var;
    fail(where, subs.empty()
                    ? "the file holds no raster"
                    : "the file holds several variables; name one (variables: " + list + ")");
  }
  for (const auto& [var, name] : subs) {
    if (var == source.variable) {
      Opened sub{open_raster(name), name};
      if (!sub.ds || sub.ds->GetRasterCount() < 1) {
        fail(where, "cannot read variable '" + var + "': " + GdalMessages::last_message());
      }
      return sub;
    }
  }
  // A file with a single 2-D variable has no subdatasets: GDAL opens that variable directly.
  const std::string direct = band_variable(*o.ds);
  if (subs.empty() && direct == source.variable) {
    o.gdal_name = "NETCDF:\"" + path + "\":" + direct;
    return o;
  }
  std::string list;
  for (const auto& [var, name] : subs) list += (list.empty() ? "" : ", ") + var;
  if (list.empty()) list = direct;
  fail(where, "no variable '" + source.variable + "' in the file (variables: " +
                  (list.empty() ? std::string("none; leave the variable empty") : list) + ")");
}

// One axis of the raster in geographic order (east or north): value position of geographic index
// e is first + e·step, step > 0; raster index = reversed ? n − 1 − e : e.
struct Axis {
  int n = 0;
  double first = 0.0;
  double step = 0.0;
  bool reversed = false;
  double lo() const { return first - 0.5 * step; }  // pixel-corner coverage
  double hi() const { return first + (n - 0.5) * step; }
  int raster_index(int e) const { return reversed ? n - 1 - e : e; }
};

Axis make_axis(int n, double origin, double pixel) {
  // GDAL's geotransform gives pixel corners for every format: it has already moved netCDF's node
  // coordinates, an ASCII grid's xllcenter and a GeoTIFF's PixelIsPoint half a pixel outward.
  if (pixel > 0.0) return {n, origin + 0.5 * pixel, pixel, false};
  return {n, origin + (n - 0.5) * pixel, -pixel, true};
}

std::string fmt_deg(double v) { return fmt::format("{:.6g}", v); }

bool is_nodata(double v, bool has_nodata, double nodata) {
  if (!std::isfinite(v)) return true;
  if (!has_nodata) return false;
  if (v == nodata) return true;
  // A float32 raster's nodata is often given as a double (−1e34 against a stored −9.9999998e33).
  return std::fabs(nodata) <= FLT_MAX && static_cast<float>(v) == static_cast<float>(nodata);
}

// Where raster pixel (column, row) lies, for messages.
std::string raster_pixel_text(const double gt[6], std::uint64_t col, std::uint64_t row) {
  return fmt::format("lon {}, lat {} (raster column {}, row {})",
                     fmt_deg(gt[0] + (static_cast<double>(col) + 0.5) * gt[1]),
                     fmt_deg(gt[3] + (static_cast<double>(row) + 0.5) * gt[5]), col, row);
}

// The file on disk behind a GDAL name: PATH itself, or PATH of NETCDF:"PATH":VAR; empty for names
// that are not a plain file (/vsizip/…, other drivers' prefixes).
std::string disk_file(const std::string& gdal_name) {
  if (gdal_name.rfind("NETCDF:", 0) == 0) {
    const std::string rest = gdal_name.substr(7);
    if (!rest.empty() && rest.front() == '"') {
      const auto q = rest.find('"', 1);
      return q == std::string::npos ? std::string() : rest.substr(1, q - 1);
    }
    const auto colon = rest.rfind(':');
    return colon == std::string::npos ? rest : rest.substr(0, colon);
  }
  return looks_like_gdal_name(gdal_name) ? std::string() : gdal_name;
}

// One big-endian value of nc_type `type` at `offset` of a file.
std::optional<double> read_netcdf_value(std::ifstream& in, std::uint64_t offset, int type) {
  unsigned char b[8] = {};
  const int n = type == 6 ? 8 : type == 3 ? 2 : 4;
  in.clear();
  in.seekg(static_cast<std::streamoff>(offset));
  if (!in.read(reinterpret_cast<char*>(b), n)) return std::nullopt;
  std::uint64_t bits = 0;
  for (int i = 0; i < n; ++i) bits = (bits << 8) | b[i];
  switch (type) {
    case 3:
      return static_cast<double>(static_cast<std::int16_t>(bits));
    case 4:
      return static_cast<double>(static_cast<std::int32_t>(bits));
    case 5: {
      float f = 0.0f;
      const auto u = static_cast<std::uint32_t>(bits);
      std::memcpy(&f, &u, 4);
      return f;
    }
    case 6: {
      double d = 0.0;
      std::memcpy(&d, &bits, 8);
      return d;
    }
    default:
      return std::nullopt;
  }
}

// A classic netCDF file shorter than its header says: libnetcdf hands out the missing values as 0
// without an error (and GDAL passes them on), so the header is checked against the file size.
void check_not_truncated(const Opened& o, const std::string& where, const double gt[6]) {
  const std::string file = disk_file(o.gdal_name);
  if (file.empty()) return;
  std::ifstream in(file, std::ios::binary);
  std::vector<std::uint8_t> head(std::size_t{1} << 20);
  in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const auto layout = parse_netcdf_classic_header(head);
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(file, ec);
  if (!layout || ec || size >= layout->required_bytes) return;
  const char* name = o.ds->GetRasterBand(1)->GetMetadataItem("NETCDF_VARNAME");
  std::string detail;
  for (const auto& v : layout->variables) {
    if (name == nullptr || v.name != name || v.record || v.shape.size() < 2 || v.end <= size) {
      continue;
    }
    const std::uint64_t nx = v.shape.back(), ny = v.shape[v.shape.size() - 2];
    const std::uint64_t first = size <= v.begin ? 0 : (size - v.begin) / v.type_size;
    const std::uint64_t file_row = (first % (nx * ny)) / nx, col = first % nx;
    // GDAL shows a netCDF variable north up: a y axis stored south to north (the usual, and GDAL's
    // assumption when it cannot tell) is flipped.
    bool south_to_north = true;
    for (const auto& y : layout->variables) {
      if (y.shape.size() != 1 || y.name != v.dimensions[v.dimensions.size() - 2] || y.end > size) {
        continue;
      }
      const auto a = read_netcdf_value(in, y.begin, y.type);
      const auto b = read_netcdf_value(in, y.end - static_cast<std::uint64_t>(y.type_size), y.type);
      if (a && b) south_to_north = *a < *b;
    }
    detail = fmt::format(": variable '{}' has no values from {} on", excerpt(v.name),
                         raster_pixel_text(gt, col, south_to_north ? ny - 1 - file_row : file_row));
  }
  fail(where, fmt::format("the file is truncated ({} bytes; its netCDF header describes {}){}; "
                          "libnetcdf would read the missing values as 0 m",
                          size, layout->required_bytes, detail));
}

int fill_holes(GeoGrid& g, std::vector<char>& hole) {
  int filled = 0;
  std::vector<double> next = g.z;
  std::vector<char> next_hole = hole;
  while (true) {
    bool any_hole = false, progress = false;
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t k = static_cast<std::size_t>(j) * g.nx + i;
        if (!hole[k]) continue;
        any_hole = true;
        double sum = 0.0;
        int count = 0;
        const int di[4] = {-1, 1, 0, 0}, dj[4] = {0, 0, -1, 1};
        for (int d = 0; d < 4; ++d) {
          const int a = i + di[d], b = j + dj[d];
          if (a < 0 || b < 0 || a >= g.nx || b >= g.ny) continue;
          const std::size_t kn = static_cast<std::size_t>(b) * g.nx + a;
          if (hole[kn]) continue;
          sum += g.z[kn];
          ++count;
        }
        if (count > 0) {
          next[k] = sum / count;
          next_hole[k] = 0;
          ++filled;
          progress = true;
        }
      }
    }
    if (!any_hole || !progress) break;
    g.z = next;
    hole = next_hole;
  }
  return filled;
}

// How far the region reaches beyond the coverage on each side, degrees (0 where it is inside), the
// raster's longitudes taken into the region's convention (region longitude + shift = raster's).
struct Miss {
  double west = 0.0, east = 0.0, south = 0.0, north = 0.0;
  double total() const { return west + east + south + north; }
};

Miss coverage_miss(const GeoBox& r, const Axis& lon, const Axis& lat, double shift, bool global) {
  Miss m;
  if (!global) {
    m.west = std::max(0.0, (lon.lo() - shift) - r.lon_min_deg);
    m.east = std::max(0.0, r.lon_max_deg - (lon.hi() - shift));
  }
  m.south = std::max(0.0, lat.lo() - r.lat_min_deg);
  m.north = std::max(0.0, r.lat_max_deg - lat.hi());
  return m;
}

// "region lon 99 to 101, lat 21 to 22 is not inside the raster's coverage (lon 100 to 105, lat 20
// to 24): it reaches 1° beyond the coverage's west edge", both ranges in the region's convention.
std::string coverage_message(const GeoBox& r, const Axis& lon, const Axis& lat, double shift,
                             bool global, const Miss& m) {
  const std::string lon_range =
      global ? "all longitudes"
             : "lon " + fmt_deg(lon.lo() - shift) + " to " + fmt_deg(lon.hi() - shift);
  std::string sides;
  auto side = [&](double by, const char* name) {
    if (!(by > 0.0)) return;
    sides += (sides.empty() ? "" : ", ") + fmt::format("{}° beyond its {} edge", fmt_deg(by), name);
  };
  side(m.west, "west");
  side(m.east, "east");
  side(m.south, "south");
  side(m.north, "north");
  return "region lon " + fmt_deg(r.lon_min_deg) + " to " + fmt_deg(r.lon_max_deg) + ", lat " +
         fmt_deg(r.lat_min_deg) + " to " + fmt_deg(r.lat_max_deg) +
         " is not inside the raster's coverage (" + lon_range + ", lat " + fmt_deg(lat.lo()) +
         " to " + fmt_deg(lat.hi()) + "): it reaches " + sides;
}

// A longitude axis to use instead of the one the file declares (ETOPO5's true 1/12° grid).
struct LonAxisOverride {
  double first_deg = 0.0;  // value position of raster column 0
  double step_deg = 0.0;   // spacing, > 0
};

GeoGrid cut_raster(const GridFileSource& source, const GeoBox& region, const GeoBox* cover,
                   const LonAxisOverride* lon_override, GridInfo* info) {
  const GeoBox& r = region;
  if (!std::isfinite(r.lon_min_deg) || !std::isfinite(r.lon_max_deg) ||
      !std::isfinite(r.lat_min_deg) || !std::isfinite(r.lat_max_deg) ||
      !(r.lon_min_deg < r.lon_max_deg) || !(r.lat_min_deg < r.lat_max_deg) ||
      r.lon_max_deg - r.lon_min_deg > 360.0 || r.lat_min_deg < -90.0 || r.lat_max_deg > 90.0) {
    throw std::invalid_argument(fmt::format(
        "region must have lon_min < lon_max (at most 360° apart) and -90 <= lat_min < lat_max <= "
        "90, got lon {} to {}, lat {} to {}",
        r.lon_min_deg, r.lon_max_deg, r.lat_min_deg, r.lat_max_deg));
  }
  const std::string where = source.path.string();
  // Before the dataset: it is closed (and may still talk) inside the scope.
  GdalMessages messages;
  Opened o = open_source(source, where);
  GDALDataset& ds = *o.ds;

  double gt[6];
  if (ds.GetGeoTransform(gt) != CE_None) fail(where, "the raster has no georeferencing");
  if (gt[2] != 0.0 || gt[4] != 0.0) fail(where, "rotated rasters are not supported");
  if (const OGRSpatialReference* srs = ds.GetSpatialRef();
      srs != nullptr && !srs->IsEmpty() && !srs->IsGeographic()) {
    const char* name = srs->GetName();
    fail(where, std::string("expected geographic longitude/latitude coordinates, got '") +
                    (name != nullptr ? name : "a projected CRS") +
                    "' (reproject it, e.g. gdalwarp -t_srs EPSG:4326)");
  }
  const int width = ds.GetRasterXSize(), height = ds.GetRasterYSize();
  Axis lon = make_axis(width, gt[0], gt[1]);
  if (lon_override != nullptr) {
    // The true grid must be the file's own, up to the drift it corrects (under half a cell).
    const Axis declared = lon;
    lon = {width, lon_override->first_deg, lon_override->step_deg, declared.reversed};
    if (declared.reversed || std::fabs(declared.lo() - lon.lo()) > 0.5 * lon.step ||
        std::fabs(declared.hi() - lon.hi()) > 0.5 * lon.step) {
      fail(where, "the longitude axis (" + fmt_deg(declared.lo()) + " to " +
                      fmt_deg(declared.hi()) + " in " + std::to_string(width) +
                      " columns) is not ETOPO5's 1/12° grid; choose georeferencing: file_axis");
    }
  }
  const Axis lat = make_axis(height, gt[3], gt[5]);
  if (width < 2 || height < 2) {
    fail(where, fmt::format("the raster has {} x {} pixels, needs at least 2 x 2", width, height));
  }
  if (lat.lo() < -90.0 - lat.step || lat.hi() > 90.0 + lat.step || lon.lo() < -360.0 - lon.step ||
      lon.hi() > 720.0 + lon.step) {
    fail(where, "coordinates are not longitude/latitude degrees (extent lon " + fmt_deg(lon.lo()) +
                    " to " + fmt_deg(lon.hi()) + ", lat " + fmt_deg(lat.lo()) + " to " +
                    fmt_deg(lat.hi()) + ")");
  }

  // A raster is global in longitude when its columns span 360° (period n), or 360° plus one
  // duplicated seam column (node-registered −180…180 inclusive: period n − 1).
  int period = 0;
  if (std::fabs(width * lon.step - 360.0) < 0.5 * lon.step) {
    period = width;
  } else if (std::fabs((width - 1) * lon.step - 360.0) < 0.5 * lon.step) {
    period = width - 1;
  }
  constexpr double kTol = 1e-9;  // degrees; a region may touch the coverage's edge
  double shift = 0.0;  // added to the request's longitudes to reach the raster's convention
  if (period > 0) {
    shift = 360.0 * std::ceil((lon.lo() - r.lon_min_deg - kTol) / 360.0);
  } else {
    // The convention in which the region misses the coverage least (not at all, if it fits).
    double best = HUGE_VAL;
    for (double s : {0.0, -360.0, 360.0, -720.0, 720.0}) {
      const double miss = coverage_miss(r, lon, lat, s, false).total();
      if (miss < best - kTol) best = miss, shift = s;
    }
  }
  const Miss miss = coverage_miss(r, lon, lat, shift, period > 0);
  if (miss.west > kTol || miss.east > kTol || miss.south > kTol || miss.north > kTol) {
    fail(where, coverage_message(r, lon, lat, shift, period > 0, miss));
  }

  // Geographic index ranges with one node of margin beyond the region and `cover` (clamped where
  // the raster ends; a global raster wraps instead).
  GeoBox want = r;
  if (cover != nullptr) {
    want.lon_min_deg = std::min(r.lon_min_deg, cover->lon_min_deg);
    want.lon_max_deg = std::max(r.lon_max_deg, cover->lon_max_deg);
    if (want.lon_max_deg - want.lon_min_deg > 360.0 - lon.step) {
      want.lon_min_deg = r.center_lon_deg() - 180.0 + lon.step;
      want.lon_max_deg = r.center_lon_deg() + 180.0 - lon.step;
    }
    want.lat_min_deg = std::min(r.lat_min_deg, cover->lat_min_deg);
    want.lat_max_deg = std::max(r.lat_max_deg, cover->lat_max_deg);
  }
  const double fa = (want.lon_min_deg + shift - lon.first) / lon.step;
  const double fb = (want.lon_max_deg + shift - lon.first) / lon.step;
  int e_lo = static_cast<int>(std::floor(fa + kTol)) - 1;
  int e_hi = static_cast<int>(std::ceil(fb - kTol)) + 1;
  if (period == 0) {
    e_lo = std::max(e_lo, 0);
    e_hi = std::min(e_hi, width - 1);
  }
  const double ga = (want.lat_min_deg - lat.first) / lat.step;
  const double gb = (want.lat_max_deg - lat.first) / lat.step;
  const int q_lo = std::max(static_cast<int>(std::floor(ga + kTol)) - 1, 0);
  const int q_hi = std::min(static_cast<int>(std::ceil(gb - kTol)) + 1, height - 1);

  GeoGrid g;
  g.nx = e_hi - e_lo + 1;
  g.ny = q_hi - q_lo + 1;
  g.lon0_deg = lon.first + e_lo * lon.step - shift;
  g.lat0_deg = lat.first + q_lo * lat.step;
  g.dlon_deg = lon.step;
  g.dlat_deg = lat.step;
  // Sized before anything is allocated: a 1.8 MB sparse file can describe 20000 x 20000 nodes.
  require_memory(where, fmt::format("a region cut of {} x {} nodes", g.nx, g.ny),
                 saturating_product(static_cast<std::uint64_t>(g.nx),
                                    static_cast<std::uint64_t>(g.ny), kTerrainBytesPerNode));
  check_not_truncated(o, where, gt);
  g.z.assign(static_cast<std::size_t>(g.nx) * g.ny, 0.0);

  // Raster columns of the cut, in geographic order, read as runs of adjacent columns.
  std::vector<int> cols(static_cast<std::size_t>(g.nx));
  for (int i = 0; i < g.nx; ++i) {
    int e = e_lo + i;
    if (period > 0) e = ((e % period) + period) % period;
    cols[static_cast<std::size_t>(i)] = lon.raster_index(e);
  }
  const int row_a = std::min(lat.raster_index(q_lo), lat.raster_index(q_hi));
  const int row_b = std::max(lat.raster_index(q_lo), lat.raster_index(q_hi));
  GDALRasterBand* band = ds.GetRasterBand(1);
  int has_nodata = 0;
  const double nodata = band->GetNoDataValue(&has_nodata);
  auto pixel_at = [&gt](int col, int row) { return raster_pixel_text(gt, col, row); };
  int block_w = 0, block_h = 0;
  band->GetBlockSize(&block_w, &block_h);
  block_w = std::max(block_w, 1);
  // Rows per read: whole blocks, at most ~256 rows, so each read's error state names a small area.
  const int chunk = std::max(1, (256 / std::max(block_h, 1)) * std::max(block_h, 1));
  std::vector<double> buf;
  bool wrapped = false;
  for (int start = 0; start < g.nx;) {
    int end = start + 1;
    const int dir = lon.reversed ? -1 : 1;
    while (end < g.nx && cols[end] == cols[end - 1] + dir) ++end;
    if (start > 0) wrapped = true;
    const int col_a = std::min(cols[start], cols[end - 1]);
    const int ncols = end - start;
    for (int r0 = row_a; r0 <= row_b; r0 += chunk) {
      const int nrows = std::min(chunk, row_b - r0 + 1);
      // A sparse file (GeoTIFF SPARSE_OK) reads its missing blocks as 0 unless it declares a
      // nodata value: refuse instead of planning over a seabed of 0 m.
      if (has_nodata == 0) {
        const int flags = band->GetDataCoverageStatus(col_a, r0, ncols, nrows, 0, nullptr);
        if ((flags & GDAL_DATA_COVERAGE_STATUS_EMPTY) != 0) {
          int bad_col = col_a, bad_row = r0;
          for (int br = r0 / block_h * block_h; br < r0 + nrows; br += block_h) {
            bool found = false;
            for (int bc = col_a / block_w * block_w; bc < col_a + ncols; bc += block_w) {
              const int c0 = std::max(bc, col_a), rr0 = std::max(br, r0);
              if (band->GetDataCoverageStatus(c0, rr0, std::min(bc + block_w, col_a + ncols) - c0,
                                              std::min(br + block_h, r0 + nrows) - rr0, 0,
                                              nullptr) &
                  GDAL_DATA_COVERAGE_STATUS_EMPTY) {
                bad_col = c0;
                bad_row = rr0;
                found = true;
                break;
              }
            }
            if (found) break;
          }
          fail(where, "the file stores no data for the block at " + pixel_at(bad_col, bad_row) +
                          " and declares no nodata value, so it would read as 0 m");
        }
      }
      buf.assign(static_cast<std::size_t>(ncols) * nrows, 0.0);
      const int failures = messages.failures();
      if (band->RasterIO(GF_Read, col_a, r0, ncols, nrows, buf.data(), ncols, nrows, GDT_Float64, 0,
                         0, nullptr) != CE_None ||
          messages.failures() > failures) {
        fail(where, "cannot read the raster at " + pixel_at(col_a, r0) + ": " +
                        GdalMessages::last_message());
      }
      for (int i = start; i < end; ++i) {
        const int bc = cols[i] - col_a;
        for (int j = 0; j < g.ny; ++j) {
          const int br = lat.raster_index(q_lo + j) - r0;
          if (br < 0 || br >= nrows) continue;
          g.z[static_cast<std::size_t>(j) * g.nx + i] =
              buf[static_cast<std::size_t>(br) * ncols + bc];
        }
      }
    }
    start = end;
  }

  std::vector<char> hole(g.z.size(), 0);
  int holes = 0;
  std::size_t first_hole = 0;
  std::size_t outside = 0, first_outside = 0;
  double outside_value = 0.0;
  for (std::size_t k = 0; k < g.z.size(); ++k) {
    if (is_nodata(g.z[k], has_nodata != 0, nodata)) {
      if (holes == 0) first_hole = k;
      hole[k] = 1;
      ++holes;
      continue;
    }
    if (source.sign == ValueSign::kDepth) g.z[k] = -g.z[k];
    if (std::fabs(g.z[k]) > kMaxAbsElevationM) {
      if (outside == 0) {
        first_outside = k;
        outside_value = g.z[k];
      }
      ++outside;
    }
  }
  auto node_at = [&g](std::size_t k) {
    return fmt::format("lon {}, lat {}",
                       fmt_deg(g.lon_deg(static_cast<int>(k % static_cast<std::size_t>(g.nx)))),
                       fmt_deg(g.lat_deg(static_cast<int>(k / static_cast<std::size_t>(g.nx)))));
  };
  if (outside > 0) {
    fail(where, fmt::format("elevation {:g} m at {} is outside the physical range -{:g} to {:g} m "
                            "({} of {} nodes of the region cut are; a nodata value the file does "
                            "not declare, or values in another unit?)",
                            outside_value, node_at(first_outside), kMaxAbsElevationM,
                            kMaxAbsElevationM, outside, g.z.size()));
  }
  int filled = 0;
  if (holes > 0) {
    const std::string what = fmt::format(
        "no data at {} of {} nodes of the region cut ({} x {} nodes around the region{}), first at "
        "{}",
        holes, g.z.size(), g.nx, g.ny,
        has_nodata != 0 ? fmt::format(", nodata value {:g}", nodata) : std::string(),
        node_at(first_hole));
    if (source.nodata == NodataPolicy::kReject) {
      fail(where, what +
                      "; choose another region, or set bathymetry.nodata: fill in the scenario to "
                      "fill them from their neighbours");
    }
    if (holes == static_cast<int>(g.z.size())) fail(where, what + ": nothing to fill from");
    filled = fill_holes(g, hole);
  }

  if (info != nullptr) {
    info->gdal_name = o.gdal_name;
    info->description = where + (source.variable.empty() ? "" : ", variable " + source.variable);
    info->raster_nx = width;
    info->raster_ny = height;
    info->first_column = cols.front();
    info->first_row = lat.raster_index(q_hi);
    info->south_up = !lat.reversed;
    info->wrapped = wrapped;
    info->filled_nodes = filled;
    info->warnings.clear();
    for (const auto& w : messages.warnings()) {
      // GDAL often starts with the file's name itself: said once is enough.
      const bool named = w.rfind(where + ": ", 0) == 0;
      info->warnings.push_back(
          fmt::format("{}: warning: GDAL: {}", where, named ? w.substr(where.size() + 2) : w));
    }
    if (filled > 0) {
      info->warnings.push_back(fmt::format(
          "{}: warning: filled {} of {} nodes of the region cut that had no data from their "
          "neighbours, first at {}",
          where, filled, g.z.size(), node_at(first_hole)));
    }
  }
  return g;
}

}  // namespace

std::filesystem::path etopo5_path() { return AUVPLAN_ETOPO5_FILE; }

const char* to_string(Etopo5Georeferencing georeferencing) {
  return georeferencing == Etopo5Georeferencing::kTrueGrid ? "true_grid" : "file_axis";
}

GeoGrid read_grid(const GridFileSource& source, const GeoBox& region, GridInfo* info,
                  const GeoBox* cover) {
  return cut_raster(source, region, cover, nullptr, info);
}

GeoGrid read_etopo5(const GeoBox& region, GridInfo* info, const std::filesystem::path& path,
                    Etopo5Georeferencing georeferencing, const GeoBox* cover) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    fail(path.string(),
         "ETOPO5 not found: install Debian's ferret-datasets package (sudo apt-get install "
         "ferret-datasets; scripts/setup.sh installs it)");
  }
  // The file declares 0 … 359.92° in 4320 columns; the data are the 1/12° grid from 0°E.
  const LonAxisOverride twelfth{.first_deg = 0.0, .step_deg = 1.0 / 12.0};
  GeoGrid g =
      cut_raster({.path = path, .variable = "ROSE", .sign = ValueSign::kElevation}, region, cover,
                 georeferencing == Etopo5Georeferencing::kTrueGrid ? &twelfth : nullptr, info);
  if (info != nullptr) {
    info->description =
        "ETOPO5 (NOAA NGDC 1988), " + info->description +
        (georeferencing == Etopo5Georeferencing::kTrueGrid ? ", on its 1/12° grid"
                                                           : ", on the file's 0.0833341° axis");
  }
  return g;
}

std::string format_esri_ascii(const GeoGrid& g) {
  std::string out;
  out += fmt::format("ncols        {}\nnrows        {}\n", g.nx, g.ny);
  out += fmt::format("xllcorner    {:.17g}\nyllcorner    {:.17g}\n", g.lon0_deg - 0.5 * g.dlon_deg,
                     g.lat0_deg - 0.5 * g.dlat_deg);
  if (g.dlon_deg == g.dlat_deg) {
    out += fmt::format("cellsize     {:.17g}\n", g.dlon_deg);
  } else {
    out += fmt::format("dx           {:.17g}\ndy           {:.17g}\n", g.dlon_deg, g.dlat_deg);
  }
  out += "NODATA_value -99999\n";
  for (int j = g.ny - 1; j >= 0; --j) {
    for (int i = 0; i < g.nx; ++i) out += fmt::format("{}{:.9g}", i == 0 ? "" : " ", g.at(i, j));
    out += '\n';
  }
  return out;
}

std::string geographic_prj() {
  return "GEOGCS[\"GCS_WGS_1984\",DATUM[\"D_WGS_1984\",SPHEROID[\"WGS_1984\",6378137.0,"
         "298.257223563]],PRIMEM[\"Greenwich\",0.0],UNIT[\"Degree\",0.0174532925199433]]\n";
}

}  // namespace auvplan::terrain
