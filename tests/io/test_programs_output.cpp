// Robot programs read back. Trajectories are built here by hand (poses on an arc with a tilted,
// turning tool, joints from the kinematics IK), written by make_programs, and parsed by small
// readers that know only each vendor's published format: the rotation of every target is
// rebuilt from the vendor's own definition with elementary matrices typed in below (never the
// writers' conversions), so a wrong Euler order or quaternion convention fails here. Also: the
// syntax rules the controllers enforce, the gun switch points, the timing, the safety checks.
#include "solepath/io/programs.hpp"
#include "solepath/kinematics/robot.hpp"
#include "test_common.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace solepath::io {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using kinematics::Segment;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

// ---- rotations from the vendors' definitions, by hand ------------------------------------------

Matrix3d rot_x(double a) {
  Matrix3d R;
  R << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return R;
}
Matrix3d rot_y(double a) {
  Matrix3d R;
  R << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return R;
}
Matrix3d rot_z(double a) {
  Matrix3d R;
  R << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return R;
}

// ABB: [q1 q2 q3 q4] = [w x y z] of a unit quaternion; the standard matrix of a unit quaternion.
Matrix3d from_wxyz(double w, double x, double y, double z) {
  Matrix3d R;
  R << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),  //
      2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),   //
      2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
  return R;
}

// UR: r = theta k; Rodrigues' formula R = I + sin(theta) K + (1 - cos(theta)) K^2.
Matrix3d from_rotvec(const Vector3d& r) {
  const double theta = r.norm();
  if (theta == 0) return Matrix3d::Identity();
  const Vector3d k = r / theta;
  Matrix3d K;
  K << 0, -k.z(), k.y(), k.z(), 0, -k.x(), -k.y(), k.x(), 0;
  return Matrix3d::Identity() + std::sin(theta) * K + (1 - std::cos(theta)) * K * K;
}

// ---- text helpers ---------------------------------------------------------------------------------

double to_number(const std::string& text) {
  double value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size()) {
    throw std::runtime_error("not a number: '" + text + "'");
  }
  return value;
}

std::vector<double> numbers(const std::string& comma_list) {
  std::vector<double> out;
  std::stringstream in(comma_list);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto first = item.find_first_not_of(" \t");
    const auto last = item.find_last_not_of(" \t");
    out.push_back(to_number(item.substr(first, last - first + 1)));
  }
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  return first == std::string::npos ? "" : s.substr(first);
}

// "p" + index (a helper: GCC 12 warns falsely on a short literal + std::to_string).
std::string indexed(const char* prefix, std::size_t i) {
  std::string s(prefix);
  s += std::to_string(i);
  return s;
}

const ProgramFile& file_named(const std::vector<ProgramSet>& sets, const std::string& format,
                              const std::string& suffix) {
  for (const ProgramSet& set : sets) {
    if (set.format != format) continue;
    for (const ProgramFile& file : set.files) {
      if (file.file_name.size() >= suffix.size() &&
          file.file_name.compare(file.file_name.size() - suffix.size(), suffix.size(), suffix) == 0) {
        return file;
      }
    }
  }
  throw std::runtime_error("no " + format + " file ending in " + suffix);
}

// ---- test trajectories ---------------------------------------------------------------------------

struct Case {
  kinematics::Robot robot;
  kinematics::Cell cell;
  kinematics::Trajectory trajectory;
};

kinematics::Robot opw_robot(const char* name, const char* vendor, kinematics::OpwParameters opw,
                            kinematics::Joints offsets, std::array<int, 6> signs) {
  kinematics::Robot robot;
  robot.name = name;
  robot.vendor = vendor;
  robot.opw = opw;
  robot.offsets = offsets;
  robot.signs = signs;
  robot.lower = {-170 * kDeg, -190 * kDeg, -170 * kDeg, -350 * kDeg, -130 * kDeg, -540 * kDeg};
  robot.upper = {170 * kDeg, 190 * kDeg, 170 * kDeg, 350 * kDeg, 130 * kDeg, 540 * kDeg};
  robot.max_speed.fill(1);
  robot.max_accel.fill(1);
  return robot;
}

// FORMATS.md's parameter sets.
kinematics::Robot kr6() {
  return opw_robot("kuka_kr6_r700", "kuka", {25, -35, 0, 400, 315, 365, 80},
                   {0, -90 * kDeg, 0, 0, 0, 0}, {-1, 1, 1, -1, 1, -1});
}
kinematics::Robot irb2400() {
  return opw_robot("abb_irb2400", "abb", {100, -135, 0, 615, 705, 755, 85},
                   {0, 0, -90 * kDeg, 0, 0, 0}, {1, 1, 1, 1, 1, 1});
}
kinematics::Robot r2000ib() {
  return opw_robot("fanuc_r2000ib", "fanuc", {720, -225, 0, 600, 1075, 1280, 235},
                   {0, 0, -90 * kDeg, 0, 0, 0}, {1, 1, 1, 1, 1, 1});
}

Isometry3d pose(const Vector3d& p, const Matrix3d& R) {
  Isometry3d T = Isometry3d::Identity();
  T.linear() = R;
  T.translation() = p;
  return T;
}

// Joints for a TCP pose on configuration `branch` of inverse_kinematics, with joints 4 and 6 moved
// by whole turns to stay near the previous row (as a branch search would).
kinematics::Joints solve(const Case& c, const Isometry3d& T_base_tcp, int branch,
                         const std::optional<kinematics::Joints>& previous) {
  const auto solutions =
      kinematics::inverse_kinematics(c.robot, T_base_tcp * c.cell.T_flange_tcp.inverse());
  kinematics::Joints q = solutions[static_cast<std::size_t>(branch)];
  if (!std::isfinite(q[0])) throw std::runtime_error("test pose out of reach");
  if (previous) {
    for (std::size_t j : {3u, 5u}) {
      while (q[j] - (*previous)[j] > kPi) q[j] -= 2 * kPi;
      while (q[j] - (*previous)[j] < -kPi) q[j] += 2 * kPi;
    }
  }
  return q;
}

void add_row(Case& c, Segment segment, double t, const Isometry3d& T_part_tcp, int branch) {
  kinematics::TrajectoryPoint point;
  point.segment = segment;
  point.t = t;
  point.T_base_tcp = c.cell.T_base_part * T_part_tcp;
  std::optional<kinematics::Joints> previous;
  if (!c.trajectory.points.empty()) previous = c.trajectory.points.back().q;
  point.q = solve(c, point.T_base_tcp, branch, previous);
  c.trajectory.points.push_back(point);
}

// A bead on an arc of `sweep` around the part origin: tool z into the part (down), x along the
// travel, leaning 15 deg forward; three approach rows 10 mm apart above the first point at
// 50 mm/s, process rows 4 mm apart at 40 mm/s (0.1 s each), three retract rows. The part frame is
// turned and tilted against the base, the tool against the flange, so no angle is trivial.
Case arc_case(kinematics::Robot robot, const Vector3d& part_origin, int branch = 0,
              double radius = 60, double sweep = 240 * kDeg) {
  Case c;
  c.robot = std::move(robot);
  c.cell.T_base_part = pose(part_origin, rot_z(20 * kDeg) * rot_x(5 * kDeg));
  c.cell.T_flange_tcp = pose({5, -3, 120}, rot_y(15 * kDeg) * rot_z(30 * kDeg));
  auto tool_at = [&](double theta, double lift) {
    const Vector3d p(radius * std::cos(theta), radius * std::sin(theta), lift);
    return pose(p, rot_z(theta + kPi / 2) * rot_y(-15 * kDeg) * rot_x(kPi));
  };
  const double spacing = 4;
  const int n = static_cast<int>(std::floor(sweep * radius / spacing));
  const double step = spacing / radius;
  const double chord = 2 * radius * std::sin(step / 2);
  double t = 0;
  for (int k = 3; k >= 1; --k) {
    add_row(c, Segment::approach, t, tool_at(0, 10.0 * k), branch);
    t += 10.0 / 50;
  }
  for (int i = 0; i <= n; ++i) {
    add_row(c, Segment::process, t, tool_at(i * step, 0), branch);
    t += chord / 40;
  }
  t -= chord / 40;
  for (int k = 1; k <= 3; ++k) {
    t += 10.0 / 50;
    add_row(c, Segment::retract, t, tool_at(n * step, 10.0 * k), branch);
  }
  return c;
}

Case kuka_case() { return arc_case(kr6(), {420, -40, 150}); }
Case abb_case() { return arc_case(irb2400(), {900, 100, 500}); }
Case fanuc_case() { return arc_case(r2000ib(), {1600, 200, 300}); }

