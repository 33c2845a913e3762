// SPDX-License-Identifier: MIT
// The field tables of the scenario file's sections (scenario.h).
#include <utility>
#include <vector>

#include "scenario/scenario.h"
#include "scenario/scenario_loader.h"

namespace auvplan::scenario {
namespace {

using schema::at_least;
using schema::closed;
using schema::flag;
using schema::left_open;
using schema::number;
using schema::open;

constexpr double kMaxDepthM = 11000.0;  // deeper than the Challenger Deep
// Limits that are not physical: they keep a typo (an extra zero or three) from asking for a
// computation that would never finish.
constexpr double kMaxStatesChecked = 1e12;

}  // namespace

const schema::Table<GeoBox>& region_fields() {
  using O = GeoBox;
  static const schema::Table<O> kTable{
      "region",
      {number("lon_min_deg", &O::lon_min_deg, closed(-180, 360), "west edge, degrees east")
           .must_be_given()
           .with_unit("°"),
       number("lon_max_deg", &O::lon_max_deg, closed(-180, 360), "east edge, degrees east")
           .must_be_given()
           .with_unit("°"),
       number("lat_min_deg", &O::lat_min_deg, closed(-90, 90), "south edge, degrees north")
           .must_be_given()
           .with_unit("°"),
       number("lat_max_deg", &O::lat_max_deg, closed(-90, 90), "north edge, degrees north")
           .must_be_given()
           .with_unit("°")}};
  return kTable;
}

const schema::Table<GeoPoint>& point_fields() {
  using O = GeoPoint;
  static const schema::Table<O> kTable{
      "",
      {number("lon_deg", &O::lon_deg, closed(-180, 360), "longitude, degrees east")
           .must_be_given()
           .with_unit("°"),
       number("lat_deg", &O::lat_deg, closed(-90, 90), "latitude, degrees north")
           .must_be_given()
           .with_unit("°"),
       number("depth_m", &O::depth_m, closed(0, kMaxDepthM), "depth below the surface")
           .must_be_given()
           .with_unit("m")}};
  return kTable;
}

const schema::Table<Scenario>& frame_fields() {
  using O = Scenario;
  static const schema::Spellings<Projection> kProjections = {
      {"azimuthal_equidistant", Projection::kAzimuthalEquidistant},
      {"equirectangular", Projection::kEquirectangular}};
  static const schema::Table<O> kTable{
      "frame",
      {number("horizontal_compression", &O::horizontal_compression, left_open(0, 1e6),
              "divides horizontal lengths in the planning frame; 111.12 = the paper's"),
       schema::choice("projection", &O::projection, kProjections,
                      "planning frame: azimuthal_equidistant about the region's centre, or the "
                      "paper's equirectangular")}};
  return kTable;
}

const schema::Table<planning::PathOptions>& path_section_fields() {
  const auto& path = planning::path_fields();
  static const schema::Table<planning::PathOptions> kTable = [&path] {
    auto samples = path.at("cost.samples_per_segment");
    samples.key = "samples_per_segment";
    return schema::Table<planning::PathOptions>{"path", {path.at("route_points"), samples}};
  }();
  return kTable;
}

const schema::Table<planning::CostOptions>& cost_section_fields() {
  static const schema::Table<planning::CostOptions> kTable =
      planning::cost_fields().without({"samples_per_segment"});
  return kTable;
}

const schema::Table<OmplSettings>& ompl_fields() {
  using O = OmplSettings;
  static const schema::Table<O> kTable{
      "ompl",
      {number("time_limit_s", &O::time_limit_s, left_open(0, kMaxOmplSeconds),
              "wall-time budget of each OMPL run")
           .with_unit("s"),
       schema::text("match_time_of", &O::match_time_of,
                    "give OMPL run r the wall time that optimizer's run r took")
           .documented_as("\"\" or an optimizer id listed in algorithms"),
       number("max_states_checked", &O::max_states_checked, closed(0, kMaxStatesChecked),
              "also stop a run after this many validity checks; 0 = no limit"),
       flag("simplify", &O::simplify, "OMPL's path simplifier inside the budget"),
       number("simplify_share", &O::simplify_share, open(0, 1),
              "share of the budget kept for simplifying"),
       number("motion_step_m", &O::motion_step_m, at_least(0),
              "spacing of the motion validator's checks; 0 = a tenth of the grid spacing")
           .with_unit("m"),
       number("safety_margin_m", &O::safety_margin_m, closed(0, kMaxDepthM),
              "clearance OMPL's states need beyond vehicle.min_clearance_m")
           .with_unit("m"),
       number("range_m", &O::range_m, at_least(0),
              "longest edge RRT-Connect, RRT* and Informed RRT* add; 0 = OMPL's default")
           .with_unit("m")}};
  return kTable;
}

const schema::Table<PlannerSettings>& planner_fields() {
  using O = PlannerSettings;
  static const schema::Table<O> kTable = [] {
    const auto& options = optim::algorithm_fields();
    std::vector<schema::Field<O>> fields = {
        // Read first (the loader applies it before every other key of the scenario).
        schema::choice("profile", &O::profile, planning::profile_spellings(),
                       "the defaults every other planner and operator key starts from"),
        schema::list("algorithms", &O::algorithms, algorithm_ids(),
                     "optimizers and planners to run, each at most once"),
        schema::rebase(options.at("population"), &O::options, "population"),
        // The loader reads it by hand: its lower bound is the population.
        number("evaluations", &O::evaluations, closed(2, static_cast<double>(kMaxEvaluations)),
               "objective evaluations per run, the same for every algorithm")
            .documented_as("[population, 1e10]"),
        number("runs", &O::runs, closed(1, kMaxRuns), "independent runs per algorithm"),
        number("seed", &O::seed, schema::kAny, "base seed; run r uses derive_seed(seed, r)"),
        flag("use_improve", &O::use_improve,
             "apply the excluding/contracting operators to every candidate")};
    fields = schema::join(fields,
                          schema::rebase(options.without({"population"}).fields, &O::options, ""));
    fields = schema::join(fields, schema::rebase(ompl_fields().fields, &O::ompl, "ompl."));
    return schema::Table<O>{"planner", std::move(fields)};
  }();
  return kTable;
}

const schema::Table<CameraSettings>& camera_fields() {
  using O = CameraSettings;
  static const schema::Table<O> kTable{
      "camera",
      {number("azimuth_deg", &O::azimuth_deg, closed(-360, 360),
              "compass bearing from the scene centre to the camera")
           .with_unit("°"),
       number("elevation_deg", &O::elevation_deg, closed(0, 90),
              "camera angle above the horizontal")
           .with_unit("°"),
       number("distance", &O::distance, left_open(0, 100),
              "camera distance, multiple of the scene's bounding radius")}};
  return kTable;
}

namespace {
std::vector<std::string> featured_ids() {
  std::vector<std::string> ids = algorithm_ids();
  ids.insert(ids.begin(), "best");
  return ids;
}
}  // namespace

const schema::Table<RenderSettings>& render_fields() {
  using O = RenderSettings;
  static const schema::Table<O> kTable = [] {
    std::vector<schema::Field<O>> fields = {
        number("width_px", &O::width_px, closed(16, 8192), "image width").with_unit("px"),
        number("height_px", &O::height_px, closed(16, 8192), "image height").with_unit("px")};
    fields = schema::join(fields, schema::rebase(camera_fields().fields, &O::camera, "camera."));
    fields = schema::join(
        fields,
        {number("vertical_exaggeration", &O::vertical_exaggeration, closed(0, 1000),
                "depth scale of the 3D view; 0 = automatic"),
         schema::choice("colormap", &O::colormap, colormap_names(), "depth colours"),
         number("contour_interval_m", &O::contour_interval_m, closed(0, 10000),
                "depth between contour lines; 0 = automatic")
             .with_unit("m"),
         flag("show_contours", &O::show_contours, "draw depth contours in plan views"),
         schema::choice("featured", &O::featured, featured_ids(),
                        "the path the figures feature: the best run, or an algorithm's best")
             .documented_as("\"best\" or an algorithm of planner.algorithms"),
         flag("other_paths", &O::other_paths, "also draw the other algorithms' best paths, muted"),
         number("width_mm", &O::width_mm, closed(0, 2000), "print width; 0 = width_px as given")
             .with_unit("mm"),
         number("dpi", &O::dpi, closed(50, 2400), "print resolution, written into PNGs"),
         schema::list("formats", &O::formats, figure_format_names(),
                      "figure files: png, svg (each at most once)")});
    return schema::Table<O>{"render", std::move(fields)};
  }();
  return kTable;
}

namespace {

/// Appends the fields of `table` as sections: plain keys under `path`, "group.key" under
/// "path.group" (one level of nesting, as the file has).
template <typename S>
void add_sections(std::vector<SectionSchema>& out, const std::string& path,
                  const schema::Table<S>& table) {
  const S defaults{};
  auto section_at = [&out](const std::string& p) -> SectionSchema& {
    for (auto& s : out) {
      if (s.path == p) return s;
    }
    return out.emplace_back(SectionSchema{p, {}, {}});
  };
  section_at(path);  // a section of nested mappings only still comes first
  for (const auto& f : table.fields) {
    const auto dot = f.key.find('.');
    SectionSchema& s =
        section_at(dot == std::string::npos ? path : path + "." + f.key.substr(0, dot));
    schema::FieldInfo info = f;
    if (dot != std::string::npos) info.key = f.key.substr(dot + 1);
    s.fields.push_back(std::move(info));
    s.defaults.push_back(f.get(defaults));
  }
}

}  // namespace

std::vector<SectionSchema> scenario_schema() {
  std::vector<SectionSchema> out;
  add_sections(out, "region", region_fields());
  add_sections(out, "bathymetry", terrain::etopo5_fields());     // source: etopo5
  add_sections(out, "bathymetry", terrain::grid_file_fields());  // source: file
  add_sections(out, "bathymetry", terrain::synthetic_fields());  // source: synthetic
  add_sections(out, "start", point_fields());
  add_sections(out, "goal", point_fields());
  add_sections(out, "frame", frame_fields());
  add_sections(out, "path", path_section_fields());
  add_sections(out, "cost", cost_section_fields());
  add_sections(out, "vehicle", planning::vehicle_fields());
  add_sections(out, "operators", planning::operator_fields());
  add_sections(out, "planner", planner_fields());
  add_sections(out, "render", render_fields());
  return out;
}

}  // namespace auvplan::scenario
