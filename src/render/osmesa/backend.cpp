// SPDX-License-Identifier: MIT
// The OSMesa backend of Renderer: framebuffers, programs, uploads and draw calls.
#include <algorithm>
#include <cstring>
#include <map>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "core/memory_budget.h"
#include "render/osmesa/context.h"
#include "render/osmesa/gl_objects.h"
#include "render/renderer.h"
#include "render/tessellate.h"

namespace auvplan::render {
namespace detail {

namespace {

int supersampling(Antialiasing aa) { return aa == Antialiasing::kSupersample2x ? 2 : 1; }

void attrib(GLuint index, GLint size, GLsizei stride, std::size_t offset) {
  glEnableVertexAttribArray(index);
  glVertexAttribPointer(
      index, size, GL_FLOAT, GL_FALSE, stride,
      // GL takes a buffer offset as a pointer.
      reinterpret_cast<const void*>(offset));  // NOLINT(performance-no-int-to-ptr)
}

}  // namespace

class GlBackend {
 public:
  explicit GlBackend(const RendererOptions& options)
      : options_(options), context_(std::make_unique<gl::OsmesaContext>(options.gl_debug)) {
    canvas_program_ = gl::make_program("shaders/canvas.vert", "shaders/canvas.frag");
    mesh_program_ = gl::make_program("shaders/mesh.vert", "shaders/mesh.frag");
    line_program_ = gl::make_program("shaders/line3d.vert", "shaders/line3d.frag");
    vao_ = gl::make_vertex_array();
    vbo_ = gl::make_buffer();
    ebo_ = gl::make_buffer();
    check("creating programs and buffers");
  }

  ~GlBackend() {
    // GL objects must be deleted with their context current; the context itself goes last.
    try {
      context_->make_current();
    } catch (...) {
    }
  }

  std::string info() const { return context_->info(); }
  const RendererOptions& options() const { return options_; }

  Image render(const Canvas& canvas);

 private:
  void check(std::string_view what) {
    gl::check(what);
    const std::vector<std::string> errors = context_->take_debug_errors();
    if (!errors.empty()) throw std::runtime_error(fmt::format("{}: {}", what, errors.front()));
  }
  void ensure_framebuffer(int width, int height);
  void flush(DrawList2D& list, int width, int height);
  void draw_scene(const Scene& scene, const Rect& viewport, int height);
  GLuint atlas_texture(const GlyphAtlas& atlas);
  Image read_back(int width, int height);

  RendererOptions options_;
  std::unique_ptr<gl::OsmesaContext> context_;  // first member: destroyed last
  gl::Program canvas_program_, mesh_program_, line_program_;
  gl::VertexArray vao_;
  gl::Buffer vbo_, ebo_;
  // Render target: colour + depth/stencil at the sampling resolution; for MSAA a resolve target.
  gl::Framebuffer fbo_, resolve_fbo_;
  gl::Renderbuffer color_rb_, depth_rb_, resolve_rb_;
  int fb_width_ = 0, fb_height_ = 0;  // output pixels
  std::map<std::uint64_t, gl::Texture> atlas_textures_;
  std::map<const Image*, gl::Texture> image_textures_;  // per render call
  std::vector<std::uint8_t> readback_;
};

void GlBackend::ensure_framebuffer(int width, int height) {
  if (fbo_ && fb_width_ == width && fb_height_ == height) return;
  require_memory("render", fmt::format("a {} x {} frame", width, height),
                 frame_bytes(width, height, options_.antialiasing));
  const int ss = supersampling(options_.antialiasing);
  const int samples = options_.antialiasing == Antialiasing::kMsaa4x ? 4 : 0;
  fbo_ = gl::make_framebuffer();
  color_rb_ = gl::make_renderbuffer();
  depth_rb_ = gl::make_renderbuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glBindRenderbuffer(GL_RENDERBUFFER, color_rb_.id());
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width * ss, height * ss);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb_.id());
  glBindRenderbuffer(GL_RENDERBUFFER, depth_rb_.id());
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, width * ss,
                                   height * ss);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            depth_rb_.id());
  check(fmt::format("allocating the {}x{} framebuffer", width * ss, height * ss));
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error(
        fmt::format("allocating the {}x{} framebuffer: incomplete", width * ss, height * ss));
  }
  if (samples > 0) {
    resolve_fbo_ = gl::make_framebuffer();
    resolve_rb_ = gl::make_renderbuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_.id());
    glBindRenderbuffer(GL_RENDERBUFFER, resolve_rb_.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              resolve_rb_.id());
    check("allocating the MSAA resolve framebuffer");
  } else {
    resolve_fbo_.reset();
    resolve_rb_.reset();
  }
  fb_width_ = width;
  fb_height_ = height;
}