// Rotations at the converters' singular points, as part-frame poses of the TCP: B = +-90 deg
// (KUKA/Fanuc; the tool's x axis along the part's -z or +z), rotations of exactly and nearly
// 180 deg (quaternion w = 0, rotation vector of length pi), and the identity. The part frame is
// only translated, so the same rotations reach URScript's base-frame poses too.
Case singular_case() {
  Case c;
  c.robot = r2000ib();
  c.cell.T_base_part = pose({1500, -100, 700}, Matrix3d::Identity());
  const std::vector<Matrix3d> rotations = {
      rot_x(kPi),                                      // 180 deg about x: tool straight down
      rot_x(kPi - 1e-7),                               // just short of 180 deg
      rot_z(0.3) * rot_x(kPi),                         // 180 deg about a tilted axis
      rot_z(kPi) * rot_y(kPi / 2) * rot_x(0.4),        // B = +90 exactly
      rot_z(-0.7) * rot_y(-kPi / 2) * rot_x(0.2),      // B = -90 exactly
      rot_z(0.2) * rot_y(kPi / 2 - 1e-9) * rot_x(1.1),  // B a hair below 90
      rot_y(kPi / 2) * rot_x(kPi - 1e-9),              // near 180 and B = 90 together
      rot_y(kPi / 2),                                  // tool horizontal
      rot_y(kPi / 2) * rot_z(kPi),                     // B = 90 reached with a turned tool
  };
  double t = 0;
  for (std::size_t i = 0; i < rotations.size(); ++i) {
    const Segment segment = i == 0 ? Segment::approach
                            : i + 1 == rotations.size() ? Segment::retract
                                                        : Segment::process;
    add_row(c, segment, t, pose({0, 30.0 * static_cast<double>(i), 0}, rotations[i]), 0);
    t += 1.0;
  }
  return c;
}

ProgramContext context() {
  ProgramContext ctx;
  ctx.version = "9.8.7";
  ctx.input_name = "paper_sole.stl";
  ctx.input_sha256 = "0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef";
  ctx.config_hash = "fedcba9876543210fedcba9876543210fedcba9876543210fedcba9876543210";
  return ctx;
}

ExportOptions all_formats() {
  ExportOptions options;
  options.formats = {"krl", "rapid", "urscript", "fanuc"};
  return options;
}

Isometry3d part_pose(const Case& c, std::size_t row) {
  return c.cell.T_base_part.inverse() * c.trajectory.points[row].T_base_tcp;
}

void expect_pose(const Isometry3d& expected, const Vector3d& p, const Matrix3d& R,
                 const std::string& where) {
  EXPECT_LE((p - expected.translation()).norm(), test::tol::program_mm) << where;
  EXPECT_LE(test::rotation_angle(R, expected.linear()), test::tol::program_deg * kDeg) << where;
}

// ---- KRL reader ------------------------------------------------------------------------------

struct KrlTarget {
  Vector3d p;
  Matrix3d R;
  int s = 0, t = 0;
};
struct KrlProgram {
  std::map<std::string, KrlTarget> targets;
  std::vector<double> start_deg;
  std::vector<std::string> moves;        // LIN targets in order
  std::vector<double> speed_m_s;         // $VEL.CP in force at each LIN
  std::vector<bool> approximated;        // C_DIS
  std::map<std::size_t, std::vector<std::string>> triggers;  // before LIN number k
};

KrlProgram read_krl(const std::string& src, const std::string& dat) {
  KrlProgram program;
  const std::regex e6pos(
      R"(^DECL E6POS (\w+)=\{X ([^,]+),Y ([^,]+),Z ([^,]+),A ([^,]+),B ([^,]+),C ([^,]+),S (\d+),T (\d+),E1 0\.0,E2 0\.0,E3 0\.0,E4 0\.0,E5 0\.0,E6 0\.0\}$)");
  const std::regex e6axis(
      R"(^DECL E6AXIS XJSTART=\{A1 ([^,]+),A2 ([^,]+),A3 ([^,]+),A4 ([^,]+),A5 ([^,]+),A6 ([^,]+),E1 .*\}$)");
  std::smatch m;
  for (const std::string& line : lines_of(dat)) {
    if (std::regex_match(line, m, e6pos)) {
      KrlTarget target;
      target.p = {to_number(m[2]), to_number(m[3]), to_number(m[4])};
      // KUKA: A about z, then B about the new y, then C about the new x: R = Rz(A) Ry(B) Rx(C).
      target.R = rot_z(to_number(m[5]) * kDeg) * rot_y(to_number(m[6]) * kDeg) *
                 rot_x(to_number(m[7]) * kDeg);
      target.s = std::stoi(m[8]);
      target.t = std::stoi(m[9]);
      program.targets[m[1]] = target;
    } else if (std::regex_match(line, m, e6axis)) {
      for (int j = 1; j <= 6; ++j) program.start_deg.push_back(to_number(m[j]));
    }
  }
  const std::regex lin(R"(^LIN (\w+)( C_DIS)?$)");
  const std::regex vel(R"(^\$VEL\.CP=(\S+)$)");
  double speed = 0;
  for (const std::string& line : lines_of(src)) {
    if (std::regex_match(line, m, vel)) speed = to_number(m[1]);
    if (line.rfind("TRIGGER", 0) == 0) program.triggers[program.moves.size()].push_back(line);
    if (std::regex_match(line, m, lin)) {
      program.moves.push_back(m[1]);
      program.speed_m_s.push_back(speed);
      program.approximated.push_back(m[2].matched);
    }
  }
  return program;
}

// ---- RAPID reader ------------------------------------------------------------------------------

struct RapidTarget {
  Vector3d p;
  Matrix3d R;
  std::vector<double> q;
  std::vector<double> conf;
};
struct RapidProgram {
  std::map<std::string, RapidTarget> targets;
  std::map<std::string, double> speeds;  // speeddata name -> v_tcp
  std::vector<std::string> moves, move_speeds, move_zones;
  std::map<std::size_t, std::string> triggio;  // before move k
  std::vector<double> start_deg;
};

RapidProgram read_rapid(const std::string& text) {
  RapidProgram program;
  const std::regex robtarget(
      R"(^\s*LOCAL CONST robtarget (\w+) := \[\[([^\]]*)\],\[([^\]]*)\],\[([^\]]*)\],\[([^\]]*)\]\];$)");
  const std::regex speeddata(R"(^\s*LOCAL CONST speeddata (\w+) := \[([^,]+),.*\];$)");
  const std::regex jointtarget(R"(^\s*LOCAL CONST jointtarget jStart := \[\[([^\]]*)\],.*$)");
  const std::regex movel(R"(^\s*MoveL (\w+), (\w+), (\w+), tGun\\WObj:=wSole;$)");
  const std::regex triggl(R"(^\s*TriggL (\w+), (\w+), (\w+), (\w+), tGun\\WObj:=wSole;$)");
  std::smatch m;
  for (const std::string& line : lines_of(text)) {
    if (std::regex_match(line, m, robtarget)) {
      RapidTarget target;
      const std::vector<double> p = numbers(m[2]);
      target.q = numbers(m[3]);
      target.conf = numbers(m[4]);
      target.p = {p.at(0), p.at(1), p.at(2)};
      // The controller normalises the quaternion it reads; so must a reader, or the printed
      // digits' norm error of 1e-8 grows to 1e-4 rad in an acos of the trace.
      const double n = std::sqrt(target.q.at(0) * target.q.at(0) + target.q.at(1) * target.q.at(1) +
                                 target.q.at(2) * target.q.at(2) + target.q.at(3) * target.q.at(3));
      target.R = from_wxyz(target.q[0] / n, target.q[1] / n, target.q[2] / n, target.q[3] / n);
      program.targets[m[1]] = target;
    } else if (std::regex_match(line, m, speeddata)) {
      program.speeds[m[1]] = to_number(m[2]);
    } else if (std::regex_match(line, m, jointtarget)) {
      program.start_deg = numbers(m[1]);
    } else if (std::regex_match(line, m, movel)) {
      program.moves.push_back(m[1]);
      program.move_speeds.push_back(m[2]);
      program.move_zones.push_back(m[3]);
    } else if (std::regex_match(line, m, triggl)) {
      program.moves.push_back(m[1]);
      program.move_speeds.push_back(m[2]);
      program.move_zones.push_back(m[4]);
    } else if (line.find("TriggIO ") != std::string::npos) {
      program.triggio[program.moves.size()] = line;
    }
  }
  return program;
}

// ---- URScript reader ---------------------------------------------------------------------------

struct UrMove {
  std::string kind;
  Vector3d p_mm;
  Matrix3d R;
  double v_m_s = 0, r_m = 0;
};
struct UrProgram {
  std::vector<UrMove> moves;
  std::vector<double> start_rad;
  std::map<std::size_t, std::string> thread_starts;  // before move k
  std::map<std::string, double> thread_sleep_s;
};

UrProgram read_urscript(const std::string& text) {
  UrProgram program;
  const std::regex move(R"(^\s*(movel|movep)\(p\[([^\]]*)\], a=([^,]+), v=([^,]+), r=([^)]+)\)$)");
  const std::regex movej(R"(^\s*movej\(\[([^\]]*)\], .*\)$)");
  const std::regex run(R"(^\s*\w+ = run (\w+)\(\)$)");
  const std::regex thread(R"(^\s*thread (\w+)\(\):$)");
  const std::regex sleep(R"(^\s*sleep\(([^)]+)\)$)");
  std::smatch m;
  std::string current_thread;
  for (const std::string& line : lines_of(text)) {
    if (std::regex_match(line, m, move)) {
      const std::vector<double> v = numbers(m[2]);
      UrMove mv;
      mv.kind = m[1];
      mv.p_mm = Vector3d(v.at(0), v.at(1), v.at(2)) * 1000.0;
      mv.R = from_rotvec({v.at(3), v.at(4), v.at(5)});
      mv.v_m_s = to_number(m[4]);
      mv.r_m = to_number(m[5]);
      program.moves.push_back(mv);
    } else if (std::regex_match(line, m, movej)) {
      program.start_rad = numbers(m[1]);
    } else if (std::regex_match(line, m, run)) {
      program.thread_starts[program.moves.size()] = m[1];
    } else if (std::regex_match(line, m, thread)) {
      current_thread = m[1];
      program.thread_sleep_s[current_thread] = 0;
    } else if (std::regex_match(line, m, sleep) && !current_thread.empty()) {
      program.thread_sleep_s[current_thread] = to_number(m[1]);
    }
  }
  return program;
}

