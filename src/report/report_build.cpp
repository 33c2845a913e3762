// SPDX-License-Identifier: MIT
#include "report/report_build.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/version.h"
#include "optim/benchmark_functions.h"
#include "optim/experiment.h"
#include "optim/optimizer.h"
#include "peers/peer_planner.h"
#include "planning/planner.h"
#include "render/renderer.h"
#include "report/bench_results.h"
#include "report/figure_writers.h"
#include "report/page_html.h"
#include "report/page_markdown.h"
#include "report/plan_hash.h"
#include "report/plan_results.h"
#include "report/report_inputs.h"
#include "scenario/scenario_loader.h"
#include "scenario/scenario_request.h"
#include "terrain/load_terrain.h"

namespace auvplan::report {
namespace {

namespace fs = std::filesystem;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// One scenario to plan, fully resolved and validated.
struct PlanJob {
  std::string folder;
  std::string title;
  int paper_figure = 0;  // 17 or 18 for the paper's experiments
  std::string file;      // the scenario file as given
  scenario::Scenario scenario;
  planning::PlanRequest request;
  peers::PeerPlanOptions peer_options;  // how OMPL planners among request.algorithms run
  PlanProvenance provenance;
  ResultInputs inputs;
};

// One benchmark experiment (the paper's tables or the ablation).
struct BenchJob {
  std::string folder;
  BenchData data;
  std::vector<std::string> pagmo;  // pagmo2 columns appended after ours (the peers cross-check)
  ResultInputs inputs;
  bool figures = true;  // write Figures 5–16 (only the paper's tables have them)
};

// The benchmark experiments of the paper report (folder name = kind).
enum class BenchKind { kTables, kAblation, kPagmo };

// The paper's protocol (section 5.1): six functions, both range sets, D = 30, population 40,
// 60,000 evaluations, seed 1, as `auvplan bench` runs it by default. kTables runs the four
// algorithms, kAblation the AMFA variants, kPagmo our PSO and GA beside pagmo2's `pagmo` ids.
BenchJob make_bench_job(BenchKind kind, int runs, unsigned threads,
                        const std::vector<std::string>& pagmo = {}) {
  const bool ablation = kind == BenchKind::kAblation;
  const std::string folder =
      kind == BenchKind::kTables ? "bench" : (ablation ? "ablation" : "peers-bench");
  constexpr std::size_t kDimension = 30;
  constexpr std::uint64_t kEvaluations = 60000;
  constexpr std::uint64_t kSeed = 1;
  BenchJob job;
  job.folder = folder;
  job.figures = kind == BenchKind::kTables;
  BenchData& d = job.data;
  d.dimension = kDimension;
  d.shifted = false;
  d.ablation = ablation;
  const optim::AlgorithmOptions base;  // population 40 and the paper's parameters
  if (ablation) {
    d.spec.algorithms = optim::amfa_ablation_variants(base);
  } else if (kind == BenchKind::kPagmo) {
    for (const char* id : {"pso", "ga"}) d.spec.algorithms.push_back({id, id, base});
    job.pagmo = pagmo;
  } else {
    for (const auto& id : optim::optimizer_ids()) d.spec.algorithms.push_back({id, id, base});
  }
  for (const auto range : {optim::RangeSet::kSmall, optim::RangeSet::kWide}) {
    for (const auto fn : optim::all_test_functions()) {
      auto problem = std::make_shared<optim::BenchmarkFunction>(
          optim::BenchmarkFunction::paper(fn, range, kDimension, false, kSeed));
      d.cases.push_back({fn, range, optim::paper_range(fn, range), problem->shift()});
      d.spec.problems.push_back(
          {fmt::format("{}/{}", optim::test_function_id(fn), optim::range_set_id(range)),
           std::move(problem)});
    }
  }
  d.spec.runs = runs;
  d.spec.seed = kSeed;
  d.spec.settings = {.max_evaluations = kEvaluations, .use_improve = false};
  d.spec.checkpoints = optim::trace_checkpoints(kEvaluations);
  d.spec.keep_best_points = false;
  d.spec.threads = threads;

  // Everything that changes a result; the algorithm options are the tool's defaults, which the
  // tool version and commit pin down.
  std::string settings =
      fmt::format("dimension={} population={} evaluations={} runs={} seed={} shifted=0\n",
                  kDimension, base.population, kEvaluations, runs, kSeed);
  for (const auto& a : d.spec.algorithms)
    settings += fmt::format("algorithm {} = {}\n", a.label, a.id);
  for (const auto& id : job.pagmo) settings += fmt::format("pagmo {}\n", id);
  for (const auto& p : d.spec.problems) settings += fmt::format("problem {}\n", p.key);
  job.inputs = {.kind = folder,
                .source_file = {},
                .source_sha256 = {},
                .settings = settings,
                .tool_version = std::string(version()),
                .git_commit = std::string(git_commit())};
  return job;
}

// A bathymetry file is identified by path, size and modification time: hashing a GEBCO grid of
// several gigabytes for every report would cost more than the planning.
std::string bathymetry_identity(const terrain::BathymetrySource& source) {
  const auto* g = std::get_if<terrain::GridFileSource>(&source);
  if (g == nullptr) return {};
  std::error_code ec;
  const auto size = fs::file_size(g->path, ec);
  const auto mtime = fs::last_write_time(g->path, ec);
  return fmt::format("bathymetry file {} size {} mtime {}\n", g->path.string(), ec ? 0 : size,
                     ec ? 0 : mtime.time_since_epoch().count());
}

// `paper`: the settings of the paper's experiments replace the scenario's algorithms and OMPL
// settings; nullptr keeps the scenario's.
PlanJob make_plan_job(const fs::path& file, const std::string& title, int paper_figure,
                      const PaperReportSettings* paper, int runs, unsigned threads) {
  PlanJob job;
  job.file = file.string();
  job.scenario = scenario::load_scenario(file);
  auto& sc = job.scenario;
  if (paper != nullptr) {
    sc.planner.algorithms = paper->plan_algorithms;
    sc.planner.ompl = paper->plan_ompl;
  }
  if (runs > 0) sc.planner.runs = runs;
  job.folder = scenario_folder_name(sc.name);
  job.title = title.empty() ? sc.name : title;
  job.paper_figure = paper_figure;

  job.request = scenario::plan_request(sc, threads);
  job.peer_options = peers::peer_options(sc.planner);
  try {
    peers::validate_peer_request(job.request, job.peer_options);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: error: {}", job.file, e.what()));
  }

  auto& p = job.provenance;
  p.scenario_name = sc.name;
  p.scenario_file = job.file;
  p.scenario_sha256 = sha256_file(file);
  p.scenario_yaml = scenario::to_yaml(sc);
  p.tool_version = std::string(version());
  p.git_commit = std::string(git_commit());

  job.inputs = {.kind = "plan",
                .source_file = job.file,
                .source_sha256 = p.scenario_sha256,
                .settings = p.scenario_yaml + bathymetry_identity(sc.bathymetry),
                .tool_version = p.tool_version,
                .git_commit = p.git_commit};
  return job;
}

std::vector<std::string> bench_result_files() {
  return {"runs.csv", "traces.csv", "tables.csv", "summary.json"};
}

// Figures of `names` missing from `dir`.
std::vector<std::string> missing_figures(const fs::path& dir,
                                         const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const auto& n : names) {
    std::error_code ec;
    if (!fs::is_regular_file(dir / (n + ".png"), ec)) out.push_back(n);
  }
  return out;
}

// Every figure of a plan folder in the report, the timing figure included (a report is a review
// of one machine's run; the golden comparison uses `auvplan plan`'s deterministic four).
std::vector<std::string> expected_plan_figures(const PlanRecord& record) {
  if (record.result.runs.empty())
    return {"terrain3d", "plan_view"};  // no runs: there is no path to profile or converge
  std::vector<std::string> names = plan_figure_names();
  names.insert(names.end(), timing_figure_names().begin(), timing_figure_names().end());
  return names;
}

std::string with_folder(const std::string& folder, const std::string& name) {
  return folder + "/" + name;
}

class Builder {
 public:
  explicit Builder(const ReportOptions& options) : o_(options) {}

