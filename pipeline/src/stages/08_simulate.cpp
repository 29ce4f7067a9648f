// The simulate stage (docs/stages/simulate.md).
#include "stage.hpp"

#include "saved_state.hpp"

namespace solepath::pipeline {

namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;
using namespace state;

class SimulateStage final : public Stage {
 public:
  std::string_view name() const override { return names::kSimulate; }
  std::vector<std::string_view> sections() const override { return {names::kSimulationSection}; }

  void run(ChainState& state) const override {
    state.tracking = kinematics::simulate_tracking(state.trajectory, state.robot, state.cell,
                                                   state.config.simulate);
  }

  Json report(ChainState& state, const fs::path& dir) const override {
    const kinematics::TrackingResult& r = state.tracking;
    Json summary;

    state.report[names::kSimulationSection] = {
        {"controller", r.controller},
        {"plant", r.plant},
        {"feedforward", r.feedforward},
        {"paper_start", r.paper_start},
        {"max_position_error_mm", r.max_position_error_mm},
        {"rms_position_error_mm", r.rms_position_error_mm},
        {"max_position_error_xyz_mm", vec(r.max_position_error_xyz_mm)},
        {"rms_position_error_xyz_mm", vec(r.rms_position_error_xyz_mm)},
        {"max_orientation_error_deg", r.max_orientation_error_deg},
        {"rms_orientation_error_deg", r.rms_orientation_error_deg},
        {"min_tool_plane_angle_deg", r.min_tool_plane_angle_deg},
        {"peak_time_s", r.peak_time_s},
        {"settle_time_s", r.settle_time_s},
        {"settle_fraction", state.config.simulate.settle_fraction},
        {"start_transient_peak_mm", r.start_transient_peak_mm},
        {"start_transient_settle_s", r.start_transient_settle_s},
        {"step_s", r.step_s},
        {"warnings", r.warnings}};
    summary = state.report[names::kSimulationSection];
    if (dir.empty()) return summary;
    io::CsvWriter csv({"t_s", "process", "x_ref_mm", "y_ref_mm", "z_ref_mm", "ex_mm", "ey_mm",
                       "ez_mm", "e_mm", "orientation_error_deg", "tool_plane_angle_deg"});
    for (const auto& s : r.samples) {
      csv.add(s.t).add(s.process ? 1 : 0).add(s.planned_tcp_mm).add(s.position_error_mm);
      csv.add(s.position_error_mm.norm()).add(s.orientation_error_deg);
      csv.add(s.tool_plane_angle_deg);
      csv.end_row();
    }
    io::write_file_atomic(dir / "tracking.csv", csv.text());
    return summary;
  }

  bool save(const ChainState& chain, Json& state, const fs::path& dir) const override {
    const kinematics::TrackingResult& r = chain.tracking;

    state = {{"controller", r.controller},
             {"plant", r.plant},
             {"feedforward", r.feedforward},
             {"paper_start", r.paper_start},
             {"max_position_error_mm", number(r.max_position_error_mm)},
             {"rms_position_error_mm", number(r.rms_position_error_mm)},
             {"max_position_error_xyz_mm", vector_json(r.max_position_error_xyz_mm)},
             {"rms_position_error_xyz_mm", vector_json(r.rms_position_error_xyz_mm)},
             {"max_orientation_error_deg", number(r.max_orientation_error_deg)},
             {"rms_orientation_error_deg", number(r.rms_orientation_error_deg)},
             {"min_tool_plane_angle_deg", number(r.min_tool_plane_angle_deg)},
             {"peak_time_s", number(r.peak_time_s)},
             {"settle_time_s", number(r.settle_time_s)},
             {"start_transient_peak_mm", number(r.start_transient_peak_mm)},
             {"start_transient_settle_s", number(r.start_transient_settle_s)},
             {"step_s", number(r.step_s)},
             {"warnings", r.warnings},
             {"samples_file", "state_samples.csv"}};
    std::vector<std::string> header{"t_s",
                                    "process",
                                    "ex_mm",
                                    "ey_mm",
                                    "ez_mm",
                                    "orientation_error_deg",
                                    "tool_plane_angle_deg",
                                    "planned_x_mm",
                                    "planned_y_mm",
                                    "planned_z_mm"};
    for (const auto& name : joint_columns("ref_")) header.push_back(name);
    for (const auto& name : joint_columns("sim_")) header.push_back(name);
    io::CsvWriter csv(header);
    for (const auto& s : r.samples) {
      csv.add(s.t).add(s.process ? 1 : 0).add(s.position_error_mm).add(s.orientation_error_deg);
      csv.add(s.tool_plane_angle_deg).add(s.planned_tcp_mm);
      add_joints(csv, s.q_ref);
      add_joints(csv, s.q_sim);
      csv.end_row();
    }
    io::write_file_atomic(dir / "state_samples.csv", csv.text());
    return true;
  }

