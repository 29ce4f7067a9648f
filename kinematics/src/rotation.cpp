// Rotation conventions (FORMATS.md, "Rotation conventions, side by side").
//
// Every Euler extraction below follows one pattern: take the middle angle from a well-conditioned
// formula, the first angle from atan2, and then the last angle from the residual rotation
// (first and middle undone). That way a first angle that is poorly determined near the singular
// middle angle still yields a matrix that round-trips to rounding, because the residual absorbs
// the error; exactly at the singularity the first angle takes the whole rotation about z.
#include "solepath/kinematics/rotation.hpp"

#include <cmath>
#include <numbers>

namespace solepath::kinematics {

namespace {

// Below this |cos b| the first and last axes coincide to rounding, and the split between them is
// a convention (everything into the first angle).
constexpr double kGimbalEpsilon = 1e-12;

Eigen::Matrix3d rot_x(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).toRotationMatrix();
}
Eigen::Matrix3d rot_y(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
Eigen::Matrix3d rot_z(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

Eigen::Matrix3d from_zyx(const Eigen::Vector3d& abc) {
  return rot_z(abc[0]) * rot_y(abc[1]) * rot_x(abc[2]);
}

Eigen::Vector3d to_zyx(const Eigen::Matrix3d& R) {
  // R(2,0) = -sin b, and hypot(R(0,0), R(1,0)) = |cos b|, with cos b >= 0 by choice of branch.
  const double cos_b = std::hypot(R(0, 0), R(1, 0));
  const double b = std::atan2(-R(2, 0), cos_b);
  if (cos_b < kGimbalEpsilon) {
    // b = +-90 deg: R = Rz(a) Ry(b) Rx(c) depends on c - a (b = +90) or c + a (b = -90) only;
    // with c = 0, R(0,1) = -sin a and R(1,1) = cos a in both cases.
    return {std::atan2(-R(0, 1), R(1, 1)), b, 0.0};
  }
  const double a = std::atan2(R(1, 0), R(0, 0));
  const Eigen::Matrix3d residual = rot_y(b).transpose() * rot_z(a).transpose() * R;  // = Rx(c)
  const double c = std::atan2(residual(2, 1), residual(1, 1));
  return {a, b, c};
}

Eigen::Quaterniond to_quaternion(const Eigen::Matrix3d& R) {
  // Eigen's matrix-to-quaternion conversion picks the largest diagonal term (Shepperd's method),
  // so it stays accurate for every angle, including near pi.
  Eigen::Quaterniond q(R);
  q.normalize();
  // q and -q are the same rotation; w >= 0 is the convention of ABB and of solepath's CSV files.
  // At w = 0 (exactly pi) the first non-zero vector component is made positive, so the result is
  // deterministic.
  bool flip = q.w() < 0;
  if (q.w() == 0) {
    for (int i = 0; i < 3; ++i) {
      if (q.vec()[i] != 0) {
        flip = q.vec()[i] < 0;
        break;
      }
    }
  }
  if (flip) q.coeffs() = -q.coeffs();
  return q;
}

Eigen::Vector3d to_rotation_vector(const Eigen::Matrix3d& R) {
  // Through the quaternion: angle = 2 atan2(|v|, w) is well conditioned everywhere (acos of the
  // trace is not, near 0 and near pi), and w >= 0 gives |r| <= pi.
  const Eigen::Quaterniond q = to_quaternion(R);
  const double sin_half = q.vec().norm();
  if (sin_half < 1e-12) {
    // angle / sin(angle / 2) -> 2 / w; the neglected term is O(|v|^3).
    return q.vec() * (2.0 / q.w());
  }
  const double angle = 2.0 * std::atan2(sin_half, q.w());
  return q.vec() * (angle / sin_half);
}

double rotation_angle_between(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  // Angle of the relative rotation, from its quaternion: 2 atan2(|v|, |w|) (see above for why not
  // acos of the trace, whose error near 0 is about 1e-8 rad).
  const Eigen::Quaterniond q = to_quaternion(A.transpose() * B);
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

}  // namespace solepath::kinematics
