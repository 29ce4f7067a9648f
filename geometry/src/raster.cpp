#include "solepath/geometry/raster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <utility>

namespace solepath::geometry {
namespace {

constexpr float kNoDepth = -std::numeric_limits<float>::infinity();

/// One step of a closing: every cell that is not `into_inside` but has a neighbour (of its 3 x 3)
/// that is becomes `into_inside`; growing inward, it takes the nearest depth of those neighbours.
void grow(Raster& r, bool into_inside) {
  std::vector<std::uint8_t> next = r.inside;
  std::vector<float> next_depth = r.depth;
  for (int j = 1; j + 1 < r.height; ++j) {
    for (int i = 1; i + 1 < r.width; ++i) {
      const std::size_t k = r.at(i, j);
      if ((r.inside[k] != 0) == into_inside) continue;
      bool any = false;
      float best = kNoDepth;
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          const std::size_t n = r.at(i + di, j + dj);
          if ((r.inside[n] != 0) == into_inside) {
            any = true;
            best = std::max(best, r.depth[n]);
          }
        }
      }
      if (any) {
        next[k] = into_inside ? 1 : 0;
        if (into_inside) next_depth[k] = best;
      }
    }
  }
  r.inside = std::move(next);
  r.depth = std::move(next_depth);
}

// ---- marching squares: segments keyed by the grid edges their ends lie on, joined into lines

struct Segment {
  long long a, b;  ///< grid edge keys of the two ends
  Eigen::Vector2d pa, pb;
};

/// Edge keys of the grid of cell centres: the edge from centre (i, j) to (i + 1, j), and the one
/// from (i, j) to (i, j + 1).
long long h_edge(const Raster& r, int i, int j) { return 2LL * (static_cast<long long>(j) * r.width + i); }
long long v_edge(const Raster& r, int i, int j) { return 2LL * (static_cast<long long>(j) * r.width + i) + 1; }

/// Marching squares over the cell centres: `value(i, j)` against `level`, only where `valid`
/// holds at all four corners. Saddles join the corners above the level when the square's mean is
/// above it.
template <typename Value, typename Valid>
std::vector<Segment> march(const Raster& r, double level, Value&& value, Valid&& valid) {
  std::vector<Segment> segments;
  for (int j = 0; j + 1 < r.height; ++j) {
    for (int i = 0; i + 1 < r.width; ++i) {
      if (!valid(i, j) || !valid(i + 1, j) || !valid(i + 1, j + 1) || !valid(i, j + 1)) continue;
      const double c[4] = {value(i, j), value(i + 1, j), value(i + 1, j + 1), value(i, j + 1)};
      const bool above[4] = {c[0] > level, c[1] > level, c[2] > level, c[3] > level};
      // Edges: 0 bottom (c0-c1), 1 right (c1-c2), 2 top (c3-c2), 3 left (c0-c3).
      const int ends[4][2] = {{0, 1}, {1, 2}, {3, 2}, {0, 3}};
      const long long keys[4] = {h_edge(r, i, j), v_edge(r, i + 1, j), h_edge(r, i, j + 1), v_edge(r, i, j)};
      int crossed[4], n = 0;
      for (int e = 0; e < 4; ++e) {
        if (above[ends[e][0]] != above[ends[e][1]]) crossed[n++] = e;
      }
      if (n == 0) continue;
      auto point = [&](int e) {
        const int p = ends[e][0], q = ends[e][1];
        const double f = std::clamp((level - c[p]) / (c[q] - c[p]), 0.0, 1.0);
        static constexpr int kCorner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        const Eigen::Vector2d a = r.centre(i + kCorner[p][0], j + kCorner[p][1]);
        const Eigen::Vector2d b = r.centre(i + kCorner[q][0], j + kCorner[q][1]);
        return Eigen::Vector2d(a + f * (b - a));
      };
      auto add = [&](int e1, int e2) { segments.push_back({keys[e1], keys[e2], point(e1), point(e2)}); };
      if (n == 2) {
        add(crossed[0], crossed[1]);
      } else if (n == 4) {
        const bool joined = (c[0] + c[1] + c[2] + c[3]) / 4 > level;
        // Corners 0 and 2 above: joined keeps them connected, so the segments cut off 1 and 3.
        if (above[0] == joined) {
          add(0, 1);
          add(2, 3);
        } else {
          add(3, 0);
          add(1, 2);
        }
      }
    }
  }
  return segments;
}

