// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/canvas.h"
#include "render/image.h"

namespace auvplan::render {

/// Anti-aliasing method. Measured at 1600×1200 with a 512² height field
/// (benchmarks/render_bench.cpp): 2× supersampling is about twice as fast as 4× MSAA here and looks
/// the same, so it is the default.
enum class Antialiasing {
  kNone,           ///< one sample per pixel (lines and discs are still analytically smoothed)
  kSupersample2x,  ///< render at 2× width and height, average 2×2 blocks
  kMsaa4x,         ///< 4 samples per pixel, resolved before read-back
};

/// Options of a Renderer.
struct RendererOptions {
  Antialiasing antialiasing = Antialiasing::kSupersample2x;
  /// Enables GL_DEBUG_OUTPUT: GL error reports from the driver turn into exceptions with the
  /// driver's message (slower; for development).
  bool gl_debug = false;
};

/// Bytes of memory the frame of a width × height render takes: colour and depth at the sampling
/// resolution (per sample for MSAA), the resolve target, the read-back buffer and the image.
std::uint64_t frame_bytes(int width, int height, Antialiasing antialiasing);

namespace detail {
class GlBackend;
}

/// Draws Canvases into Images off screen, with its own OSMesa core-profile context and
/// framebuffer. One Renderer can draw many figures of any size; it is move-only and not
/// thread-safe (use one per thread). Same canvas, same machine → byte-identical image.
class Renderer {
 public:
  /// Creates the context. Throws std::runtime_error when OSMesa cannot give a GL 3.3 core context.
  explicit Renderer(const RendererOptions& options = {});
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  /// Renders every command of `canvas` in order. Throws InputError before allocating a frame
  /// whose frame_bytes() exceed the memory budget (core/memory_budget.h), std::runtime_error
  /// naming the step on a GL error ("uploading mesh vertex buffer: GL_OUT_OF_MEMORY").
  Image render(const Canvas& canvas);

  /// "GL_VERSION; GL_RENDERER", e.g. "4.5 (Core Profile) Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256
  /// bits)".
  std::string gl_info() const;
  const RendererOptions& options() const;

 private:
  std::unique_ptr<detail::GlBackend> backend_;
};

}  // namespace auvplan::render
