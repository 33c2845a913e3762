// SPDX-License-Identifier: MIT
#include "figures/writers.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/input_limits.h"
#include "core/version.h"
#include "optim/benchmark_functions.h"
#include "peers/peer_ids.h"
#include "render/image.h"
#include "figures/common.h"
#include "figures/length_time.h"
#include "figures/plan_view.h"
#include "figures/profile.h"
#include "figures/terrain3d.h"
#include "results/bench_readers.h"
#include "scenario/scenario_loader.h"

namespace auvplan::figures {
namespace {

namespace fs = std::filesystem;

constexpr int kBenchWidth = 1200;
constexpr int kBenchHeight = 800;

const char* const kFunctions[] = {"sphere", "rosenbrock", "rastrigin", "griewank", "ackley", "zakharov"};
const char* const kRanges[] = {"small", "wide"};

// Paper figure number of (function, range): Figures 5–10 small ranges, 11–16 wide.
std::optional<int> paper_figure(const std::string& function, const std::string& range) {
  for (int r = 0; r < 2; ++r) {
    for (int f = 0; f < 6; ++f) {
      if (function == kFunctions[f] && range == kRanges[r]) return 5 + 6 * r + f;
    }
  }
  return std::nullopt;
}

std::string bench_stem(const std::string& function, const std::string& range) {
  return fmt::format("fig{:02d}_{}_{}", paper_figure(function, range).value_or(0), function, range);
}

bool wanted(const FigureWriteOptions& o, const std::string& stem) {
  return o.only.empty() || std::find(o.only.begin(), o.only.end(), stem) != o.only.end();
}

void check_only(const FigureWriteOptions& o, const std::vector<std::string>& names) {
  for (const std::string& n : o.only) {
    if (std::find(names.begin(), names.end(), n) == names.end()) {
      std::string list;
      for (const std::string& k : names) list += (list.empty() ? "" : ", ") + k;
      throw std::invalid_argument(fmt::format("unknown figure '{}' (expected one of: {})", n, list));
    }
  }
}

// tEXt values are Latin-1; provenance strings are kept to printable ASCII so any reader shows
// them unchanged.
std::string ascii(std::string s) {
  static const std::pair<const char*, const char*> kPlain[] = {
      {"\u2212", "-"}, {"\u2013", "-"}, {"\u2014", "-"}, {"\u00D7", "x"}, {"\u00B0", " deg"}};
  for (const auto& [from, to] : kPlain) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at)) {
      s.replace(at, std::string_view(from).size(), to);
      at += std::string_view(to).size();
    }
  }
  std::string out;
  for (unsigned char c : s) out.push_back(c >= 0x20 && c < 0x7F ? static_cast<char>(c) : '?');
  return out;
}

struct PendingPng {
  std::string name;
  render::Image image;
  std::vector<render::PngText> text;
};

// Renders everything first, then writes: a failure while rendering leaves no new files.
std::vector<std::string> write_all(const fs::path& dir, std::vector<PendingPng>& pending) {
  std::vector<std::string> names;
  for (PendingPng& p : pending) {
    render::PngOptions png;
    png.text = std::move(p.text);
    render::write_png(dir / p.name, p.image, png);
    names.push_back(p.name);
  }
  return names;
}

std::vector<render::PngText> common_text(const std::string& title) {
  return {{"Title", ascii(title)},
          {"Software", ascii(fmt::format("auvplan {} ({})", version(), git_commit()))}};
}

}  // namespace

void FigureWriteOptions::validate() const {
  for (const auto& [v, name] : {std::pair{width_px, "width_px"}, std::pair{height_px, "height_px"}}) {
    if (v != 0 && (v < 16 || v > 16384)) {
      throw std::invalid_argument(fmt::format("figures.{} must be 0 or in [16, 16384], got {}", name, v));
    }
  }
}

const std::vector<std::string>& plan_figure_names() {
  static const std::vector<std::string> kNames = {"terrain3d", "plan_view", "depth_profile", "convergence"};
  return kNames;
}

