// Robot programs: options, program names, the plan every writer formats (all safety checks),
// configuration data from the IK branch, and the dispatch to the four writers.
#include "solepath/io/programs.hpp"

#include "program_writers.hpp"
#include "solepath/kinematics/rotation.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace solepath::io {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadToDeg = 180.0 / kPi;

constexpr std::array<std::string_view, 4> kFormats = {"krl", "rapid", "urscript", "fanuc"};

// KRL allows 24 characters in a name (KUKA System Software 8, Expert Programming, "Names");
// RAPID 32, URScript more, Fanuc R-30iB 36 (R-30iA before V7.70: 8 - set export.name short).
constexpr std::size_t kMaxIdentifier = 24;

// Words a program name must not be in any of the four languages (compared without case: KRL,
// RAPID and Fanuc ignore case), plus the names the writers give their own data and routines.
constexpr std::string_view kReserved[] = {
    // KRL
    "def", "end", "defdat", "enddat", "deffct", "endfct", "decl", "global", "public", "if",
    "then", "else", "endif", "for", "endfor", "while", "endwhile", "loop", "endloop", "repeat",
    "until", "switch", "case", "default", "endswitch", "goto", "halt", "wait", "sec", "ptp",
    "lin", "circ", "trigger", "when", "distance", "delay", "do", "int", "real", "bool", "char",
    "struc", "enum", "signal", "continue", "exit", "return", "interrupt",
    // RAPID
    "module", "endmodule", "proc", "endproc", "func", "endfunc", "trap", "endtrap", "const",
    "pers", "var", "local", "task", "test", "endtest", "from", "step", "main",
    // URScript (def, end, if, else, while, for, return above)
    "elif", "thread", "run", "kill", "true", "false",
    // the writers' own names (and below, their numbered ones: XPn, pn, spdn)
    "gun_on", "gun_off", "gun_on_thread", "gun_off_thread", "xjstart", "jstart", "tgun", "wsole",
    "doglue", "zblend", "trgunon", "trgunoff"};
constexpr std::string_view kNumberedNames[] = {"xp", "p", "spd"};

bool is_reserved(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (std::find(std::begin(kReserved), std::end(kReserved), lower) != std::end(kReserved)) {
    return true;
  }
  for (std::string_view prefix : kNumberedNames) {
    if (lower.size() > prefix.size() && lower.compare(0, prefix.size(), prefix) == 0 &&
        lower.find_first_not_of("0123456789", prefix.size()) == std::string::npos) {
      return true;
    }
  }
  return false;
}

bool is_known_format(std::string_view format) {
  return std::find(kFormats.begin(), kFormats.end(), format) != kFormats.end();
}

std::string number(double value) {
  // For messages only; full precision is not the point there.
  if (!std::isfinite(value)) return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value,
                                    std::chars_format::general, 6);
  return std::string(buffer, result.ptr);
}

}  // namespace

// ---- options ----------------------------------------------------------------------------------

void ExportOptions::validate() const {
  options::check_fields(*this);
  for (std::size_t i = 0; i < formats.size(); ++i) {
    if (!is_known_format(formats[i])) {
      throw std::invalid_argument("formats[" + std::to_string(i) + "] = '" + formats[i] +
                                  "': must be krl, rapid, urscript or fanuc");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (formats[j] == formats[i]) {
        throw std::invalid_argument("formats[" + std::to_string(i) + "] = '" + formats[i] +
                                    "': listed twice");
      }
    }
  }
  for (const std::string& format : formats) {
    const detail::OutputRange range = detail::output_range(format);
    if (glue_output < range.lowest || glue_output > range.highest) {
      throw std::invalid_argument("glue_output = " + std::to_string(glue_output) + ": " + format +
                                  " accepts outputs " + std::to_string(range.lowest) + " to " +
                                  std::to_string(range.highest));
    }
  }
  if (!name.empty()) {
    try {
      program_identifier(name);
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument("name = '" + detail::ascii_text(name) +
                                  "': has no letter or digit, so no program name can be made of it");
    }
  }
}

std::vector<std::string> default_formats(const kinematics::Robot& robot) {
  if (robot.vendor == "kuka") return {"krl"};
  if (robot.vendor == "abb") return {"rapid"};
  if (robot.vendor == "fanuc") return {"fanuc"};
  if (detail::is_universal_robot(robot)) return {"urscript"};
  // No vendor (the paper's arm), or one without a writer (Staubli): every format, so each can be
  // inspected; the URScript then says it is a format demonstration.
  return {kFormats.begin(), kFormats.end()};
}

