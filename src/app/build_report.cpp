// SPDX-License-Identifier: MIT
#include "app/build_report.h"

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

#include "app/run_bench.h"
#include "app/run_plan.h"
#include "app/sweep.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/output_folder.h"
#include "core/text.h"
#include "core/version.h"
#include "figures/common.h"
#include "figures/suite.h"
#include "figures/writers.h"
#include "render/renderer.h"
#include "report/page_html.h"
#include "report/page_markdown.h"
#include "results/bench_results.h"
#include "results/plan_results.h"
#include "results/result_inputs.h"
#include "scenario/scenario_loader.h"

namespace auvplan::app {
namespace {

namespace fs = std::filesystem;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// One scenario to plan, fully resolved and validated, and where it goes in the report.
struct ReportPlan {
  std::string folder;
  std::string title;
  int paper_figure = 0;  // 17 or 18 for the paper's experiments
  PlanJob job;
  std::optional<terrain::Terrain> seabed;  // read in prepare(): it validates the bathymetry and
                                           // keys reuse on the cells (bind_seabed)
};

// One benchmark experiment (the paper's tables, the ablation or the pagmo2 cross-check).
struct ReportBench {
  std::string folder;
  BenchJob job;
  results::ResultInputs inputs;
  bool figures = true;  // write Figures 5–16 (only the paper's tables have them)
};

// The benchmark experiments of the paper report (folder name = kind).
enum class BenchKind { kTables, kAblation, kPagmo };

// The paper's protocol (section 5.1), as `auvplan bench` runs it by default (BenchSettings'
// defaults): kTables runs the four algorithms, kAblation the AMFA variants, kPagmo our PSO and GA
// beside pagmo2's `pagmo` ids.
ReportBench make_report_bench(BenchKind kind, int runs, unsigned threads,
                              const std::vector<std::string>& pagmo = {}) {
  BenchSettings settings{.runs = runs, .threads = threads};
  if (kind == BenchKind::kAblation) settings.ablation = true;
  if (kind == BenchKind::kPagmo) {
    settings.algorithms = {"pso", "ga"};
    settings.pagmo = pagmo;
  }
  ReportBench b;
  b.folder = kind == BenchKind::kTables
                 ? "bench"
                 : (kind == BenchKind::kAblation ? "ablation" : "peers-bench");
  b.figures = kind == BenchKind::kTables;
  b.job = make_bench(settings);
  // Everything that changes a result; the algorithm options are the tool's defaults, which the
  // tool version and commit pin down.
  b.inputs = {.kind = b.folder,
              .source_file = {},
              .source_sha256 = {},
              .settings = bench_settings_text(b.job),
              .tool_version = std::string(version()),
              .git_commit = std::string(git_commit())};
  return b;
}

// `paper`: the settings of the paper's experiments replace the scenario's algorithms and OMPL
// settings; nullptr keeps the scenario's.
ReportPlan make_report_plan(const fs::path& file, const std::string& title, int paper_figure,
                            const PaperReportSettings* paper, int runs, unsigned threads) {
  PlanOverrides overrides;
  if (paper != nullptr) {
    overrides.algorithms = paper->plan_algorithms;
    overrides.ompl = paper->plan_ompl;
  }
  if (runs > 0) overrides.runs = runs;
  ReportPlan plan;
  plan.job = prepare_plan(file, overrides, threads);
  plan.folder = results::scenario_folder_name(plan.job.scenario.name);
  plan.title = title.empty() ? plan.job.scenario.name : title;
  plan.paper_figure = paper_figure;
  return plan;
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
std::vector<std::string> expected_plan_figures(const results::PlanRecord& record) {
  if (record.result.runs.empty())
    return {"terrain3d", "plan_view"};  // no runs: there is no path to profile or converge
  std::vector<std::string> names = figures::plan_figure_names();
  names.insert(names.end(), figures::timing_figure_names().begin(),
               figures::timing_figure_names().end());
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
    prepare();  // reads and validates every input, the seabeds included; writes nothing

    // The report folder changes as a whole: everything is written into a staging copy of it
    // (earlier results carried in for reuse) that replaces it at the end, so a failure at any
    // point, bad input found late included, leaves the folder as it was.
    FolderTransaction tx =
        FolderTransaction::begin(o_.output_dir, {.carry_outputs = true, .command = o_.command});
    for (const auto& w : tx.warnings()) log(w);
    tx_ = &tx;
    root_ = tx.staging();
    ReportOutcome& out = outcome_;
    try {
      for (auto& job : bench_jobs_) run_bench(job);
      for (auto& job : plan_jobs_) run_plan(job);
      if (suite_) run_suite();
      out.model = gather();
      write_page("index.html", report::render_html_page(out.model));
      write_page("report.md", report::render_markdown_summary(out.model));
      for (const auto& w : tx.commit()) log(w);
    } catch (const InputError& e) {
      throw InputError(tx.to_target(e.what()));
    } catch (const WriteError& e) {
      throw WriteError(tx.to_target(e.what()));
    }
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
      bench_jobs_.push_back(make_report_bench(BenchKind::kTables, bench_runs, o_.threads));
      bench_jobs_.push_back(make_report_bench(BenchKind::kAblation, ablation_runs, o_.threads));
      if (!ps.pagmo_algorithms.empty()) {
        bench_jobs_.push_back(
            make_report_bench(BenchKind::kPagmo, pagmo_runs, o_.threads, ps.pagmo_algorithms));
      }
      const int plan_runs = o_.runs > 0 ? o_.runs : ps.plan_runs;
      const std::pair<const char*, const char*> experiments[] = {
          {"paper-exp1.yaml", "Experiment 1"}, {"paper-exp2.yaml", "Experiment 2"}};
      int figure = 17;
      for (const auto& [file, title] : experiments) {
        const std::filesystem::path path = o_.paper_scenario_dir / file;
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) {
          throw InputError(fmt::format(
              "{}: error: cannot read: No such file or directory (report --paper reads the "
              "paper's experiments from {}/ under the current folder: run it from the "
              "repository root)",
              path.string(), o_.paper_scenario_dir.string()));
        }
        plan_jobs_.push_back(make_report_plan(path,
                                              fmt::format("{} (paper Figure {})", title, figure),
                                              figure, &ps, plan_runs, o_.threads));
        ++figure;
      }
    }
    for (const auto& file : o_.scenarios) {
      plan_jobs_.push_back(make_report_plan(file, "", 0, nullptr, o_.runs, o_.threads));
    }
    for (auto& plan : plan_jobs_) {
      plan.seabed.emplace(load_plan_terrain(plan.job));
      bind_seabed(plan.job, *plan.seabed);
    }
    if (!o_.suite_dir.empty()) prepare_suite();
    std::map<std::string, std::string> seen = {{"index.html", "the page"},
                                               {"report.md", "the summary"}};
    for (const auto& b : bench_jobs_) seen[b.folder] = "the benchmark";
    for (const auto& j : plan_jobs_) {
      const auto [it, fresh] = seen.emplace(j.folder, j.job.scenario_file);
      if (!fresh) {
        throw InputError(
            fmt::format("{}: error: name: '{}' gives the report folder '{}', already used by {}",
                        j.job.scenario_file, excerpt(j.job.scenario.name), j.folder, it->second));
      }
    }
  }

