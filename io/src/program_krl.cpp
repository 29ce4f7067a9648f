// KUKA KRC4 (KSS 8) program: NAME.src (DEF ... END, the motion) and NAME.dat (DEFDAT ... ENDDAT,
// every target as a DECL), FORMATS.md row "KUKA KRC4 (KRL)".
//
// Targets are E6POS {X,Y,Z,A,B,C,S,T} in BASE_DATA[1], the sole (part) frame, with A,B,C the
// Z-Y'-X'' Euler angles of kinematics::to_zyx and S, T from the IK branch (used by PTP, ignored
// by LIN; written so a LIN can be turned into a PTP). Motion: PTP to the first row's joints
// (E6AXIS), then one LIN per trajectory row; $VEL.CP (m/s) = that row's chord / time step;
// corner zone $APO.CDIS = export.blend_mm with C_DIS on every move except the first and last.
// The gun output switches through TRIGGER WHEN DISTANCE=1 DELAY=-t (t ms before the end point of
// the move it precedes), so the advance run keeps approximating through the switch points.
#include "program_writers.hpp"

#include "solepath/kinematics/rotation.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace solepath::io::detail {

namespace {

// KUKA's own tools write CRLF; the controller is a Windows host.
constexpr const char* kEol = "\r\n";

// The BASE_DATA entry the program selects (its value in the header comments: enter it into the
// controller's calibration, the program does not overwrite it). The tool is the program's own:
// a FRAME and a LOAD declared in the .dat and assigned to $TOOL and $LOAD, so no numbered
// TOOL_DATA[n] / LOAD_DATA[n] of the controller is read or overwritten.
constexpr int kBaseIndex = 1;
constexpr const char* kToolFrame = "TGUN";
constexpr const char* kToolLoad = "LGUN";

// The joint move to the start goes at this percentage of every axis' top speed: the arm may be
// anywhere before it, so slowly.
constexpr int kStartPtpPercent = 10;

std::string join(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + kEol;
  return text;
}

}  // namespace

std::string krl_frame(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d p = T.translation();
  const Eigen::Vector3d abc = kinematics::to_zyx(T.linear());
  return "{X " + fixed(p.x(), kMmDecimals) + ",Y " + fixed(p.y(), kMmDecimals) + ",Z " +
         fixed(p.z(), kMmDecimals) + ",A " + degrees(abc[0], kDegDecimals) + ",B " +
         degrees(abc[1], kDegDecimals) + ",C " + degrees(abc[2], kDegDecimals) + "}";
}

namespace {

/// The tool's LOAD aggregate: mass (kg), centre of mass as a FRAME in the flange frame (mm),
/// inertia about it (kg m^2; not known for a glue gun, 0 as KUKA's own default).
std::string load_aggregate(const ExportOptions& options) {
  const std::vector<double>& c = options.tool_com_mm;
  return "{M " + fixed(options.tool_mass_kg, 3) + ",CM {X " + fixed(c.at(0), kMmDecimals) + ",Y " +
         fixed(c.at(1), kMmDecimals) + ",Z " + fixed(c.at(2), kMmDecimals) +
         ",A 0.0,B 0.0,C 0.0},J {X 0.0,Y 0.0,Z 0.0}}";
}

const char* kNoExternalAxes = ",E1 0.0,E2 0.0,E3 0.0,E4 0.0,E5 0.0,E6 0.0}";

}  // namespace

KukaStatusTurn kuka_status_turn(const kinematics::Robot& robot, const kinematics::Joints& q) {
  // S bit 0: overhead area (wrist behind axis 1); bit 1: A3 >= phi; bit 2: -180 <= A5 < 0 or
  // A5 >= 180 (KSS 8, "Status"; the same three bits as SINUMERIK STAT, see arm_geometry).
  // FORMATS.md has bit 2 set for A5 = 0 as well; both sources above put A5 = 0 into bit 2 = 0.
  // T bit i: axis i+1 negative (KSS 8, "Turn").
  const ArmGeometry g = arm_geometry(robot, q);
  KukaStatusTurn st;
  st.status = (g.wrist_behind_axis1 ? 1 : 0) + (g.wrist_behind_lower_arm ? 0 : 2) +
              (g.axis5_negative ? 4 : 0);
  for (int i = 0; i < 6; ++i) {
    if (q[static_cast<std::size_t>(i)] < 0) st.turn |= 1 << i;
  }
  return st;
}

