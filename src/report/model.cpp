// SPDX-License-Identifier: MIT
#include "report/model.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/input_limits.h"
#include "figures/length_time.h"
#include "figures/writers.h"
#include "optim/benchmark_functions.h"
#include "optim/optimizer.h"
#include "peers/peer_ids.h"
#include "render/image.h"
#include "scenario/scenario_loader.h"

namespace auvplan::report {
namespace {

std::string json_scalar_text(const nlohmann::ordered_json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_float()) return fmt::format("{}", v.get<double>());
  return v.dump();
}

// The algorithm blocks of result.json's request.algorithm_options, in run order.
std::vector<results::BenchAlgorithmInfo> read_algorithm_parameters(
    const std::filesystem::path& result_json, const std::vector<std::string>& algorithms) {
  std::vector<results::BenchAlgorithmInfo> out;
  try {
    const auto j = read_json_file<nlohmann::ordered_json>(result_json);
    const auto& opts = j.at("request").at("algorithm_options");
    for (const auto& id : algorithms) {
      results::BenchAlgorithmInfo a;
      a.label = a.id = id;
      a.name = optim::optimizer_display_name(id);
      if (peers::is_peer_planner(id)) {
        // An OMPL planner has no population: its settings are planner.ompl's, and its seed is
        // OMPL's process-wide one (the first a process sets), as each of its runs records.
        for (const auto& [k, v] : j.at("request").at("ompl").items())
          a.options.emplace_back(k, json_scalar_text(v));
        std::vector<std::string> seeds;
        for (const auto& r : j.at("runs")) {
          if (r.at("algorithm").get<std::string>() != id) continue;
          const std::string seed = json_scalar_text(r.at("seed"));
          if (std::find(seeds.begin(), seeds.end(), seed) == seeds.end()) seeds.push_back(seed);
        }
        if (!seeds.empty()) {
          a.options.emplace_back("OMPL seed", fmt::format("{}", fmt::join(seeds, ", ")));
        }
      } else {
        a.options.emplace_back("population", json_scalar_text(opts.at("population")));
        if (opts.contains(id)) {
          for (const auto& [k, v] : opts.at(id).items())
            a.options.emplace_back(k, json_scalar_text(v));
        }
      }
      out.push_back(std::move(a));
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(
        fmt::format("{}: error: request.algorithm_options: {}", result_json.string(), e.what()));
  }
  return out;
}

std::string join_path(const std::string& folder, const std::string& name) {
  return folder.empty() ? name : folder + "/" + name;
}

}  // namespace

ScenarioReport load_scenario_report(const std::filesystem::path& report_dir,
                                    const std::string& folder, std::string title,
                                    int paper_figure) {
  ScenarioReport s;
  s.id = folder;
  s.folder = folder;
  s.title = std::move(title);
  const std::filesystem::path dir = report_dir / folder;
  s.record = results::load_plan_results(dir);
  try {
    s.scenario = scenario::parse_scenario(s.record.provenance.scenario_yaml,
                                          s.record.provenance.scenario_file, dir);
  } catch (const InputError&) {
    // A result written by another version whose scenario format changed: show the YAML only.
  }
  s.algorithm_parameters =
      read_algorithm_parameters(dir / "result.json", s.record.request.algorithms);
  const bool ran = !s.record.result.runs.empty();
  for (const auto& name : {"result.json", "summary.csv", "metrics.csv", "metrics.md", "path.csv",
                           "path.geojson", "trace.csv"}) {
    if (!ran && std::string(name) != "result.json") continue;
    s.files.push_back(join_path(folder, name));
  }
  const std::string paper = paper_figure > 0 ? fmt::format(" (paper Figure {})", paper_figure) : "";
  std::vector<std::string> stems = figures::plan_figure_names();
  if (ran)
    stems.insert(stems.end(), figures::timing_figure_names().begin(),
                 figures::timing_figure_names().end());
  for (const auto& stem : stems) {
    std::string t, caption;
    if (stem == "terrain3d") {
      t = "Terrain and path in 3D";
      caption = "Bathymetric surface with the best path; start black, goal red.";
    } else if (stem == "plan_view") {
      t = "Plan view";
      caption = "Depth colours and contours, the path coloured by its depth.";
    } else if (stem == "depth_profile") {
      t = "Depth profile";
      caption = "The path's depth along track over the seabed under it, with the clearance band.";
    } else if (stem == "convergence") {
      t = "Convergence";
      caption = "Best path cost against evaluations, median and interquartile band over runs.";
    } else if (stem == "length_time") {
      t = "Path length against wall time";
      caption = figures::length_time_caption(s.record);
    } else {
      t = stem;
    }
    // Without runs (invalid start or goal) only the maps exist; the others are not expected.
    if (!ran && (stem == "depth_profile" || stem == "convergence")) continue;
    // The alt text names the figure and its scenario as the section does ("Plan view of
    // Experiment 2 (paper Figure 18)"), not only the kind of figure.
    const std::string alt =
        fmt::format("{} of {}", t, s.title.empty() ? s.record.provenance.scenario_name : s.title);
    if (stem == "terrain3d") t += paper;
    FigureRef ref = make_figure_ref(report_dir, join_path(folder, stem + ".png"), t, caption);
    ref.alt = alt;
    s.figures.push_back(std::move(ref));
  }
  return s;
}

BenchReport load_bench_report(const std::filesystem::path& report_dir, const std::string& folder,
                              bool with_figures) {
  BenchReport b;
  b.folder = folder;
  const std::filesystem::path dir = report_dir / folder;
  b.summary = results::read_bench_summary(dir / "summary.json");
  b.rows = results::read_bench_tables(dir / "tables.csv");
  for (const auto& name : {"tables.csv", "table2.md", "table4.md", "ablation.md", "runs.csv",
                           "traces.csv", "summary.json"}) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(dir / name, ec))
      b.files.push_back(join_path(folder, name));
  }
  if (!with_figures) return b;
  int number = 5;
  for (const auto& stem : figures::bench_figure_names()) {
    // Stems are figNN_<function>_<range> in the paper's order (Figures 5–16).
    const auto first = stem.find('_'), last = stem.rfind('_');
    const std::string function = stem.substr(first + 1, last - first - 1),
                      range = stem.substr(last + 1);
    std::string bounds;
    for (const auto& r : b.rows) {
      if (r.function == function && r.range == range) {
        bounds = fmt::format(" [{}, {}]", r.lower, r.upper);
        break;
      }
    }
    if (bounds.empty()) {  // the benchmark did not run this function and range
      ++number;
      continue;
    }
    b.figures.push_back(make_figure_ref(report_dir, join_path(folder, stem + ".png"),
                                        fmt::format("Figure {}: {}, {} range{}", number,
                                                    function_display_name(function), range, bounds),
                                        ""));
    ++number;
  }
  return b;
}

