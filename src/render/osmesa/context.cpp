// SPDX-License-Identifier: MIT
#include "render/osmesa/context.h"

#include <stdexcept>

#include <fmt/format.h>

#include "render/osmesa/gl_objects.h"

namespace auvplan::render::gl {
namespace {

void GLAPIENTRY on_debug_message(GLenum /*source*/, GLenum type, GLuint /*id*/, GLenum /*severity*/,
                                 GLsizei length, const GLchar* message, const void* user) {
  if (type != GL_DEBUG_TYPE_ERROR) return;
  auto* errors = static_cast<std::vector<std::string>*>(const_cast<void*>(user));
  errors->emplace_back(message, static_cast<std::size_t>(length));
}

}  // namespace

OsmesaContext::OsmesaContext(bool debug_output) {
  // Core profile 3.3: Mesa 22.3 then hands out 4.5 core on llvmpipe. No depth/stencil in the
  // dummy buffer: every render goes to the backend's own framebuffer object.
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  context_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (context_ == nullptr) {
    throw std::runtime_error(
        "creating the OSMesa context: OSMesaCreateContextAttribs returned NULL "
        "(no GL 3.3 core profile)");
  }
  make_current();
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  if (version == nullptr) {
    OSMesaDestroyContext(context_);
    throw std::runtime_error(
        "creating the OSMesa context: glGetString returned NULL (is libGL linked?)");
  }
  info_ = fmt::format("{}; {}", version, renderer != nullptr ? renderer : "?");
  if (debug_output) {
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(on_debug_message, &debug_errors_);
  }
  check("creating the OSMesa context");
}

OsmesaContext::~OsmesaContext() {
  if (context_ != nullptr) OSMesaDestroyContext(context_);
}

void OsmesaContext::make_current() {
  if (OSMesaMakeCurrent(context_, dummy_, GL_UNSIGNED_BYTE, 1, 1) == 0) {
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
}

std::vector<std::string> OsmesaContext::take_debug_errors() {
  return std::exchange(debug_errors_, {});
}

}  // namespace auvplan::render::gl
