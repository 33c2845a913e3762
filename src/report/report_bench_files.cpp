// SPDX-License-Identifier: MIT
#include "report/report_bench_files.h"

#include <fmt/format.h>

#include <charconv>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"

namespace auvplan::report {
namespace {

constexpr const char* kTablesHeader =
    "table,range,function,lower,upper,shifted,algorithm,runs,best,mean,median,std,worst,"
    "exact_zeros,below_1e-8,paper_best,paper_mean,paper_std,paper_zero_runs";

// strtod accepts "inf"/"nan", which the bench writer prints for such values.
bool parse_double(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

bool parse_int(const std::string& s, int& out) {
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

std::string scalar_text(const nlohmann::ordered_json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_float()) return fmt::format("{}", v.get<double>());
  return v.dump();
}

}  // namespace

std::vector<std::string> text_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
  }
  return lines;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(
        line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}


std::vector<BenchTableRow> read_bench_tables(const std::filesystem::path& tables_csv) {
  const std::string text = read_file(tables_csv);
  const std::string path = tables_csv.string();
  std::vector<BenchTableRow> rows;
  const std::vector<std::string> lines = text_lines(text);
  for (std::size_t index = 0; index < lines.size(); ++index) {
    const std::string& line = lines[index];
    const int line_no = static_cast<int>(index) + 1;
    if (line_no == 1) {
      if (line != kTablesHeader) {
        throw InputError(
            fmt::format("{}:1: error: not a bench tables.csv (header '{}')", path, line));
      }
      continue;
    }
    if (line.empty()) continue;
    const auto f = split_csv(line);
    auto bad = [&](const std::string& what) {
      return InputError(fmt::format("{}:{}: error: {}", path, line_no, what));
    };
    if (f.size() != 19) throw bad(fmt::format("expected 19 fields, got {}", f.size()));
    BenchTableRow r;
    int shifted = 0;
    if (!parse_int(f[0], r.table) || (r.table != 2 && r.table != 4))
      throw bad("table: expected 2 or 4, got '" + f[0] + "'");
    r.range = f[1];
    r.function = f[2];
    if (!parse_double(f[3], r.lower) || !parse_double(f[4], r.upper))
      throw bad("lower/upper: expected numbers");
    if (!parse_int(f[5], shifted)) throw bad("shifted: expected 0 or 1, got '" + f[5] + "'");
    r.shifted = shifted != 0;
    r.algorithm = f[6];
    if (!parse_int(f[7], r.runs)) throw bad("runs: expected an integer, got '" + f[7] + "'");
    double* stats[] = {&r.best, &r.mean, &r.median, &r.std, &r.worst};
    for (int i = 0; i < 5; ++i) {
      if (!parse_double(f[8 + i], *stats[i]))
        throw bad(fmt::format("field {}: expected a number, got '{}'", 9 + i, f[8 + i]));
    }
    if (!parse_int(f[13], r.exact_zeros) || !parse_int(f[14], r.below_threshold))
      throw bad("counts: expected integers");
    r.paper_best = f[15];
    r.paper_mean = f[16];
    r.paper_std = f[17];
    r.paper_zero_runs = f[18];
    rows.push_back(std::move(r));
  }
  if (lines.empty()) throw InputError(fmt::format("{}: error: empty file", path));
  return rows;
}

BenchSummaryInfo read_bench_summary(const std::filesystem::path& summary_json) {
  const std::string path = summary_json.string();
  // ordered_json keeps the options in the order the bench wrote them.
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(read_file(summary_json));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(fmt::format("{}: error: not valid JSON: {}", path, e.what()));
  }
  std::string key;
  try {
    BenchSummaryInfo info;
    key = "version";
    info.version = j.at("version").get<std::string>();
    key = "commit";
    info.commit = j.at("commit").get<std::string>();
    const auto& s = j.at(key = "settings");
    key = "settings.dimension";
    info.dimension = s.at("dimension").get<int>();
    key = "settings.population";
    info.population = s.at("population").get<int>();
    key = "settings.evaluations";
    info.evaluations = s.at("evaluations").get<std::uint64_t>();
    key = "settings.runs";
    info.runs = s.at("runs").get<int>();
    key = "settings.seed";
    info.seed = s.at("seed").get<std::uint64_t>();
    key = "settings.shifted";
    info.shifted = s.at("shifted").get<bool>();
    key = "settings.ablation";
    info.ablation = s.at("ablation").get<bool>();
    key = "algorithms";
    for (const auto& a : j.at("algorithms")) {
      BenchAlgorithmInfo alg;
      alg.label = a.at("label").get<std::string>();
      alg.id = a.at("id").get<std::string>();
      alg.name = a.at("name").get<std::string>();
      for (const auto& [name, value] : a.at("options").items())
        alg.options.emplace_back(name, scalar_text(value));
      info.algorithms.push_back(std::move(alg));
    }
    return info;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: error: {}: {}", path, key, e.what()));
  }
}

}  // namespace auvplan::report
