// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "render/font.h"
#include "render/types.h"

namespace auvplan::render {

enum class Projection { kPerspective, kOrthographic };

/// An orbit camera in world coordinates (z up). The eye sits `distance` from `target` at compass
/// bearing `azimuth_deg` (clockwise from +y towards +x: 180 puts the camera south of the target,
/// looking north) and `elevation_deg` above the horizontal plane.
struct Camera {
  Vec3 target{};                ///< point looked at, world units
  double azimuth_deg = 200.0;   ///< bearing of the eye from the target, degrees
  double elevation_deg = 30.0;  ///< in (-90, 90) degrees
  double distance = 10.0;       ///< eye to target, world units, > 0
  Projection projection = Projection::kPerspective;
  double fov_y_deg = 30.0;     ///< perspective: vertical field of view, (0, 170) degrees
  double ortho_height = 10.0;  ///< orthographic: world units visible vertically, > 0

  /// Eye position in world units.
  Vec3 eye() const;
  /// Throws std::invalid_argument naming the field ("camera.elevation_deg must be in (-90, 90), got
  /// 95").
  void validate() const;
};

/// A camera looking from `view`'s azimuth/elevation with `view`'s projection and field of view,
/// with target and distance (or ortho_height) chosen so the whole of `world_box` fits a viewport
/// of aspect `aspect` (width / height) and is centred in it, leaving `margin` (fraction of the
/// viewport) free on each side. Precondition: box not empty, aspect > 0, margin in [0, 0.45].
Camera fit_camera(const Box3& world_box, double aspect, const Camera& view, double margin = 0.04);

/// Directional lighting (Lambert + ambient + a little Blinn–Phong specular, viewer at infinity so
/// a flat uniformly coloured surface renders one colour). Meshes use the light below; tubes and
/// spheres use a headlight from above-left of the eye, so markers read as round at any view.
struct Lighting {
  double azimuth_deg = 315.0;  ///< bearing the light comes from (315 = north-west, hillshade style)
  double elevation_deg = 45.0;    ///< light elevation above the horizon, degrees
  bool camera_relative = false;   ///< true: azimuth is relative to the camera's bearing
  double ambient = 0.35;          ///< ambient fraction of the base colour, [0, 1]
  double diffuse = 0.65;          ///< Lambert fraction, [0, 1]
  double specular = 0.06;         ///< mesh highlight strength (white), [0, 1]
  double shininess = 32.0;        ///< Blinn–Phong exponent, > 0
  double marker_specular = 0.35;  ///< highlight strength of tubes and spheres, [0, 1]
  double marker_shininess = 40.0;
};

/// Iso-lines of a mesh's per-vertex scalar, drawn in the fragment shader with a constant width in
/// pixels. Lines lie at offset + k·interval for integer k.
struct ContourStyle {
  double interval = 0.0;                         ///< scalar spacing of lines; 0 disables contours
  double offset = 0.0;                           ///< a value that lies on a line
  double width_px = 1.0;                         ///< line width in output pixels
  Color color = Color{0.0f, 0.0f, 0.0f, 0.45f};  ///< line colour; alpha blends over the surface
  int major_every = 0;          ///< every n-th line (counting from offset) is major; 0 = none
  double major_width_px = 1.8;  ///< width of major lines
};

/// A triangle mesh in scene data coordinates.
struct Mesh {
  std::vector<Vec3> positions{};
  std::vector<Vec3> normals{};  ///< per vertex; empty = computed (area-weighted) after scaling
  std::vector<Color> colors{};  ///< per vertex (alpha ignored); empty = `color` everywhere
  Color color = Color::hex(0xB0B0B0);
  std::vector<float> scalars{};          ///< per vertex, for contour lines; empty = no contours
  std::vector<std::uint32_t> indices{};  ///< three per triangle (both sides are lit)
  /// Opacity, (0, 1]: below 1 the mesh is drawn after the opaque meshes and lines, blended and
  /// without writing depth (a translucent sea surface, a curtain under a path).
  float opacity = 1.0f;
};

/// A regular grid of heights: node (i, j) is at (x0 + i·dx, y0 + j·dy, z[j·nx + i]). NaN heights
/// are holes (their triangles are left out). nx, ny >= 2; dx, dy non-zero.
struct HeightField {
  int nx = 0;
  int ny = 0;
  double x0 = 0.0, y0 = 0.0;
  double dx = 1.0, dy = 1.0;
  std::vector<double> z{};
};

/// The mesh of a height field with per-node colours and contour scalars (each empty or of size
/// nx·ny). Normals are left to the renderer, so vertical exaggeration shades correctly. Throws
/// std::invalid_argument on inconsistent sizes.
Mesh height_field_mesh(const HeightField& field, std::span<const Color> colors = {},
                       std::span<const double> scalars = {});

/// Whether a size is in world units (after the scene's scale) or in output pixels (converted at
/// the primitive's distance from the eye, so it looks the same size wherever it is).
enum class SizeUnit { kWorld, kPixels };

/// A screen-space thick line through 3D points.
struct Line3Style {
  Color color = colors::kBlack;
  double width_px = 2.0;
  bool on_top = false;  ///< true: drawn after everything, without depth test
};

/// A lit tube around a 3D polyline.
struct TubeStyle {
  double radius = 4.0;
  SizeUnit unit = SizeUnit::kPixels;  ///< pixels: measured at the camera target's distance
  int sides = 16;                     ///< >= 3
  Color color = Color::hex(0xE66100);
  bool on_top = false;  ///< true: drawn after everything, without depth test
};

/// A lit sphere marker.
struct SphereStyle {
  double radius = 6.0;
  SizeUnit unit = SizeUnit::kPixels;
  Color color = colors::kBlack;
  bool on_top = false;
};

/// A 3D scene in data coordinates: meshes, lines, tubes, spheres and labels, a camera and lights.
/// World coordinates = data × `scale` (e.g. {1, 1, 10} for 10× vertical exaggeration); the camera
/// lives in world coordinates. GL-free; draw it with Canvas::scene().
class Scene {
 public:
  struct MeshItem {
    Mesh mesh;
    ContourStyle contours;
  };
  struct LineItem {
    std::vector<Vec3> points;
    std::vector<Color> colors;
    Line3Style style;
  };
  struct TubeItem {
    std::vector<Vec3> points;
    std::vector<Color> colors;
    TubeStyle style;
  };
  struct SphereItem {
    Vec3 center;
    SphereStyle style;
  };
  struct LabelItem {
    Vec3 position;
    std::string text;
    TextStyle style;
    Vec2 offset_px;
  };

