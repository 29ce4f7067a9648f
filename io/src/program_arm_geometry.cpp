// The arm's configuration as three geometric facts (which side of axis 1 and of the lower arm
// the wrist centre is on, the sign of axis 5), from the IK branch's joints. The vendors'
// configuration data (KUKA S, ABB cfx, Fanuc CONFIG, beside each writer) are encodings of these.
#include "program_writers.hpp"

#include <cmath>

namespace solepath::io::detail {

namespace {

// Wrapped to [-pi, pi): KUKA counts A5 = -180 deg as negative and +180 as positive.
double wrap_half_open(double angle) {
  double a = std::fmod(angle + kPi, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}

}  // namespace

ArmGeometry arm_geometry_of_configuration(int index, const kinematics::Joints& q) {
  // index = 4 shoulder + 2 elbow + wrist (kinematics::configuration_index). Behind the lower arm
  // is elbow down in front of axis 1 and elbow up behind it: the configuration's words mirror
  // with the shoulder, the vendors' bits do not.
  ArmGeometry g;
  const bool back = (index & 4) != 0, down = (index & 2) != 0;
  g.wrist_behind_axis1 = back;
  g.wrist_behind_lower_arm = down != back;
  g.axis5_negative = wrap_half_open(q[4]) < 0;
  return g;
}

ArmGeometry arm_geometry(const kinematics::Robot& robot, const kinematics::Joints& q) {
  if (robot.kinematic_class == kinematics::KinematicClass::ur) {
    // No spherical wrist and no OPW lengths: the same facts from UR's own configuration test.
    return arm_geometry_of_configuration(kinematics::configuration_index(robot, q), q);
  }
  ArmGeometry g;
  const kinematics::Joints m = kinematics::to_model_joints(robot, q);
  g.axis5_negative = wrap_half_open(q[4]) < 0;
  // Wrist centre behind axis 1: KUKA's definition (System Software 8 operating and programming
  // instructions, "Status"): the wrist root point's x in the A1 coordinate system (the base frame
  // turned with axis 1) is negative. The arm's forward direction in the base is (cos, sin) of the
  // model's joint 1, whatever the sign convention of the robot's A1.
  const Eigen::Isometry3d T_base_flange = kinematics::forward_kinematics(robot, q);
  const Eigen::Vector3d wrist_centre =
      T_base_flange.translation() - robot.opw.c4 * T_base_flange.linear().col(2);
  g.wrist_behind_axis1 = wrist_centre.x() * std::cos(m[0]) + wrist_centre.y() * std::sin(m[0]) < 0;
  // The line from axis 2 to axis 3 is the lower arm (ABB's word; KUKA's link A2-A3). In the arm
  // plane the wrist centre sits at angle gamma = q3 + psi3 from it, psi3 = atan2(a2, c3) the
  // A3-A4 offset; sin(gamma) < 0 puts it behind (ABB cfx), i.e. KUKA's A3 < phi with
  // phi = -psi3 (KSS 8, "Status": bit 1, "the angle phi depends on the offset between A3 and
  // A4"), and Siemens' "elbow down" for the same definition (SINUMERIK programming manual
  // 12/2019, 3.9 "STAT": bit 1 = 0 for A3 < 0 on robots whose axes 3 and 4 intersect).
  const double gamma = m[2] + std::atan2(robot.opw.a2, robot.opw.c3);
  g.wrist_behind_lower_arm = std::sin(gamma) < 0;
  return g;
}

}  // namespace solepath::io::detail
