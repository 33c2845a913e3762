// SPDX-License-Identifier: MIT
// `auvplan compare`: pairs the figures (*.png) and result files (result.json, summary.json) of a
// golden folder and a new folder by relative path, compares each pair, and writes what a person
// needs to see what changed: a diff image per failing figure, an HTML page (golden | new | diff)
// and a JSON summary.
//
// Output folder layout (format "auvplan.compare", version 1):
//
//   OUT/index.html                self-contained page: inline CSS, images by relative path
//   OUT/compare.json              every metric, verdict and changed value
//   OUT/diff/<figure>.diff.png    heat map of the difference, for every failing figure
//   OUT/replaced/<figure>         with --update: the golden image before it was overwritten
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "compare/image.h"
#include "compare/json.h"
#include "render/image.h"

namespace auvplan::compare {

/// Everything a folder comparison can be told.
struct CompareOptions {
  ImageTolerances image{};     ///< figure verdicts
  SsimOptions ssim{};          ///< SSIM window and constants
  NumberTolerances numbers{};  ///< result-file verdicts and ignored keys
  /// File-name globs of the result files compared as JSON (matched against the file name only).
  std::vector<std::string> result_files{"result.json", "summary.json"};
  /// Folders left out of the pairing (absolute or relative to the working directory), e.g. the
  /// output folder when it lies inside NEW. Folders holding a compare.json written by this tool are
  /// always left out.
  std::vector<std::filesystem::path> exclude{};

  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

/// Outcome of one paired file.
enum class EntryStatus {
  kPass,     ///< within tolerances
  kFail,     ///< outside tolerances
  kMissing,  ///< in GOLDEN only
  kExtra,    ///< in NEW only
};

/// "pass", "fail", "missing", "extra".
std::string to_string(EntryStatus status);

/// One figure.
struct FigureResult {
  std::string name;  ///< relative path with '/' separators, "tiny-ridge/terrain.png"
  EntryStatus status = EntryStatus::kPass;
  ImageMetrics metrics{};   ///< meaningful for kPass and kFail
  ImageVerdict verdict{};   ///< reasons of a kFail
  render::Image diff{};     ///< diff image of a kFail, empty otherwise
  std::string diff_file{};  ///< where write_compare_outputs() puts `diff`,
                            ///< relative to OUT
};

/// One result file.
struct ResultFileResult {
  std::string name;  ///< relative path, "tiny-ridge/result.json"
  EntryStatus status = EntryStatus::kPass;
  JsonComparison comparison{};
};

/// Everything a comparison found.
struct CompareReport {
  std::filesystem::path golden_dir;
  std::filesystem::path new_dir;
  CompareOptions options{};
  std::vector<FigureResult> figures{};      ///< sorted by name
  std::vector<ResultFileResult> results{};  ///< sorted by name
  std::vector<std::string> updated{};       ///< files copied by update_golden(), in order

  /// Number of entries (figures and result files) that are not kPass.
  int failures() const;
  bool pass() const { return failures() == 0; }
};

/// Pairs and compares every figure and result file of `golden_dir` and `new_dir`. Reads all input
/// and writes nothing. Throws InputError ("PATH: error: …") when a folder is missing or not a
/// folder, when both name the same folder, when neither holds anything to compare, and for an
/// unreadable PNG or malformed JSON; std::invalid_argument for bad options.
CompareReport compare_folders(const std::filesystem::path& golden_dir,
                              const std::filesystem::path& new_dir, const CompareOptions& options);

/// Where compare_folders() would put the diff image of figure `name` ("diff/a/b.diff.png").
std::string diff_file_name(const std::string& name);

/// Where write_compare_outputs() keeps the golden image of a figure that is listed in
/// report.updated (so the page still shows what was replaced): "replaced/a/b.png".
std::string replaced_file_name(const std::string& name);

/// The readable table printed on stdout: one line per figure and result file, the first changed
/// values of each failing result file (at most `max_changes` each), and a summary line.
std::string compare_table(const CompareReport& report, int max_changes = 10);

/// compare.json text for a report written to `out_dir` (paths in it are relative to `out_dir`).
std::string compare_summary_json(const CompareReport& report);

/// index.html text for a report written to `out_dir`: golden, new and diff images are referenced by
/// paths relative to `out_dir`; no external assets.
std::string compare_html(const CompareReport& report, const std::filesystem::path& out_dir);

/// Writes index.html, compare.json, every failing figure's diff image and a copy of the golden
/// image of every figure in report.updated as the new content of `out_dir`, in one output-folder
/// transaction (core/output_folder.h): the folder changes as a whole, what an earlier comparison
/// wrote there (its diff images) goes, anything else in it stays. `command` names the writer in the
/// folder's lock. Throws WriteError when the folder is locked or cannot be written (it is then
/// left as it was).
void write_compare_outputs(const CompareReport& report, const std::filesystem::path& out_dir,
                           const std::string& command = {});

/// The entries `names` select for update_golden(): each name is a relative path, a file name or a
/// glob over relative paths; an empty list selects every entry that is not kPass. Throws InputError
/// ("--update: 'x.png' matches no compared figure or result file") for a name that selects nothing.
/// Returns relative paths in report order.
std::vector<std::string> select_for_update(const CompareReport& report,
                                           const std::vector<std::string>& names);

/// Copies each selected NEW file over its GOLDEN counterpart (creating folders) and appends it to
/// report.updated, in one output-folder transaction on GOLDEN that leaves no manifest there (a
/// golden folder lives under version control): every file is replaced or none. Entries in GOLDEN
/// only (kMissing) are never deleted: they are left and reported by the caller. Throws WriteError
/// when GOLDEN is locked or cannot be written.
void update_golden(CompareReport& report, const std::vector<std::string>& selected,
                   const std::string& command = {});

}  // namespace auvplan::compare
