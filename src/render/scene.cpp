// SPDX-License-Identifier: MIT
#include "render/scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace auvplan::render {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

glm::dvec3 to_glm(const Vec3& v) { return {v.x, v.y, v.z}; }

// Unit vectors of the camera frame (right, up, forward) for its angles.
struct CameraFrame {
  glm::dvec3 right, up, forward;
};

CameraFrame camera_frame(double azimuth_deg, double elevation_deg) {
  const double az = azimuth_deg * kDegToRad, el = elevation_deg * kDegToRad;
  const glm::dvec3 to_eye(std::cos(el) * std::sin(az), std::cos(el) * std::cos(az), std::sin(el));
  const glm::dvec3 forward = -to_eye;
  // Right stays horizontal (z up), so the horizon is level at any azimuth.
  const glm::dvec3 right = glm::normalize(glm::dvec3(std::cos(az), -std::sin(az), 0.0)) * -1.0;
  const glm::dvec3 up = glm::cross(right, forward);
  return {right, up, forward};
}

void check_positive(double v, const char* name) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw std::invalid_argument(fmt::format("{} must be > 0, got {}", name, v));
  }
}

std::array<Vec3, 8> corners(const Box3& b) {
  return {Vec3{b.min.x, b.min.y, b.min.z}, Vec3{b.max.x, b.min.y, b.min.z},
          Vec3{b.min.x, b.max.y, b.min.z}, Vec3{b.max.x, b.max.y, b.min.z},
          Vec3{b.min.x, b.min.y, b.max.z}, Vec3{b.max.x, b.min.y, b.max.z},
          Vec3{b.min.x, b.max.y, b.max.z}, Vec3{b.max.x, b.max.y, b.max.z}};
}

}  // namespace

Vec3 Camera::eye() const {
  const CameraFrame f = camera_frame(azimuth_deg, elevation_deg);
  const glm::dvec3 e = to_glm(target) - f.forward * distance;
  return {e.x, e.y, e.z};
}

void Camera::validate() const {
  if (!(elevation_deg > -90.0 && elevation_deg < 90.0)) {
    throw std::invalid_argument(
        fmt::format("camera.elevation_deg must be in (-90, 90), got {}", elevation_deg));
  }
  if (!std::isfinite(azimuth_deg)) {
    throw std::invalid_argument(
        fmt::format("camera.azimuth_deg must be finite, got {}", azimuth_deg));
  }
  check_positive(distance, "camera.distance");
  if (!(fov_y_deg > 0.0 && fov_y_deg < 170.0)) {
    throw std::invalid_argument(
        fmt::format("camera.fov_y_deg must be in (0, 170), got {}", fov_y_deg));
  }
  check_positive(ortho_height, "camera.ortho_height");
}

