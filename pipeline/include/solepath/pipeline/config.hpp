// The job configuration: one options struct per stage plus robot, cell and tool, read from a
// YAML or JSON job file and --set overrides. Strict: an unknown key or a wrong type is an error
// that names the key. Every option has a default (DESIGN.md).
#pragma once

#include "solepath/geometry/stages.hpp"
#include "solepath/io/mesh_import.hpp"
#include "solepath/io/programs.hpp"
#include "solepath/kinematics/placement.hpp"
#include "solepath/kinematics/stages.hpp"

#include <concepts>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace solepath::pipeline {

/// Invalid configuration content (exit code 2). The message names the key.
class ConfigError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// One fixed obstacle of the cell (cell.obstacles): a box, a cylinder or a mesh at a pose in the
/// robot base frame (a box's and a cylinder's pose is its centre, the cylinder along its z).
struct Obstacle {
  std::vector<double> box;       ///< [sx, sy, sz] mm, or empty
  std::vector<double> cylinder;  ///< [radius, height] mm, or empty
  std::string mesh;              ///< a mesh file in mm (its own coordinates), or empty
  std::vector<double> pose{0, 0, 0, 0, 0, 0};  ///< [x, y, z, A, B, C] mm, deg (Z-Y'-X'')
};

template <typename Self, typename Visitor>
  requires std::same_as<std::remove_const_t<Self>, Obstacle>
void visit_fields(Self& o, Visitor& v) {
  v.numbers({"box", "mm", "a box's edges [sx, sy, sz], centred on its pose"}, o.box, options::ListShape{3, true}, options::kPositive);
  v.numbers({"cylinder", "mm", "a cylinder's [radius, height], centred on its pose, along its z"}, o.cylinder, options::ListShape{2, true}, options::kPositive);
  v.text({"mesh", "", "a mesh file (mm) placed at the pose"}, o.mesh);
  v.numbers({"pose", "mm, deg", "where it stands in the robot base as [x, y, z, A, B, C]"}, o.pose, options::ListShape{6}, options::kFinite);
}

struct CellConfig {
  /// The sole (part) frame in the robot base as [x, y, z, A, B, C] (mm, deg, Z-Y'-X''); empty =
  /// auto (ik places the sole, cell.placement).
  std::vector<double> part_pose;
  /// Where part_pose: auto searches (cell.table_z_mm, cell.azimuth_range_deg).
  kinematics::PlacementOptions placement;
  /// The box every TCP position must stay in, base frame, [xmin, ymin, zmin, xmax, ymax, zmax]
  /// in mm; empty = no workspace limit. Checked before export (docs/safety.md).
  std::vector<double> workspace_mm;
  // ---- calibrated frames (docs/calibration.md, `solepath calibrate`)
  /// T_base_mesh: where the mesh's own coordinates lie in the base, [x, y, z, A, B, C]; then
  /// T_base_sole = T_base_mesh * T_mesh_sole. Empty = not set; exclusive with part_pose.
  std::vector<double> mesh_pose;
  /// T_base_scanner: a scan's mesh pose (its points are in the scanner's frame); used for scans
  /// only, for a mesh file mesh_pose is. Empty = not set.
  std::vector<double> scanner_pose;
  // ---- end of calibrated frames
  // ---- the whole-arm collision check before export (docs/safety.md, "Collisions") ----
  /// The table's [x, y] size, mm; empty = auto: the sole's footprint plus 150 mm each side.
  std::vector<double> table_size_mm;
  /// Fixed obstacles in the base frame.
  std::vector<Obstacle> obstacles;
  /// The arm's home (robot joints, deg), where the program's first joint move starts; empty =
  /// the robot preset's home_deg.
  std::vector<double> home_joints_deg;
  /// Every pair of the arm, the tool and the cell stays at least this far apart.
  double clearance_mm = 5;
  void validate() const;
};

template <typename Self, typename Visitor>
  requires std::same_as<std::remove_const_t<Self>, CellConfig>