// ---- Fanuc reader ------------------------------------------------------------------------------

struct FanucPosition {
  bool joint = false;
  int uf = -1, ut = -1;
  std::string config;
  Vector3d p;
  Matrix3d R;
  std::vector<double> joints_deg;
};
struct FanucProgram {
  std::vector<std::string> mn;                 // instruction text after "N:"
  std::vector<int> numbers;                    // the N of each /MN line
  std::vector<int> moves;                      // P index of each L move
  std::vector<int> move_speed;                 // mm/sec
  std::vector<std::string> move_termination;   // FINE / CNTn
  std::map<std::size_t, std::string> tb;       // L move k -> "0.05sec,DO[1]=ON"
  std::map<int, FanucPosition> positions;
  std::map<int, int> position_count;
  int line_count = -1;
  std::vector<std::string> sections;
};

FanucProgram read_fanuc(const std::string& text) {
  FanucProgram program;
  const std::regex mn_line(R"(^\s*(\d+):(.*)$)");
  const std::regex l_move(R"(^L P\[(\d+)\] (\d+)mm/sec (FINE|CNT\d+)(?: TB (\S+))?\s*;$)");
  const std::regex line_count(R"(^LINE_COUNT\s*= (\d+);$)");
  const std::regex p_start(R"(^P\[(\d+)\]\{$)");
  const std::regex frames(R"(^\s*UF : (\d+), UT : (\d+),(?:\s*CONFIG : '([^']*)',)?\s*$)");
  const std::regex xyz(R"(^\s*X =\s*(\S+)\s+mm,\s*Y =\s*(\S+)\s+mm,\s*Z =\s*(\S+)\s+mm,$)");
  const std::regex wpr(R"(^\s*W =\s*(\S+)\s+deg,\s*P =\s*(\S+)\s+deg,\s*R =\s*(\S+)\s+deg$)");
  const std::regex j123(R"(^\s*J1=\s*(\S+)\s+deg,\s*J2=\s*(\S+)\s+deg,\s*J3=\s*(\S+)\s+deg,$)");
  const std::regex j456(R"(^\s*J4=\s*(\S+)\s+deg,\s*J5=\s*(\S+)\s+deg,\s*J6=\s*(\S+)\s+deg$)");
  std::smatch m;
  std::string section;
  int current = -1;
  double w = 0, pitch = 0, roll = 0;
  for (const std::string& line : lines_of(text)) {
    if (!line.empty() && line[0] == '/') {
      section = line.substr(0, line.find(' '));
      program.sections.push_back(section);
      continue;
    }
    if (section == "/ATTR" && std::regex_match(line, m, line_count)) program.line_count = std::stoi(m[1]);
    if (section == "/MN" && std::regex_match(line, m, mn_line)) {
      program.numbers.push_back(std::stoi(m[1]));
      const std::string instruction = m[2];
      program.mn.push_back(instruction);
      if (std::regex_match(instruction, m, l_move)) {
        if (m[4].matched) program.tb[program.moves.size()] = m[4];
        program.moves.push_back(std::stoi(m[1]));
        program.move_speed.push_back(std::stoi(m[2]));
        program.move_termination.push_back(m[3]);
      }
    }
    if (section != "/POS") continue;
    if (std::regex_match(line, m, p_start)) {
      current = std::stoi(m[1]);
      ++program.position_count[current];
      program.positions[current] = {};
    } else if (std::regex_match(line, m, frames)) {
      program.positions[current].uf = std::stoi(m[1]);
      program.positions[current].ut = std::stoi(m[2]);
      program.positions[current].config = m[3].matched ? std::string(m[3]) : "";
    } else if (std::regex_match(line, m, xyz)) {
      program.positions[current].p = {to_number(m[1]), to_number(m[2]), to_number(m[3])};
    } else if (std::regex_match(line, m, wpr)) {
      w = to_number(m[1]) * kDeg;
      pitch = to_number(m[2]) * kDeg;
      roll = to_number(m[3]) * kDeg;
      // Fanuc: fixed-axis X-Y-Z angles, first W about x, then P about y, then R about z, all
      // about the fixed frame: R = Rz(R) Ry(P) Rx(W).
      program.positions[current].R = rot_z(roll) * rot_y(pitch) * rot_x(w);
    } else if (std::regex_match(line, m, j123)) {
      program.positions[current].joint = true;
      for (int j = 1; j <= 3; ++j) program.positions[current].joints_deg.push_back(to_number(m[j]));
    } else if (std::regex_match(line, m, j456)) {
      for (int j = 1; j <= 3; ++j) program.positions[current].joints_deg.push_back(to_number(m[j]));
    }
  }
  return program;
}

// ---- read-back: every Cartesian target is the planned part-frame (UR: base-frame) pose ---------

void check_krl(const Case& c, const std::vector<ProgramSet>& sets) {
  const KrlProgram program = read_krl(file_named(sets, "krl", ".src").text,
                                      file_named(sets, "krl", ".dat").text);
  const auto& points = c.trajectory.points;
  ASSERT_EQ(program.moves.size(), points.size());
  ASSERT_EQ(program.targets.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string name = indexed("XP", i);
    ASSERT_EQ(program.moves[i], name) << "LIN " << i << " is not row " << i;
    const KrlTarget& target = program.targets.at(name);
    expect_pose(part_pose(c, i), target.p, target.R, "KRL " + name);
    // T: bit i set for a negative axis i+1 (KSS 8 "Turn").
    int turn = 0;
    for (int j = 0; j < 6; ++j) turn |= points[i].q[static_cast<std::size_t>(j)] < 0 ? 1 << j : 0;
    EXPECT_EQ(target.t, turn) << name;
  }
  ASSERT_EQ(program.start_deg.size(), 6u);
  for (std::size_t j = 0; j < 6; ++j) {
    EXPECT_NEAR(program.start_deg[j] * kDeg, points[0].q[j], 1e-4 * kDeg);
  }
}

void check_rapid(const Case& c, const std::vector<ProgramSet>& sets) {
  const RapidProgram program = read_rapid(file_named(sets, "rapid", ".mod").text);
  const auto& points = c.trajectory.points;
  ASSERT_EQ(program.moves.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string name = indexed("p", i);
    ASSERT_EQ(program.moves[i], name);
    const RapidTarget& target = program.targets.at(name);
    // Normalised to the printed digits, scalar first and non-negative (ABB's convention).
    const double norm = std::sqrt(target.q[0] * target.q[0] + target.q[1] * target.q[1] +
                                  target.q[2] * target.q[2] + target.q[3] * target.q[3]);
    EXPECT_NEAR(norm, 1.0, 1e-7) << name;
    EXPECT_GE(target.q[0], 0.0) << name;
    expect_pose(part_pose(c, i), target.p, target.R, "RAPID " + name);
    // cf1, cf4, cf6: quadrants of axes 1, 4, 6.
    EXPECT_EQ(target.conf.at(0), std::floor(points[i].q[0] / (kPi / 2))) << name;
    EXPECT_EQ(target.conf.at(1), std::floor(points[i].q[3] / (kPi / 2))) << name;
    EXPECT_EQ(target.conf.at(2), std::floor(points[i].q[5] / (kPi / 2))) << name;
  }
  ASSERT_EQ(program.start_deg.size(), 6u);
  for (std::size_t j = 0; j < 6; ++j) {
    EXPECT_NEAR(program.start_deg[j] * kDeg, points[0].q[j], 1e-4 * kDeg);
  }
}

void check_urscript(const Case& c, const std::vector<ProgramSet>& sets) {
  const UrProgram program = read_urscript(file_named(sets, "urscript", ".script").text);
  const auto& points = c.trajectory.points;
  ASSERT_EQ(program.moves.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    // URScript has no work object: base frame.
    expect_pose(points[i].T_base_tcp, program.moves[i].p_mm, program.moves[i].R,
                "URScript move " + std::to_string(i));
    EXPECT_EQ(program.moves[i].kind, points[i].segment == Segment::process ? "movep" : "movel");
  }
  ASSERT_EQ(program.start_rad.size(), 6u);
  for (std::size_t j = 0; j < 6; ++j) EXPECT_NEAR(program.start_rad[j], points[0].q[j], 1e-8);
}

