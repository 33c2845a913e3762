// SPDX-License-Identifier: MIT
// libFuzzer target for the bathymetry reader (terrain::read_grid, GDAL and the libraries under it)
// on small rasters of any format GDAL detects. Any input must give a grid of at least 2 x 2 nodes
// whose every value is finite and within ±12,000 m, or be rejected with a one-line InputError
// naming the file; anything else escaping, a crash, a sanitizer report or a hang is a bug.
#include <cpl_error.h>
#include <gdal_priv.h>
#include <stdlib.h>
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "core/error.h"
#include "core/memory_budget.h"
#include "terrain/geo_grid.h"

namespace {

[[noreturn]] void bug(const char* what, const std::string& detail) {
  std::fprintf(stderr, "grid_reader_fuzz: %s\n%s\n", what, detail.c_str());
  std::abort();
}

const std::string& fuzz_file() {
  static const std::string file = [] {
    std::string dir = "/tmp/auvplan-grid-fuzz-XXXXXX";
    if (::mkdtemp(dir.data()) == nullptr) bug("mkdtemp failed", dir);
    auvplan::set_memory_budget_bytes(std::uint64_t{256} << 20);
    GDALAllRegister();
    return dir + "/fuzz.grid";
  }();
  return file;
}

// The raster's own extent (pixel centres), so that the cut is read rather than refused as
// outside the coverage; nullopt when GDAL cannot open it or it is not geographic-looking.
bool own_region(const std::string& file, auvplan::GeoBox& box) {
  CPLPushErrorHandler(CPLQuietErrorHandler);
  GDALDataset* ds = GDALDataset::FromHandle(
      GDALOpenEx(file.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
  bool ok = false;
  double gt[6];
  if (ds != nullptr && ds->GetGeoTransform(gt) == CE_None && ds->GetRasterXSize() >= 2 &&
      ds->GetRasterYSize() >= 2) {
    const double x0 = gt[0] + 0.5 * gt[1], x1 = gt[0] + (ds->GetRasterXSize() - 0.5) * gt[1];
    const double y0 = gt[3] + 0.5 * gt[5], y1 = gt[3] + (ds->GetRasterYSize() - 0.5) * gt[5];
    box = {std::fmin(x0, x1), std::fmax(x0, x1), std::fmin(y0, y1), std::fmax(y0, y1)};
    ok = std::isfinite(box.lon_min_deg) && std::isfinite(box.lon_max_deg) &&
         box.lon_min_deg < box.lon_max_deg && box.lat_min_deg < box.lat_max_deg &&
         box.lon_min_deg >= -180 && box.lon_max_deg <= 360 &&
         box.lon_max_deg - box.lon_min_deg <= 360 && box.lat_min_deg >= -90 &&
         box.lat_max_deg <= 90;
  }
  if (ds != nullptr) GDALClose(GDALDataset::ToHandle(ds));
  CPLPopErrorHandler();
  return ok;
}

void read_once(const std::string& file, const auvplan::GeoBox& box,
               auvplan::terrain::NodataPolicy policy) {
  using namespace auvplan;
  terrain::GridInfo info;
  try {
    const terrain::GeoGrid g = terrain::read_grid({.path = file, .nodata = policy}, box, &info);
    if (g.nx < 2 || g.ny < 2 || g.z.size() != static_cast<std::size_t>(g.nx) * g.ny) {
      bug("malformed grid", std::to_string(g.nx) + " x " + std::to_string(g.ny));
    }
    for (const double z : g.z) {
      if (!std::isfinite(z) || std::fabs(z) > terrain::kMaxAbsElevationM) {
        bug("value outside the physical range", std::to_string(z));
      }
    }
    for (const auto& w : info.warnings) {
      if (w.rfind(file + ": warning: ", 0) != 0 || w.find('\n') != std::string::npos) {
        bug("malformed warning", w);
      }
    }
  } catch (const InputError& e) {
    const std::string message = e.what();
    if (message.rfind(file + ": error: ", 0) != 0 || message.find('\n') != std::string::npos ||
        message.size() > 4096) {
      bug("malformed error message", message);
    }
  } catch (const std::invalid_argument&) {
    // A malformed region (the harness's, not the file's): nothing to check.
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return 0;  // small rasters only: the reader's logic, not GDAL's speed
  const std::string& file = fuzz_file();
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  auvplan::GeoBox box{0.0, 1.0, 0.0, 1.0};
  if (!own_region(file, box)) box = {0.0, 1.0, 0.0, 1.0};
  read_once(file, box, auvplan::terrain::NodataPolicy::kReject);
  read_once(file, box, auvplan::terrain::NodataPolicy::kFill);
  return 0;
}