  // The sweep folder, complete, with its statistics and every scenario parsed back.
  void prepare_suite() {
    const fs::path& dir = o_.suite_dir;
    if (!fs::is_directory(dir) || !fs::exists(dir / "sweep.json")) {
      throw InputError(fmt::format("{}: error: not a sweep folder (no sweep.json)", dir.string()));
    }
    SuiteInputs in;
    in.manifest = results::load_sweep_manifest(dir);
    in.jobs = load_sweep_jobs(dir, in.manifest);
    if (in.jobs.size() != in.manifest.job_count()) {
      throw InputError(fmt::format(
          "{}: error: the sweep is incomplete ({} of {} jobs): run its missing shards into it, "
          "or merge them first",
          dir.string(), in.jobs.size(), in.manifest.job_count()));
    }
    const std::string baseline = !o_.suite_baseline.empty()
                                     ? o_.suite_baseline
                                     : results::read_analysis_baseline(dir).value_or("");
    try {
      in.analysis = results::analyze_sweep(in.manifest, in.jobs, baseline);
    } catch (const std::invalid_argument& e) {
      throw UsageError(fmt::format("--baseline: {}", e.what()));
    }
    for (const auto& s : in.manifest.scenarios) {
      in.scenarios.push_back(scenario::parse_scenario(
          s.resolved_yaml, fmt::format("{}/sweep.json (scenario {})", dir.string(), s.name), dir));
    }
    suite_ = std::move(in);
  }

