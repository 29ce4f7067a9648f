// The ik stage (docs/stages/ik.md).
#include "stage.hpp"

#include "saved_state.hpp"
#include "solepath/io/error.hpp"
#include "solepath/kinematics/placement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

namespace solepath::pipeline {

namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;
using namespace state;

constexpr double kDeg = 180 / std::numbers::pi;

/// The robot the job runs on, into report.json before ik's own section. An OPW arm gives its
/// OPW parameters as "opw", a UR arm its DH lengths as "ur" instead (DESIGN.md).
Json robot_section(const kinematics::Robot& robot) {
  Json section = {{"name", robot.name},
                  {"vendor", robot.vendor},
                  {"verified", robot.verified},
                  {"class", kinematics::to_string(robot.kinematic_class)},
                  {"offsets_deg", joints_deg(robot.offsets)},
                  {"signs", robot.signs}};
  if (robot.kinematic_class == kinematics::KinematicClass::ur) {
    section["ur"] = {{"d1", robot.ur.d1}, {"a2", robot.ur.a2}, {"a3", robot.ur.a3},
                     {"d4", robot.ur.d4}, {"d5", robot.ur.d5}, {"d6", robot.ur.d6}};
  } else {
    section["opw"] = {{"a1", robot.opw.a1}, {"a2", robot.opw.a2}, {"b", robot.opw.b},
                      {"c1", robot.opw.c1}, {"c2", robot.opw.c2}, {"c3", robot.opw.c3},
                      {"c4", robot.opw.c4}};
  }
  return section;
}

/// The axes frames proposed within frames.tolerance_deg, those the gun's body clears, as ik's
/// choices (empty: frames proposed none, ik solves the poses themselves).
std::vector<std::vector<kinematics::AxisChoice>> axis_choices(const geometry::ToolPath& tools) {
  std::vector<std::vector<kinematics::AxisChoice>> choices(tools.candidates.size());
  for (std::size_t i = 0; i < tools.candidates.size(); ++i) {
    for (const geometry::AxisCandidate& c : tools.candidates[i]) {
      if (c.body_clear) choices[i].push_back({c.lean, c.lean_deg / kDeg});
    }
  }
  return choices;
}

/// cell.part_pose: auto. The sole rests on the table with its lowest point; the placement with
/// the largest margin is kept.
kinematics::JointPath place_and_solve(ChainState& state, kinematics::Spin spin) {
  const CellConfig& cell_config = state.config.cell;
  const Eigen::Isometry3d T_sole_mesh = state.frame.T_mesh_sole.inverse();
  double bottom = INFINITY;
  for (const Eigen::Vector3d& v : state.imported.mesh->vertices) {
    bottom = std::min(bottom, (T_sole_mesh * v).z());
  }
  kinematics::Placement placement =
      kinematics::place_part(state.tools.T_part_tcp, bottom, state.robot, state.cell,
                             state.config.ik, spin, cell_config.placement,
                             axis_choices(state.tools));
  state.cell.T_base_part = placement.T_base_part;
  state.report[names::kCellSection] = {{"part_pose_base", pose_json(state.cell.T_base_part)},
                                       {"tcp_flange", pose_json(state.cell.T_flange_tcp)},
                                       {"placement", "auto"},
                                       {"table_z_mm", placement.table_z_mm},
                                       {"table_z", cell_config.placement.table_z_mm ? "config" : "auto"},
                                       {"table_z_range_mm", placement.table_z_range_mm},
                                       {"placement_clearance", placement.clearance},
                                       {"placements_evaluated", placement.evaluated},
                                       {"placements_solved", placement.solved}};
  return std::move(placement.path);
}

/// cell.mesh_pose, or for a scan cell.scanner_pose (docs/calibration.md): the calibrated frame of
/// the mesh's coordinates in the base and the key it came from; nullopt when neither applies.
struct CalibratedMeshPose {
  Eigen::Isometry3d T_base_mesh;
  std::string key;
};
std::optional<CalibratedMeshPose> calibrated_mesh_pose(const ChainState& state) {
  const CellConfig& cell = state.config.cell;
  if (state.imported.kind == "scan" && !cell.scanner_pose.empty()) {
    if (!cell.part_pose.empty()) {
      throw ConfigError("cell.part_pose and cell.scanner_pose both place this scan: set one of them");
    }
    return CalibratedMeshPose{pose_from_xyzabc(cell.scanner_pose, "cell.scanner_pose"), "scanner_pose"};
  }
  if (!cell.mesh_pose.empty()) {
    return CalibratedMeshPose{pose_from_xyzabc(cell.mesh_pose, "cell.mesh_pose"), "mesh_pose"};
  }
  return std::nullopt;
}

/// Rim points whose chosen axis leans beyond frames.tolerance_deg (where only a larger lean
/// clears the gun's body).
int beyond_tolerance(const ChainState& state) {
  const kinematics::JointPath& j = state.joints;
  const std::vector<int> inputs = kinematics::input_poses_of(j);
  int count = 0;
  for (std::size_t i = 0; i < j.lean.size(); ++i) {
    if (inputs[i] >= 0 && j.lean[i] * kDeg > state.tools.tolerance_deg + 1e-6) ++count;
  }
  return count;
}

class IkStage final : public Stage {
 public:
  std::string_view name() const override { return names::kIk; }
  std::vector<std::string_view> sections() const override {
    return {names::kRobotSection, names::kCellSection, names::kIkSection};
  }

