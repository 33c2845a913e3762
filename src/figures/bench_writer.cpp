// SPDX-License-Identifier: MIT
// The benchmark figures (the paper's Figures 5–16) of a `bench` folder.
#include "figures/writers.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/input_limits.h"
#include "figures/figure_files.h"
#include "optim/benchmark_functions.h"
#include "results/bench_readers.h"

namespace auvplan::figures {
namespace {

namespace fs = std::filesystem;
using detail::ascii;

const char* const kFunctions[] = {"sphere",   "rosenbrock", "rastrigin",
                                  "griewank", "ackley",     "zakharov"};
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

// What summary.json says that the figures show: legend names of the algorithm labels ("AMFA
// (literal eq. 3)") as the bench wrote them, each label's parameters (compact JSON) for the
// provenance chunks, the settings line, the seed, the version and the bounds as run.
struct BenchSummary {
  std::map<std::string, std::string> names;
  std::vector<std::pair<std::string, std::string>> params;
  std::string settings_line;
  std::string seed, version, commit;
  std::map<std::pair<std::string, std::string>, std::pair<double, double>>
      bounds;  // (function, range)
};

// Reads the optional summary.json (the figures do not need it). Throws InputError when it is
// there but not JSON.
BenchSummary read_bench_summary(const fs::path& summary_file) {
  nlohmann::json summary;
  if (fs::exists(summary_file)) {
    summary = read_json_file<nlohmann::json>(summary_file);  // bounded in depth and size
  }
  BenchSummary out;
  if (!summary.is_object()) return out;
  const nlohmann::json settings = summary.value("settings", nlohmann::json::object());
  auto setting = [&](const char* key) -> std::optional<nlohmann::json> {
    if (settings.is_object() && settings.contains(key)) return settings[key];
    return std::nullopt;
  };
  auto str_of = [&](const char* key) {
    return summary.contains(key) && summary[key].is_string() ? summary[key].get<std::string>()
                                                             : std::string();
  };
  if (summary.contains("algorithms") && summary["algorithms"].is_array()) {
    for (const auto& a : summary["algorithms"]) {
      if (!a.is_object() || !a.contains("label") || !a["label"].is_string()) continue;
      if (a.contains("name") && a["name"].is_string()) {
        out.names[algorithm_label(a["label"].get<std::string>())] = a["name"].get<std::string>();
      }
      if (a.contains("options") && a["options"].is_object()) {
        out.params.emplace_back(a["label"].get<std::string>(), a["options"].dump());
      }
    }
  }
  auto add = [&](const std::string& part) {
    if (!out.settings_line.empty()) out.settings_line += ", ";
    out.settings_line += part;
  };
  if (auto d = setting("dimension"); d && d->is_number_integer())
    add(fmt::format("D = {}", d->get<long>()));
  if (auto p = setting("population"); p && p->is_number_integer())
    add(fmt::format("population {}", p->get<long>()));
  if (auto r = setting("runs"); r && r->is_number_integer())
    add(fmt::format("{} runs", r->get<long>()));
  if (auto e = setting("evaluations"); e && e->is_number_unsigned())
    add(fmt::format("{} evaluations", e->get<std::uint64_t>()));
  if (auto sh = setting("shifted"); sh && sh->is_boolean() && sh->get<bool>())
    add("shifted optimum");
  if (auto s = setting("seed"); s && s->is_number_unsigned())
    out.seed = std::to_string(s->get<std::uint64_t>());
  out.version = str_of("version");
  out.commit = str_of("commit");
  if (summary.contains("cases") && summary["cases"].is_array()) {
    for (const auto& c : summary["cases"]) {
      if (c.is_object() && c.contains("lower") && c.contains("upper") && c["lower"].is_number() &&
          c["upper"].is_number()) {
        out.bounds[{c.value("function", ""), c.value("range", "")}] = {c["lower"].get<double>(),
                                                                       c["upper"].get<double>()};
      }
    }
  }
  return out;
}

// "small range [−100, 100]": the bounds as run (summary.json), else the paper's for the range set.
std::string range_text(const BenchTraceSet& set, const BenchSummary& summary) {
  std::optional<std::pair<double, double>> bounds;
  if (auto it = summary.bounds.find({set.function, set.range}); it != summary.bounds.end())
    bounds = it->second;
  const auto fn = optim::parse_test_function(set.function);
  const auto rg = optim::parse_range_set(set.range);
  if (!bounds && fn && rg) {
    const optim::FunctionRange b = optim::paper_range(*fn, *rg);
    bounds = std::pair{b.lower, b.upper};
  }
  std::string text = set.range + " range";
  if (bounds) {
    auto num = [](double v) { return (v < 0 ? "\u2212" : "") + fmt::format("{:g}", std::abs(v)); };
    text += fmt::format(" [{}, {}]", num(bounds->first), num(bounds->second));
  }
  return text;
}

std::vector<render::PngText> bench_provenance(const BenchTraceSet& set, const std::string& title,
                                              const BenchSummary& summary) {
  std::string algorithms;
  for (const auto& s : set.series) {
    if (!algorithms.empty()) algorithms += ',';
    algorithms += ascii(s.label);
  }
  auto text = detail::common_text(title);
  text.emplace_back("auvplan:function", set.function);
  text.emplace_back("auvplan:range", set.range);
  if (!summary.seed.empty()) text.emplace_back("auvplan:seed", summary.seed);
  text.emplace_back("auvplan:algorithms", algorithms);
  for (const auto& [label, json] : summary.params)
    text.emplace_back(ascii("auvplan:params:" + label), ascii(json));
  if (!summary.version.empty()) text.emplace_back("auvplan:result_version", ascii(summary.version));
  if (!summary.commit.empty()) text.emplace_back("auvplan:result_commit", ascii(summary.commit));
  return text;
}

}  // namespace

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
      const SeriesLook look = default_style().palette.look(label, base ? 0 : extra++);
      s.color = look.color;
      s.dash = look.dash;
      for (auto& trace : runs) {
        if (!trace.empty())
          s.end_evaluations = std::max(s.end_evaluations, trace.back().evaluations);
        s.runs.push_back(std::move(trace));
      }
      set.series.push_back(std::move(s));
    }
    out.push_back(std::move(set));
  }
  return out;
}