void visit_fields(Self& o, Visitor& v) {
  v.numbers({"part_pose", "mm, deg", "the sole frame in the robot base as [x, y, z, A, B, C] (Z-Y'-X''), or auto: ik places it on the table in front of the robot with the largest margin (unless mesh_pose, or for a scan scanner_pose, is set)"}, o.part_pose, options::ListShape{6, true, "auto"}, options::kFinite);
  visit_fields(o.placement, v);
  v.numbers({"workspace_mm", "mm", "the box every TCP position must stay in, base frame, [xmin, ymin, zmin, xmax, ymax, zmax]; empty = none"}, o.workspace_mm, options::ListShape{6, true}, options::kFinite);
  v.numbers({"mesh_pose", "mm, deg", "where the mesh's own coordinates lie in the robot base, [x, y, z, A, B, C] (`solepath calibrate part`); the sole frame is then this times the frame orient finds; only one of part_pose and mesh_pose; empty = not set"}, o.mesh_pose, options::ListShape{6, true}, options::kFinite);
  v.numbers({"scanner_pose", "mm, deg", "the scanner's frame in the robot base (`solepath calibrate scanner`): a scan's mesh pose, used for scans in place of mesh_pose; empty = not set"}, o.scanner_pose, options::ListShape{6, true}, options::kFinite);
  v.numbers({"table_size_mm", "mm", "the table's [x, y] (a 40 mm box, top at table_z_mm, centred under the sole, turned with it), or auto: the sole's footprint plus 150 mm each side, kept out of the robot's base"}, o.table_size_mm, options::ListShape{2, true, "auto"}, options::kPositive);
  v.records({"obstacles", "", "fixed obstacles in the base frame: a list of {box: [sx, sy, sz]} or {cylinder: [radius, height]} or {mesh: FILE}, each with pose: [x, y, z, A, B, C] (its centre)"}, o.obstacles);
  v.numbers({"home_joints_deg", "deg", "the arm's home (robot joints), where the program's first joint move starts; empty = the robot preset's home_deg"}, o.home_joints_deg, options::ListShape{6, true}, options::kFinite);
  v.number({"clearance_mm", "mm", "every pair of links, tool, table, obstacles and sole stays this far apart at every pose and along every move"}, o.clearance_mm, options::kNonNegative);
}

/// The tool (glue gun, docs/tools.md): a preset or tool file gives every value, any other key
/// set in the job overrides that value. The defaults below are paper_gun's, the default tool of
/// paper2014 (straight_gun_150 is every other robot's).
struct ToolConfig {
  /// A tool preset name (solepath tools) or a tool YAML file. Not set in the job (or empty): the
  /// robot's default, paper_gun on paper2014 and straight_gun_150 on every other robot. The
  /// effective config holds the preset actually used.
  std::string preset = "paper_gun";
  std::vector<double> tcp{0, 0, 0, 0, 0, 0};  ///< flange -> TCP as [x, y, z, A, B, C]
  double standoff_mm = 0;                     ///< TCP this far out along the surface normal
  /// The one-cylinder shorthand for the body's first cylinder, on the tool axis behind the
  /// nozzle, checked against the sole mesh before export (docs/safety.md); radius 0 = none.
  double body_radius_mm = 15;
  double body_length_mm = 150;
  double nozzle_length_mm = 10;
  /// The body's further cylinders in the TCP frame, 7 numbers each (from x, y, z, to x, y, z,
  /// radius; geometry::gun_body).
  std::vector<double> extra_cylinders;
  double mass_kg = 1;                             ///< the gun's mass, for the programs' payload
  std::vector<double> com_mm{0, 0, -97.5};        ///< its centre of mass in the flange frame
  /// The whole body in the TCP frame: the one accessor every collision check uses.
  std::vector<geometry::GunCylinder> body() const;
  void validate() const;
};

template <typename Self, typename Visitor>
  requires std::same_as<std::remove_const_t<Self>, ToolConfig>
