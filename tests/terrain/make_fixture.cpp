// SPDX-License-Identifier: MIT
// Writes the test fixture tests/data/terrain/paracel_etopo5_cut.asc (+ .prj): the paper's region
// cut by this project's reader from Debian's ETOPO5 on the file's declared axis. See
// tests/data/terrain/README.md.
//   build/tests/terrain/terrain_make_fixture tests/data/terrain/paracel_etopo5_cut.asc
#include <cstdio>
#include <exception>
#include <filesystem>

#include "core/atomic_file.h"
#include "terrain/geo_grid.h"
#include "terrain_fixture.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.asc\n", argv[0]);
    return 2;
  }
  try {
    using namespace auvplan;
    // The fixture keeps the file's own axis (the paper mode's reading); the true grid is checked
    // against the independent reference cut instead.
    const terrain::GeoGrid grid =
        terrain::read_etopo5(terrain::testing::kFixtureRegion, nullptr, terrain::etopo5_path(),
                             terrain::Etopo5Georeferencing::kFileAxis);
    std::filesystem::path out = argv[1];
    const std::string text = terrain::format_esri_ascii(grid);
    write_file_atomically(out, text);
    write_file_atomically(std::filesystem::path(out).replace_extension(".prj"),
                          terrain::geographic_prj());
    std::printf("%s: %d x %d nodes, lon %.9f .. %.9f, lat %.9f .. %.9f\n", out.c_str(), grid.nx,
                grid.ny, grid.lon_deg(0), grid.lon_deg(grid.nx - 1), grid.lat_deg(0),
                grid.lat_deg(grid.ny - 1));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
