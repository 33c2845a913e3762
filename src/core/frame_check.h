// SPDX-License-Identifier: MIT
// Whether a region fits one planning frame: its worst scale error against the warning and the
// refusal limits (docs/planning.md, "The planning frame").
#pragma once

#include <string>

#include "core/geo.h"

namespace auvplan {

/// The verdict on a frame.
struct FrameCheck {
  ScaleError error;     // LocalFrame::scale_error()
  std::string warning;  // non-empty above kScaleErrorWarn: "the azimuthal_equidistant planning
                        // frame's scale error reaches 0.61 % at (…) …"
  std::string refusal;  // non-empty above kScaleErrorLimit: "too large for one planning frame:
                        // …; split the region into smaller ones …"
};

/// Checks `frame` (samples its scale error once).
FrameCheck check_frame(const LocalFrame& frame);

}  // namespace auvplan
