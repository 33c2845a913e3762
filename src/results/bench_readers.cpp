// SPDX-License-Identifier: MIT
#include "results/bench_readers.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/input_limits.h"
#include "core/text.h"

namespace auvplan::results {
namespace {

constexpr const char* kTracesHeader = "algorithm,function,range,run,evaluations,best";
// traces.csv groups, in the paper's order.
const char* const kFunctions[] = {"sphere",   "rosenbrock", "rastrigin",
                                  "griewank", "ackley",     "zakharov"};
const char* const kRanges[] = {"small", "wide"};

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

// An int-valued setting: nlohmann's get<int>() would convert 1e300 or 2^40 without a word (and a
// float out of range is undefined behaviour).
int checked_int(const nlohmann::ordered_json& v) {
  if (!v.is_number_integer())
    throw nlohmann::json::type_error::create(302, "expected an integer, got " + excerpt(v.dump()),
                                             &v);
  if (v.is_number_unsigned()
          ? v.get<std::uint64_t>() > 2147483647u
          : (v.get<std::int64_t>() < -2147483647 - 1 || v.get<std::int64_t>() > 2147483647)) {
    throw nlohmann::json::out_of_range::create(406, "expected a 32-bit integer, got " + v.dump(),
                                               &v);
  }
  return static_cast<int>(v.get<std::int64_t>());
}

// A count or seed: a non-negative integer (get<std::uint64_t>() of -1 or 1e300 would wrap or be
// undefined behaviour).
std::uint64_t checked_u64(const nlohmann::ordered_json& v) {
  if (!v.is_number_unsigned()) {
    throw nlohmann::json::type_error::create(
        302, "expected a non-negative integer, got " + excerpt(v.dump()), &v);
  }
  return v.get<std::uint64_t>();
}

// The records of a CSV file; a malformed quote is an InputError "PATH:LINE:COL: error: …".
std::vector<csv::Record> read_records(const std::filesystem::path& file) {
  try {
    const std::string text = read_file(file);
    check_csv_size(text, file.string());
    return csv::parse(text);
  } catch (const csv::ParseError& e) {
    throw InputError(
        fmt::format("{}:{}:{}: error: {}", file.string(), e.line(), e.column(), e.what()));
  }
}

// The fields of a record joined as they were written (for "got '…'" messages).
std::string joined(const csv::Record& r) {
  std::string out;
  for (const auto& f : r.fields) out += (out.empty() ? "" : ",") + f;
  return out;
}

}  // namespace

std::vector<BenchTableRow> read_bench_tables(const std::filesystem::path& tables_csv) {
  const std::string path = tables_csv.string();
  const std::vector<csv::Record> records = read_records(tables_csv);
  if (records.empty()) throw InputError(fmt::format("{}: error: empty file", path));
  if (joined(records[0]) != kTablesHeader) {
    throw InputError(fmt::format("{}:{}: error: not a bench tables.csv (header {})", path,
                                 records[0].line, quoted_excerpt(joined(records[0]))));
  }
  std::vector<BenchTableRow> rows;
  for (std::size_t index = 1; index < records.size(); ++index) {
    const auto& f = records[index].fields;
    const std::size_t line_no = records[index].line;
    auto bad = [&](const std::string& what) {
      return InputError(fmt::format("{}:{}: error: {}", path, line_no, what));
    };
    if (f.size() != 19) throw bad(fmt::format("expected 19 fields, got {}", f.size()));
    BenchTableRow r;
    int shifted = 0;
    if (!parse_int(f[0], r.table) || (r.table != 2 && r.table != 4))
      throw bad("table: expected 2 or 4, got " + quoted_excerpt(f[0]));
    r.range = f[1];
    r.function = f[2];
    if (!parse_double(f[3], r.lower) || !parse_double(f[4], r.upper))
      throw bad("lower/upper: expected numbers");
    if (!parse_int(f[5], shifted))
      throw bad("shifted: expected 0 or 1, got " + quoted_excerpt(f[5]));
    r.shifted = shifted != 0;
    r.algorithm = f[6];
    if (!parse_int(f[7], r.runs))
      throw bad("runs: expected an integer, got " + quoted_excerpt(f[7]));
    double* stats[] = {&r.best, &r.mean, &r.median, &r.std, &r.worst};
    for (int i = 0; i < 5; ++i) {
      if (!parse_double(f[8 + i], *stats[i]))
        throw bad(
            fmt::format("field {}: expected a number, got {}", 9 + i, quoted_excerpt(f[8 + i])));
    }
    if (!parse_int(f[13], r.exact_zeros) || !parse_int(f[14], r.below_threshold))
      throw bad("counts: expected integers");
    r.paper_best = f[15];
    r.paper_mean = f[16];
    r.paper_std = f[17];
    r.paper_zero_runs = f[18];
    rows.push_back(std::move(r));
  }
  return rows;
}

BenchSummaryInfo read_bench_summary(const std::filesystem::path& summary_json) {
  const std::string path = summary_json.string();
  // ordered_json keeps the options in the order the bench wrote them.
  const auto j = read_json_file<nlohmann::ordered_json>(summary_json);
  std::string key;
  try {
    BenchSummaryInfo info;
    key = "version";
    info.version = j.at("version").get<std::string>();
    key = "commit";
    info.commit = j.at("commit").get<std::string>();
    const auto& s = j.at(key = "settings");
    key = "settings.dimension";
    info.dimension = checked_int(s.at("dimension"));
    key = "settings.population";
    info.population = checked_int(s.at("population"));
    key = "settings.evaluations";
    info.evaluations = checked_u64(s.at("evaluations"));
    key = "settings.runs";
    info.runs = checked_int(s.at("runs"));
    key = "settings.seed";
    info.seed = checked_u64(s.at("seed"));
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
    throw InputError(fmt::format("{}: error: {}: {}", path, key, excerpt(e.what(), 300)));
  }
}

std::vector<BenchTraces> read_bench_traces(const std::filesystem::path& traces_csv) {
  const std::string file = traces_csv.string();
  // (function, range) → label → run → trace, with labels kept in order of first appearance.
  std::map<std::pair<int, int>,
           std::vector<std::pair<std::string, std::map<long, std::vector<optim::TracePoint>>>>>
      groups;
  const std::vector<csv::Record> records = read_records(traces_csv);
  if (records.empty()) throw InputError(fmt::format("{}: error: the file is empty", file));
  if (joined(records[0]) != kTracesHeader) {
    throw InputError(fmt::format("{}:{}: error: expected the header '{}', got {}", file,
                                 records[0].line, kTracesHeader,
                                 quoted_excerpt(joined(records[0]))));
  }
  for (std::size_t index = 1; index < records.size(); ++index) {
    const std::vector<std::string>& f = records[index].fields;
    const std::size_t line_no = records[index].line;
    if (f.size() != 6) {
      throw InputError(
          fmt::format("{}:{}: error: expected 6 fields, got {}", file, line_no, f.size()));
    }
    int fi = -1, ri = -1;
    for (int k = 0; k < 6; ++k) fi = f[1] == kFunctions[k] ? k : fi;
    for (int k = 0; k < 2; ++k) ri = f[2] == kRanges[k] ? k : ri;
    if (fi < 0)
      throw InputError(fmt::format("{}:{}: error: function: unknown value {}", file, line_no,
                                   quoted_excerpt(f[1])));
    if (ri < 0)
      throw InputError(fmt::format("{}:{}: error: range: unknown value {} (expected small or wide)",
                                   file, line_no, quoted_excerpt(f[2])));
    long run = 0;
    std::uint64_t evals = 0;
    const auto r1 = std::from_chars(f[3].data(), f[3].data() + f[3].size(), run);
    if (r1.ec != std::errc() || r1.ptr != f[3].data() + f[3].size() || run < 0) {
      throw InputError(fmt::format("{}:{}: error: run: expected a non-negative integer, got {}",
                                   file, line_no, quoted_excerpt(f[3])));
    }
    const auto r2 = std::from_chars(f[4].data(), f[4].data() + f[4].size(), evals);
    if (r2.ec != std::errc() || r2.ptr != f[4].data() + f[4].size()) {
      throw InputError(
          fmt::format("{}:{}: error: evaluations: expected a non-negative integer, got {}", file,
                      line_no, quoted_excerpt(f[4])));
    }
    char* stop = nullptr;
    const double best = std::strtod(f[5].c_str(), &stop);
    if (f[5].empty() || stop != f[5].c_str() + f[5].size()) {
      throw InputError(fmt::format("{}:{}: error: best: expected a number, got {}", file, line_no,
                                   quoted_excerpt(f[5])));
    }
    if (f[0].empty())
      throw InputError(
          fmt::format("{}:{}: error: algorithm: expected a label, got ''", file, line_no));
    auto& labels = groups[{ri, fi}];
    auto it =
        std::find_if(labels.begin(), labels.end(), [&](const auto& e) { return e.first == f[0]; });
    if (it == labels.end()) {
      labels.emplace_back(f[0], std::map<long, std::vector<optim::TracePoint>>{});
      it = std::prev(labels.end());
    }
    auto& trace = it->second[run];
    if (!trace.empty() && trace.back().evaluations > evals) {
      throw InputError(
          fmt::format("{}:{}: error: evaluations: expected >= {} (rows of a run in order), got {}",
                      file, line_no, trace.back().evaluations, evals));
    }
    trace.push_back({evals, best});
  }

  std::vector<BenchTraces> out;
  for (auto& [key, labels] : groups) {
    BenchTraces group;
    group.range = kRanges[key.first];
    group.function = kFunctions[key.second];
    for (auto& [label, runs] : labels) {
      std::vector<std::vector<optim::TracePoint>> traces;
      for (auto& [run, trace] : runs) traces.push_back(std::move(trace));
      group.labels.emplace_back(label, std::move(traces));
    }
    out.push_back(std::move(group));
  }
  return out;
}

}  // namespace auvplan::results
