// extract_rim's method `boundary` (an open patch's own boundary loop, inset in the sole's xy and
// draped) against an analytic patch: a dome z = h(x, y) over an elliptic annulus, whose true rim
// is the ellipse's inward offset curve at inset_mm, lifted onto h.
#include "solepath/geometry/sample_sole.hpp"
#include "solepath/geometry/stages.hpp"
#include "test_common.hpp"

#include <memory>
#include <numbers>

namespace solepath::geometry {
namespace {

namespace tol = test::tol;
constexpr double kPi = std::numbers::pi;

/// The dome z = 8 - 4 (x/a)^2 - 2.5 (y/b)^2 over the elliptic annulus between scale s0 and 1 of the
/// ellipse with semi-axes a, b (so the patch has two boundary loops, the outer the longer).
struct Dome {
  double a = 120, b = 45, s0 = 0.3;
  double height(double x, double y) const { return 8 - 4 * (x / a) * (x / a) - 2.5 * (y / b) * (y / b); }
  Eigen::Vector3d normal(double x, double y) const {
    return Eigen::Vector3d(8 * x / (a * a), 5 * y / (b * b), 1).normalized();
  }
  Eigen::Vector2d ellipse(double t) const { return {a * std::cos(t), b * std::sin(t)}; }
  /// The inward unit normal of the ellipse at parameter t.
  Eigen::Vector2d inward(double t) const {
    return -Eigen::Vector2d(b * std::cos(t), a * std::sin(t)).normalized();
  }

  TriMesh mesh(int rings, int around) const {
    TriMesh m;
    for (int i = 0; i <= rings; ++i) {
      const double s = s0 + (1 - s0) * i / rings;
      for (int j = 0; j < around; ++j) {
        const Eigen::Vector2d p = s * ellipse(2 * kPi * j / around);
        m.vertices.emplace_back(p.x(), p.y(), height(p.x(), p.y()));
      }
    }
    for (int i = 0; i < rings; ++i) {
      for (int j = 0; j < around; ++j) {
        const int p = i * around + j, q = i * around + (j + 1) % around;
        m.triangles.emplace_back(p, q, q + around);  // counter-clockwise seen from +z
        m.triangles.emplace_back(p, q + around, p + around);
      }
    }
    return m;
  }

  /// Distance in xy from p to the ellipse: the nearest of many samples, refined by golden-section
  /// search on the parameter.
  double distance_to_ellipse(const Eigen::Vector2d& p) const {
    constexpr int samples = 4096;
    auto d = [&](double t) { return (ellipse(t) - p).norm(); };
    int best = 0;
    for (int k = 1; k < samples; ++k) {
      if (d(2 * kPi * k / samples) < d(2 * kPi * best / samples)) best = k;
    }
    double lo = 2 * kPi * (best - 1) / samples, hi = 2 * kPi * (best + 1) / samples;
    const double g = (std::sqrt(5.0) - 1) / 2;
    for (int k = 0; k < 80; ++k) {
      const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
      (d(m1) < d(m2) ? hi : lo) = d(m1) < d(m2) ? m2 : m1;
    }
    return d((lo + hi) / 2);
  }
};

struct BoundaryRun {
  Rim rim;
  RimPath path;
};

BoundaryRun run_boundary(const TriMesh& mesh, double inset) {
  const RayCaster caster(std::make_shared<const TriMesh>(mesh));
  const SoleFrame frame;  // the patch is made in the sole frame: z toward the tool, x heel to toe
  ExtractRimOptions options;
  options.method = RimMethod::boundary;
  options.inset_mm = inset;
  BoundaryRun run;
  run.rim = extract_rim(caster, frame, options);
  run.path = resample(run.rim, caster, frame, {});
  return run;
}

void expect_on_the_true_rim(const Dome& dome, const RimPath& path, double inset) {
  ASSERT_GT(path.points.size(), 100u);
  double worst_inset = 0, worst_height = 0, worst_normal = 0;
  for (std::size_t k = 0; k < path.points.size(); ++k) {
    const Eigen::Vector3d& p = path.points[k];
    worst_inset = std::max(worst_inset, std::abs(dome.distance_to_ellipse(p.head<2>()) - inset));
    worst_height = std::max(worst_height, std::abs(p.z() - dome.height(p.x(), p.y())));
    const Eigen::Vector3d n = dome.normal(p.x(), p.y());
    worst_normal = std::max(worst_normal,
                            std::atan2(n.cross(path.normals[k]).norm(), n.dot(path.normals[k])) * 180 / kPi);
  }
  EXPECT_LT(worst_inset, tol::rim_accuracy_mm) << "inset_mm from the patch's edge, in the sole's xy";
  EXPECT_LT(worst_height, tol::rim_accuracy_mm) << "on the surface";
  EXPECT_LT(worst_normal, tol::rim_normal_deg);
  // Covered: every point of the true rim is within one spacing of the path.
  double widest_gap = 0;
  for (int k = 0; k < 2000; ++k) {
    const double t = 2 * kPi * k / 2000;
    const Eigen::Vector2d q = dome.ellipse(t) + inset * dome.inward(t);
    const Eigen::Vector3d truth(q.x(), q.y(), dome.height(q.x(), q.y()));
    double nearest = INFINITY;
    for (const auto& p : path.points) nearest = std::min(nearest, (p - truth).norm());
    widest_gap = std::max(widest_gap, nearest);
  }
  EXPECT_LT(widest_gap, 4.0) << "the true rim is covered";
  ::testing::Test::RecordProperty("worst_inset_error_mm", std::to_string(worst_inset));
  ::testing::Test::RecordProperty("worst_normal_error_deg", std::to_string(worst_normal));
}

TEST(RimBoundary, OpenPatchGivesItsOuterBoundaryInsetAndDraped) {
  const Dome dome;
  const BoundaryRun run = run_boundary(dome.mesh(60, 720), 5);
  EXPECT_EQ(run.rim.method, "boundary");
  ASSERT_FALSE(run.rim.warnings.empty());
  EXPECT_NE(run.rim.warnings.front().find("2 boundary loops"), std::string::npos)
      << run.rim.warnings.front();
  expect_on_the_true_rim(dome, run.path, 5);
}

TEST(RimBoundary, SameRimWithTheFacesWoundEitherWay) {
  const Dome dome;
  TriMesh mixed = dome.mesh(60, 720);
  for (std::size_t f = 0; f < mixed.triangles.size(); f += 2) std::swap(mixed.triangles[f][1], mixed.triangles[f][2]);
  expect_on_the_true_rim(dome, run_boundary(mixed, 5).path, 5);
}

TEST(RimBoundary, ClosedMeshFailsSayingItHasNoBoundary) {
  SampleOptions options;
  options.shape = "classic";
  options.triangles = 4000;
  const SampleSole sole = make_sample_sole(options);
  try {
    run_boundary(sole.mesh, 5);
    FAIL() << "a closed mesh has no boundary loop";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("no boundary loop"), std::string::npos) << message;
    EXPECT_NE(message.find("closed mesh"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace solepath::geometry
