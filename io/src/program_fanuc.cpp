// Fanuc R-30iA/iB program as TP text: NAME.ls with /PROG, /ATTR, /MN, /POS, /END (FORMATS.md row
// "Fanuc R-30iA/iB"). MakeTP (Roboguide) turns it into a .tp; a controller with the ASCII upload
// option loads it directly.
//
// P[1] is the first row's joints, joint-represented, in the controller's J3 convention
// (fanuc_controller_joints, unverified); P[n + 2] is trajectory row n, Cartesian in user frame
// UF 1 (the sole frame) with tool UT n (export.fanuc_utool), W,P,R the fixed-axis angles of R = Rz(R) Ry(P) Rx(W)
// (kinematics::to_zyx: R = A, P = B, W = C) and CONFIG from the IK branch. Motion: J P[1], then
// one L per row at that row's chord / time step (whole mm/sec, what the TP speed field holds),
// FINE at the first and last rows, CNT elsewhere; the gun output switches with TB (time before
// the end of the move). Remarks are at most 32 characters (the TP comment field). A TP program
// cannot declare a tool frame of its own, so it writes the planned tool's numbers into position
// register PR[m] (export.fanuc_tool_register) element by element and sets UTOOL[n]=PR[m]: the
// header says which numbered tool and register it overwrites.
#include "program_writers.hpp"

#include "solepath/kinematics/rotation.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <vector>

