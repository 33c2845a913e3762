// SPDX-License-Identifier: MIT
// Private to figures: what the plan and benchmark writers share — the figure selection, PNG
// provenance text, and writing every rendered image only after all of them rendered.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "figures/writers.h"
#include "render/image.h"
#include "render/renderer.h"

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

/// A rendered figure waiting to be written: its PNG image and/or SVG text.
struct PendingFigure {
  std::string stem;                    // file name without extension, "terrain3d"
  std::optional<render::Image> image;  // the PNG's pixels, when "png" is a format
  std::string svg;                     // the SVG document, when "svg" is a format
  std::vector<render::PngText> text;   // tEXt chunks (Title, Description, provenance)
  double dpi = 0.0;                    // pHYs of the PNG
};

/// Renders `canvas` in every format of `spec` (PNG pixels through `renderer`; SVG from the same
/// commands, a 3D scene embedded as its raster) with `text` as PNG tEXt chunks and the SVG's
/// title and description (the caption, also the PNG's Description chunk).
PendingFigure render_figure(const std::string& stem, const render::Canvas& canvas,
                            const FigureSpec& spec, std::vector<render::PngText> text,
                            const std::string& caption, render::Renderer& renderer);

/// Writes every pending figure into `dir` (atomically each file); returns the names written.
/// Called once all are rendered, so a failure while rendering leaves no new files.
std::vector<std::string> write_all(const std::filesystem::path& dir,
                                   std::vector<PendingFigure>& pending);

}  // namespace auvplan::figures::detail