  ReportOutcome run() {
    const auto t0 = std::chrono::steady_clock::now();
    prepare();  // reads and validates every input; writes nothing
    std::error_code ec;
    fs::create_directories(o_.output_dir, ec);
    if (ec)
      throw std::runtime_error(fmt::format("{}: cannot create the report folder: {}",
                                           o_.output_dir.string(), ec.message()));

    for (auto& job : bench_jobs_) run_bench(job);
    for (auto& job : plan_jobs_) run_plan(job);

    ReportOutcome& out = outcome_;
    out.model = gather();
    write_page("index.html", render_html_page(out.model));
    write_page("report.md", render_markdown_summary(out.model));
    out.seconds = seconds_since(t0);
    return std::move(out);
  }

 private:
  void log(const std::string& line) {
    if (o_.progress.style == ProgressStyle::kSilent || o_.progress.out == nullptr) return;
    std::fputs((line + "\n").c_str(), o_.progress.out);
    std::fflush(o_.progress.out);
  }

  void prepare() {
    if (fs::exists(o_.output_dir) && !fs::is_directory(o_.output_dir)) {
      throw InputError(fmt::format("{}: error: the output path exists and is not a folder",
                                   o_.output_dir.string()));
    }
    if (o_.paper) {
      const auto& ps = o_.paper_settings;
      const int bench_runs = o_.runs > 0 ? o_.runs : ps.bench_runs;
      const int ablation_runs = o_.runs > 0 ? o_.runs : ps.ablation_runs;
      const int pagmo_runs = o_.runs > 0 ? o_.runs : ps.pagmo_runs;
      bench_jobs_.push_back(make_bench_job(BenchKind::kTables, bench_runs, o_.threads));
      bench_jobs_.push_back(make_bench_job(BenchKind::kAblation, ablation_runs, o_.threads));
      if (!ps.pagmo_algorithms.empty()) {
        bench_jobs_.push_back(
            make_bench_job(BenchKind::kPagmo, pagmo_runs, o_.threads, ps.pagmo_algorithms));
      }
      const int plan_runs = o_.runs > 0 ? o_.runs : ps.plan_runs;
      const std::pair<const char*, const char*> experiments[] = {
          {"paper-exp1.yaml", "Experiment 1"}, {"paper-exp2.yaml", "Experiment 2"}};
      int figure = 17;
      for (const auto& [file, title] : experiments) {
        plan_jobs_.push_back(make_plan_job(o_.paper_scenario_dir / file,
                                           fmt::format("{} (paper Figure {})", title, figure),
                                           figure, &ps, plan_runs, o_.threads));
        ++figure;
      }
    }
    for (const auto& file : o_.scenarios) {
      plan_jobs_.push_back(make_plan_job(file, "", 0, nullptr, o_.runs, o_.threads));
    }
    std::map<std::string, std::string> seen = {{"index.html", "the page"},
                                               {"report.md", "the summary"}};
    for (const auto& b : bench_jobs_) seen[b.folder] = "the benchmark";
    for (const auto& j : plan_jobs_) {
      const auto [it, fresh] = seen.emplace(j.folder, j.file);
      if (!fresh) {
        throw InputError(
            fmt::format("{}: error: name: '{}' gives the report folder '{}', already used by {}",
                        j.file, j.scenario.name, j.folder, it->second));
      }
    }
  }