void check_fanuc(const Case& c, const std::vector<ProgramSet>& sets) {
  const FanucProgram program = read_fanuc(file_named(sets, "fanuc", ".ls").text);
  const auto& points = c.trajectory.points;
  ASSERT_EQ(program.moves.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int index = static_cast<int>(i) + 2;  // P[1] is the joint start
    ASSERT_EQ(program.moves[i], index);
    const FanucPosition& position = program.positions.at(index);
    EXPECT_FALSE(position.joint);
    EXPECT_EQ(position.uf, 1);
    EXPECT_EQ(position.ut, ExportOptions{}.fanuc_utool);  // the tool the program writes into UTOOL[n]
    expect_pose(part_pose(c, i), position.p, position.R, "Fanuc P[" + std::to_string(index) + "]");
    // Turn numbers floor((angle + 180) / 360) of J1, J4, J6 close the CONFIG string.
    auto turn = [](double q) { return static_cast<int>(std::floor((q + kPi) / (2 * kPi))); };
    const std::string turns = ", " + std::to_string(turn(points[i].q[0])) + ", " +
                              std::to_string(turn(points[i].q[3])) + ", " +
                              std::to_string(turn(points[i].q[5]));
    EXPECT_EQ(position.config.substr(5), turns) << position.config;
    EXPECT_EQ(position.config[0], points[i].q[4] < 0 ? 'F' : 'N') << position.config;
  }
  const FanucPosition& start = program.positions.at(1);
  EXPECT_TRUE(start.joint);
  ASSERT_EQ(start.joints_deg.size(), 6u);
}

TEST(ProgramReadBack, KukaArc) {
  const Case c = kuka_case();
  const auto sets = make_programs(c.trajectory, c.robot, c.cell, all_formats(), "arc", context());
  ASSERT_EQ(sets.size(), 4u);
  check_krl(c, sets);
  check_rapid(c, sets);
  check_urscript(c, sets);
  check_fanuc(c, sets);
}

TEST(ProgramReadBack, AbbArc) {
  const Case c = abb_case();
  const auto sets = make_programs(c.trajectory, c.robot, c.cell, all_formats(), "arc", context());
  check_krl(c, sets);
  check_rapid(c, sets);
  check_urscript(c, sets);
  check_fanuc(c, sets);
}

TEST(ProgramReadBack, FanucArcOnAnotherBranch) {
  // Elbow down, wrist flipped (index 3): the configuration data must follow the branch.
  Case c = arc_case(r2000ib(), {1600, 200, 300}, 3);
  c.robot.lower[4] = -170 * kDeg;  // this branch bends the wrist further
  c.robot.upper[4] = 170 * kDeg;
  const auto sets = make_programs(c.trajectory, c.robot, c.cell, all_formats(), "arc", context());
  check_krl(c, sets);
  check_rapid(c, sets);
  check_urscript(c, sets);
  check_fanuc(c, sets);
  // Every point of this branch has the elbow down, so the wrist centre is below the upper arm's
  // line: KUKA bit 1 clear, ABB cfx bit 1 set, Fanuc 'D'.
  const KrlProgram krl = read_krl(file_named(sets, "krl", ".src").text, file_named(sets, "krl", ".dat").text);
  const RapidProgram rapid = read_rapid(file_named(sets, "rapid", ".mod").text);
  const FanucProgram fanuc = read_fanuc(file_named(sets, "fanuc", ".ls").text);
  for (std::size_t i = 0; i < c.trajectory.points.size(); ++i) {
    EXPECT_EQ(krl.targets.at(indexed("XP", i)).s & 2, 0);
    EXPECT_EQ(static_cast<int>(rapid.targets.at(indexed("p", i)).conf.at(3)) & 2, 2);
    EXPECT_EQ(fanuc.positions.at(static_cast<int>(i) + 2).config.substr(0, 5), "F D T");
  }
}

TEST(ProgramReadBack, SingularRotations) {
  const Case c = singular_case();
  const auto sets = make_programs(c.trajectory, c.robot, c.cell, all_formats(), "singular", context());
  check_krl(c, sets);
  check_rapid(c, sets);
  check_urscript(c, sets);
  check_fanuc(c, sets);
  // The rotation vector of a 180 deg turn has length pi, never more.
  const std::regex literal(R"(p\[[^,]+, [^,]+, [^,]+, ([^,]+), ([^,]+), ([^\]]+)\])");
  int literals = 0;
  for (const std::string& line : lines_of(file_named(sets, "urscript", ".script").text)) {
    if (starts_with(line, "#")) continue;
    for (auto it = std::sregex_iterator(line.begin(), line.end(), literal); it != std::sregex_iterator(); ++it) {
      const Vector3d r(to_number((*it)[1]), to_number((*it)[2]), to_number((*it)[3]));
      EXPECT_LE(r.norm(), kPi + 1e-8) << line;
      ++literals;
    }
  }
  EXPECT_EQ(literals, static_cast<int>(c.trajectory.points.size()) + 1);  // and set_tcp
}

// The branch's S bits, checked against the definition on every row of the KUKA arc: bit 0 from
// the wrist centre's x in the A1 frame (FK), bit 1 from A3 against phi, bit 2 from A5's sign.
TEST(ProgramReadBack, KukaStatusFollowsTheDefinition) {
  const Case c = kuka_case();
  const auto sets = make_programs(c.trajectory, c.robot, c.cell, all_formats(), "arc", context());
  const KrlProgram program = read_krl(file_named(sets, "krl", ".src").text, file_named(sets, "krl", ".dat").text);
  const double phi = -std::atan2(c.robot.opw.a2, c.robot.opw.c3);
  for (std::size_t i = 0; i < c.trajectory.points.size(); ++i) {
    const kinematics::Joints& q = c.trajectory.points[i].q;
    const Isometry3d flange = kinematics::forward_kinematics(c.robot, q);
    const Vector3d wrist = flange.translation() - c.robot.opw.c4 * flange.linear().col(2);
    const double a1_model = q[0] * c.robot.signs[0] - c.robot.offsets[0];
    const double x_in_a1 = wrist.x() * std::cos(a1_model) + wrist.y() * std::sin(a1_model);
    const int expected = (x_in_a1 < 0 ? 1 : 0) + (q[2] >= phi ? 2 : 0) + (q[4] < 0 ? 4 : 0);
    EXPECT_EQ(program.targets.at(indexed("XP", i)).s, expected) << "row " << i;
  }
}

// ---- timing, corner zones and the gun ------------------------------------------------------------

// The speed on each move times its chord gives back the trajectory's time step.
TEST(ProgramTiming, SpeedsReproduceTheTrajectoryTimes) {
  const Case c = kuka_case();
  ExportOptions options = all_formats();
  const auto sets = make_programs(c.trajectory, c.robot, c.cell, options, "arc", context());
  const KrlProgram krl = read_krl(file_named(sets, "krl", ".src").text, file_named(sets, "krl", ".dat").text);
  const RapidProgram rapid = read_rapid(file_named(sets, "rapid", ".mod").text);
  const UrProgram ur = read_urscript(file_named(sets, "urscript", ".script").text);
  const FanucProgram fanuc = read_fanuc(file_named(sets, "fanuc", ".ls").text);
  const auto& points = c.trajectory.points;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double chord = (points[i].T_base_tcp.translation() - points[i - 1].T_base_tcp.translation()).norm();
    const double dt = points[i].t - points[i - 1].t;
    EXPECT_NEAR(chord / (krl.speed_m_s[i] * 1000), dt, test::tol::program_time_s) << "KRL row " << i;
    EXPECT_NEAR(chord / rapid.speeds.at(rapid.move_speeds[i]), dt, test::tol::program_time_s) << i;
    EXPECT_NEAR(chord / (ur.moves[i].v_m_s * 1000), dt, test::tol::program_time_s) << i;
    // Fanuc's TP speed is whole mm/sec: 40 and 50 mm/s here are exact.
    EXPECT_NEAR(chord / fanuc.move_speed[i], dt, 0.5 / fanuc.move_speed[i] * dt) << i;
  }
}

TEST(ProgramTiming, ExactStopAtFirstAndLastRowBlendElsewhere) {
  const Case c = kuka_case();
  ExportOptions options = all_formats();
  options.blend_mm = 1.5;
  const auto sets = make_programs(c.trajectory, c.robot, c.cell, options, "arc", context());
  const KrlProgram krl = read_krl(file_named(sets, "krl", ".src").text, file_named(sets, "krl", ".dat").text);
  const RapidProgram rapid = read_rapid(file_named(sets, "rapid", ".mod").text);
  const UrProgram ur = read_urscript(file_named(sets, "urscript", ".script").text);
  const FanucProgram fanuc = read_fanuc(file_named(sets, "fanuc", ".ls").text);
  const std::size_t n = c.trajectory.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const bool end = i == 0 || i + 1 == n;
    EXPECT_EQ(krl.approximated[i], !end) << i;
    EXPECT_EQ(rapid.move_zones[i], end ? "fine" : "zBlend") << i;
    EXPECT_EQ(fanuc.move_termination[i] == "FINE", end) << i;
    if (end) {
      EXPECT_EQ(ur.moves[i].r_m, 0.0);
    } else {
      EXPECT_GT(ur.moves[i].r_m, 0.0);
      EXPECT_LE(ur.moves[i].r_m, 0.0015 + 1e-12);
    }
  }
  // 1.5 mm on 4 mm process moves: 1.5 / (4 / 2) = CNT75 (approximately: the chord is 3.9996 mm).
  EXPECT_EQ(fanuc.move_termination[5], "CNT75");
  EXPECT_NE(file_named(sets, "krl", ".src").text.find("$APO.CDIS=1.500"), std::string::npos);
  EXPECT_NE(file_named(sets, "rapid", ".mod").text.find("zBlend := [FALSE,1.500,2.250,"),
            std::string::npos);
}

