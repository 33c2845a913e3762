// SPDX-License-Identifier: MIT
// libFuzzer target for the classic netCDF header parser (terrain/netcdf_classic.h), the part of
// the truncation check that reads untrusted bytes itself: any input must parse or be refused
// without a crash, and a parsed layout must be consistent.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>

#include "terrain/netcdf_classic.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto layout = auvplan::terrain::parse_netcdf_classic_header(std::span(data, size));
  if (!layout) return 0;
  for (const auto& v : layout->variables) {
    if (v.end < v.begin || v.end > layout->required_bytes || v.type_size <= 0 ||
        v.shape.size() != v.dimensions.size()) {
      std::fprintf(stderr, "netcdf_header_fuzz: inconsistent variable '%s'\n", v.name.c_str());
      std::abort();
    }
  }
  return 0;
}
