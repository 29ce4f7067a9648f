// decimate_mesh against its promise: at most the budget of triangles, and every point of the
// original surface within error_mm of the copy (measured here by brute force, point to triangle).
#include "solepath/geometry/decimate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace solepath::geometry {
namespace {

// A wavy square sheet of n x n cells, two triangles each, 200 mm across.
TriMesh wavy_sheet(int n) {
  TriMesh mesh;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const double x = 200.0 * i / n, y = 200.0 * j / n;
      mesh.vertices.emplace_back(x, y, 10 * std::sin(x / 30) * std::cos(y / 40));
    }
  }
  auto at = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      mesh.triangles.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      mesh.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  return mesh;
}

// The closest point of triangle abc to p (C. Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denominator = 1 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

double distance_to(const TriMesh& mesh, const Eigen::Vector3d& p) {
  double best = INFINITY;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d q = closest_on_triangle(p, mesh.vertices[static_cast<std::size_t>(t.x())],
                                                  mesh.vertices[static_cast<std::size_t>(t.y())],
                                                  mesh.vertices[static_cast<std::size_t>(t.z())]);
    best = std::min(best, (p - q).norm());
  }
  return best;
}

TEST(Decimate, AMeshWithinTheBudgetComesBackAsItIs) {
  const TriMesh sheet = wavy_sheet(10);
  const DecimatedMesh copy = decimate_mesh(sheet, 200);
  EXPECT_EQ(copy.error_mm, 0);
  EXPECT_EQ(copy.mesh.triangles, sheet.triangles);
  EXPECT_EQ(copy.mesh.vertices, sheet.vertices);
  EXPECT_THROW(decimate_mesh(sheet, 0), std::invalid_argument);
}

TEST(Decimate, EveryPointOfTheOriginalLiesWithinTheErrorOfTheCopy) {
  const TriMesh sheet = wavy_sheet(100);  // 20 000 triangles
  const DecimatedMesh copy = decimate_mesh(sheet, 800);
  EXPECT_LE(copy.mesh.triangles.size(), 800u);
  EXPECT_GT(copy.mesh.triangles.size(), 100u);  // not coarsened beyond need
  EXPECT_GT(copy.error_mm, 0);
  EXPECT_LT(copy.error_mm, 20);  // a few cells of a 200 mm sheet
  std::mt19937 random(11);
  std::uniform_real_distribution<double> u(0, 1);
  double worst = 0;
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3i& t = sheet.triangles[static_cast<std::size_t>(random() % sheet.triangles.size())];
    double s = u(random), r = u(random);
    if (s + r > 1) s = 1 - s, r = 1 - r;
    const Eigen::Vector3d p = sheet.vertices[static_cast<std::size_t>(t.x())] +
                              s * (sheet.vertices[static_cast<std::size_t>(t.y())] - sheet.vertices[static_cast<std::size_t>(t.x())]) +
                              r * (sheet.vertices[static_cast<std::size_t>(t.z())] - sheet.vertices[static_cast<std::size_t>(t.x())]);
    worst = std::max(worst, distance_to(copy.mesh, p));
  }
  EXPECT_LE(worst, copy.error_mm + 1e-9);
  // Every index is a vertex of the copy.
  for (const Eigen::Vector3i& t : copy.mesh.triangles) {
    EXPECT_TRUE((t.array() >= 0).all() && (t.array() < static_cast<int>(copy.mesh.vertices.size())).all());
  }
}

}  // namespace
}  // namespace solepath::geometry
