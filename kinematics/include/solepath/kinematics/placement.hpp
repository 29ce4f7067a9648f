// Placing the part in the cell (cell.part_pose: auto): where on the table in front of the robot,
// and turned how far about the vertical, the sole leaves the arm the largest margin to its joint
// limits and singularities along one continuous branch. Units: mm, rad.
#pragma once

#include "solepath/kinematics/stages.hpp"

#include <Eigen/Geometry>

#include <vector>

namespace solepath::kinematics {

struct PlacementOptions {
  double table_z_mm = 0;          ///< height of the table top in the robot base frame
  double azimuth_range_deg = 90;  ///< the part's centre within +-this of the base x axis (front)
  void validate() const;
};

template <typename Self, typename Visitor>
  requires std::same_as<std::remove_const_t<Self>, PlacementOptions>
void visit_fields(Self& o, Visitor& v) {
  v.number({"table_z_mm", "mm", "auto placement: height of the table top (the sole's lowest point) in the base frame"}, o.table_z_mm, options::kFinite);
  v.number({"azimuth_range_deg", "deg", "auto placement: the sole's centre within this of the base x axis"}, o.azimuth_range_deg, options::Range{0, 180});
}

struct Placement {
  Eigen::Isometry3d T_base_part = Eigen::Isometry3d::Identity();
  double clearance = 0;     ///< JointPath::min_clearance at this placement (0..1)
  int evaluated = 0;        ///< candidate placements looked at
  JointPath path;           ///< solve_ik at this placement
};

/// Searches T_base_part = (x, y, z) * Rz(theta): the part frame's z axis up (the tool points down
/// onto the sole), its lowest point (part_bottom_z_mm, in the part frame) on the table, the centre
/// of the path's points at radius r and azimuth alpha from axis 1 within azimuth_range_deg of the
/// base x axis, r up to the arm's reach. A grid over (r, alpha, theta) scored on a subset of the
/// poses (the worst over the poses of the best clearance a configuration reaches with some spin
/// sample) is refined by compass search from its best cells; the refined candidates are solved
/// with solve_ik and the one with the largest JointPath::min_clearance is kept.
/// `cell` gives the tool (T_flange_tcp); its T_base_part is ignored. `axes`: the axis choices
/// solve_ik may take per pose (the scoring uses the poses themselves).
/// Throws std::runtime_error when no candidate serves every pose.
Placement place_part(const std::vector<Eigen::Isometry3d>& T_part_tcp, double part_bottom_z_mm,
                     const Robot& robot, const Cell& cell, const IkOptions& ik_options,
                     Spin spin, const PlacementOptions& options,
                     const std::vector<std::vector<AxisChoice>>& axes = {});

}  // namespace solepath::kinematics