  std::vector<std::string_view> inputs() const override { return {"robot", "cell", "tool"}; }

  void run(ChainState& state) const override {
    // The robot and the cell are known before ik; they go into the report with it.
    state.report[names::kRobotSection] = robot_section(state.robot);
    const kinematics::Spin spin =
        state.tools.spin_free ? kinematics::Spin::free : kinematics::Spin::fixed;
    if (const auto calibrated = calibrated_mesh_pose(state)) {
      // T_base_sole = T_base_mesh * T_mesh_sole: the sole frame orient found, carried into the base.
      state.cell.T_base_part = calibrated->T_base_mesh * state.frame.T_mesh_sole;
      state.report[names::kCellSection] = {{"part_pose_base", pose_json(state.cell.T_base_part)},
                                           {"tcp_flange", pose_json(state.cell.T_flange_tcp)},
                                           {"placement", calibrated->key},
                                           {"mesh_pose_base", pose_json(calibrated->T_base_mesh)}};
    } else if (state.config.cell.part_pose.empty()) {
      state.joints = place_and_solve(state, spin);
      return;
    } else {
      state.cell.T_base_part = pose_from_xyzabc(state.config.cell.part_pose, "cell.part_pose");
      state.report[names::kCellSection] = {{"part_pose_base", pose_json(state.cell.T_base_part)},
                                           {"tcp_flange", pose_json(state.cell.T_flange_tcp)},
                                           {"placement", "config"}};
    }
    state.joints = kinematics::solve_ik(state.tools.T_part_tcp, state.robot, state.cell,
                                        state.config.ik, spin, axis_choices(state.tools));
  }

  Json report(ChainState& state, const fs::path& dir) const override {
    const kinematics::JointPath& j = state.joints;
    Json summary;

    state.report[names::kIkSection] = {{"robot", state.robot.name},
                                       {"reachable", j.reachable},
                                       {"unreachable", j.unreachable},
                                       {"branch", j.branch_name},
                                       {"spin", state.tools.spin_free ? "free" : "fixed"},
                                       {"max_fk_error_mm", j.max_fk_error_mm},
                                       {"max_joint_step_deg", j.max_joint_step_deg},
                                       {"min_wrist_angle_deg", j.min_wrist_angle_deg},
                                       {"min_clearance", j.min_clearance},
                                       {"closing_turns", j.closing_turns},
                                       {"max_lean_deg", j.max_lean_deg},
                                       {"p95_lean_deg", j.p95_lean_deg},
                                       {"beyond_tolerance_points", beyond_tolerance(state)},
                                       {"added_poses", j.added_poses}};
    summary = state.report[names::kIkSection];
    if (dir.empty()) return summary;
    io::CsvWriter csv({"i", "rim_i", "j1_deg", "j2_deg", "j3_deg", "j4_deg", "j5_deg", "j6_deg",
                       "spin_deg", "lean_deg"});
    const std::vector<int> inputs = kinematics::input_poses_of(j);
    for (std::size_t i = 0; i < j.q.size(); ++i) {
      csv.add(i);
      csv.add(inputs[i]);
      for (double v : j.q[i]) csv.add(v * kDeg);
      csv.add(i < j.spin.size() ? j.spin[i] * kDeg : 0.0);
      csv.add(i < j.lean.size() ? j.lean[i] * kDeg : 0.0);
      csv.end_row();
    }
    io::write_file_atomic(dir / "joints.csv", csv.text());
    return summary;
  }

