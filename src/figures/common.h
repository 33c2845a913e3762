// SPDX-License-Identifier: MIT
// Pieces every figure shares: the plain inputs the plan figures take (paths in the planning frame,
// endpoints), algorithm colours and names, depth colour maps, degree labels, the size scale.
#pragma once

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
  std::vector<double> dash{};      // its series' dash pattern (theme units); empty = solid
  bool feasible = true;            // passed the final check; false: drawn and labelled as failing
  /// The route points behind a trajectory (start … goal), drawn as markers on the featured path;
  /// empty when `points` is the route itself (vehicle limits off), whose interior vertices are
  /// the route points.
  std::vector<LocalPoint> route{};
};

/// What the terrain, plan-view and profile figures draw besides the terrain.
struct PathFigureData {
  std::string title;              // figure title prefix, e.g. the scenario name
  std::vector<FigurePath> paths;  // the first one is the featured path (drawn last and most
                                  // visible, depth-coded when alone, profiled); the others muted
  LocalPoint start;               // planning frame
  LocalPoint goal;                // planning frame
  double min_clearance_m = 0.0;   // required height above the seabed, metres, >= 0
  std::string featured_note = "best";  // why paths[0] is featured, for its legend entry: "best"
                                       // (the best run) or e.g. "the paper's algorithm"
  std::string start_problem{};  // non-empty: the start is invalid, and why ("inside the seabed")
  std::string goal_problem{};   // the same for the goal
  std::string footer{};         // provenance line at the bottom left (runs, seed, inputs key)
};

/// Points of `path` (planning frame) closer to the seabed than `min_clearance_m` (or below it),
/// sampled every `step` planning-frame metres along it, at most one per `step`: where a failing
/// path collides. Empty for a clear path.
std::vector<LocalPoint> collision_points(const terrain::Terrain& terrain,
                                         const std::vector<LocalPoint>& path,
                                         double min_clearance_m, double step);

/// Colour of an algorithm in every figure, by id ("amfa" … "ompl-bitstar"), from the house
/// style's palette (Palette::of); other ids (ablation labels such as "amfa-literal-step") get
/// the further palette entries by `index` (cycling).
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

/// "111.5°E" / "0.25°W" for a longitude; `step_deg` decides the decimals (as
/// render::format_number).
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

/// The runs of one algorithm of a plan, with its id, display name and the colour the plan
/// figures give it at its position in the request.
struct AlgorithmRuns {
  std::string id;                                             // "amfa"
  std::string label;                                          // algorithm_label(id)
  render::Color color;                                        // algorithm_color(id, index)
  std::vector<const planning::RunPlan*> runs;                 // its runs in `result`, in run order
  std::vector<double> dash{};                                 // its series' dash (theme units)
  render::MarkerShape marker = render::MarkerShape::kCircle;  // its series' marker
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
void chunk_fill_to(const std::vector<double>& x, const std::vector<double>& y, double base,
                   std::size_t chunk, std::vector<double>* out_x, std::vector<double>* out_y);

/// A clearance in metres with one decimal, or as many more (up to four) as it takes for a value
/// below `required_m` not to print as the limit itself (19.993 next to a 20 m rule prints
/// "19.993", never "20.0").
std::string format_clearance(double value_m, double required_m);

/// A "nice" contour interval (1, 2, 2.5 or 5 × 10^k metres) giving about `target_lines` lines over
/// [lo, hi] metres; 0 when the range is empty.
double nice_contour_interval(double lo, double hi, int target_lines);

}  // namespace auvplan::figures
