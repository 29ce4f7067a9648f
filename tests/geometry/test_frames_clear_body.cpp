// frames.clear_body_mm on a shape where whether the gun's body clears is known in closed form:
// a circular path on a flat plate round a tall post, near enough that a body square to the plate
// cuts the post.
#include "geometry/shapes.hpp"
#include "solepath/geometry/stages.hpp"
#include "test_common.hpp"

#include <cmath>
#include <memory>
#include <numbers>

namespace solepath::geometry {
namespace {

constexpr double kPlateTop = 12, kPostRadius = 30, kPostTop = 100;
constexpr double kPathRadius = 35;  // 5 mm from the post
constexpr double kBodyRadius = 8, kNozzle = 10, kBodyLength = 150;

// Does the body (cylinder of kBodyRadius from kNozzle to kNozzle + kBodyLength behind the TCP
// along `out`) reach into the post (if there is one) or below the plate's top? Sampled on its surface and end disc
// every ~0.5 mm, against the two solids' own equations.
bool body_cuts(const Eigen::Vector3d& tcp, const Eigen::Vector3d& out, bool with_post = true) {
  const Eigen::Vector3d u = out.unitOrthogonal(), w = out.cross(u);
  auto inside = [with_post](const Eigen::Vector3d& p) {
    const bool in_post =
        with_post && p.head<2>().norm() < kPostRadius - 1e-9 && p.z() < kPostTop;
    return in_post || p.z() < kPlateTop - 1e-9;
  };
  for (int k = 0; k < 120; ++k) {
    const double a = 2 * std::numbers::pi * k / 120;
    const Eigen::Vector3d radial = std::cos(a) * u + std::sin(a) * w;
    for (double t = kNozzle + 0.05; t <= kNozzle + kBodyLength; t += 0.5) {
      if (inside(tcp + t * out + kBodyRadius * radial)) return true;
    }
    for (double r = 0; r <= kBodyRadius; r += 0.5) {
      if (inside(tcp + (kNozzle + 0.05) * out + r * radial)) return true;
    }
  }
  return false;
}

// The plate with the post (or without it), and the circle of n points round the post's axis.
RayCaster plate(bool with_post) {
  TriMesh mesh = test::disk_prism(400, kPlateTop, 64);
  if (with_post) {
    const TriMesh post = test::disk_prism(kPostRadius, kPostTop, 720);
    const int offset = static_cast<int>(mesh.vertices.size());
    mesh.vertices.insert(mesh.vertices.end(), post.vertices.begin(), post.vertices.end());
    for (const auto& t : post.triangles) mesh.triangles.emplace_back(t + Eigen::Vector3i::Constant(offset));
  }
  return RayCaster(std::make_shared<const TriMesh>(std::move(mesh)));
}

RimPath circle_round_the_post(int n) {
  RimPath path;
  path.length = 2 * std::numbers::pi * kPathRadius;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    path.points.emplace_back(kPathRadius * std::cos(a), kPathRadius * std::sin(a), kPlateTop);
    path.normals.emplace_back(0, 0, 1);
    path.tangents.emplace_back(-std::sin(a), std::cos(a), 0);
    path.s.push_back(path.length * i / n);
  }
  return path;
}

FramesOptions post_body_options() {
  FramesOptions options;
  options.spin = SpinRule::tangent;
  options.body_radius_mm = kBodyRadius;
  options.body_length_mm = kBodyLength;
  options.nozzle_length_mm = kNozzle;
  return options;
}

double degrees_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / std::numbers::pi;
}

TEST(FramesCone, OnAPlateEveryPointGetsTheNominalAxisAndTwoRingsThatAllClear) {
  const RayCaster caster = plate(false);
  const RimPath path = circle_round_the_post(24);
  FramesOptions options = post_body_options();
  options.tolerance_deg = 12;
  const ToolPath tools = make_frames(path, SoleFrame{}, options, &caster);
  ASSERT_EQ(tools.candidates.size(), path.points.size());
  EXPECT_EQ(tools.tolerance_deg, 12);
  EXPECT_EQ(tools.beyond_tolerance_points, 0);
  for (std::size_t i = 0; i < tools.candidates.size(); ++i) {
    const auto& cone = tools.candidates[i];
    ASSERT_EQ(cone.size(), 13u);
    const Eigen::Vector3d nominal = -tools.T_part_tcp[i].linear().col(2);
    int at_half = 0, at_whole = 0;
    for (const AxisCandidate& c : cone) {
      const Eigen::Vector3d axis = c.lean * nominal;
      EXPECT_NEAR(degrees_between(axis, nominal), c.lean_deg, 1e-9);
      // A lean turns the axis only: the rotation's own axis is square to the nominal one.
      EXPECT_NEAR(Eigen::AngleAxisd(c.lean).axis().dot(nominal) * c.lean_deg, 0, 1e-9);
      at_half += std::abs(c.lean_deg - 6) < 1e-9;
      at_whole += std::abs(c.lean_deg - 12) < 1e-9;
      // A 12 deg lean drops the body's front edge by 8 sin 12 = 1.7 mm, the nozzle is 10 mm.
      EXPECT_TRUE(c.body_clear);
      EXPECT_FALSE(body_cuts(tools.T_part_tcp[i].translation(), axis, false));
    }
    EXPECT_EQ(cone[0].lean_deg, 0);
    EXPECT_EQ(at_half, 6);
    EXPECT_EQ(at_whole, 6);
  }
}

