// SPDX-License-Identifier: MIT
#include "render/color_space.h"

#include <algorithm>
#include <cmath>

namespace auvplan::render {
namespace {

constexpr double kWhiteX = 0.95047, kWhiteY = 1.0, kWhiteZ = 1.08883;
double lab_f(double t) {
  return t > 216.0 / 24389.0 ? std::cbrt(t) : (24389.0 / 27.0 * t + 16.0) / 116.0;
}
double lab_finv(double t) {
  return t * t * t > 216.0 / 24389.0 ? t * t * t : (116.0 * t - 16.0) * 27.0 / 24389.0;
}

using Matrix3 = std::array<std::array<double, 3>, 3>;

// Machado, Oliveira & Fernandes (2009), Table 1, severity 1.0 (linear RGB in, linear RGB out).
constexpr Matrix3 kProtanopia = {{{0.152286, 1.052583, -0.204868},
                                  {0.114503, 0.786281, 0.099216},
                                  {-0.003882, -0.048116, 1.051998}}};
constexpr Matrix3 kDeuteranopia = {{{0.367322, 0.860646, -0.227968},
                                    {0.280085, 0.672501, 0.047413},
                                    {-0.011820, 0.042940, 0.968881}}};

}  // namespace

double srgb_to_linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double linear_to_srgb(double c) {
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

std::array<double, 3> to_lab(Color c) {
  const double r = srgb_to_linear(c.r), g = srgb_to_linear(c.g), b = srgb_to_linear(c.b);
  const double x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / kWhiteX;
  const double y = (0.2126 * r + 0.7152 * g + 0.0722 * b) / kWhiteY;
  const double z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / kWhiteZ;
  return {116.0 * lab_f(y) - 16.0, 500.0 * (lab_f(x) - lab_f(y)), 200.0 * (lab_f(y) - lab_f(z))};
}

Color from_lab(const std::array<double, 3>& lab) {
  const double fy = (lab[0] + 16.0) / 116.0;
  const double x = kWhiteX * lab_finv(fy + lab[1] / 500.0);
  const double y = kWhiteY * lab_finv(fy);
  const double z = kWhiteZ * lab_finv(fy - lab[2] / 200.0);
  const double r = 3.2406 * x - 1.5372 * y - 0.4986 * z;
  const double g = -0.9689 * x + 1.8758 * y + 0.0415 * z;
  const double b = 0.0557 * x - 0.2040 * y + 1.0570 * z;
  auto enc = [](double v) {
    return static_cast<float>(std::clamp(linear_to_srgb(std::clamp(v, 0.0, 1.0)), 0.0, 1.0));
  };
  return {enc(r), enc(g), enc(b), 1.0f};
}

double delta_e76(Color a, Color b) {
  const auto la = to_lab(a), lb = to_lab(b);
  return std::hypot(la[0] - lb[0], la[1] - lb[1], la[2] - lb[2]);
}

Color simulate_color_vision(Color c, ColorVision vision) {
  if (vision == ColorVision::kNormal) return c;
  const Matrix3& m = vision == ColorVision::kProtanopia ? kProtanopia : kDeuteranopia;
  const std::array<double, 3> lin = {srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b)};
  std::array<float, 3> out{};
  for (int i = 0; i < 3; ++i) {
    const double v = m[i][0] * lin[0] + m[i][1] * lin[1] + m[i][2] * lin[2];
    out[i] = static_cast<float>(linear_to_srgb(std::clamp(v, 0.0, 1.0)));
  }
  return {out[0], out[1], out[2], c.a};
}

}  // namespace auvplan::render
