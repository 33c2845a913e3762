// SPDX-License-Identifier: MIT
#include "compare/folders.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/html.h"
#include "core/input_limits.h"
#include "core/output_folder.h"

namespace auvplan::compare {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr const char* kFormat = "auvplan.compare";
constexpr int kFormatVersion = 1;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// True for a compare.json this tool wrote: such folders are outputs, never inputs.
bool is_compare_output(const fs::path& dir) {
  const fs::path marker = dir / "compare.json";
  std::error_code ec;
  if (!fs::is_regular_file(marker, ec)) return false;
  try {
    const Json j = read_json_file<Json>(marker);
    return j.is_object() && j.value("format", "") == kFormat;
  } catch (const std::exception&) {
    return false;
  }
}

fs::path normalized(const fs::path& p) {
  std::error_code ec;
  fs::path abs = fs::weakly_canonical(fs::absolute(p), ec);
  return ec ? fs::absolute(p).lexically_normal() : abs;
}

struct Listing {
  std::set<std::string> figures;
  std::set<std::string> results;
};

// Every figure and result file under `root`, by relative path with '/' separators. Hidden folders,
// excluded folders, compare outputs and temporary files of an interrupted atomic write are skipped.
Listing list_folder(const fs::path& root, const std::vector<fs::path>& excluded,
                    const std::vector<std::string>& result_globs) {
  Listing out;
  std::error_code ec;
  fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec);
  if (ec)
    throw InputError(fmt::format("{}: error: cannot list folder: {}", root.string(), ec.message()));
  for (; it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec)
      throw InputError(
          fmt::format("{}: error: cannot list folder: {}", root.string(), ec.message()));
    const fs::path& path = it->path();
    const std::string file = path.filename().string();
    if (it->is_directory(ec)) {
      const fs::path norm = normalized(path);
      const bool skip = (!file.empty() && file[0] == '.') ||
                        std::find(excluded.begin(), excluded.end(), norm) != excluded.end() ||
                        is_compare_output(path);
      if (skip) it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file(ec) || file.find(".tmp-") != std::string::npos) continue;
    const std::string rel = path.lexically_relative(root).generic_string();
    if (lower(path.extension().string()) == ".png") {
      out.figures.insert(rel);
    } else if (std::any_of(result_globs.begin(), result_globs.end(),
                           [&](const std::string& g) { return glob_match(g, file); })) {
      out.results.insert(rel);
    }
  }
  return out;
}

void check_folder(const fs::path& dir, const char* role) {
  std::error_code ec;
  if (!fs::exists(dir, ec))
    throw InputError(fmt::format("{}: error: {} folder does not exist", dir.string(), role));
  if (!fs::is_directory(dir, ec))
    throw InputError(fmt::format("{}: error: {} is not a folder", dir.string(), role));
}

std::vector<uint8_t> read_bytes(const fs::path& p) {
  const std::string s = read_file(p);
  return {s.begin(), s.end()};
}

// Status as the table shows it: failures in capitals so they stand out in a log.
std::string table_status(EntryStatus status) {
  std::string s = to_string(status);
  if (status != EntryStatus::kPass) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  }
  return s;
}

std::string size_text(int w, int h) { return fmt::format("{}x{}", w, h); }

Json metrics_json(const FigureResult& f) {
  const ImageMetrics& m = f.metrics;
  Json j;
  j["golden_size"] = {m.golden_width, m.golden_height};
  j["new_size"] = {m.actual_width, m.actual_height};
  j["size_match"] = m.size_match;
  j["max_diff"] = m.max_diff;
  j["differing_pixels"] = m.differing_pixels;
  j["share"] = m.share;
  j["largest_cluster"] = m.largest_cluster;
  j["mean"] = m.mean;
  j["rms"] = m.rms;
  j["ssim"] = m.ssim;
  return j;
}

std::string change_line(const ValueChange& c) {
  if (c.kind == "missing") return fmt::format("{}: only in golden ({})", c.path, c.golden);
  if (c.kind == "extra") return fmt::format("{}: only in new ({})", c.path, c.actual);
  if (c.kind == "type")
    return fmt::format("{}: type changed from {} to {}", c.path, c.golden, c.actual);
  if (c.abs_diff > 0.0 || c.rel_diff > 0.0) {
    return fmt::format("{}: {} -> {} (abs {:.3g}, rel {:.3g})", c.path, c.golden, c.actual,
                       c.abs_diff, c.rel_diff);
  }
  return fmt::format("{}: {} -> {}", c.path, c.golden, c.actual);
}

}  // namespace

