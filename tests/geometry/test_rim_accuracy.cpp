// extract_rim + resample against the analytic rim of procedural soles (the accuracy that
// docs/stages/extract_rim.md states), also with the file moved and rotated arbitrarily and with
// its faces' orientation mixed.
#include "solepath/geometry/sample_sole.hpp"
#include "solepath/geometry/stages.hpp"
#include "test_common.hpp"

#include <memory>
#include <numbers>
#include <random>

namespace solepath::geometry {
namespace {

namespace tol = test::tol;
constexpr double kDeg = 180 / std::numbers::pi;

struct Accuracy {
  double max_distance_mm = 0;     ///< path point to the true rim polyline
  double max_normal_error_deg = 0;
  double max_gap_mm = 0;          ///< true rim point to the nearest path point
  double spacing_spread = 0;      ///< (max - min) / mean chord
};

/// Compares a path (in the sole's own coordinates, via T_true_mesh) with the true rim.
Accuracy measure(const RimPath& path, const TrueRim& truth, const Eigen::Isometry3d& T_true_mesh) {
  Accuracy a;
  const std::size_t m = truth.points.size();
  std::vector<Eigen::Vector3d> points;
  for (std::size_t k = 0; k < path.points.size(); ++k) {
    const Eigen::Vector3d p = T_true_mesh * path.points[k];
    const Eigen::Vector3d n = T_true_mesh.linear() * path.normals[k];
    points.push_back(p);
    double best = INFINITY;
    std::size_t best_i = 0;
    for (std::size_t i = 0; i < m; ++i) {
      const Eigen::Vector3d& s0 = truth.points[i];
      const Eigen::Vector3d& s1 = truth.points[(i + 1) % m];
      const double u = std::clamp((p - s0).dot(s1 - s0) / (s1 - s0).squaredNorm(), 0.0, 1.0);
      const double d = (s0 + u * (s1 - s0) - p).norm();
      if (d < best) {
        best = d;
        best_i = i;
      }
    }
    a.max_distance_mm = std::max(a.max_distance_mm, best);
    const Eigen::Vector3d& n_true = truth.normals[best_i];
    a.max_normal_error_deg =
        std::max(a.max_normal_error_deg, std::atan2(n.cross(n_true).norm(), n.dot(n_true)) * kDeg);
  }
  for (const auto& q : truth.points) {
    double best = INFINITY;
    for (const auto& p : points) best = std::min(best, (p - q).norm());
    a.max_gap_mm = std::max(a.max_gap_mm, best);
  }
  double lo = INFINITY, hi = 0, sum = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double d = (points[(k + 1) % points.size()] - points[k]).norm();
    lo = std::min(lo, d);
    hi = std::max(hi, d);
    sum += d;
  }
  a.spacing_spread = (hi - lo) / (sum / points.size());
  return a;
}

struct RimRun {
  RimPath path;
  Rim rim;
};

RimRun run_rim(const TriMesh& mesh, const SoleFrame& frame, double spacing,
               const ExtractRimOptions& rim_options = {}) {
  const RayCaster caster(std::make_shared<const TriMesh>(mesh));
  RimRun run;
  run.rim = extract_rim(caster, frame, rim_options);
  ResampleOptions options;
  options.spacing_mm = spacing;
  run.path = resample(run.rim, caster, frame, options);
  return run;
}

/// The sole frame of a sample written in its own coordinates (z up, x heel to toe).
SoleFrame own_frame(const TriMesh& mesh) {
  OrientOptions options;
  options.up = "+z";
  options.toe = "+x";
  return orient(mesh, options);
}

class RimAccuracy : public ::testing::TestWithParam<const char*> {};

TEST_P(RimAccuracy, PathOnTheTrueRimAt100kTriangles) {
  SampleOptions options;
  options.shape = GetParam();
  options.triangles = 100000;
  const SampleSole sole = make_sample_sole(options);
  const RimRun run = run_rim(sole.mesh, own_frame(sole.mesh), 4);
  const Accuracy a = measure(run.path, sole.rim, Eigen::Isometry3d::Identity());
  EXPECT_LT(a.max_distance_mm, tol::rim_accuracy_mm) << GetParam();
  EXPECT_LT(a.max_normal_error_deg, tol::rim_normal_deg) << GetParam();
  EXPECT_LT(a.max_gap_mm, 4.0 + tol::rim_accuracy_mm) << "the true rim is covered";
  EXPECT_LT(a.spacing_spread, tol::spacing_rel);
  EXPECT_NEAR(run.rim.length_mm, sole.rim.length, tol::rim_length_mm);
  RecordProperty("max_distance_mm", std::to_string(a.max_distance_mm));
  RecordProperty("max_normal_error_deg", std::to_string(a.max_normal_error_deg));
}

INSTANTIATE_TEST_SUITE_P(Shapes, RimAccuracy, ::testing::Values("paper", "classic", "flat", "wavy"));

// method section: one plane section_depth_mm below the top. On the flat sample (a flat top, a
// vertical wall) that plane's loop is the sole's outline, so the rim is the true one.
TEST(RimAccuracy, SectionOfAFlatTopSoleGivesTheTrueRim) {
  SampleOptions options;
  options.shape = "flat";
  options.triangles = 100000;
  const SampleSole sole = make_sample_sole(options);
  ExtractRimOptions section;
  section.method = RimMethod::section;
  const RimRun run = run_rim(sole.mesh, own_frame(sole.mesh), 4, section);
  EXPECT_EQ(run.rim.method, "section");
  EXPECT_EQ(run.rim.section_loops.size(), 1u) << "one plane, one loop";
  const Accuracy a = measure(run.path, sole.rim, Eigen::Isometry3d::Identity());
  EXPECT_LT(a.max_distance_mm, tol::rim_accuracy_mm);
  EXPECT_LT(a.max_normal_error_deg, tol::rim_normal_deg);
  EXPECT_LT(a.max_gap_mm, 4.0 + tol::rim_accuracy_mm);
  EXPECT_NEAR(run.rim.length_mm, sole.rim.length, tol::rim_length_mm);
}

TEST(RimAccuracy, SameRimWhenTheFileIsMovedRotatedAndItsFacesMixed) {
  SampleOptions options;
  options.shape = "classic";
  options.triangles = 100000;
  const SampleSole sole = make_sample_sole(options);
  const SoleFrame own = own_frame(sole.mesh);

  std::mt19937 random(20261212);
  std::uniform_real_distribution<double> unit(-1, 1);
  Eigen::Isometry3d T_file_true = Eigen::Isometry3d::Identity();
  T_file_true.linear() =
      Eigen::Quaterniond(unit(random), unit(random), unit(random), unit(random)).normalized()
          .toRotationMatrix();
  T_file_true.translation() = Eigen::Vector3d(unit(random), unit(random), unit(random)) * 500;
  TriMesh moved = sole.mesh;
  for (auto& v : moved.vertices) v = T_file_true * v;
  for (std::size_t f = 0; f < moved.triangles.size(); f += 2) {  // every other face wound inward
    std::swap(moved.triangles[f][1], moved.triangles[f][2]);
  }
  SoleFrame frame = own;
  frame.T_mesh_sole = T_file_true * own.T_mesh_sole;

  const RimRun run = run_rim(moved, frame, 4);
  const Accuracy a = measure(run.path, sole.rim, T_file_true.inverse());
  EXPECT_LT(a.max_distance_mm, tol::rim_accuracy_mm);
  EXPECT_LT(a.max_normal_error_deg, tol::rim_normal_deg);
  EXPECT_LT(a.max_gap_mm, 4.0 + tol::rim_accuracy_mm);
  // And the same path as in the sole's own coordinates: same start, same direction.
  const RimRun reference = run_rim(sole.mesh, own, 4);
  ASSERT_EQ(run.path.points.size(), reference.path.points.size());
  for (std::size_t k = 0; k < run.path.points.size(); ++k) {
    ASSERT_NEAR((T_file_true.inverse() * run.path.points[k] - reference.path.points[k]).norm(), 0,
                tol::rim_accuracy_mm)
        << "point " << k;
  }
}

TEST(RimAccuracy, StartRulesPickTheirSideAndTravelCounterClockwise) {
  SampleOptions options;
  options.shape = "classic";
  options.triangles = 20000;
  const SampleSole sole = make_sample_sole(options);
  const SoleFrame frame = own_frame(sole.mesh);
  const RayCaster caster(std::make_shared<const TriMesh>(sole.mesh));
  const Rim rim = extract_rim(caster, frame, {});
  Eigen::AlignedBox3d box = bounding_box(sole.mesh);
  auto start_of = [&](StartRule rule) {
    ResampleOptions o;
    o.start = rule;
    const RimPath path = resample(rim, caster, frame, o);
    // Counter-clockwise seen from +z: positive signed area of the xy projection.
    double twice_area = 0;
    for (std::size_t k = 0; k < path.points.size(); ++k) {
      const auto& a = path.points[k];
      const auto& b = path.points[(k + 1) % path.points.size()];
      twice_area += a.x() * b.y() - b.x() * a.y();
    }
    EXPECT_GT(twice_area, 0) << to_string(rule);
    return path.points.front();
  };
  const Eigen::Vector3d heel = start_of(StartRule::heel), toe = start_of(StartRule::toe);
  EXPECT_NEAR(heel.x(), box.min().x() + options.inset_mm, 0.05);
  EXPECT_NEAR(toe.x(), box.max().x() - options.inset_mm, 0.05);
  const Eigen::Vector3d medial = start_of(StartRule::medial), lateral = start_of(StartRule::lateral);
  EXPECT_NEAR(medial.x(), box.center().x(), 0.5);
  EXPECT_NEAR(lateral.x(), box.center().x(), 0.5);
  // The arch side comes closer to the centre line.
  EXPECT_LT(std::abs(medial.y() - box.center().y()), std::abs(lateral.y() - box.center().y()));
}

}  // namespace
}  // namespace solepath::geometry
