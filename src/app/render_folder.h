// SPDX-License-Identifier: MIT
// `auvplan render`: the figures of a saved result folder drawn again from its files, without
// planning or benchmarking again.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "figures/writers.h"

namespace auvplan::app {

/// What a folder holds, judged by its files.
enum class ResultKind {
  kPlan,   // result.json from `auvplan plan`
  kBench,  // traces.csv from `auvplan bench`
};

/// The kind of result folder `dir` is. Throws InputError for a path that is not a folder or holds
/// neither file.
ResultKind result_kind(const std::filesystem::path& dir);

/// The figure stems a folder of `kind` can have: figures::plan_figure_names() plus the timing
/// figures for a plan, figures::bench_figure_names() for a benchmark.
std::vector<std::string> figure_stems(ResultKind kind);

/// Re-renders the figures of `dir` with `flags` over the recorded render settings; `dir` changes as
/// a whole (core/output_folder.h): it is locked (the lock naming `command`), read, and replaced by
/// a copy holding the new figures. A plan folder's seabed is rebuilt from the scenario recorded in
/// result.json (CLI overrides included, bathymetry paths absolute), else from the scenario file it
/// names; reader and clean-up warnings are appended to `warnings` when given. Every input is read
/// and validated before anything is written. Returns the files written. Throws InputError for
/// unreadable or inconsistent input, WriteError when the folder is locked or cannot be written,
/// std::runtime_error when rendering fails; the folder is then as it was.
std::vector<std::string> render_folder(const std::filesystem::path& dir,
                                       const figures::FigureFlags& flags,
                                       const figures::FigureWriteOptions& options,
                                       std::vector<std::string>* warnings = nullptr,
                                       const std::string& command = {});

}  // namespace auvplan::app