  // The suite figures into the report folder, from the sweep's jobs and its scenarios' seabeds.
  void run_suite() {
    const auto t0 = std::chrono::steady_clock::now();
    const SuiteInputs& in = *suite_;
    ReportStep step{.kind = "suite", .folder = relative_suite_folder(), .reason = "figures"};
    log(fmt::format("suite: {} scenarios, rendering the suite figures", in.scenarios.size()));
    std::vector<terrain::Terrain> seabeds;
    seabeds.reserve(in.scenarios.size());
    for (const auto& sc : in.scenarios) seabeds.push_back(load_scenario_terrain(sc));
    std::vector<figures::SuiteMap> maps;
    for (std::size_t i = 0; i < in.scenarios.size(); ++i) {
      const scenario::Scenario& sc = in.scenarios[i];
      const results::SuiteRow& row = in.analysis.suite[i];
      figures::SuiteMap map{.title = sc.name,
                            .terrain = &seabeds[i],
                            .obstacle_depth_m = sc.path.vehicle.min_clearance_m,
                            .start = sc.start,
                            .goal = sc.goal};
      const results::SweepJobResult* best = nullptr;
      for (const auto& j : in.jobs) {
        if (j.scenario != sc.name || j.status != planning::PlanStatus::kFeasible) continue;
        if (best == nullptr || j.length_km < best->length_km) best = &j;
      }
      map.subtitle = fmt::format("{:.0f} km straight", row.straight_km);
      if (row.best_known_km > 0.0) {
        map.subtitle += fmt::format(" \u00B7 best known {:.0f} km (+{:.1f} %)", row.best_known_km,
                                    100.0 * (row.best_known_km / row.straight_km - 1.0));
      }
      if (best != nullptr) {
        const auto& ids = in.manifest.algorithms;
        const auto at = static_cast<std::size_t>(
            std::find(ids.begin(), ids.end(), best->algorithm) - ids.begin());
        map.path = best->path;
        map.path_color = figures::algorithm_color(best->algorithm, at);
        map.subtitle += fmt::format(" \u00B7 {} {:.0f} km",
                                    figures::algorithm_label(best->algorithm), best->length_km);
      }
      maps.push_back(std::move(map));
    }
    const auto names =
        figures::write_suite_figures(root_, in.analysis, maps, in.manifest.sweep_id(), &renderer());
    for (const auto& n : names) outcome_.written.push_back(n);
    step.figures_written = static_cast<int>(names.size());
    step.seconds = seconds_since(t0);
    outcome_.steps.push_back(step);
  }

  // The sweep folder relative to the report folder, '/'-separated ("" when they are one).
  std::string relative_suite_folder() const {
    const fs::path rel =
        fs::weakly_canonical(o_.suite_dir).lexically_relative(fs::weakly_canonical(o_.output_dir));
    return rel == "." ? std::string() : rel.generic_string();
  }

