// The safety gate before export (docs/safety.md), the one place that decides whether the arm can
// and may run the trajectory: it is checked as the controller will run it - every row, and every
// straight move between rows followed pose by pose with the inverse kinematics - before any
// program text exists. Independent of how ik and trajectory made the rows: this is the last look
// before a real arm moves. make_programs only formats what passed (or what export.force lets by).
#include "program_writers.hpp"
#include "solepath/geometry/ray_caster.hpp"
#include "solepath/geometry/tool_body.hpp"
#include "solepath/io/programs.hpp"
#include "solepath/kinematics/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>

namespace solepath::io {

namespace {

using detail::kPi;
using detail::kRadToDeg;
using detail::row_label;
constexpr double kDegToRad = kPi / 180.0;

// A row whose FK misses its pose by more than this has joints that do not belong to it: the
// controller would run another pose, and its configuration data would describe a different arm
// pose. The IK stage reaches 1e-6 mm; 0.01 mm is ten times the programs' printed precision, and
// 0.01 deg as fine in angle, far below anything that matters physically.
constexpr double kReachToleranceMm = 0.01;
constexpr double kReachToleranceRad = 0.01 * kDegToRad;
// Following a move ends at the IK solution of the next row's own pose, so it matches that row's
// joints to rounding; anything more is another solution or a whole turn of a joint.
constexpr double kArrivalToleranceRad = 1e-6;
// A move whose chord is below this carries no direction; it scales no step allowance.
constexpr double kMinChordMm = 1e-6;

// The name validate() and the problems use for a number.
std::string number(double value) { return detail::message_number(value); }

std::string degrees(double radians) {
  // Two decimals: the margins involved are degrees, and a message reads better short.
  return number(std::round(radians * kRadToDeg * 100) / 100);
}

Eigen::Isometry3d interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double f) {
  // The controllers' linear move: the position on the straight line, the orientation turning
  // about one fixed axis at a constant rate (quaternion slerp).
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = (1 - f) * a.translation() + f * b.translation();
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  T.linear() = qa.slerp(f, qb).toRotationMatrix();
  return T;
}

/// `solution` with each joint moved by whole turns to lie nearest `previous`.
kinematics::Joints unwrap_near(const kinematics::Joints& solution, const kinematics::Joints& previous) {
  kinematics::Joints q = solution;
  for (std::size_t j = 0; j < 6; ++j) {
    q[j] += 2 * kPi * std::round((previous[j] - q[j]) / (2 * kPi));
  }
  return q;
}

double largest_step(const kinematics::Joints& a, const kinematics::Joints& b, int& joint) {
  double step = 0;
  for (int j = 0; j < 6; ++j) {
    const double d = std::abs(a[static_cast<std::size_t>(j)] - b[static_cast<std::size_t>(j)]);
    if (d > step) {
      step = d;
      joint = j;
    }
  }
  return step;
}

/// Collects problems by kind: the first occurrence in words, and how many there were.
class Problems {
 public:
  void add(const std::string& kind, const std::string& message) {
    auto [it, fresh] = found_.try_emplace(kind, Entry{message, 0});
    if (fresh) order_.push_back(kind);
    ++it->second.count;
  }
  std::vector<std::string> lines() const {
    std::vector<std::string> out;
    for (const std::string& kind : order_) {
      const Entry& e = found_.at(kind);
      out.push_back(e.count > 1 ? e.first + " (" + std::to_string(e.count) + " places in all)"
                                : e.first);
    }
    return out;
  }

 private:
  struct Entry {
    std::string first;
    int count = 0;
  };
  std::map<std::string, Entry> found_;
  std::vector<std::string> order_;
};

/// The checks made at every pose, at a row or between rows.
class PoseChecks {
 public:
  PoseChecks(const kinematics::Robot& robot, const kinematics::Cell& cell,
             const geometry::RayCaster* sole, const Eigen::Isometry3d& T_mesh_part,
             const SafetyOptions& options, Problems& problems, SafetyReport& report)
      : robot_(robot), sole_(sole), T_mesh_base_(T_mesh_part * cell.T_base_part.inverse()),
        options_(options), problems_(problems), report_(report),
        body_(options.body()) {
    margin_ = options.joint_margin_deg * kDegToRad;
    wrist_margin_ = options.wrist_margin_deg * kDegToRad;
  }

