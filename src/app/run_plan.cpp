// SPDX-License-Identifier: MIT
#include "app/run_plan.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <system_error>

#include "core/error.h"
#include "core/sha256.h"
#include "core/text.h"
#include "core/version.h"
#include "peers/peer_ids.h"
#include "scenario/scenario_loader.h"
#include "scenario/scenario_request.h"

namespace auvplan::app {
namespace {

namespace fs = std::filesystem;

// The overrides obey the ranges the loader applies to the same keys, so the resolved scenario
// recorded in result.json always loads again.
void apply(const PlanOverrides& o, scenario::PlannerSettings& planner) {
  if (o.algorithms) planner.algorithms = *o.algorithms;
  if (o.ompl) planner.ompl = *o.ompl;
  if (o.ompl_time_limit_s) {
    if (!(*o.ompl_time_limit_s > 0.0 && *o.ompl_time_limit_s <= scenario::kMaxOmplSeconds)) {
      throw UsageError(fmt::format(
          "--ompl-time: expected a number in (0, {}] (planner.ompl.time_limit_s), got {}",
          scenario::kMaxOmplSeconds, *o.ompl_time_limit_s));
    }
    planner.ompl.time_limit_s = *o.ompl_time_limit_s;
  }
  if (o.ompl_simplify) planner.ompl.simplify = true;
  if (o.ompl_match_time_of) planner.ompl.match_time_of = *o.ompl_match_time_of;
  if (o.runs) {
    if (*o.runs < 1 || *o.runs > scenario::kMaxRuns) {
      throw UsageError(fmt::format("--runs: expected an integer in [1, {}] (planner.runs), got {}",
                                   scenario::kMaxRuns, *o.runs));
    }
    planner.runs = *o.runs;
  }
  if (o.seed) planner.seed = *o.seed;
  if (o.evaluations) {
    if (*o.evaluations < static_cast<std::uint64_t>(planner.options.population)) {
      throw UsageError(fmt::format("--evaluations: expected at least the population ({}), got {}",
                                   planner.options.population, *o.evaluations));
    }
    if (*o.evaluations > static_cast<std::uint64_t>(scenario::kMaxEvaluations)) {
      throw UsageError(fmt::format(
          "--evaluations: expected an integer in [{}, {}] (planner.evaluations), got {}",
          planner.options.population, scenario::kMaxEvaluations, *o.evaluations));
    }
    planner.evaluations = *o.evaluations;
  }
}

}  // namespace

PlanJob prepare_plan(const fs::path& scenario_file, const PlanOverrides& overrides,
                     unsigned threads) {
  PlanJob job;
  job.scenario_file = scenario_file.string();
  job.scenario = scenario::load_scenario(scenario_file, {.profile = overrides.profile});
  scenario::Scenario& sc = job.scenario;
  apply(overrides, sc.planner);
  // Whatever the overrides did, the scenario result.json records must pass `auvplan check`.
  try {
    (void)scenario::parse_scenario(scenario::to_yaml(sc), "(scenario with the options applied)",
                                   scenario_file.parent_path());
  } catch (const InputError& e) {
    throw UsageError(fmt::format("the options make a scenario that does not load: {}", e.what()));
  }
  job.peer_options = peers::peer_options(sc.planner);
  job.request = scenario::plan_request(sc, threads);
  try {
    peers::validate_peer_request(job.request, job.peer_options);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: error: {}", job.scenario_file, e.what()));
  }

  results::PlanProvenance& p = job.provenance;
  p.scenario_name = sc.name;
  p.scenario_file = job.scenario_file;
  p.scenario_sha256 = sha256_file(scenario_file);
  p.scenario_yaml = scenario::to_yaml(sc);
  p.tool_version = std::string(version());
  p.git_commit = std::string(git_commit());
  job.inputs = {.kind = "plan",
                .source_file = job.scenario_file,
                .source_sha256 = p.scenario_sha256,
                .settings = p.scenario_yaml,
                .tool_version = p.tool_version,
                .git_commit = p.git_commit};
  return job;
}

PlanJob single_run_job(const PlanJob& job, const std::string& algorithm, int run) {
  const auto& ids = job.request.algorithms;
  if (std::find(ids.begin(), ids.end(), algorithm) == ids.end()) {
    throw std::invalid_argument(
        fmt::format("single_run_job: '{}' is not an algorithm of the job", algorithm));
  }
  if (run < 0) throw std::invalid_argument(fmt::format("single_run_job: run {} < 0", run));
  if (!job.peer_options.match_time_of.empty() && peers::is_peer_planner(algorithm)) {
    throw std::invalid_argument(fmt::format(
        "single_run_job: {} matches the wall time of {}, which does not run in a single run",
        algorithm, job.peer_options.match_time_of));
  }
  PlanJob one = job;
  one.request.algorithms = {algorithm};
  one.request.runs = 1;
  one.request.first_run = run;
  one.request.threads = 1;
  // Matching times concerns OMPL runs only; an optimizer's run is the same without it.
  one.peer_options.match_time_of.clear();
  one.inputs.settings += fmt::format("single run {} {}\n", algorithm, run);
  return one;
}

std::string seabed_fingerprint(const terrain::Terrain& terrain) {
  const terrain::ElevationGrid& g = terrain.grid();
  Sha256 h;
  h.update(fmt::format("grid {} {} {:a} {:a} {:a} {:a}\n", g.nx, g.ny, g.x0, g.y0, g.dx, g.dy));
  h.update(
      std::string_view(reinterpret_cast<const char*>(g.z.data()), g.z.size() * sizeof(double)));
  return h.hex_digest();
}

void bind_seabed(PlanJob& job, const terrain::Terrain& terrain) {
  job.inputs.settings =
      job.provenance.scenario_yaml + "seabed cells sha256 " + seabed_fingerprint(terrain) + "\n";
}

terrain::Terrain load_plan_terrain(const PlanJob& job, terrain::GridInfo* info) {
  return load_scenario_terrain(job.scenario, info);
}

terrain::Terrain load_scenario_terrain(const scenario::Scenario& sc, terrain::GridInfo* info) {
  return terrain::load_terrain(sc.bathymetry, scenario::planning_frame(sc), info);
}

std::string describe_run(const planning::RunPlan& r) {
  return fmt::format("{} run {}: {}, cost {:.6g}, {:.3f} km, min clearance {:.1f} m, {:.2f} s",
                     r.algorithm, r.run, planning::to_string(r.status), r.cost.total, r.length_km,
                     r.check.min_clearance_m, r.seconds);
}

results::PlanRecord run_plan(const PlanJob& job, const terrain::Terrain& terrain,
                             const ProgressOptions& progress_options) {
  const std::size_t total =
      job.request.algorithms.size() * static_cast<std::size_t>(job.request.runs);
  Progress progress("plan " + excerpt(job.scenario.name), total, progress_options);
  results::PlanRecord record;
  record.provenance = job.provenance;
  record.request = job.request;
  record.ompl = job.scenario.planner.ompl;
  record.result =
      peers::plan_with_peers(terrain, job.request, job.peer_options,
                             [&progress](const planning::RunPlan& r, std::size_t, std::size_t) {
                               progress.advance(describe_run(r));
                             })
          .result;
  progress.finish(planning::to_string(record.result.status));
  return record;
}

figures::FigureSpec plan_figure_spec(const PlanJob& job, const figures::FigureFlags& flags) {
  return figures::plan_figure_spec(job.scenario.render, job.scenario.bathymetry, flags);
}

std::vector<std::string> write_plan_outputs(const fs::path& dir, const results::PlanRecord& record,
                                            const terrain::Terrain& terrain,
                                            const figures::FigureSpec& spec, bool figures,
                                            const figures::FigureWriteOptions& figure_options,
                                            render::Renderer* renderer) {
  results::write_plan_results(dir, record);
  if (!figures) return {};
  return figures::write_plan_figures(dir, record, terrain, spec, figure_options, renderer);
}

}  // namespace auvplan::app
