// collision_setup: the table, the obstacles and the sole as solids in the base frame.
#include "cell_model.hpp"

#include "solepath/geometry/decimate.hpp"
#include "solepath/io/error.hpp"
#include "solepath/io/mesh_import.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

namespace solepath::pipeline {

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr double kTableMarginMm = 150;    // the auto table reaches this far past the footprint
constexpr double kTableThicknessMm = 40;

std::shared_ptr<kinematics::CollisionMesh> collision_mesh(const geometry::TriMesh& mesh) {
  auto out = std::make_shared<kinematics::CollisionMesh>();
  out->vertices = mesh.vertices;
  out->triangles = mesh.triangles;
  return out;
}

constexpr double kKeepOutSlackMm = 1;

/// How far from the base's axis the table must stay: the radius link 1 sweeps below the table's
/// top (plus the clearance), so the table never reaches under the robot's base.
double base_keep_out_mm(const kinematics::Robot& robot, double top_z_mm, double clearance_mm) {
  const Eigen::Isometry3d T_base_link1 = kinematics::link_frames(robot, kinematics::Joints{})[0];
  double radius = 0;
  for (const kinematics::Capsule& c : robot.collision[0]) {
    const Eigen::Vector3d a = T_base_link1 * c.a_mm, b = T_base_link1 * c.b_mm;
    if (std::min(a.z(), b.z()) - c.radius_mm >= top_z_mm + clearance_mm) continue;
    radius = std::max({radius, a.head<2>().norm() + c.radius_mm, b.head<2>().norm() + c.radius_mm});
  }
  // Cut back a little further than the clearance itself: at exactly the clearance the check,
  // which refuses "less than", would decide by rounding.
  return radius > 0 ? radius + clearance_mm + kKeepOutSlackMm : 0;
}

}  // namespace

double table_top_z_mm(const JobConfig& config, double sole_bottom_z_mm) {
  // cell.table_z_mm: auto - the sole rests on the table (auto placement puts its lowest point
  // there, at the height it chose), so the table's top is the sole's lowest point.
  return config.cell.placement.table_z_mm ? *config.cell.placement.table_z_mm : sole_bottom_z_mm;
}

bool table_box(const Eigen::Isometry3d& T_base_part, const Eigen::Vector2d& footprint_min,
               const Eigen::Vector2d& footprint_max, const std::vector<double>& table_size_mm,
               double top_z_mm, double keep_out_mm, Eigen::Isometry3d& T_base_table,
               Eigen::Vector3d& size_mm) {
  // The table's frame: the part's heading about the vertical, origin under the footprint centre.
  const Eigen::Matrix3d R = T_base_part.linear();
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  const Eigen::Matrix2d turn = Eigen::Rotation2Dd(yaw).toRotationMatrix();
  const Eigen::Vector2d centre_part = (footprint_min + footprint_max) / 2;
  const Eigen::Vector2d centre = (T_base_part * Eigen::Vector3d(centre_part.x(), centre_part.y(), 0)).head<2>();
  const Eigen::Vector2d half = table_size_mm.size() == 2
                                   ? Eigen::Vector2d(table_size_mm[0], table_size_mm[1]) / 2
                                   : Eigen::Vector2d((footprint_max - footprint_min) / 2 +
                                                     Eigen::Vector2d::Constant(kTableMarginMm));
  Eigen::Vector2d lo = -half, hi = half;
  // The base's axis in the table's frame; where the box comes nearer than keep_out_mm, cut back
  // the one side that keeps the most of it.
  const Eigen::Vector2d axis = turn.transpose() * (-centre);
  const Eigen::Vector2d gap = (lo - axis).cwiseMax(axis - hi).cwiseMax(Eigen::Vector2d::Zero());
  if (keep_out_mm > 0 && gap.norm() < keep_out_mm) {
    double best_area = -1;
    Eigen::Vector2d best_lo = lo, best_hi = hi;
    for (int k = 0; k < 2; ++k) {
      for (int side = 0; side < 2; ++side) {
        Eigen::Vector2d l = lo, h = hi;
        if (side == 0) h[k] = std::min(h[k], axis[k] - keep_out_mm);
        else l[k] = std::max(l[k], axis[k] + keep_out_mm);
        const double area = (h - l).prod();
        if ((h - l).minCoeff() > 0 && area > best_area) {
          best_area = area;
          best_lo = l;
          best_hi = h;
        }
      }
    }
    if (best_area <= 0) return false;
    lo = best_lo;
    hi = best_hi;
  }
  const Eigen::Vector2d mid = centre + turn * ((lo + hi) / 2);
  T_base_table = Eigen::Isometry3d::Identity();
  T_base_table.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_base_table.translation() = Eigen::Vector3d(mid.x(), mid.y(), top_z_mm - kTableThicknessMm / 2);
  size_mm = Eigen::Vector3d(hi.x() - lo.x(), hi.y() - lo.y(), kTableThicknessMm);
  return true;
}

