// The trajectory stage (docs/stages/trajectory.md).
#include "stage.hpp"

#include "saved_state.hpp"
#include "solepath/io/error.hpp"

#include <cmath>

namespace solepath::pipeline {

namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;
using namespace state;

class TrajectoryStage final : public Stage {
 public:
  std::string_view name() const override { return names::kTrajectory; }
  std::vector<std::string_view> sections() const override { return {names::kTrajectorySection}; }
  std::vector<std::string_view> results() const override { return {"trajectory.csv"}; }

  void run(ChainState& state) const override {
    state.trajectory =
        kinematics::plan_trajectory(state.joints, state.robot, state.cell, state.config.trajectory);
  }

  Json report(ChainState& state, const fs::path& dir) const override {
    const kinematics::Trajectory& t = state.trajectory;
    Json summary;

    Json slowdowns = Json::array();
    for (const kinematics::SlowDown& sd : t.slowdowns) {
      slowdowns.push_back({{"first_row", sd.first_row},
                           {"last_row", sd.last_row},
                           {"from_mm", sd.from_mm},
                           {"to_mm", sd.to_mm},
                           {"min_speed_mm_s", sd.min_speed_mm_s},
                           {"joint", sd.joint},
                           {"limit", sd.limit}});
    }
    state.report[names::kTrajectorySection] = {
        {"duration_s", t.duration_s},
        {"total_s", t.total_s},
        {"target_speed_mm_s", t.target_speed_mm_s},
        {"tcp_speed_mm_s", t.tcp_speed_mm_s},
        {"tcp_speed_min_mm_s", t.tcp_speed_min_mm_s},
        {"tcp_speed_max_mm_s", t.tcp_speed_max_mm_s},
        {"even_speed_share", t.even_speed_share},
        {"max_joint_speed_ratio", t.max_joint_speed_ratio},
        {"max_joint_accel_ratio", t.max_joint_accel_ratio},
        {"required_joint_speed_ratio", t.required_joint_speed_ratio},
        {"required_joint_accel_ratio", t.required_joint_accel_ratio},
        {"slowdowns", slowdowns},
        {"ramp_mm", t.ramp_mm},
        {"ramp_s", t.ramp_s},
        // The corner tolerance the programs blend with, and how far the
        // smooth reference strays from their straight moves.
        {"blend_mm", state.config.export_options.blend_mm},
        {"max_chord_deviation_mm", t.max_chord_deviation_mm},
        {"rows", t.points.size()},
        {"warnings", t.warnings}};
    summary = state.report[names::kTrajectorySection];
    const std::string csv = io::trajectory_csv(t);
    io::write_file_atomic(state.request.out / "trajectory.csv", csv);
    if (dir.empty()) return summary;
    io::write_file_atomic(dir / "trajectory.csv", csv);
    // The reference as the simulation follows it, every 10 ms: TCP, speed, joint ratios.
    io::CsvWriter ref(
        {"t_s", "x_mm", "y_mm", "z_mm", "speed_mm_s", "joint_speed_ratio", "joint_accel_ratio"});
    auto tcp_at = [&](double time) -> Eigen::Vector3d {
      return (kinematics::forward_kinematics(state.robot,
                                             kinematics::interpolate_joints(t, time).q) *
              state.cell.T_flange_tcp)
          .translation();
    };
    const long ticks = std::lround(std::floor(t.total_s / 0.01));
    for (long k = 0; k <= ticks; ++k) {
      const double time = k * 0.01;
      const kinematics::JointReference r = kinematics::interpolate_joints(t, time);
      double speed_ratio = 0, accel_ratio = 0;
      for (int j = 0; j < 6; ++j) {
        speed_ratio = std::max(speed_ratio, std::abs(r.dq[j]) / state.robot.max_speed[j]);
        accel_ratio = std::max(accel_ratio, std::abs(r.ddq[j]) / state.robot.max_accel[j]);
      }
      const double a = std::max(0.0, time - 0.0005), b = std::min(t.total_s, time + 0.0005);
      const double speed = b > a ? (tcp_at(b) - tcp_at(a)).norm() / (b - a) : 0.0;
      ref.add(time).add(tcp_at(time)).add(speed).add(speed_ratio).add(accel_ratio);
      ref.end_row();
    }
    io::write_file_atomic(dir / "reference.csv", ref.text());
    return summary;
  }

