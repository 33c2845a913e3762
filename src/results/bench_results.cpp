// SPDX-License-Identifier: MIT
#include "results/bench_results.h"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/version.h"
#include "optim/optimizer.h"
#include "peers/peer_ids.h"
#include "results/algorithm_json.h"

namespace auvplan::results {
namespace detail {
extern const std::string_view kPaperTablesCsv;
}  // namespace detail

namespace {

using optim::RangeSet;
using optim::RunRecord;
using optim::TestFunction;

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string item; std::getline(in, item, sep);) out.push_back(item);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

std::vector<PaperRow> parse_paper_rows() {
  std::vector<PaperRow> rows;
  std::stringstream in{std::string(detail::kPaperTablesCsv)};
  bool header = true;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    const auto f = split(line, ',');
    if (f.size() != 10) throw std::logic_error("embedded paper table: bad row '" + line + "'");
    rows.push_back({std::stoi(f[0]), f[1], f[2], f[5], f[6], f[7], f[8], f[9]});
  }
  return rows;
}

// Full precision for machine-readable files: round-trips every double.
std::string exact(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  return fmt::format("{:.17g}", v);
}

std::string case_function(const BenchCase& c) {
  return std::string(optim::test_function_id(c.function));
}
std::string case_range(const BenchCase& c) { return std::string(optim::range_set_id(c.range)); }

// Final values of (algorithm a, problem p) over all runs.
std::vector<double> finals(const BenchData& d, std::size_t a, std::size_t p) {
  std::vector<double> v;
  v.reserve(static_cast<std::size_t>(d.spec.runs));
  for (int r = 0; r < d.spec.runs; ++r)
    v.push_back(d.records[optim::record_index(d.spec, a, p, r)].best_value);
  return v;
}

// population and every field of the algorithm's options, as result.json records them
// (plan_algorithm_json.h), so summary.json is enough to re-run a bench exactly.
nlohmann::ordered_json options_json(const optim::AlgorithmEntry& a) {
  nlohmann::ordered_json j = {{"population", a.options.population}};
  j.update(algorithm_block_json(a.options, a.id));
  return j;
}

std::string algorithm_title(const optim::AlgorithmEntry& a) {
  return a.label == a.id ? optim::optimizer_display_name(a.id) : a.label;
}

}  // namespace

std::string format_table_value(double v) {
  if (v == 0.0) return "0";
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.2e}", v);
}

const std::vector<PaperRow>& paper_rows() {
  static const std::vector<PaperRow> rows = parse_paper_rows();
  return rows;
}

std::string_view paper_csv_text() { return detail::kPaperTablesCsv; }

std::optional<std::string> paper_value(std::string_view range_set, std::string_view function,
                                       std::string_view term, std::string_view algorithm_id) {
  for (const auto& r : paper_rows()) {
    if (r.range_set != range_set || r.function != function || r.term != term) continue;
    if (algorithm_id == "amfa") return r.amfa;
    if (algorithm_id == "fa") return r.fa;
    if (algorithm_id == "pso") return r.pso;
    if (algorithm_id == "ga") return r.ga;
    return std::nullopt;
  }
  return std::nullopt;
}

std::string bench_runs_csv(const BenchData& d) {
  std::string out = "algorithm,function,range,shifted,run,seed,evaluations,best\n";
  for (const RunRecord& r : d.records) {
    const BenchCase& c = d.cases[r.problem];
    out +=
        fmt::format("{},{},{},{},{},{},{},{}\n", csv::quote(d.spec.algorithms[r.algorithm].label),
                    case_function(c), case_range(c), d.shifted ? 1 : 0, r.run, r.seed,
                    r.evaluations, exact(r.best_value));
  }
  return out;
}

std::string bench_traces_csv(const BenchData& d) {
  std::string out = "algorithm,function,range,run,evaluations,best\n";
  for (const RunRecord& r : d.records) {
    const BenchCase& c = d.cases[r.problem];
    const std::string head =
        fmt::format("{},{},{},{},", csv::quote(d.spec.algorithms[r.algorithm].label),
                    case_function(c), case_range(c), r.run);
    for (const auto& t : r.trace)
      out += fmt::format("{}{},{}\n", head, t.evaluations, exact(t.best));
  }
  return out;
}

