// SPDX-License-Identifier: MIT
// The palette's series stay apart for colour-blind readers (issue 15). Every pair of the series
// looks a plan can show must differ, under normal vision and under simulated protanopia and
// deuteranopia (Machado, Oliveira & Fernandes 2009, severity 1.0, in linear RGB), by a CIE76
// colour difference ΔE*ab of at least kMinPairDeltaE — or else by dash pattern or marker shape.
// No path colour may come near the start marker's black.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <fmt/format.h>

#include "figures/style.h"
#include "render/color_space.h"
#include "scenario/scenario.h"

namespace auvplan::figures {
namespace {

using render::ColorVision;

// ΔE*ab (CIE76) two line colours must keep to be told apart without help from dash or marker.
// 2.3 is a just-noticeable difference of flat patches; thin lines on a busy map need several
// times that, and 10 is the usual floor for categorical palettes.
constexpr double kMinPairDeltaE = 10.0;
// ΔE*ab from the start marker's colour below which a path would read as the marker's black.
constexpr double kMinDeltaEFromStart = 25.0;

constexpr ColorVision kVisions[] = {ColorVision::kNormal, ColorVision::kProtanopia,
                                    ColorVision::kDeuteranopia};

const char* vision_name(ColorVision v) {
  switch (v) {
    case ColorVision::kNormal:
      return "normal vision";
    case ColorVision::kProtanopia:
      return "protanopia";
    case ColorVision::kDeuteranopia:
      return "deuteranopia";
  }
  return "?";
}

double seen_delta_e(render::Color a, render::Color b, ColorVision v) {
  return render::delta_e76(render::simulate_color_vision(a, v),
                           render::simulate_color_vision(b, v));
}

TEST(Palette, CoversEveryAlgorithmAPlanCanShow) {
  const std::vector<std::string> expected = {
      "amfa",        "fa", "pso", "ga", "ompl-rrtconnect", "ompl-rrtstar", "ompl-informedrrtstar",
      "ompl-bitstar"};
  EXPECT_EQ(scenario::algorithm_ids(), expected);
  // Each id has a look of its own (not an "extra" that depends on the position in a list).
  const Palette& p = default_style().palette;
  for (const std::string& id : scenario::algorithm_ids()) {
    EXPECT_EQ(p.look(id, 0).color, p.look(id, 5).color) << id;
  }
}

// The pairs of `ids` in `palette` that a reader with vision `v` may confuse: closer than
// kMinPairDeltaE with the same dash and marker, as "a and b (ΔE 1.6, deuteranopia)". `min_seen`
// gets the smallest ΔE of any pair under any vision.
std::vector<std::string> confusable_pairs(const Palette& palette,
                                          const std::vector<std::string>& ids, double& min_seen) {
  std::vector<std::string> out;
  min_seen = 1e9;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    for (std::size_t j = i + 1; j < ids.size(); ++j) {
      const SeriesLook a = palette.look(ids[i], i), b = palette.look(ids[j], j);
      const bool other_line = a.dash != b.dash || a.marker != b.marker;
      for (ColorVision v : kVisions) {
        const double de = seen_delta_e(a.color, b.color, v);
        min_seen = std::min(min_seen, de);
        if (de < kMinPairDeltaE && !other_line) {
          out.push_back(
              fmt::format("{} and {} (ΔE {:.1f}, {})", ids[i], ids[j], de, vision_name(v)));
        }
      }
    }
  }
  return out;
}

TEST(Palette, EveryPairOfSeriesIsDistinguishableForColourBlindReaders) {
  double min_seen = 0.0;
  EXPECT_EQ(confusable_pairs(default_style().palette, scenario::algorithm_ids(), min_seen),
            std::vector<std::string>{});
  // Today colour alone keeps every pair apart (minimum ΔE 13.9, AMFA against BIT* under
  // protanopia); dashes and markers are a second cue, not a crutch.
  EXPECT_GE(min_seen, kMinPairDeltaE);
  RecordProperty("min_pair_delta_e", fmt::format("{:.1f}", min_seen));
}

TEST(Palette, TheCheckCatchesTheIssuesConfusablePair) {
  // Issue 15's old palette: PSO #009E73 and RRT* #F0027F, ΔE ≈ 2 under deuteranopia. With the
  // same dash and marker the check must name them; a dash of its own for RRT* clears them.
  Palette p;
  p.ompl_rrtstar = {render::Color::hex(0xF0027F), p.pso.dash, p.pso.marker};
  double min_seen = 0.0;
  const std::vector<std::string> bad = confusable_pairs(p, {"pso", "ompl-rrtstar"}, min_seen);
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_EQ(bad[0], "pso and ompl-rrtstar (ΔE 1.6, deuteranopia)");
  p.ompl_rrtstar.dash = {12.0, 3.0};
  EXPECT_TRUE(confusable_pairs(p, {"pso", "ompl-rrtstar"}, min_seen).empty());
}

TEST(Palette, EverySeriesHasItsOwnDashAndMarkerPair) {
  // Colour is not the only cue: in a grey-scale print the dash and marker still tell series apart.
  const Palette& p = default_style().palette;
  const std::vector<std::string>& ids = scenario::algorithm_ids();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    for (std::size_t j = i + 1; j < ids.size(); ++j) {
      const SeriesLook a = p.look(ids[i], i), b = p.look(ids[j], j);
      EXPECT_TRUE(a.dash != b.dash || a.marker != b.marker) << ids[i] << " and " << ids[j];
    }
  }
}

TEST(Palette, NoPathColourIsNearTheStartMarkersBlack) {
  const FigureStyle& style = default_style();
  for (std::size_t i = 0; i < scenario::algorithm_ids().size(); ++i) {
    const std::string& id = scenario::algorithm_ids()[i];
    for (ColorVision v : kVisions) {
      const double de = seen_delta_e(style.palette.look(id, i).color, style.endpoint.start, v);
      EXPECT_GE(de, kMinDeltaEFromStart) << id << " under " << vision_name(v);
    }
  }
}

}  // namespace
}  // namespace auvplan::figures
