// SPDX-License-Identifier: MIT
// Pieces every figure shares: the algorithm palette, depth colour maps, degree labels, the type-size
// scale, and the plain inputs the plan figures take (paths in the planning frame, endpoints).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/geo.h"
#include "render/canvas.h"
#include "render/colormap.h"

namespace auvplan::report {

/// One path to draw in the plan figures.
struct FigurePath {
  std::string label;               // legend text ("AMFA"); empty = no legend entry
  render::Color color;             // line / tube colour
  std::vector<LocalPoint> points;  // start, route points, goal in the planning frame, >= 2
};

/// What the terrain, plan-view and profile figures draw besides the terrain.
struct PathFigureData {
  std::string title;               // figure title prefix, e.g. the scenario name
  std::vector<FigurePath> paths;   // the first one is the primary path (depth-coded, profiled)
  LocalPoint start;                // planning frame
  LocalPoint goal;                 // planning frame
  double min_clearance_m = 0.0;    // required height above the seabed, metres, >= 0
  std::string credit;              // data credit line ("Bathymetry: ETOPO5, NOAA NGDC 1988")
};

/// Colour of an algorithm in every figure, by optimizer id ("amfa", "fa", "pso", "ga"); other ids
/// (ablation labels such as "amfa-literal-step") get the 11 further palette entries by `index`
/// (cycling). The four base colours (Okabe–Ito vermillion, blue, bluish green, reddish purple)
/// stay apart for common colour-vision deficiencies and against the "deep" depth map.
render::Color algorithm_color(std::string_view id, std::size_t index);

/// Display name of an algorithm id or experiment label: "AMFA", "Basic FA", "PSO", "GA"; other
/// labels ("amfa-literal-step") as written, the way the benchmark tables print them.
std::string algorithm_label(std::string_view id);

/// The depth colour map of a scenario's `render.colormap` id, oriented so that index 0 is the
/// shallow end. "deep", "viridis" and "cividis" come from the render module, "gray" is built
/// here (light shallow, dark deep), and "haxby" (the render module has no Haxby table) is
/// approximated by Crameri's "batlow", a perceptual map of the same blue–green–yellow–red kind
/// (deep blue, shallow pink). Throws std::invalid_argument naming the known ids for an unknown id.
render::Colormap depth_colormap(std::string_view id);
/// The render module's id of depth_colormap(id) ("deep", "viridis_r", …) for its colour bars, or
/// an empty string when the map is built here ("gray").
std::string depth_colormap_render_id(std::string_view id);

/// A colour bar of any colour map (the render module's draw_color_bar needs a named one): the
/// gradient fills `bar` (vertical when taller than wide, low value at the top when `low_first`,
/// else at the bottom; horizontal: low at the left), ticks and labels on the right or below,
/// `label` beside or above. Returns the box covered by the bar and its text.
render::Rect draw_gradient_bar(render::Canvas& canvas, const render::Rect& bar,
                               const render::Colormap& map, double lo, double hi,
                               const std::string& label, bool low_first, double scale);

/// "111.5°E" / "0.25°W" for a longitude; `step_deg` decides the decimals (as render::format_number).
std::string format_longitude(double lon_deg, double step_deg);
/// "16.5°N" / "3°S" for a latitude.
std::string format_latitude(double lat_deg, double step_deg);

/// Font and stroke scale of a figure `width` × `height` px: 1 at 1000 × 750, growing with the
/// square root of the area, so text keeps its share of the image at any size; at least 0.8.
double figure_scale(int width_px, int height_px);

/// The largest n × m resampling grid of a w × h rectangle with max(n, m) = `max_nodes`, keeping
/// the aspect ratio (each side >= 2). Precondition: w, h > 0, max_nodes >= 2.
std::pair<int, int> grid_size_for(double width, double height, int max_nodes);

/// Draws a figure's title (bold-looking 17·scale px) and an optional subtitle (13·scale px, grey)
/// left-aligned at the top of `canvas`; returns the y below them where the content may start.
double draw_header(render::Canvas& canvas, const std::string& title, const std::string& subtitle,
                   double scale);

/// Chart series arrays of a band between `lower` and `upper` over `x`, cut into pieces of
/// `chunk` points separated by NaN (each piece repeats the previous one's last point, so they
/// join without a gap). The render module fills a polygon through a stencil fan plus its bounding
/// box, which for one long band costs about the whole plot area; short pieces cost their own.
void chunk_band(const std::vector<double>& x, const std::vector<double>& lower,
                const std::vector<double>& upper, std::size_t chunk, std::vector<double>* out_x,
                std::vector<double>* out_lower, std::vector<double>* out_upper);

/// Polygon arrays (NaN-separated pieces, as chunk_band) filling between the curve (x, y) and the
/// horizontal line y = base, for a PolygonSeries.
void chunk_fill_to(const std::vector<double>& x, const std::vector<double>& y, double base, std::size_t chunk,
                   std::vector<double>* out_x, std::vector<double>* out_y);

/// A "nice" contour interval (1, 2, 2.5 or 5 × 10^k metres) giving about `target_lines` lines over
/// [lo, hi] metres; 0 when the range is empty.
double nice_contour_interval(double lo, double hi, int target_lines);

}  // namespace auvplan::report
