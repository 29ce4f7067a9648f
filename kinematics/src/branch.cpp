// The pieces of branch following that solve_ik (ik.cpp) and plan_trajectory (trajectory.cpp)
// share: turning a joint into its range, judging one IK solution, and the next joints of a branch.
#include "branch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "number.hpp"

namespace solepath::kinematics::detail {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTurn = 2 * kPi;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

bool is_solution(const Joints& q) {
  return std::isfinite(q[0]);
}

}  // namespace

double limit_violation(double q, double lower, double upper) noexcept {
  double best = kInfinity;
  for (int k = -3; k <= 3; ++k) {
    const double v = q + kTurn * k;
    best = std::min(best, v < lower ? lower - v : (v > upper ? v - upper : 0.0));
  }
  return best;
}

bool nearest_turn(double q, double reference, double lower, double upper, double& out) noexcept {
  const double turn = 2 * kPi;
  const double k_low = std::ceil((lower - q) / turn);
  const double k_high = std::floor((upper - q) / turn);
  if (!(k_low <= k_high)) return false;
  // Distance to the reference grows with |k - k*|, so the nearest allowed k is k* clamped.
  const double k = std::clamp(std::round((reference - q) / turn), k_low, k_high);
  out = q + turn * k;
  return true;
}

double wrist_clearance(const Robot& robot, const Joints& q) noexcept {
  const double q5 = std::abs(wrap_angle(q[4] * robot.signs[4] - robot.offsets[4]));
  return std::min(q5, kPi - q5);
}

bool wide_joint(const Robot& robot, int j) noexcept {
  return robot.upper[j] - robot.lower[j] >= kTurn;
}

double clearance(const Robot& robot, const Joints& q, bool wide_joints_too) noexcept {
  const SingularityDistance singular = singularity_distance(robot, q);
  double worst = std::min(singular.wrist, singular.elbow) / (kPi / 2);
  for (int j = 0; j < 6; ++j) {
    if (!wide_joints_too && wide_joint(robot, j)) continue;
    const double range = robot.upper[j] - robot.lower[j];
    worst = std::min(worst, 2 * std::min(q[j] - robot.lower[j], robot.upper[j] - q[j]) / range);
  }
  return std::max(worst, 0.0);
}

Candidate judge(const Robot& robot, const Joints& solution, double wrist_margin_rad) noexcept {
  Candidate c;
  c.valid = is_solution(solution);
  if (!c.valid) return c;
  c.value = solution;
  c.in_limits = true;
  for (int j = 0; j < 6; ++j) {
    if (wide_joint(robot, j)) continue;
    const double middle = (robot.lower[j] + robot.upper[j]) / 2;
    if (!nearest_turn(solution[j], middle, robot.lower[j], robot.upper[j], c.value[j])) {
      c.in_limits = false;
      return c;
    }
  }
  c.ok = wrist_clearance(robot, c.value) >= wrist_margin_rad;
  c.clearance = clearance(robot, c.value, false);
  return c;
}

Step continue_branch(const Robot& robot, const std::array<Joints, 8>& solutions,
                     const Joints& previous, double max_step_rad) {
  Step best;
  best.step = kInfinity;
  int best_joint = 0;
  bool any_solution = false;
  // For the message when every solution breaks a limit: the one that breaks it least.
  double least_violation = kInfinity;
  int violation_solution = -1, violation_joint = -1;

  for (int i = 0; i < 8; ++i) {
    const Joints& s = solutions[i];
    if (!is_solution(s)) continue;
    any_solution = true;
    Joints candidate{};
    double worst_violation = 0;
    int worst_joint = -1;
    for (int j = 0; j < 6; ++j) {
      if (!nearest_turn(s[j], previous[j], robot.lower[j], robot.upper[j], candidate[j])) {
        const double v = limit_violation(s[j], robot.lower[j], robot.upper[j]);
        if (v > worst_violation) {
          worst_violation = v;
          worst_joint = j;
        }
      }
    }
    if (worst_joint >= 0) {
      if (worst_violation < least_violation) {
        least_violation = worst_violation;
        violation_solution = i;
        violation_joint = worst_joint;
      }
      continue;
    }
    double step = 0;
    int step_joint = 0;
    for (int j = 0; j < 6; ++j) {
      const double d = std::abs(candidate[j] - previous[j]);
      if (d > step) {
        step = d;
        step_joint = j;
      }
    }
    if (step < best.step) {
      best.q = candidate;
      best.index = i;
      best.step = step;
      best_joint = step_joint;
    }
  }

  if (!any_solution) {
    best.why =
        "unreachable: no inverse kinematics solution (the wrist centre is out of the arm's reach)";
    return best;
  }
  if (best.index < 0) {
    const int j = violation_joint;
    best.why = "joint limits: every solution has a joint outside its range (closest: " +
               configuration_name(violation_solution) + " with joint " + std::to_string(j + 1) +
               " at " + number(wrap_angle(solutions[violation_solution][j]) * kRadToDeg) +
               " deg, range " + number(robot.lower[j] * kRadToDeg) + ".." +
               number(robot.upper[j] * kRadToDeg) + " deg)";
    return best;
  }
  if (best.step > max_step_rad) {
    best.why = "step: the nearest solution inside the limits (" + configuration_name(best.index) +
               ") moves joint " + std::to_string(best_joint + 1) + " by " +
               number(best.step * kRadToDeg) +
               " deg, more than max_step_deg = " + number(max_step_rad * kRadToDeg);
    return best;
  }
  best.ok = true;
  return best;
}


}  // namespace solepath::kinematics::detail