std::string program_identifier(const std::string& stem) {
  std::string id;
  for (unsigned char c : stem) {
    const bool word = (c < 128 && std::isalnum(c)) != 0;
    if (word) {
      id += static_cast<char>(c);
    } else if (!id.empty() && id.back() != '_') {
      id += '_';  // any run of other characters (spaces, '-', UTF-8 bytes) becomes one '_'
    }
  }
  while (!id.empty() && id.back() == '_') id.pop_back();
  if (id.empty()) {
    throw std::invalid_argument("program name '" + detail::ascii_text(stem) +
                                "' has no letter or digit: no identifier can be made of it "
                                "(set export.name)");
  }
  // Every language wants a letter first.
  if (std::isdigit(static_cast<unsigned char>(id.front()))) id = "p_" + id;
  if (id.size() > kMaxIdentifier) id.resize(kMaxIdentifier);
  while (id.back() == '_') id.pop_back();
  if (is_reserved(id)) {
    const std::string suffix = "_prog";
    if (id.size() + suffix.size() > kMaxIdentifier) id.resize(kMaxIdentifier - suffix.size());
    id += suffix;
  }
  return id;
}

namespace detail {

// ---- formatting --------------------------------------------------------------------------------

std::string fixed(double value, int decimals) {
  if (!std::isfinite(value)) {
    throw std::runtime_error("cannot write the number " + number(value) +
                             " into a program");
  }
  // 1e15 mm is far beyond any cell; the buffer then never overflows.
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value,
                                    std::chars_format::fixed, decimals);
  if (result.ec != std::errc() || std::abs(value) > 1e15) {
    throw std::runtime_error("the number " + number(value) + " is too large for a program");
  }
  std::string text(buffer, result.ptr);
  // A negative number that rounds to zero prints as "-0.000"; controllers accept it, but it is
  // noise in a diff and in a read-back.
  if (text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}

std::string degrees(double radians, int decimals) { return fixed(radians * kRadToDeg, decimals); }

std::string ascii_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (unsigned char c : text) out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  return out;
}

std::string pose_text(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d p = T.translation();
  const Eigen::Vector3d abc = kinematics::to_zyx(T.linear());
  return "X " + fixed(p.x(), kMmDecimals) + " Y " + fixed(p.y(), kMmDecimals) + " Z " +
         fixed(p.z(), kMmDecimals) + " mm, A " + degrees(abc[0], kDegDecimals) + " B " +
         degrees(abc[1], kDegDecimals) + " C " + degrees(abc[2], kDegDecimals) + " deg";
}

bool is_universal_robot(const kinematics::Robot& robot) {
  return robot.vendor == "ur" || robot.vendor == "universal_robots";
}

OutputRange output_range(std::string_view format) {
  // KUKA KSS 8: $OUT[1..8192] (KRC4); Fanuc DO[n] from 1 (the upper end depends on the I/O
  // assignment; 32767 is the largest index a TP instruction takes); URScript
  // set_digital_out(n, b): n in [0:7], the control box's standard outputs (URScript manual);
  // RAPID addresses signals by name, and the writer names it do<n>.
  if (format == "krl") return {1, 8192};
  if (format == "fanuc") return {1, 32767};
  if (format == "urscript") return {0, 7};
  return {0, 32767};
}

// ---- the plan ----------------------------------------------------------------------------------

namespace {

// A trajectory row whose FK misses its planned pose by more than this has joints that do not
// belong to it: its configuration data would describe a different arm pose. The IK stage reaches
// 1e-6 mm; this is ten times the printed precision, far below anything that matters physically.
constexpr double kReachToleranceMm = 0.01;
constexpr double kReachToleranceRad = 0.01 / kRadToDeg;

// Rows closer than this carry no direction of travel, so no speed of their own (row 0 is the
// joint move's target and the start of the first Cartesian move).
constexpr double kMinChordMm = 1e-6;

// Speed of a move when the trajectory gives none at all (a single row).
constexpr double kFallbackSpeedMmS = 10;

// Slack for comparing switch times with row times (s).
constexpr double kTimeSlack = 1e-9;

std::string row_label(std::size_t i, kinematics::Segment segment) {
  return "row " + std::to_string(i) + " (" + kinematics::to_string(segment) + ")";
}

bool finite(const Eigen::Isometry3d& T) { return T.matrix().allFinite(); }

GunSwitch place_switch(const std::vector<ProgramRow>& rows, double t_switch, const char* what,
                       double lead_ms, std::size_t target_row) {
  GunSwitch s;
  if (t_switch < rows.front().t - kTimeSlack) {
    throw std::runtime_error("" + std::string(what) + " = " + number(lead_ms) +
                             " ms is longer than the " + number(rows[target_row].t - rows.front().t) +
                             " s of motion before " + row_label(target_row, rows[target_row].segment) +
                             ": the gun cannot switch that early");
  }
  std::size_t j = 0;
  while (j < target_row && rows[j].t < t_switch - kTimeSlack) ++j;
  s.move = j;
  s.before_end_s = std::max(0.0, rows[j].t - t_switch);
  if (j == 0) s.before_end_s = 0;
  s.before_end_s = std::min(s.before_end_s, rows[j].dt);
  s.after_start_s = std::max(0.0, rows[j].dt - s.before_end_s);
  s.before_end_mm = s.before_end_s * rows[j].speed_mm_s;
  return s;
}

}  // namespace