std::string to_string(EntryStatus status) {
  switch (status) {
    case EntryStatus::kPass:
      return "pass";
    case EntryStatus::kFail:
      return "fail";
    case EntryStatus::kMissing:
      return "missing";
    case EntryStatus::kExtra:
      return "extra";
  }
  return "unknown";
}

void CompareOptions::validate() const {
  image.validate();
  ssim.validate();
  numbers.validate();
  for (const auto& g : result_files) {
    if (g.empty()) throw std::invalid_argument("compare.result_files: empty pattern");
  }
}

int CompareReport::failures() const {
  int n = 0;
  for (const auto& f : figures) n += f.status != EntryStatus::kPass;
  for (const auto& r : results) n += r.status != EntryStatus::kPass;
  return n;
}

std::string diff_file_name(const std::string& name) {
  std::string stem = name;
  if (stem.size() >= 4 && lower(stem.substr(stem.size() - 4)) == ".png")
    stem.resize(stem.size() - 4);
  return "diff/" + stem + ".diff.png";
}

std::string replaced_file_name(const std::string& name) { return "replaced/" + name; }

CompareReport compare_folders(const fs::path& golden_dir, const fs::path& new_dir,
                              const CompareOptions& options) {
  options.validate();
  check_folder(golden_dir, "golden");
  check_folder(new_dir, "new");
  std::error_code ec;
  if (fs::equivalent(golden_dir, new_dir, ec)) {
    throw InputError(fmt::format("{}: error: golden and new are the same folder ({})",
                                 new_dir.string(), golden_dir.string()));
  }
  std::vector<fs::path> excluded;
  for (const auto& p : options.exclude) excluded.push_back(normalized(p));
  const Listing golden = list_folder(golden_dir, excluded, options.result_files);
  const Listing fresh = list_folder(new_dir, excluded, options.result_files);
  if (golden.figures.empty() && golden.results.empty() && fresh.figures.empty() &&
      fresh.results.empty()) {
    throw InputError(
        fmt::format("{}: error: nothing to compare: neither it nor {} holds a "
                    "figure (*.png) or a result file",
                    golden_dir.string(), new_dir.string()));
  }

  CompareReport report;
  report.golden_dir = golden_dir;
  report.new_dir = new_dir;
  report.options = options;

  std::set<std::string> figure_names = golden.figures;
  figure_names.insert(fresh.figures.begin(), fresh.figures.end());
  for (const auto& name : figure_names) {
    FigureResult f;
    f.name = name;
    const bool in_g = golden.figures.count(name) > 0, in_n = fresh.figures.count(name) > 0;
    // Every PNG is decoded, even unpaired ones: an unreadable file is bad input wherever it is.
    const render::Image g = in_g ? render::read_png(golden_dir / name) : render::Image();
    const render::Image n = in_n ? render::read_png(new_dir / name) : render::Image();
    if (!in_n) {
      f.status = EntryStatus::kMissing;
      f.metrics.golden_width = g.width();
      f.metrics.golden_height = g.height();
    } else if (!in_g) {
      f.status = EntryStatus::kExtra;
      f.metrics.actual_width = n.width();
      f.metrics.actual_height = n.height();
    } else {
      f.metrics = compare_images(g, n, options.image.pixel_threshold, options.ssim);
      f.verdict = judge(f.metrics, options.image);
      f.status = f.verdict.pass ? EntryStatus::kPass : EntryStatus::kFail;
      if (!f.verdict.pass) {
        f.diff = diff_image(g, n, options.image.pixel_threshold);
        f.diff_file = diff_file_name(name);
      }
    }
    report.figures.push_back(std::move(f));
  }

  std::set<std::string> result_names = golden.results;
  result_names.insert(fresh.results.begin(), fresh.results.end());
  for (const auto& name : result_names) {
    ResultFileResult r;
    r.name = name;
    const bool in_g = golden.results.count(name) > 0, in_n = fresh.results.count(name) > 0;
    const std::string g = in_g ? read_file(golden_dir / name) : "{}";
    const std::string n = in_n ? read_file(new_dir / name) : "{}";
    // Parsed even when unpaired, so malformed JSON is reported as bad input in either folder.
    r.comparison = compare_json(g, n, options.numbers, (golden_dir / name).string(),
                                (new_dir / name).string());
    if (!in_n) {
      r.status = EntryStatus::kMissing;
      r.comparison = {};
    } else if (!in_g) {
      r.status = EntryStatus::kExtra;
      r.comparison = {};
    } else {
      r.status = r.comparison.pass() ? EntryStatus::kPass : EntryStatus::kFail;
    }
    report.results.push_back(std::move(r));
  }
  return report;
}