// Expected switch: the row j whose move contains t_switch, and the time before its end.
struct ExpectedSwitch {
  std::size_t move;
  double before_end_s;
};
ExpectedSwitch expected_switch(const Case& c, double t_switch) {
  const auto& points = c.trajectory.points;
  std::size_t j = 0;
  while (points[j].t < t_switch - 1e-12) ++j;
  return {j, points[j].t - t_switch};
}

TEST(ProgramGun, SwitchesWithLeadTimesOnTheRightMoves) {
  const Case c = kuka_case();
  ExportOptions options = all_formats();
  options.glue_output = 3;
  options.gun_on_lead_ms = 250;   // longer than the last approach move (0.2 s)
  options.gun_off_lead_ms = 30;
  const auto sets = make_programs(c.trajectory, c.robot, c.cell, options, "arc", context());
  const auto& points = c.trajectory.points;
  std::size_t first = 0, last = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i].segment == Segment::process) {
      if (first == 0) first = i;
      last = i;
    }
  }
  const ExpectedSwitch on = expected_switch(c, points[first].t - 0.250);
  const ExpectedSwitch off = expected_switch(c, points[last].t - 0.030);
  EXPECT_EQ(on.move, first - 1);
  EXPECT_NEAR(on.before_end_s, 0.050, 1e-12);
  EXPECT_EQ(off.move, last);

  const KrlProgram krl = read_krl(file_named(sets, "krl", ".src").text, file_named(sets, "krl", ".dat").text);
  ASSERT_EQ(krl.triggers.size(), 2u);
  EXPECT_EQ(krl.triggers.at(on.move).at(0), "TRIGGER WHEN DISTANCE=1 DELAY=-50 DO $OUT[3]=TRUE");
  EXPECT_EQ(krl.triggers.at(off.move).at(0), "TRIGGER WHEN DISTANCE=1 DELAY=-30 DO $OUT[3]=FALSE");

  // RAPID: the same points as distances before the end of the move (at its speed).
  const RapidProgram rapid = read_rapid(file_named(sets, "rapid", ".mod").text);
  ASSERT_EQ(rapid.triggio.size(), 2u);
  EXPECT_EQ(rapid.triggio.at(on.move), "    TriggIO trGunOn, 2.500\\DOp:=doGlue, 1;");
  const double off_mm = 0.030 * rapid.speeds.at(rapid.move_speeds[off.move]);
  EXPECT_NE(rapid.triggio.at(off.move).find("TriggIO trGunOff, " + std::to_string(off_mm).substr(0, 5)),
            std::string::npos)
      << rapid.triggio.at(off.move);
  EXPECT_NE(file_named(sets, "rapid", ".mod").text.find("AliasIO \"do3\", doGlue;"), std::string::npos);

  // URScript: a thread started at the beginning of the switch move sleeps the rest of the lead.
  const UrProgram ur = read_urscript(file_named(sets, "urscript", ".script").text);
  EXPECT_EQ(ur.thread_starts.at(on.move), "gun_on");
  EXPECT_EQ(ur.thread_starts.at(off.move), "gun_off");
  const double dt_on = points[on.move].t - points[on.move - 1].t;
  const double dt_off = points[off.move].t - points[off.move - 1].t;
  EXPECT_NEAR(ur.thread_sleep_s.at("gun_on"), dt_on - on.before_end_s, 1e-6);
  EXPECT_NEAR(ur.thread_sleep_s.at("gun_off"), dt_off - off.before_end_s, 1e-6);
  EXPECT_NE(file_named(sets, "urscript", ".script").text.find("set_digital_out(3, True)"), std::string::npos);

  // Fanuc: TB on the same moves.
  const FanucProgram fanuc = read_fanuc(file_named(sets, "fanuc", ".ls").text);
  ASSERT_EQ(fanuc.tb.size(), 2u);
  EXPECT_EQ(fanuc.tb.at(on.move), "0.05sec,DO[3]=ON");
  EXPECT_EQ(fanuc.tb.at(off.move), "0.03sec,DO[3]=OFF");
}

TEST(ProgramGun, NoLeadSwitchesAtTheProcessEnds) {
  const Case c = kuka_case();
  const auto sets = make_programs(c.trajectory, c.robot, c.cell, all_formats(), "arc", context());
  const KrlProgram krl = read_krl(file_named(sets, "krl", ".src").text, file_named(sets, "krl", ".dat").text);
  std::vector<std::size_t> process;
  for (std::size_t i = 0; i < c.trajectory.points.size(); ++i) {
    if (c.trajectory.points[i].segment == Segment::process) process.push_back(i);
  }
  EXPECT_EQ(krl.triggers.at(process.front()).at(0), "TRIGGER WHEN DISTANCE=1 DELAY=0 DO $OUT[1]=TRUE");
  EXPECT_EQ(krl.triggers.at(process.back()).at(0), "TRIGGER WHEN DISTANCE=1 DELAY=0 DO $OUT[1]=FALSE");
}

// ---- syntax the controllers enforce -----------------------------------------------------------


TEST(ProgramSyntax, RapidModuleDeclarationsBeforeInstructions) {
  const Case c = abb_case();
  const auto sets = make_programs(c.trajectory, c.robot, c.cell, all_formats(), "arc", context());
  const std::vector<std::string> lines = lines_of(file_named(sets, "rapid", ".mod").text);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front(), "MODULE arc");
  EXPECT_EQ(lines.back(), "ENDMODULE");
  bool in_proc = false;
  int procs = 0;
  std::set<std::string> declared;
  const std::regex declaration(R"(^LOCAL (CONST|PERS|VAR) (\w+) (\w+)( := .*)?;$)");
  const std::regex uses(R"(^(?:MoveL|TriggL|MoveAbsJ) (\w+), (\w+), .*$)");
  std::smatch m;
  for (std::size_t k = 1; k + 1 < lines.size(); ++k) {
    const std::string line = trimmed(lines[k]);
    if (line.empty() || starts_with(line, "!")) continue;
    if (line == "PROC main()") {
      in_proc = true;
      ++procs;
      continue;
    }
    if (line == "ENDPROC") {
      in_proc = false;
      continue;
    }
    if (!in_proc) {
      ASSERT_TRUE(std::regex_match(line, m, declaration)) << "not a declaration: " << line;
      declared.insert(m[3]);
    } else {
      EXPECT_FALSE(std::regex_match(line, m, declaration)) << "declaration after instructions: " << line;
      EXPECT_EQ(line.back(), ';') << line;
      if (std::regex_match(line, m, uses)) {
        EXPECT_TRUE(declared.count(m[1])) << "undeclared target " << m[1];
      }
    }
    // Every bracket of a robtarget closes: a missing ']' or ',' is rejected by the controller.
    EXPECT_EQ(std::count(line.begin(), line.end(), '['), std::count(line.begin(), line.end(), ']')) << line;
    for (const char* op : {"Offs(", "RelTool(", "CRobT("}) EXPECT_EQ(line.find(op), std::string::npos);
  }
  EXPECT_EQ(procs, 1);
  EXPECT_FALSE(in_proc);
}

TEST(ProgramSyntax, KrlDeclOnlyBeforeTheFirstExecutableLine) {
  const Case c = kuka_case();
  const auto sets = make_programs(c.trajectory, c.robot, c.cell, all_formats(), "arc", context());
  const std::vector<std::string> src = lines_of(file_named(sets, "krl", ".src").text);
  EXPECT_EQ(src.front(), "DEF arc( )");
  EXPECT_EQ(src.back(), "END");
  bool executable_seen = false;
  for (std::size_t k = 1; k + 1 < src.size(); ++k) {
    const std::string line = trimmed(src[k]);
    if (line.empty() || starts_with(line, ";")) continue;
    if (starts_with(line, "DECL ")) {
      EXPECT_FALSE(executable_seen) << "DECL after an executable line: " << line;
    } else {
      executable_seen = true;
      // No geometric operator (':') and no inline relative motion: every target is an XPn.
      EXPECT_EQ(line.find(':'), std::string::npos) << line;
      EXPECT_FALSE(starts_with(line, "LIN_REL")) << line;
    }
  }
  EXPECT_TRUE(executable_seen);
  const std::vector<std::string> dat = lines_of(file_named(sets, "krl", ".dat").text);
  EXPECT_EQ(dat.front(), "DEFDAT arc");
  EXPECT_EQ(dat.back(), "ENDDAT");
  for (std::size_t k = 1; k + 1 < dat.size(); ++k) {
    EXPECT_TRUE(starts_with(dat[k], "DECL ") || starts_with(dat[k], ";")) << dat[k];
  }
  // KUKA's tools write CRLF.
  EXPECT_NE(file_named(sets, "krl", ".src").text.find("\r\n"), std::string::npos);
}

