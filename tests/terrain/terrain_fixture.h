// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>

#include "core/geo.h"

namespace auvplan::terrain::testing {

/// Region of the shipped ETOPO5 cut: the independent reference cut's box (lon 110.5–113.5°E,
/// lat 15.5–17.5°N), which holds the paper's region (111–113°E, 15.5–17.5°N).
inline constexpr GeoBox kFixtureRegion{110.5, 113.5, 15.5, 17.5};

inline std::filesystem::path data_dir() {
  return std::filesystem::path(AUVPLAN_SOURCE_DIR) / "tests" / "data" / "terrain";
}

}  // namespace auvplan::terrain::testing
