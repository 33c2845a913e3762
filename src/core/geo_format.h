// SPDX-License-Identifier: MIT
// Positions as people read them: 175.0000°W and 15.0000°S, never −175°E or −15°N.
#pragma once

#include <string>

#include "core/geo.h"

namespace auvplan {

/// Longitude with `decimals` fixed decimals and a hemisphere letter, normalised to (−180, 180]:
/// format_lon(-175.0, 2) = "175.00°W", format_lon(185.0, 1) = "175.0°W"; 0 and 180 (as rounded)
/// have no letter ("0.0°", "180.0°").
std::string format_lon(double lon_deg, int decimals);
/// Latitude with `decimals` fixed decimals and N or S: format_lat(-15.0, 1) = "15.0°S"; "0.0°"
/// on the equator.
std::string format_lat(double lat_deg, int decimals);
/// The shortest form that keeps a value written with up to 6 decimals exactly (trailing zeros
/// trimmed): format_lon_short(-157.35) = "157.35°W", format_lat_short(20.0) = "20°N".
std::string format_lon_short(double lon_deg);
std::string format_lat_short(double lat_deg);
/// "(157.3500°W, 21.0000°N)": a position at 4 decimals (11 m).
std::string format_position(double lon_deg, double lat_deg);
/// "170°E to 170°W, 20°S to 10°S": a box with format_lon_short/format_lat_short.
std::string format_box(const GeoBox& box);

/// A region's depth range in words, land named as land: "seabed 53 to 3069 m deep", or "seabed
/// down to 3069 m deep, land up to 255 m above sea level" when the shoalest depth is negative
/// (metres, whole metres shown).
std::string format_depth_range(double shoalest_m, double deepest_m);

}  // namespace auvplan