  render::Renderer& renderer() {
    if (!renderer_) renderer_.emplace();
    return *renderer_;
  }

  ProgressOptions progress_options() const { return o_.progress; }

  void run_bench(BenchJob& job) {
    const auto t0 = std::chrono::steady_clock::now();
    const fs::path dir = o_.output_dir / job.folder;
    ReportStep step{.kind = job.inputs.kind, .folder = job.folder};
    const std::string blocker =
        o_.force ? "--force" : reuse_blocker(dir, job.inputs, bench_result_files());
    if (blocker.empty()) {
      step.reused = true;
      step.reason = "inputs unchanged";
      log(fmt::format("{}: reusing {} (inputs unchanged)", job.inputs.kind, dir.string()));
    } else {
      step.reason = blocker;
      log(fmt::format("{}: running into {} ({})", job.inputs.kind, dir.string(), blocker));
      remove_result_inputs(dir);
      const std::size_t total = job.data.spec.algorithms.size() * job.data.spec.problems.size() *
                                static_cast<std::size_t>(job.data.spec.runs);
      Progress progress(job.inputs.kind, total, progress_options());
      job.data.records = optim::run_experiment(
          job.data.spec, [&](const optim::RunRecord& r, std::size_t, std::size_t) {
            progress.advance(fmt::format("{} {}", job.data.spec.algorithms[r.algorithm].label,
                                         job.data.spec.problems[r.problem].key));
          });
      progress.finish(fmt::format("{} runs", total));
      if (!job.pagmo.empty()) {
        log(fmt::format("{}: pagmo2 {}", job.inputs.kind, fmt::join(job.pagmo, ", ")));
        append_pagmo_columns(job.data, job.pagmo,
                             job.data.spec.algorithms.front().options.population);
      }
      for (const auto& f : write_bench_outputs(dir, job.data))
        outcome_.written.push_back(with_folder(job.folder, f));
    }
    if (job.figures) {
      // Without new results only missing figures are drawn; new results redraw them all.
      const auto missing =
          blocker.empty() ? missing_figures(dir, bench_figure_names()) : bench_figure_names();
      if (!missing.empty()) {
        Progress progress(fmt::format("figures {}", job.folder), 0, progress_options());
        log(fmt::format("figures {}: rendering {}", job.folder, missing.size()));
        FigureWriteOptions fo;
        if (missing.size() != bench_figure_names().size()) fo.only = missing;
        const auto names = write_bench_figures(dir, fo, &renderer());
        for (const auto& n : names) outcome_.written.push_back(with_folder(job.folder, n));
        step.figures_written = static_cast<int>(names.size());
        progress.finish(fmt::format("{} figures", names.size()));
      }
    }
    if (!blocker.empty()) {
      write_result_inputs(dir, job.inputs);
      outcome_.written.push_back(with_folder(job.folder, kInputsFileName));
    }
    step.seconds = seconds_since(t0);
    outcome_.steps.push_back(step);
  }