void visit_fields(Self& o, Visitor& v) {
  using options::kNonNegative;
  v.text({"preset", "", "tool preset name (solepath tools) or tool YAML file the other tool keys start from (run --tool overrides); not set or empty: paper_gun on paper2014, straight_gun_150 on every other robot"}, o.preset);
  v.numbers({"tcp", "mm, deg", "flange to TCP as [x, y, z, A, B, C]; the paper robot's d7 already reaches the gun tip; a zero TCP on any robot but paper2014 must be set explicitly"}, o.tcp, options::ListShape{6}, options::kFinite);
  v.number({"standoff_mm", "mm", "TCP distance out along the surface normal"}, o.standoff_mm, kNonNegative);
  v.number({"body_radius_mm", "mm", "the gun's first body cylinder (the one-cylinder shorthand, on the tool axis), checked against the sole before export (frames.clear_body_mm leans away from it); 0 = none"}, o.body_radius_mm, kNonNegative);
  v.number({"body_length_mm", "mm", "the first cylinder's length"}, o.body_length_mm, kNonNegative);
  v.number({"nozzle_length_mm", "mm", "the nozzle in front of the body (TCP to the first cylinder's front face); it touches the sole by design and is not checked"}, o.nozzle_length_mm, kNonNegative);
  v.numbers({"extra_cylinders", "mm", "the body's further cylinders in the TCP frame, 7 numbers each: from x, y, z, to x, y, z, radius (export's safety gate checks them)"}, o.extra_cylinders, options::ListShape{0, true}, options::kFinite);
  v.number({"mass_kg", "kg", "the gun's mass, set as the payload by every program"}, o.mass_kg, kNonNegative);
  v.numbers({"com_mm", "mm", "the gun's centre of mass in the flange frame [x, y, z]"}, o.com_mm, options::ListShape{3}, options::kFinite);
}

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
  /// The checks before export: derived fields (tool.body_*, export.joint_margin_deg,
  /// export.wrist_margin_deg, ik.max_step_deg) and the box of cell.workspace_mm, filled by load_job.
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

/// `text` as a single-quoted YAML scalar, for an override built from a command-line value
/// ("tool.preset=" + yaml_quoted(name)): read back, it is the same string whatever it holds.
std::string yaml_quoted(const std::string& text);

/// Every option with its value, nested like the job file, as pretty-printed JSON.
std::string effective_config_json(const JobConfig& config);

/// One option as `solepath help config` lists it.
struct OptionRow {
  std::string key;            ///< dotted: "extract_rim.inset_mm"
  std::string unit;           ///< "mm", "" for none
  std::string default_value;  ///< as JSON: 5, "outline", [0, 0, 0, 0, 0, 0]
  std::string values;         ///< "from 0 to 1000", "outline, section or boundary", ...
  std::string help;
};

/// Every option of the job (of one section when `section` is given), in job-file order, from
/// the field tables with the defaults of a JobConfig{}. Throws ConfigError for an unknown section.
std::vector<OptionRow> option_rows(const std::string& section = {});
/// Two options of one section of which only one may be set (the other is 0 in the effective
/// config): resample.spacing_mm / points, trajectory.speed_mm_s / sample_time_s; and the lists
/// cell.part_pose / mesh_pose (the other is empty: part_pose's "auto" then means not set).
struct ExclusivePair {
  std::string section, a, b;
};
std::vector<ExclusivePair> exclusive_pairs();

/// The options another section's values are copied into `section`'s derived fields from
/// (frames: tool.standoff_mm, tool.body_radius_mm, ...), as dotted keys.
std::vector<std::string> derived_sources(const std::string& section);
/// The rows as one line each ("section.key  unit  default  values  help").
std::string options_help(const std::string& section = {});
/// The rows of one section as the Markdown table of docs/stages/ and docs/configuration.md.
std::string options_markdown(const std::string& section);

/// Pose [x, y, z, A, B, C] (mm, deg, Z-Y'-X'') to a transform; `key` names it in errors.
Eigen::Isometry3d pose_from_xyzabc(const std::vector<double>& pose, const std::string& key);

}  // namespace solepath::pipeline