  void check(const std::string& where, const Eigen::Isometry3d& T_base_tcp,
             const kinematics::Joints& q) {
    ++report_.poses_checked;
    for (std::size_t j = 0; j < 6; ++j) {
      const double room = std::min(q[j] - robot_.lower[j], robot_.upper[j] - q[j]);
      report_.min_joint_margin_deg = std::min(report_.min_joint_margin_deg, room * kRadToDeg);
      if (room < margin_) {
        const bool low = q[j] - robot_.lower[j] < robot_.upper[j] - q[j];
        problems_.add("margin", where + ": joint " + std::to_string(j + 1) + " = " +
                                    degrees(q[j]) + " deg is " + degrees(room) +
                                    " deg inside its " + (low ? "lower" : "upper") + " limit " +
                                    degrees(low ? robot_.lower[j] : robot_.upper[j]) +
                                    " deg (joint_margin_deg = " +
                                    number(options_.joint_margin_deg) + ")");
      }
    }
    const double wrist = kinematics::singularity_distance(robot_, q).wrist;
    report_.min_wrist_deg = std::min(report_.min_wrist_deg, wrist * kRadToDeg);
    if (wrist < wrist_margin_) {
      problems_.add("wrist", where + ": the wrist is " + degrees(wrist) +
                                 " deg from its singularity (wrist_margin_deg = " +
                                 number(options_.wrist_margin_deg) + ")");
    }
    const Eigen::Vector3d p = T_base_tcp.translation();
    if (options_.workspace_base_mm && !options_.workspace_base_mm->contains(p)) {
      problems_.add("workspace", where + ": the TCP at (" + number(p.x()) + ", " + number(p.y()) +
                                     ", " + number(p.z()) +
                                     ") mm in the base frame is outside the workspace box");
    }
    for (std::size_t k = 0; k < body_.size(); ++k) {
      const double depth = body_cut(T_mesh_base_ * T_base_tcp, body_[k]);
      if (depth >= 0) {
        problems_.add("body", where + ": the tool body (cylinder " + std::to_string(k + 1) +
                                  ", radius " + number(body_[k].radius_mm) +
                                  " mm) meets the sole mesh " + number(std::round(depth * 10) / 10) +
                                  " mm behind the TCP");
        break;
      }
    }
  }

 private:
  const kinematics::Robot& robot_;
  const geometry::RayCaster* sole_;
  Eigen::Isometry3d T_mesh_base_;
  const SafetyOptions& options_;
  Problems& problems_;
  SafetyReport& report_;
  std::vector<geometry::GunCylinder> body_;  // in the TCP frame
  double margin_ = 0, wrist_margin_ = 0;

  /// How far behind the TCP the deepest hit of one cylinder's cage lies (mm), or -1 when it is
  /// clear (geometry::body_cut). Each cylinder's end next to the nozzle starts
  /// kContactToleranceMm further back, so a nozzle resting on the sole does not count.
  double body_cut(const Eigen::Isometry3d& T_mesh_tcp, const geometry::GunCylinder& cylinder) {
    return geometry::body_cut(*sole_, T_mesh_tcp, cylinder, geometry::kContactToleranceMm, false,
                              &report_.body_rays);
  }
};

}  // namespace

void SafetyOptions::validate() const {
  options::check_fields(*this);
  auto positive = [](const char* field, double v) {
    if (!std::isfinite(v) || !(v > 0)) {
      throw std::invalid_argument(std::string(field) + " = " + number(v) + ": must be positive");
    }
  };
  if (workspace_base_mm) {
    const Eigen::Vector3d lo = workspace_base_mm->min(), hi = workspace_base_mm->max();
    if (!lo.allFinite() || !hi.allFinite() || !(lo.array() < hi.array()).all()) {
      throw std::invalid_argument("workspace_base_mm = [[" + number(lo.x()) + ", " +
                                  number(lo.y()) + ", " + number(lo.z()) + "], [" +
                                  number(hi.x()) + ", " + number(hi.y()) + ", " + number(hi.z()) +
                                  "]]: must be finite with min below max on every axis");
    }
  }
  if (body_radius_mm > 0 && !(body_length_mm > 0)) {
    throw std::invalid_argument("body_length_mm = " + number(body_length_mm) +
                                ": must be positive when body_radius_mm is set");
  }
  geometry::check_extra_cylinders(extra_cylinders);
  positive("line_step_mm", line_step_mm);
  positive("line_step_deg", line_step_deg);
}

