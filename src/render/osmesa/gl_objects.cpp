// SPDX-License-Identifier: MIT
#include "render/osmesa/gl_objects.h"

#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "render/resources.h"

namespace auvplan::render::gl {

const char* error_name(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    case GL_STACK_UNDERFLOW:
      return "GL_STACK_UNDERFLOW";
    case GL_STACK_OVERFLOW:
      return "GL_STACK_OVERFLOW";
    default:
      return "unknown GL error";
  }
}

void check(std::string_view what) {
  std::string errors;
  for (int i = 0; i < 16; ++i) {
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR) break;
    errors += (errors.empty() ? "" : ", ") + std::string(error_name(e));
  }
  if (!errors.empty()) throw std::runtime_error(fmt::format("{}: {}", what, errors));
}

Buffer make_buffer() {
  GLuint id = 0;
  glGenBuffers(1, &id);
  return Buffer(id);
}
VertexArray make_vertex_array() {
  GLuint id = 0;
  glGenVertexArrays(1, &id);
  return VertexArray(id);
}
Texture make_texture() {
  GLuint id = 0;
  glGenTextures(1, &id);
  return Texture(id);
}
Renderbuffer make_renderbuffer() {
  GLuint id = 0;
  glGenRenderbuffers(1, &id);
  return Renderbuffer(id);
}
Framebuffer make_framebuffer() {
  GLuint id = 0;
  glGenFramebuffers(1, &id);
  return Framebuffer(id);
}

namespace {

Shader compile(GLenum type, std::string_view path) {
  const std::string_view source = detail::embedded_resource(path);
  if (source.empty()) throw std::logic_error(fmt::format("shader {} is not embedded", path));
  Shader shader(glCreateShader(type));
  const char* text = source.data();
  const auto length = static_cast<GLint>(source.size());
  glShaderSource(shader.id(), 1, &text, &length);
  glCompileShader(shader.id());
  GLint ok = 0;
  glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (ok == 0) {
    char log[4096] = {};
    glGetShaderInfoLog(shader.id(), sizeof log, nullptr, log);
    throw std::runtime_error(fmt::format("compiling {}: {}", path, log));
  }
  check(fmt::format("compiling {}", path));
  return shader;
}

}  // namespace

Program make_program(std::string_view vertex_path, std::string_view fragment_path) {
  const Shader vs = compile(GL_VERTEX_SHADER, vertex_path);
  const Shader fs = compile(GL_FRAGMENT_SHADER, fragment_path);
  Program program(glCreateProgram());
  glAttachShader(program.id(), vs.id());
  glAttachShader(program.id(), fs.id());
  glLinkProgram(program.id());
  GLint ok = 0;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  if (ok == 0) {
    char log[4096] = {};
    glGetProgramInfoLog(program.id(), sizeof log, nullptr, log);
    throw std::runtime_error(fmt::format("linking {} + {}: {}", vertex_path, fragment_path, log));
  }
  glDetachShader(program.id(), vs.id());
  glDetachShader(program.id(), fs.id());
  check(fmt::format("linking {} + {}", vertex_path, fragment_path));
  return program;
}

GLint uniform(const Program& program, const char* name) {
  return glGetUniformLocation(program.id(), name);
}

}  // namespace auvplan::render::gl
