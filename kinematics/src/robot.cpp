// Robot model checks, joint conventions and configuration names, and the public FK/IK, which
// dispatch on the kinematic class (opw.cpp, ur.cpp) and convert model joints to robot joints.
#include "solepath/kinematics/robot.hpp"

#include <limits>

#include "arm.hpp"

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace solepath::kinematics {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadToDeg = 180.0 / kPi;

// Limits beyond two turns either way are almost certainly a unit mistake (degrees given as rad).
constexpr double kMaxLimitRad = 4 * kPi;

std::string number(double value) {
  std::ostringstream out;
  out << std::setprecision(12) << value;
  return out.str();
}

std::string indexed(std::string_view key, int i) {
  return std::string(key) + "[" + std::to_string(i) + "]";
}

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

}  // namespace

void Robot::validate() const {
  require(!name.empty(), "name is empty: a robot needs a name");
  require(vendor.empty() || vendor == "kuka" || vendor == "abb" || vendor == "fanuc" ||
              vendor == "staubli" || vendor == "ur" || vendor == "universal_robots",
          "vendor = '" + vendor + "': must be kuka, abb, fanuc, staubli, ur or empty");

  if (kinematic_class == KinematicClass::opw) {
    const std::pair<const char*, double> lengths[] = {
        {"a1", opw.a1}, {"a2", opw.a2}, {"b", opw.b},  {"c1", opw.c1},
        {"c2", opw.c2}, {"c3", opw.c3}, {"c4", opw.c4}};
    for (const auto& [key, value] : lengths) {
      require(std::isfinite(value),
              std::string("opw.") + key + " = " + number(value) + ": must be finite");
    }
    require(opw.c2 > 0, "opw.c2 = " + number(opw.c2) + ": the upper arm length must be positive");
    require(opw.c3 > 0, "opw.c3 = " + number(opw.c3) + ": the forearm length must be positive");
    require(opw.c4 >= 0,
            "opw.c4 = " + number(opw.c4) + ": the wrist-to-flange length must not be negative");
  } else {
    const std::pair<const char*, double> lengths[] = {{"d1", ur.d1}, {"a2", ur.a2},
                                                      {"a3", ur.a3}, {"d4", ur.d4},
                                                      {"d5", ur.d5}, {"d6", ur.d6}};
    for (const auto& [key, value] : lengths) {
      require(std::isfinite(value),
              std::string("ur.") + key + " = " + number(value) + ": must be finite");
    }
    // UR's tables give both arm lengths negative; the configuration names rely on that sign.
    require(ur.a2 < 0, "ur.a2 = " + number(ur.a2) +
                           ": must be negative (Universal Robots' DH convention)");
    require(ur.a3 < 0, "ur.a3 = " + number(ur.a3) +
                           ": must be negative (Universal Robots' DH convention)");
    require(ur.d4 > 0,
            "ur.d4 = " + number(ur.d4) + ": the shoulder offset must be positive");
  }

  for (int i = 0; i < 6; ++i) {
    require(std::isfinite(offsets[i]) && std::abs(offsets[i]) <= 2 * kPi,
            indexed("offsets_deg", i) + " = " + number(offsets[i] * kRadToDeg) +
                ": must be finite and within one turn");
    require(signs[i] == 1 || signs[i] == -1,
            indexed("signs", i) + " = " + std::to_string(signs[i]) + ": must be 1 or -1");
    require(std::isfinite(lower[i]) && std::abs(lower[i]) <= kMaxLimitRad,
            indexed("lower_deg", i) + " = " + number(lower[i] * kRadToDeg) +
                ": must be finite and within two turns");
    require(std::isfinite(upper[i]) && std::abs(upper[i]) <= kMaxLimitRad,
            indexed("upper_deg", i) + " = " + number(upper[i] * kRadToDeg) +
                ": must be finite and within two turns");
    require(lower[i] < upper[i], indexed("lower_deg", i) + " = " + number(lower[i] * kRadToDeg) +
                                     ": must be below " + indexed("upper_deg", i) + " = " +
                                     number(upper[i] * kRadToDeg));
    require(std::isfinite(max_speed[i]) && max_speed[i] > 0, indexed("max_speed_deg_s", i) + " = " +
                                                                 number(max_speed[i] * kRadToDeg) +
                                                                 ": must be positive");
    require(std::isfinite(max_accel[i]) && max_accel[i] > 0,
            indexed("max_accel_deg_s2", i) + " = " + number(max_accel[i] * kRadToDeg) +
                ": must be positive");
    if (home) {
      const double h = (*home)[static_cast<std::size_t>(i)];
      require(std::isfinite(h) && h >= lower[i] && h <= upper[i],
              indexed("home_deg", i) + " = " + number(h * kRadToDeg) +
                  ": must be within the joint's limits");
    }
  }
  require(collision.empty() || collision.size() == 6,
          "collision has " + std::to_string(collision.size()) + " links, not 6");
}