std::string bench_tables_csv(const BenchData& d) {
  std::string out =
      "table,range,function,lower,upper,shifted,algorithm,runs,best,mean,median,std,worst,exact_"
      "zeros,"
      "below_1e-8,paper_best,paper_mean,paper_std,paper_zero_runs\n";
  for (std::size_t p = 0; p < d.cases.size(); ++p) {
    const BenchCase& c = d.cases[p];
    for (std::size_t a = 0; a < d.spec.algorithms.size(); ++a) {
      const auto& alg = d.spec.algorithms[a];
      const auto s = optim::summarize(finals(d, a, p));
      auto paper = [&](std::string_view term) {
        // Paper values belong to the paper's algorithm with its settings: only for unmodified ids.
        if (alg.label != alg.id) return std::string();
        return paper_value(case_range(c), case_function(c), term, alg.id).value_or("");
      };
      out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                         c.range == RangeSet::kSmall ? 2 : 4, case_range(c), case_function(c),
                         exact(c.bounds.lower), exact(c.bounds.upper), d.shifted ? 1 : 0,
                         csv::quote(alg.label), s.runs, exact(s.best), exact(s.mean),
                         exact(s.median), exact(s.std), exact(s.worst), s.exact_zeros,
                         s.below_threshold, csv::quote(paper("best")), csv::quote(paper("mean")),
                         csv::quote(paper("std")), csv::quote(paper("zero_runs")));
    }
  }
  return out;
}

std::string bench_table_markdown(const BenchData& d, RangeSet range) {
  const bool small = range == RangeSet::kSmall;
  std::string out = fmt::format(
      "# Table {}: results in the {} ranges (Table {})\n\n"
      "D = {}, population {}, {} evaluations, {} runs, seed {}{}. Ours: best, mean and sample STD "
      "of "
      "the {} final best values; \"0\" = runs ending exactly at 0.0, \"< 1e-8\" = runs below 1e-8. "
      "Paper: Liu et al. 2015 as printed{}.\n\n",
      small ? 2 : 4, small ? "small" : "wide", small ? 1 : 3, d.dimension,
      d.spec.algorithms[0].options.population, d.spec.settings.max_evaluations, d.spec.runs,
      d.spec.seed,
      d.shifted ? ", optima shifted to a random point per function (not the paper's setting)" : "",
      d.spec.runs, d.shifted ? " (for the unshifted functions)" : "");
  std::string header = "| Function | Term |", rule = "|---|---|";
  for (const auto& a : d.spec.algorithms) {
    header += fmt::format(" {} |", algorithm_title(a));
    rule += "---:|";
    if (a.label == a.id) {
      header += " paper |";
      rule += "---:|";
    }
  }
  out += fmt::format("{}\n{}\n", header, rule);
  const std::vector<std::pair<std::string, std::string>> terms = {{"Best", "best"},
                                                                  {"Mean", "mean"},
                                                                  {"STD", "std"},
                                                                  {"\"0\" times", "zero_runs"},
                                                                  {"< 1e-8", ""}};
  for (std::size_t p = 0; p < d.cases.size(); ++p) {
    const BenchCase& c = d.cases[p];
    if (c.range != range) continue;
    std::vector<optim::RunStatistics> stats;
    for (std::size_t a = 0; a < d.spec.algorithms.size(); ++a)
      stats.push_back(optim::summarize(finals(d, a, p)));
    for (std::size_t t = 0; t < terms.size(); ++t) {
      std::string row = t == 0 ? fmt::format("| {} [{}, {}] | {} |",
                                             optim::test_function_display_name(c.function),
                                             c.bounds.lower, c.bounds.upper, terms[t].first)
                               : fmt::format("| | {} |", terms[t].first);
      for (std::size_t a = 0; a < d.spec.algorithms.size(); ++a) {
        const auto& s = stats[a];
        std::string ours;
        switch (t) {
          case 0:
            ours = format_table_value(s.best);
            break;
          case 1:
            ours = format_table_value(s.mean);
            break;
          case 2:
            ours = format_table_value(s.std);
            break;
          case 3:
            ours = std::to_string(s.exact_zeros);
            break;
          default:
            ours = std::to_string(s.below_threshold);
            break;
        }
        row += fmt::format(" {} |", ours);
        const auto& alg = d.spec.algorithms[a];
        if (alg.label == alg.id) {
          const auto pv = terms[t].second.empty() ? std::optional<std::string>("—")
                                                  : paper_value(case_range(c), case_function(c),
                                                                terms[t].second, alg.id);
          row += fmt::format(" {} |", pv.value_or("—"));
        }
      }
      out += fmt::format("{}\n", row);
    }
  }
  return out;
}

