// SPDX-License-Identifier: MIT
// Pieces every figure shares: the algorithm palette, depth colour maps, degree labels, the type-size
// scale, and the plain inputs the plan figures take (paths in the planning frame, endpoints).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/geo.h"
#include "planning/planner.h"
#include "render/canvas.h"
#include "render/colormap.h"
#include "terrain/terrain.h"

namespace auvplan::figures {

/// One path to draw in the plan figures.
struct FigurePath {
  std::string label;               // legend text ("AMFA"); empty = no legend entry
  render::Color color;             // line / tube colour
  std::vector<LocalPoint> points;  // start, route points, goal in the planning frame, >= 2; or
                                   // the trajectory's samples when `route` is given
  /// The route points behind a trajectory (start … goal), drawn as markers on the primary path;
  /// empty when `points` is the route itself (vehicle limits off), whose interior vertices are
  /// the route points.
  std::vector<LocalPoint> route{};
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

/// The route-point marker of the primary path in the plan view and the profile.
render::MarkerStyle route_marker_style(render::Color color, double scale);

/// Colour of an algorithm in every figure, by optimizer id ("amfa", "fa", "pso", "ga"); other ids
/// (ablation labels such as "amfa-literal-step") get the 11 further palette entries by `index`
/// (cycling). The four base colours (Okabe–Ito vermillion, blue, bluish green, reddish purple)
/// stay apart for common colour-vision deficiencies and against the "deep" depth map.
render::Color algorithm_color(std::string_view id, std::size_t index);

/// Display name of an algorithm id or experiment label, as the report's tables print it
/// (report::algorithm_display_name): "AMFA", "Basic FA", "PSO", "GA", "OMPL RRT*"; other labels
/// ("amfa-literal-step") as written.
std::string algorithm_label(std::string_view id);

/// The depth colour map of a scenario's `render.colormap` id, oriented so that index 0 is the
/// shallow end: render::Colormap::named(depth_colormap_render_id(id)). Throws
/// std::invalid_argument naming the known ids for an unknown id.
render::Colormap depth_colormap(std::string_view id);
/// The render module's id of depth_colormap(id) ("deep", "viridis_r", "haxby_r", "gray_r" …),
/// for its colour bars. Throws std::invalid_argument for an unknown id.
std::string depth_colormap_render_id(std::string_view id);

/// "111.5°E" / "0.25°W" for a longitude; `step_deg` decides the decimals (as render::format_number).
std::string format_longitude(double lon_deg, double step_deg);
/// "16.5°N" / "3°S" for a latitude.
std::string format_latitude(double lat_deg, double step_deg);

/// Font and stroke scale of a figure `width` × `height` px: 1 at 1000 × 750, growing with the
/// square root of the area, so text keeps its share of the image at any size; at least 0.8.
double figure_scale(int width_px, int height_px);

/// The seabed a map figure draws: the one surface model resampled over the terrain's region
/// rectangle on the largest grid with max(nx, ny) = `max_nodes` (terrain::sample_size), and the
/// region's one depth range (terrain::region_depth_range), whatever the raster's size.
struct SeabedRaster {
  terrain::ElevationGrid grid;  // elevations (up positive), planning-frame metres
  double shoalest_m = 0.0;      // smallest depth (negative above the sea surface), metres
  double deepest_m = 0.0;       // largest depth, metres
};
SeabedRaster resample_seabed(const terrain::Terrain& terrain, int max_nodes);

/// Throws std::invalid_argument "FIGURE: path 'LABEL' has N points, needs >= 2" for the first path
/// of `paths` with fewer than two points.
void require_drawable_paths(const std::vector<FigurePath>& paths, const std::string& figure);

/// Draws a figure's title (18·scale px) and an optional subtitle (13·scale px, grey), each
/// wrapped at spaces onto further lines when wider than the canvas, left-aligned at the top of
/// `canvas`; returns the y below them where the content may start.
double draw_header(render::Canvas& canvas, const std::string& title, const std::string& subtitle,
                   double scale);

/// One entry of a legend row: a line swatch, a marker, a filled box, a colour ramp, or a line
/// with a marker.
struct LegendItem {
  std::string label;                             // text beside the swatch
  std::optional<render::LineStyle> line{};       // drawn as a short horizontal line
  std::optional<render::MarkerStyle> marker{};   // drawn centred on the swatch
  std::optional<render::Color> fill{};           // a filled box (areas such as the seabed)
  std::shared_ptr<const render::Image> gradient{};  // a colour ramp, left to right (a line
                                                    // coloured by value)
};

/// Draws `items` left to right from `at` (top-left of the first row), wrapping onto further
/// rows so no row is wider than `max_width` px; text 13·scale px. Legends outside the data
/// area never hide data, which an in-plot legend box can. With `draw` false only measures.
/// Returns the box the rows cover (zero height for no items).
render::Rect draw_legend_row(render::Canvas& canvas, render::Vec2 at, double max_width,
                             const std::vector<LegendItem>& items, double scale, bool draw = true);

/// The legend of the plan figures: one line per labelled path in its colour (the primary first,
/// marked "(best)" when there are several), then the start (black) and goal (red) discs.
std::vector<LegendItem> path_legend_items(const PathFigureData& data, double scale);

/// The runs of one algorithm of a plan, with its id, display name and the colour the plan
/// figures give it at its position in the request.
struct AlgorithmRuns {
  std::string id;                              // "amfa"
  std::string label;                           // algorithm_label(id)
  render::Color color;                         // algorithm_color(id, index)
  std::vector<const planning::RunPlan*> runs;  // its runs in `result`, in run order
};

/// The runs of `result` grouped by the algorithms in `algorithms` (request order).
std::vector<AlgorithmRuns> runs_by_algorithm(const std::vector<std::string>& algorithms,
                                             const planning::PlanResult& result);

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

}  // namespace auvplan::figures
