// SPDX-License-Identifier: MIT
// The plan pipeline, written once for `auvplan plan` and the report: a scenario file and its
// overrides become a validated PlanJob (nothing written), the job runs over its seabed into a
// PlanRecord, and the record becomes a result folder with its figures.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/progress.h"
#include "figures/writers.h"
#include "peers/peer_planner.h"
#include "planning/planner.h"
#include "render/renderer.h"
#include "results/plan_results.h"
#include "results/result_inputs.h"
#include "scenario/scenario.h"
#include "terrain/load_terrain.h"
#include "terrain/terrain.h"

namespace auvplan::app {

/// What the command line (or the paper report) changes in a scenario's planner settings before it
/// runs; unset fields keep the scenario's. The resolved scenario recorded in result.json holds what
/// ran.
struct PlanOverrides {
  std::optional<planning::PlannerProfile> profile{};     // read the file as if planner.profile
                                                         // said so (its keys still win)
  std::optional<std::vector<std::string>> algorithms{};  // planner.algorithms
  std::optional<scenario::OmplSettings> ompl{};          // the whole planner.ompl section
  std::optional<double> ompl_time_limit_s{};             // planner.ompl.time_limit_s
  std::optional<std::string> ompl_match_time_of{};       // planner.ompl.match_time_of
  bool ompl_simplify = false;                            // true sets planner.ompl.simplify
  std::optional<int> runs{};                             // planner.runs
  std::optional<std::uint64_t> seed{};                   // planner.seed
  std::optional<std::uint64_t> evaluations{};            // planner.evaluations, >= population
};

/// A plan ready to run: the scenario with its overrides, the request it makes, and what the
/// result folder records about where it came from.
struct PlanJob {
  std::string scenario_file;            // as the user gave it
  scenario::Scenario scenario;          // overrides applied
  planning::PlanRequest request;        // scenario::plan_request(scenario, threads)
  peers::PeerPlanOptions peer_options;  // how OMPL planners among request.algorithms run
  results::PlanProvenance provenance;   // name, file, SHA-256, resolved YAML, version, commit
  results::ResultInputs inputs;         // the reuse key of a folder made from this job: the
                                        // resolved scenario, and once bind_seabed() ran the
                                        // seabed's cells
};

/// Loads `scenario_file`, applies `overrides` and validates the whole request; reads the scenario
/// file only and writes nothing. Throws InputError for a bad scenario or an invalid OMPL request,
/// UsageError for overrides out of range ("--evaluations: expected at least the population …").
PlanJob prepare_plan(const std::filesystem::path& scenario_file, const PlanOverrides& overrides,
                     unsigned threads);

/// `job` narrowed to one run: run `run` (>= 0) of `algorithm` (one of job.request.algorithms)
/// alone — request.algorithms = {algorithm}, runs = 1, first_run = run, threads = 1 — with the
/// reuse key naming the run. It plans exactly what that run plans as part of the whole job (run r
/// is seeded derive_seed(seed, r) either way), which is what a sweep's jobs rely on. Throws
/// std::invalid_argument for an algorithm not in the job, a negative run, or an OMPL planner when
/// planner.ompl.match_time_of is set (its budget would be another algorithm's run time).
PlanJob single_run_job(const PlanJob& job, const std::string& algorithm, int run);

/// SHA-256 (lowercase hex) of a seabed's grid: its size, placement and every cell value as read.
/// Two seabeds with equal fingerprints give the same plans.
std::string seabed_fingerprint(const terrain::Terrain& terrain);

/// Keys job.inputs on the cells `terrain` holds (seabed_fingerprint()), not on the bathymetry
/// file's name, size or time: a report then reuses a folder only for the same seabed (a VRT whose
/// tile changed, or a file rewritten in place, is planned again).
void bind_seabed(PlanJob& job, const terrain::Terrain& terrain);

/// The seabed of `job` (terrain::load_terrain in scenario::planning_frame); reader notes and
/// warnings go to `info` when given.
terrain::Terrain load_plan_terrain(const PlanJob& job, terrain::GridInfo* info = nullptr);

/// The seabed a scenario plans over (what load_plan_terrain() reads for a job of it), for figures
/// of saved results.
terrain::Terrain load_scenario_terrain(const scenario::Scenario& scenario,
                                       terrain::GridInfo* info = nullptr);

/// One line for a finished run: "amfa run 0: feasible, cost 155.2, 155.231 km, min clearance
/// 31.2 m, 0.20 s".
std::string describe_run(const planning::RunPlan& run);

/// Runs every algorithm of `job` over `terrain`, showing one Progress step per run (labelled
/// "plan NAME", detail describe_run()). Deterministic for any thread count (timings aside).
results::PlanRecord run_plan(const PlanJob& job, const terrain::Terrain& terrain,
                             const ProgressOptions& progress = {});

/// How the figures of `job` are drawn: its scenario's render settings and bathymetry credit with
/// `flags` applied (figures::plan_figure_spec). Throws std::invalid_argument for bad flags.
figures::FigureSpec plan_figure_spec(const PlanJob& job, const figures::FigureFlags& flags = {});

/// Writes the result folder of `record` (results::write_plan_results) and, unless `figures` is
/// false, its figures as `spec` says (figures::write_plan_figures with `figure_options`, through
/// `renderer` when given). Returns the figure files written.
std::vector<std::string> write_plan_outputs(const std::filesystem::path& dir,
                                            const results::PlanRecord& record,
                                            const terrain::Terrain& terrain,
                                            const figures::FigureSpec& spec, bool figures,
                                            const figures::FigureWriteOptions& figure_options = {},
                                            render::Renderer* renderer = nullptr);

}  // namespace auvplan::app
