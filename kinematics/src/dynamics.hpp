// Internal to the kinematics module: the rigid-body model of an OPW arm for simulate.cpp, by the
// recursive Newton-Euler algorithm (J. Y. S. Luh, M. W. Walker, R. P. C. Paul, "On-line
// computational scheme for mechanical manipulators", ASME J. Dyn. Sys. Meas. Control 102, 1980),
// written in base-frame vectors. SI units inside (m, kg, s, N m); joints are robot joints.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>

#include "solepath/kinematics/robot.hpp"

namespace solepath::kinematics::detail {

class RigidBodyModel {
 public:
  /// Throws std::runtime_error when the robot has no link masses or is not an OPW arm.
  explicit RigidBodyModel(const Robot& robot);

  /// Joint torques for q, dq, ddq; with gravity (standard gravity along -z of the base) or not.
  Joints inverse_dynamics(const Joints& q, const Joints& dq, const Joints& ddq,
                          bool gravity = true) const;
  /// Joint-space mass matrix M(q), kg m^2.
  Eigen::Matrix<double, 6, 6> mass_matrix(const Joints& q) const;
  /// Joint accelerations for torques u: M(q)^-1 (u - C(q, dq) dq - g(q)).
  Joints forward_dynamics(const Joints& q, const Joints& dq, const Joints& u) const;

 private:
  struct Chain {
    std::array<Eigen::Matrix3d, 6> R;   // link frames' rotations
    std::array<Eigen::Vector3d, 6> p;   // a point of each joint's axis, m
    std::array<Eigen::Vector3d, 6> z;   // each robot joint's axis (sign applied)
    std::array<Eigen::Vector3d, 6> o;   // link frame origins, m
  };
  Chain chain(const Joints& q) const;

  Robot robot_;
  std::array<double, 6> mass_{};
  std::array<Eigen::Vector3d, 6> com_{};     // m, link frame
  std::array<Eigen::Matrix3d, 6> inertia_{}; // kg m^2 about the centre of mass, link frame
  std::array<double, 6> armature_{};
};

}  // namespace solepath::kinematics::detail
