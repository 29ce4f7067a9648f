// Rotation conventions, all describing the same rotation matrix R (see FORMATS.md).
// Angles in rad. Each converter handles its singular case.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace solepath::kinematics {

/// R = Rz(a) Ry(b) Rx(c): KUKA A,B,C (Euler Z-Y'-X''); also Fanuc W,P,R with R = a, P = b, W = c.
Eigen::Matrix3d from_zyx(const Eigen::Vector3d& abc);
/// Inverse of from_zyx; at b = +-90 deg puts everything into a (c = 0).
Eigen::Vector3d to_zyx(const Eigen::Matrix3d& R);

/// Unit quaternion with w >= 0.
Eigen::Quaterniond to_quaternion(const Eigen::Matrix3d& R);

/// Rotation vector (axis * angle, |r| <= pi); stable near 0 and near pi.
Eigen::Vector3d to_rotation_vector(const Eigen::Matrix3d& R);

/// Geodesic angle between two rotations, rad.
double rotation_angle_between(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B);

}  // namespace solepath::kinematics
