// SPDX-License-Identifier: MIT
// SVG output of a Canvas: the same drawing commands the Renderer turns into pixels, written as
// vector elements (lines, polygons, markers, text in DejaVu Sans), so a figure's SVG and PNG
// cannot drift apart. Images are embedded as PNG; a 3D scene is rasterised (by the caller) and
// embedded as an image.
#pragma once

#include <functional>
#include <string>

#include "render/canvas.h"
#include "render/image.h"

namespace auvplan::render {

/// Rasterises one 3D scene command: a canvas of the viewport's size holding only the scene.
using SceneRasterizer = std::function<Image(const Canvas& scene_canvas)>;

/// Options of svg_document().
struct SvgOptions {
  std::string title{};        ///< <title>: the figure's title
  std::string description{};  ///< <desc>: its caption
  double dpi = 0.0;           ///< > 0: width/height attributes in millimetres at this dpi (the
                              ///< image's print size); 0 = in pixels
};

/// The SVG document of `canvas` (viewBox in canvas pixels). Text keeps its size and anchor;
/// lines with per-point colours become one segment per colour. Scene commands are drawn by
/// `rasterize` (required when the canvas holds one; std::invalid_argument otherwise). Output is
/// deterministic.
std::string svg_document(const Canvas& canvas, const SceneRasterizer& rasterize = {},
                         const SvgOptions& options = {});

/// Standard base64 (RFC 4648, with padding) of `bytes`.
std::string base64(std::span<const std::uint8_t> bytes);

}  // namespace auvplan::render