ProgramPlan plan_program(const kinematics::Trajectory& trajectory, const kinematics::Robot& robot,
                         const kinematics::Cell& cell, const ExportOptions& options,
                         const std::string& name) {
  ProgramPlan plan;
  plan.name = name;
  const auto& points = trajectory.points;
  if (points.empty()) throw std::runtime_error("the trajectory has no points");
  if (!finite(cell.T_base_part) || !finite(cell.T_flange_tcp)) {
    throw std::runtime_error("the cell's part or tool pose is not finite");
  }

  std::vector<std::string> problems;  // may be written anyway with export.force
  const Eigen::Isometry3d T_part_base = cell.T_base_part.inverse();
  const bool check_reach = !is_universal_robot(robot);  // forward_kinematics is the OPW model

  bool any_process = false;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const kinematics::TrajectoryPoint& point = points[i];
    const std::string label = row_label(i, point.segment);
    if (!std::isfinite(point.t) || !finite(point.T_base_tcp) ||
        !std::all_of(point.q.begin(), point.q.end(), [](double v) { return std::isfinite(v); })) {
      throw std::runtime_error("" + label + " has a time, pose or joint that is not finite");
    }
    if (i > 0 && !(point.t > points[i - 1].t)) {
      throw std::runtime_error("" + label + " has t = " + number(point.t) +
                               " s, not after the previous row's " + number(points[i - 1].t) + " s");
    }
    for (std::size_t j = 0; j < 6; ++j) {
      if (point.q[j] < robot.lower[j] || point.q[j] > robot.upper[j]) {
        problems.push_back(label + ": joint " + std::to_string(j + 1) + " = " +
                           fixed(point.q[j] * kRadToDeg, 3) + " deg is outside its limits [" +
                           fixed(robot.lower[j] * kRadToDeg, 3) + ", " +
                           fixed(robot.upper[j] * kRadToDeg, 3) + "] deg");
      }
    }
    if (check_reach) {
      const Eigen::Isometry3d T_fk = kinematics::forward_kinematics(robot, point.q) * cell.T_flange_tcp;
      const double error_mm = (T_fk.translation() - point.T_base_tcp.translation()).norm();
      const double error_rad =
          kinematics::rotation_angle_between(T_fk.linear(), point.T_base_tcp.linear());
      if (!(error_mm <= kReachToleranceMm && error_rad <= kReachToleranceRad)) {
        problems.push_back(label + ": the planned joints reach " + fixed(error_mm, 3) + " mm and " +
                           fixed(error_rad * kRadToDeg, 3) +
                           " deg away from the planned pose (wrong configuration data)");
      }
    }

    ProgramRow row;
    row.segment = point.segment;
    row.t = point.t;
    row.T_base_tcp = point.T_base_tcp;
    row.T_part_tcp = T_part_base * point.T_base_tcp;
    row.q = point.q;
    if (i > 0) {
      row.dt = point.t - points[i - 1].t;
      row.chord_mm = (point.T_base_tcp.translation() - points[i - 1].T_base_tcp.translation()).norm();
    }
    if (point.segment == kinematics::Segment::process) {
      if (!any_process) plan.first_process = i;
      plan.last_process = i;
      any_process = true;
    }
    plan.rows.push_back(row);
  }
  if (!any_process) throw std::runtime_error("the trajectory has no process rows");

  if (!problems.empty()) {
    if (!options.force) {
      std::string message = problems.front();
      if (problems.size() > 1) message += " (and " + std::to_string(problems.size() - 1) + " more)";
      throw std::runtime_error(message + "; no program written (export.force writes it anyway)");
    }
    constexpr std::size_t kListed = 10;
    for (std::size_t k = 0; k < std::min(problems.size(), kListed); ++k) {
      plan.warnings.push_back(problems[k]);
    }
    if (problems.size() > kListed) {
      plan.warnings.push_back("... and " + std::to_string(problems.size() - kListed) + " more");
    }
  }

  // Speeds: chord / dt reproduces the trajectory's timing with constant speed on each move.
  // A row without a chord of its own (row 0, a pure reorientation) takes its neighbour's.
  auto& rows = plan.rows;
  std::vector<bool> has_speed(rows.size(), false);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].chord_mm > kMinChordMm) {
      rows[i].speed_mm_s = rows[i].chord_mm / rows[i].dt;
      has_speed[i] = true;
    }
  }
  const auto first_known = std::find(has_speed.begin(), has_speed.end(), true);
  double carried = first_known == has_speed.end()
                       ? kFallbackSpeedMmS
                       : rows[static_cast<std::size_t>(first_known - has_speed.begin())].speed_mm_s;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (has_speed[i]) {
      carried = rows[i].speed_mm_s;
    } else {
      rows[i].speed_mm_s = carried;
    }
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i].stop = i == 0 || i + 1 == rows.size() || options.blend_mm == 0;
  }

  // Gun on: lead before the first process point; off: lead before the last.
  const double t_on = rows[plan.first_process].t - options.gun_on_lead_ms / 1000.0;
  const double t_off = rows[plan.last_process].t - options.gun_off_lead_ms / 1000.0;
  plan.gun_on = place_switch(rows, t_on, "gun_on_lead_ms", options.gun_on_lead_ms, plan.first_process);
  plan.gun_off = place_switch(rows, t_off, "gun_off_lead_ms", options.gun_off_lead_ms, plan.last_process);
  if (!(plan.gun_off.move > plan.gun_on.move)) {
    throw std::runtime_error("the gun would switch off (gun_off_lead_ms = " +
                             number(options.gun_off_lead_ms) + ") on or before the move where it " +
                             "switches on: the process segment is too short for these lead times");
  }
  return plan;
}

