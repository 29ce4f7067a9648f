// Robot model: a six-axis arm of one of two kinematic classes, plus limits.
// - opw: ortho-parallel basis and spherical wrist (Brandstoetter, Angerer, Hofbaur 2014);
// - ur: the Universal Robots arm (offset wrist, standard Denavit-Hartenberg parameters as UR
//   publishes them), with its own closed form (kinematics/src/ur.cpp).
// Units: mm, rad, s. Joint values are in the manufacturer's convention; the model (OPW or DH)
// uses model_joint = robot_joint * sign - offset.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "solepath/kinematics/collision.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace solepath::kinematics {

using Joints = std::array<double, 6>;  ///< robot joint values, rad

/// OPW lengths in mm (a1 shoulder offset, a2 elbow offset, b lateral offset, c1 shoulder height,
/// c2 upper arm, c3 forearm, c4 wrist centre to flange).
struct OpwParameters {
  double a1 = 0, a2 = 0, b = 0, c1 = 0, c2 = 0, c3 = 0, c4 = 0;
};

/// Universal Robots' Denavit-Hartenberg lengths in mm (UR's "a" and "d" columns; the twists are
/// fixed: alpha = 90, 0, 0, 90, -90, 0 deg). d1 shoulder height, a2 upper arm and a3 forearm
/// (negative in UR's tables), d4 shoulder offset, d5 and d6 the wrist links.
struct UrParameters {
  double d1 = 0, a2 = 0, a3 = 0, d4 = 0, d5 = 0, d6 = 0;
};

/// Which closed form the arm has (robot files: `class: opw | ur`).
enum class KinematicClass { opw, ur };
const char* to_string(KinematicClass kinematic_class) noexcept;

/// Mass properties of one link, for the rigid_body plant of `simulate` (kinematics/src/dynamics.cpp).
/// Link i is the body that joint i moves; its frame is the OPW model's frame after joint i (at the
/// model's zero pose every link frame is parallel to the base frame): link 1 at the base origin,
/// link 2 at axis 2 (a1, 0, c1 in link 1), link 3 at axis 3 (c2 along link 2's z), links 4 and 5
/// at the wrist centre, link 6 at the flange (it carries the tool). See docs/stages/simulate.md.
struct LinkInertia {
  double mass_kg = 0;
  Eigen::Vector3d com_mm = Eigen::Vector3d::Zero();          ///< centre of mass, link frame
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();   ///< about the centre of mass
  double armature_kg_m2 = 0;   ///< motor rotor inertia reflected through the gearbox (joint i)
};

struct Robot {
  std::string name;
  std::string vendor;          ///< "kuka", "abb", "fanuc", "staubli", or "" (none)
  bool verified = false;       ///< parameters checked against the real robot
  std::string notes;
  KinematicClass kinematic_class = KinematicClass::opw;
  OpwParameters opw;           ///< used when kinematic_class is opw
  UrParameters ur;             ///< used when kinematic_class is ur
  Joints offsets{};            ///< rad
  std::array<int, 6> signs{1, 1, 1, 1, 1, 1};
  Joints lower{};              ///< joint limits, rad
  Joints upper{};
  Joints max_speed{};          ///< rad/s
  Joints max_accel{};          ///< rad/s^2
  /// Empty (no mass data: the rigid_body plant is unavailable) or 6, for joints 1..6.
  std::vector<LinkInertia> links;
  /// Empty (no collision model: the whole-arm check is unavailable) or 6 lists, for links 1..6:
  /// capsules in each link's frame (link_frames), sized from the vendor's dimension drawing.
  std::vector<std::vector<Capsule>> collision;
  /// The arm's home (robot joints, rad): where every program's first joint move starts from.
  std::optional<Joints> home;
  /// Throws std::invalid_argument naming the field when the model is inconsistent
  /// (lower >= upper, non-positive speed, sign not +-1, ...).
  void validate() const;
};

/// Flange pose in the base frame for robot joints q (either kinematic class).
Eigen::Isometry3d forward_kinematics(const Robot& robot, const Joints& q) noexcept;

/// The frame of each link (the body joint i moves) in the base frame for robot joints q; the
/// last is the flange (forward_kinematics). OPW arms: the frames of LinkInertia (at the model's
/// zero pose all parallel to the base; link 1 at the base origin, link 2 on axis 2, link 3 on
/// axis 3, links 4 and 5 at the wrist centre, link 6 at the flange). UR arms: Denavit-Hartenberg
/// frames 1..6 as Universal Robots defines them (frame i after joint i).
std::array<Eigen::Isometry3d, 6> link_frames(const Robot& robot, const Joints& q) noexcept;

/// All 8 analytic solutions for a flange pose, in robot joints, in the fixed order
/// shoulder (front, back) x elbow (up, down) x wrist (no flip, flip):
/// index = 4 * shoulder + 2 * elbow + wrist. An unreachable solution is all NaN.
/// Angles are wrapped to (-pi, pi]; limits are not applied here. At the wrist singularity
/// (model q5 = 0 or pi) joints 4 and 6 turn about one axis; the split puts the rotation into q6
/// as far as the pose determines it (a branch follower keeps q4 continuous instead).
std::array<Joints, 8> inverse_kinematics(const Robot& robot,
                                         const Eigen::Isometry3d& T_base_flange) noexcept;

/// OPW model joints (model = robot * sign - offset), rad, not wrapped.
Joints to_model_joints(const Robot& robot, const Joints& q) noexcept;
/// Robot joints from OPW model joints (robot = (model + offset) * sign), rad, not wrapped.
Joints from_model_joints(const Robot& robot, const Joints& q_model) noexcept;

/// The configuration (index into the order of inverse_kinematics) that robot joints q are in:
/// - shoulder front when the wrist centre lies in front of axis 1 (on the side of the shoulder
///   offset a1), back when the arm reaches over behind it;
/// - elbow up when axis 3 lies above the line from axis 2 to the wrist centre, for a wrist centre
///   beyond axis 2 in the reach direction (the usual case). Precisely: with the model's elbow angle
///   gamma = q3 + atan2(a2, c3), up is sin(gamma) >= 0 in front and sin(gamma) <= 0 behind;
/// - wrist no flip when the model's q5 is in [0, pi].
/// For UR arms (no spherical wrist) the same words with UR's geometry: front when the wrist
/// (the origin of DH frame 5) lies on the side of axis 1 the arm reaches to at q2 = 0 (UR's
/// negative a2), up with the elbow above the line from the shoulder to wrist 1 (in front:
/// model q3 >= 0, mirrored behind), no flip for model q5 in [0, pi]; see docs/stages/ik.md.
int configuration_index(const Robot& robot, const Joints& q) noexcept;
/// "front/up/noflip", "back/down/flip", ... for an index 0..7; "none" for anything else.
std::string configuration_name(int index);

/// Angle wrapped to (-pi, pi].
double wrap_angle(double angle) noexcept;

/// Distances of robot joints q from the arm's singularities, rad, each in [0, pi/2]:
/// wrist = min(|q5|, pi - |q5|) of the model (axes 4 and 6 aligned at 0);
/// elbow = the elbow angle's distance from the stretched or folded arm (OPW: gamma =
/// q3 + atan2(a2, c3); UR: q3 of the model).
struct SingularityDistance {
  double wrist = 0;
  double elbow = 0;
};
SingularityDistance singularity_distance(const Robot& robot, const Joints& q) noexcept;

}  // namespace solepath::kinematics