  void run_plan(PlanJob& job) {
    const auto t0 = std::chrono::steady_clock::now();
    const fs::path dir = o_.output_dir / job.folder;
    ReportStep step{.kind = "plan", .folder = job.folder};
    const std::string blocker =
        o_.force ? "--force" : reuse_blocker(dir, job.inputs, {"result.json"});
    std::optional<PlanRecord> record;
    if (blocker.empty()) {
      try {
        record = load_plan_results(dir);
      } catch (const InputError& e) {
        log(fmt::format("plan {}: cannot reuse {}: {}", job.scenario.name, dir.string(), e.what()));
      }
    }
    std::optional<terrain::Terrain> terrain;
    auto load_seabed = [&] {
      if (!terrain)
        terrain.emplace(terrain::load_terrain(job.scenario.bathymetry, job.scenario.region,
                                              job.scenario.horizontal_compression));
      return std::cref(*terrain);
    };
    if (record) {
      step.reused = true;
      step.reason = "inputs unchanged";
      log(fmt::format("plan {}: reusing {} (inputs unchanged)", job.scenario.name, dir.string()));
    } else {
      step.reason = blocker.empty() ? "unreadable results" : blocker;
      log(fmt::format("plan {}: planning into {} ({})", job.scenario.name, dir.string(),
                      step.reason));
      remove_result_inputs(dir);
      const auto& seabed = load_seabed().get();
      const std::size_t total =
          job.request.algorithms.size() * static_cast<std::size_t>(job.request.runs);
      Progress progress(fmt::format("plan {}", job.scenario.name), total, progress_options());
      PlanRecord fresh;
      fresh.provenance = job.provenance;
      fresh.request = job.request;
      fresh.ompl = job.scenario.planner.ompl;
      fresh.result = peers::plan_with_peers(
                         seabed, job.request, job.peer_options,
                         [&](const planning::RunPlan& r, std::size_t, std::size_t) {
                           progress.advance(fmt::format("{} run {}: {}, cost {}", r.algorithm,
                                                        r.run, planning::to_string(r.status),
                                                        format_cost_short(r.cost.total)));
                         })
                         .result;
      progress.finish(
          fmt::format("{}: {}", planning::to_string(fresh.result.status), fresh.result.message));
      write_plan_results(dir, fresh);
      for (const auto& f : {"result.json", "summary.csv", "metrics.csv", "metrics.md", "path.csv",
                            "path.geojson", "trace.csv"}) {
        std::error_code ec;
        if (fs::is_regular_file(dir / f, ec))
          outcome_.written.push_back(with_folder(job.folder, f));
      }
      for (const auto& r : fresh.result.runs) {
        const std::string rf = run_folder(r.algorithm, r.run);
        for (const auto& f : {"path.csv", "path.geojson", "trace.csv"}) {
          outcome_.written.push_back(with_folder(job.folder, rf + "/" + f));
        }
      }
      record = std::move(fresh);
    }
    const auto expected = expected_plan_figures(*record);
    const auto missing = step.reused ? missing_figures(dir, expected) : expected;
    if (!missing.empty()) {
      Progress progress(fmt::format("figures {}", job.folder), 0, progress_options());
      log(fmt::format("figures {}: rendering {}", job.folder, missing.size()));
      FigureWriteOptions fo;
      fo.timing_figures = true;
      if (missing.size() != expected.size()) fo.only = missing;
      const auto names = write_plan_figures(dir, *record, load_seabed().get(), job.scenario.render,
                                            fo, &renderer());
      for (const auto& n : names) outcome_.written.push_back(with_folder(job.folder, n));
      step.figures_written = static_cast<int>(names.size());
      progress.finish(fmt::format("{} figures", names.size()));
    }
    if (!step.reused) {
      write_result_inputs(dir, job.inputs);
      outcome_.written.push_back(with_folder(job.folder, kInputsFileName));
    }
    step.seconds = seconds_since(t0);
    outcome_.steps.push_back(step);
  }