TEST(ProgramSyntax, FanucEveryPositionUsedIsDefinedOnce) {
  const Case c = fanuc_case();
  const auto sets = make_programs(c.trajectory, c.robot, c.cell, all_formats(), "arc", context());
  const std::string& text = file_named(sets, "fanuc", ".ls").text;
  const FanucProgram program = read_fanuc(text);
  EXPECT_EQ(program.sections, (std::vector<std::string>{"/PROG", "/ATTR", "/MN", "/POS", "/END"}));
  EXPECT_EQ(lines_of(text).front(), "/PROG  ARC");
  EXPECT_EQ(program.line_count, static_cast<int>(program.mn.size()));
  std::set<int> used;
  const std::regex reference(R"(P\[(\d+)\])");
  for (std::size_t k = 0; k < program.mn.size(); ++k) {
    EXPECT_EQ(program.numbers[k], static_cast<int>(k) + 1);
    const std::string& line = program.mn[k];
    EXPECT_EQ(line.back(), ';') << line;
    const std::string body = trimmed(line);
    if (starts_with(body, "!")) {
      // Remark text (between '!' and " ;") fits the 32-character comment field.
      EXPECT_LE(body.size() - 3, 32u) << body;
    }
    for (auto it = std::sregex_iterator(line.begin(), line.end(), reference); it != std::sregex_iterator(); ++it) {
      used.insert(std::stoi((*it)[1]));
    }
  }
  for (int p : used) EXPECT_EQ(program.position_count.count(p) ? program.position_count.at(p) : 0, 1) << "P[" << p << "]";
  for (const auto& [p, count] : program.position_count) EXPECT_TRUE(used.count(p)) << "P[" << p << "] unused";
  EXPECT_EQ(used.size(), c.trajectory.points.size() + 1);
}

TEST(ProgramSyntax, UrScriptIsOneFunctionAndItsCall) {
  const Case c = kuka_case();
  const auto sets = make_programs(c.trajectory, c.robot, c.cell, all_formats(), "arc", context());
  const std::string& text = file_named(sets, "urscript", ".script").text;
  const std::vector<std::string> lines = lines_of(text);
  std::size_t def_line = lines.size();
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (lines[k] == "def arc():") def_line = k;
  }
  ASSERT_LT(def_line, lines.size());
  for (std::size_t k = 0; k < def_line; ++k) EXPECT_TRUE(starts_with(lines[k], "#")) << lines[k];
  EXPECT_EQ(lines[lines.size() - 2], "end");
  EXPECT_EQ(lines.back(), "arc()");
  for (const char* op : {"pose_trans", "pose_add", "pose_inv", "get_actual"}) {
    EXPECT_EQ(text.find(op), std::string::npos) << op;
  }
  // The threads are defined before they are run.
  EXPECT_LT(text.find("thread gun_on():"), text.find("run gun_on()"));
  EXPECT_LT(text.find("thread gun_off():"), text.find("run gun_off()"));
}

TEST(ProgramSyntax, LinesStayShortAndAscii) {
  const Case c = kuka_case();
  ProgramContext ctx = context();
  ctx.input_name = "Sohle f\xC3\xBCr Kunde; \"A\".stl";  // non-ASCII and a Fanuc line end
  const auto sets = make_programs(c.trajectory, c.robot, c.cell, all_formats(), "arc", ctx);
  for (const ProgramSet& set : sets) {
    for (const ProgramFile& file : set.files) {
      for (const std::string& line : lines_of(file.text)) {
        EXPECT_LE(line.size(), 200u) << file.file_name << ": " << line;
        for (unsigned char ch : line) {
          EXPECT_TRUE(ch == '\t' || (ch >= 0x20 && ch < 0x7f)) << file.file_name << ": " << line;
        }
      }
    }
  }
  // The Fanuc remark holding the file name has lost its ';' and quotes.
  const std::string& ls = file_named(sets, "fanuc", ".ls").text;
  for (const std::string& line : lines_of(ls)) {
    if (line.find("!") != std::string::npos) {
      EXPECT_EQ(std::count(line.begin(), line.end(), ';'), 1) << line;
      EXPECT_EQ(line.find('"'), std::string::npos) << line;
    }
  }
}

// ---- header -------------------------------------------------------------------------------------

std::string first_comment(const std::string& text, const std::string& marker) {
  for (const std::string& line : lines_of(text)) {
    const std::string t = trimmed(line);
    const std::size_t at = t.find(marker);
    if (at != std::string::npos && at <= 4) return t;
  }
  return "";
}

TEST(ProgramHeader, NamesVersionInputHashesRobotToolAndWorkObject) {
  const Case c = kuka_case();
  const auto sets = make_programs(c.trajectory, c.robot, c.cell, all_formats(), "arc", context());
  const std::map<std::string, std::string> marker = {
      {".src", ";"}, {".dat", ";"}, {".mod", "!"}, {".script", "#"}, {".ls", "!"}};
  for (const ProgramSet& set : sets) {
    for (const ProgramFile& file : set.files) {
      const std::string suffix = file.file_name.substr(file.file_name.find('.'));
      const std::string first = first_comment(file.text, marker.at(suffix));
      EXPECT_NE(first.find("solepath 9.8.7"), std::string::npos) << file.file_name << ": " << first;
      // The version is on that one line only (golden comparisons skip it).
      std::size_t versions = 0;
      for (std::size_t at = file.text.find("9.8.7"); at != std::string::npos; at = file.text.find("9.8.7", at + 1)) {
        ++versions;
      }
      EXPECT_EQ(versions, 1u) << file.file_name;
      EXPECT_NE(file.text.find("paper_sole.stl"), std::string::npos) << file.file_name;
      EXPECT_NE(file.text.find("kuka_kr6_r700"), std::string::npos) << file.file_name;
      // Fanuc splits the 64-digit hashes over two 32-character remarks.
      const std::string sha = context().input_sha256;
      EXPECT_NE(file.text.find(sha.substr(0, 32)), std::string::npos) << file.file_name;
      EXPECT_NE(file.text.find(sha.substr(32)), std::string::npos) << file.file_name;
      EXPECT_NE(file.text.find(context().config_hash.substr(0, 32)), std::string::npos);
      // No dates: a golden file must not change from run to run.
      EXPECT_FALSE(std::regex_search(file.text, std::regex(R"(\b(19|20)\d\d-\d\d-\d\d\b)"))) << file.file_name;
    }
  }
  const std::string& mod = file_named(sets, "rapid", ".mod").text;
  EXPECT_NE(mod.find("PERS tooldata tGun := [TRUE,[[5.000,-3.000,120.000],["), std::string::npos);
  EXPECT_NE(mod.find("PERS wobjdata wSole := [FALSE,TRUE,\"\",[[420.000,-40.000,150.000],["), std::string::npos);
  EXPECT_NE(file_named(sets, "krl", ".dat").text.find("DECL FRAME TGUN={X 5.000,Y -3.000,Z 120.000,"), std::string::npos);
  EXPECT_NE(file_named(sets, "urscript", ".script").text.find("set_tcp(p[0.0050000, -0.0030000, 0.1200000,"),
            std::string::npos);
  EXPECT_NE(file_named(sets, "fanuc", ".ls").text.find("!UF1 X 420.000 Y -40.000 ;"), std::string::npos);
  EXPECT_NE(file_named(sets, "fanuc", ".ls").text.find("!UT9 X 5.000 Y -3.000 ;"), std::string::npos);
}

TEST(ProgramHeader, UrScriptForAnotherRobotIsAFormatDemonstration) {
  Case c = kuka_case();
  const auto sets = make_programs(c.trajectory, c.robot, c.cell, all_formats(), "arc", context());
  EXPECT_NE(file_named(sets, "urscript", ".script").text.find("FORMAT DEMONSTRATION"), std::string::npos);
  EXPECT_EQ(file_named(sets, "krl", ".src").text.find("FORMAT DEMONSTRATION"), std::string::npos);
  // A UR controller's own program says no such thing.
  c.robot.vendor = "ur";
  ExportOptions ur_only;
  ur_only.formats = {"urscript"};
  const auto ur = make_programs(c.trajectory, c.robot, c.cell, ur_only, "arc", context());
  EXPECT_EQ(file_named(ur, "urscript", ".script").text.find("FORMAT DEMONSTRATION"), std::string::npos);
}

TEST(ProgramOutput, DeterministicAndNamedByExportName) {
  const Case c = kuka_case();
  ExportOptions options = all_formats();
  const auto a = make_programs(c.trajectory, c.robot, c.cell, options, "arc", context());
  const auto b = make_programs(c.trajectory, c.robot, c.cell, options, "arc", context());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].files.size(), b[i].files.size());
    for (std::size_t k = 0; k < a[i].files.size(); ++k) EXPECT_EQ(a[i].files[k].text, b[i].files[k].text);
  }
  options.name = "Sole 7-b";
  const auto named = make_programs(c.trajectory, c.robot, c.cell, options, "ignored", context());
  std::vector<std::string> names;
  for (const ProgramSet& set : named) {
    for (const ProgramFile& file : set.files) names.push_back(file.file_name);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"Sole_7_b.src", "Sole_7_b.dat", "Sole_7_b.mod",
                                             "Sole_7_b.script", "Sole_7_b.ls"}));
  EXPECT_NE(named[3].files[0].text.find("/PROG  SOLE_7_B"), std::string::npos);
}

TEST(ProgramOutput, VendorDefaultFormat) {
  const Case c = kuka_case();
  const auto sets = make_programs(c.trajectory, c.robot, c.cell, ExportOptions{}, "arc", context());
  ASSERT_EQ(sets.size(), 1u);
  EXPECT_EQ(sets[0].format, "krl");
}

