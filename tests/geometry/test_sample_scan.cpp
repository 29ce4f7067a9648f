// The scan generator (geometry::sample_scan) against the analytic shape it scans: the `flat`
// sample has its top at z = 10 and vertical walls along the outline c(t), so every point it
// returns must lie on that top, on that wall or on the table outside the outline, and the top
// must get `density` points per mm^2 of its area (the shoelace area of the outline).
#include "scan_fixtures.hpp"
#include "solepath/geometry/sample_scan.hpp"
#include "solepath/geometry/sample_sole.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace solepath::test {
namespace {

struct Flat {
  geometry::SampleSole sole;
  std::vector<Eigen::Vector2d> outline;
  double area = 0;
};

const Flat& flat() {
  static const Flat f = [] {
    geometry::SampleOptions options;
    options.shape = "flat";
    options.triangles = 4000;
    Flat out{geometry::make_sample_sole(options), {}, 0};
    for (int i = 0; i < 2000; ++i) out.outline.push_back(out.sole.shape.outline(2 * std::numbers::pi * i / 2000));
    for (std::size_t i = 0, j = out.outline.size() - 1; i < out.outline.size(); j = i++) {
      out.area += 0.5 * (out.outline[j].x() * out.outline[i].y() - out.outline[i].x() * out.outline[j].y());
    }
    return out;
  }();
  return f;
}

double distance_to_outline(const std::vector<Eigen::Vector2d>& outline, const Eigen::Vector2d& p) {
  double best = INFINITY;
  for (std::size_t i = 0, j = outline.size() - 1; i < outline.size(); j = i++) {
    const Eigen::Vector2d a = outline[j], b = outline[i];
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - p).norm());
  }
  return best;
}

TEST(SampleScan, NoiselessPointsLieOnTheSeenSurfaceOnly) {
  const Flat& f = flat();
  geometry::ScanOptions options;
  options.density = 0.2;
  options.noise_mm = 0;
  options.table_margin_mm = 10;
  options.stray_fraction = 0;
  const geometry::SampleScan scan = geometry::sample_scan(f.sole.mesh, options);
  ASSERT_EQ(scan.points.size(), scan.surface + scan.table);
  std::size_t top = 0, wall = 0, table = 0;
  for (const auto& p : scan.points) {
    const Eigen::Vector2d q = p.head<2>();
    const bool in = inside(f.outline, q);
    if (std::abs(p.z() - 10) < 1e-9 && in) {
      ++top;
    } else if (std::abs(p.z()) < 1e-12) {
      ++table;
      EXPECT_FALSE(in) << "a table point under the sole: " << p.transpose();
    } else {
      // The mesh's wall is a polygon through the outline's points: within its chord error.
      EXPECT_LT(distance_to_outline(f.outline, q), 0.2) << p.transpose();
      EXPECT_GT(p.z(), 0);
      EXPECT_LT(p.z(), 10);
      ++wall;
    }
  }
  EXPECT_EQ(table, scan.table);
  EXPECT_GT(wall, 0u);
  // Poisson counts: the top's count is within 4 standard deviations of density x area.
  const double expected = options.density * f.area;
  EXPECT_NEAR(static_cast<double>(top), expected, 4 * std::sqrt(expected));
}

TEST(SampleScan, SeenFromBelowAfterAHalfTurnOnlyTheBottom) {
  const Flat& f = flat();
  geometry::ScanOptions options;
  options.density = 0.1;
  options.noise_mm = 0;
  options.table_margin_mm = 0;
  options.stray_fraction = 0;
  options.tilt_deg = 180;  // upside down on the table: the flat bottom faces the scanner
  const geometry::SampleScan scan = geometry::sample_scan(f.sole.mesh, options);
  ASSERT_GT(scan.surface, 100u);
  std::size_t bottom = 0;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    EXPECT_GE(scan.normals[i].z(), -1e-9);
    if (std::abs(scan.points[i].z() - 10) < 1e-9) ++bottom;
  }
  // The part frame's bottom (z = 0) is at z = 10 in the scan frame; the original top is unseen.
  const Eigen::Vector3d moved = scan.part_to_scan * Eigen::Vector3d(50, 0, 0);
  EXPECT_NEAR(moved.z(), 10, 1e-9);
  const double expected = options.density * f.area;
  EXPECT_NEAR(static_cast<double>(bottom), expected, 4 * std::sqrt(expected));
}

TEST(SampleScan, UnitsDivideEveryCoordinate) {
  const Flat& f = flat();
  geometry::ScanOptions options;
  options.density = 0.05;
  options.seed = 5;
  const geometry::SampleScan mm = geometry::sample_scan(f.sole.mesh, options);
  options.unit_mm = 1000;
  const geometry::SampleScan m = geometry::sample_scan(f.sole.mesh, options);
  ASSERT_EQ(mm.points.size(), m.points.size());
  for (std::size_t i = 0; i < mm.points.size(); ++i) {
    EXPECT_LT((mm.points[i] / 1000 - m.points[i]).norm(), 1e-12);
  }
}

TEST(SampleScan, BadOptionsNameTheField) {
  geometry::ScanOptions options;
  options.density = 0;
  EXPECT_THROW(
      {
        try {
          options.validate();
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("density"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
}

}  // namespace
}  // namespace solepath::test