  bool save(const ChainState& chain, Json& state, const fs::path& dir) const override {
    const kinematics::JointPath& j = chain.joints;

    const bool with_poses = j.T_base_tcp.size() == j.q.size();
    const bool with_spin = j.spin.size() == j.q.size() && !j.q.empty();
    state = {
        {"branch", j.branch},
        {"branch_name", j.branch_name},
        {"reachable", j.reachable},
        {"unreachable", j.unreachable},
        {"max_fk_error_mm", number(j.max_fk_error_mm)},
        {"max_joint_step_deg", number(j.max_joint_step_deg)},
        {"min_wrist_angle_deg", number(j.min_wrist_angle_deg)},
        {"min_clearance", number(j.min_clearance)},
        {"closing_turns", j.closing_turns},
        {"max_lean_deg", number(j.max_lean_deg)},
        {"p95_lean_deg", number(j.p95_lean_deg)},
        {"added_poses", j.added_poses},
        {"axis_choice", j.axis_choice},
        // The cell as ik completed it (cell.part_pose: auto places the sole), for the later stages.
        {"T_base_part", transform_json(chain.cell.T_base_part)},
        {"T_flange_tcp", transform_json(chain.cell.T_flange_tcp)},
        {"joints_file", "state_joints.csv"},
        {"with_poses", with_poses},
        {"with_spin", with_spin}};
    std::vector<std::string> header{"i"};
    for (const auto& name : joint_columns("")) header.push_back(name);
    if (with_poses) {
      for (const auto& name : pose_columns()) header.push_back(name);
    }
    if (with_spin) header.push_back("spin_rad");
    header.push_back("input_pose");
    header.push_back("lean_rad");
    io::CsvWriter csv(header);
    const std::vector<int> inputs = kinematics::input_poses_of(j);
    for (std::size_t i = 0; i < j.q.size(); ++i) {
      csv.add(i);
      add_joints(csv, j.q[i]);
      if (with_poses) add_pose(csv, j.T_base_tcp[i]);
      if (with_spin) csv.add(j.spin[i]);
      csv.add(inputs[i]);
      csv.add(i < j.lean.size() ? j.lean[i] : 0.0);
      csv.end_row();
    }
    io::write_file_atomic(dir / "state_joints.csv", csv.text());
    return true;
  }

  void load(const fs::path& dir, const Json& state, ChainState& chain) const override {
    kinematics::JointPath& j = chain.joints;

    const fs::path file = dir / read<std::string>(state, "joints_file", dir);
    const io::CsvTable table = io::read_csv(file);
    const std::size_t q = columns_of(table, joint_columns(""), file);
    const bool with_poses = read<bool>(state, "with_poses", dir);
    const std::size_t pose = with_poses ? columns_of(table, pose_columns(), file) : 0;
    const bool with_spin = read<bool>(state, "with_spin", dir);
    const std::size_t spin = with_spin ? table.column("spin_rad") : 0;
    const std::size_t input = table.column("input_pose"), lean = table.column("lean_rad");
    for (std::size_t r = 0; r < table.rows(); ++r) {
      j.q.push_back(read_joints(table, r, q));
      if (with_poses) j.T_base_tcp.push_back(read_pose(table, r, pose));
      if (with_spin) j.spin.push_back(table.number(r, spin));
      j.input_pose.push_back(static_cast<int>(table.number(r, input)));
      j.lean.push_back(table.number(r, lean));
    }
    j.max_lean_deg = get_number(state, "max_lean_deg", dir);
    j.p95_lean_deg = get_number(state, "p95_lean_deg", dir);
    j.added_poses = static_cast<int>(read<long long>(state, "added_poses", dir));
    j.axis_choice = read<std::vector<int>>(state, "axis_choice", dir);
    j.min_clearance = get_number(state, "min_clearance", dir);
    const auto turns = state.find("closing_turns");
    if (turns == state.end() || !turns->is_array() || turns->size() != 6) {
      throw io::FileError((dir / "stage.json").string() +
                          ": state.closing_turns must be six integers");
    }
    for (int k = 0; k < 6; ++k) j.closing_turns[k] = (*turns)[k].get<int>();
    j.branch = static_cast<int>(read<long long>(state, "branch", dir));
    j.branch_name = read<std::string>(state, "branch_name", dir);
    j.reachable = static_cast<int>(read<long long>(state, "reachable", dir));
    j.unreachable = static_cast<int>(read<long long>(state, "unreachable", dir));
    j.max_fk_error_mm = get_number(state, "max_fk_error_mm", dir);
    j.max_joint_step_deg = get_number(state, "max_joint_step_deg", dir);
    j.min_wrist_angle_deg = get_number(state, "min_wrist_angle_deg", dir);
    chain.cell.T_base_part = get_transform(state, "T_base_part", dir);
    chain.cell.T_flange_tcp = get_transform(state, "T_flange_tcp", dir);
  }

  void show(const ChainState& state, ReportData& page) const override { page.add(state.joints); }
};

}  // namespace

const Stage& ik_stage() {
  static const IkStage stage;
  return stage;
}

}  // namespace solepath::pipeline