TEST(ProgramOutput, FanucStartJointsInTheControllersJ3Convention) {
  const Case c = fanuc_case();
  const auto sets = make_programs(c.trajectory, c.robot, c.cell, all_formats(), "arc", context());
  const FanucPosition start = read_fanuc(file_named(sets, "fanuc", ".ls").text).positions.at(1);
  const kinematics::Joints& q = c.trajectory.points[0].q;
  ASSERT_EQ(start.joints_deg.size(), 6u);
  EXPECT_NEAR(start.joints_deg[2] * kDeg, q[2] + q[1], 1e-4 * kDeg);  // J3 + J2 (unverified rule)
  EXPECT_NEAR(start.joints_deg[1] * kDeg, q[1], 1e-4 * kDeg);
  // Another vendor's arm written as Fanuc LS keeps its own J3.
  const Case k = kuka_case();
  const auto other = make_programs(k.trajectory, k.robot, k.cell, all_formats(), "arc", context());
  const FanucPosition kstart = read_fanuc(file_named(other, "fanuc", ".ls").text).positions.at(1);
  EXPECT_NEAR(kstart.joints_deg[2] * kDeg, k.trajectory.points[0].q[2], 1e-4 * kDeg);
}

// ---- bad input ------------------------------------------------------------------------------------

