// SPDX-License-Identifier: MIT
// Colour science on render::Color: sRGB transfer, CIELAB (D65), colour difference and simulated
// colour-vision deficiency. Used to build perceptual colour maps and to check that the figures'
// series stay apart for colour-blind readers (tests/figures/style_test.cpp).
#pragma once

#include <array>

#include "render/types.h"

namespace auvplan::render {

/// An sRGB channel value in [0, 1] to linear light (IEC 61966-2-1 transfer function).
double srgb_to_linear(double c);
/// A linear-light channel value in [0, 1] to sRGB (inverse of srgb_to_linear()).
double linear_to_srgb(double c);

/// CIELAB coordinates {L*, a*, b*} of a colour (sRGB, D65 white; alpha ignored).
std::array<double, 3> to_lab(Color c);
/// The sRGB colour of CIELAB coordinates {L*, a*, b*}, clipped to the gamut; opaque.
Color from_lab(const std::array<double, 3>& lab);

/// CIE 1976 colour difference ΔE*ab: the Euclidean distance of two colours in CIELAB. About 2.3 is
/// a just-noticeable difference; alpha is ignored.
double delta_e76(Color a, Color b);

/// A kind of colour vision.
enum class ColorVision {
  kNormal,        // trichromat: colours unchanged
  kProtanopia,    // no long-wavelength (red) cones
  kDeuteranopia,  // no medium-wavelength (green) cones
};

/// How `c` looks to a reader with colour vision `vision`: the matrices of Machado, Oliveira &
/// Fernandes (2009), "A physiologically-based model for simulation of color vision deficiency",
/// IEEE TVCG 15(6), at severity 1.0, applied in linear RGB and clipped to [0, 1]. Alpha is kept.
Color simulate_color_vision(Color c, ColorVision vision);

}  // namespace auvplan::render