const std::vector<std::string>& timing_figure_names() {
  static const std::vector<std::string> kNames = {"length_time"};
  return kNames;
}

const std::vector<std::string>& bench_figure_names() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> names;
    for (const char* r : kRanges) {
      for (const char* f : kFunctions) names.push_back(bench_stem(f, r));
    }
    return names;
  }();
  return kNames;
}

std::string bathymetry_credit(const terrain::BathymetrySource& source) {
  if (std::holds_alternative<terrain::Etopo5Source>(source)) return "Bathymetry: ETOPO5 (NOAA NGDC 1988)";
  if (const auto* g = std::get_if<terrain::GridFileSource>(&source)) {
    return fmt::format("Bathymetry: {}", g->path.filename().string());
  }
  const auto& syn = std::get<terrain::SyntheticSource>(source);
  return fmt::format("Synthetic seabed (seed {})", syn.seed);
}

PathFigureData plan_figure_data(const results::PlanRecord& record, const std::string& credit) {
  const planning::PlanResult& res = record.result;
  PathFigureData d;
  d.title = record.provenance.scenario_name;
  d.start = res.start.local;
  d.goal = res.goal.local;
  d.min_clearance_m = record.request.path.vehicle.min_clearance_m;
  d.credit = credit;
  // Colours by the algorithm's place in the request, as in the convergence and timing figures
  // (not by the order the paths are drawn in, which puts the best first).
  auto add = [&](const planning::RunPlan& run) {
    const auto& ids = record.request.algorithms;
    const auto at = static_cast<std::size_t>(std::find(ids.begin(), ids.end(), run.algorithm) - ids.begin());
    FigurePath p;
    p.label = algorithm_label(run.algorithm);
    p.color = algorithm_color(run.algorithm, at);
    // What the vehicle flies: with vehicle limits the trajectory, its route points as markers.
    if (run.trajectory.shaped && run.trajectory.samples.size() >= 2) {
      p.points = run.trajectory.points();
      p.route = run.path;
    } else {
      p.points = run.path;
    }
    if (p.points.size() >= 2) d.paths.push_back(std::move(p));
  };
  std::optional<std::string> primary;
  if (res.best && *res.best < res.runs.size()) {
    add(res.runs[*res.best]);
    primary = res.runs[*res.best].algorithm;
  }
  for (std::size_t a = 0; a < res.summaries.size(); ++a) {
    const planning::AlgorithmSummary& s = res.summaries[a];
    if (primary && s.algorithm == *primary) continue;
    for (const planning::RunPlan& run : res.runs) {
      if (run.algorithm == s.algorithm && run.run == s.best_run) add(run);
    }
  }
  return d;
}

std::vector<ConvergenceSeries> plan_convergence_series(const results::PlanRecord& record) {
  std::vector<ConvergenceSeries> out;
  for (const AlgorithmRuns& g : runs_by_algorithm(record.request.algorithms, record.result)) {
    // OMPL planners count checked states, not cost evaluations: on one axis with the
    // optimizers' budgets (hundreds of thousands against thousands) they would flatten them.
    if (peers::is_peer_planner(g.id)) continue;
    ConvergenceSeries s{g.label, g.color, {}, 0};
    for (const planning::RunPlan* run : g.runs) {
      s.runs.push_back(run->trace);
      s.end_evaluations = std::max(s.end_evaluations, run->evaluations);
    }
    if (!s.runs.empty()) out.push_back(std::move(s));
  }
  return out;
}