std::vector<geometry::GunCylinder> SafetyOptions::body() const {
  return geometry::gun_body(body_radius_mm, body_length_mm, nozzle_length_mm, extra_cylinders);
}

std::vector<kinematics::ToolSolid> tool_body_solids(double body_radius_mm, double body_length_mm,
                                                    double nozzle_length_mm,
                                                    const Eigen::Isometry3d& T_flange_tcp) {
  if (!(body_radius_mm > 0 && body_length_mm > 0)) return {};
  // The body on the TCP's z axis, from far to near (z negative: behind the TCP).
  const double near = -nozzle_length_mm;
  double far = -(nozzle_length_mm + body_length_mm);
  // What lies behind the flange's plane is the arm's, not the tool's: the axis point z e_z is in
  // front of the flange where (z e_z - p) . n >= 0, p and n the flange's origin and z in the TCP.
  const Eigen::Isometry3d T_tcp_flange = T_flange_tcp.inverse();
  const Eigen::Vector3d p = T_tcp_flange.translation(), n = T_tcp_flange.linear().col(2);
  if (n.z() > 1e-9) far = std::max(far, p.dot(n) / n.z());
  if (!(near - far > 1e-9)) return {};
  kinematics::ToolSolid body;
  body.solid = kinematics::Solid::make_cylinder(body_radius_mm, near - far);
  body.T_tcp_solid = Eigen::Isometry3d(Eigen::Translation3d(0, 0, (near + far) / 2));
  return {body};
}