ProgramSet write_krl(const ProgramPlan& plan, const kinematics::Robot& robot,
                     const kinematics::Cell& cell, const ExportOptions& options,
                     const ProgramContext& context) {
  const std::string& name = plan.name;
  const std::string out = "$OUT[" + std::to_string(options.glue_output) + "]";
  const std::string base = "BASE_DATA[" + std::to_string(kBaseIndex) + "]";
  const std::string tool = kToolFrame;

  const std::vector<std::string> notes = {
      "poses: E6POS in " + base + " = the sole (part) frame, mm and deg (A,B,C: Z-Y'-X'')",
      "enter before running: " + base + "=" + krl_frame(cell.T_base_part),
      "tool: " + tool_label(options) + ", set by this program from its .dat: $TOOL=" + tool +
          " (TCP in the flange frame)",
      tool + "=" + krl_frame(cell.T_flange_tcp),
      std::string("$LOAD=") + kToolLoad + " (mass " + fixed(options.tool_mass_kg, 3) +
          " kg, centre of mass in the flange frame); no numbered TOOL_DATA or LOAD_DATA is changed",
      "XPn is trajectory.csv row n; S and T are solepath's IK branch",
      "speed $VEL.CP (m/s) = chord / time step of each row; $APO.CDIS = " +
          fixed(options.blend_mm, kMmDecimals) + " mm",
      "gun " + out + ": on " + fixed(plan.gun_on.before_end_s * 1000, 0) + " ms before XP" +
          std::to_string(plan.gun_on.move) + ", off " + fixed(plan.gun_off.before_end_s * 1000, 0) +
          " ms before XP" + std::to_string(plan.gun_off.move) + " (TRIGGER WHEN DISTANCE)"};
  std::vector<std::string> krl_notes = notes;
  const std::string flow_output = "$ANOUT[" + std::to_string(options.flow_output.index) + "]";
  const std::string flow = flow_note(plan, options, flow_output + " on each move");
  if (!flow.empty()) {
    krl_notes.push_back(flow + ", set by TRIGGER WHEN DISTANCE=0 at the move's start");
  }
  const std::vector<std::string> header =
      header_lines(plan, robot, cell, context, "KUKA KRL (KRC4)", krl_notes);

  // ---- NAME.dat: every target, declared once.
  std::vector<std::string> dat;
  dat.push_back("DEFDAT " + name);
  for (const std::string& line : header) dat.push_back("; " + line);
  const kinematics::Joints& q0 = plan.rows.front().q;
  std::string start = "DECL E6AXIS XJSTART={";
  for (int j = 0; j < 6; ++j) {
    start += j ? ",A" : "A";
    start += std::to_string(j + 1) + " " + degrees(q0[static_cast<std::size_t>(j)], kDegDecimals);
  }
  dat.push_back(start + kNoExternalAxes);
  dat.push_back("DECL FRAME " + tool + "=" + krl_frame(cell.T_flange_tcp));
  dat.push_back(std::string("DECL LOAD ") + kToolLoad + "=" + load_aggregate(options));
  for (std::size_t i = 0; i < plan.rows.size(); ++i) {
    const ProgramRow& row = plan.rows[i];
    const Eigen::Vector3d p = row.T_part_tcp.translation();
    const Eigen::Vector3d abc = kinematics::to_zyx(row.T_part_tcp.linear());
    const KukaStatusTurn st = kuka_status_turn(robot, row.q);
    dat.push_back("DECL E6POS XP" + std::to_string(i) + "={X " + fixed(p.x(), kMmDecimals) +
                  ",Y " + fixed(p.y(), kMmDecimals) + ",Z " + fixed(p.z(), kMmDecimals) + ",A " +
                  degrees(abc[0], kDegDecimals) + ",B " + degrees(abc[1], kDegDecimals) + ",C " +
                  degrees(abc[2], kDegDecimals) + ",S " + std::to_string(st.status) + ",T " +
                  std::to_string(st.turn) + kNoExternalAxes);
  }
  dat.push_back("ENDDAT");

  // ---- NAME.src: no DECL at all (the data lives in the .dat), so none can follow an executable
  // statement.
  std::vector<std::string> src;
  src.push_back("DEF " + name + "( )");
  for (const std::string& line : header) src.push_back("; " + line);
  src.push_back("BAS(#INITMOV,0)");
  src.push_back("$TOOL=" + tool);
  src.push_back(std::string("$LOAD=") + kToolLoad);
  src.push_back("$BASE=" + base);
  src.push_back("$IPO_MODE=#BASE");
  src.push_back("$ADVANCE=3");  // lets the approximation look far enough ahead
  if (options.blend_mm > 0) src.push_back("$APO.CDIS=" + fixed(options.blend_mm, kMmDecimals));
  src.push_back(out + "=FALSE");
  src.push_back("BAS(#VEL_PTP," + std::to_string(kStartPtpPercent) + ")");
  src.push_back("PTP XJSTART");
  std::string speed_written, flow_written;
  for (std::size_t i = 0; i < plan.rows.size(); ++i) {
    const ProgramRow& row = plan.rows[i];
    const std::string speed = fixed(row.speed_mm_s / 1000.0, 6);
    if (speed != speed_written) {
      src.push_back("$VEL.CP=" + speed);
      speed_written = speed;
    }
    if (!flow.empty() && flow_text(row, "krl") != flow_written) {
      // Path-synchronous: an assignment of $ANOUT in the program would stop the advance run.
      flow_written = flow_text(row, "krl");
      src.push_back("TRIGGER WHEN DISTANCE=0 DELAY=0 DO " + flow_output + "=" + flow_written);
    }
    if (i == plan.gun_on.move) {
      src.push_back("TRIGGER WHEN DISTANCE=1 DELAY=" + fixed(-plan.gun_on.before_end_s * 1000, 0) +
                    " DO " + out + "=TRUE");
    }
    if (i == plan.gun_off.move) {
      src.push_back("TRIGGER WHEN DISTANCE=1 DELAY=" + fixed(-plan.gun_off.before_end_s * 1000, 0) +
                    " DO " + out + "=FALSE");
    }
    src.push_back("LIN XP" + std::to_string(i) + (row.stop ? "" : " C_DIS"));
  }
  src.push_back(out + "=FALSE");  // in case the run was stepped past the trigger
  if (!flow.empty()) src.push_back(flow_output + "=0.000");
  src.push_back("END");

  ProgramSet set;
  set.format = "krl";
  set.files.push_back({name + ".src", join(src)});
  set.files.push_back({name + ".dat", join(dat)});
  return set;
}

}  // namespace solepath::io::detail