  static std::string format_cost_short(double v) { return fmt::format("{:.6g}", v); }

  ReportModel gather() const {
    ReportModel m;
    m.paper = o_.paper;
    m.title =
        o_.paper ? "Liu et al. 2015 reproduced: AMFA for 3D AUV path planning" : "auvplan report";
    m.tool_version = std::string(version());
    m.git_commit = std::string(git_commit());
    m.command = o_.command;
    for (const auto& job : bench_jobs_) {
      BenchReport b = load_bench_report(o_.output_dir, job.folder, job.figures);
      b.inputs_key = job.inputs.key();
      b.reused = step_reused(job.folder);
      if (job.inputs.kind == "ablation") {
        m.ablation = std::move(b);
      } else if (job.inputs.kind == "peers-bench") {
        m.pagmo_bench = std::move(b);
      } else {
        m.bench = std::move(b);
      }
    }
    for (const auto& job : plan_jobs_) {
      ScenarioReport s =
          load_scenario_report(o_.output_dir, job.folder, job.title, job.paper_figure);
      s.description = job.scenario.description;
      s.inputs_key = job.inputs.key();
      s.reused = step_reused(job.folder);
      m.scenarios.push_back(std::move(s));
    }
    return m;
  }

  bool step_reused(const std::string& folder) const {
    for (const auto& s : outcome_.steps) {
      if (s.folder == folder) return s.reused;
    }
    return false;
  }

  void write_page(const std::string& name, const std::string& text) {
    write_file_atomically(o_.output_dir / name, text);
    outcome_.written.push_back(name);
  }

  const ReportOptions& o_;
  std::vector<BenchJob> bench_jobs_;
  std::vector<PlanJob> plan_jobs_;
  std::optional<render::Renderer> renderer_;
  ReportOutcome outcome_;
};

}  // namespace

void ReportOptions::validate() const {
  if (scenarios.empty() && !paper) throw UsageError("expected at least one SCENARIO, or --paper");
  if (output_dir.empty()) throw UsageError("--output: expected a folder, got ''");
  if (runs < 0) throw UsageError(fmt::format("--runs: expected a positive integer, got {}", runs));
}

std::string scenario_folder_name(const std::string& scenario_name) {
  std::string out;
  for (const char c : scenario_name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    out.push_back(ok ? c : '-');
  }
  // "." and ".." would leave the report folder; "index.html"-like names cannot clash with a folder.
  if (out.empty() || out == "." || out == "..") out = "scenario";
  return out;
}

ReportOutcome build_report(const ReportOptions& options) {
  options.validate();
  return Builder(options).run();
}

}  // namespace auvplan::report