  report::SuiteReport gather_suite() const {
    const SuiteInputs& in = *suite_;
    report::SuiteReport s;
    s.folder = relative_suite_folder();
    s.manifest = in.manifest;
    s.analysis = in.analysis;
    const std::pair<const char*, const char*> figures[] = {
        {"performance_profile", "Performance profiles"},
        {"excess_ecdf", "Excess length of every run"},
        {"suite_overview", "The scenarios and their best paths"}};
    const char* captions[] = {
        "Share of scenarios on which an algorithm's median path is within a factor τ of the best "
        "algorithm's median (Dolan & Moré 2002): the higher and further left, the better; the "
        "value at τ = 1 is the share of scenarios it wins.",
        "Empirical CDF of the excess length over the best known, over every scenario and run; a "
        "curve ends at the algorithm's success rate.",
        "Every scenario's seabed with its obstacles in grey, the straight line dashed and the "
        "shortest feasible path of the sweep in its algorithm's colour."};
    for (std::size_t i = 0; i < std::size(figures); ++i) {
      s.figures.push_back(report::make_figure_ref(root_, std::string(figures[i].first) + ".png",
                                                  figures[i].second, captions[i]));
    }
    for (const char* f : {"suite.csv", "stats.csv", "ranks.csv", "runs.csv", "timings.csv",
                          "profiles.csv", "ecdf.csv", "analysis.json", "sweep.json"}) {
      s.files.push_back(s.folder.empty() ? std::string(f) : with_folder(s.folder, f));
    }
    return s;
  }

  render::Renderer& renderer() {
    if (!renderer_) renderer_.emplace();
    return *renderer_;
  }

  ProgressOptions progress_options() const { return o_.progress; }

  void run_bench(ReportBench& bench) {
    BenchJob& job = bench.job;
    const auto t0 = std::chrono::steady_clock::now();
    const fs::path dir = root_ / bench.folder;
    const fs::path shown = o_.output_dir / bench.folder;
    ReportStep step{.kind = bench.inputs.kind, .folder = bench.folder};
    const std::string blocker =
        o_.force ? "--force" : results::reuse_blocker(dir, bench.inputs, bench_result_files());
    if (blocker.empty()) {
      step.reused = true;
      step.reason = "inputs unchanged";
      log(fmt::format("{}: reusing {} (inputs unchanged)", bench.inputs.kind, shown.string()));
    } else {
      step.reason = blocker;
      log(fmt::format("{}: running into {} ({})", bench.inputs.kind, shown.string(), blocker));
      tx_->remove_outputs(bench.folder);
      const std::size_t total = job.data.spec.algorithms.size() * job.data.spec.problems.size() *
                                static_cast<std::size_t>(job.data.spec.runs);
      Progress progress(bench.inputs.kind, total, progress_options());
      if (!job.pagmo.empty())
        log(fmt::format("{}: then pagmo2 {}", bench.inputs.kind, fmt::join(job.pagmo, ", ")));
      app::run_bench(job, [&](const optim::RunRecord& r, std::size_t, std::size_t) {
        progress.advance(fmt::format("{} {}", job.data.spec.algorithms[r.algorithm].label,
                                     job.data.spec.problems[r.problem].key));
      });
      progress.finish(fmt::format("{} runs", total));
      for (const auto& f : results::write_bench_outputs(dir, job.data))
        outcome_.written.push_back(with_folder(bench.folder, f));
    }
    if (bench.figures) {
      // Without new results only missing figures are drawn; new results redraw them all.
      const auto missing = blocker.empty() ? missing_figures(dir, figures::bench_figure_names())
                                           : figures::bench_figure_names();
      if (!missing.empty()) {
        Progress progress(fmt::format("figures {}", bench.folder), 0, progress_options());
        log(fmt::format("figures {}: rendering {}", bench.folder, missing.size()));
        figures::FigureWriteOptions fo;
        if (missing.size() != figures::bench_figure_names().size()) fo.only = missing;
        const auto names = figures::write_bench_figures(
            dir, figures::bench_figure_spec(o_.figure_flags), fo, &renderer());
        for (const auto& n : names) outcome_.written.push_back(with_folder(bench.folder, n));
        step.figures_written = static_cast<int>(names.size());
        progress.finish(fmt::format("{} figures", names.size()));
      }
    }
    if (!blocker.empty()) {
      results::write_result_inputs(dir, bench.inputs);
      outcome_.written.push_back(with_folder(bench.folder, results::kInputsFileName));
    }
    step.seconds = seconds_since(t0);
    outcome_.steps.push_back(step);
  }