std::vector<std::string> write_bench_figures(const fs::path& bench_dir, const FigureSpec& spec,
                                             const FigureWriteOptions& options,
                                             render::Renderer* renderer,
                                             const fs::path& output_dir) {
  detail::check_only(options, bench_figure_names());
  std::vector<BenchTraceSet> sets = load_bench_traces(bench_dir / "traces.csv");
  const BenchSummary summary = read_bench_summary(bench_dir / "summary.json");
  std::optional<render::Renderer> own;
  if (renderer == nullptr) renderer = &own.emplace();
  std::vector<detail::PendingFigure> pending;
  for (BenchTraceSet& set : sets) {
    const std::string stem = bench_stem(set.function, set.range);
    if (!detail::wanted(options, stem)) continue;
    for (ConvergenceSeries& s : set.series) {
      if (auto it = summary.names.find(s.label); it != summary.names.end()) s.label = it->second;
    }
    const auto fn = optim::parse_test_function(set.function);
    const ConvergenceContent content{
        .title =
            fmt::format("Figure {}: {}, {}", paper_figure(set.function, set.range).value_or(0),
                        fn ? std::string(optim::test_function_display_name(*fn)) : set.function,
                        range_text(set, summary)),
        .subtitle = summary.settings_line,
        .y_label = "Best function value",
        .stairs = false};  // traces.csv holds checkpoint samples, not every improvement
    const ConvergenceFigure fig = convergence_figure(set.series, content, spec);
    pending.push_back(detail::render_figure(stem, fig.canvas, spec,
                                            bench_provenance(set, content.title, summary),
                                            fig.caption, *renderer));
  }
  return detail::write_all(output_dir.empty() ? bench_dir : output_dir, pending);
}

}  // namespace auvplan::figures
