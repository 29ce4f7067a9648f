// Rotation conventions that no output of solepath uses, for the tests and the benchmarks: the seed
// paper's ZYZ Euler angles and the rotation vector back to a matrix. They follow the pattern of
// kinematics/src/rotation.cpp: the middle angle from a well-conditioned formula, the first from
// atan2, and the last from the residual rotation, so a poorly determined first angle near the
// singular middle angle still round-trips to rounding.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace solepath::test {

/// R = Rz(phi) Ry(theta) Rz(psi) (the seed paper's ZYZ Euler angles), angles in rad.
inline Eigen::Matrix3d from_zyz(const Eigen::Vector3d& phi_theta_psi) {
  const auto about = [](double angle, const Eigen::Vector3d& axis) {
    return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  };
  return about(phi_theta_psi[0], Eigen::Vector3d::UnitZ()) *
         about(phi_theta_psi[1], Eigen::Vector3d::UnitY()) *
         about(phi_theta_psi[2], Eigen::Vector3d::UnitZ());
}

/// Inverse of from_zyz with theta in [0, pi] (the paper's branch, PAPER.md step 3); at theta = 0
/// or pi, where phi and psi turn about the same axis, everything goes into phi (psi = 0).
inline Eigen::Vector3d to_zyz(const Eigen::Matrix3d& R) {
  // Below this |sin theta| the first and last axes coincide to rounding.
  constexpr double kGimbalEpsilon = 1e-12;
  // Third column of Rz(phi) Ry(theta) Rz(psi) is (cos phi sin theta, sin phi sin theta, cos theta).
  const double sin_theta = std::hypot(R(0, 2), R(1, 2));
  const double theta = std::atan2(sin_theta, R(2, 2));
  if (sin_theta < kGimbalEpsilon) {
    if (R(2, 2) > 0) {
      // theta = 0: R = Rz(phi + psi).
      return {std::atan2(R(1, 0), R(0, 0)), theta, 0.0};
    }
    // theta = pi: R = Rz(phi) Ry(pi) Rz(psi) has R(0,0) = -cos(phi - psi), R(1,0) = -sin(phi -
    // psi).
    return {std::atan2(-R(1, 0), -R(0, 0)), theta, 0.0};
  }
  const double phi = std::atan2(R(1, 2), R(0, 2));
  const Eigen::Matrix3d residual =
      Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()).toRotationMatrix().transpose() *
      Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()).toRotationMatrix().transpose() *
      R;  // = Rz(psi)
  const double psi = std::atan2(residual(1, 0), residual(0, 0));
  return {phi, theta, psi};
}

/// Rotation vector r (axis * angle, rad) to its matrix; stable near 0 and near pi.
inline Eigen::Matrix3d from_rotation_vector(const Eigen::Vector3d& r) {
  const double angle = r.norm();
  // sin(angle / 2) / angle, with its Taylor series where the division would lose digits.
  const double sinc_half = angle < 1e-6 ? 0.5 - angle * angle / 48.0 : std::sin(angle / 2) / angle;
  Eigen::Quaterniond q(std::cos(angle / 2), sinc_half * r.x(), sinc_half * r.y(),
                       sinc_half * r.z());
  q.normalize();
  return q.toRotationMatrix();
}

}  // namespace solepath::test