namespace solepath::io::detail {

namespace {

// Fanuc's PC tools write CRLF.
constexpr const char* kEol = "\r\n";
constexpr std::size_t kRemarkChars = 32;
constexpr int kUserFrame = 1;
// The joint move to the start: the arm may be anywhere before it, so slowly.
constexpr int kStartPercent = 10;
// TB takes seconds to two decimals on the pendant.
constexpr int kTbDecimals = 2;

// Characters a remark may hold: ';' ends a TP line and quotes delimit strings, so those go.
std::string remark_text(const std::string& text) {
  std::string out;
  for (char c : ascii_text(text)) {
    if (c == ';') {
      out += ',';
    } else if (c != '"' && c != '\'' && c != '!' && c != '\\') {
      out += c;
    }
  }
  return out;
}

// Word-wraps a header line into remarks of at most kRemarkChars characters.
std::vector<std::string> remarks(const std::string& line) {
  std::vector<std::string> out;
  std::string current;
  std::size_t pos = 0;
  const std::string text = remark_text(line);
  while (pos < text.size()) {
    std::size_t end = text.find(' ', pos);
    if (end == std::string::npos) end = text.size();
    std::string word = text.substr(pos, end - pos);
    pos = end + 1;
    while (word.size() > kRemarkChars) {  // a hash: split it
      if (!current.empty()) out.push_back(current), current.clear();
      out.push_back(word.substr(0, kRemarkChars));
      word.erase(0, kRemarkChars);
    }
    if (word.empty()) continue;
    if (current.empty()) {
      current = word;
    } else if (current.size() + 1 + word.size() <= kRemarkChars) {
      current += " " + word;
    } else {
      out.push_back(current);
      current = word;
    }
  }
  if (!current.empty()) out.push_back(current);
  return out;
}

std::string padded(const std::string& number, std::size_t width) {
  return number.size() >= width ? number : std::string(width - number.size(), ' ') + number;
}

std::string mm(double value) { return padded(fixed(value, kMmDecimals), 10) + "  mm"; }
std::string deg(double radians) { return padded(degrees(radians, kDegDecimals), 10) + " deg"; }

}  // namespace

// A frame as three remarks that each fit the comment field: "UF1 X .. Y ..", "UF1 Z .. W ..",
// "UF1 P .. R ..".
std::vector<std::string> fanuc_frame_remarks(const std::string& label, const Eigen::Isometry3d& T) {
  const Eigen::Vector3d p = T.translation();
  const Eigen::Vector3d abc = kinematics::to_zyx(T.linear());
  return {label + " X " + fixed(p.x(), kMmDecimals) + " Y " + fixed(p.y(), kMmDecimals),
          label + " Z " + fixed(p.z(), kMmDecimals) + " W " + degrees(abc[2], kDegDecimals),
          label + " P " + degrees(abc[1], kDegDecimals) + " R " + degrees(abc[0], kDegDecimals)};
}

std::string FanucConfiguration::text() const {
  return std::string(1, flip) + " " + up + " " + front + ", " + std::to_string(turn1) + ", " +
         std::to_string(turn4) + ", " + std::to_string(turn6);
}

FanucConfiguration fanuc_configuration(const kinematics::Robot& robot, const kinematics::Joints& q) {
  // FORMATS.md: flip F / no flip N from the sign of J5; elbow up U / down D; wrist centre in
  // front of T / behind B J1; turn numbers floor((angle + 180 deg) / 360 deg) of J1, J4, J6.
  // F for J5 < 0 follows the other vendors (KUKA S bit 2, ABB cfx bit 0, both "A5 negative") and
  // Fanuc programs in the wild: tool pointing down with J4 = 0 (J5 = -90) reads 'F U T'. Up is
  // the elbow above the line from J2 to the wrist centre, seen facing the wrist centre, so it
  // mirrors with the shoulder (kinematics::configuration_index uses the same words). Not checked
  // against the R-30iB operator's manual: flagged in docs/programs.md.
  auto turn = [](double angle) { return static_cast<int>(std::floor((angle + kPi) / (2 * kPi))); };
  const ArmGeometry g = arm_geometry(robot, q);
  FanucConfiguration c;
  c.flip = g.axis5_negative ? 'F' : 'N';
  const bool up = g.wrist_behind_axis1 ? g.wrist_behind_lower_arm : !g.wrist_behind_lower_arm;
  c.up = up ? 'U' : 'D';
  c.front = g.wrist_behind_axis1 ? 'B' : 'T';
  c.turn1 = turn(q[0]);
  c.turn4 = turn(q[3]);
  c.turn6 = turn(q[5]);
  return c;
}

kinematics::Joints fanuc_controller_joints(const kinematics::Robot& robot,
                                           const kinematics::Joints& q) {
  // UNVERIFIED (FORMATS.md: "verify the exact rule against the robot's documentation before
  // relying on it"): a Fanuc controller measures J3 against the horizontal, so with J2 tilted
  // its J3 reads J3 + J2 of the OPW convention the trajectory uses. The one place this rule
  // lives; only the joint-represented start position P[1] needs it (Cartesian targets and their
  // CONFIG do not depend on how J3 is counted).
  kinematics::Joints c = q;
  if (robot.vendor == "fanuc") c[2] = q[2] + q[1];
  return c;
}

ProgramSet write_fanuc(const ProgramPlan& plan, const kinematics::Robot& robot,
                       const kinematics::Cell& cell, const ExportOptions& options,
                       const ProgramContext& context) {
  std::string prog_name = plan.name;
  std::transform(prog_name.begin(), prog_name.end(), prog_name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  const std::string output = "DO[" + std::to_string(options.glue_output) + "]";

  const int user_tool = options.fanuc_utool;
  const std::string utool = "UTOOL[" + std::to_string(user_tool) + "]";
  const std::string register_name = "PR[" + std::to_string(options.fanuc_tool_register);
  std::vector<std::string> notes = {
      "poses: UF " + std::to_string(kUserFrame) + " = the sole (part) frame (mm, deg); set it before running:"};
  for (const auto& remark : fanuc_frame_remarks("UF" + std::to_string(kUserFrame), cell.T_base_part)) {
    notes.push_back(remark);
  }
  notes.push_back("tool: " + tool_label(options) + ", set by this program: it OVERWRITES " + utool +
                  " (export.fanuc_utool) through " + register_name +
                  "] (export.fanuc_tool_register) with the TCP in the flange frame:");
  for (const auto& remark : fanuc_frame_remarks("UT" + std::to_string(user_tool), cell.T_flange_tcp)) {
    notes.push_back(remark);
  }
  const std::vector<double>& com = options.tool_com_mm;
  notes.push_back("payload: " + fixed(options.tool_mass_kg, 3) + " kg at " + fixed(com.at(0), 1) + " " +
                  fixed(com.at(1), 1) + " " + fixed(com.at(2), 1) +
                  " mm (flange frame); TP cannot set a payload schedule's values: enter them and select it");
  notes.insert(notes.end(), {
      "P[1] = start joints, P[n+2] = trajectory row n, CONFIG from the IK branch",
      "speed = chord / time step in whole mm/sec, CNT = 100 x blend / half the shorter move",
      "gun " + output + " via TB"});
  if (robot.vendor == "fanuc") {
    notes.push_back("J3 of P[1] in the controller's convention (J3 + J2): unverified");
  }
  const std::string flow_output = "AO[" + std::to_string(options.flow_output.index) + "]";
  const std::string flow = flow_note(plan, options, flow_output);
  if (!flow.empty()) notes.push_back(flow + ", set before each move whose value changes");
  std::vector<std::string> header = header_lines(plan, robot, cell, context, "Fanuc LS", notes, {}, false);

  std::vector<std::string> mn;
  for (const std::string& line : header) {
    for (const std::string& r : remarks(line)) mn.push_back("  !" + r + " ;");
  }
  // The register is made a Cartesian position (LPOS) before its elements X, Y, Z, W, P, R are set.
  const Eigen::Vector3d tcp = cell.T_flange_tcp.translation();
  const Eigen::Vector3d tcp_abc = kinematics::to_zyx(cell.T_flange_tcp.linear());
  mn.push_back("  " + register_name + "]=LPOS ;");
  const std::string elements[6] = {fixed(tcp.x(), kMmDecimals), fixed(tcp.y(), kMmDecimals),
                                   fixed(tcp.z(), kMmDecimals), degrees(tcp_abc[2], kDegDecimals),
                                   degrees(tcp_abc[1], kDegDecimals), degrees(tcp_abc[0], kDegDecimals)};
  for (int k = 0; k < 6; ++k) {
    mn.push_back("  " + register_name + "," + std::to_string(k + 1) + "]=" + elements[k] + " ;");
  }
  mn.push_back("  " + utool + "=" + register_name + "] ;");
  mn.push_back("  UFRAME_NUM=" + std::to_string(kUserFrame) + " ;");
  mn.push_back("  UTOOL_NUM=" + std::to_string(user_tool) + " ;");
  mn.push_back("  " + output + "=OFF ;");
  mn.push_back("J P[1] " + std::to_string(kStartPercent) + "% FINE    ;");
  const auto& rows = plan.rows;
  std::string flow_written;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ProgramRow& row = rows[i];
    if (!flow.empty() && flow_text(row, "fanuc") != flow_written) {
      flow_written = flow_text(row, "fanuc");
      mn.push_back("  " + flow_output + "=" + flow_written + " ;");
    }
    const long speed = std::max(1L, std::lround(row.speed_mm_s));
    std::string termination = "FINE";
    if (!row.stop) {
      const double room = 0.5 * std::min(row.chord_mm, rows[i + 1].chord_mm);
      const long cnt = room > 0 ? std::min(100L, std::lround(100 * options.blend_mm / room)) : 100L;
      termination = "CNT" + std::to_string(cnt);
    }
    std::string line = "L P[" + std::to_string(i + 2) + "] " + std::to_string(speed) + "mm/sec " +
                       termination;
    if (i == plan.gun_on.move) {
      line += " TB " + fixed(plan.gun_on.before_end_s, kTbDecimals) + "sec," + output + "=ON";
    } else if (i == plan.gun_off.move) {
      line += " TB " + fixed(plan.gun_off.before_end_s, kTbDecimals) + "sec," + output + "=OFF";
    }
    mn.push_back(line + "    ;");
  }
  mn.push_back("  " + output + "=OFF ;");  // in case the run was stepped past the TB
  if (!flow.empty()) mn.push_back("  " + flow_output + "=0 ;");

  std::vector<std::string> lines;
  lines.push_back("/PROG  " + prog_name);
  lines.push_back("/ATTR");
  lines.push_back("OWNER\t\t= MNEDITOR;");
  lines.push_back("COMMENT\t\t= \"solepath\";");
  lines.push_back("PROG_SIZE\t= 0;");
  lines.push_back("FILE_NAME\t= ;");
  lines.push_back("VERSION\t\t= 0;");
  lines.push_back("LINE_COUNT\t= " + std::to_string(mn.size()) + ";");
  lines.push_back("MEMORY_SIZE\t= 0;");
  lines.push_back("PROTECT\t\t= READ_WRITE;");
  lines.push_back("TCD:  STACK_SIZE\t= 0,");
  lines.push_back("      TASK_PRIORITY\t= 50,");
  lines.push_back("      TIME_SLICE\t= 0,");
  lines.push_back("      BUSY_LAMP_OFF\t= 0,");
  lines.push_back("      ABORT_REQUEST\t= 0,");
  lines.push_back("      PAUSE_REQUEST\t= 0;");
  lines.push_back("DEFAULT_GROUP\t= 1,*,*,*,*;");
  lines.push_back("CONTROL_CODE\t= 00000000 00000000;");
  lines.push_back("/MN");
  for (std::size_t k = 0; k < mn.size(); ++k) {
    lines.push_back(padded(std::to_string(k + 1), 4) + ":" + mn[k]);
  }
  lines.push_back("/POS");
  const std::string frames = "\tUF : " + std::to_string(kUserFrame) + ", UT : " +
                             std::to_string(user_tool) + ",";
  const kinematics::Joints q0 = fanuc_controller_joints(robot, rows.front().q);
  lines.push_back("P[1]{");
  lines.push_back("   GP1:");
  lines.push_back(frames);
  lines.push_back("\tJ1=" + deg(q0[0]) + ",\tJ2=" + deg(q0[1]) + ",\tJ3=" + deg(q0[2]) + ",");
  lines.push_back("\tJ4=" + deg(q0[3]) + ",\tJ5=" + deg(q0[4]) + ",\tJ6=" + deg(q0[5]));
  lines.push_back("};");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ProgramRow& row = rows[i];
    const Eigen::Vector3d p = row.T_part_tcp.translation();
    const Eigen::Vector3d abc = kinematics::to_zyx(row.T_part_tcp.linear());
    lines.push_back("P[" + std::to_string(i + 2) + "]{");
    lines.push_back("   GP1:");
    lines.push_back(frames + "\t\tCONFIG : '" + fanuc_configuration(robot, row.q).text() + "',");
    lines.push_back("\tX =" + mm(p.x()) + ",\tY =" + mm(p.y()) + ",\tZ =" + mm(p.z()) + ",");
    lines.push_back("\tW =" + deg(abc[2]) + ",\tP =" + deg(abc[1]) + ",\tR =" + deg(abc[0]));
    lines.push_back("};");
  }
  lines.push_back("/END");

  std::string text;
  for (const std::string& line : lines) text += line + kEol;
  ProgramSet set;
  set.format = "fanuc";
  set.files.push_back({plan.name + ".ls", text});
  return set;
}

}  // namespace solepath::io::detail