std::vector<std::string> header_lines(const ProgramPlan& plan, const kinematics::Robot& robot,
                                      const kinematics::Cell& cell, const ProgramContext& context,
                                      std::string_view language,
                                      const std::vector<std::string>& notes,
                                      const std::vector<std::string>& banner, bool frames_as_abc) {
  auto given = [](const std::string& text) { return text.empty() ? std::string("-") : ascii_text(text); };
  std::vector<std::string> lines;
  lines.push_back("solepath " + given(context.version) + ": glue bead along the sole rim, " +
                  std::string(language));
  for (const auto* warnings : {&context.warnings, &plan.warnings}) {
    for (const std::string& warning : *warnings) {
      lines.push_back("WARNING (export.force): " + ascii_text(warning));
    }
  }
  for (const std::string& line : banner) lines.push_back(line);
  lines.push_back("input: " + given(context.input_name));
  lines.push_back("input sha256: " + given(context.input_sha256));
  lines.push_back("config hash: " + given(context.config_hash));
  std::string robot_line = "robot: " + given(robot.name);
  robot_line += robot.vendor.empty() ? " (no vendor" : " (" + ascii_text(robot.vendor);
  robot_line += robot.verified ? ", parameters verified)" : ", parameters unverified)";
  lines.push_back(robot_line);
  if (frames_as_abc) {
    lines.push_back("tool, TCP in the flange frame: " + pose_text(cell.T_flange_tcp));
    lines.push_back("work object, sole (part) frame in the robot base frame: " +
                    pose_text(cell.T_base_part));
  }
  lines.push_back("rows: " + std::to_string(plan.rows.size()) + " Cartesian moves, one per " +
                  "trajectory.csv row in order, process rows " + std::to_string(plan.first_process) +
                  " to " + std::to_string(plan.last_process));
  for (const std::string& note : notes) lines.push_back(note);
  return lines;
}

// ---- configuration data ----------------------------------------------------------------------

