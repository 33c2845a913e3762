// SPDX-License-Identifier: MIT
// What every figure of one result is drawn with, resolved once from the scenario's render settings
// and the command line's flags: size, camera, exaggeration, colour map, contours, the data credit
// and the theme. Figure code reads a FigureSpec and never the scenario.
#pragma once

#include <string>
#include <vector>

#include "figures/style.h"
#include "scenario/scenario.h"
#include "terrain/bathymetry_source.h"

namespace auvplan::figures {

/// Flags of `plan`, `bench`, `render` and `report` that change how figures are drawn; unset
/// fields keep the scenario's (or the benchmark figures') values.
struct FigureFlags {
  int width_px = 0;   // image width, pixels, 0 or [16, 16384]; 0 = the scenario's render.width_px
                      // for plans, 1200 for benchmark figures
  int height_px = 0;  // image height, pixels, as width_px (benchmark default 800)
  double width_mm = 0.0;  // print width, millimetres, 0 or [10, 2000]; 0 = the scenario's
  double dpi = 0.0;       // print resolution, 0 or [50, 2400]; 0 = the scenario's (300)
  std::vector<std::string> formats{};  // figure files (png, svg); empty = the scenario's
  /// Throws std::invalid_argument naming the field ("figures.width_px must be …").
  void validate() const;
};

/// The 3D view's camera (scenario render.camera).
struct CameraSpec {
  double azimuth_deg = 210.0;   // compass bearing from the scene centre to the camera, clockwise
                                // from north; 210 = from the SSW looking NNE
  double elevation_deg = 35.0;  // above the horizontal, [0, 90] (90 is drawn at 89.5)
  double distance = 2.2;        // zoom, > 0: 2.2 frames the whole box with its labels
};

/// How the figures of one result are drawn. A plan's figures share it; each figure's canvas size
/// comes from sized().
struct FigureSpec {
  int width_px = 1600;  // canvas size, pixels, each in [16, 16384]
  int height_px = 1200;
  CameraSpec camera{};
  double vertical_exaggeration = 0.0;  // 3D depth scale relative to true horizontal metres,
                                       // >= 0; 0 = automatic (the box ~30 % as deep as wide)
  std::string colormap = "deep";       // depth_colormap() id
  double contour_interval_m = 0.0;     // depth between contour lines, metres, >= 0; 0 = automatic
  bool show_contours = true;           // draw (and in plan views label) depth contours
  std::string credit{};                // data credit line; empty = none
  // Sampling of the drawn data, independent of the scenario.
  int surface_nodes = 512;        // largest side of the 3D view's resampled surface, [2, 2048]
  int raster_nodes = 512;         // largest side of the plan view's depth raster, [2, 4096]
  int profile_samples = 1200;     // samples along the profiled path, >= 2 (about one per pixel)
  bool hillshade = true;          // plan view: shade depth colours by a light from the north-west
  std::string featured = "best";  // the featured path: "best" or an algorithm id (its best run)
  bool other_paths = true;        // draw the other algorithms' best paths, muted
  double dpi = 300.0;             // resolution written into the PNGs (pHYs), dots per inch
  double print_scale = 0.0;       // > 0: the theme's lengths are multiplied by this (print:
                                  // text sized in points, see print_scale_for()); 0 = by
                                  // figure_scale() of the canvas
  std::vector<std::string> formats{"png"};  // files per figure: "png", "svg"
  std::string inputs_key{};  // the report's inputs key of the result (results::ResultInputs),
                             // shown in the figures' provenance footer; empty = none
  FigureStyle style{};       // the theme (at scale 1; figures scale it to their canvas)

  /// This spec with another canvas size.
  FigureSpec sized(int width, int height) const;
  /// The theme scaled to this canvas (figure_scale()).
  FigureStyle scaled_style() const;
  /// Throws std::invalid_argument naming the figure and field ("terrain3d.distance must be > 0,
  /// got 0"); `figure` prefixes the field names.
  void validate(const std::string& figure) const;
};

/// The theme scale of a print figure at `dpi`: body text (13 units) at 8 pt, so the smallest
/// text (11 units) is 6.8 pt — journals ask for at least 6 pt at print size.
double print_scale_for(double dpi);

/// Width in pixels of a figure `width_mm` wide at `dpi`.
int print_width_px(double width_mm, double dpi);

/// The spec of a plan's figures: the scenario's render settings with `flags` applied, and the
/// credit of its bathymetry source. Throws std::invalid_argument for bad flags.
FigureSpec plan_figure_spec(const scenario::RenderSettings& render,
                            const terrain::BathymetrySource& bathymetry,
                            const FigureFlags& flags = {});

/// The spec of benchmark figures: 1200 × 800 unless `flags` say otherwise. Throws
/// std::invalid_argument for bad flags.
FigureSpec bench_figure_spec(const FigureFlags& flags = {});

/// A data credit line for a bathymetry source ("Bathymetry: ETOPO5 (NOAA NGDC 1988)").
std::string bathymetry_credit(const terrain::BathymetrySource& source);

}  // namespace auvplan::figures