Camera fit_camera(const Box3& box, double aspect, const Camera& view, double margin) {
  if (box.empty()) throw std::invalid_argument("fit_camera: the box is empty");
  check_positive(aspect, "fit_camera aspect");
  if (!(margin >= 0.0 && margin <= 0.45)) {
    throw std::invalid_argument(
        fmt::format("fit_camera margin must be in [0, 0.45], got {}", margin));
  }
  Camera cam = view;
  cam.validate();
  const CameraFrame f = camera_frame(cam.azimuth_deg, cam.elevation_deg);
  const auto pts = corners(box);
  glm::dvec3 target = to_glm(box.center());
  const double fill = 1.0 - 2.0 * margin;  // fraction of the viewport the box may cover
  const double ty = std::tan(0.5 * cam.fov_y_deg * kDegToRad) * fill;
  const double tx = ty * aspect;

  if (cam.projection == Projection::kOrthographic) {
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for (const Vec3& p : pts) {
      const glm::dvec3 d = to_glm(p) - target;
      xmin = std::min(xmin, glm::dot(d, f.right));
      xmax = std::max(xmax, glm::dot(d, f.right));
      ymin = std::min(ymin, glm::dot(d, f.up));
      ymax = std::max(ymax, glm::dot(d, f.up));
    }
    target += f.right * (0.5 * (xmin + xmax)) + f.up * (0.5 * (ymin + ymax));
    cam.ortho_height = std::max({(ymax - ymin) / fill, (xmax - xmin) / (fill * aspect), 1e-9});
    const glm::dvec3 size = to_glm(box.max) - to_glm(box.min);
    cam.distance = std::max(glm::length(size), 1e-9) * 2.0;
  } else {
    // Distance that puts every corner inside the frustum, then re-centre the projected box and
    // repeat (the perspective makes the box's image asymmetric about its centre).
    for (int iter = 0; iter < 4; ++iter) {
      double d = 1e-9;
      for (const Vec3& p : pts) {
        const glm::dvec3 q = to_glm(p) - target;
        const double x = glm::dot(q, f.right), y = glm::dot(q, f.up), z = glm::dot(q, f.forward);
        d = std::max({d, std::abs(x) / tx - z, std::abs(y) / ty - z});
      }
      double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
      for (const Vec3& p : pts) {
        const glm::dvec3 q = to_glm(p) - target;
        const double depth = d + glm::dot(q, f.forward);
        const double sx = glm::dot(q, f.right) / depth, sy = glm::dot(q, f.up) / depth;
        xmin = std::min(xmin, sx);
        xmax = std::max(xmax, sx);
        ymin = std::min(ymin, sy);
        ymax = std::max(ymax, sy);
      }
      // Shift the target so the projected box is centred (in slope units at distance d).
      target += f.right * (0.5 * (xmin + xmax) * d) + f.up * (0.5 * (ymin + ymax) * d);
      cam.distance = d;
    }
    // Final distance for the re-centred target.
    double d = 1e-9;
    for (const Vec3& p : pts) {
      const glm::dvec3 q = to_glm(p) - target;
      const double x = glm::dot(q, f.right), y = glm::dot(q, f.up), z = glm::dot(q, f.forward);
      d = std::max({d, std::abs(x) / tx - z, std::abs(y) / ty - z});
    }
    cam.distance = d;
  }
  cam.target = {target.x, target.y, target.z};
  return cam;
}

CameraMatrices camera_matrices(const Camera& camera, const Box3& world_bounds, double aspect) {
  camera.validate();
  check_positive(aspect, "camera aspect");
  const CameraFrame f = camera_frame(camera.azimuth_deg, camera.elevation_deg);
  CameraMatrices m;
  Box3 bounds = world_bounds;
  bounds.extend(camera.target);
  m.origin = bounds.center();
  const glm::dvec3 origin = to_glm(m.origin);
  const glm::dvec3 eye = to_glm(camera.eye()) - origin;
  const glm::dvec3 target = to_glm(camera.target) - origin;
  const glm::dmat4 view = glm::lookAt(eye, target, f.up);

  double zmin = 1e300, zmax = -1e300;  // distances along the view direction
  for (const Vec3& p : corners(bounds)) {
    const double z = glm::dot(to_glm(p) - origin - eye, f.forward);
    zmin = std::min(zmin, z);
    zmax = std::max(zmax, z);
  }
  const double extent = std::max(zmax - zmin, 1e-9);
  glm::dmat4 proj;
  if (camera.projection == Projection::kPerspective) {
    // Generous slack: pixel-sized markers and tubes reach beyond the bounds.
    m.far_clip = zmax + 0.2 * extent;
    m.near_clip = std::max(zmin - 0.2 * extent, m.far_clip * 1e-3);
    proj = glm::perspective(camera.fov_y_deg * kDegToRad, aspect, m.near_clip, m.far_clip);
  } else {
    m.near_clip = zmin - 0.2 * extent;
    m.far_clip = zmax + 0.2 * extent;
    const double h = 0.5 * camera.ortho_height, w = h * aspect;
    proj = glm::ortho(-w, w, -h, h, m.near_clip, m.far_clip);
  }
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      m.view[c * 4 + r] = static_cast<float>(view[c][r]);
      m.projection[c * 4 + r] = static_cast<float>(proj[c][r]);
    }
  }
  return m;
}