std::vector<std::string> write_plan_figures(const fs::path& result_dir, const results::PlanRecord& record,
                                            const terrain::Terrain& terrain,
                                            const scenario::RenderSettings& settings,
                                            const FigureWriteOptions& options,
                                            render::Renderer* renderer) {
  options.validate();
  std::vector<std::string> known = plan_figure_names();
  known.insert(known.end(), timing_figure_names().begin(), timing_figure_names().end());
  check_only(options, known);
  const int w = options.width_px > 0 ? options.width_px : settings.width_px;
  const int h = options.height_px > 0 ? options.height_px : settings.height_px;
  // The credit names the data, which the resolved scenario in the record holds; the figures are
  // still drawn when it cannot be read.
  std::string credit;
  try {
    credit = bathymetry_credit(
        scenario::parse_scenario(record.provenance.scenario_yaml, "result.json scenario", result_dir).bathymetry);
  } catch (const InputError&) {
    credit.clear();
  }
  const PathFigureData data = plan_figure_data(record, credit);
  std::optional<render::Renderer> own;
  if (renderer == nullptr) renderer = &own.emplace();

  const results::PlanProvenance& pv = record.provenance;
  std::string algorithms;
  for (const std::string& a : record.request.algorithms) algorithms += (algorithms.empty() ? "" : ",") + a;
  const std::vector<std::pair<std::string, std::string>> params = results::algorithm_parameters_json(record);
  auto text_for = [&](const std::string& title) {
    auto t = common_text(title);
    t.emplace_back("auvplan:scenario", ascii(pv.scenario_name));
    t.emplace_back("auvplan:scenario_sha256", ascii(pv.scenario_sha256));
    t.emplace_back("auvplan:seed", std::to_string(record.request.seed));
    t.emplace_back("auvplan:algorithms", ascii(algorithms));
    for (const auto& [id, json] : params) t.emplace_back(ascii("auvplan:params:" + id), ascii(json));
    t.emplace_back("auvplan:result_version", ascii(pv.tool_version));
    t.emplace_back("auvplan:result_commit", ascii(pv.git_commit));
    return t;
  };

  std::vector<PendingPng> pending;
  const bool have_paths = !data.paths.empty();
  if (wanted(options, "terrain3d")) {
    Terrain3dOptions o;
    o.width_px = w;
    o.height_px = h;
    o.azimuth_deg = settings.camera.azimuth_deg;
    o.elevation_deg = settings.camera.elevation_deg;
    o.distance = settings.camera.distance;
    o.vertical_exaggeration = settings.vertical_exaggeration;
    o.colormap = settings.colormap;
    o.contour_interval_m = settings.contour_interval_m;
    o.show_contours = settings.show_contours;
    Terrain3dFigure fig = terrain3d_figure(terrain, data, o);
    pending.push_back({"terrain3d.png", renderer->render(fig.canvas), text_for(pv.scenario_name + ": 3D view")});
  }
  if (wanted(options, "plan_view")) {
    PlanViewOptions o;
    o.width_px = w;
    o.height_px = h;
    o.colormap = settings.colormap;
    o.contour_interval_m = settings.contour_interval_m;
    o.show_contours = settings.show_contours;
    PlanViewFigure fig = plan_view_figure(terrain, data, o);
    pending.push_back({"plan_view.png", renderer->render(fig.canvas), text_for(pv.scenario_name + ": plan view")});
  }
  if (have_paths && wanted(options, "depth_profile")) {
    ProfileFigureOptions o;
    o.width_px = w;
    // Half the height, but not under 240 px (or H): below that, a title, a legend row and
    // the axis labels leave no room for the profile itself.
    o.height_px = std::max({16, h / 2, std::min(h, 240)});
    ProfileFigure fig = profile_figure(terrain, data, o);
    pending.push_back(
        {"depth_profile.png", renderer->render(fig.canvas), text_for(pv.scenario_name + ": depth profile")});
  }
  const std::vector<ConvergenceSeries> series = plan_convergence_series(record);
  bool any_trace = false;
  for (const auto& s : series) {
    for (const auto& r : s.runs) any_trace = any_trace || !r.empty();
  }
  if (any_trace && wanted(options, "convergence")) {
    ConvergenceFigureOptions o;
    o.width_px = w;
    o.height_px = std::max(16, h * 3 / 4);
    o.title = fmt::format("{}: convergence of the path cost", pv.scenario_name);
    o.subtitle = fmt::format("{} evaluations per run, seed {}", record.request.max_evaluations, record.request.seed);
    const bool peers_left_out = std::any_of(record.request.algorithms.begin(), record.request.algorithms.end(),
                                            [](const std::string& id) { return peers::is_peer_planner(id); });
    if (peers_left_out) o.subtitle += "; OMPL planners not shown (they count states checked, not evaluations)";
    o.y_label = "Best path cost E (eq. 6)";
    ConvergenceFigure fig = convergence_figure(series, o);
    pending.push_back({"convergence.png", renderer->render(fig.canvas), text_for(o.title)});
  }
  const bool named = std::find(options.only.begin(), options.only.end(), "length_time") != options.only.end();
  if (!record.result.runs.empty() && (named || (options.timing_figures && options.only.empty()))) {
    LengthTimeOptions o;
    o.width_px = w;
    o.height_px = std::max(16, h * 3 / 4);
    o.title = length_time_title(record);
    o.subtitle = fmt::format("{} runs per algorithm, {} evaluations per run, seed {}", record.request.runs,
                             record.request.max_evaluations, record.request.seed);
    LengthTimeFigure fig = length_time_figure(plan_length_time_series(record), straight_line_km(record), o);
    pending.push_back({"length_time.png", renderer->render(fig.canvas), text_for(o.title)});
  }
  return write_all(result_dir, pending);
}

