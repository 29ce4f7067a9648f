// The cell as the collision check sees it (docs/safety.md, "Collisions"): the table, the
// obstacles of cell.obstacles and the sole, in the robot base frame, from the job and the chain.
#pragma once

#include "solepath/geometry/types.hpp"
#include "solepath/io/programs.hpp"
#include "solepath/kinematics/robot.hpp"
#include "solepath/kinematics/stages.hpp"
#include "solepath/pipeline/config.hpp"

#include <optional>

namespace solepath::pipeline {

/// The sole enters the check as a copy of at most this many triangles (geometry::decimate_mesh),
/// its simplification error counted against every distance to it.
inline constexpr std::size_t kSoleCollisionTriangles = 20000;

/// The height of the table's top in the base frame: the one place the check reads it from.
/// cell.table_z_mm, or with auto the sole's lowest point in the base (`sole_bottom_z_mm`).
double table_top_z_mm(const JobConfig& config, double sole_bottom_z_mm);

/// The gate's collision setup, or none when the robot has no collision model (a user's robot file
/// without `collision`). `sole`: the mesh in its mesh frame (null: no sole object);
/// `T_mesh_sole`: the sole frame in it, which cell.T_base_part places in the base.
/// Throws ConfigError (cell.home_joints_deg outside the limits, an obstacle's pose) and
/// io::FileError (an obstacle's mesh file).
std::optional<io::CollisionSetup> collision_setup(const JobConfig& config,
                                                  const kinematics::Robot& robot,
                                                  const kinematics::Cell& cell,
                                                  const geometry::TriMesh* sole,
                                                  const Eigen::Isometry3d& T_mesh_sole);

/// The table box (centre pose and size) for a sole whose part-frame footprint spans
/// [footprint_min, footprint_max] in x and y: cell.table_size_mm or the footprint plus 150 mm each
/// side, 40 mm thick, top at top_z_mm, turned with the part about the vertical, its side facing
/// the robot cut back so it stays `keep_out_mm` from the base's axis. False when nothing is left.
bool table_box(const Eigen::Isometry3d& T_base_part, const Eigen::Vector2d& footprint_min,
               const Eigen::Vector2d& footprint_max, const std::vector<double>& table_size_mm,
               double top_z_mm, double keep_out_mm, Eigen::Isometry3d& T_base_table,
               Eigen::Vector3d& size_mm);

}  // namespace solepath::pipeline