GLuint GlBackend::atlas_texture(const GlyphAtlas& atlas) {
  auto it = atlas_textures_.find(atlas.id);
  if (it != atlas_textures_.end()) return it->second.id();
  gl::Texture tex = gl::make_texture();
  glBindTexture(GL_TEXTURE_2D, tex.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas.width, atlas.height, 0, GL_RED, GL_UNSIGNED_BYTE,
               atlas.coverage.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  check(fmt::format("uploading the {} px glyph atlas", atlas.pixel_size));
  const GLuint id = tex.id();
  atlas_textures_.emplace(atlas.id, std::move(tex));
  return id;
}

void GlBackend::flush(DrawList2D& list, int width, int height) {
  if (list.empty()) return;
  const int ss = supersampling(options_.antialiasing);
  glViewport(0, 0, width * ss, height * ss);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(canvas_program_.id());
  glUniform2f(gl::uniform(canvas_program_, "u_canvas_size"), static_cast<float>(width),
              static_cast<float>(height));
  glUniform1f(gl::uniform(canvas_program_, "u_aa_px"), 1.0f / static_cast<float>(ss));
  glUniform1i(gl::uniform(canvas_program_, "u_atlas"), 0);
  glUniform1i(gl::uniform(canvas_program_, "u_image"), 1);
  glBindVertexArray(vao_.id());
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(list.vertices.size() * sizeof(Vertex2D)),
               list.vertices.data(), GL_STREAM_DRAW);
  constexpr auto stride = static_cast<GLsizei>(sizeof(Vertex2D));
  attrib(0, 2, stride, offsetof(Vertex2D, x));
  attrib(1, 4, stride, offsetof(Vertex2D, r));
  attrib(2, 3, stride, offsetof(Vertex2D, u));
  attrib(3, 1, stride, offsetof(Vertex2D, mode));
  glDisableVertexAttribArray(4);
  check("uploading 2D vertices");

  for (const Batch2D& b : list.batches) {
    if (b.clip) {
      const Rect& c = *b.clip;
      const auto x0 = static_cast<GLint>(std::lround(c.left() * ss));
      const auto x1 = static_cast<GLint>(std::lround(c.right() * ss));
      const auto y0 = static_cast<GLint>(std::lround((height - c.bottom()) * ss));
      const auto y1 = static_cast<GLint>(std::lround((height - c.top()) * ss));
      glEnable(GL_SCISSOR_TEST);
      glScissor(x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0));
    } else {
      glDisable(GL_SCISSOR_TEST);
    }
    if (b.atlas != nullptr) {
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D, atlas_texture(*b.atlas));
    }
    if (b.image != nullptr) {
      glActiveTexture(GL_TEXTURE1);
      auto it = image_textures_.find(b.image);
      if (it == image_textures_.end()) {
        gl::Texture tex = gl::make_texture();
        glBindTexture(GL_TEXTURE_2D, tex.id());
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, b.image->width(), b.image->height(), 0, GL_RGB,
                     GL_UNSIGNED_BYTE, b.image->pixels().data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        check(fmt::format("uploading a {}x{} image", b.image->width(), b.image->height()));
        it = image_textures_.emplace(b.image, std::move(tex)).first;
      }
      glBindTexture(GL_TEXTURE_2D, it->second.id());
      const GLint filter = b.filter == ImageFilter::kNearest ? GL_NEAREST : GL_LINEAR;
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
      glActiveTexture(GL_TEXTURE0);
    }
    if (b.stencil_polygon) {
      // Even–odd fill: invert the stencil under a fan, then cover where it is odd and reset it.
      glEnable(GL_STENCIL_TEST);
      glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      glStencilFunc(GL_ALWAYS, 0, 0xFF);
      glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
      glStencilMask(0x01);
      glDrawArrays(GL_TRIANGLES, static_cast<GLint>(b.first),
                   static_cast<GLsizei>(b.cover_first - b.first));
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      glStencilFunc(GL_EQUAL, 1, 0x01);
      glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
      glDrawArrays(GL_TRIANGLES, static_cast<GLint>(b.cover_first),
                   static_cast<GLsizei>(b.first + b.count - b.cover_first));
      glDisable(GL_STENCIL_TEST);
    } else {
      glDrawArrays(GL_TRIANGLES, static_cast<GLint>(b.first), static_cast<GLsizei>(b.count));
    }
  }
  glDisable(GL_SCISSOR_TEST);
  check("drawing 2D batches");
  list.clear();
}

