// SPDX-License-Identifier: MIT
// Colour science: CIELAB anchors, ΔE, and the Machado et al. (2009) colour-vision simulation.
#include <gtest/gtest.h>

#include "render/color_space.h"

namespace auvplan::render {
namespace {

TEST(ColorSpace, LabOfWhiteAndBlack) {
  const auto white = to_lab(colors::kWhite);
  EXPECT_NEAR(white[0], 100.0, 0.05);
  EXPECT_NEAR(white[1], 0.0, 0.05);
  EXPECT_NEAR(white[2], 0.0, 0.05);
  EXPECT_NEAR(to_lab(colors::kBlack)[0], 0.0, 1e-9);
  EXPECT_NEAR(delta_e76(colors::kWhite, colors::kBlack), 100.0, 0.05);
}

TEST(ColorSpace, LabRoundTrips) {
  const Color c = Color::hex(0x56B4E9);
  const Color back = from_lab(to_lab(c));
  EXPECT_NEAR(back.r, c.r, 2e-3);
  EXPECT_NEAR(back.g, c.g, 2e-3);
  EXPECT_NEAR(back.b, c.b, 2e-3);
}

TEST(ColorSpace, GreysLookTheSameToEveryReader) {
  // Each row of Machado's matrices sums to 1, so neutral colours are unchanged.
  for (ColorVision v : {ColorVision::kProtanopia, ColorVision::kDeuteranopia}) {
    for (float g : {0.2f, 0.5f, 0.9f}) {
      EXPECT_LT(delta_e76(simulate_color_vision({g, g, g, 1.0f}, v), {g, g, g, 1.0f}), 0.1);
    }
  }
}

TEST(ColorSpace, RedAndGreenMergeWithoutRedOrGreenCones) {
  const Color red = Color::hex(0xD00000), green = Color::hex(0x00A000);
  const double normal = delta_e76(red, green);
  for (ColorVision v : {ColorVision::kProtanopia, ColorVision::kDeuteranopia}) {
    const double seen = delta_e76(simulate_color_vision(red, v), simulate_color_vision(green, v));
    EXPECT_LT(seen, 0.5 * normal);
  }
}

TEST(ColorSpace, ReproducesTheIssuesPsoAgainstRrtStarPair) {
  // Issue 15: bluish green #009E73 and Set1's #F0027F differ by ΔE ≈ 2 under deuteranopia,
  // while they are far apart to a trichromat and to a protanope.
  const Color pso = Color::hex(0x009E73), rrtstar = Color::hex(0xF0027F);
  EXPECT_GT(delta_e76(pso, rrtstar), 100.0);
  EXPECT_LT(delta_e76(simulate_color_vision(pso, ColorVision::kDeuteranopia),
                      simulate_color_vision(rrtstar, ColorVision::kDeuteranopia)),
            3.0);
  EXPECT_GT(delta_e76(simulate_color_vision(pso, ColorVision::kProtanopia),
                      simulate_color_vision(rrtstar, ColorVision::kProtanopia)),
            30.0);
}

TEST(ColorSpace, SimulationKeepsAlpha) {
  EXPECT_FLOAT_EQ(simulate_color_vision(Color::hex(0x123456, 0.4f), ColorVision::kDeuteranopia).a,
                  0.4f);
  EXPECT_EQ(simulate_color_vision(Color::hex(0x123456), ColorVision::kNormal),
            Color::hex(0x123456));
}

}  // namespace
}  // namespace auvplan::render
