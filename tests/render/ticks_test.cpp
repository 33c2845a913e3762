// SPDX-License-Identifier: MIT
#include <cmath>

#include <gtest/gtest.h>

#include "render/colormap.h"
#include "render/ticks.h"

namespace auvplan::render {
namespace {

TEST(Ticks, NiceStepIsOneTwoFive) {
  EXPECT_DOUBLE_EQ(nice_step(1.0), 1.0);
  EXPECT_DOUBLE_EQ(nice_step(1.3), 2.0);
  EXPECT_DOUBLE_EQ(nice_step(2.0), 2.0);
  EXPECT_DOUBLE_EQ(nice_step(3.1), 5.0);
  EXPECT_DOUBLE_EQ(nice_step(7.0), 10.0);
  EXPECT_DOUBLE_EQ(nice_step(0.031), 0.05);
  EXPECT_THROW(nice_step(0.0), std::invalid_argument);
}

TEST(Ticks, LinearTicksAreMultiplesOfTheStepInsideTheRange) {
  const std::vector<Tick> t = linear_ticks(0.0, 60000.0, 6);
  ASSERT_GE(t.size(), 4U);
  const double step = t[1].value - t[0].value;
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(std::remainder(t[i].value, step), 0.0, 1e-9 * step);
    EXPECT_GE(t[i].value, 0.0);
    EXPECT_LE(t[i].value, 60000.0);
  }
  EXPECT_EQ(t.front().label, "0");
  EXPECT_EQ(linear_ticks(-1.0, 1.0, 5).front().label, "\u22121.0");
}

TEST(Ticks, NiceBoundsCoverTheData) {
  const auto [lo, hi] = nice_bounds(53.0, 3069.0, 6);
  EXPECT_LE(lo, 53.0);
  EXPECT_GE(hi, 3069.0);
  EXPECT_DOUBLE_EQ(lo, 0.0);
}

TEST(Ticks, LogMajorsSitAtPowersOfTen) {
  const std::vector<Tick> t = log_ticks(1e-3, 1e3, 10);
  int majors = 0;
  for (const Tick& k : t) {
    if (!k.major) continue;
    ++majors;
    const double e = std::log10(k.value);
    EXPECT_NEAR(e, std::round(e), 1e-12) << k.value;
    EXPECT_EQ(k.label, format_power_of_ten(static_cast<int>(std::round(e))));
  }
  EXPECT_EQ(majors, 7);
  EXPECT_EQ(format_power_of_ten(-3), "10\u207B\u00B3");
}

TEST(Ticks, ManyDecadesAreStrided) {
  int labelled = 0;
  for (const Tick& k : log_ticks(1e-300, 1e5, 8)) labelled += k.label.empty() ? 0 : 1;
  EXPECT_LE(labelled, 8);
  EXPECT_GE(labelled, 4);
}

TEST(Ticks, ThinningKeepsARegularStrideWithoutOverlap) {
  std::vector<std::pair<double, double>> ext;
  for (int i = 0; i < 10; ++i) ext.emplace_back(i * 30.0, i * 30.0 + 45.0);  // each overlaps next
  const std::vector<std::size_t> kept = thin_labels(ext, 5.0);
  ASSERT_GE(kept.size(), 2U);
  for (std::size_t k = 1; k < kept.size(); ++k) {
    EXPECT_EQ(kept[k] - kept[k - 1], kept[1] - kept[0]);
    EXPECT_GE(ext[kept[k]].first - ext[kept[k - 1]].second, 5.0);
  }
}

TEST(Ticks, NumbersUseTheMinusSignAndStepDecimals) {
  EXPECT_EQ(format_number(-250.0, 50.0), "\u2212250");
  EXPECT_EQ(format_number(0.25, 0.05), "0.25");
  EXPECT_EQ(format_number(1e-17, 0.1), "0");
  EXPECT_EQ(format_number(2.5e6, 5e5), "2.5\u00D710\u2076");
}

TEST(Colormap, EmbeddedMapsLoadWithTheirEnds) {
  const Colormap& deep = Colormap::named("deep");
  EXPECT_EQ(deep.size(), 256U);
  EXPECT_NEAR(deep.at(0.0).r, 0.9928, 1e-3);  // light yellow, shallow
  EXPECT_LT(deep.at(1.0).r, 0.3f);
  EXPECT_EQ(Colormap::named("deep_r").at(0.0), deep.at(1.0));
  EXPECT_EQ(Colormap::named("okabe_ito").kind(), Colormap::Kind::kCategorical);
  EXPECT_EQ(Colormap::named("okabe_ito").category(5), Color::hex(0x0072B2));
  for (const std::string& name : Colormap::names())
    EXPECT_GE(Colormap::named(name).size(), 8U) << name;
}

TEST(Colormap, UnknownNameListsTheKnownOnes) {
  try {
    Colormap::named("jet");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown colormap 'jet' (expected one of: deep, topo"),
              std::string::npos);
  }
}

TEST(Colormap, DivergingIsSymmetricInLightness) {
  const Colormap& d = Colormap::named("diverging");
  const Color lo = d.at(0.0), mid = d.at(0.5), hi = d.at(1.0);
  EXPECT_GT(mid.r + mid.g + mid.b, lo.r + lo.g + lo.b);
  EXPECT_GT(mid.r + mid.g + mid.b, hi.r + hi.g + hi.b);
  EXPECT_GT(lo.b, lo.r);
  EXPECT_GT(hi.r, hi.b);
}

TEST(Colormap, HingedMapsBreakAtTheHinge) {
  const Colormap& topo = Colormap::named("topo");
  const Color below = topo.map_hinged(-1e-9, -3000, 0, 100), last_sea = topo.entries()[127];
  EXPECT_NEAR(below.r, last_sea.r, 1e-5);
  EXPECT_NEAR(below.b, last_sea.b, 1e-5);
  EXPECT_EQ(topo.map_hinged(0.0, -3000, 0, 100), topo.entries()[128]);
  EXPECT_EQ(topo.map_hinged(-3000, -3000, 0, 100), topo.entries()[0]);
}

}  // namespace
}  // namespace auvplan::render