std::optional<io::CollisionSetup> collision_setup(const JobConfig& config,
                                                  const kinematics::Robot& robot,
                                                  const kinematics::Cell& cell,
                                                  const geometry::TriMesh* sole,
                                                  const Eigen::Isometry3d& T_mesh_sole) {
  if (robot.collision.size() != 6) return std::nullopt;
  const CellConfig& c = config.cell;
  io::CollisionSetup setup;
  setup.clearance_mm = c.clearance_mm;
  setup.nozzle_length_mm = config.tool.nozzle_length_mm;
  setup.tool = io::tool_body_solids(config.tool.body_radius_mm, config.tool.body_length_mm,
                                    config.tool.nozzle_length_mm, cell.T_flange_tcp);
  if (c.home_joints_deg.size() == 6) {
    kinematics::Joints home;
    for (std::size_t j = 0; j < 6; ++j) {
      home[j] = c.home_joints_deg[j] * kDegToRad;
      if (!(home[j] >= robot.lower[j] && home[j] <= robot.upper[j])) {
        throw ConfigError("cell.home_joints_deg[" + std::to_string(j) + "] = " +
                          options::Checker::format(c.home_joints_deg[j]) +
                          ": outside joint " + std::to_string(j + 1) + "'s limits of robot " + robot.name);
      }
    }
    setup.home = home;
  } else {
    setup.home = robot.home;
  }

  if (sole && !sole->triangles.empty()) {
    double bottom = INFINITY;
    for (const Eigen::Vector3d& v : sole->vertices) {
      bottom = std::min(bottom, (cell.T_base_part * T_mesh_sole.inverse() * v).z());
    }
    const double top = table_top_z_mm(config, bottom);
    // The footprint in the part (sole) frame, and the sole's simplified copy.
    const Eigen::Isometry3d T_sole_mesh = T_mesh_sole.inverse();
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
    for (const Eigen::Vector3d& v : sole->vertices) {
      const Eigen::Vector2d p = (T_sole_mesh * v).head<2>();
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    Eigen::Isometry3d T_base_table;
    Eigen::Vector3d size;
    if (table_box(cell.T_base_part, lo, hi, c.table_size_mm, top,
                  base_keep_out_mm(robot, top, c.clearance_mm), T_base_table, size)) {
      setup.cell.push_back({"table", kinematics::Solid::make_box(size), T_base_table, 0, false});
    }
    const geometry::DecimatedMesh copy = geometry::decimate_mesh(*sole, kSoleCollisionTriangles);
    setup.cell.push_back({"sole", kinematics::Solid::make_mesh(collision_mesh(copy.mesh)),
                          cell.T_base_part * T_sole_mesh, copy.error_mm, true});
  }
  for (std::size_t i = 0; i < c.obstacles.size(); ++i) {
    const Obstacle& o = c.obstacles[i];
    const std::string name = "cell.obstacles[" + std::to_string(i) + "]";
    kinematics::CellObject object;
    object.name = name;
    object.T_base_object = pose_from_xyzabc(o.pose, name + ".pose");
    if (!o.box.empty()) {
      object.solid = kinematics::Solid::make_box(Eigen::Vector3d(o.box[0], o.box[1], o.box[2]));
    } else if (!o.cylinder.empty()) {
      object.solid = kinematics::Solid::make_cylinder(o.cylinder[0], o.cylinder[1]);
    } else {
      io::ImportOptions import;
      import.units = io::Units::mm;
      const io::ImportedMesh mesh = io::import_mesh(o.mesh, import);
      const geometry::DecimatedMesh copy = geometry::decimate_mesh(*mesh.mesh, kSoleCollisionTriangles);
      object.solid = kinematics::Solid::make_mesh(collision_mesh(copy.mesh));
      object.allowance_mm = copy.error_mm;
    }
    setup.cell.push_back(std::move(object));
  }
  return setup;
}

}  // namespace solepath::pipeline