double wrap_angle(double angle) noexcept {
  const double wrapped = std::remainder(angle, 2 * kPi);  // [-pi, pi]
  return wrapped <= -kPi ? wrapped + 2 * kPi : wrapped;
}

Joints to_model_joints(const Robot& robot, const Joints& q) noexcept {
  Joints m{};
  for (int i = 0; i < 6; ++i) m[i] = q[i] * robot.signs[i] - robot.offsets[i];
  return m;
}

Joints from_model_joints(const Robot& robot, const Joints& q_model) noexcept {
  Joints q{};
  // sign is +-1, so dividing by it is multiplying by it.
  for (int i = 0; i < 6; ++i) q[i] = (q_model[i] + robot.offsets[i]) * robot.signs[i];
  return q;
}

int configuration_index(const Robot& robot, const Joints& q) noexcept {
  const Joints m = to_model_joints(robot, q);
  return robot.kinematic_class == KinematicClass::ur ? detail::ur_configuration(robot.ur, m)
                                                     : detail::opw_configuration(robot.opw, m);
}

Eigen::Isometry3d forward_kinematics(const Robot& robot, const Joints& q) noexcept {
  const Joints m = to_model_joints(robot, q);
  return robot.kinematic_class == KinematicClass::ur ? detail::ur_forward(robot.ur, m)
                                                     : detail::opw_forward(robot.opw, m);
}

std::array<Eigen::Isometry3d, 6> link_frames(const Robot& robot, const Joints& q) noexcept {
  const Joints m = to_model_joints(robot, q);
  return robot.kinematic_class == KinematicClass::ur ? detail::ur_link_frames(robot.ur, m)
                                                     : detail::opw_link_frames(robot.opw, m);
}

SOLEPATH_IK_CLONES std::array<Joints, 8> inverse_kinematics(
    const Robot& robot, const Eigen::Isometry3d& T_base_flange) noexcept {
  std::array<Joints, 8> solutions;
  Joints none;
  none.fill(std::numeric_limits<double>::quiet_NaN());
  solutions.fill(none);
  const int written = robot.kinematic_class == KinematicClass::ur
                          ? detail::ur_inverse(robot.ur, T_base_flange, solutions)
                          : detail::opw_inverse(robot.opw, T_base_flange, solutions);
  if (written == 0) return solutions;
  // sign is +-1, so dividing by it is multiplying by it. NaN (no solution) stays NaN.
  auto convert = [&robot](double q, int i) { return detail::wrap_near((q + robot.offsets[i]) * robot.signs[i]); };
  // OPW solutions 2j and 2j + 1 differ only in the wrist (the flip): their arm joints once.
  const int shared = robot.kinematic_class == KinematicClass::ur ? 0 : 3;
  for (int j = 0; j < 8; j += 2) {
    Joints& s = solutions[j];
    Joints& flipped = solutions[j + 1];
    for (int i = 0; i < shared; ++i) flipped[i] = s[i] = convert(s[i], i);
    for (int i = shared; i < 6; ++i) {
      s[i] = convert(s[i], i);
      flipped[i] = convert(flipped[i], i);
    }
  }
  return solutions;
}

SingularityDistance singularity_distance(const Robot& robot, const Joints& q) noexcept {
  const double q3 = q[2] * robot.signs[2] - robot.offsets[2];
  const double q5 = std::abs(wrap_angle(q[4] * robot.signs[4] - robot.offsets[4]));
  const double gamma =
      std::abs(wrap_angle(robot.kinematic_class == KinematicClass::ur
                              ? q3
                              : q3 + std::atan2(robot.opw.a2, robot.opw.c3)));
  return {std::min(q5, kPi - q5), std::min(gamma, kPi - gamma)};
}

const char* to_string(KinematicClass kinematic_class) noexcept {
  return kinematic_class == KinematicClass::ur ? "ur" : "opw";
}

std::string configuration_name(int index) {
  if (index < 0 || index > 7) return "none";
  std::string name = (index & 4) ? "back/" : "front/";
  name += (index & 2) ? "down/" : "up/";
  name += (index & 1) ? "flip" : "noflip";
  return name;
}

}  // namespace solepath::kinematics
