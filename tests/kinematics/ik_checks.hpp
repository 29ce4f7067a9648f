// What the closed-form IK tests of both arm classes (test_opw.cpp, test_ur.cpp) check with: joint
// comparisons, a DH reference transform, an independent numerical IK, and the completeness check
// built on it.
#pragma once

#include "solepath/kinematics/robot.hpp"
#include "solepath/kinematics/rotation.hpp"
#include "test_common.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

namespace solepath::test {

/// Largest wrap-aware difference between two joint vectors, rad.
inline double max_joint_difference(const kinematics::Joints& a, const kinematics::Joints& b) {
  double worst = 0;
  for (int i = 0; i < 6; ++i) worst = std::max(worst, std::abs(angle_difference(a[i], b[i])));
  return worst;
}

/// An analytic solution exists (inverse_kinematics marks a missing one all NaN).
inline bool is_valid(const kinematics::Joints& q) { return std::isfinite(q[0]); }

/// Three significant digits, for RecordProperty.
inline std::string to_sci(double value) {
  std::ostringstream out;
  out << std::setprecision(3) << value;
  return out.str();
}

/// Joints as a C++ initialiser at full precision, a reproducer for a failure message.
inline std::string to_text(const kinematics::Joints& q) {
  std::ostringstream out;
  out << std::setprecision(17) << "{" << q[0] << ", " << q[1] << ", " << q[2] << ", " << q[3]
      << ", " << q[4] << ", " << q[5] << "}";
  return out.str();
}

/// A standard Denavit-Hartenberg link transform, written out independently of the library's
/// kinematics, for reference forward kinematics in the tests.
inline Eigen::Matrix4d dh(double theta, double d, double a, double alpha) {
  const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha),
               sa = std::sin(alpha);
  Eigen::Matrix4d A;
  A << ct, -st * ca, st * sa, a * ct, st, ct * ca, -ct * sa, a * st, 0, sa, ca, d, 0, 0, 0, 1;
  return A;
}

/// Damped least squares from a starting joint vector, with a numerical Jacobian: an IK solver that
/// shares nothing with the closed forms. Returns true when it converged onto T.
inline bool numerical_ik(const kinematics::Robot& robot, const Eigen::Isometry3d& T,
                         kinematics::Joints& q) {
  auto error = [&](const kinematics::Joints& x) {
    const Eigen::Isometry3d F = kinematics::forward_kinematics(robot, x);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = (T.translation() - F.translation()) / 100;  // 100 mm ~ 1 rad
    e.tail<3>() = kinematics::to_rotation_vector(T.linear() * F.linear().transpose());
    return e;
  };
  for (int iteration = 0; iteration < 200; ++iteration) {
    const Eigen::Matrix<double, 6, 1> e = error(q);
    if (e.norm() < 1e-13) return true;
    Eigen::Matrix<double, 6, 6> J;
    for (int j = 0; j < 6; ++j) {
      kinematics::Joints a = q, b = q;
      a[j] += 1e-7;
      b[j] -= 1e-7;
      J.col(j) = (error(b) - error(a)) / 2e-7;  // d(-e)/dq: how FK moves toward T
    }
    const double lambda = std::min(1e-2, e.norm());
    const Eigen::Matrix<double, 6, 1> dq =
        (J.transpose() * J + lambda * lambda * Eigen::Matrix<double, 6, 6>::Identity())
            .ldlt()
            .solve(J.transpose() * e);
    for (int j = 0; j < 6; ++j) q[j] += std::clamp(dq[j], -0.3, 0.3);
  }
  return error(q).norm() < 1e-13;
}

/// Completeness at one pose: the numerical solver, started from `seeds` random joint vectors,
/// must converge only onto solutions the closed form gave (within 1e-6 rad). Returns how many
/// starts converged. `where` names the pose in failure messages.
inline int expect_numerical_solutions_among(const kinematics::Robot& robot,
                                            const Eigen::Isometry3d& T,
                                            const std::array<kinematics::Joints, 8>& solutions,
                                            std::mt19937& rng, int seeds, const std::string& where) {
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  int found = 0;
  for (int seed = 0; seed < seeds; ++seed) {
    kinematics::Joints x;
    for (double& v : x) v = angle(rng);
    if (!numerical_ik(robot, T, x)) continue;
    ++found;
    double nearest = 1e9;
    for (const kinematics::Joints& s : solutions) {
      if (is_valid(s)) nearest = std::min(nearest, max_joint_difference(s, x));
    }
    EXPECT_LT(nearest, 1e-6) << robot.name << " " << where << " seed " << seed;
  }
  return found;
}

}  // namespace solepath::test