std::string compare_table(const CompareReport& report, int max_changes) {
  std::string out;
  std::size_t width = 6;
  for (const auto& f : report.figures) width = std::max(width, f.name.size());
  for (const auto& r : report.results) width = std::max(width, r.name.size());
  int counts[4] = {0, 0, 0, 0};
  if (!report.figures.empty()) {
    out += fmt::format("{:<8} {:<{}} {:>9} {:>4} {:>9} {:>7} {:>6} {:>7} {:>8}\n", "status",
                       "figure", width, "size", "max", "differ%", "cluster", "mean", "rms", "ssim");
  }
  for (const auto& f : report.figures) {
    ++counts[static_cast<int>(f.status)];
    const auto& m = f.metrics;
    const std::string status = table_status(f.status);
    if (f.status == EntryStatus::kMissing) {
      out += fmt::format("{:<8} {:<{}} {:>9}  only in golden\n", status, f.name, width,
                         size_text(m.golden_width, m.golden_height));
      continue;
    }
    if (f.status == EntryStatus::kExtra) {
      out += fmt::format("{:<8} {:<{}} {:>9}  only in new\n", status, f.name, width,
                         size_text(m.actual_width, m.actual_height));
      continue;
    }
    if (!m.size_match) {
      out += fmt::format("{:<8} {:<{}} {:>9}  {}\n", status, f.name, width,
                         size_text(m.actual_width, m.actual_height), f.verdict.reasons.front());
      continue;
    }
    out += fmt::format("{:<8} {:<{}} {:>9} {:>4} {:>9.4f} {:>7} {:>6.3f} {:>7.3f} {:>8.5f}", status,
                       f.name, width, size_text(m.actual_width, m.actual_height), m.max_diff,
                       100.0 * m.share, m.largest_cluster, m.mean, m.rms, m.ssim);
    for (std::size_t i = 0; i < f.verdict.reasons.size(); ++i) {
      out += (i == 0 ? "  " : "; ") + f.verdict.reasons[i];
    }
    out += "\n";
  }
  int rcounts[4] = {0, 0, 0, 0};
  if (!report.results.empty()) {
    out += fmt::format("{:<8} {:<{}} values\n", "status", "result file", width);
  }
  for (const auto& r : report.results) {
    ++rcounts[static_cast<int>(r.status)];
    switch (r.status) {
      case EntryStatus::kMissing:
        out += fmt::format("{:<8} {:<{}} only in golden\n", table_status(r.status), r.name, width);
        break;
      case EntryStatus::kExtra:
        out += fmt::format("{:<8} {:<{}} only in new\n", table_status(r.status), r.name, width);
        break;
      case EntryStatus::kPass:
        out += fmt::format("{:<8} {:<{}} {} compared, {} ignored keys\n", "pass", r.name, width,
                           r.comparison.compared, r.comparison.ignored);
        break;
      case EntryStatus::kFail: {
        const auto& c = r.comparison;
        out += fmt::format(
            "{:<8} {:<{}} {} differences in {} compared values, "
            "{} ignored keys\n",
            "FAIL", r.name, width, c.changes.size(), c.compared, c.ignored);
        const std::size_t shown =
            std::min(c.changes.size(), static_cast<std::size_t>(std::max(0, max_changes)));
        for (std::size_t i = 0; i < shown; ++i)
          out += "           " + change_line(c.changes[i]) + "\n";
        if (shown < c.changes.size()) {
          out += fmt::format("           ... and {} more (see compare.json)\n",
                             c.changes.size() - shown);
        }
        break;
      }
    }
  }
  out += fmt::format(
      "compare: {} figures ({} pass, {} fail, {} missing, {} "
      "extra), {} result files ({} pass, {} fail, "
      "{} missing, {} extra): {}\n",
      report.figures.size(), counts[0], counts[1], counts[2], counts[3], report.results.size(),
      rcounts[0], rcounts[1], rcounts[2], rcounts[3], report.pass() ? "PASS" : "FAIL");
  return out;
}