  void run_plan(ReportPlan& plan) {
    const PlanJob& job = plan.job;
    const auto t0 = std::chrono::steady_clock::now();
    const fs::path dir = root_ / plan.folder;
    const fs::path shown = o_.output_dir / plan.folder;
    ReportStep step{.kind = "plan", .folder = plan.folder};
    const std::string blocker =
        o_.force ? "--force" : results::reuse_blocker(dir, job.inputs, {"result.json"});
    std::optional<results::PlanRecord> record;
    if (blocker.empty()) {
      try {
        record = results::load_plan_results(dir);
      } catch (const InputError& e) {
        log(fmt::format("plan {}: cannot reuse {}: {}", excerpt(job.scenario.name), shown.string(),
                        tx_->to_target(e.what())));
      }
    }
    const terrain::Terrain& seabed = *plan.seabed;
    if (record) {
      step.reused = true;
      step.reason = "inputs unchanged";
      log(fmt::format("plan {}: reusing {} (inputs unchanged)", excerpt(job.scenario.name),
                      shown.string()));
    } else {
      step.reason = blocker.empty() ? "unreadable results" : blocker;
      log(fmt::format("plan {}: planning into {} ({})", excerpt(job.scenario.name), shown.string(),
                      step.reason));
      // What an earlier plan wrote into this folder goes (by the manifest: a user's files stay).
      tx_->remove_outputs(plan.folder);
      results::PlanRecord fresh = app::run_plan(job, seabed, progress_options());
      results::write_plan_results(dir, fresh);
      for (const auto& f : {"result.json", "summary.csv", "metrics.csv", "metrics.md", "path.csv",
                            "path.geojson", "trace.csv"}) {
        std::error_code ec;
        if (fs::is_regular_file(dir / f, ec))
          outcome_.written.push_back(with_folder(plan.folder, f));
      }
      for (const auto& r : fresh.result.runs) {
        const std::string rf = results::run_folder(r.algorithm, r.run);
        for (const auto& f : {"path.csv", "path.geojson", "trace.csv"}) {
          outcome_.written.push_back(with_folder(plan.folder, rf + "/" + f));
        }
      }
      record = std::move(fresh);
    }
    const auto expected = expected_plan_figures(*record);
    const auto missing = step.reused ? missing_figures(dir, expected) : expected;
    if (!missing.empty()) {
      Progress progress(fmt::format("figures {}", plan.folder), 0, progress_options());
      log(fmt::format("figures {}: rendering {}", plan.folder, missing.size()));
      figures::FigureWriteOptions fo;
      fo.timing_figures = true;
      if (missing.size() != expected.size()) fo.only = missing;
      // The report's figures carry its inputs key, so a figure says which inputs it shows.
      figures::FigureSpec spec = plan_figure_spec(job, o_.figure_flags);
      spec.inputs_key = job.inputs.key();
      const auto names = figures::write_plan_figures(dir, *record, seabed, spec, fo, &renderer());
      for (const auto& n : names) outcome_.written.push_back(with_folder(plan.folder, n));
      step.figures_written = static_cast<int>(names.size());
      progress.finish(fmt::format("{} figures", names.size()));
    }
    if (!step.reused) {
      results::write_result_inputs(dir, job.inputs);
      outcome_.written.push_back(with_folder(plan.folder, results::kInputsFileName));
    }
    step.seconds = seconds_since(t0);
    outcome_.steps.push_back(step);
  }

