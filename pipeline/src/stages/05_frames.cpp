// The frames stage (docs/stages/frames.md).
#include "stage.hpp"

#include "saved_state.hpp"
#include "solepath/kinematics/rotation.hpp"
#include "solepath/io/error.hpp"

namespace solepath::pipeline {

namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;
using namespace state;

int candidate_count(const geometry::ToolPath& t) {
  int count = 0;
  for (const auto& cone : t.candidates) count += int(cone.size());
  return count;
}

int blocked_count(const geometry::ToolPath& t) {
  int count = 0;
  for (const auto& cone : t.candidates) {
    for (const geometry::AxisCandidate& c : cone) count += c.body_clear ? 0 : 1;
  }
  return count;
}

class FramesStage final : public Stage {
 public:
  std::string_view name() const override { return names::kFrames; }
  std::vector<std::string_view> sections() const override { return {names::kFramesSection}; }

  void run(ChainState& state) const override {
    state.tools = geometry::make_frames(state.path, state.frame, state.config.frames,
                                        state.imported.caster.get());
  }

  Json report(ChainState& state, const fs::path& dir) const override {
    const geometry::ToolPath& t = state.tools;
    Json summary;

    state.report[names::kFramesSection] = {{"method", t.method},
                                           {"flips", t.flips},
                                           {"max_normal_error_deg", t.max_normal_error_deg},
                                           {"tangent_axis", t.tangent_axis},
                                           {"spin", geometry::to_string(state.config.frames.spin)},
                                           {"spin_free", t.spin_free},
                                           {"body_leaned_points", t.body_leaned_points},
                                           {"max_body_lean_deg", t.max_body_lean_deg},
                                           {"tolerance_deg", t.tolerance_deg},
                                           {"axis_candidates", candidate_count(t)},
                                           {"body_blocked_candidates", blocked_count(t)},
                                           {"beyond_tolerance_points", t.beyond_tolerance_points}};
    summary = state.report[names::kFramesSection];
    if (dir.empty()) return summary;
    if (!t.candidates.empty()) {
      io::CsvWriter cone({"i", "c", "zx", "zy", "zz", "lean_deg", "body_clear"});
      for (std::size_t i = 0; i < t.candidates.size(); ++i) {
        for (std::size_t c = 0; c < t.candidates[i].size(); ++c) {
          const geometry::AxisCandidate& a = t.candidates[i][c];
          cone.add(i);
          cone.add(c);
          cone.add(Eigen::Vector3d(a.lean * t.T_part_tcp[i].linear().col(2)));
          cone.add(a.lean_deg);
          cone.add(a.body_clear ? 1 : 0);
          cone.end_row();
        }
      }
      io::write_file_atomic(dir / "axis_candidates.csv", cone.text());
    }
    io::CsvWriter csv(
        {"i", "x_mm", "y_mm", "z_mm", "qw", "qx", "qy", "qz", "xx", "xy", "xz", "zx", "zy", "zz"});
    for (std::size_t i = 0; i < t.T_part_tcp.size(); ++i) {
      const Json pose = pose_json(t.T_part_tcp[i]);
      csv.add(i);
      for (const auto& v : pose) csv.add(v.get<double>());
      csv.add(Eigen::Vector3d(t.T_part_tcp[i].linear().col(0)));
      csv.add(Eigen::Vector3d(t.T_part_tcp[i].linear().col(2)));
      csv.end_row();
    }
    io::write_file_atomic(dir / "frames_part.csv", csv.text());
    return summary;
  }

