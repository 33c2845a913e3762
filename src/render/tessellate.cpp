// SPDX-License-Identifier: MIT
#include "render/tessellate.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace auvplan::render::detail {
namespace {

constexpr double kPi = std::numbers::pi;

Vec2 sub(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
Vec2 plus(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
Vec2 mul(Vec2 a, double s) { return {a.x * s, a.y * s}; }
double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
double len(Vec2 a) { return std::sqrt(dot(a, a)); }
Vec2 normalized(Vec2 a) {
  const double l = len(a);
  return l > 0.0 ? mul(a, 1.0 / l) : Vec2{1.0, 0.0};
}

Vertex2D vtx(Vec2 p, Color c, Mode2D mode, double u = 0, double v = 0, double w = 0) {
  return {static_cast<float>(p.x),
          static_cast<float>(p.y),
          c.r,
          c.g,
          c.b,
          c.a,
          static_cast<float>(u),
          static_cast<float>(v),
          static_cast<float>(w),
          static_cast<float>(static_cast<int>(mode))};
}

Color lerp(Color a, Color b, double t) {
  const auto u = static_cast<float>(t);
  return {a.r + u * (b.r - a.r), a.g + u * (b.g - a.g), a.b + u * (b.b - a.b),
          a.a + u * (b.a - a.a)};
}

std::optional<Rect> intersect(const std::optional<Rect>& a, const Rect& b) {
  if (!a) return b;
  const double x0 = std::max(a->left(), b.left()), y0 = std::max(a->top(), b.top());
  const double x1 = std::min(a->right(), b.right()), y1 = std::min(a->bottom(), b.bottom());
  return Rect{x0, y0, std::max(0.0, x1 - x0), std::max(0.0, y1 - y0)};
}

bool same_clip(const std::optional<Rect>& a, const std::optional<Rect>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  return a->x == b->x && a->y == b->y && a->width == b->width && a->height == b->height;
}

// Splits a polyline into dashes by arc length; colours interpolate along with the points.
void split_dashes(const std::vector<Vec2>& pts, const std::vector<Color>& cols,
                  const std::vector<double>& dash, std::vector<std::vector<Vec2>>& out_pts,
                  std::vector<std::vector<Color>>& out_cols) {
  std::size_t di = 0;
  double left = dash[0];
  bool on = true;
  std::vector<Vec2> cur{pts[0]};
  std::vector<Color> cur_c;
  if (!cols.empty()) cur_c.push_back(cols[0]);
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const Vec2 a = pts[i], b = pts[i + 1];
    const double seg = len(sub(b, a));
    double t0 = 0.0;
    while (seg - t0 > left) {
      t0 += left;
      const double f = t0 / seg;
      const Vec2 p = plus(a, mul(sub(b, a), f));
      if (on) {
        cur.push_back(p);
        if (!cols.empty()) cur_c.push_back(lerp(cols[i], cols[i + 1], f));
        out_pts.push_back(std::move(cur));
        out_cols.push_back(std::move(cur_c));
      }
      cur = {p};
      cur_c.clear();
      if (!cols.empty()) cur_c.push_back(lerp(cols[i], cols[i + 1], f));
      on = !on;
      di = (di + 1) % dash.size();
      left = dash[di];
    }
    left -= seg - t0;
    cur.push_back(b);
    if (!cols.empty()) cur_c.push_back(cols[i + 1]);
  }
  if (on && cur.size() >= 2) {
    out_pts.push_back(std::move(cur));
    out_cols.push_back(std::move(cur_c));
  }
}

}  // namespace

Batch2D& Tessellator2D::batch_for(DrawList2D& out, const GlyphAtlas* atlas, const Image* image,
                                  ImageFilter filter) {
  if (!out.batches.empty()) {
    Batch2D& b = out.batches.back();
    const bool atlas_ok = atlas == nullptr || b.atlas == nullptr || b.atlas == atlas;
    const bool image_ok =
        image == nullptr || b.image == nullptr || (b.image == image && b.filter == filter);
    if (!b.stencil_polygon && same_clip(b.clip, clip_) && atlas_ok && image_ok &&
        b.first + b.count == out.vertices.size()) {
      if (atlas != nullptr) b.atlas = atlas;
      if (image != nullptr) {
        b.image = image;
        b.filter = filter;
      }
      return b;
    }
  }
  Batch2D b;
  b.first = out.vertices.size();
  b.atlas = atlas;
  b.image = image;
  b.filter = filter;
  b.clip = clip_;
  out.batches.push_back(b);
  return out.batches.back();
}

void Tessellator2D::add(const Canvas::Command& command, DrawList2D& out) {
  std::visit(
      [&](const auto& cmd) {
        using T = std::decay_t<decltype(cmd)>;
        if constexpr (std::is_same_v<T, Canvas::LineCmd>) {
          add_polyline(cmd, out);
        } else if constexpr (std::is_same_v<T, Canvas::PolygonCmd>) {
          Batch2D b;
          b.first = out.vertices.size();
          b.clip = clip_;
          b.stencil_polygon = true;
          double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
          for (const Vec2& p : cmd.points) {
            x0 = std::min(x0, p.x);
            y0 = std::min(y0, p.y);
            x1 = std::max(x1, p.x);
            y1 = std::max(y1, p.y);
          }
          for (std::size_t i = 1; i + 1 < cmd.points.size(); ++i) {
            out.vertices.push_back(vtx(cmd.points[0], cmd.color, Mode2D::kSolid));
            out.vertices.push_back(vtx(cmd.points[i], cmd.color, Mode2D::kSolid));
            out.vertices.push_back(vtx(cmd.points[i + 1], cmd.color, Mode2D::kSolid));
          }
          b.cover_first = out.vertices.size();
          const Vec2 q[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
          for (int k : {0, 1, 2, 0, 2, 3})
            out.vertices.push_back(vtx(q[k], cmd.color, Mode2D::kSolid));
          b.count = out.vertices.size() - b.first;
          out.batches.push_back(b);
        } else if constexpr (std::is_same_v<T, Canvas::RectCmd>) {
          const Rect& r = cmd.rect;
          add_convex({{r.left(), r.top()},
                      {r.right(), r.top()},
                      {r.right(), r.bottom()},
                      {r.left(), r.bottom()}},
                     cmd.color, out);
        } else if constexpr (std::is_same_v<T, Canvas::MarkerCmd>) {
          add_markers(cmd, out);
        } else if constexpr (std::is_same_v<T, Canvas::ImageCmd>) {
          Batch2D& b = batch_for(out, nullptr, cmd.image.get(), cmd.filter);
          const Rect& r = cmd.dst;
          const Vec2 q[4] = {{r.left(), r.top()},
                             {r.right(), r.top()},
                             {r.right(), r.bottom()},
                             {r.left(), r.bottom()}};
          const double uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
          for (int k : {0, 1, 2, 0, 2, 3}) {
            out.vertices.push_back(vtx(q[k], colors::kWhite, Mode2D::kImage, uv[k][0], uv[k][1]));
          }
          b.count += 6;
        } else if constexpr (std::is_same_v<T, Canvas::TextCmd>) {
          add_text(cmd.anchor, cmd.text, cmd.style, out);
        } else if constexpr (std::is_same_v<T, Canvas::ClipCmd>) {
          if (cmd.push) {
            clip_stack_.push_back(clip_);
            clip_ = intersect(clip_, cmd.rect);
          } else if (!clip_stack_.empty()) {
            clip_ = clip_stack_.back();
            clip_stack_.pop_back();
          }
        } else {
          static_assert(std::is_same_v<T, Canvas::SceneCmd>);  // drawn by the backend
        }
      },
      command);
}

void Tessellator2D::add_text(Vec2 anchor, std::string_view text, const TextStyle& style,
                             DrawList2D& out) {
  const GlyphAtlas* atlas = nullptr;
  const std::vector<GlyphQuad> quads = font_.layout(text, style, anchor, oversample_, &atlas);
  if (quads.empty()) return;
  Batch2D& b = batch_for(out, atlas, nullptr, ImageFilter::kLinear);
  for (const GlyphQuad& q : quads) {
    const double uv[4][2] = {{q.s0, q.t0}, {q.s0, q.t1}, {q.s1, q.t1}, {q.s1, q.t0}};
    for (int k : {0, 1, 2, 0, 2, 3}) {
      out.vertices.push_back(vtx(q.corners[k], style.color, Mode2D::kText, uv[k][0], uv[k][1]));
    }
    b.count += 6;
  }
}

void Tessellator2D::add_convex(const std::vector<Vec2>& pts, Color color, DrawList2D& out) {
  Batch2D& b = batch_for(out, nullptr, nullptr, ImageFilter::kLinear);
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
    out.vertices.push_back(vtx(pts[0], color, Mode2D::kSolid));
    out.vertices.push_back(vtx(pts[i], color, Mode2D::kSolid));
    out.vertices.push_back(vtx(pts[i + 1], color, Mode2D::kSolid));
    b.count += 3;
  }
}

void Tessellator2D::add_disc(Vec2 c, double radius, Color color, DrawList2D& out) {
  Batch2D& b = batch_for(out, nullptr, nullptr, ImageFilter::kLinear);
  const double e = radius + 1.0;
  const Vec2 q[4] = {
      {c.x - e, c.y - e}, {c.x + e, c.y - e}, {c.x + e, c.y + e}, {c.x - e, c.y + e}};
  const double off[4][2] = {{-e, -e}, {e, -e}, {e, e}, {-e, e}};
  for (int k : {0, 1, 2, 0, 2, 3}) {
    out.vertices.push_back(vtx(q[k], color, Mode2D::kDisc, off[k][0], off[k][1], radius));
  }
  b.count += 6;
}

void Tessellator2D::add_polyline(const Canvas::LineCmd& cmd, DrawList2D& out) {
  std::vector<Vec2> pts;
  std::vector<Color> cols;
  for (std::size_t i = 0; i < cmd.points.size(); ++i) {
    const Vec2 p = cmd.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    if (!pts.empty() && len(sub(p, pts.back())) < 1e-9) continue;
    pts.push_back(p);
    if (!cmd.colors.empty()) cols.push_back(cmd.colors[i]);
  }
  bool closed = cmd.closed;
  if (closed && pts.size() >= 2 && len(sub(pts.front(), pts.back())) < 1e-9) {
    pts.pop_back();
    if (!cols.empty()) cols.pop_back();
  }
  if (pts.size() < 2) return;
  if (cmd.style.dash.empty()) {
    add_stroke(pts, cols, cmd.style, closed && pts.size() >= 3, out);
    return;
  }
  if (closed) {
    pts.push_back(pts.front());
    if (!cols.empty()) cols.push_back(cols.front());
  }
  std::vector<std::vector<Vec2>> pieces;
  std::vector<std::vector<Color>> piece_cols;
  split_dashes(pts, cols, cmd.style.dash, pieces, piece_cols);
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    add_stroke(pieces[i], piece_cols[i], cmd.style, false, out);
  }
}