Mesh height_field_mesh(const HeightField& field, std::span<const Color> colors,
                       std::span<const double> scalars) {
  if (field.nx < 2 || field.ny < 2) {
    throw std::invalid_argument(
        fmt::format("height field must have nx, ny >= 2, got {}x{}", field.nx, field.ny));
  }
  const std::size_t n = static_cast<std::size_t>(field.nx) * static_cast<std::size_t>(field.ny);
  if (field.z.size() != n) {
    throw std::invalid_argument(
        fmt::format("height field z must have nx*ny = {} values, got {}", n, field.z.size()));
  }
  if (!colors.empty() && colors.size() != n) {
    throw std::invalid_argument(
        fmt::format("height field colors: expected {} values, got {}", n, colors.size()));
  }
  if (!scalars.empty() && scalars.size() != n) {
    throw std::invalid_argument(
        fmt::format("height field scalars: expected {} values, got {}", n, scalars.size()));
  }
  if (field.dx == 0.0 || field.dy == 0.0)
    throw std::invalid_argument("height field dx, dy must be non-zero");
  Mesh mesh;
  mesh.positions.resize(n);
  for (int j = 0; j < field.ny; ++j) {
    for (int i = 0; i < field.nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * field.nx + i;
      mesh.positions[k] = {field.x0 + i * field.dx, field.y0 + j * field.dy, field.z[k]};
    }
  }
  mesh.colors.assign(colors.begin(), colors.end());
  mesh.scalars.reserve(scalars.size());
  for (double s : scalars) mesh.scalars.push_back(static_cast<float>(s));
  mesh.indices.reserve(static_cast<std::size_t>(field.nx - 1) * (field.ny - 1) * 6);
  auto ok = [&](std::size_t k) { return std::isfinite(field.z[k]); };
  for (int j = 0; j + 1 < field.ny; ++j) {
    for (int i = 0; i + 1 < field.nx; ++i) {
      const auto a = static_cast<std::uint32_t>(j * field.nx + i);
      const auto b = a + 1;
      const auto c = a + static_cast<std::uint32_t>(field.nx);
      const auto d = c + 1;
      if (ok(a) && ok(b) && ok(d)) mesh.indices.insert(mesh.indices.end(), {a, b, d});
      if (ok(a) && ok(d) && ok(c)) mesh.indices.insert(mesh.indices.end(), {a, d, c});
    }
  }
  return mesh;
}

void Scene::add_mesh(Mesh mesh, const ContourStyle& contours) {
  const std::size_t n = mesh.positions.size();
  if (!mesh.normals.empty() && mesh.normals.size() != n) {
    throw std::invalid_argument(
        fmt::format("mesh normals: expected {} values, got {}", n, mesh.normals.size()));
  }
  if (!mesh.colors.empty() && mesh.colors.size() != n) {
    throw std::invalid_argument(
        fmt::format("mesh colors: expected {} values, got {}", n, mesh.colors.size()));
  }
  if (!mesh.scalars.empty() && mesh.scalars.size() != n) {
    throw std::invalid_argument(
        fmt::format("mesh scalars: expected {} values, got {}", n, mesh.scalars.size()));
  }
  if (mesh.indices.size() % 3 != 0) throw std::invalid_argument("mesh indices must come in threes");
  if (!(mesh.opacity > 0.0f && mesh.opacity <= 1.0f)) {
    throw std::invalid_argument(
        fmt::format("mesh opacity must be in (0, 1], got {}", mesh.opacity));
  }
  for (std::uint32_t i : mesh.indices) {
    if (i >= n)
      throw std::invalid_argument(fmt::format("mesh index {} out of range (n = {})", i, n));
  }
  if (contours.interval < 0.0 || contours.width_px <= 0.0 || contours.major_every < 0) {
    throw std::invalid_argument("contours: interval must be >= 0, width_px > 0, major_every >= 0");
  }
  meshes_.push_back({std::move(mesh), contours});
}

void Scene::add_line(std::vector<Vec3> points, const Line3Style& style, std::vector<Color> colors) {
  if (points.size() < 2) throw std::invalid_argument("a 3D line needs at least 2 points");
  if (!colors.empty() && colors.size() != points.size()) {
    throw std::invalid_argument("3D line colors must match its points");
  }
  check_positive(style.width_px, "line.width_px");
  lines_.push_back({std::move(points), std::move(colors), style});
}

void Scene::add_tube(std::vector<Vec3> points, const TubeStyle& style, std::vector<Color> colors) {
  if (points.size() < 2) throw std::invalid_argument("a tube needs at least 2 points");
  if (!colors.empty() && colors.size() != points.size()) {
    throw std::invalid_argument("tube colors must match its points");
  }
  check_positive(style.radius, "tube.radius");
  if (style.sides < 3)
    throw std::invalid_argument(fmt::format("tube.sides must be >= 3, got {}", style.sides));
  tubes_.push_back({std::move(points), std::move(colors), style});
}

