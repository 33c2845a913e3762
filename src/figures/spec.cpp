// SPDX-License-Identifier: MIT
#include "figures/spec.h"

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
}

FigureSpec FigureSpec::sized(int width, int height) const {
  FigureSpec s = *this;
  s.width_px = width;
  s.height_px = height;
  return s;
}

FigureStyle FigureSpec::scaled_style() const {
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
  return s;
}

FigureSpec bench_figure_spec(const FigureFlags& flags) {
  flags.validate();
  FigureSpec s;
  s.width_px = flags.width_px > 0 ? flags.width_px : kBenchWidth;
  s.height_px = flags.height_px > 0 ? flags.height_px : kBenchHeight;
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
