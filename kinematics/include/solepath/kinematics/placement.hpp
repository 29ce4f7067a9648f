// Placing the part in the cell (cell.part_pose: auto): where on the table in front of the robot,
// at which table height (cell.table_z_mm: auto) and turned how far about the vertical, the sole
// leaves the arm the largest margin to its joint limits and singularities along one continuous
// branch. Units: mm, rad.
#pragma once

#include "solepath/kinematics/stages.hpp"

#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <vector>

namespace solepath::kinematics {

struct PlacementOptions {
  /// Height of the table top in the robot base frame; nullopt (auto) searches it within
  /// auto_table_z_range_mm.
  std::optional<double> table_z_mm;
  double azimuth_range_deg = 90;  ///< the part's centre within +-this of the base x axis (front)
  void validate() const;
};

template <typename Self, typename Visitor>
  requires std::same_as<std::remove_const_t<Self>, PlacementOptions>
void visit_fields(Self& o, Visitor& v) {
  v.number_or_word({"table_z_mm", "mm", "auto placement: height of the table top (the sole's lowest point) in the base frame, or auto: searched where the arm's wrist works best (docs/stages/ik.md)"}, o.table_z_mm, options::NumberOrWord{"auto"}, options::kFinite);
  v.number({"azimuth_range_deg", "deg", "auto placement: the sole's centre within this of the base x axis"}, o.azimuth_range_deg, options::Range{0, 180});
}

struct Placement {
  Eigen::Isometry3d T_base_part = Eigen::Isometry3d::Identity();
  double table_z_mm = 0;    ///< the table height used (chosen when auto)
  /// The table heights searched: [low, high], both the fixed height when it is given.
  std::array<double, 2> table_z_range_mm{};
  double clearance = 0;     ///< JointPath::min_clearance at this placement (0..1)
  int evaluated = 0;        ///< candidate placements scored (cheaply, see place_part)
  int solved = 0;           ///< candidate placements solved in full by solve_ik
  JointPath path;           ///< solve_ik at this placement
};

/// The table heights cell.table_z_mm: auto searches, [low, high] in the base frame: those that
/// put the wrist (OPW: the wrist centre, c4 above the flange; UR: the wrist-1 joint, d5 + d6
/// above it) with the tool pointing down on the rim within half the arm's length (OPW:
/// c2 + hypot(a2, c3); UR: |a2| + |a3|) of the shoulder's height (OPW c1, UR d1). There the arm
/// keeps at least sqrt(3)/2 of its horizontal reach. `rim_height_mm`: the rim's mean height
/// above the part's lowest point; the tool's length is its TCP's offset along the TCP z axis.
std::array<double, 2> auto_table_z_range_mm(const Robot& robot, const Cell& cell,
                                            double rim_height_mm);

/// Searches T_base_part = (x, y, z) * Rz(theta): the part frame's z axis up (the tool points down
/// onto the sole), its lowest point (part_bottom_z_mm, in the part frame) on the table at height
/// h (options.table_z_mm, or searched within auto_table_z_range_mm), the centre of the path's
/// points at radius r and azimuth alpha from axis 1 within azimuth_range_deg of the base x axis,
/// r up to the arm's reach. A grid over (h, r, alpha, theta) is scored by the candidate margin
/// (on a subset of the poses, the worst over the poses of the best clearance a configuration
/// reaches with some spin sample; continuity between poses is not checked) and refined by
/// compass search from its best cells, scored on every pose; the refined candidates are solved
/// with solve_ik and the one with the largest JointPath::min_clearance is kept. Candidates that
/// cannot beat the ones kept so far are dropped as soon as some pose shows it (the margin is a
/// minimum over the poses), which leaves the choice as the exhaustive search makes it.
/// `cell` gives the tool (T_flange_tcp); its T_base_part is ignored. `axes`: the axis choices
/// solve_ik may take per pose (the candidate margin uses the poses themselves).
/// Throws std::runtime_error when no candidate serves every pose.
Placement place_part(const std::vector<Eigen::Isometry3d>& T_part_tcp, double part_bottom_z_mm,
                     const Robot& robot, const Cell& cell, const IkOptions& ik_options,
                     Spin spin, const PlacementOptions& options,
                     const std::vector<std::vector<AxisChoice>>& axes = {});

/// The placement search as it was before candidates were dropped early (every candidate scored
/// on every one of its poses and spin samples), at a fixed table height: the baseline that
/// bench/bench_kinematics.cpp times place_part against. Throws std::invalid_argument when
/// options.table_z_mm is auto.
Placement place_part_exhaustive(const std::vector<Eigen::Isometry3d>& T_part_tcp,
                                double part_bottom_z_mm, const Robot& robot, const Cell& cell,
                                const IkOptions& ik_options, Spin spin,
                                const PlacementOptions& options,
                                const std::vector<std::vector<AxisChoice>>& axes = {});

}  // namespace solepath::kinematics