  report::ReportModel gather() const {
    report::ReportModel m;
    m.paper = o_.paper;
    m.title = o_.paper ? "Liu et al. 2015 re-run with auvplan: AMFA for 3D AUV path planning"
              : suite_ && plan_jobs_.empty() ? "auvplan benchmark suite"
                                             : "auvplan report";
    if (suite_) m.suite = gather_suite();
    m.tool_version = std::string(version());
    m.git_commit = std::string(git_commit());
    m.command = o_.command;
    m.results_doc_href = results_doc_href();
    for (const auto& job : bench_jobs_) {
      report::BenchReport b = report::load_bench_report(root_, job.folder, job.figures);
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
      report::ScenarioReport s =
          report::load_scenario_report(root_, job.folder, job.title, job.paper_figure);
      s.description = job.job.scenario.description;
      s.inputs_key = job.job.inputs.key();
      s.reused = step_reused(job.folder);
      m.scenarios.push_back(std::move(s));
    }
    return m;
  }

  // docs/results.md of the sources the scenarios come from (the folder above the paper's scenario
  // folder or above a scenario file), relative to the report folder; "" when none is found, so
  // the page names the file without a dead link.
  std::string results_doc_href() const {
    auto folder = [](const fs::path& p) {  // absolute, normal, without a trailing separator
      std::error_code ec;
      fs::path d = fs::absolute(p, ec).lexically_normal();
      return d.has_filename() ? d : d.parent_path();
    };
    std::vector<fs::path> roots;
    if (o_.paper) roots.push_back(o_.paper_scenario_dir);
    for (const auto& f : o_.scenarios) roots.push_back(f.parent_path());
    for (const auto& dir : roots) {
      const fs::path doc = folder(dir).parent_path() / "docs" / "results.md";
      std::error_code ec;
      if (!fs::is_regular_file(doc, ec)) continue;
      const fs::path rel = doc.lexically_relative(folder(o_.output_dir));
      if (!rel.empty()) return rel.generic_string();
    }
    return {};
  }

  bool step_reused(const std::string& folder) const {
    for (const auto& s : outcome_.steps) {
      if (s.folder == folder) return s.reused;
    }
    return false;
  }

  void write_page(const std::string& name, const std::string& text) {
    write_file_atomically(root_ / name, text);
    outcome_.written.push_back(name);
  }

  // What the suite section is made from (prepare_suite()).
  struct SuiteInputs {
    results::SweepManifest manifest;
    std::vector<results::SweepJobResult> jobs;
    results::SweepAnalysis analysis;
    std::vector<scenario::Scenario> scenarios;
  };

  const ReportOptions& o_;
  std::optional<SuiteInputs> suite_;
  FolderTransaction* tx_ = nullptr;  // the report folder's, while run() runs
  fs::path root_;  // its staging folder: everything is read from and written to it
  std::vector<ReportBench> bench_jobs_;
  std::vector<ReportPlan> plan_jobs_;
  std::optional<render::Renderer> renderer_;
  ReportOutcome outcome_;
};

}  // namespace

void ReportOptions::validate() const {
  if (scenarios.empty() && !paper && suite_dir.empty()) {
    throw UsageError("expected at least one SCENARIO, --paper or --suite DIR");
  }
  if (output_dir.empty()) throw UsageError("--output: expected a folder, got ''");
  if (runs < 0) throw UsageError(fmt::format("--runs: expected a positive integer, got {}", runs));
}

ReportOutcome build_report(const ReportOptions& options) {
  options.validate();
  return Builder(options).run();
}

}  // namespace auvplan::app