  bool save(const ChainState& chain, Json& state, const fs::path& dir) const override {
    const kinematics::Trajectory& t = chain.trajectory;

    Json slowdowns = Json::array();
    for (const auto& d : t.slowdowns) {
      slowdowns.push_back({{"first_row", d.first_row},
                           {"last_row", d.last_row},
                           {"from_mm", number(d.from_mm)},
                           {"to_mm", number(d.to_mm)},
                           {"min_speed_mm_s", number(d.min_speed_mm_s)},
                           {"joint", d.joint},
                           {"limit", d.limit}});
    }
    state = {{"duration_s", number(t.duration_s)},
             {"total_s", number(t.total_s)},
             {"target_speed_mm_s", number(t.target_speed_mm_s)},
             {"tcp_speed_mm_s", number(t.tcp_speed_mm_s)},
             {"tcp_speed_min_mm_s", number(t.tcp_speed_min_mm_s)},
             {"tcp_speed_max_mm_s", number(t.tcp_speed_max_mm_s)},
             {"even_speed_share", number(t.even_speed_share)},
             {"max_joint_speed_ratio", number(t.max_joint_speed_ratio)},
             {"max_joint_accel_ratio", number(t.max_joint_accel_ratio)},
             {"required_joint_speed_ratio", number(t.required_joint_speed_ratio)},
             {"required_joint_accel_ratio", number(t.required_joint_accel_ratio)},
             {"slowdowns", slowdowns},
             {"ramp_mm", number(t.ramp_mm)},
             {"ramp_s", number(t.ramp_s)},
             {"max_chord_deviation_mm", number(t.max_chord_deviation_mm)},
             {"warnings", t.warnings},
             {"rows_file", "state_rows.csv"}};
    std::vector<std::string> header{"i", "segment", "t_s"};
    for (const auto& name : pose_columns()) header.push_back(name);
    for (const auto& name : joint_columns("")) header.push_back(name);
    for (const auto& name : joint_columns("d")) header.push_back(name + "_s");
    for (const auto& name : joint_columns("dd")) header.push_back(name + "_s2");
    io::CsvWriter csv(header);
    for (std::size_t i = 0; i < t.points.size(); ++i) {
      const auto& p = t.points[i];
      csv.add(i).add(std::string(kinematics::to_string(p.segment))).add(p.t);
      add_pose(csv, p.T_base_tcp);
      add_joints(csv, p.q);
      add_joints(csv, p.dq);
      add_joints(csv, p.ddq);
      csv.end_row();
    }
    io::write_file_atomic(dir / "state_rows.csv", csv.text());
    return true;
  }

  void load(const fs::path& dir, const Json& state, ChainState& chain) const override {
    kinematics::Trajectory& t = chain.trajectory;

    const fs::path file = dir / read<std::string>(state, "rows_file", dir);
    const io::CsvTable table = io::read_csv(file);
    const std::size_t segment = table.column("segment"), time = table.column("t_s"),
                      pose = columns_of(table, pose_columns(), file),
                      q = columns_of(table, joint_columns(""), file);
    std::vector<std::string> dq_names, ddq_names;
    for (const auto& name : joint_columns("d")) dq_names.push_back(name + "_s");
    for (const auto& name : joint_columns("dd")) ddq_names.push_back(name + "_s2");
    const std::size_t dq = columns_of(table, dq_names, file),
                      ddq = columns_of(table, ddq_names, file);
    for (std::size_t r = 0; r < table.rows(); ++r) {
      kinematics::TrajectoryPoint p;
      const std::string& name = table.text(r, segment);
      bool known = false;
      for (auto s : {kinematics::Segment::approach, kinematics::Segment::process,
                     kinematics::Segment::retract}) {
        if (name == kinematics::to_string(s)) {
          p.segment = s;
          known = true;
        }
      }
      if (!known)
        throw io::FileError(file.string() + ": line " + std::to_string(r + 2) +
                            ": unknown segment '" + name + "'");
      p.t = table.number(r, time);
      p.T_base_tcp = read_pose(table, r, pose);
      p.q = read_joints(table, r, q);
      p.dq = read_joints(table, r, dq);
      p.ddq = read_joints(table, r, ddq);
      t.points.push_back(p);
    }
    t.duration_s = get_number(state, "duration_s", dir);
    t.total_s = get_number(state, "total_s", dir);
    t.target_speed_mm_s = get_number(state, "target_speed_mm_s", dir);
    t.tcp_speed_mm_s = get_number(state, "tcp_speed_mm_s", dir);
    t.tcp_speed_min_mm_s = get_number(state, "tcp_speed_min_mm_s", dir);
    t.tcp_speed_max_mm_s = get_number(state, "tcp_speed_max_mm_s", dir);
    t.even_speed_share = get_number(state, "even_speed_share", dir);
    t.max_joint_speed_ratio = get_number(state, "max_joint_speed_ratio", dir);
    t.max_joint_accel_ratio = get_number(state, "max_joint_accel_ratio", dir);
    t.required_joint_speed_ratio = get_number(state, "required_joint_speed_ratio", dir);
    t.required_joint_accel_ratio = get_number(state, "required_joint_accel_ratio", dir);
    t.ramp_mm = get_number(state, "ramp_mm", dir);
    t.ramp_s = get_number(state, "ramp_s", dir);
    t.max_chord_deviation_mm = get_number(state, "max_chord_deviation_mm", dir);
    const auto slowdowns = state.find("slowdowns");
    if (slowdowns == state.end() || !slowdowns->is_array()) {
      throw io::FileError((dir / "stage.json").string() + ": state.slowdowns must be a list");
    }
    for (const auto& d : *slowdowns) {
      kinematics::SlowDown slow;
      slow.first_row = static_cast<std::size_t>(read<long long>(d, "first_row", dir));
      slow.last_row = static_cast<std::size_t>(read<long long>(d, "last_row", dir));
      slow.from_mm = get_number(d, "from_mm", dir);
      slow.to_mm = get_number(d, "to_mm", dir);
      slow.min_speed_mm_s = get_number(d, "min_speed_mm_s", dir);
      slow.joint = static_cast<int>(read<long long>(d, "joint", dir));
      slow.limit = read<std::string>(d, "limit", dir);
      t.slowdowns.push_back(slow);
    }
    t.warnings = read<std::vector<std::string>>(state, "warnings", dir);
  }

  void show(const ChainState& state, ReportData& page) const override {
    page.add(state.trajectory);
  }
};

}  // namespace

const Stage& trajectory_stage() {
  static const TrajectoryStage stage;
  return stage;
}

}  // namespace solepath::pipeline
