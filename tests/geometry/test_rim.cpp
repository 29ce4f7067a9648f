// Ray casting, rim extraction, resampling and frames on analytic shapes whose answers are known.
#include "geometry/shapes.hpp"
#include "solepath/geometry/stages.hpp"
#include "test_common.hpp"

#include <memory>

namespace solepath::geometry {
namespace {

using test::disk_prism;
namespace tol = test::tol;

std::shared_ptr<const TriMesh> share(TriMesh mesh) {
  return std::make_shared<const TriMesh>(std::move(mesh));
}

TEST(RayCaster, HitsTopOfPrismWithOutwardNormal) {
  const RayCaster caster(share(disk_prism(50, 10, 64)));
  const RayHit hit = caster.first_hit({3, 4, 100}, {0, 0, -1});
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.point.z(), 10, tol::geometry_mm);
  EXPECT_NEAR(hit.point.x(), 3, tol::geometry_mm);
  EXPECT_NEAR(hit.t, 90, tol::geometry_mm);
  EXPECT_NEAR(hit.face_normal.z(), 1, 1e-12);
  const RayHit from_below = caster.first_hit({3, 4, -5}, {0, 0, 2});  // direction need not be unit
  ASSERT_TRUE(from_below.hit);
  EXPECT_NEAR(from_below.point.z(), 0, tol::geometry_mm);
  EXPECT_NEAR(from_below.face_normal.z(), -1, 1e-12);
  EXPECT_FALSE(caster.first_hit({80, 0, 100}, {0, 0, -1}).hit);
  EXPECT_FALSE(caster.first_hit({3, 4, 100}, {0, 0, -1}, 50).hit);  // beyond t_max
}

TEST(Orient, ConfigAxesAndOrigin) {
  const TriMesh mesh = disk_prism(50, 10, 64, {7, -3});
  OrientOptions options;
  options.up = "-y";
  options.toe = "+x";
  const SoleFrame frame = orient(mesh, options);
  const Eigen::Matrix3d R = frame.T_mesh_sole.linear();
  EXPECT_NEAR((R.col(2) - Eigen::Vector3d(0, -1, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR(R.determinant(), 1, 1e-15);
  options.toe = "+y";
  EXPECT_THROW(options.validate(), std::invalid_argument);  // toe parallel to up
  options.toe = "+w";
  EXPECT_THROW(options.validate(), std::invalid_argument);
}

/// A prism of radius R with a rotated, shifted placement: the rim must be the circle of radius
/// R - inset on the top face, whatever the placement.
class RimOnPrism : public ::testing::Test {
 protected:
  static constexpr double radius = 60, height = 12, inset = 5;
  Eigen::Isometry3d T_mesh_sole = Eigen::Isometry3d::Identity();
  std::unique_ptr<RayCaster> caster;
  SoleFrame frame;

  void SetUp() override {
    // The file's coordinates: the sole's up is the mesh's -y, toe the mesh's +z.
    Eigen::Matrix3d R;
    R.col(0) = Eigen::Vector3d::UnitZ();
    R.col(2) = -Eigen::Vector3d::UnitY();
    R.col(1) = R.col(2).cross(R.col(0));
    T_mesh_sole.linear() = R;
    T_mesh_sole.translation() = Eigen::Vector3d(10, 20, 30);
    caster = std::make_unique<RayCaster>(
        share(test::transformed(disk_prism(radius, height, 720), T_mesh_sole)));
    OrientOptions options;
    options.up = "-y";
    options.toe = "+z";
    frame = orient(caster->mesh(), options);
  }
};

TEST_F(RimOnPrism, RimIsTheInsetCircleOnTop) {
  ExtractRimOptions options;
  options.inset_mm = inset;
  const Rim rim = extract_rim(*caster, frame, options);
  ASSERT_GT(rim.rim.points.size(), 100u);
  // Exact answer: the inset of the 720-gon is a 720-gon of inradius (R cos(pi/720) - inset); the
  // outline is simplified first by chords that lie inside it, at most outline_tolerance_mm deep.
  const double inradius =
      radius * std::cos(std::numbers::pi / 720) - inset - options.outline_tolerance_mm;
  const Eigen::Isometry3d T_sole_mesh = T_mesh_sole.inverse();
  for (std::size_t i = 0; i < rim.rim.points.size(); ++i) {
    const Eigen::Vector3d p = T_sole_mesh * rim.rim.points[i];
    const double r = p.head<2>().norm();
    ASSERT_GE(r, inradius - tol::geometry_mm) << "point " << i;
    ASSERT_LE(r, radius - inset + tol::geometry_mm) << "point " << i;
    ASSERT_NEAR(p.z(), height, tol::geometry_mm) << "point " << i;
    const Eigen::Vector3d n = T_sole_mesh.linear() * rim.rim.normals[i];
    ASSERT_NEAR(n.z(), 1, 1e-12) << "point " << i;
  }
  // A convex loop moved inward by delta loses 2 pi delta of length.
  EXPECT_NEAR(rim.length_mm, 2 * std::numbers::pi * (radius - inset),
              2 * std::numbers::pi * options.outline_tolerance_mm);
}

TEST_F(RimOnPrism, InsetLargerThanTheSoleFailsClearly) {
  ExtractRimOptions options;
  options.inset_mm = radius + 1;
  try {
    extract_rim(*caster, frame, options);
    FAIL() << "expected a failure";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("swallows"), std::string::npos) << e.what();
  }
}

TEST_F(RimOnPrism, ResampleIsEqualChordsFromTheHeelCounterClockwise) {
  const Rim rim = extract_rim(*caster, frame, {});
  ResampleOptions options;
  options.spacing_mm = 0;
  options.points = 146;
  const RimPath path = resample(rim, *caster, frame, options);
  ASSERT_EQ(path.points.size(), 146u);
  const Eigen::Isometry3d T_sole_mesh = T_mesh_sole.inverse();
  // Start at the heel: the smallest sole x, i.e. the point (-r, 0) of the circle.
  const Eigen::Vector3d start = T_sole_mesh * path.points[0];
  EXPECT_NEAR(start.y(), 0, 0.01);
  EXPECT_LT(start.x(), -50);
  // Counter-clockwise seen from +z: the second point has y < 0 at the heel of a circle.
  EXPECT_LT((T_sole_mesh * path.points[1]).y(), 0);
  double lo = INFINITY, hi = 0;
  for (std::size_t i = 0; i < 146; ++i) {
    const double d = (path.points[(i + 1) % 146] - path.points[i]).norm();
    lo = std::min(lo, d);
    hi = std::max(hi, d);
    // The tangent is along travel and horizontal; the normal is the top's.
    const Eigen::Vector3d t = T_sole_mesh.linear() * path.tangents[i];
    EXPECT_NEAR(t.z(), 0, 1e-9);
    EXPECT_GT(t.dot(T_sole_mesh.linear() * (path.points[(i + 1) % 146] - path.points[i])), 0);
  }
  // Equal chords (resample solves one chord that closes the loop): on a smooth top to the
  // bisection's precision, far inside a 1 % spread.
  EXPECT_LT((hi - lo) / lo, 1e-6);
  // s: the arc position along the rim, from 0 at the start, increasing, once round. On a circle
  // equal chords are equal arcs, so each step is a 146th of the length.
  EXPECT_EQ(path.s[0], 0.0);
  for (std::size_t i = 1; i < 146; ++i) {
    EXPECT_NEAR(path.s[i] - path.s[i - 1], path.length / 146, 1e-3) << i;
  }
}

TEST_F(RimOnPrism, SurfaceFramesStandOnTheSurface) {
  const Rim rim = extract_rim(*caster, frame, {});
  const RimPath path = resample(rim, *caster, frame, {});
  FramesOptions options;
  options.spin = SpinRule::tangent;
  options.standoff_mm = 2;
  const ToolPath tools = make_frames(path, frame, options);
  ASSERT_EQ(tools.T_part_tcp.size(), path.points.size());
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    const Eigen::Matrix3d R = tools.T_part_tcp[i].linear();
    EXPECT_NEAR(R.determinant(), 1, 1e-12);
    EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
    EXPECT_NEAR(R.col(2).z(), -1, 1e-9) << "tool z points into the top face";
    EXPECT_NEAR(tools.T_part_tcp[i].translation().z(), 2, tol::geometry_mm);  // top face = sole z 0
    const Eigen::Vector3d t_sole = T_mesh_sole.linear().transpose() * path.tangents[i];
    EXPECT_NEAR(R.col(0).dot(t_sole), 1, 1e-9) << "tool x along the travel";
  }
  EXPECT_EQ(tools.tangent_axis, "x");
}

TEST_F(RimOnPrism, LeadAndTiltLeanTheToolAsDocumented) {
  const Rim rim = extract_rim(*caster, frame, {});
  const RimPath path = resample(rim, *caster, frame, {});
  FramesOptions options;
  options.spin = SpinRule::tangent;
  options.lead_deg = 10;
  const ToolPath lead = make_frames(path, frame, options);
  const Eigen::Vector3d travel = T_mesh_sole.linear().transpose() * path.tangents[0];
  // Leaning forward: the tool axis (gun to tip) points backward along the travel.
  EXPECT_NEAR(lead.T_part_tcp[0].linear().col(2).dot(travel), -std::sin(10 * std::numbers::pi / 180),
              1e-9);
  options.lead_deg = 0;
  options.tilt_deg = 10;
  const ToolPath tilt = make_frames(path, frame, options);
  const Eigen::Vector3d left = Eigen::Vector3d::UnitZ().cross(travel);
  // Leaning left: the gun's body is to the left, so its axis points to the right.
  EXPECT_NEAR(tilt.T_part_tcp[0].linear().col(2).dot(left), -std::sin(10 * std::numbers::pi / 180),
              1e-9);
}

TEST_F(RimOnPrism, PaperFramesAreRightHandedWithoutFlipsOnAConvexLoop) {
  const Rim rim = extract_rim(*caster, frame, {});
  const RimPath path = resample(rim, *caster, frame, {});
  FramesOptions options;
  options.method = FramesMethod::paper;
  const ToolPath tools = make_frames(path, frame, options);
  EXPECT_EQ(tools.flips, 0);
  EXPECT_EQ(tools.tangent_axis, "y");
  for (const auto& T : tools.T_part_tcp) {
    EXPECT_NEAR(T.linear().determinant(), 1, 1e-9);  // erratum: n = o x a, not a x o
    EXPECT_NEAR(T.linear().col(2).z(), -1, 1e-9);    // erratum: a turned into the surface
    // The tangent o is perpendicular to the radius (to within the 720-gon's facets).
    const Eigen::Vector3d radial(T.translation().x(), T.translation().y(), 0);
    EXPECT_NEAR(T.linear().col(1).dot(radial.normalized()), 0, 1e-3);
  }
}

// A vertical step in the surface (a lug's flank, a heel breast) is where no ray along -z lands:
// the rim climbs the wall there, and the resampled points must follow it up, equally spaced.
TEST(ResampleOverAStep, ClimbsTheWallWithEqualChords) {
  constexpr double low = 10, high = 20;  // the wall is 10 mm: two or three 4 mm chords
  const TriMesh slab = test::stepped_slab(200, 80, low, high);
  double volume = 0;  // outward winding: positive
  for (const auto& t : slab.triangles) {
    volume += slab.vertices[t[0]].dot(slab.vertices[t[1]].cross(slab.vertices[t[2]])) / 6;
  }
  ASSERT_NEAR(volume, 80 * 100 * (low + high), 1e-6);
  RayCaster caster(share(slab));
  OrientOptions orient_options;
  orient_options.up = "+z";
  orient_options.toe = "+x";
  const SoleFrame frame = orient(caster.mesh(), orient_options);
  const Rim rim = extract_rim(caster, frame, {});
  for (const double radius : {0.0, 3.0}) {
    ResampleOptions options;
    options.normal_radius_mm = radius;
    const RimPath path = resample(rim, caster, frame, options);
    const std::size_t n = path.points.size();
    ASSERT_GT(n, 100u);
    double lo = INFINITY, hi = 0;
    int on_rising = 0, on_falling = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d m = path.points[i];  // the mesh frame has the sole's axes here
      const double d = (path.points[(i + 1) % n] - m).norm();
      lo = std::min(lo, d);
      hi = std::max(hi, d);
      // On the inset outline (5 mm inside the 200 x 80 edge) and on the surface: a top, or the wall.
      ASSERT_NEAR(std::max(std::abs(m.x()) - 95, std::abs(m.y()) - 35), 0, tol::geometry_mm) << i;
      const bool on_wall = std::abs(m.x()) < tol::geometry_mm && m.z() > low + 1e-3 && m.z() < high - 1e-3;
      if (!on_wall) {
        ASSERT_NEAR(m.z(), m.x() < 0 ? low : high, tol::geometry_mm) << "point " << i << " x " << m.x();
        continue;
      }
      (m.y() < 0 ? on_rising : on_falling) += 1;
      // The wall point's normal: the tops' (+z) where the floor or the top lies within the radius,
      // the wall's own (-x, toward the low side) where neither does or with no radius.
      const bool top_in_reach = radius > 0 && (m.z() - low < radius || high - m.z() < radius);
      const Eigen::Vector3d expected = top_in_reach ? Eigen::Vector3d(0, 0, 1) : Eigen::Vector3d(-1, 0, 0);
      EXPECT_LT(std::atan2(path.normals[i].cross(expected).norm(), path.normals[i].dot(expected)), 1e-9)
          << "wall point " << i << " at z " << m.z() << ": " << path.normals[i].transpose();
    }
    // The path runs +x along y = -35 (up the wall) and -x along y = +35 (down it): 10 mm of wall
    // at a chord of about 4 mm holds two points each way.
    EXPECT_GE(on_rising, 2) << "radius " << radius;
    EXPECT_GE(on_falling, 2) << "radius " << radius;
    EXPECT_LT((hi - lo) / lo, 1e-6) << "chords " << lo << " .. " << hi << " mm, radius " << radius;
  }
}

}  // namespace
}  // namespace solepath::geometry