  Vec3 scale{1.0, 1.0, 1.0};  ///< world = data × scale, each > 0
  Camera camera;
  Lighting lighting;

  /// Adds a mesh. Throws std::invalid_argument when attribute sizes or indices are inconsistent.
  void add_mesh(Mesh mesh, const ContourStyle& contours = {});
  /// Adds a thick line through `points` (>= 2), optional per-point colours.
  void add_line(std::vector<Vec3> points, const Line3Style& style, std::vector<Color> colors = {});
  /// Adds a tube through `points` (>= 2), optional per-point colours.
  void add_tube(std::vector<Vec3> points, const TubeStyle& style, std::vector<Color> colors = {});
  void add_sphere(Vec3 center, const SphereStyle& style);
  /// Adds text anchored at a 3D point: projected, then drawn in 2D on top of the scene, shifted by
  /// `offset_px`. Labels behind the eye are dropped.
  void add_label(Vec3 position, std::string text, const TextStyle& style, Vec2 offset_px = {});

  /// Bounds of everything (label anchors included) in data and in world coordinates (empty box
  /// for an empty scene).
  Box3 data_bounds() const;
  Box3 world_bounds() const;
  Vec3 to_world(Vec3 data) const { return {data.x * scale.x, data.y * scale.y, data.z * scale.z}; }

  /// Fits the camera to world_bounds() for a viewport of `aspect`, keeping its angles and
  /// projection (see fit_camera).
  void fit_camera(double aspect, double margin = 0.04);

  /// Screen position (pixels, in the frame that holds `viewport`) and depth (0 near … 1 far) of a
  /// data point; nullopt when it is behind the eye.
  std::optional<Vec3> project(Vec3 data_point, const Rect& viewport) const;

  /// World units per output pixel at the distance of `world_point` (for pixel-sized primitives).
  double world_per_pixel(Vec3 world_point, double viewport_height_px) const;

  const std::vector<MeshItem>& meshes() const { return meshes_; }
  const std::vector<LineItem>& lines() const { return lines_; }
  const std::vector<TubeItem>& tubes() const { return tubes_; }
  const std::vector<SphereItem>& spheres() const { return spheres_; }
  const std::vector<LabelItem>& labels() const { return labels_; }

 private:
  std::vector<MeshItem> meshes_{};
  std::vector<LineItem> lines_{};
  std::vector<TubeItem> tubes_{};
  std::vector<SphereItem> spheres_{};
  std::vector<LabelItem> labels_{};
};

/// Projects many data points of a scene into a viewport with one set of matrices (Scene::project
/// recomputes the scene bounds on every call).
class ScenePoseCache {
 public:
  ScenePoseCache(const Scene& scene, const Rect& viewport);
  /// As Scene::project.
  std::optional<Vec3> project(Vec3 data_point) const;

 private:
  Vec3 scale_;
  Rect viewport_;
  Vec3 origin_;
  double view_projection_[16];
};

/// Column-major 4×4 matrices of a camera (GL conventions), for the backend and tests. `view`
/// applies to world coordinates relative to `origin` (the centre of the bounds), so positions can
/// be uploaded as floats without losing precision far from zero.
struct CameraMatrices {
  Vec3 origin;
  float view[16];
  float projection[16];
  double near_clip = 0.0, far_clip = 0.0;
};
/// View and projection matrices for `camera`, with near/far planes enclosing `world_bounds`.
CameraMatrices camera_matrices(const Camera& camera, const Box3& world_bounds, double aspect);

}  // namespace auvplan::render