void GlBackend::draw_scene(const Scene& scene, const Rect& viewport, int height) {
  const int ss = supersampling(options_.antialiasing);
  const SceneGeometry g = build_scene_geometry(scene, viewport);
  const auto vx = static_cast<GLint>(std::lround(viewport.x * ss));
  const auto vy = static_cast<GLint>(std::lround((height - viewport.bottom()) * ss));
  const auto vw = static_cast<GLsizei>(std::lround(viewport.width * ss));
  const auto vh = static_cast<GLsizei>(std::lround(viewport.height * ss));
  glViewport(vx, vy, vw, vh);
  glEnable(GL_SCISSOR_TEST);
  glScissor(vx, vy, vw, vh);
  glDepthMask(GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);

  float view_proj[16];
  {
    // projection × view, column-major.
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) {
        float s = 0.0f;
        for (int k = 0; k < 4; ++k)
          s += g.matrices.projection[k * 4 + r] * g.matrices.view[c * 4 + k];
        view_proj[c * 4 + r] = s;
      }
    }
  }
  const Lighting& l = scene.lighting;
  glBindVertexArray(vao_.id());

  // `translucent`: the meshes with opacity < 1, blended over what is drawn, without writing depth.
  auto draw_meshes = [&](bool on_top, bool translucent = false) {
    glUseProgram(mesh_program_.id());
    if (translucent) {
      glEnable(GL_BLEND);
      glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
      glDepthMask(GL_FALSE);
    } else {
      glDisable(GL_BLEND);
      glDepthMask(GL_TRUE);
    }
    glUniformMatrix4fv(gl::uniform(mesh_program_, "u_view_projection"), 1, GL_FALSE, view_proj);
    glUniform3fv(gl::uniform(mesh_program_, "u_view_dir"), 1, g.view_dir);
    glUniform1f(gl::uniform(mesh_program_, "u_ambient"), static_cast<float>(l.ambient));
    glUniform1f(gl::uniform(mesh_program_, "u_diffuse"), static_cast<float>(l.diffuse));
    for (const MeshBatch& m : g.meshes) {
      if (m.on_top != on_top || m.indices.empty() || (m.opacity < 1.0f) != translucent) continue;
      glUniform1f(gl::uniform(mesh_program_, "u_opacity"), translucent ? m.opacity : 1.0f);
      glUniform3fv(gl::uniform(mesh_program_, "u_light_dir"), 1,
                   m.headlight ? g.headlight_dir : g.light_dir);
      glUniform1f(gl::uniform(mesh_program_, "u_specular"),
                  static_cast<float>(m.headlight ? l.marker_specular : l.specular));
      glUniform1f(gl::uniform(mesh_program_, "u_shininess"),
                  static_cast<float>(m.headlight ? l.marker_shininess : l.shininess));
      const ContourStyle& c = m.contours;
      glUniform1f(gl::uniform(mesh_program_, "u_contour_interval"), static_cast<float>(c.interval));
      glUniform1f(gl::uniform(mesh_program_, "u_contour_offset"), static_cast<float>(c.offset));
      glUniform1f(gl::uniform(mesh_program_, "u_contour_width"),
                  static_cast<float>(c.width_px * ss));
      glUniform1f(gl::uniform(mesh_program_, "u_contour_major_width"),
                  static_cast<float>(c.major_width_px * ss));
      glUniform1i(gl::uniform(mesh_program_, "u_contour_major_every"), c.major_every);
      glUniform4f(gl::uniform(mesh_program_, "u_contour_color"), c.color.r, c.color.g, c.color.b,
                  c.color.a);
      glBindBuffer(GL_ARRAY_BUFFER, vbo_.id());
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.vertices.size() * sizeof(MeshVertex)),
                   m.vertices.data(), GL_STREAM_DRAW);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_.id());
      glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                   static_cast<GLsizeiptr>(m.indices.size() * sizeof(std::uint32_t)),
                   m.indices.data(), GL_STREAM_DRAW);
      constexpr auto stride = static_cast<GLsizei>(sizeof(MeshVertex));
      attrib(0, 3, stride, offsetof(MeshVertex, x));
      attrib(1, 3, stride, offsetof(MeshVertex, nx));
      attrib(2, 3, stride, offsetof(MeshVertex, r));
      attrib(3, 1, stride, offsetof(MeshVertex, scalar));
      glDisableVertexAttribArray(4);
      check(fmt::format("uploading mesh vertex buffer ({} vertices)", m.vertices.size()));
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(m.indices.size()), GL_UNSIGNED_INT,
                     nullptr);
      check("drawing a mesh");
    }
  };
  auto draw_lines = [&](bool on_top) {
    glUseProgram(line_program_.id());
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);  // the anti-aliased fringe must not hide what lies behind it
    glUniformMatrix4fv(gl::uniform(line_program_, "u_view_projection"), 1, GL_FALSE, view_proj);
    glUniform2f(gl::uniform(line_program_, "u_viewport"), static_cast<float>(vw),
                static_cast<float>(vh));
    for (const LineBatch& b : g.lines) {
      if (b.on_top != on_top) continue;
      const float hw = std::max(0.5f, 0.5f * b.width_px) * static_cast<float>(ss);
      glUniform1f(gl::uniform(line_program_, "u_half_width"), hw);
      glUniform1f(gl::uniform(line_program_, "u_extent"), hw + 1.0f);
      glBindBuffer(GL_ARRAY_BUFFER, vbo_.id());
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(b.vertices.size() * sizeof(LineVertex)),
                   b.vertices.data(), GL_STREAM_DRAW);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_.id());
      glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                   static_cast<GLsizeiptr>(b.indices.size() * sizeof(std::uint32_t)),
                   b.indices.data(), GL_STREAM_DRAW);
      constexpr auto stride = static_cast<GLsizei>(sizeof(LineVertex));
      attrib(0, 3, stride, offsetof(LineVertex, x));
      attrib(1, 3, stride, offsetof(LineVertex, px));
      attrib(2, 3, stride, offsetof(LineVertex, nx));
      attrib(3, 1, stride, offsetof(LineVertex, side));
      attrib(4, 4, stride, offsetof(LineVertex, r));
      check("uploading 3D line vertex buffer");
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(b.indices.size()), GL_UNSIGNED_INT,
                     nullptr);
      check("drawing a 3D line");
    }
  };
  draw_meshes(false);
  draw_lines(false);
  draw_meshes(false, true);
  glDepthMask(GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);
  draw_meshes(true);
  draw_lines(true);
  glDepthMask(GL_TRUE);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SCISSOR_TEST);
  check("drawing a scene");
}

