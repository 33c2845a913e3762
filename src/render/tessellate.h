// SPDX-License-Identifier: MIT
// Internal: turns Canvas commands and Scenes into flat vertex arrays (GL-free, so it is unit
// tested without a context). The OSMesa backend uploads and draws them.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "render/canvas.h"
#include "render/scene.h"

namespace auvplan::render::detail {

/// Fragment treatment of a 2D vertex (shaders/canvas.frag).
enum class Mode2D : int { kSolid = 0, kLine = 1, kDisc = 2, kText = 3, kImage = 4 };

/// One 2D vertex in output pixels. Meaning of (u, v, w) depends on the mode: kLine: signed
/// distance across the line, half width, coverage scale; kDisc: offset from the centre (px) and
/// radius; kText / kImage: texture coordinates.
struct Vertex2D {
  float x, y;
  float r, g, b, a;
  float u, v, w;
  float mode;
};

/// A run of triangles sharing textures, clip and fill method.
struct Batch2D {
  std::size_t first = 0;              ///< first vertex
  std::size_t count = 0;              ///< vertex count (multiple of 3)
  const GlyphAtlas* atlas = nullptr;  ///< for kText vertices
  const Image* image = nullptr;       ///< for kImage vertices
  ImageFilter filter = ImageFilter::kLinear;
  std::optional<Rect> clip;  ///< scissor in output pixels
  /// Even–odd polygon: the first `cover_first - first` vertices are a fan for the stencil, the
  /// rest a covering quad drawn where the stencil is set.
  bool stencil_polygon = false;
  std::size_t cover_first = 0;
};

/// 2D triangles ready to upload.
struct DrawList2D {
  std::vector<Vertex2D> vertices{};
  std::vector<Batch2D> batches{};
  bool empty() const { return vertices.empty(); }
  void clear() {
    vertices.clear();
    batches.clear();
  }
};

/// Appends canvas commands to a draw list. `oversample` is the renderer's supersampling factor
/// (text atlases and snapping depend on it).
class Tessellator2D {
 public:
  Tessellator2D(const Font& font, int oversample) : font_(font), oversample_(oversample) {}

  void add(const Canvas::Command& command, DrawList2D& out);
  /// Text run (also used for 3D labels after projection).
  void add_text(Vec2 anchor, std::string_view text, const TextStyle& style, DrawList2D& out);
  /// Current clip (intersection of pushed rectangles), nullopt = none.
  const std::optional<Rect>& clip() const { return clip_; }

 private:
  void add_polyline(const Canvas::LineCmd& cmd, DrawList2D& out);
  void add_stroke(const std::vector<Vec2>& pts, const std::vector<Color>& colors,
                  const LineStyle& style, bool closed, DrawList2D& out);
  void add_markers(const Canvas::MarkerCmd& cmd, DrawList2D& out);
  void add_disc(Vec2 c, double radius, Color color, DrawList2D& out);
  void add_convex(const std::vector<Vec2>& pts, Color color, DrawList2D& out);
  Batch2D& batch_for(DrawList2D& out, const GlyphAtlas* atlas, const Image* image,
                     ImageFilter filter);

  const Font& font_;
  int oversample_;
  std::optional<Rect> clip_;
  std::vector<std::optional<Rect>> clip_stack_{};
};

/// A lit mesh vertex in world coordinates relative to the camera origin.
struct MeshVertex {
  float x, y, z;
  float nx, ny, nz;
  float r, g, b;
  float scalar;
};

/// A lit triangle mesh (terrain, tube, spheres) ready to upload.
struct MeshBatch {
  std::vector<MeshVertex> vertices{};
  std::vector<std::uint32_t> indices{};
  ContourStyle contours;  ///< interval 0 = none
  bool on_top = false;
  bool headlight = false;  ///< lit by SceneGeometry::headlight_dir (tubes, spheres)
  float opacity = 1.0f;    ///< < 1: blended after the opaque geometry
};

/// Screen-space thick line vertex: the point, its neighbours (equal at the ends), which side of
/// the line (−1 or +1) and colour.
struct LineVertex {
  float x, y, z;
  float px, py, pz;
  float nx, ny, nz;
  float side;
  float r, g, b, a;
};

struct LineBatch {
  std::vector<LineVertex> vertices{};
  std::vector<std::uint32_t> indices{};
  float width_px = 2.0f;
  bool on_top = false;
};

/// A scene turned into buffers for a viewport of `viewport_height_px` (pixel-sized tubes and
/// spheres depend on it).
struct SceneGeometry {
  CameraMatrices matrices;
  std::vector<MeshBatch> meshes{};
  std::vector<LineBatch> lines{};
  float light_dir[3];      ///< unit vector towards the light, world
  float headlight_dir[3];  ///< towards the markers' light: above-left of the eye, world
  float view_dir[3];       ///< unit vector towards the viewer (at infinity), world
};

SceneGeometry build_scene_geometry(const Scene& scene, const Rect& viewport);

}  // namespace auvplan::render::detail
