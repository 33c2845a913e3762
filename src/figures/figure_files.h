// SPDX-License-Identifier: MIT
// Private to figures: what the plan and benchmark writers share — the figure selection, PNG
// provenance text, and writing every rendered image only after all of them rendered.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "figures/writers.h"
#include "render/image.h"

namespace auvplan::figures::detail {

/// Whether `stem` is to be written (options.only empty or naming it).
bool wanted(const FigureWriteOptions& options, const std::string& stem);

/// Throws std::invalid_argument "unknown figure 'X' (expected one of: …)" for a name in
/// options.only that is not in `names`.
void check_only(const FigureWriteOptions& options, const std::vector<std::string>& names);

/// `s` as printable ASCII (tEXt values are Latin-1; any reader shows ASCII unchanged): minus,
/// dashes, × and ° spelled out, anything else outside 0x20–0x7E as '?'.
std::string ascii(std::string s);

/// The first tEXt chunks of every figure: Title and Software (version and commit).
std::vector<render::PngText> common_text(const std::string& title);

/// A rendered figure waiting to be written.
struct PendingPng {
  std::string name;  // file name, "terrain3d.png"
  render::Image image;
  std::vector<render::PngText> text;  // tEXt chunks
};

/// Writes every pending PNG into `dir` (atomically each); returns the names written. Called once
/// all are rendered, so a failure while rendering leaves no new files.
std::vector<std::string> write_all(const std::filesystem::path& dir,
                                   std::vector<PendingPng>& pending);

}  // namespace auvplan::figures::detail