Image GlBackend::read_back(int width, int height) {
  const int ss = supersampling(options_.antialiasing);
  const int fw = width * ss, fh = height * ss;
  // Reused between renders: a fresh 30 MB buffer per frame costs more in page faults than the
  // read itself (measured with perf on the 1600×1200 benchmark).
  const std::size_t bytes = static_cast<std::size_t>(fw) * fh * 4;
  if (readback_.size() < bytes) readback_.resize(bytes);
  std::uint8_t* rgba = readback_.data();
  if (options_.antialiasing == Antialiasing::kMsaa4x) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_.id());
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    check("resolving the multisampled framebuffer");
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_.id());
  }
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, fw, fh, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  check("reading back pixels");
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());

  // GL rows run bottom-up: flip once here; every other image is top-left origin. Supersampled
  // frames are averaged over 2×2 blocks (rounded to nearest).
  Image img(width, height);
  std::uint8_t* out = img.pixels().data();
  const auto row_bytes = static_cast<std::size_t>(fw) * 4;
  for (int y = 0; y < height; ++y) {
    std::uint8_t* dst = out + static_cast<std::size_t>(y) * width * 3;
    if (ss == 1) {
      const std::uint8_t* src = rgba + static_cast<std::size_t>(height - 1 - y) * row_bytes;
      for (std::size_t x = 0; x < static_cast<std::size_t>(width); ++x) {
        dst[3 * x] = src[4 * x];
        dst[3 * x + 1] = src[4 * x + 1];
        dst[3 * x + 2] = src[4 * x + 2];
      }
    } else {
      const std::uint8_t* r0 = rgba + static_cast<std::size_t>(fh - 1 - 2 * y) * row_bytes;
      const std::uint8_t* r1 = r0 - row_bytes;
      for (int x = 0; x < width; ++x) {
        for (int c = 0; c < 3; ++c) {
          const int sum = r0[8 * x + c] + r0[8 * x + 4 + c] + r1[8 * x + c] + r1[8 * x + 4 + c];
          dst[3 * x + c] = static_cast<std::uint8_t>((sum + 2) / 4);
        }
      }
    }
  }
  return img;
}