void Tessellator2D::add_stroke(const std::vector<Vec2>& pts, const std::vector<Color>& cols,
                               const LineStyle& style, bool closed, DrawList2D& out) {
  const std::size_t n = pts.size();
  if (n < 2) return;
  const double hw = std::max(0.5, 0.5 * style.width_px);
  const double coverage = std::min(1.0, style.width_px);
  const double e = hw + 1.0;  // geometric half extent: the AA fringe lies outside the line
  auto color_at = [&](std::size_t k) { return cols.empty() ? style.color : cols[k % n]; };
  const std::size_t nseg = closed ? n : n - 1;
  std::vector<Vec2> t(nseg), nrm(nseg);
  for (std::size_t i = 0; i < nseg; ++i) {
    t[i] = normalized(sub(pts[(i + 1) % n], pts[i]));
    nrm[i] = {-t[i].y, t[i].x};
  }
  Batch2D& b = batch_for(out, nullptr, nullptr, ImageFilter::kLinear);
  auto tri = [&](const Vertex2D& a, const Vertex2D& c, const Vertex2D& d) {
    out.vertices.push_back(a);
    out.vertices.push_back(c);
    out.vertices.push_back(d);
    b.count += 3;
  };
  auto round_fan = [&](Vec2 c, Color col) {
    constexpr int kSegs = 16;
    const Vertex2D centre = vtx(c, col, Mode2D::kLine, 0.0, hw, coverage);
    for (int k = 0; k < kSegs; ++k) {
      const double a0 = 2 * kPi * k / kSegs, a1 = 2 * kPi * (k + 1) / kSegs;
      // Circumscribed polygon so the fringe is complete between rim vertices.
      const double r = e / std::cos(kPi / kSegs);
      tri(centre,
          vtx({c.x + r * std::cos(a0), c.y + r * std::sin(a0)}, col, Mode2D::kLine, e, hw,
              coverage),
          vtx({c.x + r * std::cos(a1), c.y + r * std::sin(a1)}, col, Mode2D::kLine, e, hw,
              coverage));
    }
  };
  // Offset (left side, length e) of point k for segment `seg`, mitred with its neighbour when
  // the join is gentle enough; `broken` reports a join that needs a round fill instead.
  constexpr double kMiterLimit = 4.0;
  auto offset = [&](std::size_t k, std::size_t seg, bool& broken) -> Vec2 {
    broken = false;
    const bool has_prev = closed || k > 0;
    const bool has_next = closed || k + 1 < n;
    if (!has_prev || !has_next) return mul(nrm[seg], e);
    const std::size_t in = (k + nseg - 1) % nseg, outs = k % nseg;
    const Vec2 m = plus(nrm[in], nrm[outs]);
    const double ml = len(m);
    if (ml < 1e-6) {
      broken = true;
      return mul(nrm[seg], e);
    }
    const Vec2 mu = mul(m, 1.0 / ml);
    const double scale = 1.0 / dot(mu, nrm[outs]);
    if (scale > kMiterLimit) {
      broken = true;
      return mul(nrm[seg], e);
    }
    return mul(mu, e * scale);
  };
  for (std::size_t i = 0; i < nseg; ++i) {
    const std::size_t k0 = i, k1 = (i + 1) % n;
    Vec2 p0 = pts[k0], p1 = pts[k1];
    bool broken0 = false, broken1 = false;
    const Vec2 o0 = offset(k0, i, broken0), o1 = offset(k1, i, broken1);
    if (!closed && style.cap == LineCap::kSquare) {
      if (k0 == 0) p0 = sub(p0, mul(t[i], hw));
      if (k1 == n - 1) p1 = plus(p1, mul(t[i], hw));
    }
    const Color c0 = color_at(k0), c1 = color_at(k1);
    const Vertex2D a = vtx(plus(p0, o0), c0, Mode2D::kLine, e, hw, coverage);
    const Vertex2D bb = vtx(sub(p0, o0), c0, Mode2D::kLine, -e, hw, coverage);
    const Vertex2D c = vtx(plus(p1, o1), c1, Mode2D::kLine, e, hw, coverage);
    const Vertex2D d = vtx(sub(p1, o1), c1, Mode2D::kLine, -e, hw, coverage);
    tri(a, bb, d);
    tri(a, d, c);
    if (broken1) round_fan(pts[k1], c1);
  }
  if (!closed && style.cap == LineCap::kRound) {
    round_fan(pts.front(), color_at(0));
    round_fan(pts.back(), color_at(n - 1));
  }
}

