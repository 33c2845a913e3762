// SPDX-License-Identifier: MIT
#include "core/geo_format.h"

#include <fmt/format.h>

#include <cmath>

namespace auvplan {
namespace {

// The text of |value| at `decimals` (or trimmed of trailing zeros), and whether it rounds to 0.
std::string magnitude(double value, int decimals, bool trim, bool* is_zero) {
  std::string s = fmt::format("{:.{}f}", std::fabs(value), decimals);
  if (trim && s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  *is_zero = s.find_first_not_of("0.") == std::string::npos;
  return s;
}

std::string lon_text(double lon_deg, int decimals, bool trim) {
  const double lon = normalized_lon(lon_deg);
  bool zero = false;
  const std::string m = magnitude(lon, decimals, trim, &zero);
  const bool antimeridian = std::stod(m) == 180.0;
  // fmt rather than operator+: GCC 12 warns falsely (-Wrestrict) on short literal appends.
  return fmt::format("{}°{}", m, zero || antimeridian ? "" : (lon < 0.0 ? "W" : "E"));
}

std::string lat_text(double lat_deg, int decimals, bool trim) {
  bool zero = false;
  const std::string m = magnitude(lat_deg, decimals, trim, &zero);
  return fmt::format("{}°{}", m, zero ? "" : (lat_deg < 0.0 ? "S" : "N"));
}

}  // namespace

std::string format_lon(double lon_deg, int decimals) { return lon_text(lon_deg, decimals, false); }
std::string format_lat(double lat_deg, int decimals) { return lat_text(lat_deg, decimals, false); }
std::string format_lon_short(double lon_deg) { return lon_text(lon_deg, 6, true); }
std::string format_lat_short(double lat_deg) { return lat_text(lat_deg, 6, true); }

std::string format_position(double lon_deg, double lat_deg) {
  return fmt::format("({}, {})", format_lon(lon_deg, 4), format_lat(lat_deg, 4));
}

std::string format_box(const GeoBox& box) {
  return fmt::format("{} to {}, {} to {}", format_lon_short(box.lon_min_deg),
                     format_lon_short(box.lon_max_deg), format_lat_short(box.lat_min_deg),
                     format_lat_short(box.lat_max_deg));
}

std::string format_depth_range(double shoalest_m, double deepest_m) {
  if (shoalest_m >= 0.0)
    return fmt::format("seabed {:.0f} to {:.0f} m deep", shoalest_m, deepest_m);
  return fmt::format("seabed down to {:.0f} m deep, land up to {:.0f} m above sea level", deepest_m,
                     -shoalest_m);
}

}  // namespace auvplan
