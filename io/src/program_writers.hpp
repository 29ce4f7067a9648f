// Internal to the robot program writers (programs.cpp, program_plan.cpp, program_*.cpp); not
// installed.
//
// make_programs() first turns the trajectory into a ProgramPlan: every row with its pose in the
// part frame, its move speed and corner zone, and where the gun switches. The plan refuses only
// what no program can express (no rows, a time or pose that is not finite, time running
// backwards, lead times longer than the motion); whether the arm can and may run the rows is the
// safety gate's question (program_safety.cpp, called before make_programs), asked once. The four
// writers only format; each keeps its vendor's configuration data beside it. Units here: mm,
// rad, s (degrees only in text).
#pragma once

#include "solepath/io/programs.hpp"
#include "solepath/kinematics/robot.hpp"
#include "solepath/kinematics/stages.hpp"

#include <Eigen/Geometry>

#include <cstddef>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

namespace solepath::io::detail {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kRadToDeg = 180.0 / kPi;

// ---- number formatting (locale-independent: std::to_chars, never a stream or printf) ----------

/// `value` with exactly `decimals` digits after the '.', no exponent; "-0.000" comes out "0.000".
/// Throws std::runtime_error for a value that is not finite.
std::string fixed(double value, int decimals);
/// Degrees from radians, `decimals` digits.
std::string degrees(double radians, int decimals);
/// Printable ASCII only (controllers read Latin-1 or ASCII files; a stray UTF-8 byte or control
/// character in a comment can stop a load): every other byte becomes '?'.
std::string ascii_text(std::string_view text);
/// A number for an error message: six significant digits, "nan", "inf" or "-inf". Never in a
/// program, where fixed() sets the precision.
std::string message_number(double value);
/// "row 4 (process)": how messages name a trajectory row.
std::string row_label(std::size_t i, kinematics::Segment segment);

// What the programs print, finer than any controller moves: positions 0.001 mm, angles
// 0.0001 deg, quaternions 1e-8, URScript metres 1e-7 and radians 1e-8.
inline constexpr int kMmDecimals = 3;
inline constexpr int kDegDecimals = 4;
inline constexpr int kQuaternionDecimals = 8;
inline constexpr int kMetreDecimals = 7;
inline constexpr int kRadianDecimals = 8;

/// "X 1.000 Y 2.000 Z 3.000 mm, A 0.0000 B 0.0000 C 0.0000 deg" (Z-Y'-X'' Euler angles).
std::string pose_text(const Eigen::Isometry3d& T);

// A frame in each controller's own notation (the programs' header comments and
// io::vendor_frame_lines).
/// KUKA FRAME "{X 1.000,Y 2.000,Z 3.000,A 0.0000,B 0.0000,C 0.0000}" (BASE_DATA, TOOL_DATA).
std::string krl_frame(const Eigen::Isometry3d& T);
/// ABB pose "[[x,y,z],[q1,q2,q3,q4]]" (mm, quaternion w first), as in wobjdata and tooldata.
std::string rapid_pose(const Eigen::Isometry3d& T);
/// URScript pose "p[x, y, z, rx, ry, rz]" (m, rotation vector in rad).
std::string urscript_pose(const Eigen::Isometry3d& T);
/// Fanuc frame as three remarks "LABEL X .. Y ..", "LABEL Z .. W ..", "LABEL P .. R .." (mm, deg).
std::vector<std::string> fanuc_frame_remarks(const std::string& label, const Eigen::Isometry3d& T);

// ---- the plan every writer formats (program_plan.cpp) ----------------------------------------

/// One trajectory row = one Cartesian move of every program, in order.
struct ProgramRow {
  kinematics::Segment segment = kinematics::Segment::process;
  double t = 0;                    ///< s, trajectory time
  double dt = 0;                   ///< s since the previous row (0 for row 0)
  Eigen::Isometry3d T_base_tcp = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_part_tcp = Eigen::Isometry3d::Identity();  ///< cell.T_base_part^-1 * T_base_tcp
  kinematics::Joints q{};          ///< robot joints, rad
  double chord_mm = 0;             ///< straight distance from the previous row's TCP (0 for row 0)
  double speed_mm_s = 0;           ///< chord / dt, so the program keeps trajectory.csv's timing
  /// export.flow_output's value on this move: max(min, at_target x speed / target); 0 without.
  double flow = 0;
  bool stop = false;               ///< exact stop (first and last rows, or blend_mm = 0)
};

/// Where a path-triggered output fires: on the move that ends at row `move`, this long before
/// that move's end point. before_end_s is always shorter than the move itself, so every
/// controller's limit on how far a trigger may be shifted back along one move is respected.
struct GunSwitch {
  std::size_t move = 0;
  double before_end_s = 0;
  double before_end_mm = 0;        ///< the same point as a distance, at that move's speed
  double after_start_s = 0;        ///< = dt of the move - before_end_s
};

struct ProgramPlan {
  std::string name;                ///< identifier valid in every language
  std::vector<ProgramRow> rows;
  std::size_t first_process = 0, last_process = 0;
  GunSwitch gun_on, gun_off;
  double target_speed_mm_s = 0;    ///< the process speed the flow output is scaled against
};

/// The flow output's value as every program prints it (three decimals).
inline constexpr int kFlowDecimals = 3;
/// A move's flow value as `format` prints it, clamped to what that controller takes.
std::string flow_text(const ProgramRow& row, std::string_view format);
/// The header line that says how the flow output follows the speed, or "" without one.
std::string flow_note(const ProgramPlan& plan, const ExportOptions& options, const std::string& how);

/// Prepares the rows. Throws std::runtime_error, with or without export.force, for a trajectory
/// no program can express: empty, not finite, time not increasing, no process rows, lead times
/// longer than the motion before the switch point. Joint limits and reach are not checked here:
/// they are the safety gate's (require_safe_program), which the caller runs first.
ProgramPlan plan_program(const kinematics::Trajectory& trajectory, const kinematics::Cell& cell,
                         const ExportOptions& options, const std::string& name);

/// Header comment lines shared by every writer, without the comment marker. The first names
/// solepath and its version (golden comparisons ignore that one line); the export.force
/// warnings (context.warnings) and `banner` follow, then the input file and its SHA-256, the
/// config hash, the robot, the tool and work object (as X Y Z A B C unless the writer prints
/// them its own way), `notes`.
std::vector<std::string> header_lines(const ProgramPlan& plan, const kinematics::Robot& robot,
                                      const kinematics::Cell& cell, const ProgramContext& context,
                                      std::string_view language,
                                      const std::vector<std::string>& notes,
                                      const std::vector<std::string>& banner = {},
                                      bool frames_as_abc = true);

/// How the headers name the tool: "straight_gun_150 (tool.preset)", or "unnamed tool".
std::string tool_label(const ExportOptions& options);

/// Digital output numbers each controller accepts (checked by ExportOptions::validate and again
/// for the formats make_programs resolves from the robot's vendor).
struct OutputRange {
  int lowest = 0, highest = 0;
};
OutputRange output_range(std::string_view format);
/// Analog outputs and their largest value (export.flow_output) each controller takes.
struct FlowRange {
  int lowest = 0, highest = 0;
  double max_value = 0;
};
FlowRange flow_range(std::string_view format);

// ---- arm configuration from the IK branch (program_arm_geometry.cpp; FORMATS.md
// "Configuration data") ----------------------------------------------------------------------

/// The three geometric facts every vendor's configuration data encodes.
struct ArmGeometry {
  bool wrist_behind_axis1 = false;      ///< wrist centre on the far side of axis 1 from the arm
  bool wrist_behind_lower_arm = false;  ///< wrist centre behind the line through axes 2 and 3
  bool axis5_negative = false;          ///< robot joint 5 in [-180, 0) deg after wrapping
};
/// From the arm's geometry (OPW robots) or from its configuration (UR arms, which have no OPW
/// lengths).
ArmGeometry arm_geometry(const kinematics::Robot& robot, const kinematics::Joints& q);
/// The same facts from a configuration index (kinematics::configuration_index) and the joints.
ArmGeometry arm_geometry_of_configuration(int index, const kinematics::Joints& q);

// ---- KUKA KRL (program_krl.cpp) --------------------------------------------------------------

struct KukaStatusTurn {
  int status = 0;   ///< S
  int turn = 0;     ///< T
};
KukaStatusTurn kuka_status_turn(const kinematics::Robot& robot, const kinematics::Joints& q);

ProgramSet write_krl(const ProgramPlan& plan, const kinematics::Robot& robot,
                     const kinematics::Cell& cell, const ExportOptions& options,
                     const ProgramContext& context);

// ---- ABB RAPID (program_rapid.cpp) -----------------------------------------------------------

struct AbbConfiguration {
  int cf1 = 0, cf4 = 0, cf6 = 0, cfx = 0;
};
AbbConfiguration abb_configuration(const kinematics::Robot& robot, const kinematics::Joints& q);

ProgramSet write_rapid(const ProgramPlan& plan, const kinematics::Robot& robot,
                       const kinematics::Cell& cell, const ExportOptions& options,
                       const ProgramContext& context);

// ---- Fanuc LS (program_fanuc.cpp) ------------------------------------------------------------

struct FanucConfiguration {
  char flip = 'N', up = 'U', front = 'T';
  int turn1 = 0, turn4 = 0, turn6 = 0;
  std::string text() const;  ///< "N U T, 0, 0, 0"
};
FanucConfiguration fanuc_configuration(const kinematics::Robot& robot, const kinematics::Joints& q);

/// Joints as a Fanuc controller reads them: its J3 is measured against the horizontal, so
/// J3_controller = J3 + J2 (FORMATS.md; UNVERIFIED against a Fanuc manual). Applied only for
/// vendor "fanuc"; other robots' joints are returned unchanged.
kinematics::Joints fanuc_controller_joints(const kinematics::Robot& robot,
                                           const kinematics::Joints& q);

ProgramSet write_fanuc(const ProgramPlan& plan, const kinematics::Robot& robot,
                       const kinematics::Cell& cell, const ExportOptions& options,
                       const ProgramContext& context);

// ---- Universal Robots URScript (program_urscript.cpp) ----------------------------------------

/// True for a Universal Robots controller (vendor "ur" or "universal_robots"): the controller
/// that runs URScript, whatever the arm's kinematics. URScript has no configuration data.
bool is_universal_robot(const kinematics::Robot& robot);

ProgramSet write_urscript(const ProgramPlan& plan, const kinematics::Robot& robot,
                          const kinematics::Cell& cell, const ExportOptions& options,
                          const ProgramContext& context);

}  // namespace solepath::io::detail
