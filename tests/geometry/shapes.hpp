// Small analytic meshes for geometry tests.
#pragma once

#include "solepath/geometry/types.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace solepath::test {

/// A closed prism over a regular N-gon of circumradius `radius` centred at `centre`, from z = 0 to
/// z = height, triangles wound outward. Caps are fans from a centre vertex.
inline geometry::TriMesh disk_prism(double radius, double height, int segments,
                                    const Eigen::Vector2d& centre = Eigen::Vector2d::Zero()) {
  geometry::TriMesh mesh;
  const int n = segments;
  for (int level = 0; level < 2; ++level) {
    for (int i = 0; i < n; ++i) {
      const double a = 2 * std::numbers::pi * i / n;
      mesh.vertices.emplace_back(centre.x() + radius * std::cos(a), centre.y() + radius * std::sin(a),
                                 level * height);
    }
  }
  const int bottom_centre = 2 * n, top_centre = 2 * n + 1;
  mesh.vertices.emplace_back(centre.x(), centre.y(), 0);
  mesh.vertices.emplace_back(centre.x(), centre.y(), height);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    mesh.triangles.emplace_back(bottom_centre, j, i);       // bottom, facing -z
    mesh.triangles.emplace_back(top_centre, n + i, n + j);  // top, facing +z
    mesh.triangles.emplace_back(i, j, n + j);               // side, facing out
    mesh.triangles.emplace_back(i, n + j, n + i);
  }
  return mesh;
}

/// A closed slab with a vertical step: x in [-length/2, length/2], y in [-width/2, width/2], its
/// top at z = low for x < 0 and z = high for x > 0, the wall between them in the plane x = 0
/// (facing -x); the profile in xz extruded along y, faces wound outward.
inline geometry::TriMesh stepped_slab(double length, double width, double low, double high) {
  const double h = length / 2;
  // The profile in (x, z), round the solid's cross-section.
  const Eigen::Vector2d profile[] = {{-h, 0}, {0, 0}, {h, 0}, {h, high}, {0, high}, {0, low}, {-h, low}};
  const int n = 7;
  geometry::TriMesh mesh;
  for (double y : {-width / 2, width / 2}) {
    for (const auto& p : profile) mesh.vertices.emplace_back(p.x(), y, p.y());
  }
  for (int i = 0; i < n; ++i) {  // the band round the profile: bottom, ends, tops and the wall
    const int j = (i + 1) % n;
    mesh.triangles.emplace_back(i, n + j, j);
    mesh.triangles.emplace_back(i, n + i, n + j);
  }
  // The two caps (y = -width/2 facing -y, y = +width/2 facing +y): the low block and the high one.
  for (int side = 0; side < 2; ++side) {
    const int o = side * n;
    const std::array<Eigen::Vector3i, 5> cap = {Eigen::Vector3i(0, 1, 5), Eigen::Vector3i(0, 5, 6),
                                                Eigen::Vector3i(1, 2, 3), Eigen::Vector3i(1, 3, 4),
                                                Eigen::Vector3i(1, 4, 5)};
    for (const auto& t : cap) {
      mesh.triangles.emplace_back(o + t[0], side ? o + t[2] : o + t[1], side ? o + t[1] : o + t[2]);
    }
  }
  return mesh;
}

/// The mesh moved by T (every vertex).
inline geometry::TriMesh transformed(const geometry::TriMesh& mesh, const Eigen::Isometry3d& T) {
  geometry::TriMesh out = mesh;
  for (auto& v : out.vertices) v = T * v;
  return out;
}

}  // namespace solepath::test