std::string compare_summary_json(const CompareReport& report) {
  Json j;
  j["format"] = kFormat;
  j["format_version"] = kFormatVersion;
  j["golden"] = report.golden_dir.string();
  j["new"] = report.new_dir.string();
  j["pass"] = report.pass();
  j["failures"] = report.failures();
  const auto& o = report.options;
  j["tolerances"] = {{"pixel_threshold", o.image.pixel_threshold},
                     {"max_diff", o.image.max_diff},
                     {"max_share", o.image.max_share},
                     {"max_cluster", o.image.max_cluster},
                     {"min_ssim", o.image.min_ssim},
                     {"max_mean", o.image.max_mean},
                     {"max_rms", o.image.max_rms},
                     {"ssim_window", o.ssim.window},
                     {"ssim_sigma", o.ssim.sigma},
                     {"rel_tol", o.numbers.rel_tol},
                     {"abs_tol", o.numbers.abs_tol},
                     {"ignore", o.numbers.ignore},
                     {"result_files", o.result_files}};
  Json figs = Json::array();
  for (const auto& f : report.figures) {
    Json e;
    e["name"] = f.name;
    e["status"] = to_string(f.status);
    e["metrics"] = metrics_json(f);
    e["reasons"] = f.verdict.reasons;
    e["diff"] = f.diff_file.empty() ? Json(nullptr) : Json(f.diff_file);
    figs.push_back(std::move(e));
  }
  j["figures"] = std::move(figs);
  Json results = Json::array();
  for (const auto& r : report.results) {
    Json e;
    e["name"] = r.name;
    e["status"] = to_string(r.status);
    e["compared"] = r.comparison.compared;
    e["ignored"] = r.comparison.ignored;
    Json changes = Json::array();
    for (const auto& c : r.comparison.changes) {
      Json cj = {{"path", c.path}, {"kind", c.kind}, {"golden", c.golden}, {"new", c.actual}};
      if (c.abs_diff > 0.0 || c.rel_diff > 0.0) {
        cj["abs_diff"] = c.abs_diff;
        cj["rel_diff"] = c.rel_diff;
      }
      changes.push_back(std::move(cj));
    }
    e["changes"] = std::move(changes);
    results.push_back(std::move(e));
  }
  j["results"] = std::move(results);
  j["updated"] = report.updated;
  return j.dump(2) + "\n";
}

