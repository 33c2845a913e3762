// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "render/osmesa/gl.h"

namespace auvplan::render::gl {

/// An OSMesa GL 3.3+ core-profile context with a 1×1 dummy buffer (rendering goes to FBOs).
/// Move-only; destroys the context on destruction.
class OsmesaContext {
 public:
  /// Throws std::runtime_error when the context cannot be created or made current.
  explicit OsmesaContext(bool debug_output);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  /// Makes the context current on the calling thread.
  void make_current();
  /// GL_VERSION and GL_RENDERER.
  const std::string& info() const { return info_; }
  /// Driver messages of type GL_DEBUG_TYPE_ERROR since the last call (debug_output only).
  std::vector<std::string> take_debug_errors();

 private:
  OSMesaContext context_ = nullptr;
  unsigned char dummy_[4] = {};
  std::string info_;
  std::vector<std::string> debug_errors_;
};

}  // namespace auvplan::render::gl