SafetyReport check_program_safety(const kinematics::Trajectory& trajectory,
                                  const kinematics::Robot& robot, const kinematics::Cell& cell,
                                  const geometry::RayCaster* sole,
                                  const Eigen::Isometry3d& T_mesh_part,
                                  const SafetyOptions& options,
                                  const CollisionSetup* collision) {
  options.validate();
  if (!options.body().empty() && !sole) {
    throw std::invalid_argument("body_radius_mm = " + number(options.body_radius_mm) +
                                ": the tool body check needs the sole mesh");
  }
  SafetyReport report;
  report.min_joint_margin_deg = INFINITY;
  report.min_wrist_deg = INFINITY;
  Problems problems;
  const auto& rows = trajectory.points;
  if (rows.empty()) {
    report.problems.push_back("the trajectory has no rows");
    return report;
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& q = rows[i].q;
    if (!rows[i].T_base_tcp.matrix().allFinite() ||
        !std::all_of(q.begin(), q.end(), [](double v) { return std::isfinite(v); })) {
      report.problems.push_back(row_label(i, rows[i].segment) +
                                " has a pose or joint that is not finite");
      return report;
    }
  }

  // The branch: the configuration of the first process row (ik keeps one for the whole path).
  // The path's spacing: the median chord between neighbouring process rows.
  std::size_t reference = rows.size();
  std::vector<double> process_chords;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].segment != kinematics::Segment::process) continue;
    if (reference == rows.size()) reference = i;
    if (i > 0 && rows[i - 1].segment == kinematics::Segment::process) {
      process_chords.push_back(
          (rows[i].T_base_tcp.translation() - rows[i - 1].T_base_tcp.translation()).norm());
    }
  }
  if (reference == rows.size()) {
    report.problems.push_back("the trajectory has no process rows");
    return report;
  }
  report.configuration = kinematics::configuration_index(robot, rows[reference].q);
  double spacing = INFINITY;
  if (!process_chords.empty()) {
    std::nth_element(process_chords.begin(),
                     process_chords.begin() + static_cast<long>(process_chords.size() / 2),
                     process_chords.end());
    spacing = std::max(process_chords[process_chords.size() / 2], kMinChordMm);
  }

  PoseChecks pose_checks(robot, cell, sole, T_mesh_part, options, problems, report);

  // The whole-arm collision check: one model per pair (docs/safety.md): the tool's body against
  // the sole is the Embree cage's above when it runs, FCL's everything else.
  std::optional<kinematics::ArmCollisionChecker> arm;
  if (collision) {
    kinematics::ArmCollisionOptions arm_options;
    arm_options.clearance_mm = collision->clearance_mm;
    arm_options.nozzle_length_mm = collision->nozzle_length_mm;
    arm_options.tool_against_sole = !(options.body_radius_mm > 0 && sole);
    arm.emplace(robot, cell.T_flange_tcp, collision->tool, collision->cell, arm_options);
  }
  // The joint motion from a to b at samples no joint moves more than sample_step_deg apart.
  auto sample_motion = [&](const kinematics::Joints& a, const kinematics::Joints& b,
                           const std::string& where, bool include_a) {
    if (!arm) return;
    int joint = 0;
    const double step = std::max(collision->sample_step_deg * kDegToRad, 1e-9);
    const int samples = std::max(1, static_cast<int>(std::ceil(largest_step(a, b, joint) / step)));
    for (int k = include_a ? 0 : 1; k <= samples; ++k) {
      kinematics::Joints q;
      for (std::size_t j = 0; j < 6; ++j) q[j] = a[j] + (b[j] - a[j]) * k / samples;
      const std::string at = samples > 1 && k < samples
                                 ? where + " (sample " + std::to_string(k) + " of " + std::to_string(samples) + ")"
                                 : where;
      for (const kinematics::Contact& c : arm->check(q, at)) {
        const kinematics::PairClearance& pair = arm->pairs()[static_cast<std::size_t>(c.pair)];
        problems.add("collision " + pair.a + " " + pair.b,
                     at + ": " + pair.a + " and " + pair.b + " are " +
                         number(std::round(c.distance_mm * 100) / 100) +
                         " mm apart, less than cell.clearance_mm = " + number(collision->clearance_mm));
      }
    }
  };
  if (arm) {
    if (collision->home) {
      sample_motion(*collision->home, rows.front().q, "the joint move from home to row 0", true);
    } else {
      sample_motion(rows.front().q, rows.front().q, row_label(0, rows.front().segment), true);
    }
  }
  const Eigen::Isometry3d T_tcp_flange = cell.T_flange_tcp.inverse();
  const double max_step = options.max_step_deg * kDegToRad;

  for (std::size_t i = 0; i < rows.size(); ++i) {
    const kinematics::TrajectoryPoint& row = rows[i];
    const std::string label = row_label(i, row.segment);

    // Reach: the row's joints are its pose, on the branch.
    const Eigen::Isometry3d T_fk = kinematics::forward_kinematics(robot, row.q) * cell.T_flange_tcp;
    const double error_mm = (T_fk.translation() - row.T_base_tcp.translation()).norm();
    const double error_rad = kinematics::rotation_angle_between(T_fk.linear(), row.T_base_tcp.linear());
    if (!(error_mm <= kReachToleranceMm && error_rad <= kReachToleranceRad)) {
      problems.add("reach", label + ": its joints reach " + number(error_mm) + " mm and " +
                                degrees(error_rad) + " deg away from its pose");
    }
    const int configuration = kinematics::configuration_index(robot, row.q);
    if (configuration != report.configuration) {
      problems.add("branch", label + ": on configuration " +
                                 kinematics::configuration_name(configuration) + ", not " +
                                 kinematics::configuration_name(report.configuration) +
                                 " like the process rows (the arm would pass a singularity)");
    }
    pose_checks.check(label, row.T_base_tcp, row.q);
    if (i == 0) continue;

    // The step between neighbouring rows.
    const kinematics::TrajectoryPoint& before = rows[i - 1];
    const double chord = (row.T_base_tcp.translation() - before.T_base_tcp.translation()).norm();
    int joint = 0;
    const double step = largest_step(row.q, before.q, joint);
    report.max_joint_step_deg = std::max(report.max_joint_step_deg, step * kRadToDeg);
    // Between process rows (neighbouring path points) the limit holds as it is; a move of the
    // approach or retract may be longer than the path's spacing and change a joint in proportion.
    const bool along_path = row.segment == kinematics::Segment::process &&
                            before.segment == kinematics::Segment::process;
    const double allowed = along_path ? max_step : max_step * std::max(1.0, chord / spacing);
    if (step > allowed) {
      problems.add("step", "rows " + std::to_string(i - 1) + " to " + std::to_string(i) +
                               ": joint " + std::to_string(joint + 1) + " moves " +
                               degrees(step) + " deg, more than " + degrees(allowed) +
                               " deg (max_step_deg = " + number(options.max_step_deg) +
                               (allowed > max_step ? " scaled by the move's length" : "") + ")");
    }

    // The move as the controller runs it: pose by pose, IK on the branch, nearest solution.
    const double angle = kinematics::rotation_angle_between(before.T_base_tcp.linear(),
                                                            row.T_base_tcp.linear());
    const int pieces = std::max({1, static_cast<int>(std::ceil(chord / options.line_step_mm)),
                                 static_cast<int>(std::ceil(angle * kRadToDeg / options.line_step_deg))});
    const std::string move = "the move from row " + std::to_string(i - 1) + " to " + std::to_string(i);
    kinematics::Joints q = before.q;
    bool followed = true;
    for (int k = 1; k <= pieces && followed; ++k) {
      const Eigen::Isometry3d T = interpolate(before.T_base_tcp, row.T_base_tcp, double(k) / pieces);
      const auto solutions = kinematics::inverse_kinematics(robot, T * T_tcp_flange);
      const kinematics::Joints& s =
          solutions[static_cast<std::size_t>(std::clamp(report.configuration, 0, 7))];
      const std::string where = move + ", " + number(std::round(chord * k / pieces * 10) / 10) +
                                " mm along";
      if (!std::all_of(s.begin(), s.end(), [](double v) { return std::isfinite(v); })) {
        problems.add("line_reach", where + ": out of reach on configuration " +
                                       kinematics::configuration_name(report.configuration));
        followed = false;
        break;
      }
      const kinematics::Joints next = unwrap_near(s, q);
      int jumping = 0;
      const double jump = largest_step(next, q, jumping);
      report.max_line_step_deg = std::max(report.max_line_step_deg, jump * kRadToDeg);
      if (jump > max_step) {
        problems.add("line_jump", where + ": joint " + std::to_string(jumping + 1) + " jumps " +
                                      degrees(jump) + " deg within " +
                                      number(std::round(chord / pieces * 100) / 100) +
                                      " mm (a singularity or a change of configuration on the way)");
        followed = false;
        break;
      }
      sample_motion(q, next, k < pieces ? where : label, false);
      q = next;
      if (k < pieces) pose_checks.check(where, T, q);
    }
    if (followed) {
      const double off = largest_step(q, row.q, joint);
      if (off > kArrivalToleranceRad) {
        problems.add("arrival", move + ": the controller following the straight move arrives with joint " +
                                    std::to_string(joint + 1) + " " + degrees(off) +
                                    " deg from the row's (another solution or a whole turn)");
      }
    }
  }
  if (arm) {
    report.clearance = arm->pairs();
    report.collision_poses = arm->poses_checked();
    report.collision_queries = arm->distance_queries();
  }
  report.problems = problems.lines();
  return report;
}

SafetyReport require_safe_program(const kinematics::Trajectory& trajectory,
                                  const kinematics::Robot& robot, const kinematics::Cell& cell,
                                  const geometry::RayCaster* sole,
                                  const Eigen::Isometry3d& T_mesh_part,
                                  const SafetyOptions& options, bool force,
                                  const CollisionSetup* collision) {
  SafetyReport report =
      check_program_safety(trajectory, robot, cell, sole, T_mesh_part, options, collision);
  if (!report.safe() && !force) {
    std::string message = report.problems.front();
    if (report.problems.size() > 1) {
      message += " (and " + std::to_string(report.problems.size() - 1) + " more)";
    }
    throw std::runtime_error(message + "; no program written (export.force writes it anyway)");
  }
  return report;
}

}  // namespace solepath::io
