// Universal Robots program: NAME.script, one `def NAME():` ... `end` function and its call
// (FORMATS.md row "Universal Robots (URScript)").
//
// URScript has no work object: every target is a p[x, y, z, rx, ry, rz] pose of the TCP in the
// ROBOT BASE frame (metres, rotation vector from kinematics::to_rotation_vector), written inline.
// The tool is set with set_tcp from cell.T_flange_tcp. There is no configuration data either, so
// the program starts with movej to the first row's joints: the controller's own IK then stays on
// solepath's branch. Approach and retract rows are movel, process rows movep (constant tool
// speed, made for dispensing), each at that row's chord / time step, blend radius
// export.blend_mm (at most 0.45 of the shorter neighbouring move, so blends never overlap),
// none at the first and last rows. The gun switches from a thread started as the move before the
// switch point begins, which sleeps the remaining time and sets the output.
#include "program_writers.hpp"

#include "solepath/kinematics/rotation.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace solepath::io::detail {

namespace {

constexpr const char* kEol = "\n";
// Tool acceleration of movel / movep (m/s^2): the URScript default; the speeds are low.
constexpr const char* kToolAcceleration = "1.2";
// The joint move to the start (rad/s^2, rad/s): the arm may be anywhere before it, so slowly.
constexpr const char* kStartJointMotion = "a=0.5, v=0.5";
// Blends of neighbouring moves must not overlap: r_i + r_(i+1) <= chord.
constexpr double kMaxBlendFraction = 0.45;

std::string join(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + kEol;
  return text;
}

void add_thread(std::vector<std::string>& lines, const std::string& thread, double sleep_s,
                int output, bool on) {
  lines.push_back("  thread " + thread + "():");
  if (sleep_s > 0) lines.push_back("    sleep(" + fixed(sleep_s, 6) + ")");
  lines.push_back("    set_digital_out(" + std::to_string(output) + ", " + (on ? "True" : "False") + ")");
  lines.push_back("  end");
}

}  // namespace

std::string urscript_pose(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d p = T.translation() / 1000.0;
  const Eigen::Vector3d r = kinematics::to_rotation_vector(T.linear());
  return "p[" + fixed(p.x(), kMetreDecimals) + ", " + fixed(p.y(), kMetreDecimals) + ", " +
         fixed(p.z(), kMetreDecimals) + ", " + fixed(r.x(), kRadianDecimals) + ", " +
         fixed(r.y(), kRadianDecimals) + ", " + fixed(r.z(), kRadianDecimals) + "]";
}

bool is_universal_robot(const kinematics::Robot& robot) {
  return robot.vendor == "ur" || robot.vendor == "universal_robots";
}

