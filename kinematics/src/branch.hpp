// Internal to the kinematics module: picking the IK solution that continues a branch (defined in
// branch.cpp). Used by ik.cpp (solve_ik) and trajectory.cpp (the rows plan_trajectory adds).
#pragma once

#include <array>
#include <string>

#include "solepath/kinematics/robot.hpp"

namespace solepath::kinematics::detail {

/// The value q + 2 pi k inside [lower, upper] nearest to `reference`; false when no turn of q is
/// inside the limits.
bool nearest_turn(double q, double reference, double lower, double upper, double& out) noexcept;

/// How far the nearest turn of q (within three turns) lies outside [lower, upper], rad; 0 when
/// some turn is inside.
double limit_violation(double q, double lower, double upper) noexcept;

/// The next joints of a branch: among the IK solutions of the next pose, the in-limit candidate
/// nearest to `previous` by max |dq| (each joint turned by whole turns where its range allows).
struct Step {
  bool ok = false;
  Joints q{};
  int index = -1;   ///< which of the 8 solutions
  double step = 0;  ///< max |dq|, rad
  std::string why;  ///< when !ok: "unreachable: ...", "joint limits: ...", "step: ..."
};
Step continue_branch(const Robot& robot, const std::array<Joints, 8>& solutions,
                     const Joints& previous, double max_step_rad);

/// Distance from the wrist singularity, min(|q5|, pi - |q5|) of the OPW model, rad.
double wrist_clearance(const Robot& robot, const Joints& q) noexcept;

/// True for a joint whose range spans a whole turn or more: any angle has a turn inside it, so
/// only the sweep of a continuous path can break its limits.
bool wide_joint(const Robot& robot, int j) noexcept;

/// Normalised clearance of robot joints q in [0, 1]: the minimum of 2 * distance to the nearer
/// limit / range over the joints (all joints, or only the joints that are not wide), and the
/// wrist and elbow singularity distances / (pi / 2).
double clearance(const Robot& robot, const Joints& q, bool wide_joints_too = true) noexcept;

/// One IK solution judged as a state of the branch search: `value` holds the joints with every
/// joint that is not wide turned into its range (wide joints as solved, in (-pi, pi]).
struct Candidate {
  Joints value{};
  bool valid = false;      ///< the analytic solution exists
  bool in_limits = false;  ///< every joint that is not wide has a turn inside its range
  bool ok = false;         ///< in limits and outside the wrist margin
  double clearance = 0;    ///< clearance(robot, value, false)
};
Candidate judge(const Robot& robot, const Joints& solution, double wrist_margin_rad) noexcept;

}  // namespace solepath::kinematics::detail
