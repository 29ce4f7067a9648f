// The job configuration: one options struct per stage plus robot, cell and tool, read from a
// YAML or JSON job file and --set overrides. Strict: an unknown key or a wrong type is an error
// that names the key. Every option has a default (DESIGN.md).
#pragma once

#include "solepath/geometry/stages.hpp"
#include "solepath/io/mesh_import.hpp"
#include "solepath/io/programs.hpp"
#include "solepath/kinematics/placement.hpp"
#include "solepath/kinematics/stages.hpp"

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace solepath::pipeline {

/// Invalid configuration content (exit code 2). The message names the key.
class ConfigError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct CellConfig {
  /// "auto", or the sole (part) frame in the robot base as [x, y, z, A, B, C] (mm, deg, Z-Y'-X'').
  std::string part_pose_mode = "auto";
  std::vector<double> part_pose;
  /// Where part_pose: auto searches (cell.table_z_mm, cell.azimuth_range_deg).
  kinematics::PlacementOptions placement;
  /// The box every TCP position must stay in, base frame, [xmin, ymin, zmin, xmax, ymax, zmax]
  /// in mm; empty = no workspace limit. Checked before export (docs/safety.md).
  std::vector<double> workspace_mm;
};

struct ToolConfig {
  std::vector<double> tcp{0, 0, 0, 0, 0, 0};  ///< flange -> TCP as [x, y, z, A, B, C]
  double standoff_mm = 0;                     ///< TCP this far out along the surface normal
  /// The gun's body, a cylinder on the tool axis behind a nozzle, checked against the sole mesh
  /// before export (docs/safety.md); radius 0 = not checked. A 30 mm gun behind a 10 mm nozzle.
  double body_radius_mm = 15;
  double body_length_mm = 150;
  double nozzle_length_mm = 10;
};

struct JobConfig {
  io::ImportOptions import;
  geometry::OrientOptions orient;
  geometry::ExtractRimOptions extract_rim;
  geometry::ResampleOptions resample;
  geometry::FramesOptions frames;
  kinematics::IkOptions ik;
  kinematics::TrajectoryOptions trajectory;
  kinematics::SimulateOptions simulate;
  io::ExportOptions export_options;  ///< config key "export"
  /// The checks before export, gathered from tool.body_*, cell.workspace_mm,
  /// export.joint_margin_deg, export.wrist_margin_deg and ik.max_step_deg by load_job.
  io::SafetyOptions safety;
  std::string robot = "paper2014";   ///< preset name or path to a robot YAML file
  CellConfig cell;
  ToolConfig tool;
};

/// Reads the job file (if any; YAML, or JSON by the .json extension), applies `overrides`
/// ("stage.key=value", the value read as YAML), checks every key and type, and runs every
/// options struct's validate(). Throws io::FileError when the job file cannot be read and
/// ConfigError for any content problem.
JobConfig load_job(const std::optional<std::string>& job_file,
                   const std::vector<std::string>& overrides);

/// Every option with its value, nested like the job file, as pretty-printed JSON.
std::string effective_config_json(const JobConfig& config);

/// Pose [x, y, z, A, B, C] (mm, deg, Z-Y'-X'') to a transform; `key` names it in errors.
Eigen::Isometry3d pose_from_xyzabc(const std::vector<double>& pose, const std::string& key);

}  // namespace solepath::pipeline