std::optional<std::pair<int, int>> png_size(const std::filesystem::path& file) {
  // Signature (8 bytes), IHDR length and type (8), then width and height big-endian (8).
  std::ifstream in(file, std::ios::binary);
  std::array<unsigned char, 24> b{};
  if (!in.read(reinterpret_cast<char*>(b.data()), b.size())) return std::nullopt;
  constexpr std::array<unsigned char, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!std::equal(kSignature.begin(), kSignature.end(), b.begin())) return std::nullopt;
  if (b[12] != 'I' || b[13] != 'H' || b[14] != 'D' || b[15] != 'R') return std::nullopt;
  auto be32 = [&](int at) {
    return static_cast<int>(
        (static_cast<std::uint32_t>(b[at]) << 24) | (static_cast<std::uint32_t>(b[at + 1]) << 16) |
        (static_cast<std::uint32_t>(b[at + 2]) << 8) | static_cast<std::uint32_t>(b[at + 3]));
  };
  const int w = be32(16), h = be32(20);
  if (w <= 0 || h <= 0) return std::nullopt;
  return std::pair{w, h};
}

FigureRef make_figure_ref(const std::filesystem::path& report_dir, const std::string& file,
                          std::string title, std::string caption) {
  FigureRef f;
  f.file = file;
  f.title = std::move(title);
  f.caption = std::move(caption);
  if (const auto size = png_size(report_dir / file)) {
    f.exists = true;
    f.width_px = size->first;
    f.height_px = size->second;
    // The figure says what it draws in its Description chunk: that, not a fixed sentence, so the
    // caption cannot drift from the picture.
    try {
      const std::string bytes = read_file(report_dir / file);
      for (const auto& [key, text] : render::read_png_text(
               std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()),
               file)) {
        if (key == "Description" && !text.empty()) f.caption = text;
      }
    } catch (const std::exception&) {
      // An unreadable PNG keeps the fixed caption; the page shows the image as it is.
    }
  }
  std::filesystem::path svg = report_dir / file;
  svg.replace_extension(".svg");
  f.has_svg = std::filesystem::exists(svg);
  f.alt = f.title;
  return f;
}

std::string algorithm_display_name(const std::string& id) {
  return peers::algorithm_display_name(id);
}

const results::BenchTableRow* find_table_row(const BenchReport& bench, const std::string& range,
                                             const std::string& function,
                                             const std::string& algorithm) {
  for (const auto& r : bench.rows) {
    if (r.range == range && r.function == function && r.algorithm == algorithm) return &r;
  }
  return nullptr;
}

std::string variant_description(const results::BenchSummaryInfo& summary,
                                const results::BenchAlgorithmInfo& variant) {
  if (summary.algorithms.empty() || &summary.algorithms.front() == &variant ||
      summary.algorithms.front().label == variant.label) {
    return "the default AMFA";
  }
  const auto& base = summary.algorithms.front();
  std::string out;
  for (const auto& option : variant.options) {
    const std::string& name = option.first;
    const auto it = std::find_if(base.options.begin(), base.options.end(),
                                 [&name](const auto& o) { return o.first == name; });
    if (it != base.options.end() && it->second == option.second) continue;
    if (!out.empty()) out += ", ";
    out += name;
    out += " = ";
    out += option.second;
  }
  if (variant.id != base.id) {
    if (!out.empty()) out += ", ";
    out += "optimizer ";
    out += variant.id;
  }
  return out.empty() ? "same options as " + base.label : out;
}

std::vector<std::string> bench_functions(const BenchReport& bench) {
  std::vector<std::string> out;
  for (const auto f : optim::all_test_functions()) {
    const std::string id(optim::test_function_id(f));
    const bool present =
        std::any_of(bench.rows.begin(), bench.rows.end(),
                    [&](const results::BenchTableRow& r) { return r.function == id; });
    if (present) out.push_back(id);
  }
  return out;
}

std::string function_display_name(const std::string& id) {
  if (const auto f = optim::parse_test_function(id))
    return std::string(optim::test_function_display_name(*f));
  return id;
}

}  // namespace auvplan::report