void Scene::add_sphere(Vec3 center, const SphereStyle& style) {
  check_positive(style.radius, "sphere.radius");
  spheres_.push_back({center, style});
}

void Scene::add_label(Vec3 position, std::string text, const TextStyle& style, Vec2 offset_px) {
  check_positive(style.size_px, "label.size_px");
  labels_.push_back({position, std::move(text), style, offset_px});
}

Box3 Scene::data_bounds() const {
  Box3 b;
  for (const auto& m : meshes_) {
    for (const Vec3& p : m.mesh.positions) {
      if (std::isfinite(p.z)) b.extend(p);
    }
  }
  for (const auto& l : lines_)
    for (const Vec3& p : l.points) b.extend(p);
  for (const auto& t : tubes_)
    for (const Vec3& p : t.points) b.extend(p);
  for (const auto& s : spheres_) b.extend(s.center);
  for (const auto& l : labels_) b.extend(l.position);  // so fitted cameras keep labels in view
  return b;
}

Box3 Scene::world_bounds() const {
  const Box3 d = data_bounds();
  if (d.empty()) return d;
  Box3 w;
  w.extend(to_world(d.min));
  w.extend(to_world(d.max));
  // World-sized tubes and spheres reach beyond their centre lines.
  auto grow = [&](Vec3 c, double r) {
    w.extend(Vec3{c.x - r, c.y - r, c.z - r});
    w.extend(Vec3{c.x + r, c.y + r, c.z + r});
  };
  for (const auto& t : tubes_) {
    if (t.style.unit != SizeUnit::kWorld) continue;
    for (const Vec3& p : t.points) grow(to_world(p), t.style.radius);
  }
  for (const auto& s : spheres_) {
    if (s.style.unit == SizeUnit::kWorld) grow(to_world(s.center), s.style.radius);
  }
  return w;
}

void Scene::fit_camera(double aspect, double margin) {
  camera = render::fit_camera(world_bounds(), aspect, camera, margin);
}

std::optional<Vec3> Scene::project(Vec3 data_point, const Rect& viewport) const {
  return ScenePoseCache(*this, viewport).project(data_point);
}

ScenePoseCache::ScenePoseCache(const Scene& scene, const Rect& viewport)
    : scale_(scene.scale), viewport_(viewport) {
  const CameraMatrices m =
      camera_matrices(scene.camera, scene.world_bounds(), viewport.width / viewport.height);
  origin_ = m.origin;
  // The same float matrices the GPU gets, multiplied in double.
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      double s = 0.0;
      for (int k = 0; k < 4; ++k) {
        s += static_cast<double>(m.projection[k * 4 + r]) * static_cast<double>(m.view[c * 4 + k]);
      }
      view_projection_[c * 4 + r] = s;
    }
  }
}

std::optional<Vec3> ScenePoseCache::project(Vec3 data_point) const {
  const double p[4] = {data_point.x * scale_.x - origin_.x, data_point.y * scale_.y - origin_.y,
                       data_point.z * scale_.z - origin_.z, 1.0};
  double clip[4] = {0, 0, 0, 0};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) clip[r] += view_projection_[c * 4 + r] * p[c];
  }
  if (clip[3] <= 1e-12) return std::nullopt;
  const double nx = clip[0] / clip[3], ny = clip[1] / clip[3], nz = clip[2] / clip[3];
  return Vec3{viewport_.x + 0.5 * (nx + 1.0) * viewport_.width,
              viewport_.y + 0.5 * (1.0 - ny) * viewport_.height, 0.5 * (nz + 1.0)};
}

double Scene::world_per_pixel(Vec3 world_point, double viewport_height_px) const {
  if (camera.projection == Projection::kOrthographic)
    return camera.ortho_height / viewport_height_px;
  const CameraFrame f = camera_frame(camera.azimuth_deg, camera.elevation_deg);
  const double dist =
      std::max(glm::dot(to_glm(world_point) - to_glm(camera.eye()), f.forward), 1e-9);
  return 2.0 * dist * std::tan(0.5 * camera.fov_y_deg * kDegToRad) / viewport_height_px;
}

}  // namespace auvplan::render