namespace {

// Wrapped to [-pi, pi): KUKA counts A5 = -180 deg as negative and +180 as positive.
double wrap_half_open(double angle) {
  double a = std::fmod(angle + kPi, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}

}  // namespace

ArmGeometry arm_geometry_of_configuration(int index, const kinematics::Joints& q) {
  // index = 4 shoulder + 2 elbow + wrist (kinematics::configuration_index). Behind the lower arm
  // is elbow down in front of axis 1 and elbow up behind it: the configuration's words mirror
  // with the shoulder, the vendors' bits do not.
  ArmGeometry g;
  const bool back = (index & 4) != 0, down = (index & 2) != 0;
  g.wrist_behind_axis1 = back;
  g.wrist_behind_lower_arm = down != back;
  g.axis5_negative = wrap_half_open(q[4]) < 0;
  return g;
}

ArmGeometry arm_geometry(const kinematics::Robot& robot, const kinematics::Joints& q) {
  if (robot.kinematic_class == kinematics::KinematicClass::ur) {
    // No spherical wrist and no OPW lengths: the same facts from UR's own configuration test.
    return arm_geometry_of_configuration(kinematics::configuration_index(robot, q), q);
  }
  ArmGeometry g;
  const kinematics::Joints m = kinematics::to_model_joints(robot, q);
  g.axis5_negative = wrap_half_open(q[4]) < 0;
  // Wrist centre behind axis 1: KUKA's definition (System Software 8 operating and programming
  // instructions, "Status"): the wrist root point's x in the A1 coordinate system (the base frame
  // turned with axis 1) is negative. The arm's forward direction in the base is (cos, sin) of the
  // model's joint 1, whatever the sign convention of the robot's A1.
  const Eigen::Isometry3d T_base_flange = kinematics::forward_kinematics(robot, q);
  const Eigen::Vector3d wrist_centre =
      T_base_flange.translation() - robot.opw.c4 * T_base_flange.linear().col(2);
  g.wrist_behind_axis1 = wrist_centre.x() * std::cos(m[0]) + wrist_centre.y() * std::sin(m[0]) < 0;
  // The line from axis 2 to axis 3 is the lower arm (ABB's word; KUKA's link A2-A3). In the arm
  // plane the wrist centre sits at angle gamma = q3 + psi3 from it, psi3 = atan2(a2, c3) the
  // A3-A4 offset; sin(gamma) < 0 puts it behind (ABB cfx), i.e. KUKA's A3 < phi with
  // phi = -psi3 (KSS 8, "Status": bit 1, "the angle phi depends on the offset between A3 and
  // A4"), and Siemens' "elbow down" for the same definition (SINUMERIK programming manual
  // 12/2019, 3.9 "STAT": bit 1 = 0 for A3 < 0 on robots whose axes 3 and 4 intersect).
  const double gamma = m[2] + std::atan2(robot.opw.a2, robot.opw.c3);
  g.wrist_behind_lower_arm = std::sin(gamma) < 0;
  return g;
}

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

}  // namespace detail

// ---- dispatch ----------------------------------------------------------------------------------

std::vector<ProgramSet> make_programs(const kinematics::Trajectory& trajectory,
                                      const kinematics::Robot& robot,
                                      const kinematics::Cell& cell, const ExportOptions& options,
                                      const std::string& name, const ProgramContext& context) {
  options.validate();
  const std::vector<std::string> formats =
      options.formats.empty() ? default_formats(robot) : options.formats;
  for (const std::string& format : formats) {
    if (!is_known_format(format)) {
      throw std::invalid_argument("formats: unknown format '" + format +
                                  "': must be krl, rapid, urscript or fanuc");
    }
    const detail::OutputRange range = detail::output_range(format);
    if (options.glue_output < range.lowest || options.glue_output > range.highest) {
      throw std::invalid_argument("glue_output = " + std::to_string(options.glue_output) + ": " +
                                  format + " (the format of robot " + robot.name +
                                  ") accepts outputs " + std::to_string(range.lowest) + " to " +
                                  std::to_string(range.highest));
    }
  }
  // export.name wins over the name the caller derived from the mesh file.
  const std::string identifier = program_identifier(options.name.empty() ? name : options.name);
  const detail::ProgramPlan plan = detail::plan_program(trajectory, robot, cell, options, identifier);

  std::vector<ProgramSet> sets;
  for (const std::string& format : formats) {
    if (format == "krl") sets.push_back(detail::write_krl(plan, robot, cell, options, context));
    if (format == "rapid") sets.push_back(detail::write_rapid(plan, robot, cell, options, context));
    if (format == "urscript") sets.push_back(detail::write_urscript(plan, robot, cell, options, context));
    if (format == "fanuc") sets.push_back(detail::write_fanuc(plan, robot, cell, options, context));
  }
  return sets;
}

}  // namespace solepath::io
