// The whole arm against the cell and against itself (docs/safety.md, "Collisions"): the links'
// capsules (Robot::collision), the tool's solids and the cell's fixed objects (table, obstacles,
// the sole), distances by CollisionScene (FCL). Units mm, rad; base frame.
#pragma once

#include "solepath/kinematics/collision.hpp"
#include "solepath/kinematics/robot.hpp"

#include <Eigen/Geometry>

#include <limits>
#include <string>
#include <vector>

namespace solepath::kinematics {

/// A fixed object of the cell.
struct CellObject {
  std::string name;  ///< as report.json names it: "table", "cell.obstacles[0]", "sole"
  Solid solid;
  Eigen::Isometry3d T_base_object = Eigen::Isometry3d::Identity();
  /// How much nearer than the model the real object may be (the sole's simplification error):
  /// every distance to it counts this much shorter, so the check stays conservative.
  double allowance_mm = 0;
  /// The sole: the nozzle touches it by design (ArmCollisionOptions::nozzle_length_mm).
  bool is_sole = false;
};

/// One solid of the tool, in the TCP frame (z out of the nozzle, into the surface).
struct ToolSolid {
  Solid solid;
  Eigen::Isometry3d T_tcp_solid = Eigen::Isometry3d::Identity();
};

struct ArmCollisionOptions {
  /// Every pair stays at least this far apart (the models are approximations).
  double clearance_mm = 5;
  /// Against the sole only, the region within this of the TCP along the tool axis is exempt:
  /// the capsules of link 6 (and of link 5 when the tool lies on the flange's axis) are cut where
  /// they come nearer than that (for a robot whose last link is the gun, paper2014, the same
  /// length of link 6; for a TCP at the flange, the flange and the wrist's neck).
  double nozzle_length_mm = 0;
  /// The tool's solids against the sole; off when another model checks that pair (the pipeline's
  /// gate leaves it to the Embree cage of geometry/tool_body.hpp).
  bool tool_against_sole = true;
};

/// The nearest approach of one pair over everything checked.
struct PairClearance {
  std::string a, b;  ///< "link1".."link6", "tool"; "table", "cell.obstacles[N]", "sole", or a link
  double min_distance_mm = std::numeric_limits<double>::infinity();  ///< after the allowance
  Joints q{};        ///< the joints where it was nearest
  std::string where; ///< the pose's label given to check()
};

/// A pair found nearer than the clearance at one pose.
struct Contact {
  int pair = -1;           ///< index into ArmCollisionChecker::pairs()
  double distance_mm = 0;  ///< after the allowance (0 when they touch or overlap)
};

/// The pairs checked: each link (1..6) and the tool against every cell object (the tool against
/// the sole unless tool_against_sole is off); the arm against itself where non-adjacent bodies
/// can meet: links 1 and 2 against links 4, 5, 6 and the tool, link 1 against link 3, link 3
/// against the tool. The wrist's bodies (links 4 to 6, the tool) overlap at the wrist centre by
/// construction and are not checked against each other.
class ArmCollisionChecker {
 public:
  /// Throws std::invalid_argument when the robot has no collision model or a solid is invalid.
  ArmCollisionChecker(const Robot& robot, const Eigen::Isometry3d& T_flange_tcp,
                      const std::vector<ToolSolid>& tool, const std::vector<CellObject>& cell,
                      const ArmCollisionOptions& options);
  ~ArmCollisionChecker();
  ArmCollisionChecker(ArmCollisionChecker&&) noexcept;

  /// The distances at robot joints q: updates each pair's nearest approach; returns the pairs
  /// nearer than the clearance. `where` labels the pose in pairs().
  std::vector<Contact> check(const Joints& q, const std::string& where);
  /// The joint move from a to b (straight in joint space) at samples no joint moves more than
  /// max_step_rad between, b included and a not; the contacts of every sample, in order.
  std::vector<Contact> check_motion(const Joints& a, const Joints& b, double max_step_rad,
                                    const std::string& where);
  /// The smallest distance of any pair at q minus the clearance, mm (negative: too near), without
  /// touching pairs(): the predicate and cost a placement search can call.
  double margin_mm(const Joints& q);

  /// Moves cell object `index` (in the order given to the constructor) to a new pose: for a
  /// placement search, the sole and the table move with each candidate part pose
  /// (T_base_object = T_base_part * T_part_object). The pairs' nearest approaches are kept.
  void move_object(std::size_t index, const Eigen::Isometry3d& T_base_object);

  const std::vector<PairClearance>& pairs() const;
  int poses_checked() const;
  int distance_queries() const;  ///< exact distances computed (the rest were bounded cheaply)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace solepath::kinematics