ProgramSet write_urscript(const ProgramPlan& plan, const kinematics::Robot& robot,
                          const kinematics::Cell& cell, const ExportOptions& options,
                          const ProgramContext& context) {
  const std::string& name = plan.name;
  const int output = options.glue_output;
  std::vector<std::string> banner;
  if (!is_universal_robot(robot)) {
    banner.push_back("FORMAT DEMONSTRATION ONLY: " + ascii_text(robot.name) +
                     " is not a Universal Robots arm; do not run this on a UR");
  }
  std::vector<std::string> notes;
  notes.push_back("poses: p[x, y, z, rx, ry, rz] of the TCP in the ROBOT BASE frame (URScript has");
  notes.push_back("no work object); metres and rotation vector (rad)");
  notes.push_back("tool: " + tool_label(options) + ", set by this script: set_tcp (TCP in the flange");
  notes.push_back("frame) and set_payload (" + fixed(options.tool_mass_kg, 3) +
                  " kg, centre of gravity in the flange frame, m)");
  notes.push_back("move n is trajectory.csv row n; movej first puts the arm on solepath's branch");
  notes.push_back("speeds: v = chord / time step of each row (m/s); blend r <= " +
                  fixed(options.blend_mm, kMmDecimals) + " mm");
  notes.push_back("gun: set_digital_out(" + std::to_string(output) + "), on " +
                  fixed(plan.gun_on.before_end_s * 1000, 0) + " ms before move " +
                  std::to_string(plan.gun_on.move) + ", off " +
                  fixed(plan.gun_off.before_end_s * 1000, 0) + " ms before move " +
                  std::to_string(plan.gun_off.move) + " (timed threads)");
  const FlowOutput& flow = options.flow_output;
  const std::string flow_line =
      flow_note(plan, options, "set_standard_analog_out(" + std::to_string(flow.index) + ")");
  if (!flow_line.empty()) {
    notes.push_back(flow_line + ",");
    notes.push_back("by thread flow from the measured TCP speed (get_actual_tcp_speed) every cycle");
  }
  const std::vector<std::string> header =
      header_lines(plan, robot, cell, context, "Universal Robots URScript", notes, banner);

  std::vector<std::string> lines;
  for (const std::string& line : header) lines.push_back("# " + line);
  lines.push_back("def " + name + "():");
  lines.push_back("  set_tcp(" + urscript_pose(cell.T_flange_tcp) + ")");
  const std::vector<double>& com = options.tool_com_mm;
  lines.push_back("  set_payload(" + fixed(options.tool_mass_kg, 3) + ", [" +
                  fixed(com.at(0) / 1000, kMetreDecimals) + ", " + fixed(com.at(1) / 1000, kMetreDecimals) +
                  ", " + fixed(com.at(2) / 1000, kMetreDecimals) + "])");
  lines.push_back("  set_digital_out(" + std::to_string(output) + ", False)");
  if (!flow_line.empty()) {
    // The measured speed, so blends and the controller's own slowdowns are followed as well.
    const std::string index = std::to_string(flow.index);
    lines.push_back("  thread flow():");
    lines.push_back("    while True:");
    lines.push_back("      v = get_actual_tcp_speed()");
    lines.push_back("      speed = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) * 1000");
    lines.push_back("      f = " + fixed(flow.at_target, kFlowDecimals) + " * speed / " +
                    fixed(plan.target_speed_mm_s, kMmDecimals));
    lines.push_back("      if f < " + fixed(flow.min, kFlowDecimals) + ":");
    lines.push_back("        f = " + fixed(flow.min, kFlowDecimals));
    lines.push_back("      end");
    lines.push_back("      if f > 1:");
    lines.push_back("        f = 1");
    lines.push_back("      end");
    lines.push_back("      set_standard_analog_out(" + index + ", f)");
    lines.push_back("      sync()");
    lines.push_back("    end");
    lines.push_back("  end");
  }
  add_thread(lines, "gun_on", plan.gun_on.move == 0 ? 0 : plan.gun_on.after_start_s, output, true);
  add_thread(lines, "gun_off", plan.gun_off.move == 0 ? 0 : plan.gun_off.after_start_s, output, false);

  const kinematics::Joints& q0 = plan.rows.front().q;
  std::string start = "  movej([";
  for (std::size_t j = 0; j < 6; ++j) {
    if (j) start += ", ";
    start += fixed(q0[j], kRadianDecimals);
  }
  lines.push_back(start + "], " + kStartJointMotion + ")");

  if (!flow_line.empty()) lines.push_back("  flow_thread = run flow()");
  const auto& rows = plan.rows;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ProgramRow& row = rows[i];
    // A thread started here runs from the start of move i (the interpreter reaches the next
    // move command as the previous one ends or enters its blend).
    if (i == plan.gun_on.move) lines.push_back("  gun_on_thread = run gun_on()");
    if (i == plan.gun_off.move) lines.push_back("  gun_off_thread = run gun_off()");
    double blend_m = 0;
    if (!row.stop) {
      const double room = std::min(row.chord_mm, rows[i + 1].chord_mm) * kMaxBlendFraction;
      blend_m = std::min(options.blend_mm, room) / 1000.0;
    }
    const bool process = row.segment == kinematics::Segment::process;
    lines.push_back(std::string("  ") + (process ? "movep(" : "movel(") + urscript_pose(row.T_base_tcp) +
                    ", a=" + kToolAcceleration + ", v=" + fixed(row.speed_mm_s / 1000.0, 6) +
                    ", r=" + fixed(blend_m, kMetreDecimals) + ")");
  }
  lines.push_back("  set_digital_out(" + std::to_string(output) + ", False)");
  if (!flow_line.empty()) {
    lines.push_back("  kill flow_thread");
    lines.push_back("  set_standard_analog_out(" + std::to_string(flow.index) + ", 0)");
  }
  lines.push_back("end");
  lines.push_back(name + "()");

  ProgramSet set;
  set.format = "urscript";
  set.files.push_back({name + ".script", join(lines)});
  return set;
}

}  // namespace solepath::io::detail
