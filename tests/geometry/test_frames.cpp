// Stage frames: the spin about the tool axis (tangent, fixed, optimal = left free for ik),
// right-handed orthonormal frames, and their smoothness along the path, on a latitude circle of a
// sphere whose frames are known exactly.
#include "solepath/geometry/stages.hpp"
#include "test_common.hpp"

#include <cmath>
#include <numbers>

namespace solepath::geometry {
namespace {

namespace tol = test::tol;
using test::rotation_angle;
constexpr double pi = std::numbers::pi;

/// n points on the circle of polar angle theta of a sphere of radius 200 mm about the origin,
/// counter-clockwise seen from above, normals radial (out of the material), unit tangents.
RimPath latitude_circle(int n, double theta) {
  RimPath path;
  const double radius = 200;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * pi * i / n;
    const Eigen::Vector3d normal(std::sin(theta) * std::cos(a), std::sin(theta) * std::sin(a),
                                 std::cos(theta));
    path.points.push_back(radius * normal);
    path.normals.push_back(normal);
    path.tangents.push_back(Eigen::Vector3d(-std::sin(a), std::cos(a), 0));
    path.s.push_back(radius * std::sin(theta) * a);
  }
  path.length = 2 * pi * radius * std::sin(theta);
  return path;
}

void expect_right_handed(const ToolPath& tools, const std::string& what) {
  for (std::size_t i = 0; i < tools.T_part_tcp.size(); ++i) {
    const Eigen::Matrix3d R = tools.T_part_tcp[i].linear();
    EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), tol::exact_zero)
        << what << " pose " << i;
    EXPECT_NEAR(R.determinant(), 1, tol::exact_zero) << what << " pose " << i;
  }
}

TEST(FramesSpin, EveryMethodAndSpinGivesRightHandedOrthonormalFrames) {
  const RimPath path = latitude_circle(90, 0.5);
  for (const auto& method : kFramesMethods) {
    for (const auto& spin : kSpinRules) {
      FramesOptions options;
      options.method = method.value;
      options.spin = spin.value;
      const ToolPath tools = make_frames(path, SoleFrame{}, options);
      ASSERT_EQ(tools.T_part_tcp.size(), path.points.size());
      expect_right_handed(tools, std::string(method.name) + "/" + std::string(spin.name));
      EXPECT_EQ(tools.spin_free, spin.value == SpinRule::optimal) << method.name << "/" << spin.name;
    }
  }
}

TEST(FramesSpin, TangentAndOptimalCarryTheTangentFixedCarriesTheToe) {
  const RimPath path = latitude_circle(72, 0.6);
  FramesOptions options;
  for (const SpinRule spin : {SpinRule::tangent, SpinRule::optimal, SpinRule::fixed}) {
    options.spin = spin;
    const ToolPath tools = make_frames(path, SoleFrame{}, options);
    for (std::size_t i = 0; i < path.points.size(); ++i) {
      const Eigen::Matrix3d R = tools.T_part_tcp[i].linear();
      EXPECT_LT((R.col(2) + path.normals[i]).norm(), tol::unit_norm) << to_string(spin) << " pose " << i;
      Eigen::Vector3d along = spin == SpinRule::fixed ? Eigen::Vector3d::UnitX()
                                                           : path.tangents[i];
      along = (along - along.dot(path.normals[i]) * path.normals[i]).normalized();
      EXPECT_LT((R.col(0) - along).norm(), tol::unit_norm) << to_string(spin) << " pose " << i;
      EXPECT_LT((tools.T_part_tcp[i].translation() - path.points[i]).norm(), tol::geometry_mm);
    }
  }
}

TEST(FramesSpin, NeighbouringFramesTurnByThePathsTurnOnly) {
  // On the latitude circle every tangent frame is frame 0 turned about the sphere's axis by the
  // point's azimuth, so neighbours differ by exactly 2 pi / n: no jump anywhere, and none where
  // the loop closes.
  const int n = 120;
  const RimPath path = latitude_circle(n, 0.7);
  FramesOptions options;
  options.spin = SpinRule::optimal;
  const ToolPath tools = make_frames(path, SoleFrame{}, options);
  double worst = 0;
  for (int i = 0; i < n; ++i) {
    const double step = rotation_angle(tools.T_part_tcp[i].linear(),
                                       tools.T_part_tcp[(i + 1) % n].linear());
    EXPECT_NEAR(step, 2 * pi / n, 1e-12) << "pose " << i;
    worst = std::max(worst, step);
  }
  // A fixed spin turns less than the tangent one here: the toe projected onto the tangent plane
  // swings through the normal's change only.
  options.spin = SpinRule::fixed;
  const ToolPath fixed = make_frames(path, SoleFrame{}, options);
  for (int i = 0; i < n; ++i) {
    EXPECT_LE(rotation_angle(fixed.T_part_tcp[i].linear(), fixed.T_part_tcp[(i + 1) % n].linear()),
              worst + 1e-12)
        << "pose " << i;
  }
}

// smooth_mm: the tool axis is the normals' Gaussian average along the path. On the latitude
// circle (radius rho seen from above) the average of the radial normals keeps the vertical part
// and shrinks the horizontal one by the mean of cos(da) over the weights, which for a Gaussian of
// sigma / rho in angle is exp(-(sigma / rho)^2 / 2): the axis leans by atan(tan(theta) * that).
TEST(FramesSmoothing, ToolAxisIsTheNormalAveragedAlongThePath) {
  const double theta = 0.5, sigma = 20;
  const RimPath path = latitude_circle(360, theta);
  const double rho = 200 * std::sin(theta);
  const double expected = std::atan(std::tan(theta) * std::exp(-0.5 * (sigma / rho) * (sigma / rho)));
  FramesOptions options;
  options.spin = SpinRule::tangent;
  options.smooth_mm = sigma;
  const ToolPath tools = make_frames(path, SoleFrame{}, options);
  for (std::size_t i = 0; i < tools.T_part_tcp.size(); ++i) {
    const Eigen::Vector3d z = tools.T_part_tcp[i].linear().col(2);
    EXPECT_NEAR(std::acos(-z.z()), expected, 0.05 * pi / 180) << "pose " << i;
    EXPECT_NEAR(z.dot(path.tangents[i]), 0, tol::unit_norm)
        << "leans in the meridian plane only";
  }
  EXPECT_NEAR(tools.max_normal_error_deg, (theta - expected) * 180 / pi, 0.05);
  options.smooth_mm = 0;
  EXPECT_NEAR(make_frames(path, SoleFrame{}, options).max_normal_error_deg, 0, 1e-9);
  options.method = FramesMethod::paper;
  options.smooth_mm = 5;
  EXPECT_THROW(options.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace solepath::geometry
