// SPDX-License-Identifier: MIT
#include "figures/contours.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace auvplan::figures {
namespace {

// Grid edges get ids: 2·(j·nx + i) for the edge from node (i, j) east to (i + 1, j), and
// 2·(j·nx + i) + 1 for the edge north to (i, j + 1).
using EdgeId = std::int64_t;

struct Segment {
  EdgeId a, b;
};

struct LevelTracer {
  const terrain::ElevationGrid& g;
  double level;

  double value(int i, int j) const { return g.at(i, j); }

  EdgeId east(int i, int j) const { return 2 * (static_cast<EdgeId>(j) * g.nx + i); }
  EdgeId north(int i, int j) const { return east(i, j) + 1; }

  // Where the level crosses an edge, interpolated linearly between its end nodes.
  std::pair<double, double> point(EdgeId id) const {
    const EdgeId node = id / 2;
    const int i = static_cast<int>(node % g.nx), j = static_cast<int>(node / g.nx);
    const bool is_north = (id % 2) == 1;
    const int i2 = is_north ? i : i + 1, j2 = is_north ? j + 1 : j;
    const double a = value(i, j), b = value(i2, j2);
    const double t = b == a ? 0.5 : std::clamp((level - a) / (b - a), 0.0, 1.0);
    return {g.x0 + g.dx * (i + (i2 - i) * t), g.y0 + g.dy * (j + (j2 - j) * t)};
  }

  std::vector<Segment> segments() const {
    std::vector<Segment> out;
    for (int j = 0; j + 1 < g.ny; ++j) {
      for (int i = 0; i + 1 < g.nx; ++i) {
        const double v0 = value(i, j), v1 = value(i + 1, j), v2 = value(i + 1, j + 1),
                     v3 = value(i, j + 1);
        if (!std::isfinite(v0) || !std::isfinite(v1) || !std::isfinite(v2) || !std::isfinite(v3)) {
          continue;
        }
        // Corners counter-clockwise from the south-west: bit k set when corner k is above.
        const int code = (v0 >= level ? 1 : 0) | (v1 >= level ? 2 : 0) | (v2 >= level ? 4 : 0) |
                         (v3 >= level ? 8 : 0);
        if (code == 0 || code == 15) continue;
        const EdgeId s = east(i, j), e = north(i + 1, j), n = east(i, j + 1), w = north(i, j);
        auto add = [&](EdgeId a, EdgeId b) { out.push_back({a, b}); };
        switch (code) {
          case 1:
          case 14:
            add(w, s);
            break;
          case 2:
          case 13:
            add(s, e);
            break;
          case 3:
          case 12:
            add(w, e);
            break;
          case 4:
          case 11:
            add(e, n);
            break;
          case 6:
          case 9:
            add(s, n);
            break;
          case 7:
          case 8:
            add(w, n);
            break;
          case 5:
          case 10: {
            // Saddle: the centre value decides which pairs of corners are connected.
            const bool centre_above = 0.25 * (v0 + v1 + v2 + v3) >= level;
            const bool sw_above = code == 5;
            if (centre_above == sw_above) {
              add(w, n);
              add(s, e);
            } else {
              add(w, s);
              add(e, n);
            }
            break;
          }
          default:
            break;
        }
      }
    }
    return out;
  }
};

}  // namespace

std::vector<double> contour_levels(double lo, double hi, double interval) {
  std::vector<double> levels;
  if (!(interval > 0.0) || !(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) return levels;
  const double first = std::floor(lo / interval) + 1.0;
  for (double k = first; k * interval < hi; k += 1.0) {
    if (k * interval > lo) levels.push_back(k * interval);
    if (levels.size() > 10000) break;  // guard against a tiny interval
  }
  return levels;
}

std::vector<ContourLine> contour_lines(const terrain::ElevationGrid& grid,
                                       std::span<const double> levels) {
  std::vector<ContourLine> lines;
  if (grid.nx < 2 || grid.ny < 2 ||
      grid.z.size() != static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny)) {
    return lines;
  }
  for (double level : levels) {
    const LevelTracer tracer{grid, level};
    const std::vector<Segment> segs = tracer.segments();
    // Each crossed edge is shared by at most two segments: a sorted (edge, segment) table finds
    // a segment's neighbours without hashing (deterministic and cache-friendly).
    std::vector<std::pair<EdgeId, std::uint32_t>> ends;
    ends.reserve(segs.size() * 2);
    for (std::uint32_t k = 0; k < segs.size(); ++k) {
      ends.emplace_back(segs[k].a, k);
      ends.emplace_back(segs[k].b, k);
    }
    std::sort(ends.begin(), ends.end());
    auto other_segment = [&](EdgeId edge, std::uint32_t self) -> std::int64_t {
      auto it = std::lower_bound(ends.begin(), ends.end(), std::make_pair(edge, std::uint32_t{0}));
      for (; it != ends.end() && it->first == edge; ++it) {
        if (it->second != self) return it->second;
      }
      return -1;
    };
    auto degree = [&](EdgeId edge) {
      auto it = std::lower_bound(ends.begin(), ends.end(), std::make_pair(edge, std::uint32_t{0}));
      int n = 0;
      for (; it != ends.end() && it->first == edge; ++it) ++n;
      return n;
    };

    std::vector<bool> used(segs.size(), false);
    // Follows the chain from segment `k`, entering through edge `from`; returns the edges in order.
    auto walk = [&](std::uint32_t k, EdgeId from) {
      std::vector<EdgeId> chain{from};
      std::uint32_t cur = k;
      EdgeId at = from;
      while (true) {
        used[cur] = true;
        const EdgeId next = segs[cur].a == at ? segs[cur].b : segs[cur].a;
        chain.push_back(next);
        const std::int64_t n = other_segment(next, cur);
        if (n < 0 || used[static_cast<std::size_t>(n)]) break;
        cur = static_cast<std::uint32_t>(n);
        at = next;
      }
      return chain;
    };
    auto emit = [&](const std::vector<EdgeId>& chain) {
      ContourLine line;
      line.level = level;
      line.closed = chain.size() > 2 && chain.front() == chain.back();
      const std::size_t count = line.closed ? chain.size() - 1 : chain.size();
      line.x.reserve(count);
      line.y.reserve(count);
      for (std::size_t c = 0; c < count; ++c) {
        const auto [px, py] = tracer.point(chain[c]);
        line.x.push_back(px);
        line.y.push_back(py);
      }
      lines.push_back(std::move(line));
    };
    // Open lines first start at an end (an edge crossed by only one segment, on the grid border
    // or next to a hole), so they come out whole; what is left are closed loops.
    for (std::uint32_t k = 0; k < segs.size(); ++k) {
      if (used[k]) continue;
      if (degree(segs[k].a) == 1) {
        emit(walk(k, segs[k].a));
      } else if (degree(segs[k].b) == 1) {
        emit(walk(k, segs[k].b));
      }
    }
    for (std::uint32_t k = 0; k < segs.size(); ++k) {
      if (!used[k]) emit(walk(k, segs[k].a));
    }
  }
  return lines;
}

}  // namespace auvplan::figures