std::vector<BenchTraceSet> load_bench_traces(const fs::path& traces_csv) {
  std::vector<BenchTraceSet> out;
  for (results::BenchTraces& group : results::read_bench_traces(traces_csv)) {
    BenchTraceSet set;
    set.function = group.function;
    set.range = group.range;
    std::size_t extra = 0;
    for (auto& [label, runs] : group.labels) {
      ConvergenceSeries s;
      s.label = algorithm_label(label);
      const bool base = label == "amfa" || label == "fa" || label == "pso" || label == "ga";
      s.color = algorithm_color(label, base ? 0 : extra++);
      for (auto& trace : runs) {
        if (!trace.empty()) s.end_evaluations = std::max(s.end_evaluations, trace.back().evaluations);
        s.runs.push_back(std::move(trace));
      }
      set.series.push_back(std::move(s));
    }
    out.push_back(std::move(set));
  }
  return out;
}

std::vector<std::string> write_bench_figures(const fs::path& bench_dir, const FigureWriteOptions& options,
                                             render::Renderer* renderer,
                                             const fs::path& output_dir) {
  options.validate();
  check_only(options, bench_figure_names());
  std::vector<BenchTraceSet> sets = load_bench_traces(bench_dir / "traces.csv");

  // Optional settings and provenance from summary.json (the figures do not need them).
  nlohmann::json summary;
  const fs::path summary_file = bench_dir / "summary.json";
  if (fs::exists(summary_file)) {
    summary = read_json_file<nlohmann::json>(summary_file);
  }
  auto setting = [&](const char* key) -> std::optional<nlohmann::json> {
    if (summary.is_object() && summary.contains("settings") && summary["settings"].is_object() &&
        summary["settings"].contains(key)) {
      return summary["settings"][key];
    }
    return std::nullopt;
  };
  auto str_of = [&](const char* key) {
    return summary.is_object() && summary.contains(key) && summary[key].is_string()
               ? summary[key].get<std::string>()
               : std::string();
  };
  // Legend names of the algorithm labels ("AMFA (literal eq. 3)") as the bench wrote them, and
  // each label's parameters (compact JSON) for the provenance chunks.
  std::map<std::string, std::string> names;
  std::vector<std::pair<std::string, std::string>> params;
  if (summary.is_object() && summary.contains("algorithms") && summary["algorithms"].is_array()) {
    for (const auto& a : summary["algorithms"]) {
      if (a.is_object() && a.contains("label") && a.contains("name") && a["label"].is_string() && a["name"].is_string()) {
        names[algorithm_label(a["label"].get<std::string>())] = a["name"].get<std::string>();
      }
      if (a.is_object() && a.contains("label") && a["label"].is_string() && a.contains("options") &&
          a["options"].is_object()) {
        params.emplace_back(a["label"].get<std::string>(), a["options"].dump());
      }
    }
  }
  std::string settings_line;
  if (auto d = setting("dimension"); d && d->is_number_integer()) settings_line += fmt::format("D = {}", d->get<long>());
  if (auto p = setting("population"); p && p->is_number_integer()) {
    settings_line += fmt::format("{}population {}", settings_line.empty() ? "" : ", ", p->get<long>());
  }
  if (auto e = setting("evaluations"); e && e->is_number_unsigned()) {
    settings_line += fmt::format("{}{} evaluations", settings_line.empty() ? "" : ", ", e->get<std::uint64_t>());
  }
  if (auto sh = setting("shifted"); sh && sh->is_boolean() && sh->get<bool>()) {
    settings_line += fmt::format("{}shifted optimum", settings_line.empty() ? "" : ", ");
  }
  std::string seed;
  if (auto s = setting("seed"); s && s->is_number_unsigned()) seed = std::to_string(s->get<std::uint64_t>());

  const int w = options.width_px > 0 ? options.width_px : kBenchWidth;
  const int h = options.height_px > 0 ? options.height_px : kBenchHeight;
  std::optional<render::Renderer> own;
  if (renderer == nullptr) renderer = &own.emplace();
  std::vector<PendingPng> pending;
  for (BenchTraceSet& set : sets) {
    const std::string stem = bench_stem(set.function, set.range);
    if (!wanted(options, stem)) continue;
    for (ConvergenceSeries& s : set.series) {
      if (auto it = names.find(s.label); it != names.end()) s.label = it->second;
    }
    const auto fn = optim::parse_test_function(set.function);
    const auto rg = optim::parse_range_set(set.range);
    // The bounds as run (summary.json), else the paper's for this range set.
    std::optional<std::pair<double, double>> bounds;
    if (summary.is_object() && summary.contains("cases") && summary["cases"].is_array()) {
      for (const auto& c : summary["cases"]) {
        if (c.is_object() && c.value("function", "") == set.function && c.value("range", "") == set.range &&
            c.contains("lower") && c.contains("upper") && c["lower"].is_number() && c["upper"].is_number()) {
          bounds = std::pair{c["lower"].get<double>(), c["upper"].get<double>()};
        }
      }
    }
    if (!bounds && fn && rg) {
      const optim::FunctionRange b = optim::paper_range(*fn, *rg);
      bounds = std::pair{b.lower, b.upper};
    }
    std::string range_text = set.range + " range";
    if (bounds) {
      auto num = [](double v) { return (v < 0 ? "\u2212" : "") + fmt::format("{:g}", std::abs(v)); };
      range_text += fmt::format(" [{}, {}]", num(bounds->first), num(bounds->second));
    }
    ConvergenceFigureOptions o;
    o.width_px = w;
    o.height_px = h;
    o.title = fmt::format("Figure {}: {}, {}", paper_figure(set.function, set.range).value_or(0),
                          fn ? std::string(optim::test_function_display_name(*fn)) : set.function, range_text);
    o.subtitle = settings_line;
    o.y_label = "Best function value";
    o.stairs = false;  // traces.csv holds checkpoint samples, not every improvement
    ConvergenceFigure fig = convergence_figure(set.series, o);
    std::string algorithms;
    for (const auto& s : set.series) algorithms += (algorithms.empty() ? "" : ",") + ascii(s.label);
    auto text = common_text(o.title);
    text.emplace_back("auvplan:function", set.function);
    text.emplace_back("auvplan:range", set.range);
    if (!seed.empty()) text.emplace_back("auvplan:seed", seed);
    text.emplace_back("auvplan:algorithms", algorithms);
    for (const auto& [label, json] : params) text.emplace_back(ascii("auvplan:params:" + label), ascii(json));
    if (!str_of("version").empty()) text.emplace_back("auvplan:result_version", ascii(str_of("version")));
    if (!str_of("commit").empty()) text.emplace_back("auvplan:result_commit", ascii(str_of("commit")));
    pending.push_back({stem + ".png", renderer->render(fig.canvas), std::move(text)});
  }
  return write_all(output_dir.empty() ? bench_dir : output_dir, pending);
}

}  // namespace auvplan::figures