Image GlBackend::render(const Canvas& canvas) {
  context_->make_current();
  const int width = canvas.width(), height = canvas.height();
  const int ss = supersampling(options_.antialiasing);
  ensure_framebuffer(width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, width * ss, height * ss);
  const Color bg = canvas.background();
  glClearColor(bg.r, bg.g, bg.b, 1.0f);
  glClearDepth(1.0);
  glClearStencil(0);
  glStencilMask(0xFF);
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_SCISSOR_TEST);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  check("clearing the framebuffer");

  image_textures_.clear();
  Tessellator2D tess(canvas.font(), ss);
  DrawList2D list;
  for (const Canvas::Command& cmd : canvas.commands()) {
    if (const auto* sc = std::get_if<Canvas::SceneCmd>(&cmd)) {
      flush(list, width, height);
      draw_scene(*sc->scene, sc->viewport, height);
      const ScenePoseCache pose(*sc->scene, sc->viewport);
      for (const Scene::LabelItem& label : sc->scene->labels()) {
        const std::optional<Vec3> p = pose.project(label.position);
        if (!p || p->z < 0.0 || p->z > 1.0) continue;
        tess.add_text({p->x + label.offset_px.x, p->y + label.offset_px.y}, label.text, label.style,
                      list);
      }
    } else {
      tess.add(cmd, list);
    }
  }
  flush(list, width, height);
  Image img = read_back(width, height);
  image_textures_.clear();
  return img;
}

}  // namespace detail

std::uint64_t frame_bytes(int width, int height, Antialiasing antialiasing) {
  const auto pixels = saturating_product(static_cast<std::uint64_t>(std::max(width, 0)),
                                         static_cast<std::uint64_t>(std::max(height, 0)));
  const std::uint64_t ss = static_cast<std::uint64_t>(detail::supersampling(antialiasing));
  const std::uint64_t samples = antialiasing == Antialiasing::kMsaa4x ? 4 : 1;
  // Colour (RGBA8) and depth-stencil (4 bytes) per sample, the RGBA8 resolve target for MSAA,
  // the RGBA read-back at the sampling resolution, and the RGB image.
  const std::uint64_t per_pixel = ss * ss * samples * 8 + (samples > 1 ? 4 : 0) + ss * ss * 4 + 3;
  return saturating_product(pixels, per_pixel);
}

Renderer::Renderer(const RendererOptions& options)
    : backend_(std::make_unique<detail::GlBackend>(options)) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

Image Renderer::render(const Canvas& canvas) {
  if (!backend_) throw std::logic_error("Renderer used after move");
  return backend_->render(canvas);
}

std::string Renderer::gl_info() const { return backend_ ? backend_->info() : std::string(); }
const RendererOptions& Renderer::options() const { return backend_->options(); }

}  // namespace auvplan::render
