// Universal Robots arms: FK against a plain Denavit-Hartenberg chain and UR's zero pose, IK
// round trips over 100,000 seeded poses per preset with singular neighbourhoods, completeness
// against an independent numerical solver, and the order of the 8 solutions.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <random>
#include <sstream>

#include "solepath/kinematics/robot.hpp"
#include "solepath/kinematics/rotation.hpp"
#include "test_common.hpp"
#include "ik_checks.hpp"
#include "test_robots.hpp"

namespace solepath::kinematics {
namespace {

using solepath::test::angle_difference;
namespace tol = solepath::test::tol;
constexpr double pi = std::numbers::pi;

// Universal Robots' published DH tables ("DH parameters for calculations of kinematics and
// dynamics", universal-robots.com), in mm; joints +-360 deg as on the arms.
Robot ur_robot(const char* name, UrParameters ur) {
  Robot robot = solepath::test::make_robot(name, {}, {}, {1, 1, 1, 1, 1, 1});
  robot.kinematic_class = KinematicClass::ur;
  robot.ur = ur;
  robot.lower.fill(-2 * pi);
  robot.upper.fill(2 * pi);
  return robot;
}
std::vector<Robot> ur_robots() {
  return {ur_robot("ur5e", {162.5, -425, -392.2, 133.3, 99.7, 99.6}),
          ur_robot("ur10e", {180.7, -612.7, -571.55, 174.15, 119.85, 116.55})};
}

using solepath::test::is_valid;
using solepath::test::max_joint_difference;

using solepath::test::dh;

Eigen::Isometry3d dh_chain(const UrParameters& p, const Joints& q) {
  const double h = pi / 2;
  Eigen::Isometry3d T;
  T.matrix() = dh(q[0], p.d1, 0, h) * dh(q[1], 0, p.a2, 0) * dh(q[2], 0, p.a3, 0) *
               dh(q[3], p.d4, 0, h) * dh(q[4], p.d5, 0, -h) * dh(q[5], p.d6, 0, 0);
  return T;
}

TEST(Ur, ForwardKinematicsIsTheDhChain) {
  for (const Robot& robot : ur_robots()) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> angle(-2 * pi, 2 * pi);
    for (int sample = 0; sample < 1000; ++sample) {
      Joints q;
      for (double& v : q) v = angle(rng);
      const Eigen::Isometry3d T = forward_kinematics(robot, q), T_dh = dh_chain(robot.ur, q);
      ASSERT_LT((T.translation() - T_dh.translation()).norm(), tol::geometry_mm) << robot.name;
      ASSERT_LT(rotation_angle_between(T.linear(), T_dh.linear()), tol::rotation_rad) << robot.name;
    }
  }
}

TEST(Ur, ZeroPoseIsTheStretchedArmOfTheDhTable) {
  // All joints 0: the arm lies along -x (a2 + a3), the wrist offsets d4 + d6 along -y and d5
  // down from the shoulder height; the flange z axis points along -y. For the UR5e that is
  // (-817.2, -232.9, 62.8) mm.
  for (const Robot& robot : ur_robots()) {
    const UrParameters& p = robot.ur;
    const Eigen::Isometry3d T = forward_kinematics(robot, {0, 0, 0, 0, 0, 0});
    EXPECT_LT((T.translation() - Eigen::Vector3d(p.a2 + p.a3, -(p.d4 + p.d6), p.d1 - p.d5)).norm(),
              tol::geometry_mm);
    EXPECT_LT((T.linear().col(2) - Eigen::Vector3d(0, -1, 0)).norm(), tol::exact_zero);
  }
  EXPECT_LT((forward_kinematics(ur_robots()[0], {0, 0, 0, 0, 0, 0}).translation() -
             Eigen::Vector3d(-817.2, -232.9, 62.8))
                .norm(),
            tol::geometry_mm);
}

// Joints near one singularity (10^-u rad away, u in [0, 12], or exactly on it): wrist (q5 at 0
// or pi), elbow (q3 at 0 or pi), shoulder (wrist 2 over the plane through axis 1 normal to x1:
// a2 cos q2 + a3 cos q23 + d5 sin q234 = 0).
Joints sample_joints(const UrParameters& p, std::mt19937& rng, int kind) {
  std::uniform_real_distribution<double> angle(-pi, pi), exponent(0, 12), unit(0, 1);
  Joints q;
  for (double& v : q) v = angle(rng);
  auto near = [&](double at) {
    const double e = unit(rng) < 0.05 ? 0.0 : std::pow(10.0, -exponent(rng));
    return at + (unit(rng) < 0.5 ? e : -e);
  };
  if (kind == 1) q[4] = near(unit(rng) < 0.5 ? 0 : pi);
  if (kind == 2) q[2] = near(unit(rng) < 0.5 ? 0 : pi);
  if (kind == 3) {
    const double arm = p.a2 * std::cos(q[1]) + p.a3 * std::cos(q[1] + q[2]);
    if (std::abs(arm) <= std::abs(p.d5)) q[3] = near(std::asin(-arm / p.d5) - q[1] - q[2]);
  }
  return q;
}

using solepath::test::to_sci;
using solepath::test::to_text;

TEST(Ur, HundredThousandPosesPerPresetIncludingSingularNeighbourhoods) {
  for (const Robot& robot : ur_robots()) {
    std::mt19937 rng(777);
    double worst_mm = 0, worst_rad = 0, worst_joint = 0;
    int own_missing = 0, order_wrong = 0, regular = 0;
    Joints worst_q{};
    for (int sample = 0; sample < 100000; ++sample) {
      const int kind = sample % 10 < 7 ? 0 : 1 + sample % 10 - 7;
      Joints q = sample_joints(robot.ur, rng, kind);
      for (double& v : q) v = wrap_angle(v);
      const Eigen::Isometry3d T = forward_kinematics(robot, q);
      const auto solutions = inverse_kinematics(robot, T);
      for (const Joints& s : solutions) {
        if (!is_valid(s)) continue;
        const Eigen::Isometry3d T_back = forward_kinematics(robot, s);
        const double mm = (T_back.translation() - T.translation()).norm();
        if (mm > worst_mm) worst_q = q;
        worst_mm = std::max(worst_mm, mm);
        worst_rad = std::max(worst_rad, rotation_angle_between(T_back.linear(), T.linear()));
      }
      const int own = configuration_index(robot, q);
      if (!is_valid(solutions[own])) {
        ++own_missing;
        continue;
      }
      const double wrist = std::abs(std::sin(q[4])), elbow = std::abs(std::sin(q[2]));
      const double x5 = robot.ur.a2 * std::cos(q[1]) + robot.ur.a3 * std::cos(q[1] + q[2]) +
                        robot.ur.d5 * std::sin(q[1] + q[2] + q[3]);
      if (kind == 0 && wrist > 1e-3 && elbow > 1e-3 && std::abs(x5) > 1.0) {
        ++regular;
        worst_joint = std::max(worst_joint, max_joint_difference(solutions[own], q));
        for (int i = 0; i < 8; ++i) {
          if (is_valid(solutions[i]) && configuration_index(robot, solutions[i]) != i) {
            ++order_wrong;
          }
        }
      }
    }
    SCOPED_TRACE(robot.name + ": worst FK(IK) at joints " + to_text(worst_q));
    EXPECT_LT(worst_mm, tol::fk_ik_mm);
    EXPECT_LT(worst_rad, tol::fk_ik_rad);
    EXPECT_EQ(own_missing, 0);
    EXPECT_EQ(order_wrong, 0);
    EXPECT_LT(worst_joint, tol::joint_rad);
    EXPECT_GT(regular, 50000);
    RecordProperty(robot.name + "_worst_mm", to_sci(worst_mm));
    RecordProperty(robot.name + "_worst_rad", to_sci(worst_rad));
  }
}

TEST(Ur, SolutionSetsAreCompleteAgainstSampledSolutions) {
  for (const Robot& robot : ur_robots()) {
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> angle(-pi, pi);
    int found = 0, poses = 0;
    for (int sample = 0; sample < 60; ++sample) {
      Joints q;
      for (double& v : q) v = angle(rng);
      if (std::abs(std::sin(q[4])) < 0.05 || std::abs(std::sin(q[2])) < 0.05) continue;
      ++poses;
      const Eigen::Isometry3d T = forward_kinematics(robot, q);
      found += solepath::test::expect_numerical_solutions_among(
          robot, T, inverse_kinematics(robot, T), rng, 24, "sample " + std::to_string(sample));
    }
    EXPECT_GT(poses, 30) << robot.name;
    EXPECT_GT(found, 10 * poses) << robot.name;
  }
}

TEST(Ur, EightDistinctSolutionsInTheDocumentedOrder) {
  const Robot robot = ur_robots()[0];
  // The first seeded pose of a front/up/noflip arm that has all 8 solutions.
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> angle(-pi, pi);
  Joints q{};
  std::array<Joints, 8> solutions;
  bool all = false;
  for (int attempt = 0; attempt < 10000 && !all; ++attempt) {
    for (double& v : q) v = angle(rng);
    if (configuration_index(robot, q) != 0 || std::abs(std::sin(q[4])) < 0.1) continue;
    solutions = inverse_kinematics(robot, forward_kinematics(robot, q));
    all = std::all_of(solutions.begin(), solutions.end(), is_valid);
  }
  ASSERT_TRUE(all);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(configuration_index(robot, solutions[i]), i);
    for (int j = 0; j < i; ++j) {
      EXPECT_GT(max_joint_difference(solutions[i], solutions[j]), 0.1) << i << " vs " << j;
    }
    for (double v : solutions[i]) {
      EXPECT_GT(v, -pi);
      EXPECT_LE(v, pi);
    }
  }
  // Front: wrist 2 on the side of axis 1 the arm reaches to at q2 = 0 (-x1). Up in front: q3 > 0.
  EXPECT_LT(max_joint_difference(solutions[0], q), tol::joint_rad);
  for (int i : {0, 1}) EXPECT_GT(solutions[i][2], 0);
  for (int i : {0, 2, 4, 6}) EXPECT_GE(solutions[i][4], 0);  // no flip: q5 in [0, pi]
  EXPECT_EQ(configuration_name(0), "front/up/noflip");
}

TEST(Ur, UnreachablePoseGivesNanRows) {
  for (const Robot& robot : ur_robots()) {
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(5000, 0, 0), Eigen::Vector3d(0, 0, 0)}) {
      // Far away, or on axis 1 (wrist 2 inside the cylinder of radius d4).
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.translation() = p;
      for (const Joints& q : inverse_kinematics(robot, T)) {
        for (double v : q) EXPECT_TRUE(std::isnan(v)) << robot.name;
      }
    }
  }
}

TEST(Ur, ValidateNamesTheField) {
  Robot robot = ur_robots()[0];
  EXPECT_NO_THROW(robot.validate());
  robot.ur.a2 = 425;
  try {
    robot.validate();
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("ur.a2 = 425", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace solepath::kinematics
