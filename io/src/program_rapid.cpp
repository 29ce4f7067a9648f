// ABB IRC5 program: NAME.mod, one MODULE with every declaration before PROC main (FORMATS.md row
// "ABB IRC5 (RAPID)").
//
// Targets are robtargets [[x,y,z],[q1,q2,q3,q4],[cf1,cf4,cf6,cfx],[9E+09,...]] in the work
// object wSole (the sole frame), quaternion scalar first from kinematics::to_quaternion, confdata
// from the IK branch and checked by the controller (ConfL\On, ConfJ\On). The tool tGun and the
// work object wSole are data in the module. Motion: MoveAbsJ to the first row's joints, then one
// MoveL (TriggL where the gun switches) per trajectory row, each with a speeddata of that row's
// chord / time step, zonedata zBlend from export.blend_mm, fine at the first and last rows.
// The gun switches through TriggIO at a distance before the move's end point: RAPID's \Time
// variant is limited to about 0.5 s (the robot's braking time), the distance variant is not.
#include "program_writers.hpp"

#include "solepath/kinematics/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace solepath::io::detail {

namespace {

constexpr const char* kEol = "\n";
constexpr const char* kNoExternalAxes = "[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]";
// Orientation, linear and rotating external axis speeds of the predefined v-speeds (deg/s, mm/s,
// deg/s): the TCP speed is what the trajectory fixes; these only must not be the bottleneck.
constexpr const char* kOtherSpeeds = ",500,5000,1000]";
// The joint move to the start: the arm may be anywhere before it, so slowly (predefined v100).
constexpr const char* kStartSpeed = "v100";

std::string join(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + kEol;
  return text;
}

}  // namespace

std::string rapid_pose(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d p = T.translation();
  const Eigen::Quaterniond q = kinematics::to_quaternion(T.linear());
  return "[[" + fixed(p.x(), kMmDecimals) + "," + fixed(p.y(), kMmDecimals) + "," +
         fixed(p.z(), kMmDecimals) + "],[" + fixed(q.w(), kQuaternionDecimals) + "," +
         fixed(q.x(), kQuaternionDecimals) + "," + fixed(q.y(), kQuaternionDecimals) + "," +
         fixed(q.z(), kQuaternionDecimals) + "]]";
}

AbbConfiguration abb_configuration(const kinematics::Robot& robot, const kinematics::Joints& q) {
  // ABB RAPID reference, data type confdata: cf1, cf4, cf6 are the quadrants of axes 1, 4 and 6,
  // quadrant 0 for 0..90 deg, 1 for 90..180, -1 for -90..0 ("Basic Characteristics RAPID",
  // confdata); cfx 0..7 for serial-link robots = 4 x (wrist centre behind axis 1)
  // + 2 x (wrist centre behind the lower arm) + (axis 5 negative) (RAPID Instructions, Functions
  // and Data types, confdata, as FORMATS.md gives it; not checked against a manual here).
  auto quadrant = [](double angle) { return static_cast<int>(std::floor(angle / (kPi / 2))); };
  const ArmGeometry g = arm_geometry(robot, q);
  AbbConfiguration c;
  c.cf1 = quadrant(q[0]);
  c.cf4 = quadrant(q[3]);
  c.cf6 = quadrant(q[5]);
  c.cfx = (g.wrist_behind_axis1 ? 4 : 0) + (g.wrist_behind_lower_arm ? 2 : 0) +
          (g.axis5_negative ? 1 : 0);
  return c;
}

namespace {

// RAPID refuses a tool whose load has no mass; a gun given as massless gets this token mass.
constexpr double kMinLoadKg = 0.001;

double load_mass_kg(const ExportOptions& options) { return std::max(options.tool_mass_kg, kMinLoadKg); }

/// loaddata [mass, cog, axes of moment, ix, iy, iz]: mass kg, centre of gravity mm in tool0;
/// the gun's inertia is not known, 0 (RAPID's own default for a small load).
std::string load_aggregate(const ExportOptions& options) {
  const std::vector<double>& c = options.tool_com_mm;
  return "[" + fixed(load_mass_kg(options), 3) + ",[" + fixed(c.at(0), kMmDecimals) + "," +
         fixed(c.at(1), kMmDecimals) + "," + fixed(c.at(2), kMmDecimals) + "],[1,0,0,0],0,0,0]";
}

}  // namespace

