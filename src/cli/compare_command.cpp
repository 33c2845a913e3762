// SPDX-License-Identifier: MIT
// auvplan compare: visual and numeric regression of a result folder against a golden one.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/args.h"
#include "cli/commands.h"
#include "compare/folders.h"
#include "core/error.h"
#include "core/text.h"

namespace auvplan::cli {
namespace {

namespace fs = std::filesystem;

// --update takes an optional list, which the generic parser cannot express: it
// is taken out of the words here. "--update=LIST" names figures; a bare "--update" names the next
// word when that word is neither an option nor an existing folder (GOLDEN and NEW are folders),
// else means all.
struct UpdateRequest {
  bool requested = false;
  std::vector<std::string> names{};
};

std::vector<std::string> take_update(std::span<const std::string> args, UpdateRequest& update) {
  std::vector<std::string> rest;
  bool only_positionals = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& w = args[i];
    if (only_positionals || w == "--") {
      only_positionals = true;
      rest.push_back(w);
      continue;
    }
    if (w.rfind("--update=", 0) == 0) {
      update.requested = true;
      for (auto& n : split_list("update", w.substr(9))) update.names.push_back(n);
      continue;
    }
    if (w != "--update") {
      rest.push_back(w);
      continue;
    }
    update.requested = true;
    std::error_code ec;
    if (i + 1 < args.size() && !args[i + 1].empty() && args[i + 1][0] != '-' &&
        !fs::is_directory(args[i + 1], ec)) {
      for (auto& n : split_list("update", args[++i])) update.names.push_back(n);
    }
  }
  return rest;
}

double get_fraction(const Args& a, const std::string& name, double fallback, double lo, double hi) {
  const double v = a.get_double(name, fallback);
  if (v < lo || v > hi)
    throw UsageError(fmt::format("--{}: expected a number in [{}, {}], got {}", name, lo, hi, v));
  return v;
}

bool same_folder(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

}  // namespace

int run_compare_command(std::span<const std::string> args) {
  const compare::CompareOptions defaults;
  const auto& di = defaults.image;
  const CommandSpec spec(
      "compare", "auvplan compare GOLDEN_DIR NEW_DIR [options]",
      "Compares every figure (*.png) and result file (result.json, "
      "summary.json) of NEW_DIR with\n"
      "the file of the same relative path in GOLDEN_DIR. A figure passes when "
      "both images have the\n"
      "same size and the differences are within the limits below; a result "
      "file passes when every\n"
      "number agrees within the tolerances and everything else is equal, keys "
      "that change from run\n"
      "to run (timings, versions, commits, dates, paths; see --ignore) aside. "
      "Figures or result\n"
      "files in only one folder are failures. Writes OUT/index.html (golden | "
      "new | diff side by\n"
      "side), OUT/compare.json and OUT/diff/<figure>.diff.png for every "
      "failing figure, then prints\n"
      "a table.\n"
      "--update copies NEW files over GOLDEN ones after the comparison: with "
      "no names every failing\n"
      "or new-only entry, else the named ones (relative path, file name or "
      "glob, e.g.\n"
      "--update=tiny-ridge/terrain3d.png,'*.json'), and prints each file it "
      "copied.\n"
      "Exit status: 0 when everything passes (or every failure was updated), 1 "
      "when anything\n"
      "regressed, 2 for bad input (a missing folder, GOLDEN = NEW, an "
      "unreadable PNG or JSON).",
      {{.name = "output",
        .short_name = 'o',
        .value_name = "DIR",
        .help = "output folder (default NEW_DIR/compare)"},
       {.name = "update",
        .short_name = 0,
        .value_name = "[NAME,...]",
        .help = "bless: copy new files over golden ones (all failing ones when "
                "no names)"},
       {.name = "pixel-threshold",
        .short_name = 0,
        .value_name = "N",
        .help = fmt::format("a pixel differs when a channel changes by more "
                            "than N, 0-254 (default {})",
                            di.pixel_threshold)},
       {.name = "max-diff",
        .short_name = 0,
        .value_name = "N",
        .help = fmt::format("largest channel difference allowed, 0-255 (default {}: off)",
                            di.max_diff)},
       {.name = "max-share",
        .short_name = 0,
        .value_name = "F",
        .help = fmt::format("largest share of differing pixels, 0-1 (default {})", di.max_share)},
       {.name = "max-cluster",
        .short_name = 0,
        .value_name = "N",
        .help =
            fmt::format("largest blob of touching differing pixels (default {})", di.max_cluster)},
       {.name = "min-ssim",
        .short_name = 0,
        .value_name = "F",
        .help = fmt::format("smallest SSIM of the luminance, -1-1 (default {})", di.min_ssim)},
       {.name = "max-mean",
        .short_name = 0,
        .value_name = "F",
        .help = fmt::format("largest mean channel difference, 0-255 (default {})", di.max_mean)},
       {.name = "max-rms",
        .short_name = 0,
        .value_name = "F",
        .help = fmt::format("largest RMS channel difference, 0-255 (default {}: off)", di.max_rms)},
       {.name = "rel-tol",
        .short_name = 0,
        .value_name = "F",
        .help =
            fmt::format("relative tolerance of numbers (default {:g})", defaults.numbers.rel_tol)},
       {.name = "abs-tol",
        .short_name = 0,
        .value_name = "F",
        .help =
            fmt::format("absolute tolerance of numbers (default {:g})", defaults.numbers.abs_tol)},
       {.name = "ignore",
        .short_name = 0,
        .value_name = "KEY,...",
        .help = "more result keys to skip: key names or key paths, globs ('*' "
                "'?')"},
       {.name = "no-default-ignore",
        .short_name = 0,
        .value_name = "",
        .help = "do not skip the default keys (see compare.json "
                "'tolerances.ignore')"},
       {.name = "results",
        .short_name = 0,
        .value_name = "GLOB,...",
        .help = "file names compared as result files (default "
                "result.json,summary.json)"},
       {.name = "max-changes",
        .short_name = 0,
        .value_name = "N",
        .help = "changed values printed per result file (default 10; all are "
                "in compare.json)"},
       max_memory_option()});

  UpdateRequest update;
  const std::vector<std::string> words = take_update(args, update);
  const Args parsed = spec.parse(words, 2, 2);
  if (parsed.help_requested()) {
    std::fputs(spec.help().c_str(), stdout);
    return 0;
  }
  const fs::path golden_dir = parsed.positionals()[0];
  const fs::path new_dir = parsed.positionals()[1];
  const fs::path out_dir =
      parsed.has("output") ? fs::path(parsed.get("output", "")) : new_dir / "compare";
  if (same_folder(out_dir, golden_dir) || same_folder(out_dir, new_dir)) {
    throw UsageError(fmt::format("--output: {} is the golden or the new folder; choose another",
                                 out_dir.string()));
  }

  compare::CompareOptions options;
  auto& im = options.image;
  im.pixel_threshold =
      static_cast<int>(parsed.get_int("pixel-threshold", im.pixel_threshold, 0, 254));
  im.max_diff = static_cast<int>(parsed.get_int("max-diff", im.max_diff, 0, 255));
  im.max_share = get_fraction(parsed, "max-share", im.max_share, 0.0, 1.0);
  im.max_cluster = static_cast<int>(parsed.get_int("max-cluster", im.max_cluster, 0, 1 << 30));
  im.min_ssim = get_fraction(parsed, "min-ssim", im.min_ssim, -1.0, 1.0);
  im.max_mean = get_fraction(parsed, "max-mean", im.max_mean, 0.0, 255.0);
  im.max_rms = get_fraction(parsed, "max-rms", im.max_rms, 0.0, 255.0);
  options.numbers.rel_tol = get_fraction(parsed, "rel-tol", options.numbers.rel_tol, 0.0, 1e300);
  options.numbers.abs_tol = get_fraction(parsed, "abs-tol", options.numbers.abs_tol, 0.0, 1e300);
  if (parsed.flag("no-default-ignore")) options.numbers.ignore.clear();
  if (parsed.has("ignore")) {
    for (auto& p : split_list("ignore", parsed.get("ignore", "")))
      options.numbers.ignore.push_back(p);
  }
  if (parsed.has("results"))
    options.result_files = split_list("results", parsed.get("results", ""));
  const int max_changes = static_cast<int>(parsed.get_int("max-changes", 10, 0, 1 << 30));
  apply_max_memory(parsed);
  const std::string command = command_line("compare", args);
  options.exclude.push_back(out_dir);

  // Everything is read and every name checked before anything is written.
  compare::CompareReport result = compare::compare_folders(golden_dir, new_dir, options);
  std::vector<std::string> selected;
  if (update.requested) selected = compare::select_for_update(result, update.names);
  result.updated = selected;
  compare::write_compare_outputs(result, out_dir, command);
  std::string text = compare::compare_table(result, max_changes);
  if (update.requested) {
    compare::CompareReport copy = result;
    copy.updated.clear();
    compare::update_golden(copy, selected, command);
    if (selected.empty())
      text +=
          "update: nothing to copy (every entry passes; name files to "
          "refresh them)\n";
    for (const auto& name : selected) {
      text += fmt::format("updated: {} <- {}\n", (golden_dir / name).string(),
                          (new_dir / name).string());
    }
    for (const auto& f : result.figures) {
      if (f.status == compare::EntryStatus::kMissing) {
        text += fmt::format(
            "not removed: {} has no counterpart in {} (delete "
            "it by hand to bless that)\n",
            (golden_dir / f.name).string(), new_dir.string());
      }
    }
  }
  text += fmt::format("report: {}\n", (out_dir / "index.html").string());
  std::fputs(text.c_str(), stdout);

  const std::set<std::string> blessed(selected.begin(), selected.end());
  int remaining = 0;
  for (const auto& f : result.figures)
    remaining += f.status != compare::EntryStatus::kPass && !blessed.count(f.name);
  for (const auto& r : result.results)
    remaining += r.status != compare::EntryStatus::kPass && !blessed.count(r.name);
  return remaining == 0 ? 0 : 1;
}

}  // namespace auvplan::cli