void Tessellator2D::add_markers(const Canvas::MarkerCmd& cmd, DrawList2D& out) {
  const MarkerStyle& s = cmd.style;
  const double r = 0.5 * s.size_px;
  const bool edged = s.edge.a > 0.0f && s.edge_width_px > 0.0;
  for (const Vec2& c : cmd.centers) {
    std::vector<Vec2> shape;
    switch (s.shape) {
      case MarkerShape::kCircle:
        if (edged && s.fill.a < 1.0f) {
          // A see-through fill (hollow markers) must not show an edge-coloured disc under it:
          // the edge is a ring then.
          if (s.fill.a > 0.0f && r > s.edge_width_px) add_disc(c, r - s.edge_width_px, s.fill, out);
          const double ring = std::max(r - 0.5 * s.edge_width_px, 0.5 * s.edge_width_px);
          constexpr int kSides = 48;
          std::vector<Vec2> pts;
          for (int k = 0; k < kSides; ++k) {
            const double a = 2.0 * kPi * k / kSides;
            pts.push_back({c.x + ring * std::cos(a), c.y + ring * std::sin(a)});
          }
          LineStyle ls;
          ls.color = s.edge;
          ls.width_px = s.edge_width_px;
          add_stroke(pts, {}, ls, true, out);
        } else if (edged) {
          add_disc(c, r, s.edge, out);
          if (r > s.edge_width_px) add_disc(c, r - s.edge_width_px, s.fill, out);
        } else {
          add_disc(c, r, s.fill, out);
        }
        continue;
      case MarkerShape::kCross:
      case MarkerShape::kPlus: {
        LineStyle ls;
        ls.color = edged ? s.edge : s.fill;
        ls.width_px = edged ? s.edge_width_px : std::max(1.5, 0.18 * s.size_px);
        const double a = s.shape == MarkerShape::kCross ? r * std::sqrt(0.5) : r;
        if (s.shape == MarkerShape::kCross) {
          add_stroke({{c.x - a, c.y - a}, {c.x + a, c.y + a}}, {}, ls, false, out);
          add_stroke({{c.x - a, c.y + a}, {c.x + a, c.y - a}}, {}, ls, false, out);
        } else {
          add_stroke({{c.x - a, c.y}, {c.x + a, c.y}}, {}, ls, false, out);
          add_stroke({{c.x, c.y - a}, {c.x, c.y + a}}, {}, ls, false, out);
        }
        continue;
      }
      case MarkerShape::kSquare: {
        const double h = r * 0.886;  // same area as the circle
        shape = {{c.x - h, c.y - h}, {c.x + h, c.y - h}, {c.x + h, c.y + h}, {c.x - h, c.y + h}};
        break;
      }
      case MarkerShape::kDiamond:
        shape = {{c.x, c.y - r}, {c.x + r, c.y}, {c.x, c.y + r}, {c.x - r, c.y}};
        break;
      case MarkerShape::kTriangleUp:
        shape = {
            {c.x, c.y - r}, {c.x + 0.866 * r, c.y + 0.5 * r}, {c.x - 0.866 * r, c.y + 0.5 * r}};
        break;
      case MarkerShape::kTriangleDown:
        shape = {
            {c.x, c.y + r}, {c.x - 0.866 * r, c.y - 0.5 * r}, {c.x + 0.866 * r, c.y - 0.5 * r}};
        break;
    }
    add_convex(shape, s.fill, out);
    if (edged) {
      LineStyle ls;
      ls.color = s.edge;
      ls.width_px = s.edge_width_px;
      add_stroke(shape, {}, ls, true, out);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// 3D

namespace {

struct V3 {
  double x, y, z;
};
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(V3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot3(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross3(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
V3 norm3(V3 a, V3 fallback = {0, 0, 1}) {
  const double l = std::sqrt(dot3(a, a));
  return l > 1e-300 ? a * (1.0 / l) : fallback;
}

MeshVertex mesh_vertex(V3 p, V3 n, Color c, float scalar = 0.0f) {
  return {static_cast<float>(p.x),
          static_cast<float>(p.y),
          static_cast<float>(p.z),
          static_cast<float>(n.x),
          static_cast<float>(n.y),
          static_cast<float>(n.z),
          c.r,
          c.g,
          c.b,
          scalar};
}

}  // namespace

SceneGeometry build_scene_geometry(const Scene& scene, const Rect& viewport) {
  SceneGeometry g;
  const Box3 wb = scene.world_bounds();
  g.matrices = camera_matrices(scene.camera, wb, viewport.width / viewport.height);
  const V3 origin{g.matrices.origin.x, g.matrices.origin.y, g.matrices.origin.z};
  const V3 scale{scene.scale.x, scene.scale.y, scene.scale.z};
  auto world = [&](const Vec3& p) { return V3{p.x * scale.x, p.y * scale.y, p.z * scale.z}; };
  auto rel = [&](const Vec3& p) { return world(p) - origin; };

  for (const Scene::MeshItem& item : scene.meshes()) {
    const Mesh& m = item.mesh;
    MeshBatch batch;
    batch.contours = m.scalars.empty() ? ContourStyle{} : item.contours;
    if (m.scalars.empty()) batch.contours.interval = 0.0;
    const std::size_t n = m.positions.size();
    std::vector<V3> pos(n), nrm(n, V3{0, 0, 0});
    for (std::size_t i = 0; i < n; ++i) pos[i] = rel(m.positions[i]);
    if (m.normals.empty()) {
      for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const std::uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
        const V3 fn = cross3(pos[b] - pos[a], pos[c] - pos[a]);  // length = 2 × area
        nrm[a] = nrm[a] + fn;
        nrm[b] = nrm[b] + fn;
        nrm[c] = nrm[c] + fn;
      }
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        nrm[i] = {m.normals[i].x / scale.x, m.normals[i].y / scale.y, m.normals[i].z / scale.z};
      }
    }
    batch.vertices.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      batch.vertices[i] =
          mesh_vertex(pos[i], norm3(nrm[i]), m.colors.empty() ? m.color : m.colors[i],
                      m.scalars.empty() ? 0.0f : m.scalars[i]);
    }
    batch.indices = m.indices;
    batch.opacity = m.opacity;
    g.meshes.push_back(std::move(batch));
  }

  const double vh = viewport.height;
  const Vec3 target = scene.camera.target;
  for (const Scene::TubeItem& item : scene.tubes()) {
    const TubeStyle& s = item.style;
    const double radius =
        s.unit == SizeUnit::kWorld ? s.radius : s.radius * scene.world_per_pixel(target, vh);
    std::vector<V3> p;
    std::vector<Color> cols;
    for (std::size_t i = 0; i < item.points.size(); ++i) {
      const V3 q = rel(item.points[i]);
      if (!p.empty() && dot3(q - p.back(), q - p.back()) < 1e-24) continue;
      p.push_back(q);
      cols.push_back(item.colors.empty() ? s.color : item.colors[i]);
    }
    if (p.size() < 2) continue;
    MeshBatch batch;
    batch.on_top = s.on_top;
    batch.headlight = true;
    const std::size_t n = p.size();
    const auto sides = static_cast<std::size_t>(s.sides);
    // Parallel-transported frames keep the tube from twisting.
    V3 tangent = norm3(p[1] - p[0]);
    V3 normal = std::abs(tangent.z) < 0.9 ? norm3(cross3(tangent, {0, 0, 1}))
                                          : norm3(cross3(tangent, {1, 0, 0}));
    for (std::size_t k = 0; k < n; ++k) {
      const V3 tk = k == 0       ? norm3(p[1] - p[0])
                    : k + 1 == n ? norm3(p[k] - p[k - 1])
                                 : norm3(p[k + 1] - p[k - 1], tangent);
      normal = norm3(normal - tk * dot3(normal, tk), normal);
      tangent = tk;
      const V3 binormal = cross3(tk, normal);
      for (std::size_t j = 0; j < sides; ++j) {
        const double a = 2.0 * kPi * static_cast<double>(j) / static_cast<double>(sides);
        const V3 dir = normal * std::cos(a) + binormal * std::sin(a);
        batch.vertices.push_back(mesh_vertex(p[k] + dir * radius, dir, cols[k]));
      }
    }
    for (std::size_t k = 0; k + 1 < n; ++k) {
      for (std::size_t j = 0; j < sides; ++j) {
        const auto a = static_cast<std::uint32_t>(k * sides + j);
        const auto b = static_cast<std::uint32_t>(k * sides + (j + 1) % sides);
        const auto c = a + static_cast<std::uint32_t>(sides);
        const auto d = b + static_cast<std::uint32_t>(sides);
        batch.indices.insert(batch.indices.end(), {a, b, d, a, d, c});
      }
    }
    // Flat end caps.
    for (int end = 0; end < 2; ++end) {
      const std::size_t k = end == 0 ? 0 : n - 1;
      const V3 out_dir = end == 0 ? norm3(p[0] - p[1]) : norm3(p[n - 1] - p[n - 2]);
      const auto centre = static_cast<std::uint32_t>(batch.vertices.size());
      batch.vertices.push_back(mesh_vertex(p[k], out_dir, cols[k]));
      for (std::size_t j = 0; j < sides; ++j) {
        const MeshVertex& rim = batch.vertices[k * sides + j];
        MeshVertex v = rim;
        v.nx = static_cast<float>(out_dir.x);
        v.ny = static_cast<float>(out_dir.y);
        v.nz = static_cast<float>(out_dir.z);
        batch.vertices.push_back(v);
      }
      for (std::size_t j = 0; j < sides; ++j) {
        batch.indices.insert(batch.indices.end(),
                             {centre, centre + 1 + static_cast<std::uint32_t>(j),
                              centre + 1 + static_cast<std::uint32_t>((j + 1) % sides)});
      }
    }
    g.meshes.push_back(std::move(batch));
  }

  // All spheres of one depth mode share a batch: a UV sphere, 24 × 16.
  constexpr int kSlices = 24, kStacks = 16;
  MeshBatch spheres[2];
  spheres[1].on_top = true;
  spheres[0].headlight = spheres[1].headlight = true;
  for (const Scene::SphereItem& item : scene.spheres()) {
    const SphereStyle& s = item.style;
    const Vec3 wc = scene.to_world(item.center);
    const double radius =
        s.unit == SizeUnit::kWorld ? s.radius : s.radius * scene.world_per_pixel(wc, vh);
    const V3 c = rel(item.center);
    MeshBatch& batch = spheres[s.on_top ? 1 : 0];
    const auto base = static_cast<std::uint32_t>(batch.vertices.size());
    for (int i = 0; i <= kStacks; ++i) {
      const double phi = kPi * i / kStacks;
      for (int j = 0; j <= kSlices; ++j) {
        const double th = 2.0 * kPi * j / kSlices;
        const V3 dir{std::sin(phi) * std::cos(th), std::sin(phi) * std::sin(th), std::cos(phi)};
        batch.vertices.push_back(mesh_vertex(c + dir * radius, dir, s.color));
      }
    }
    for (int i = 0; i < kStacks; ++i) {
      for (int j = 0; j < kSlices; ++j) {
        const auto a = base + static_cast<std::uint32_t>(i * (kSlices + 1) + j);
        const auto b = a + 1;
        const auto cc = a + static_cast<std::uint32_t>(kSlices + 1);
        const auto d = cc + 1;
        batch.indices.insert(batch.indices.end(), {a, cc, b, b, cc, d});
      }
    }
  }
  for (MeshBatch& b : spheres) {
    if (!b.vertices.empty()) g.meshes.push_back(std::move(b));
  }

  for (const Scene::LineItem& item : scene.lines()) {
    LineBatch batch;
    batch.width_px = static_cast<float>(item.style.width_px);
    batch.on_top = item.style.on_top;
    std::vector<V3> p;
    std::vector<Color> cols;
    for (std::size_t i = 0; i < item.points.size(); ++i) {
      const V3 q = rel(item.points[i]);
      if (!p.empty() && dot3(q - p.back(), q - p.back()) < 1e-24) continue;
      p.push_back(q);
      cols.push_back(item.colors.empty() ? item.style.color : item.colors[i]);
    }
    if (p.size() < 2) continue;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const V3 prev = k == 0 ? p[k] : p[k - 1];
      const V3 next = k + 1 == p.size() ? p[k] : p[k + 1];
      for (float side : {-1.0f, 1.0f}) {
        const Color& c = cols[k];
        batch.vertices.push_back({static_cast<float>(p[k].x), static_cast<float>(p[k].y),
                                  static_cast<float>(p[k].z), static_cast<float>(prev.x),
                                  static_cast<float>(prev.y), static_cast<float>(prev.z),
                                  static_cast<float>(next.x), static_cast<float>(next.y),
                                  static_cast<float>(next.z), side, c.r, c.g, c.b, c.a});
      }
    }
    for (std::uint32_t k = 0; k + 1 < p.size(); ++k) {
      const std::uint32_t a = 2 * k;
      batch.indices.insert(batch.indices.end(), {a, a + 1, a + 2, a + 1, a + 3, a + 2});
    }
    g.lines.push_back(std::move(batch));
  }

  const Lighting& l = scene.lighting;
  const double laz =
      (l.camera_relative ? l.azimuth_deg + scene.camera.azimuth_deg + 180.0 : l.azimuth_deg) * kPi /
      180.0;
  const double lel = l.elevation_deg * kPi / 180.0;
  const V3 ld =
      norm3({std::cos(lel) * std::sin(laz), std::cos(lel) * std::cos(laz), std::sin(lel)});
  const Vec3 eye = scene.camera.eye();
  const V3 vd = norm3(V3{eye.x, eye.y, eye.z} - V3{target.x, target.y, target.z});
  g.light_dir[0] = static_cast<float>(ld.x);
  g.light_dir[1] = static_cast<float>(ld.y);
  g.light_dir[2] = static_cast<float>(ld.z);
  // Headlight: from the eye, turned up and to the left by about 30° each.
  const V3 right = norm3(cross3(vd * -1.0, {0, 0, 1}), {1, 0, 0});
  const V3 up = cross3(right, vd * -1.0);
  const V3 hd = norm3(vd + up * 0.6 - right * 0.5);
  g.headlight_dir[0] = static_cast<float>(hd.x);
  g.headlight_dir[1] = static_cast<float>(hd.y);
  g.headlight_dir[2] = static_cast<float>(hd.z);
  g.view_dir[0] = static_cast<float>(vd.x);
  g.view_dir[1] = static_cast<float>(vd.y);
  g.view_dir[2] = static_cast<float>(vd.z);
  return g;
}

}  // namespace auvplan::render::detail
