// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/geo.h"
#include "core/schema.h"
#include "optim/algorithm_options.h"
#include "planning/path_options.h"
#include "planning/profile.h"
#include "terrain/bathymetry_source.h"

namespace auvplan::scenario {

// Plain value types of a scenario file (docs/scenario-format.md lists every key, unit, default and
// range). The loader (scenario_loader.h) fills them in and checks every range, so a Scenario it
// returns is valid; code that builds one by hand is responsible for its own values. Each
// section's field table (at the end) states its keys, ranges and meanings once: the loader's
// reader and writer and the docs test walk them.

/// Where the 3D view's camera sits, relative to the centre of the rendered scene.
struct CameraSettings {
  double azimuth_deg = 210.0;   // compass bearing from the scene centre to the camera, clockwise
                                // from north, degrees, in [-360, 360]; 210 = looking north-east
  double elevation_deg = 35.0;  // angle above the horizontal, degrees, in [0, 90]
  double distance = 2.2;  // distance as a multiple of the scene's bounding radius, in (0, 100]
};

/// Colour maps a scenario may name; the renderer implements each of them.
inline const std::vector<std::string>& colormap_names() {
  static const std::vector<std::string> kNames = {"deep", "viridis", "cividis", "haxby", "gray"};
  return kNames;
}

/// Figure settings of a scenario.
struct RenderSettings {
  int width_px = 1600;                 // image width, pixels, in [16, 8192]
  int height_px = 1200;                // image height, pixels, in [16, 8192]
  CameraSettings camera;               // 3D view
  double vertical_exaggeration = 0.0;  // depth scale of the 3D view, in [0, 1000]; 0 = automatic
  std::string colormap = "deep";       // one of colormap_names()
  double contour_interval_m = 0.0;  // depth between contour lines, metres, in [0, 10000]; 0 = auto
  bool show_contours = true;        // draw depth contours in plan views
  std::string featured = "best";    // the path the figures feature: "best" (the best run) or an
                                    // algorithm id of planner.algorithms (its best run)
  bool other_paths = true;          // also draw the other algorithms' best paths, muted
  double width_mm = 0.0;            // print width, millimetres, in [0, 2000]; 0 = width_px as
                                    // given. Set: width_px = width_mm / 25.4 · dpi and text is
                                    // sized in points
  double dpi = 300.0;               // print resolution, dots per inch, in [50, 2400]; also
                                    // written into every PNG (pHYs)
  std::vector<std::string> formats = {"png"};  // figure files: any of png, svg (one each)
};

/// Figure file formats render.formats may name.
inline const std::vector<std::string>& figure_format_names() {
  static const std::vector<std::string> kNames = {"png", "svg"};
  return kNames;
}

/// Optimizer ids a scenario may name, in report order (the optimizer factory's ids).
inline const std::vector<std::string>& optimizer_ids() {
  static const std::vector<std::string> kIds = {"amfa", "fa", "pso", "ga"};
  return kIds;
}

/// OMPL path planners a scenario may name, in report order (run by auvplan_peers; this is the one
/// list, peers::ompl_planner_ids() returns it).
inline const std::vector<std::string>& ompl_planner_ids() {
  static const std::vector<std::string> kIds = {"ompl-rrtconnect", "ompl-rrtstar",
                                                "ompl-informedrrtstar", "ompl-bitstar"};
  return kIds;
}

/// Every id planner.algorithms accepts: optimizer_ids(), then ompl_planner_ids().
inline const std::vector<std::string>& algorithm_ids() {
  static const std::vector<std::string> kIds = [] {
    std::vector<std::string> ids = optimizer_ids();
    ids.insert(ids.end(), ompl_planner_ids().begin(), ompl_planner_ids().end());
    return ids;
  }();
  return kIds;
}

/// Settings of the OMPL peers of a plan (planner.ompl; peers::peer_options() maps them onto
/// peers::PeerPlanOptions). Plain values, so the scenario module needs no peers header.
struct OmplSettings {
  double time_limit_s = 1.0;             // wall-time budget of one OMPL run, seconds, in (0, 1e6]
  std::string match_time_of;             // "" or an optimizer id of algorithms: OMPL run r gets
                                         // the wall time that optimizer's run r took
  std::uint64_t max_states_checked = 0;  // also stop after this many validity checks, in
                                         // [0, 1e12]; 0 = no limit
  bool simplify = false;                 // OMPL's PathSimplifier inside the budget
  double simplify_share = 0.2;           // share of the budget kept for simplifying, in (0, 1)
  double motion_step_m = 0.0;    // motion check spacing, planning-frame metres, >= 0; 0 = a tenth
                                 // of the smaller grid spacing
  double safety_margin_m = 1.0;  // extra clearance demanded of OMPL states, metres, >= 0
  double range_m = 0.0;          // longest edge of RRT-Connect/RRT*/Informed RRT*, planning-frame
                                 // metres, >= 0; 0 = OMPL's default
};

/// Which optimizers and planners to run on the path problem, with what budget.
struct PlannerSettings {
  /// The defaults the options (and the path's operators) start from before the scenario's own
  /// keys (planning/profile.h); recorded so the resolved scenario says what it was built on.
  planning::PlannerProfile profile = planning::PlannerProfile::kPaper;
  std::vector<std::string> algorithms = {"amfa"};  // ids from algorithm_ids(), unique, non-empty
  optim::AlgorithmOptions options;    // population and per-algorithm parameters (paper defaults)
  std::uint64_t evaluations = 60000;  // objective evaluations per run, in [population, 1e10]
  int runs = 1;                       // independent runs per algorithm, in [1, 10000]
  std::uint64_t seed = 1;             // base seed; run r uses derive_seed(seed, r)
  bool use_improve = true;            // apply the excluding/contracting operators to candidates
  OmplSettings ompl;                  // the OMPL planners of algorithms, if any
};

/// A whole scenario: the chart, the seabed, the endpoints and every planner and figure setting.
struct Scenario {
  std::string name;                   // short title; defaults to the file's stem
  std::string description;            // free text, may be empty
  std::filesystem::path source_file;  // the file it was read from (messages, provenance); not
                                      // part of the printed scenario
  GeoBox region;                      // chart region, degrees; across the antimeridian
                                      // lon_max > 180 (as written 170 to -170 becomes 170 to 190)
  terrain::BathymetrySource bathymetry = terrain::Etopo5Source{};  // file paths are absolute
  GeoPoint start;                                                  // inside region, depth_m >= 0
  GeoPoint goal;                                                   // inside region, depth_m >= 0
  double horizontal_compression = 1.0;  // divides x and y of the planning frame; 1 = true metres,
                                        // 111.12 = the paper's (section 5.2); in (0, 1e6]
  Projection projection = Projection::kAzimuthalEquidistant;  // frame.projection; the paper's
                                                              // scenarios say equirectangular
  planning::PathOptions path;  // route points, cost, vehicle limits, operators
  PlannerSettings planner;
  RenderSettings render;
};

// ---- Field tables of the scenario file's sections (core/schema.h), in file order ------------
// Ranges are what a file accepts; the default is the member's initialiser. The options structs of
// optim and planning have their own tables (algorithm_fields(), path_fields(), …); the tables
// below arrange them as the file does.

/// region: the four edges, all required.
const schema::Table<GeoBox>& region_fields();
/// start and goal: longitude, latitude, depth, all required.
const schema::Table<GeoPoint>& point_fields();
/// frame: horizontal_compression.
const schema::Table<Scenario>& frame_fields();
/// path: route_points and cost's samples_per_segment.
const schema::Table<planning::PathOptions>& path_section_fields();
/// cost: the weights and the collision cost (cost_fields() without samples_per_segment).
const schema::Table<planning::CostOptions>& cost_section_fields();
/// planner.ompl.
const schema::Table<OmplSettings>& ompl_fields();
/// planner: algorithms, population, evaluations, runs, seed, use_improve, then amfa.*, fa.*,
/// pso.*, ga.* (optim's tables) and ompl.*.
const schema::Table<PlannerSettings>& planner_fields();
/// render.camera.
const schema::Table<CameraSettings>& camera_fields();
/// render, with camera.* after height_px.
const schema::Table<RenderSettings>& render_fields();

/// One mapping of the scenario file that has a field table: its key path ("planner.amfa") and
/// each field's description with its default (the value of a default-constructed struct).
struct SectionSchema {
  std::string path;
  std::vector<schema::FieldInfo> fields;
  std::vector<schema::Value> defaults;  // one per field
};

/// Every tabled mapping of the file in file order, nested mappings (planner.amfa, render.camera)
/// as sections of their own: what docs/scenario-format.md must list (the docs test checks it).
std::vector<SectionSchema> scenario_schema();

}  // namespace auvplan::scenario
