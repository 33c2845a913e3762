// SPDX-License-Identifier: MIT
// Move-only RAII owners of GL object names, and error checks that say what was being done.
#pragma once

#include <string_view>
#include <utility>

#include "render/osmesa/gl.h"

namespace auvplan::render::gl {

/// Name of a GL error code ("GL_INVALID_VALUE").
const char* error_name(GLenum error);

/// Throws std::runtime_error("WHAT: GL_INVALID_VALUE") when glGetError reports an error; drains
/// all pending errors first so the message lists each one.
void check(std::string_view what);

/// Owner of one GL name; Deleter is a function deleting one name.
template <void (*Delete)(GLuint)>
class Handle {
 public:
  Handle() = default;
  explicit Handle(GLuint id) : id_(id) {}
  ~Handle() { reset(); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  void reset() {
    if (id_ != 0) Delete(id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

namespace del {
inline void buffer(GLuint id) { glDeleteBuffers(1, &id); }
inline void vertex_array(GLuint id) { glDeleteVertexArrays(1, &id); }
inline void texture(GLuint id) { glDeleteTextures(1, &id); }
inline void renderbuffer(GLuint id) { glDeleteRenderbuffers(1, &id); }
inline void framebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
inline void shader(GLuint id) { glDeleteShader(id); }
inline void program(GLuint id) { glDeleteProgram(id); }
}  // namespace del

using Buffer = Handle<del::buffer>;
using VertexArray = Handle<del::vertex_array>;
using Texture = Handle<del::texture>;
using Renderbuffer = Handle<del::renderbuffer>;
using Framebuffer = Handle<del::framebuffer>;
using Shader = Handle<del::shader>;
using Program = Handle<del::program>;

Buffer make_buffer();
VertexArray make_vertex_array();
Texture make_texture();
Renderbuffer make_renderbuffer();
Framebuffer make_framebuffer();

/// Compiles and links a program from embedded shader files ("shaders/mesh.vert"). Throws
/// std::runtime_error with the driver's log naming the file.
Program make_program(std::string_view vertex_path, std::string_view fragment_path);

/// Uniform location by name (-1 when the compiler removed it; glUniform ignores -1).
GLint uniform(const Program& program, const char* name);

}  // namespace auvplan::render::gl
