#include "boundary_loop.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace solepath::geometry::detail {

BoundaryLoops boundary_loops(const TriMesh& mesh) {
  // Weld: every vertex maps to the first of the vertices at exactly its position.
  const auto& V = mesh.vertices;
  std::vector<int> order(V.size());
  std::iota(order.begin(), order.end(), 0);
  auto position_less = [&V](int a, int b) {
    return std::lexicographical_compare(V[a].data(), V[a].data() + 3, V[b].data(), V[b].data() + 3);
  };
  std::sort(order.begin(), order.end(), position_less);
  std::vector<int> weld(V.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    weld[order[i]] = i > 0 && V[order[i]] == V[order[i - 1]] ? weld[order[i - 1]] : order[i];
  }

  // Undirected edges as sorted pairs of welded ids; an edge seen once is on the boundary.
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const auto a = static_cast<std::uint32_t>(weld[t[k]]);
      const auto b = static_cast<std::uint32_t>(weld[t[(k + 1) % 3]]);
      if (a == b) continue;  // a degenerate face's collapsed edge
      edges.push_back(std::uint64_t(std::min(a, b)) << 32 | std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  // Boundary edges as (vertex, other end) both ways, sorted by vertex, so each vertex's boundary
  // neighbours are one range.
  std::vector<std::pair<int, int>> ends;
  BoundaryLoops result;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) {
      const int a = static_cast<int>(edges[i] >> 32), b = static_cast<int>(edges[i] & 0xFFFFFFFFu);
      ends.emplace_back(a, b);
      ends.emplace_back(b, a);
      ++result.boundary_edges;
    }
    i = j;
  }
  std::sort(ends.begin(), ends.end());
  std::vector<char> used(ends.size(), 0);
  auto range_of = [&ends](int v) {
    return std::equal_range(ends.begin(), ends.end(), std::pair<int, int>(v, INT32_MIN),
                            [](const auto& x, const auto& y) { return x.first < y.first; });
  };
  // Marks the edge a-b used in both of its directions.
  auto take = [&](std::size_t at) {
    used[at] = 1;
    const auto [lo, hi] = range_of(ends[at].second);
    for (auto it = lo; it != hi; ++it) {
      const std::size_t k = static_cast<std::size_t>(it - ends.begin());
      if (!used[k] && it->second == ends[at].first) {
        used[k] = 1;
        break;
      }
    }
  };

  // Walk: from an unused edge, keep taking an unused boundary edge at the current end until the
  // walk comes back to its start. Every vertex of a boundary has an even number of boundary
  // edges, so a walk that stops elsewhere is a tear.
  for (std::size_t start = 0; start < ends.size(); ++start) {
    if (used[start]) continue;
    const int first = ends[start].first;
    std::vector<Eigen::Vector3d> loop = {V[first]};
    take(start);
    int at = ends[start].second;
    bool closed = false;
    while (true) {
      if (at == first) {
        closed = true;
        break;
      }
      loop.push_back(V[at]);
      const auto [lo, hi] = range_of(at);
      auto next = std::find_if(lo, hi, [&](const auto& e) { return !used[&e - ends.data()]; });
      if (next == hi) break;
      const std::size_t k = static_cast<std::size_t>(next - ends.begin());
      take(k);
      at = ends[k].second;
    }
    if (closed && loop.size() >= 3) {
      result.loops.push_back(std::move(loop));
    } else {
      ++result.open_chains;
    }
  }
  return result;
}

}  // namespace solepath::geometry::detail