TEST(FramesCone, WhereNoAxisOfTheConeClearsThePostTheSmallestClearingLeanIsOffered) {
  const RayCaster caster = plate(true);
  const RimPath path = circle_round_the_post(24);
  FramesOptions options = post_body_options();
  options.tolerance_deg = 15;  // the body needs about 25 deg here
  const ToolPath tools = make_frames(path, SoleFrame{}, options, &caster);
  EXPECT_EQ(tools.beyond_tolerance_points, int(path.points.size()));
  for (std::size_t i = 0; i < tools.candidates.size(); ++i) {
    const auto& cone = tools.candidates[i];
    ASSERT_GT(cone.size(), 13u) << "the 13 of the cone and the clearing leans";
    ASSERT_LE(cone.size(), 13u + 12u);
    const Eigen::Vector3d nominal = -tools.T_part_tcp[i].linear().col(2);
    for (std::size_t c = 0; c < 13; ++c) {
      EXPECT_FALSE(cone[c].body_clear) << "point " << i << " candidate " << c;
    }
    for (std::size_t c = 13; c < cone.size(); ++c) {
      const AxisCandidate& clearing = cone[c];
      EXPECT_TRUE(clearing.body_clear);
      EXPECT_GT(clearing.lean_deg, 15);
      // Clear by the solids' own equations (frames tests a body 1.5 mm larger all round).
      EXPECT_FALSE(body_cuts(tools.T_part_tcp[i].translation(), clearing.lean * nominal))
          << "point " << i << " candidate " << c;
    }
  }
}

TEST(FramesClearBody, LeansOutwardFromAPostUntilTheBodyClearsIt) {
  const RayCaster caster = plate(true);
  const int n = 48;
  const RimPath path = circle_round_the_post(n);
  FramesOptions options = post_body_options();
  options.tolerance_deg = 0;

  // Square to the plate the body cuts the post at every point (its edge comes 3 mm inside it).
  const ToolPath square = make_frames(path, SoleFrame{}, options, &caster);
  for (int i = 0; i < n; ++i) {
    ASSERT_TRUE(body_cuts(square.T_part_tcp[i].translation(), -square.T_part_tcp[i].linear().col(2))) << i;
  }
  EXPECT_EQ(square.body_leaned_points, 0);

  options.clear_body_mm = 10;
  const ToolPath leaned = make_frames(path, SoleFrame{}, options, &caster);
  EXPECT_EQ(leaned.body_leaned_points, n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Isometry3d& T = leaned.T_part_tcp[i];
    const Eigen::Vector3d out = -T.linear().col(2);
    EXPECT_FALSE(body_cuts(T.translation(), out)) << "point " << i;
    // Away from the post: the axis leans along the outward radius, by at least the ~25 deg the
    // near end needs (8.5 sin - 9.5 cos >= -5 for the enlarged body) and at most the 41.8 deg at
    // which the end's far edge would dip below the plate.
    const Eigen::Vector3d radial(path.points[i].x() / kPathRadius, path.points[i].y() / kPathRadius, 0);
    const double lean = std::acos(std::clamp(out.z(), -1.0, 1.0)) * 180 / std::numbers::pi;
    EXPECT_GT(lean, 25.0) << i;
    EXPECT_LT(lean, 41.8) << i;
    const Eigen::Vector3d sideways = out - out.z() * Eigen::Vector3d::UnitZ();
    EXPECT_GT(sideways.normalized().dot(radial), std::cos(15 * std::numbers::pi / 180)) << i;
    EXPECT_NEAR(T.linear().determinant(), 1, test::tol::unit_norm);
    EXPECT_NEAR((T.translation() - path.points[i]).norm(), 0, test::tol::geometry_mm) << "the TCP stays";
  }
  EXPECT_NEAR(leaned.max_body_lean_deg, std::acos(-leaned.T_part_tcp[0].linear()(2, 2)) * 180 / std::numbers::pi, 5);
}

}  // namespace
}  // namespace solepath::geometry