  bool save(const ChainState& chain, Json& state, const fs::path& dir) const override {
    const geometry::ToolPath& t = chain.tools;

    state = {{"method", t.method},
             {"tangent_axis", t.tangent_axis},
             {"spin_free", t.spin_free},
             {"flips", t.flips},
             {"max_normal_error_deg", number(t.max_normal_error_deg)},
             {"body_leaned_points", t.body_leaned_points},
             {"max_body_lean_deg", number(t.max_body_lean_deg)},
             {"tolerance_deg", number(t.tolerance_deg)},
             {"beyond_tolerance_points", t.beyond_tolerance_points},
             {"poses_file", "state_poses.csv"},
             {"candidates_file", "state_candidates.csv"}};
    std::vector<std::string> header{"i"};
    for (const auto& name : pose_columns()) header.push_back(name);
    io::CsvWriter csv(header);
    for (std::size_t i = 0; i < t.T_part_tcp.size(); ++i) {
      csv.add(i);
      add_pose(csv, t.T_part_tcp[i]);
      csv.end_row();
    }
    io::write_file_atomic(dir / "state_poses.csv", csv.text());
    std::vector<std::string> cone_header{"i", "c"};
    for (const auto& name : pose_columns()) cone_header.push_back(name);
    cone_header.push_back("lean_deg");
    cone_header.push_back("body_clear");
    io::CsvWriter cone(cone_header);
    for (std::size_t i = 0; i < t.candidates.size(); ++i) {
      for (std::size_t c = 0; c < t.candidates[i].size(); ++c) {
        const geometry::AxisCandidate& a = t.candidates[i][c];
        Eigen::Isometry3d lean = Eigen::Isometry3d::Identity();
        lean.linear() = a.lean;
        cone.add(i);
        cone.add(c);
        add_pose(cone, lean);
        cone.add(a.lean_deg);
        cone.add(a.body_clear ? 1 : 0);
        cone.end_row();
      }
    }
    io::write_file_atomic(dir / "state_candidates.csv", cone.text());
    return true;
  }

  void load(const fs::path& dir, const Json& state, ChainState& chain) const override {
    geometry::ToolPath& t = chain.tools;

    const fs::path file = dir / read<std::string>(state, "poses_file", dir);
    const io::CsvTable table = io::read_csv(file);
    const std::size_t pose = columns_of(table, pose_columns(), file);
    for (std::size_t r = 0; r < table.rows(); ++r)
      t.T_part_tcp.push_back(read_pose(table, r, pose));
    t.method = read<std::string>(state, "method", dir);
    t.tangent_axis = read<std::string>(state, "tangent_axis", dir);
    t.spin_free = read<bool>(state, "spin_free", dir);
    t.flips = static_cast<int>(read<long long>(state, "flips", dir));
    t.max_normal_error_deg = get_number(state, "max_normal_error_deg", dir);
    t.body_leaned_points = static_cast<int>(read<long long>(state, "body_leaned_points", dir));
    t.max_body_lean_deg = get_number(state, "max_body_lean_deg", dir);
    t.tolerance_deg = get_number(state, "tolerance_deg", dir);
    t.beyond_tolerance_points =
        static_cast<int>(read<long long>(state, "beyond_tolerance_points", dir));
    const fs::path cone_file = dir / read<std::string>(state, "candidates_file", dir);
    const io::CsvTable cone = io::read_csv(cone_file);
    const std::size_t lean = columns_of(cone, pose_columns(), cone_file);
    const std::size_t point = cone.column("i"), degrees = cone.column("lean_deg"),
                      clear = cone.column("body_clear");
    for (std::size_t r = 0; r < cone.rows(); ++r) {
      const double i = cone.number(r, point);
      if (!(i >= 0 && i < double(t.T_part_tcp.size()) && i >= double(t.candidates.size()) - 1)) {
        throw io::FileError(cone_file.string() + ": row " + std::to_string(r + 1) +
                            ": point index out of order or beyond the poses");
      }
      t.candidates.resize(std::size_t(i) + 1);
      t.candidates[std::size_t(i)].push_back(
          {read_pose(cone, r, lean).linear(), cone.number(r, degrees), cone.number(r, clear) != 0});
    }
  }

  void show(const ChainState& state, ReportData& page) const override { page.add(state.tools); }
};

}  // namespace

const Stage& frames_stage() {
  static const FramesStage stage;
  return stage;
}

}  // namespace solepath::pipeline
