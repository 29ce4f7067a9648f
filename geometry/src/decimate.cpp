// decimate_mesh: vertex clustering (Rossignac and Borrel, "Multi-resolution 3D approximations
// for rendering complex scenes", 1993) with the error it makes measured, not estimated.
#include "solepath/geometry/decimate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

namespace solepath::geometry {

namespace {

struct Clustering {
  std::vector<int> cluster_of;             // per vertex
  std::vector<Eigen::Vector3d> centres;    // per cluster
  std::vector<Eigen::Vector3i> triangles;  // in cluster indices, deduplicated
};

Clustering cluster(const TriMesh& mesh, const Eigen::Vector3d& origin, double cell) {
  Clustering c;
  c.cluster_of.resize(mesh.vertices.size());
  std::unordered_map<std::uint64_t, int> index;
  std::vector<int> counts;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d g = ((mesh.vertices[i] - origin) / cell).array().floor();
    // 21 bits per axis: the grid is never finer than 2^21 cells across (see decimate_mesh).
    const auto key = (static_cast<std::uint64_t>(g.x()) << 42) |
                     (static_cast<std::uint64_t>(g.y()) << 21) | static_cast<std::uint64_t>(g.z());
    const auto [it, fresh] = index.try_emplace(key, static_cast<int>(c.centres.size()));
    if (fresh) {
      c.centres.push_back(Eigen::Vector3d::Zero());
      counts.push_back(0);
    }
    c.cluster_of[i] = it->second;
    c.centres[static_cast<std::size_t>(it->second)] += mesh.vertices[i];
    ++counts[static_cast<std::size_t>(it->second)];
  }
  for (std::size_t k = 0; k < c.centres.size(); ++k) c.centres[k] /= counts[k];

  // Triangles by their sorted cluster triple, once each; points only where nothing else keeps them.
  std::unordered_map<std::uint64_t, char> seen;
  std::vector<char> kept_point(c.centres.size(), 0);
  std::vector<int> point_only;
  auto key_of = [](std::array<int, 3> t) {
    std::sort(t.begin(), t.end());
    return (static_cast<std::uint64_t>(t[0]) << 42) | (static_cast<std::uint64_t>(t[1]) << 21) |
           static_cast<std::uint64_t>(t[2]);
  };
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const std::array<int, 3> k = {c.cluster_of[static_cast<std::size_t>(t.x())],
                                  c.cluster_of[static_cast<std::size_t>(t.y())],
                                  c.cluster_of[static_cast<std::size_t>(t.z())]};
    if (k[0] == k[1] && k[1] == k[2]) {
      point_only.push_back(k[0]);
      continue;
    }
    if (!seen.try_emplace(key_of(k), 1).second) continue;
    c.triangles.emplace_back(k[0], k[1], k[2]);
    for (int v : k) kept_point[static_cast<std::size_t>(v)] = 1;
  }
  for (int v : point_only) {
    if (kept_point[static_cast<std::size_t>(v)]) continue;
    kept_point[static_cast<std::size_t>(v)] = 1;
    c.triangles.emplace_back(v, v, v);
  }
  return c;
}

}  // namespace

DecimatedMesh decimate_mesh(const TriMesh& mesh, std::size_t max_triangles) {
  if (max_triangles == 0) throw std::invalid_argument("decimate_mesh: max_triangles must be positive");
  DecimatedMesh out;
  if (mesh.triangles.size() <= max_triangles || mesh.vertices.empty()) {
    out.mesh = mesh;
    return out;
  }
  Eigen::Vector3d lo = mesh.vertices.front(), hi = lo;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double extent = std::max((hi - lo).maxCoeff(), 1e-9);
  // A surface of n triangles on a grid of cell h keeps about 2 (area / h^2) triangles: start
  // from the cell that would leave max_triangles of a flat square of the box's size, and coarsen.
  double cell = std::max(extent / std::sqrt(static_cast<double>(max_triangles) / 2), extent / 1e6);
  Clustering c = cluster(mesh, lo, cell);
  // Cluster indices are packed 21 bits each into the triangles' keys.
  constexpr std::size_t kMaxClusters = std::size_t{1} << 21;
  while (c.triangles.size() > max_triangles || c.centres.size() >= kMaxClusters) {
    cell *= 1.25;
    c = cluster(mesh, lo, cell);
  }
  double error = 0;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    error = std::max(error, (mesh.vertices[i] - c.centres[static_cast<std::size_t>(c.cluster_of[i])]).norm());
  }
  out.mesh.vertices = std::move(c.centres);
  out.mesh.triangles = std::move(c.triangles);
  out.error_mm = error;
  return out;
}

}  // namespace solepath::geometry