std::string compare_html(const CompareReport& report, const fs::path& out_dir) {
  const fs::path out_abs = normalized(out_dir);
  auto link = [&](const fs::path& file) {
    return url_path(normalized(file).lexically_relative(out_abs).generic_string());
  };
  const std::set<std::string> blessed(report.updated.begin(), report.updated.end());
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\" "
       "/>\n";
  h += fmt::format("<title>auvplan compare: {}</title>\n", report.pass() ? "pass" : "FAIL");
  h += R"(<style>
body { font-family: sans-serif; margin: 1.5em; color: #222; }
table { border-collapse: collapse; margin-bottom: 1.5em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.pass { color: #1a7f37; font-weight: bold; }
.fail, .missing, .extra { color: #c62828; font-weight: bold; }
.panes { display: flex; gap: 1em; flex-wrap: wrap; align-items: flex-start; }
.panes figure { margin: 0; }
.panes img { max-width: 32vw; border: 1px solid #999; image-rendering: pixelated; }
figcaption { font-size: 0.9em; color: #555; }
code { background: #f4f4f4; padding: 0 0.2em; }
</style>
</head>
<body>
)";
  h += fmt::format("<h1>Visual regression: <span class=\"{}\">{}</span></h1>\n",
                   report.pass() ? "pass" : "fail", report.pass() ? "pass" : "FAIL");
  h += fmt::format(
      "<p>golden <code>{}</code>, new <code>{}</code>; {} of {} "
      "entries not passing.</p>\n",
      html_escape(report.golden_dir.string()), html_escape(report.new_dir.string()),
      report.failures(), report.figures.size() + report.results.size());
  const auto& t = report.options.image;
  h += fmt::format(
      "<p>A pixel differs when a channel changes by more than {}. "
      "Limits: max diff {}, differing pixels "
      "{:.4f}%, cluster {} px, SSIM {:.4f}, mean diff {:.2f}, RMS "
      "{:.2f}; numbers rel {:g}, abs {:g}.</p>\n",
      t.pixel_threshold, t.max_diff, 100.0 * t.max_share, t.max_cluster, t.min_ssim, t.max_mean,
      t.max_rms, report.options.numbers.rel_tol, report.options.numbers.abs_tol);
  if (!report.updated.empty()) {
    h += "<p>Blessed (copied from new over golden):</p>\n<ul>\n";
    for (const auto& u : report.updated) h += "<li><code>" + html_escape(u) + "</code></li>\n";
    h += "</ul>\n";
  }
  if (!report.figures.empty()) {
    h += "<h2>Figures</h2>\n<table>\n<tr><th>figure</th><th>status</"
         "th><th>size</th><th>max</th>"
         "<th>differ "
         "%</th><th>cluster</th><th>mean</th><th>RMS</th><th>SSIM</th><th>why</"
         "th></tr>\n";
    for (const auto& f : report.figures) {
      const auto& m = f.metrics;
      const std::string st = to_string(f.status);
      const std::string name =
          f.status == EntryStatus::kPass
              ? html_escape(f.name)
              : fmt::format("<a href=\"#{}\">{}</a>", url_path(f.name), html_escape(f.name));
      if (f.status == EntryStatus::kMissing || f.status == EntryStatus::kExtra) {
        h += fmt::format(
            "<tr><td>{}</td><td class=\"{}\">{}</td><td "
            "colspan=\"8\">{}</td></tr>\n",
            name, st, st, f.status == EntryStatus::kMissing ? "only in golden" : "only in new");
        continue;
      }
      std::string why;
      for (const auto& r : f.verdict.reasons) why += (why.empty() ? "" : "; ") + html_escape(r);
      h += fmt::format(
          "<tr><td>{}</td><td class=\"{}\">{}</td><td>{}</td><td "
          "class=\"num\">{}</td><td class=\"num\">{:.4f}</td>"
          "<td class=\"num\">{}</td><td "
          "class=\"num\">{:.3f}</td><td class=\"num\">{:.3f}</td>"
          "<td class=\"num\">{:.5f}</td><td>{}</td></tr>\n",
          name, st, st, size_text(m.actual_width, m.actual_height), m.max_diff, 100.0 * m.share,
          m.largest_cluster, m.mean, m.rms, m.ssim, why);
    }
    h += "</table>\n";
  }
  if (!report.results.empty()) {
    h += "<h2>Result "
         "files</h2>\n<table>\n<tr><th>file</th><th>status</th><th>compared</"
         "th><th>ignored</th>"
         "<th>changes</th></tr>\n";
    for (const auto& r : report.results) {
      const std::string st = to_string(r.status);
      h += fmt::format(
          "<tr><td>{}</td><td class=\"{}\">{}</td><td "
          "class=\"num\">{}</td><td class=\"num\">{}</td><td>",
          html_escape(r.name), st, st, r.comparison.compared, r.comparison.ignored);
      if (r.status == EntryStatus::kMissing) h += "only in golden";
      if (r.status == EntryStatus::kExtra) h += "only in new";
      if (!r.comparison.changes.empty()) {
        h += "<ul>";
        for (const auto& c : r.comparison.changes)
          h += "<li><code>" + html_escape(change_line(c)) + "</code></li>";
        h += "</ul>";
      }
      h += "</td></tr>\n";
    }
    h += "</table>\n";
  }
  for (const auto& f : report.figures) {
    if (f.status == EntryStatus::kPass) continue;
    h += fmt::format(
        "<h3 id=\"{}\">{} <span class=\"{}\">{}</span></h3>\n<div "
        "class=\"panes\">\n",
        url_path(f.name), html_escape(f.name), to_string(f.status), to_string(f.status));
    auto pane = [&](const std::string& caption, const std::string& src) {
      h += fmt::format(
          "<figure><img src=\"{}\" alt=\"{}\" "
          "/><figcaption>{}</figcaption></figure>\n",
          src, html_escape(caption), html_escape(caption));
    };
    if (f.status != EntryStatus::kExtra) {
      // A blessed golden is overwritten after this page is written: show the copy kept beside it.
      if (blessed.count(f.name)) {
        pane("golden (replaced by new)", url_path(replaced_file_name(f.name)));
      } else {
        pane("golden", link(report.golden_dir / f.name));
      }
    }
    if (f.status != EntryStatus::kMissing) pane("new", link(report.new_dir / f.name));
    if (!f.diff_file.empty()) pane("diff", url_path(f.diff_file));
    h += "</div>\n";
  }
  h += "</body>\n</html>\n";
  return h;
}

void write_compare_outputs(const CompareReport& report, const fs::path& out_dir,
                           const std::string& command) {
  // A new folder as a whole: the diff images of an earlier comparison (recorded in its manifest)
  // are not carried over, so none of them can sit beside the new page and mislead.
  FolderTransaction tx = FolderTransaction::begin(out_dir, {.command = command});
  const fs::path& dir = tx.staging();
  for (const auto& f : report.figures) {
    if (!f.diff_file.empty()) render::write_png(dir / f.diff_file, f.diff);
  }
  const std::set<std::string> blessed(report.updated.begin(), report.updated.end());
  for (const auto& f : report.figures) {
    if (!blessed.count(f.name) || f.status == EntryStatus::kExtra) continue;
    const std::vector<uint8_t> bytes = read_bytes(report.golden_dir / f.name);
    write_file_atomically(dir / replaced_file_name(f.name),
                          std::span<const unsigned char>(bytes.data(), bytes.size()));
  }
  write_file_atomically(dir / "compare.json", compare_summary_json(report));
  // Links are relative to where the page will be, not to the staging folder.
  write_file_atomically(dir / "index.html", compare_html(report, out_dir));
  tx.commit();
}

std::vector<std::string> select_for_update(const CompareReport& report,
                                           const std::vector<std::string>& names) {
  // Entries in report order: figures, then result files.
  std::vector<std::pair<std::string, EntryStatus>> entries;
  for (const auto& f : report.figures) entries.emplace_back(f.name, f.status);
  for (const auto& r : report.results) entries.emplace_back(r.name, r.status);
  std::set<std::string> chosen;
  if (names.empty()) {
    for (const auto& [name, status] : entries) {
      if (status == EntryStatus::kFail || status == EntryStatus::kExtra) chosen.insert(name);
    }
  }
  for (const auto& want : names) {
    bool any = false, only_missing = true;
    for (const auto& [name, status] : entries) {
      const std::string file = fs::path(name).filename().string();
      if (name != want && file != want && !glob_match(want, name)) continue;
      any = true;
      if (status == EntryStatus::kMissing) continue;
      only_missing = false;
      chosen.insert(name);
    }
    if (!any)
      throw InputError(
          fmt::format("--update: '{}' matches no compared figure or result file", want));
    if (only_missing) {
      throw InputError(
          fmt::format("--update: '{}' exists only in the golden folder; nothing to copy "
                      "(delete it by hand to bless its removal)",
                      want));
    }
  }
  std::vector<std::string> out;
  for (const auto& [name, status] : entries) {
    if (chosen.count(name)) out.push_back(name);
  }
  return out;
}

void update_golden(CompareReport& report, const std::vector<std::string>& selected,
                   const std::string& command) {
  if (selected.empty()) return;
  FolderTransaction tx = FolderTransaction::begin(
      report.golden_dir, {.carry_outputs = true, .command = command, .record_manifest = false});
  for (const auto& name : selected) {
    const std::vector<uint8_t> bytes = read_bytes(report.new_dir / name);
    write_file_atomically(tx.staging() / name,
                          std::span<const unsigned char>(bytes.data(), bytes.size()));
  }
  tx.commit();
  report.updated.insert(report.updated.end(), selected.begin(), selected.end());
}

}  // namespace auvplan::compare