std::string bench_ablation_markdown(const BenchData& d) {
  std::string out = fmt::format(
      "# AMFA ablation\n\nD = {}, population {}, {} evaluations, {} runs, seed {}{}. Each cell: "
      "mean of "
      "the final best values (runs below 1e-8 in brackets).\n\n",
      d.dimension, d.spec.algorithms[0].options.population, d.spec.settings.max_evaluations,
      d.spec.runs, d.spec.seed, d.shifted ? ", shifted optima" : "");
  std::string header = "| Function | Range |", rule = "|---|---|";
  for (const auto& a : d.spec.algorithms) {
    header += fmt::format(" {} |", a.label);
    rule += "---:|";
  }
  out += fmt::format("{}\n{}\n", header, rule);
  for (std::size_t p = 0; p < d.cases.size(); ++p) {
    const BenchCase& c = d.cases[p];
    std::string row =
        fmt::format("| {} | {} |", optim::test_function_display_name(c.function), case_range(c));
    for (std::size_t a = 0; a < d.spec.algorithms.size(); ++a) {
      const auto s = optim::summarize(finals(d, a, p));
      row += fmt::format(" {} ({}) |", format_table_value(s.mean), s.below_threshold);
    }
    out += fmt::format("{}\n", row);
  }
  return out;
}

std::string bench_summary_json(const BenchData& d, const std::vector<std::string>& files) {
  nlohmann::ordered_json j;
  j["tool"] = "auvplan bench";
  j["version"] = std::string(version());
  j["commit"] = std::string(git_commit());
  j["paper"] = "Liu, Zhao, Gao, Liu (2015), Mathematical Problems in Engineering, Tables 2 and 4";
  nlohmann::ordered_json s;
  s["dimension"] = d.dimension;
  s["population"] = d.spec.algorithms[0].options.population;
  s["evaluations"] = d.spec.settings.max_evaluations;
  s["runs"] = d.spec.runs;
  s["seed"] = d.spec.seed;
  s["shifted"] = d.shifted;
  s["ablation"] = d.ablation;
  s["run_seed"] =
      "derive_seed(seed ^ fnv1a64(\"<function>/<range>\"), run): shared by all algorithms";
  s["success_threshold"] = 1e-8;
  s["std"] = "sample (n - 1)";
  s["checkpoints"] = d.spec.checkpoints;
  j["settings"] = s;
  auto& algs = j["algorithms"] = nlohmann::ordered_json::array();
  for (const auto& a : d.spec.algorithms) {
    algs.push_back({{"label", a.label},
                    {"id", a.id},
                    {"name", algorithm_title(a)},
                    {"options", options_json(a)}});
  }
  auto& cases = j["cases"] = nlohmann::ordered_json::array();
  for (const auto& c : d.cases) {
    nlohmann::ordered_json cj = {{"function", case_function(c)},
                                 {"range", case_range(c)},
                                 {"lower", c.bounds.lower},
                                 {"upper", c.bounds.upper}};
    if (!c.shift.empty()) cj["shift"] = c.shift;
    cases.push_back(cj);
  }
  j["files"] = files;
  return j.dump(2) + "\n";
}

std::vector<std::string> write_bench_outputs(const std::filesystem::path& dir, const BenchData& d) {
  std::vector<std::pair<std::string, std::string>> outputs;
  outputs.emplace_back("runs.csv", bench_runs_csv(d));
  outputs.emplace_back("traces.csv", bench_traces_csv(d));
  outputs.emplace_back("tables.csv", bench_tables_csv(d));
  for (const RangeSet r : {RangeSet::kSmall, RangeSet::kWide}) {
    bool any = false;
    for (const auto& c : d.cases) any = any || c.range == r;
    if (any)
      outputs.emplace_back(r == RangeSet::kSmall ? "table2.md" : "table4.md",
                           bench_table_markdown(d, r));
  }
  if (d.ablation) outputs.emplace_back("ablation.md", bench_ablation_markdown(d));
  std::vector<std::string> names;
  names.reserve(outputs.size() + 1);
  for (const auto& o : outputs) names.push_back(o.first);
  names.emplace_back("summary.json");
  outputs.emplace_back("summary.json", bench_summary_json(d, names));
  for (const auto& [name, text] : outputs) write_file_atomically(dir / name, text);
  return names;
}

}  // namespace auvplan::results
