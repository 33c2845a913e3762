// SPDX-License-Identifier: MIT
#include "core/frame_check.h"

#include <fmt/format.h>

#include "core/geo_format.h"

namespace auvplan {

FrameCheck check_frame(const LocalFrame& frame) {
  FrameCheck c;
  c.error = frame.scale_error();
  const std::string what = fmt::format("the {} planning frame's scale error reaches {:.2f} % at {}",
                                       to_string(frame.projection()), 100.0 * c.error.worst,
                                       format_position(c.error.lon_deg, c.error.lat_deg));
  if (c.error.worst > kScaleErrorLimit) {
    c.refusal = fmt::format(
        "too large for one planning frame: {}, above the {:g} % limit; split the region into "
        "smaller ones and plan each leg on its own",
        what, 100.0 * kScaleErrorLimit);
  } else if (c.error.worst > kScaleErrorWarn) {
    c.warning = fmt::format(
        "{} (above {:g} %): lengths the planner compares are off by up to that much; reported "
        "lengths are geodesic",
        what, 100.0 * kScaleErrorWarn);
  }
  return c;
}

}  // namespace auvplan