ProgramSet write_rapid(const ProgramPlan& plan, const kinematics::Robot& robot,
                       const kinematics::Cell& cell, const ExportOptions& options,
                       const ProgramContext& context) {
  const std::string& name = plan.name;
  const std::string signal_name = "do" + std::to_string(options.glue_output);
  const std::string blend = fixed(options.blend_mm, kMmDecimals);
  const bool blending = options.blend_mm > 0;

  const std::vector<std::string> notes = {
      "poses: robtargets in wobjdata wSole (the sole frame; uframe = the work object above,",
      "relative to world, assumed to be the robot base), tool tGun; mm, quaternion w,x,y,z",
      "pN is trajectory.csv row N; confdata is solepath's IK branch, checked (ConfL\\On)",
      "tool: " + tool_label(options) + ", set by this module: PERS tooldata tGun (TCP in the",
      "flange frame tool0, load " + fixed(load_mass_kg(options), 3) +
          " kg with its centre of gravity in tool0, no inertia); no other tool is changed",
      "speeds: one speeddata per row = chord / time step (mm/s); zBlend = " + blend + " mm",
      "gun: EIO signal " + signal_name + " (export.glue_output = " +
          std::to_string(options.glue_output) + "; rename in AliasIO for your cell), on " +
          fixed(plan.gun_on.before_end_mm, kMmDecimals) + " mm before p" +
          std::to_string(plan.gun_on.move) + ", off " + fixed(plan.gun_off.before_end_mm, kMmDecimals) +
          " mm before p" + std::to_string(plan.gun_off.move) + " (TriggIO)"};
  std::vector<std::string> rapid_notes = notes;
  const std::string flow_signal = "ao" + std::to_string(options.flow_output.index);
  const std::string flow = flow_note(plan, options, "EIO signal " + flow_signal + " (aoFlow)");
  if (!flow.empty()) {
    rapid_notes.push_back(flow + ", SetAO before each move whose value changes (it runs as the");
    rapid_notes.push_back("move before it enters its corner zone)");
  }
  const std::vector<std::string> header =
      header_lines(plan, robot, cell, context, "ABB RAPID (IRC5)", rapid_notes);

  std::vector<std::string> lines;
  lines.push_back("MODULE " + name);
  for (const std::string& line : header) lines.push_back("  ! " + line);

  // ---- declarations (all before the first instruction, which is inside PROC main).
  lines.push_back("  LOCAL PERS tooldata tGun := [TRUE," + rapid_pose(cell.T_flange_tcp) +
                  "," + load_aggregate(options) + "];");
  lines.push_back("  LOCAL PERS wobjdata wSole := [FALSE,TRUE,\"\"," + rapid_pose(cell.T_base_part) +
                  ",[[0,0,0],[1,0,0,0]]];");
  if (blending) {
    // The proportions of the predefined zones (z10 = [FALSE,10,15,15,1.5,15,1.5]).
    const double b = options.blend_mm;
    lines.push_back("  LOCAL CONST zonedata zBlend := [FALSE," + blend + "," +
                    fixed(1.5 * b, kMmDecimals) + "," + fixed(1.5 * b, kMmDecimals) + "," +
                    fixed(0.15 * b, kDegDecimals) + "," + fixed(1.5 * b, kMmDecimals) + "," +
                    fixed(0.15 * b, kDegDecimals) + "];");
  }
  const kinematics::Joints& q0 = plan.rows.front().q;
  std::string start = "  LOCAL CONST jointtarget jStart := [[";
  for (std::size_t j = 0; j < 6; ++j) {
    if (j) start += ",";
    start += degrees(q0[j], kDegDecimals);
  }
  lines.push_back(start + "]," + kNoExternalAxes + "];");

  // One speeddata per distinct printed speed, numbered in order of first use.
  std::map<std::string, std::string> speed_names;
  std::vector<std::string> row_speed(plan.rows.size());
  for (std::size_t i = 0; i < plan.rows.size(); ++i) {
    const std::string v = fixed(plan.rows[i].speed_mm_s, kMmDecimals);
    auto [it, added] = speed_names.try_emplace(v, "spd" + std::to_string(speed_names.size() + 1));
    if (added) lines.push_back("  LOCAL CONST speeddata " + it->second + " := [" + v + kOtherSpeeds + ";");
    row_speed[i] = it->second;
  }
  lines.push_back("  LOCAL VAR signaldo doGlue;");
  if (!flow.empty()) lines.push_back("  LOCAL VAR signalao aoFlow;");
  lines.push_back("  LOCAL VAR triggdata trGunOn;");
  lines.push_back("  LOCAL VAR triggdata trGunOff;");
  for (std::size_t i = 0; i < plan.rows.size(); ++i) {
    const ProgramRow& row = plan.rows[i];
    const Eigen::Vector3d p = row.T_part_tcp.translation();
    const Eigen::Quaterniond q = kinematics::to_quaternion(row.T_part_tcp.linear());
    const AbbConfiguration c = abb_configuration(robot, row.q);
    lines.push_back("  LOCAL CONST robtarget p" + std::to_string(i) + " := [[" +
                    fixed(p.x(), kMmDecimals) + "," + fixed(p.y(), kMmDecimals) + "," +
                    fixed(p.z(), kMmDecimals) + "],[" + fixed(q.w(), kQuaternionDecimals) + "," +
                    fixed(q.x(), kQuaternionDecimals) + "," + fixed(q.y(), kQuaternionDecimals) +
                    "," + fixed(q.z(), kQuaternionDecimals) + "],[" + std::to_string(c.cf1) + "," +
                    std::to_string(c.cf4) + "," + std::to_string(c.cf6) + "," +
                    std::to_string(c.cfx) + "]," + kNoExternalAxes + "];");
  }

  // ---- instructions.
  lines.push_back("  PROC main()");
  lines.push_back("    AliasIO \"" + signal_name + "\", doGlue;");
  if (!flow.empty()) lines.push_back("    AliasIO \"" + flow_signal + "\", aoFlow;");
  lines.push_back("    ConfJ\\On;");
  lines.push_back("    ConfL\\On;");
  lines.push_back("    SetDO doGlue, 0;");
  lines.push_back("    MoveAbsJ jStart, " + std::string(kStartSpeed) + ", fine, tGun;");
  std::string flow_written;
  for (std::size_t i = 0; i < plan.rows.size(); ++i) {
    const ProgramRow& row = plan.rows[i];
    const std::string zone = row.stop ? "fine" : "zBlend";
    const std::string target = std::string("p").append(std::to_string(i));
    const char* trigger = nullptr;
    if (!flow.empty() && flow_text(row, "rapid") != flow_written) {
      flow_written = flow_text(row, "rapid");
      lines.push_back("    SetAO aoFlow, " + flow_written + ";");
    }
    if (i == plan.gun_on.move) {
      lines.push_back("    TriggIO trGunOn, " + fixed(plan.gun_on.before_end_mm, kMmDecimals) +
                      "\\DOp:=doGlue, 1;");
      trigger = "trGunOn";
    } else if (i == plan.gun_off.move) {
      lines.push_back("    TriggIO trGunOff, " + fixed(plan.gun_off.before_end_mm, kMmDecimals) +
                      "\\DOp:=doGlue, 0;");
      trigger = "trGunOff";
    }
    if (trigger) {
      lines.push_back("    TriggL " + target + ", " + row_speed[i] + ", " + trigger + ", " + zone +
                      ", tGun\\WObj:=wSole;");
    } else {
      lines.push_back("    MoveL " + target + ", " + row_speed[i] + ", " + zone +
                      ", tGun\\WObj:=wSole;");
    }
  }
  lines.push_back("    SetDO doGlue, 0;");  // in case the run was stepped past the trigger
  if (!flow.empty()) lines.push_back("    SetAO aoFlow, 0;");
  lines.push_back("  ENDPROC");
  lines.push_back("ENDMODULE");

  ProgramSet set;
  set.format = "rapid";
  set.files.push_back({name + ".mod", join(lines)});
  return set;
}

}  // namespace solepath::io::detail
