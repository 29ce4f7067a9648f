// The rigid-body model of an OPW arm (dynamics.hpp): link frames from the OPW parameters,
// recursive Newton-Euler for the joint torques, the mass matrix column by column.
//
// Chain in model joints m (model = robot * sign - offset; the same geometry as opw.cpp's FK):
//   link 1: R1 = Rz(m1), origin 0;                 joint 1 about z through 0
//   link 2: R2 = R1 Ry(m2), origin R1 (a1, 0, c1); joint 2 about R1 y through it
//   link 3: R3 = R2 Ry(m3), origin o2 + R2 (0, 0, c2); joint 3 about R2 y through it
//   wrist centre C = o3 + R3 (a2, b, c3)
//   link 4: R4 = R3 Rz(m4), origin C;              joint 4 about R3 z through C
//   link 5: R5 = R4 Ry(m5), origin C;              joint 5 about R4 y through C
//   link 6: R6 = R5 Rz(m6), origin C + c4 R6 z;    joint 6 about R5 z through C
// A robot joint turns its model joint by `sign`, so its axis is sign times the model's.
#include "dynamics.hpp"

#include <Eigen/Cholesky>

#include <cmath>
#include <stdexcept>
#include <string>

namespace solepath::kinematics::detail {

namespace {

constexpr double kStandardGravity = 9.80665;  // m/s^2 (CGPM 1901)
constexpr double kMmToM = 1e-3;

Eigen::Matrix3d rot_y(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
Eigen::Matrix3d rot_z(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

RigidBodyModel::RigidBodyModel(const Robot& robot) : robot_(robot) {
  if (robot.kinematic_class != KinematicClass::opw) {
    throw std::runtime_error("plant rigid_body: robot " + robot.name +
                             " is not an OPW arm; the rigid-body model covers OPW arms only "
                             "(use plant double_integrator)");
  }
  if (robot.links.empty()) {
    throw std::runtime_error("plant rigid_body: robot " + robot.name +
                             " has no link masses and inertias (key 'links' of its robot file); "
                             "use plant double_integrator or give them");
  }
  if (robot.links.size() != 6) {
    throw std::runtime_error("plant rigid_body: robot " + robot.name + " has " +
                             std::to_string(robot.links.size()) + " links, not 6");
  }
  double total = 0;
  for (int i = 0; i < 6; ++i) {
    const LinkInertia& link = robot.links[i];
    if (!(std::isfinite(link.mass_kg) && link.mass_kg >= 0 && link.com_mm.allFinite() &&
          link.inertia_kg_m2.allFinite() && std::isfinite(link.armature_kg_m2) &&
          link.armature_kg_m2 >= 0)) {
      throw std::runtime_error("plant rigid_body: link " + std::to_string(i + 1) + " of robot " +
                               robot.name + " has a negative or non-finite mass property");
    }
    mass_[i] = link.mass_kg;
    com_[i] = link.com_mm * kMmToM;
    inertia_[i] = (link.inertia_kg_m2 + link.inertia_kg_m2.transpose()) / 2;
    armature_[i] = link.armature_kg_m2;
    total += link.mass_kg + link.armature_kg_m2;
  }
  if (!(total > 0)) {
    throw std::runtime_error("plant rigid_body: the links of robot " + robot.name +
                             " have neither mass nor armature");
  }
}

RigidBodyModel::Chain RigidBodyModel::chain(const Joints& q) const {
  const Joints m = to_model_joints(robot_, q);
  const OpwParameters& p = robot_.opw;
  const double a1 = p.a1 * kMmToM, a2 = p.a2 * kMmToM, b = p.b * kMmToM, c1 = p.c1 * kMmToM,
               c2 = p.c2 * kMmToM, c3 = p.c3 * kMmToM, c4 = p.c4 * kMmToM;
  Chain c;
  c.R[0] = rot_z(m[0]);
  c.o[0] = Eigen::Vector3d::Zero();
  c.z[0] = Eigen::Vector3d::UnitZ();
  c.R[1] = c.R[0] * rot_y(m[1]);
  c.o[1] = c.R[0] * Eigen::Vector3d(a1, 0, c1);
  c.z[1] = c.R[0].col(1);
  c.R[2] = c.R[1] * rot_y(m[2]);
  c.o[2] = c.o[1] + c.R[1] * Eigen::Vector3d(0, 0, c2);
  c.z[2] = c.R[1].col(1);
  const Eigen::Vector3d wrist = c.o[2] + c.R[2] * Eigen::Vector3d(a2, b, c3);
  c.R[3] = c.R[2] * rot_z(m[3]);
  c.o[3] = wrist;
  c.z[3] = c.R[2].col(2);
  c.R[4] = c.R[3] * rot_y(m[4]);
  c.o[4] = wrist;
  c.z[4] = c.R[3].col(1);
  c.R[5] = c.R[4] * rot_z(m[5]);
  c.o[5] = wrist + c4 * c.R[5].col(2);
  c.z[5] = c.R[4].col(2);
  for (int i = 0; i < 6; ++i) {
    c.p[i] = i < 5 ? c.o[i] : wrist;
    c.z[i] *= robot_.signs[i];
  }
  return c;
}

namespace {

// Newton-Euler on a computed chain. Gravity enters as an upward acceleration of the base.
template <typename Chain>
Joints newton_euler(const Chain& c, const std::array<double, 6>& mass,
                    const std::array<Eigen::Vector3d, 6>& com,
                    const std::array<Eigen::Matrix3d, 6>& inertia,
                    const std::array<double, 6>& armature, const Joints& dq, const Joints& ddq,
                    bool gravity) {
  std::array<Eigen::Vector3d, 6> w, dw, com_world, force;
  Eigen::Vector3d w_prev = Eigen::Vector3d::Zero(), dw_prev = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_prev(0, 0, gravity ? kStandardGravity : 0.0);
  Eigen::Vector3d p_prev = Eigen::Vector3d::Zero();
  for (int i = 0; i < 6; ++i) {
    // The joint's axis point is fixed in the parent link.
    const Eigen::Vector3d r = c.p[i] - p_prev;
    const Eigen::Vector3d a_joint = a_prev + dw_prev.cross(r) + w_prev.cross(w_prev.cross(r));
    w[i] = w_prev + c.z[i] * dq[i];
    dw[i] = dw_prev + c.z[i] * ddq[i] + w_prev.cross(c.z[i] * dq[i]);
    com_world[i] = c.o[i] + c.R[i] * com[i];
    const Eigen::Vector3d rc = com_world[i] - c.p[i];
    force[i] = mass[i] * (a_joint + dw[i].cross(rc) + w[i].cross(w[i].cross(rc)));
    p_prev = c.p[i];
    a_prev = a_joint;
    w_prev = w[i];
    dw_prev = dw[i];
  }
  Joints tau{};
  Eigen::Vector3d f_next = Eigen::Vector3d::Zero(), n_next = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_next = Eigen::Vector3d::Zero();
  for (int i = 5; i >= 0; --i) {
    const Eigen::Matrix3d I = c.R[i] * inertia[i] * c.R[i].transpose();
    const Eigen::Vector3d N = I * dw[i] + w[i].cross(I * w[i]);
    // Force and moment (about the joint's axis point) that link i-1 exerts on link i.
    const Eigen::Vector3d f = force[i] + f_next;
    const Eigen::Vector3d n =
        N + n_next + (com_world[i] - c.p[i]).cross(force[i]) + (p_next - c.p[i]).cross(f_next);
    tau[i] = c.z[i].dot(n) + armature[i] * ddq[i];
    f_next = f;
    n_next = n;
    p_next = c.p[i];
  }
  return tau;
}

}  // namespace

Joints RigidBodyModel::inverse_dynamics(const Joints& q, const Joints& dq, const Joints& ddq,
                                        bool gravity) const {
  return newton_euler(chain(q), mass_, com_, inertia_, armature_, dq, ddq, gravity);
}

Eigen::Matrix<double, 6, 6> RigidBodyModel::mass_matrix(const Joints& q) const {
  const Chain c = chain(q);
  Eigen::Matrix<double, 6, 6> M;
  for (int k = 0; k < 6; ++k) {
    Joints unit{};
    unit[k] = 1;
    const Joints column = newton_euler(c, mass_, com_, inertia_, armature_, Joints{}, unit, false);
    for (int i = 0; i < 6; ++i) M(i, k) = column[i];
  }
  return (M + M.transpose()) / 2;  // symmetric in exact arithmetic
}

Joints RigidBodyModel::forward_dynamics(const Joints& q, const Joints& dq, const Joints& u) const {
  const Chain c = chain(q);
  const Joints bias = newton_euler(c, mass_, com_, inertia_, armature_, dq, Joints{}, true);
  Eigen::Matrix<double, 6, 6> M;
  for (int k = 0; k < 6; ++k) {
    Joints unit{};
    unit[k] = 1;
    const Joints column = newton_euler(c, mass_, com_, inertia_, armature_, Joints{}, unit, false);
    for (int i = 0; i < 6; ++i) M(i, k) = column[i];
  }
  Eigen::Matrix<double, 6, 1> rhs;
  for (int i = 0; i < 6; ++i) rhs(i) = u[i] - bias[i];
  const Eigen::Matrix<double, 6, 1> ddq = M.llt().solve(rhs);
  Joints out{};
  for (int i = 0; i < 6; ++i) out[i] = ddq(i);
  return out;
}

}  // namespace solepath::kinematics::detail

namespace solepath::kinematics {

Joints rigid_body_inverse_dynamics(const Robot& robot, const Joints& q, const Joints& dq,
                                   const Joints& ddq) {
  return detail::RigidBodyModel(robot).inverse_dynamics(q, dq, ddq);
}

Eigen::Matrix<double, 6, 6> rigid_body_mass_matrix(const Robot& robot, const Joints& q) {
  return detail::RigidBodyModel(robot).mass_matrix(q);
}

}  // namespace solepath::kinematics