/// The segments joined end to end at their shared edge keys: each line grows forward from a
/// segment's b end until it meets its a end again (closed) or runs out, then backward from a.
std::vector<Polyline2> join_segments(const std::vector<Segment>& segments) {
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::unordered_map<long long, std::vector<std::size_t>> at;
  at.reserve(segments.size() * 2);
  for (std::size_t i = 0; i < segments.size(); ++i) {
    at[segments[i].a].push_back(i);
    at[segments[i].b].push_back(i);
  }
  std::vector<bool> used(segments.size(), false);
  // The unused segment at `key` other than `from`, or kNone.
  auto next_at = [&](long long key, std::size_t from) {
    for (std::size_t s : at[key]) {
      if (s != from && !used[s]) return s;
    }
    return kNone;
  };
  std::vector<Polyline2> lines;
  for (std::size_t start = 0; start < segments.size(); ++start) {
    if (used[start]) continue;
    used[start] = true;
    std::vector<Eigen::Vector2d> forward{segments[start].pa, segments[start].pb};
    bool closed = false;
    for (int direction = 0; direction < 2 && !closed; ++direction) {
      long long key = direction == 0 ? segments[start].b : segments[start].a;
      std::size_t current = start;
      std::vector<Eigen::Vector2d> grown;
      while (true) {
        const std::size_t s = next_at(key, current);
        if (s == kNone) break;
        used[s] = true;
        const bool from_a = segments[s].a == key;
        key = from_a ? segments[s].b : segments[s].a;
        grown.push_back(from_a ? segments[s].pb : segments[s].pa);
        current = s;
        if (key == (direction == 0 ? segments[start].a : segments[start].b)) {
          closed = direction == 0;
          if (closed) grown.pop_back();  // the start point again
          break;
        }
      }
      if (direction == 0) {
        forward.insert(forward.end(), grown.begin(), grown.end());
      } else {
        std::reverse(grown.begin(), grown.end());
        grown.insert(grown.end(), forward.begin(), forward.end());
        forward = std::move(grown);
      }
    }
    lines.push_back({std::move(forward), closed});
  }
  return lines;
}

}  // namespace

Raster rasterise(const std::vector<Eigen::Vector3d>& uvw, const std::vector<Eigen::Vector3i>& triangles,
                 const Eigen::AlignedBox2d& bounds, int cells_long_side) {
  Raster r;
  const Eigen::Vector2d size = bounds.sizes();
  r.cell = std::max(size.maxCoeff(), 1e-6) / cells_long_side;
  r.u0 = bounds.min().x() - 2 * r.cell;
  r.v0 = bounds.min().y() - 2 * r.cell;
  r.width = static_cast<int>(std::ceil(size.x() / r.cell)) + 4;
  r.height = static_cast<int>(std::ceil(size.y() / r.cell)) + 4;
  r.inside.assign(static_cast<std::size_t>(r.width) * r.height, 0);
  r.depth.assign(r.inside.size(), kNoDepth);
  auto mark = [&](int i, int j, double w) {
    if (i < 0 || j < 0 || i >= r.width || j >= r.height) return;
    const std::size_t k = r.at(i, j);
    r.inside[k] = 1;
    r.depth[k] = std::max(r.depth[k], static_cast<float>(w));
  };
  auto cell_of = [&](double u, double v) {
    return std::pair<int, int>{static_cast<int>(std::floor((u - r.u0) / r.cell)),
                               static_cast<int>(std::floor((v - r.v0) / r.cell))};
  };
  for (const auto& t : triangles) {
    const Eigen::Vector3d& a = uvw[t[0]];
    const Eigen::Vector3d& b = uvw[t[1]];
    const Eigen::Vector3d& c = uvw[t[2]];
    for (const auto* p : {&a, &b, &c}) {
      const auto [i, j] = cell_of(p->x(), p->y());
      mark(i, j, p->z());
    }
    const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    if (std::abs(area) < 1e-12) continue;
    const auto [i0, j0] = cell_of(std::min({a.x(), b.x(), c.x()}), std::min({a.y(), b.y(), c.y()}));
    const auto [i1, j1] = cell_of(std::max({a.x(), b.x(), c.x()}), std::max({a.y(), b.y(), c.y()}));
    for (int j = std::max(j0, 0); j <= std::min(j1, r.height - 1); ++j) {
      for (int i = std::max(i0, 0); i <= std::min(i1, r.width - 1); ++i) {
        const Eigen::Vector2d p = r.centre(i, j);
        const double wa = ((b.x() - p.x()) * (c.y() - p.y()) - (b.y() - p.y()) * (c.x() - p.x())) / area;
        const double wb = ((c.x() - p.x()) * (a.y() - p.y()) - (c.y() - p.y()) * (a.x() - p.x())) / area;
        const double wc = 1 - wa - wb;
        if (wa < -1e-9 || wb < -1e-9 || wc < -1e-9) continue;
        mark(i, j, wa * a.z() + wb * b.z() + wc * c.z());
      }
    }
  }
  grow(r, true);
  grow(r, false);
  return r;
}

std::vector<Polyline2> silhouette_lines(const Raster& raster) {
  auto occupancy = [&](int i, int j) { return raster.inside[raster.at(i, j)] != 0 ? 1.0 : 0.0; };
  auto everywhere = [](int, int) { return true; };
  return join_segments(march(raster, 0.5, occupancy, everywhere));
}

std::vector<Polyline2> depth_lines(const Raster& raster, double level) {
  auto height_at = [&](int i, int j) { return static_cast<double>(raster.depth[raster.at(i, j)]); };
  auto inside = [&](int i, int j) { return raster.inside[raster.at(i, j)] != 0; };
  return join_segments(march(raster, level, height_at, inside));
}

}  // namespace solepath::geometry
