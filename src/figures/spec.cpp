// SPDX-License-Identifier: MIT
#include "figures/spec.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <variant>

#include <fmt/format.h>

#include "figures/common.h"

namespace auvplan::figures {
namespace {

constexpr int kBenchWidth = 1200;
constexpr int kBenchHeight = 800;

void check_size(int v, const std::string& figure, const char* name) {
  if (v < 16 || v > 16384) {
    throw std::invalid_argument(
        fmt::format("{}.{} must be in [16, 16384], got {}", figure, name, v));
  }
}

void check_at_least_zero(double v, const std::string& figure, const char* name) {
  if (!(v >= 0.0) || !std::isfinite(v)) {
    throw std::invalid_argument(fmt::format("{}.{} must be >= 0, got {}", figure, name, v));
  }
}

}  // namespace

void FigureFlags::validate() const {
  for (const auto& [v, name] :
       {std::pair{width_px, "width_px"}, std::pair{height_px, "height_px"}}) {
    if (v != 0 && (v < 16 || v > 16384)) {
      throw std::invalid_argument(
          fmt::format("figures.{} must be 0 or in [16, 16384], got {}", name, v));
    }
  }
  if (width_mm != 0.0 && !(width_mm >= 10.0 && width_mm <= 2000.0)) {
    throw std::invalid_argument(
        fmt::format("figures.width_mm must be 0 or in [10, 2000], got {}", width_mm));
  }
  if (dpi != 0.0 && !(dpi >= 50.0 && dpi <= 2400.0)) {
    throw std::invalid_argument(fmt::format("figures.dpi must be 0 or in [50, 2400], got {}", dpi));
  }
  for (const std::string& f : formats) {
    if (f != "png" && f != "svg") {
      throw std::invalid_argument(
          fmt::format("figures.formats: unknown format '{}' (expected png, svg)", f));
    }
  }
}

double print_scale_for(double dpi) { return dpi / 72.0 * 8.0 / 13.0; }

int print_width_px(double width_mm, double dpi) {
  return static_cast<int>(std::lround(width_mm / 25.4 * dpi));
}

namespace {

// Print size from the flags or the settings: the width in pixels from millimetres and dpi, the
// height keeping the settings' aspect ratio, text sized in points.
void apply_print(FigureSpec& s, double width_mm, double dpi, double aspect) {
  s.dpi = dpi;
  if (width_mm <= 0.0) return;
  s.width_px = std::clamp(print_width_px(width_mm, dpi), 16, 16384);
  s.height_px = std::clamp(static_cast<int>(std::lround(s.width_px * aspect)), 16, 16384);
  s.print_scale = print_scale_for(dpi);
}

}  // namespace

FigureSpec FigureSpec::sized(int width, int height) const {
  FigureSpec s = *this;
  s.width_px = width;
  s.height_px = height;
  return s;
}

FigureStyle FigureSpec::scaled_style() const {
  if (print_scale > 0.0) return style.scaled(print_scale);
  return style.scaled(figure_scale(width_px, height_px));
}

void FigureSpec::validate(const std::string& figure) const {
  check_size(width_px, figure, "width_px");
  check_size(height_px, figure, "height_px");
  if (!(camera.elevation_deg >= 0.0 && camera.elevation_deg <= 90.0)) {
    throw std::invalid_argument(
        fmt::format("{}.elevation_deg must be in [0, 90], got {}", figure, camera.elevation_deg));
  }
  if (!std::isfinite(camera.azimuth_deg)) {
    throw std::invalid_argument(
        fmt::format("{}.azimuth_deg must be finite, got {}", figure, camera.azimuth_deg));
  }
  if (!(camera.distance > 0.0) || !std::isfinite(camera.distance)) {
    throw std::invalid_argument(
        fmt::format("{}.distance must be > 0, got {}", figure, camera.distance));
  }
  check_at_least_zero(vertical_exaggeration, figure, "vertical_exaggeration");
  check_at_least_zero(contour_interval_m, figure, "contour_interval_m");
  if (surface_nodes < 2 || surface_nodes > 2048) {
    throw std::invalid_argument(
        fmt::format("{}.surface_nodes must be in [2, 2048], got {}", figure, surface_nodes));
  }
  if (raster_nodes < 2 || raster_nodes > 4096) {
    throw std::invalid_argument(
        fmt::format("{}.raster_nodes must be in [2, 4096], got {}", figure, raster_nodes));
  }
  if (profile_samples < 2) {
    throw std::invalid_argument(
        fmt::format("{}.profile_samples must be >= 2, got {}", figure, profile_samples));
  }
  depth_colormap(colormap);  // throws for an unknown id
}

FigureSpec plan_figure_spec(const scenario::RenderSettings& render,
                            const terrain::BathymetrySource& bathymetry, const FigureFlags& flags) {
  flags.validate();
  FigureSpec s;
  s.width_px = flags.width_px > 0 ? flags.width_px : render.width_px;
  s.height_px = flags.height_px > 0 ? flags.height_px : render.height_px;
  s.camera = {.azimuth_deg = render.camera.azimuth_deg,
              .elevation_deg = render.camera.elevation_deg,
              .distance = render.camera.distance};
  s.vertical_exaggeration = render.vertical_exaggeration;
  s.colormap = render.colormap;
  s.contour_interval_m = render.contour_interval_m;
  s.show_contours = render.show_contours;
  s.credit = bathymetry_credit(bathymetry);
  s.featured = render.featured;
  s.other_paths = render.other_paths;
  s.formats = flags.formats.empty() ? render.formats : flags.formats;
  apply_print(s, flags.width_mm > 0.0 ? flags.width_mm : render.width_mm,
              flags.dpi > 0.0 ? flags.dpi : render.dpi,
              static_cast<double>(render.height_px) / render.width_px);
  return s;
}

FigureSpec bench_figure_spec(const FigureFlags& flags) {
  flags.validate();
  FigureSpec s;
  s.width_px = flags.width_px > 0 ? flags.width_px : kBenchWidth;
  s.height_px = flags.height_px > 0 ? flags.height_px : kBenchHeight;
  if (!flags.formats.empty()) s.formats = flags.formats;
  apply_print(s, flags.width_mm, flags.dpi > 0.0 ? flags.dpi : s.dpi,
              static_cast<double>(s.height_px) / s.width_px);
  return s;
}

std::string bathymetry_credit(const terrain::BathymetrySource& source) {
  if (std::holds_alternative<terrain::Etopo5Source>(source))
    return "Bathymetry: ETOPO5 (NOAA NGDC 1988)";
  if (const auto* g = std::get_if<terrain::GridFileSource>(&source)) {
    return fmt::format("Bathymetry: {}", g->path.filename().string());
  }
  const auto& syn = std::get<terrain::SyntheticSource>(source);
  return fmt::format("Synthetic seabed (seed {})", syn.seed);
}

}  // namespace auvplan::figures
