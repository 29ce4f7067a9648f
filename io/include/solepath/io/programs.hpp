// Robot program writers: KUKA KRL, ABB RAPID, URScript, Fanuc LS. Pure: they return the text
// of each file; the caller writes them (atomically).
#pragma once

#include "solepath/kinematics/arm_collision.hpp"
#include "solepath/kinematics/robot.hpp"
#include "solepath/kinematics/stages.hpp"
#include "solepath/options/fields.hpp"

#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

#include "solepath/geometry/tool_body.hpp"

namespace solepath::io {

/// The gun's flow as an analog output that follows the TCP speed (docs/programs.md): on each
/// move value = max(min, at_target x speed / target speed). at_target 0 = none; a slowdown
/// below the target speed is then a warning in the report.
struct FlowOutput {
  int index = 0;           ///< the analog output
  double at_target = 0;    ///< its value at the target speed (the controller's units); 0 = none
  double min = 0;          ///< the floor
  bool enabled() const noexcept { return at_target != 0; }
  void validate() const;
};

template <typename Self, typename Visitor>
  requires std::same_as<std::remove_const_t<Self>, FlowOutput>
void visit_fields(Self& o, Visitor& v) {
  v.integer({"index", "", "analog output of the gun's flow: KRL $ANOUT[1..32], RAPID signal ao<n>, URScript standard analog out 0..1, Fanuc AO[1..32767]"}, o.index, options::Range{0, 32767});
  v.number({"at_target", "", "the output's value at the target speed, in the controller's units (KRL: fraction of full scale up to 1, URScript: 0..1); 0 = no flow output, a slowdown is then a warning"}, o.at_target, options::kNonNegative);
  v.number({"min", "", "the output's floor, from 0 to at_target: no move's value is below it"}, o.min, options::kNonNegative);
}

struct ExportOptions {
  std::vector<std::string> formats;   ///< "krl", "rapid", "urscript", "fanuc"; empty = by vendor
  std::string name;                   ///< program name; empty = from the mesh file name
  int glue_output = 1;                ///< digital output that switches the gun
  double gun_on_lead_ms = 0;          ///< switch on this long before the first process point
  double gun_off_lead_ms = 0;         ///< switch off this long before the last process point
  double blend_mm = 1;                ///< corner zone, mapped to each vendor's
  bool force = false;                 ///< write even when safety checks fail (with a warning)
  // The safety gate's margins (SafetyOptions takes them from here).
  double joint_margin_deg = 1;        ///< every joint at least this far inside its limits
  double wrist_margin_deg = 1;        ///< the wrist at least this far from its singularity
  /// Fanuc: the numbered tool frame UTOOL[n] and position register PR[m] the program writes
  /// the planned tool into (a TP program cannot hold a tool frame of its own); the header says so.
  FlowOutput flow_output;             ///< config key "export.flow_output"
  int fanuc_utool = 9;
  int fanuc_tool_register = 99;
  // The tool the programs set (derived from tool.*): its name, mass and centre of mass (flange
  // frame); the TCP itself is Cell::T_flange_tcp.
  std::string tool_name;
  double tool_mass_kg = 0;
  std::vector<double> tool_com_mm{0, 0, 0};
  void validate() const;
};

template <typename Self, typename Visitor>
  requires std::same_as<std::remove_const_t<Self>, ExportOptions>
void visit_fields(Self& o, Visitor& v) {
  using options::Range;
  v.texts({"formats", "", "any of krl, rapid, urscript, fanuc; empty = the robot vendor's, all four for a robot with no vendor or one without a writer"}, o.formats);
  v.text({"name", "", "program name; empty = the mesh file's name; made an identifier every language accepts"}, o.name);
  v.integer({"glue_output", "", "digital output of the gun: KRL $OUT[1..8192], Fanuc DO[1..32767], URScript set_digital_out(0..7), RAPID signal do<n>"}, o.glue_output, options::kNonNegative);
  v.number({"gun_on_lead_ms", "ms", "switch the gun on this long before the first process point"}, o.gun_on_lead_ms, options::kNonNegative);
  v.number({"gun_off_lead_ms", "ms", "switch it off this long before the last process point"}, o.gun_off_lead_ms, options::kNonNegative);
  v.number({"blend_mm", "mm", "corner zone, mapped to each vendor's (0 = exact stop everywhere)"}, o.blend_mm, options::kNonNegative);
  v.flag({"force", "", "write the programs even when a safety check fails, with a WARNING line per problem in every file"}, o.force);
  v.number({"joint_margin_deg", "deg", "every joint, at every row and along every move, at least this far inside its limits"}, o.joint_margin_deg, options::kNonNegative);
  v.number({"wrist_margin_deg", "deg", "the wrist at least this far from its singularity, at rows and along the moves"}, o.wrist_margin_deg, Range{0, 90, false, true});
  v.section("flow_output", o.flow_output);
  v.integer({"fanuc_utool", "", "Fanuc: the user tool number UTOOL[n] the program overwrites with the planned tool and selects"}, o.fanuc_utool, Range{1, 10});
  v.integer({"fanuc_tool_register", "", "Fanuc: the position register PR[m] the program fills with the tool frame before UTOOL[n]=PR[m]"}, o.fanuc_tool_register, Range{1, 100});
  v.text({"tool_name", "", "the tool", "tool.preset"}, o.tool_name);
  v.number({"tool_mass_kg", "kg", "the tool's mass", "tool.mass_kg"}, o.tool_mass_kg, options::kNonNegative);
  v.numbers({"tool_com_mm", "mm", "the tool's centre of mass", "tool.com_mm"}, o.tool_com_mm, options::ListShape{3}, options::kFinite);
}

struct ProgramFile {
  std::string file_name;   ///< e.g. "paper_sole.src"
  std::string text;
};

struct ProgramSet {
  std::string format;      ///< "krl", ...
  std::vector<ProgramFile> files;
};

/// Formats to write when ExportOptions::formats is empty: the robot vendor's, or all four.
std::vector<std::string> default_formats(const kinematics::Robot& robot);

/// A valid identifier for every target language, from a file stem ("paper-sole 2" -> "paper_sole_2").
std::string program_identifier(const std::string& stem);

/// What a frame given to vendor_frame_lines is: a base (user frame, work object) in the robot
/// base, or a tool on the flange.
enum class FrameRole { base, tool };

/// `T` as each controller's own frame data, one line per vendor, for comments (the calibrate
/// commands): KUKA BASE_DATA[1] / TOOL_DATA[1] (A,B,C Z-Y'-X''), ABB wobjdata's uframe /
/// tooldata's tframe (quaternion w first), Fanuc UFRAME[1] / UTOOL[1] (W,P,R fixed X-Y-Z), UR
/// feature / TCP (m, rotation vector). Entry 1 is the one the programs select. mm and deg as the
/// programs print them.
std::vector<std::string> vendor_frame_lines(const Eigen::Isometry3d& T, FrameRole role);

/// What every program's header comment names (no dates, so golden files stay still).
struct ProgramContext {
  std::string version;        ///< solepath's version; on the first header line only
  std::string input_name;     ///< the mesh file's name (no directory)
  std::string input_sha256;   ///< of the mesh file's bytes
  std::string config_hash;    ///< of the effective config
  /// Safety problems (check_program_safety) of a program written anyway with export.force; each
  /// becomes a WARNING line in every header.
  std::vector<std::string> warnings;
};

/// The program texts for every requested format (options.formats, or default_formats(robot)).
/// Throws std::invalid_argument for an unknown format or a name that cannot be an identifier,
/// std::runtime_error for a trajectory no program can express (no rows or no process rows, a
/// time, pose or joint that is not finite, time not increasing, lead times longer than the
/// motion). It formats; it does not judge whether the arm can and may run the rows (reach, joint
/// limits, ...): that is require_safe_program's, which the caller runs first.
std::vector<ProgramSet> make_programs(const kinematics::Trajectory& trajectory,
                                      const kinematics::Robot& robot,
                                      const kinematics::Cell& cell, const ExportOptions& options,
                                      const std::string& name, const ProgramContext& context);

// ---- the safety gate before export (io/src/program_safety.cpp, docs/safety.md) --------------

/// What must hold before any program is written. Units: mm and degrees as named; frames: the
/// workspace box in the robot base frame, the tool body along the TCP's z axis (the approach
/// axis, pointing into the surface).
struct SafetyOptions {
  /// Every joint, at every row and on every move between rows, stays at least this far inside
  /// its limits (room for corner blending and tracking error; the simulation's is ~0.01 deg).
  double joint_margin_deg = 1;
  /// Largest joint change between neighbouring path points (ik.max_step_deg). An approach or
  /// retract move longer than the path's spacing may change a joint proportionally more; along
  /// every move the joints must also change continuously (see check_program_safety).
  double max_step_deg = 10;
  /// The wrist (the model's q5) stays at least this far from 0 and 180 deg, where axes 4 and 6
  /// line up and the controller cannot hold the orientation.
  double wrist_margin_deg = 1;
  /// Every TCP position inside this box (base frame, mm); none = no workspace limit.
  std::optional<Eigen::AlignedBox3d> workspace_base_mm;
  /// The tool's body: a cylinder on the tool axis, from nozzle_length_mm behind the TCP to
  /// nozzle_length_mm + body_length_mm behind it. Radius 0 = not checked. The nozzle in front of
  /// it is the part meant to touch the sole.
  double body_radius_mm = 0;
  double body_length_mm = 0;
  double nozzle_length_mm = 0;
  /// The body's further cylinders (tool.extra_cylinders: 7 numbers each, TCP frame), checked
  /// as the first at every pose.
  std::vector<double> extra_cylinders;
  /// The whole body in the TCP frame (geometry::gun_body of the fields above).
  std::vector<geometry::GunCylinder> body() const;
  /// Each move is checked as the controller interpolates it (position straight, orientation by
  /// slerp) at poses at most this far apart.
  double line_step_mm = 1;
  double line_step_deg = 1;
  void validate() const;  ///< throws std::invalid_argument naming the field and its value
};

/// The gate's options come from other sections (derived fields); workspace_base_mm is built from
/// cell.workspace_mm by the job reader, and the line steps are fixed.
template <typename Self, typename Visitor>
  requires std::same_as<std::remove_const_t<Self>, SafetyOptions>
void visit_fields(Self& o, Visitor& v) {
  using options::Range;
  v.number({"joint_margin_deg", "deg", "joint margin", "export.joint_margin_deg"}, o.joint_margin_deg, options::kNonNegative);
  v.number({"max_step_deg", "deg", "largest joint step", "ik.max_step_deg"}, o.max_step_deg, Range{0, 180, true});
  v.number({"wrist_margin_deg", "deg", "wrist margin", "export.wrist_margin_deg"}, o.wrist_margin_deg, Range{0, 90, false, true});
  v.number({"body_radius_mm", "mm", "the gun's body", "tool.body_radius_mm"}, o.body_radius_mm, options::kNonNegative);
  v.number({"body_length_mm", "mm", "the gun's body", "tool.body_length_mm"}, o.body_length_mm, options::kNonNegative);
  v.number({"nozzle_length_mm", "mm", "the nozzle", "tool.nozzle_length_mm"}, o.nozzle_length_mm, options::kNonNegative);
  v.numbers({"extra_cylinders", "mm", "the gun's further cylinders", "tool.extra_cylinders"}, o.extra_cylinders, options::ListShape{0, true}, options::kFinite);
}

/// The whole-arm collision check of the gate (docs/safety.md, "Collisions"): the cell's fixed
/// objects (table, cell.obstacles, the sole as a simplified copy), the tool's solids, the home
/// the first joint move starts from. Built by the pipeline from the job (cell.*, tool.*).
struct CollisionSetup {
  std::vector<kinematics::CellObject> cell;
  std::vector<kinematics::ToolSolid> tool;
  std::optional<kinematics::Joints> home;  ///< the joint move from here to row 0 is checked
  double clearance_mm = 5;                 ///< cell.clearance_mm
  double nozzle_length_mm = 0;             ///< exempt against the sole (tool.nozzle_length_mm)
  /// No joint moves more than this between the poses the collision check samples.
  double sample_step_deg = 1;
};

/// The tool's solids for the collision check, TCP frame: today the one body cylinder of
/// tool.body_* on the tool axis (from nozzle_length_mm behind the TCP to nozzle_length_mm +
/// body_length_mm behind it), cut at the flange (a tool starts at its flange: with tool.tcp at
/// the flange, paper2014's, nothing is left and the gun is link 6). Empty for radius 0.
std::vector<kinematics::ToolSolid> tool_body_solids(double body_radius_mm, double body_length_mm,
                                                    double nozzle_length_mm,
                                                    const Eigen::Isometry3d& T_flange_tcp);

struct SafetyReport {
  /// One line per kind of problem (the first place it occurs, and how often); empty = safe.
  std::vector<std::string> problems;
  int configuration = -1;           ///< the branch (kinematics::configuration_index) of the rows
  double min_joint_margin_deg = 0;  ///< smallest distance of any joint from its limit
  double max_joint_step_deg = 0;    ///< largest change of a joint between neighbouring rows
  double max_line_step_deg = 0;     ///< largest change between poses checked along the moves
  double min_wrist_deg = 0;         ///< smallest distance of the wrist from its singularity
  int poses_checked = 0;            ///< rows plus interpolated poses along the moves
  int body_rays = 0;                ///< rays cast against the sole mesh for the tool body
  /// The collision check's pairs with their nearest approach (empty when it did not run).
  std::vector<kinematics::PairClearance> clearance;
  int collision_poses = 0;          ///< poses the collision check sampled
  int collision_queries = 0;        ///< exact distances computed
  bool safe() const noexcept { return problems.empty(); }
};

/// Checks a timed trajectory before export, as the controller will execute it. Pure.
/// - reach: every row's joints reach its pose (FK within 0.01 mm and 0.01 deg), every row on the
///   configuration of the first process row;
/// - every move from row i-1 to row i, followed at poses line_step_mm / line_step_deg apart with
///   the inverse kinematics on that configuration, the nearest solution to the previous pose:
///   reachable at every pose, no joint jumping by more than max_step_deg from one pose to the next
///   (a singularity crossed or a configuration changed on the way), arriving at row i's joints
///   (not a turn away);
/// - joint limits with joint_margin_deg, at rows and along the moves;
/// - joint steps: |q_i - q_(i-1)| <= max_step_deg for every joint between neighbouring process
///   rows; for a move that starts or ends outside the process segment, max_step_deg *
///   max(1, chord / spacing), with spacing the median chord of the process rows;
/// - wrist at least wrist_margin_deg from its singularity, at rows and along the moves;
/// - the TCP inside workspace_base_mm, if given (rows suffice: the box is convex and the moves
///   straight; the interpolated poses are checked as well);
/// - the tool body (body_radius_mm > 0) clear of the sole mesh at every pose, by rays along and
///   around the cylinder cast against `sole` (its mesh frame, in which the part frame is
///   T_mesh_part; the part frame is the sole frame, so T_mesh_part = SoleFrame::T_mesh_sole).
/// - with `collision`: the arm, the tool and the cell at least clearance_mm apart (kinematics::
///   ArmCollisionChecker) at every row and along every move, sampled so that no joint moves more
///   than sample_step_deg between samples, and along the joint move from `home` to row 0.
/// `sole` may be null when body_radius_mm is 0. Throws std::invalid_argument for invalid options.
SafetyReport check_program_safety(const kinematics::Trajectory& trajectory,
                                  const kinematics::Robot& robot, const kinematics::Cell& cell,
                                  const geometry::RayCaster* sole,
                                  const Eigen::Isometry3d& T_mesh_part,
                                  const SafetyOptions& options,
                                  const CollisionSetup* collision = nullptr);

/// check_program_safety, then: unsafe and not `force` -> std::runtime_error with the first
/// problem, how many more, and "no program written" (exit 4 in the pipeline). With `force` the
/// problems come back in the report for the caller to warn with. Call before make_programs.
SafetyReport require_safe_program(const kinematics::Trajectory& trajectory,
                                  const kinematics::Robot& robot, const kinematics::Cell& cell,
                                  const geometry::RayCaster* sole,
                                  const Eigen::Isometry3d& T_mesh_part,
                                  const SafetyOptions& options, bool force,
                                  const CollisionSetup* collision = nullptr);

}  // namespace solepath::io