  void load(const fs::path& dir, const Json& state, ChainState& chain) const override {
    kinematics::TrackingResult& r = chain.tracking;

    const fs::path file = dir / read<std::string>(state, "samples_file", dir);
    const io::CsvTable table = io::read_csv(file);
    const std::size_t t = table.column("t_s"), process = table.column("process"),
                      e = columns_of(table, {"ex_mm", "ey_mm", "ez_mm"}, file),
                      angle = table.column("orientation_error_deg"),
                      plane = table.column("tool_plane_angle_deg"),
                      planned =
                          columns_of(table, {"planned_x_mm", "planned_y_mm", "planned_z_mm"}, file),
                      ref = columns_of(table, joint_columns("ref_"), file),
                      sim = columns_of(table, joint_columns("sim_"), file);
    for (std::size_t row = 0; row < table.rows(); ++row) {
      kinematics::TrackingSample s;
      s.t = table.number(row, t);
      s.process = table.integer(row, process) != 0;
      s.position_error_mm = {table.number(row, e), table.number(row, e + 1),
                             table.number(row, e + 2)};
      s.orientation_error_deg = table.number(row, angle);
      s.tool_plane_angle_deg = table.number(row, plane);
      s.planned_tcp_mm = {table.number(row, planned), table.number(row, planned + 1),
                          table.number(row, planned + 2)};
      s.q_ref = read_joints(table, row, ref);
      s.q_sim = read_joints(table, row, sim);
      r.samples.push_back(s);
    }
    r.controller = read<std::string>(state, "controller", dir);
    r.plant = read<std::string>(state, "plant", dir);
    r.feedforward = read<bool>(state, "feedforward", dir);
    r.paper_start = read<bool>(state, "paper_start", dir);
    r.max_position_error_mm = get_number(state, "max_position_error_mm", dir);
    r.rms_position_error_mm = get_number(state, "rms_position_error_mm", dir);
    r.max_position_error_xyz_mm = get_vector(state, "max_position_error_xyz_mm", dir);
    r.rms_position_error_xyz_mm = get_vector(state, "rms_position_error_xyz_mm", dir);
    r.max_orientation_error_deg = get_number(state, "max_orientation_error_deg", dir);
    r.rms_orientation_error_deg = get_number(state, "rms_orientation_error_deg", dir);
    r.min_tool_plane_angle_deg = get_number(state, "min_tool_plane_angle_deg", dir);
    r.peak_time_s = get_number(state, "peak_time_s", dir);
    r.settle_time_s = get_number(state, "settle_time_s", dir);
    r.start_transient_peak_mm = get_number(state, "start_transient_peak_mm", dir);
    r.start_transient_settle_s = get_number(state, "start_transient_settle_s", dir);
    r.step_s = get_number(state, "step_s", dir);
    r.warnings = read<std::vector<std::string>>(state, "warnings", dir);
  }

  void show(const ChainState& state, ReportData& page) const override { page.add(state.tracking); }
};

}  // namespace

const Stage& simulate_stage() {
  static const SimulateStage stage;
  return stage;
}

}  // namespace solepath::pipeline