std::string runtime_message(const Case& c, const ExportOptions& options) {
  try {
    make_programs(c.trajectory, c.robot, c.cell, options, "arc", context());
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// Reach and joint limits are the safety gate's (require_safe_program, tested in depth in
// test_program_safety.cpp); make_programs formats what the gate let through, and a program
// written with export.force carries the gate's problems as warnings in every header.

std::string gate_message(const Case& c) {
  try {
    require_safe_program(c.trajectory, c.robot, c.cell, nullptr, Isometry3d::Identity(), {}, false);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

std::vector<ProgramSet> forced_programs(const Case& c) {
  const SafetyReport report =
      require_safe_program(c.trajectory, c.robot, c.cell, nullptr, Isometry3d::Identity(), {}, true);
  ProgramContext forced = context();
  forced.warnings = report.problems;
  ExportOptions options = all_formats();
  options.force = true;
  return make_programs(c.trajectory, c.robot, c.cell, options, "arc", forced);
}

TEST(ProgramSafety, JointsOutsideLimitsAreRefusedByTheGateUnlessForced) {
  Case c = kuka_case();
  double max_a5 = -1e9;
  for (const auto& p : c.trajectory.points) max_a5 = std::max(max_a5, p.q[4]);
  c.robot.upper[4] = max_a5 - 1 * kDeg;
  const std::string message = gate_message(c);
  EXPECT_NE(message.find("joint 5"), std::string::npos) << message;
  EXPECT_NE(message.find("upper limit"), std::string::npos) << message;
  EXPECT_NE(message.find("export.force"), std::string::npos) << message;

  for (const ProgramSet& set : forced_programs(c)) {
    const std::vector<std::string> lines = lines_of(set.files[0].text);
    // The warning follows the version line, at the top of the comments.
    std::size_t version = lines.size(), warning = lines.size();
    for (std::size_t k = 0; k < lines.size(); ++k) {
      if (version == lines.size() && lines[k].find("solepath 9.8.7") != std::string::npos) version = k;
      if (warning == lines.size() && lines[k].find("WARNING") != std::string::npos) warning = k;
    }
    // (Fanuc wraps the version line over remarks of 32 characters.)
    EXPECT_GT(warning, version) << set.format;
    EXPECT_LE(warning, version + (set.format == "fanuc" ? 3 : 1)) << set.format;
    EXPECT_NE(set.files[0].text.find("joint 5"), std::string::npos) << set.format;
  }
}

TEST(ProgramSafety, JointsThatDoNotReachThePoseAreRefusedByTheGate) {
  Case c = kuka_case();
  c.trajectory.points[4].q[1] += 2 * kDeg;
  const std::string message = gate_message(c);
  EXPECT_NE(message.find("row 4 (process)"), std::string::npos) << message;
  EXPECT_NE(message.find("away from its pose"), std::string::npos) << message;
  EXPECT_NO_THROW(forced_programs(c));
}

TEST(ProgramSafety, UnwritableTrajectoriesThrowEvenWhenForced) {
  ExportOptions forced = all_formats();
  forced.force = true;
  {
    Case c = kuka_case();
    c.trajectory.points[2].q[3] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_NE(runtime_message(c, forced).find("row 2"), std::string::npos);
  }
  {
    Case c = kuka_case();
    c.trajectory.points[5].t = c.trajectory.points[4].t;
    EXPECT_NE(runtime_message(c, forced).find("not after the previous row"), std::string::npos);
  }
  {
    Case c = kuka_case();
    for (auto& p : c.trajectory.points) p.segment = Segment::approach;
    EXPECT_NE(runtime_message(c, forced).find("no process rows"), std::string::npos);
  }
  {
    Case c = kuka_case();
    c.trajectory.points.clear();
    EXPECT_NE(runtime_message(c, forced).find("no points"), std::string::npos);
  }
  {
    Case c = kuka_case();
    ExportOptions lead = forced;
    lead.gun_on_lead_ms = 5000;  // the approach takes 0.6 s
    EXPECT_NE(runtime_message(c, lead).find("gun_on_lead_ms = 5000"), std::string::npos)
        << runtime_message(c, lead);
  }
}

TEST(ProgramSafety, BadNamesAndFormatsAreUsageErrors) {
  const Case c = kuka_case();
  ExportOptions options;
  options.formats = {"val3"};
  EXPECT_THROW(make_programs(c.trajectory, c.robot, c.cell, options, "arc", context()),
               std::invalid_argument);
  EXPECT_THROW(make_programs(c.trajectory, c.robot, c.cell, ExportOptions{}, "***", context()),
               std::invalid_argument);
  ExportOptions ur;
  ur.formats = {"urscript"};
  ur.glue_output = 9;
  EXPECT_THROW(make_programs(c.trajectory, c.robot, c.cell, ur, "arc", context()),
               std::invalid_argument);
  // The vendor's default format is checked too: KRL has no $OUT[0].
  ExportOptions zero;
  zero.glue_output = 0;
  EXPECT_THROW(make_programs(c.trajectory, c.robot, c.cell, zero, "arc", context()),
               std::invalid_argument);
}

// ---- the tool each program sets, read back from its own text ------------------------------------

/// The first match of `pattern` in `text` (its groups), or a failure.
std::smatch find_match(const std::string& text, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(pattern))) ADD_FAILURE() << "no match for " << pattern;
  return m;
}

ExportOptions with_tool(ExportOptions options) {
  options.tool_name = "angled_gun_45";
  options.tool_mass_kg = 1.5;
  options.tool_com_mm = {12, -4, 85};
  return options;
}

TEST(ProgramTool, EveryProgramSetsThePlannedToolAndPayloadFromItsOwnNumbers) {
  const Case c = kuka_case();  // tool: [5, -3, 120] mm, turned 15 deg about y and 30 deg about z
  const ExportOptions options = with_tool(all_formats());
  const auto sets = make_programs(c.trajectory, c.robot, c.cell, options, "arc", context());
  const Isometry3d& T = c.cell.T_flange_tcp;
  const std::string number = R"((-?\d+\.\d+))";

  // KRL: a FRAME and a LOAD of the .dat, assigned to $TOOL and $LOAD in the .src.
  const std::string& dat = file_named(sets, "krl", ".dat").text;
  const std::string& src = file_named(sets, "krl", ".src").text;
  std::smatch m = find_match(dat, "DECL FRAME TGUN=\\{X " + number + ",Y " + number + ",Z " + number +
                                      ",A " + number + ",B " + number + ",C " + number + "\\}");
  expect_pose(T, Vector3d(to_number(m[1]), to_number(m[2]), to_number(m[3])),
              rot_z(to_number(m[4]) * kDeg) * rot_y(to_number(m[5]) * kDeg) * rot_x(to_number(m[6]) * kDeg),
              "KRL TGUN");
  m = find_match(dat, "DECL LOAD LGUN=\\{M " + number + ",CM \\{X " + number + ",Y " + number + ",Z " + number);
  EXPECT_DOUBLE_EQ(to_number(m[1]), 1.5);
  EXPECT_DOUBLE_EQ(to_number(m[2]), 12);
  EXPECT_DOUBLE_EQ(to_number(m[3]), -4);
  EXPECT_DOUBLE_EQ(to_number(m[4]), 85);
  EXPECT_NE(src.find("\n$TOOL=TGUN\r"), std::string::npos);
  EXPECT_NE(src.find("\n$LOAD=LGUN\r"), std::string::npos);
  EXPECT_EQ(src.find("=TOOL_DATA["), std::string::npos) << "no numbered tool is selected";
  EXPECT_NE(src.find("tool: angled_gun_45 (tool.preset), set by this program"), std::string::npos);

  // RAPID: PERS tooldata tGun := [robhold, [trans, rot], [mass, cog, ...]].
  const std::string& mod = file_named(sets, "rapid", ".mod").text;
  m = find_match(mod, "PERS tooldata tGun := \\[TRUE,\\[\\[" + number + "," + number + "," + number + "\\],\\[" +
                          number + "," + number + "," + number + "," + number + "\\]\\],\\[" + number + ",\\[" +
                          number + "," + number + "," + number + "\\]");
  expect_pose(T, Vector3d(to_number(m[1]), to_number(m[2]), to_number(m[3])),
              from_wxyz(to_number(m[4]), to_number(m[5]), to_number(m[6]), to_number(m[7])), "RAPID tGun");
  EXPECT_DOUBLE_EQ(to_number(m[8]), 1.5);
  EXPECT_DOUBLE_EQ(to_number(m[9]), 12);
  EXPECT_DOUBLE_EQ(to_number(m[10]), -4);
  EXPECT_DOUBLE_EQ(to_number(m[11]), 85);

  // URScript: set_tcp(p[m, rad]) and set_payload(kg, [m]).
  const std::string& script = file_named(sets, "urscript", ".script").text;
  m = find_match(script, "set_tcp\\(p\\[" + number + ", " + number + ", " + number + ", " + number + ", " +
                             number + ", " + number + "\\]\\)");
  expect_pose(T, 1000 * Vector3d(to_number(m[1]), to_number(m[2]), to_number(m[3])),
              from_rotvec(Vector3d(to_number(m[4]), to_number(m[5]), to_number(m[6]))), "UR set_tcp");
  m = find_match(script, "set_payload\\(" + number + ", \\[" + number + ", " + number + ", " + number + "\\]\\)");
  EXPECT_DOUBLE_EQ(to_number(m[1]), 1.5);
  EXPECT_NEAR(to_number(m[2]), 0.012, 1e-9);
  EXPECT_NEAR(to_number(m[3]), -0.004, 1e-9);
  EXPECT_NEAR(to_number(m[4]), 0.085, 1e-9);

  // Fanuc: PR[m,1..6] = X Y Z W P R, then UTOOL[n]=PR[m] and UTOOL_NUM=n; the moves use UT n.
  ExportOptions fanuc = options;
  fanuc.fanuc_utool = 7;
  fanuc.fanuc_tool_register = 42;
  const auto fanuc_sets = make_programs(c.trajectory, c.robot, c.cell, fanuc, "arc", context());
  const std::string& ls = file_named(fanuc_sets, "fanuc", ".ls").text;
  std::array<double, 6> e{};
  for (int k = 0; k < 6; ++k) {
    m = find_match(ls, "PR\\[42," + std::to_string(k + 1) + "\\]=" + number + " ;");
    e[static_cast<std::size_t>(k)] = to_number(m[1]);
  }
  expect_pose(T, Vector3d(e[0], e[1], e[2]), rot_z(e[5] * kDeg) * rot_y(e[4] * kDeg) * rot_x(e[3] * kDeg),
              "Fanuc PR[42]");
  const auto register_at = ls.find("PR[42]=LPOS ;"), utool_at = ls.find("UTOOL[7]=PR[42] ;"),
             select_at = ls.find("UTOOL_NUM=7 ;"), first_move = ls.find("J P[1]");
  ASSERT_NE(register_at, std::string::npos);
  ASSERT_NE(utool_at, std::string::npos);
  ASSERT_NE(select_at, std::string::npos);
  EXPECT_LT(register_at, utool_at);
  EXPECT_LT(utool_at, select_at);
  EXPECT_LT(select_at, first_move);
  EXPECT_NE(ls.find("UT : 7,"), std::string::npos);
  EXPECT_EQ(ls.find("UT : 1,"), std::string::npos);
  EXPECT_NE(ls.find("OVERWRITES UTOOL[7]"), std::string::npos) << "the header says what it overwrites";
}

// ---- the flow output ----------------------------------------------------------------------------------

/// The arc with every third process move at half speed (its rows later): the trajectory's target
/// is 40 mm/s.
Case slowed_case() {
  Case c = kuka_case();
  c.trajectory.target_speed_mm_s = 40;
  double shift = 0;
  for (std::size_t i = 1; i < c.trajectory.points.size(); ++i) {
    auto& row = c.trajectory.points[i];
    if (row.segment == Segment::process && c.trajectory.points[i - 1].segment == Segment::process &&
        i % 3 == 0) {
      shift += row.t - c.trajectory.points[i - 1].t;  // this move takes twice as long
    }
    row.t += shift;
  }
  return c;
}

/// The flow value each move should have, from the rows' own chord and time step.
std::vector<double> expected_flow(const Case& c, const FlowOutput& flow) {
  const auto& rows = c.trajectory.points;
  std::vector<double> values(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::size_t from = i == 0 ? 1 : i;  // row 0's move is the joint move; it takes row 1's speed
    const double chord = (rows[from].T_base_tcp.translation() - rows[from - 1].T_base_tcp.translation()).norm();
    const double speed = chord / (rows[from].t - rows[from - 1].t);
    values[i] = std::min(1.0, std::max(flow.min, flow.at_target * speed / c.trajectory.target_speed_mm_s));
  }
  return values;
}

TEST(ProgramFlow, EveryProgramScalesTheAnalogOutputWithEachMovesSpeedClampedAtMin) {
  const Case c = slowed_case();
  ExportOptions options = all_formats();
  options.flow_output = {1, 0.8, 0.5};
  const auto sets = make_programs(c.trajectory, c.robot, c.cell, options, "arc", context());
  const std::vector<double> expected = expected_flow(c, options.flow_output);
  ASSERT_GT(*std::max_element(expected.begin(), expected.end()), 0.79);
  ASSERT_DOUBLE_EQ(*std::min_element(expected.begin(), expected.end()), 0.5) << "the floor binds";

  // KRL, RAPID, Fanuc: the value in force at each move (set before it when it changes).
  struct Reader {
    const char* format;
    const char* suffix;
    std::regex set, move;
  };
  const std::vector<Reader> readers = {
      {"krl", ".src", std::regex(R"(^(?:TRIGGER WHEN DISTANCE=0 DELAY=0 DO )?\$ANOUT\[1\]=(\S+)$)"),
       std::regex(R"(^LIN XP\d+)")},
      {"rapid", ".mod", std::regex(R"(^\s*SetAO aoFlow, (\S+);$)"), std::regex(R"(^\s*(MoveL|TriggL) p\d+)")},
      {"fanuc", ".ls", std::regex(R"(^\s*\d+:\s*AO\[1\]=(\S+) ;$)"), std::regex(R"(^\s*\d+:L P\[\d+\])")},
  };
  for (const Reader& reader : readers) {
    std::vector<double> seen;
    double current = NAN;
    bool after_last_move = false;
    for (const std::string& line : lines_of(file_named(sets, reader.format, reader.suffix).text)) {
      std::smatch m;
      if (std::regex_search(line, m, reader.set)) {
        current = to_number(m[1]);
        if (seen.size() == expected.size()) after_last_move = true;
      } else if (std::regex_search(line, m, reader.move)) {
        seen.push_back(current);
      }
    }
    ASSERT_EQ(seen.size(), expected.size()) << reader.format;
    for (std::size_t i = 0; i < seen.size(); ++i) {
      EXPECT_NEAR(seen[i], expected[i], 0.5e-3 + 1e-12) << reader.format << " move " << i;
    }
    EXPECT_TRUE(after_last_move) << reader.format << ": the output is reset after the last move";
  }

  // URScript follows the measured speed in a thread: the formula's numbers, read back.
  const std::string& script = file_named(sets, "urscript", ".script").text;
  const std::smatch m = find_match(script, R"(f = (\S+) \* speed / (\S+)\n\s*if f < (\S+):)");
  EXPECT_DOUBLE_EQ(to_number(m[1]), 0.8);
  EXPECT_DOUBLE_EQ(to_number(m[2]), 40);
  EXPECT_DOUBLE_EQ(to_number(m[3]), 0.5);
  EXPECT_NE(script.find("set_standard_analog_out(1, f)"), std::string::npos);
  EXPECT_LT(script.find("flow_thread = run flow()"), script.find("movel("));
  EXPECT_NE(script.find("kill flow_thread"), std::string::npos);
}

TEST(ProgramFlow, WithoutItNoAnalogOutputIsWrittenAndBadValuesAreRefused) {
  const Case c = slowed_case();
  const auto sets = make_programs(c.trajectory, c.robot, c.cell, all_formats(), "arc", context());
  for (const ProgramSet& set : sets) {
    for (const ProgramFile& file : set.files) {
      for (const char* word : {"ANOUT", "SetAO", "analog_out", "AO["}) {
        EXPECT_EQ(file.text.find(word), std::string::npos) << file.file_name << ": " << word;
      }
    }
  }
  ExportOptions krl;
  krl.formats = {"krl"};
  krl.flow_output = {1, 1.5, 0};  // $ANOUT takes at most 1
  EXPECT_THROW(make_programs(c.trajectory, c.robot, c.cell, krl, "arc", context()), std::invalid_argument);
  ExportOptions ur;
  ur.formats = {"urscript"};
  ur.flow_output = {2, 0.5, 0};  // two standard analog outputs, 0 and 1
  EXPECT_THROW(make_programs(c.trajectory, c.robot, c.cell, ur, "arc", context()), std::invalid_argument);
  ExportOptions floor_above = all_formats();
  floor_above.flow_output = {1, 0.5, 0.6};
  EXPECT_THROW(floor_above.validate(), std::invalid_argument);
  Case no_target = c;
  no_target.trajectory.target_speed_mm_s = 0;
  ExportOptions flow = all_formats();
  flow.flow_output = {1, 0.5, 0.1};
  EXPECT_THROW(make_programs(no_target.trajectory, c.robot, c.cell, flow, "arc", context()), std::runtime_error);
}

}  // namespace
}  // namespace solepath::io
