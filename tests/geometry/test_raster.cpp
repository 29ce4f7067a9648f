// The raster views (raster.hpp) and Douglas-Peucker (simplify.hpp) on shapes whose answer is
// known by hand: a square's silhouette, a ramp's depth lines, a ring's hole; a zig-zag and a
// circle simplified, open and closed.
#include "solepath/geometry/raster.hpp"
#include "solepath/geometry/simplify.hpp"
#include "test_common.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace solepath::geometry {
namespace {

namespace tol = test::tol;

/// Two triangles over [0, w] x [0, h] at depth w = `slope` * u (view frame, mm).
struct Quad {
  std::vector<Eigen::Vector3d> uvw;
  std::vector<Eigen::Vector3i> triangles{{0, 1, 2}, {0, 2, 3}};
};
Quad quad(double w, double h, double slope = 0) {
  Quad q;
  q.uvw = {{0, 0, 0}, {w, 0, slope * w}, {w, h, slope * w}, {0, h, 0}};
  return q;
}

Eigen::AlignedBox2d box_of(const std::vector<Eigen::Vector3d>& uvw) {
  Eigen::AlignedBox2d box;
  for (const auto& p : uvw) box.extend(p.head<2>());
  return box;
}

TEST(Raster, SquareCoversItsCellsWithTwoEmptyOnesRound) {
  const Quad q = quad(10, 5);
  const Raster r = rasterise(q.uvw, q.triangles, box_of(q.uvw), 20);
  EXPECT_NEAR(r.cell, 0.5, tol::exact_zero);
  EXPECT_EQ(r.width, 24);
  EXPECT_EQ(r.height, 14);
  int covered = 0;
  for (int j = 0; j < r.height; ++j) {
    for (int i = 0; i < r.width; ++i) {
      const bool inside = r.inside[r.at(i, j)] != 0;
      covered += inside;
      const bool border = i < 2 || j < 2 || i >= r.width - 2 || j >= r.height - 2;
      if (border) {
        EXPECT_FALSE(inside) << i << ", " << j;
      }
      if (inside) {
        EXPECT_EQ(r.depth[r.at(i, j)], 0.0f) << i << ", " << j;
      }
    }
  }
  EXPECT_EQ(covered, 20 * 10);
}

TEST(Raster, SilhouetteOfASquareIsOneClosedLoopOnItsEdges) {
  const Quad q = quad(10, 5);
  const Raster r = rasterise(q.uvw, q.triangles, box_of(q.uvw), 20);
  const std::vector<Polyline2> lines = silhouette_lines(r);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(lines[0].closed);
  // Through the midpoints between the outermost covered and the first empty cell centres: the
  // square's own edges.
  Eigen::AlignedBox2d box;
  for (const auto& p : lines[0].points) box.extend(p);
  EXPECT_NEAR(box.min().x(), 0, tol::geometry_mm);
  EXPECT_NEAR(box.min().y(), 0, tol::geometry_mm);
  EXPECT_NEAR(box.max().x(), 10, tol::geometry_mm);
  EXPECT_NEAR(box.max().y(), 5, tol::geometry_mm);
  // Simplified, the loop keeps its corners only (the corners are cut by half a cell).
  const auto corners = simplify_polyline(lines[0].points, true, 0.3 * r.cell);
  EXPECT_EQ(corners.size(), 8u);
}

TEST(Raster, HoleGivesASecondLoop) {
  // A 10 x 10 square with a 4 x 4 hole: eight triangles round it.
  const std::vector<Eigen::Vector3d> uvw{{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0},
                                         {3, 3, 0}, {7, 3, 0},  {7, 7, 0},   {3, 7, 0}};
  const std::vector<Eigen::Vector3i> triangles{{0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5},
                                               {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  const Raster r = rasterise(uvw, triangles, box_of(uvw), 40);
  const std::vector<Polyline2> lines = silhouette_lines(r);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_TRUE(lines[0].closed && lines[1].closed);
}

TEST(Raster, DepthLinesOfARampAreStraightAndOpen) {
  // Depth rises 1 mm per mm of u: the line at depth 4.1 runs along u = 4.1, across the square.
  const Quad q = quad(10, 5, 1.0);
  const Raster r = rasterise(q.uvw, q.triangles, box_of(q.uvw), 20);
  const std::vector<Polyline2> lines = depth_lines(r, 4.1);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_FALSE(lines[0].closed);
  for (const auto& p : lines[0].points) EXPECT_NEAR(p.x(), 4.1, 1e-5) << p.transpose();
  // Only through covered cells: from the first covered row's centre to the last one's.
  EXPECT_NEAR(std::abs(lines[0].points.front().y() - lines[0].points.back().y()), 4.5, tol::geometry_mm);
  // A straight open line keeps its two ends.
  EXPECT_EQ(simplify_polyline(lines[0].points, false, 1e-3).size(), 2u);
}

TEST(Simplify, KeepsWhatLiesOutsideTheToleranceOnly) {
  // An open zig-zag of amplitude 1 between collinear runs.
  std::vector<Eigen::Vector2d> line;
  for (int k = 0; k <= 10; ++k) line.emplace_back(k, 0);
  line.emplace_back(10.5, 1);
  for (int k = 11; k <= 20; ++k) line.emplace_back(k, 0);
  const auto kept = simplify_polyline(line, false, 0.5);
  ASSERT_EQ(kept.size(), 5u);
  EXPECT_EQ(kept[0], Eigen::Vector2d(0, 0));
  EXPECT_EQ(kept[1], Eigen::Vector2d(10, 0));
  EXPECT_EQ(kept[2], Eigen::Vector2d(10.5, 1));
  EXPECT_EQ(kept[3], Eigen::Vector2d(11, 0));
  EXPECT_EQ(kept[4], Eigen::Vector2d(20, 0));
  // Above the bump's height, the ends alone.
  EXPECT_EQ(simplify_polyline(line, false, 1.5).size(), 2u);
  // Fewer than four points come back as they are.
  const std::vector<Eigen::Vector2d> three{{0, 0}, {1, 5}, {2, 0}};
  EXPECT_EQ(simplify_polyline(three, false, 100), three);
  EXPECT_EQ(simplify_polyline(three, true, 100), three);
}

TEST(Simplify, ClosedCircleStaysWithinTheTolerance) {
  constexpr int kN = 720;
  constexpr double kRadius = 50, kTolerance = 0.05;
  std::vector<Eigen::Vector2d> circle;
  for (int k = 0; k < kN; ++k) {
    const double t = 2 * std::numbers::pi * k / kN;
    circle.emplace_back(kRadius * std::cos(t), kRadius * std::sin(t));
  }
  const auto kept = simplify_polyline(circle, true, kTolerance);
  // The first point and the opposite one split the loop; both stay.
  ASSERT_GE(kept.size(), 4u);
  EXPECT_EQ(kept.front(), circle.front());
  EXPECT_NE(std::find(kept.begin(), kept.end(), circle[kN / 2]), kept.end());
  // Every dropped point lies within the tolerance of the chord between the kept points round it.
  std::vector<std::size_t> at;
  for (const auto& p : kept) at.push_back(std::find(circle.begin(), circle.end(), p) - circle.begin());
  for (std::size_t k = 0; k < at.size(); ++k) {
    const std::size_t from = at[k], to = k + 1 < at.size() ? at[k + 1] : kN;
    const Eigen::Vector2d a = circle[from], d = circle[to % kN] - a;
    for (std::size_t i = from + 1; i < to; ++i) {
      const Eigen::Vector2d r = circle[i] - a;
      EXPECT_LE(std::abs(d.x() * r.y() - d.y() * r.x()) / d.norm(), kTolerance) << i;
    }
  }
  EXPECT_LT(kept.size(), kN / 4u);
}

}  // namespace
}  // namespace solepath::geometry
