// The controller-independent program plan: the trajectory's rows as moves with their speeds and
// exact stops, where the gun switches, and the header every writer's program opens with.
#include "program_writers.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace solepath::io::detail {

namespace {

// Rows closer than this carry no direction of travel, so no speed of their own (row 0 is the
// joint move's target and the start of the first Cartesian move).
constexpr double kMinChordMm = 1e-6;

// Speed of a move when the trajectory gives none at all (a single row).
constexpr double kFallbackSpeedMmS = 10;

// Slack for comparing switch times with row times (s).
constexpr double kTimeSlack = 1e-9;

bool finite(const Eigen::Isometry3d& T) { return T.matrix().allFinite(); }

/// The rows with their poses in the part frame, time steps and chords; the first and last
/// process rows into `plan`. Throws for rows no program can express.
void add_rows(const kinematics::Trajectory& trajectory, const kinematics::Cell& cell,
              ProgramPlan& plan) {
  const auto& points = trajectory.points;
  const Eigen::Isometry3d T_part_base = cell.T_base_part.inverse();
  bool any_process = false;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const kinematics::TrajectoryPoint& point = points[i];
    const std::string label = row_label(i, point.segment);
    if (!std::isfinite(point.t) || !finite(point.T_base_tcp) ||
        !std::all_of(point.q.begin(), point.q.end(), [](double v) { return std::isfinite(v); })) {
      throw std::runtime_error(label + " has a time, pose or joint that is not finite");
    }
    if (i > 0 && !(point.t > points[i - 1].t)) {
      throw std::runtime_error(label + " has t = " + message_number(point.t) +
                               " s, not after the previous row's " +
                               message_number(points[i - 1].t) + " s");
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
}

/// Speeds: chord / dt reproduces the trajectory's timing with constant speed on each move.
/// A row without a chord of its own (row 0, a pure reorientation) takes its neighbour's.
void set_speeds(std::vector<ProgramRow>& rows, double blend_mm) {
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
    rows[i].stop = i == 0 || i + 1 == rows.size() || blend_mm == 0;
  }
}

GunSwitch place_switch(const std::vector<ProgramRow>& rows, double t_switch, const char* what,
                       double lead_ms, std::size_t target_row) {
  GunSwitch s;
  if (t_switch < rows.front().t - kTimeSlack) {
    throw std::runtime_error(std::string(what) + " = " + message_number(lead_ms) +
                             " ms is longer than the " +
                             message_number(rows[target_row].t - rows.front().t) +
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

ProgramPlan plan_program(const kinematics::Trajectory& trajectory, const kinematics::Cell& cell,
                         const ExportOptions& options, const std::string& name) {
  ProgramPlan plan;
  plan.name = name;
  if (trajectory.points.empty()) throw std::runtime_error("the trajectory has no points");
  if (!finite(cell.T_base_part) || !finite(cell.T_flange_tcp)) {
    throw std::runtime_error("the cell's part or tool pose is not finite");
  }
  add_rows(trajectory, cell, plan);
  auto& rows = plan.rows;
  set_speeds(rows, options.blend_mm);
  plan.target_speed_mm_s = trajectory.target_speed_mm_s;
  const FlowOutput& flow = options.flow_output;
  if (flow.enabled()) {
    if (!(std::isfinite(plan.target_speed_mm_s) && plan.target_speed_mm_s > 0)) {
      throw std::runtime_error("export.flow_output needs the trajectory's target speed, which is " +
                               message_number(plan.target_speed_mm_s) + " mm/s");
    }
    // Linear in the move's own speed, so the bead's cross-section stays what it is at the target.
    for (ProgramRow& row : rows) {
      row.flow = std::max(flow.min, flow.at_target * row.speed_mm_s / plan.target_speed_mm_s);
    }
  }

  // Gun on: lead before the first process point; off: lead before the last.
  const double t_on = rows[plan.first_process].t - options.gun_on_lead_ms / 1000.0;
  const double t_off = rows[plan.last_process].t - options.gun_off_lead_ms / 1000.0;
  plan.gun_on = place_switch(rows, t_on, "gun_on_lead_ms", options.gun_on_lead_ms, plan.first_process);
  plan.gun_off = place_switch(rows, t_off, "gun_off_lead_ms", options.gun_off_lead_ms, plan.last_process);
  if (!(plan.gun_off.move > plan.gun_on.move)) {
    throw std::runtime_error("the gun would switch off (gun_off_lead_ms = " +
                             message_number(options.gun_off_lead_ms) +
                             ") on or before the move where it " +
                             "switches on: the process segment is too short for these lead times");
  }
  return plan;
}

std::string flow_text(const ProgramRow& row, std::string_view format) {
  return fixed(std::min(row.flow, flow_range(format).max_value), kFlowDecimals);
}

std::string flow_note(const ProgramPlan& plan, const ExportOptions& options, const std::string& how) {
  const FlowOutput& flow = options.flow_output;
  if (!flow.enabled()) return "";
  return "flow: " + how + " = max(" + fixed(flow.min, kFlowDecimals) + ", " +
         fixed(flow.at_target, kFlowDecimals) + " x speed / " +
         fixed(plan.target_speed_mm_s, kMmDecimals) + " mm/s) (export.flow_output)";
}

std::string tool_label(const ExportOptions& options) {
  return options.tool_name.empty() ? std::string("unnamed tool")
                                   : ascii_text(options.tool_name) + " (tool.preset)";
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
  for (const std::string& warning : context.warnings) {
    lines.push_back("WARNING (export.force): " + ascii_text(warning));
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

}  // namespace solepath::io::detail
