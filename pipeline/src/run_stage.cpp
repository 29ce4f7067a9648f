// `solepath run-stage STAGE --input DIR/debug/NN_prev -o OUT [--set ...]`: re-runs STAGE and every
// stage after it from a dump, with changed options; the stages before STAGE are loaded from their
// dump folders instead of being run (docs/dumps.md). Also the exact state of each stage's output
// that makes this possible.
//
// Why STAGE and the rest, not STAGE alone: every later stage consumes the changed output, so an
// OUT holding a new rim with the old trajectory and programs would contradict itself; and the
// later stages are cheap next to an import of a large scan, which is what run-stage saves.
#include "run_stage.hpp"

#include "solepath/io/dump_readers.hpp"
#include "solepath/io/error.hpp"
#include "solepath/io/writers.hpp"
#include "solepath/pipeline/commands.hpp"

#include <cmath>
#include <cstdio>

namespace solepath::pipeline {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

int stage_index(std::string_view name) noexcept {
  for (std::size_t i = 0; i < kStageNames.size(); ++i) {
    if (kStageNames[i] == name) return static_cast<int>(i);
  }
  return -1;
}

std::string stage_folder_name(int index) {
  char prefix[16];
  std::snprintf(prefix, sizeof prefix, "%02d_", index + 1);
  return prefix + std::string(kStageNames.at(static_cast<std::size_t>(index)));
}

void copy_dump_folder(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::remove_all(to, ec);
  fs::create_directories(to.parent_path(), ec);
  // Hard links cost nothing for a large mesh.ply; dump files are only ever replaced by rename,
  // never written in place, so sharing the inode is safe.
  fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::create_hard_links, ec);
  if (ec) {
    fs::remove_all(to, ec);
    ec.clear();
    fs::copy(from, to, fs::copy_options::recursive, ec);
  }
  if (ec) throw io::FileError(to.string() + ": cannot copy the dump of " + from.string() + " (" + ec.message() + ")");
}

// ---------------------------------------------------------------------------------------------
// State: small helpers

namespace {

/// JSON has no NaN or infinity; they are written as strings.
Json number(double value) {
  if (std::isfinite(value)) return value;
  return io::format_number(value);
}

double get_number(const Json& state, const char* key, const fs::path& dir) {
  const auto it = state.find(key);
  if (it != state.end()) {
    if (it->is_number()) return it->get<double>();
    if (it->is_string()) {
      const std::string text = it->get<std::string>();
      if (text == "nan") return std::nan("");
      if (text == "inf") return INFINITY;
      if (text == "-inf") return -INFINITY;
    }
  }
  throw io::FileError((dir / "stage.json").string() + ": state." + key + " is missing or not a number");
}

long long get_integer(const Json& state, const char* key, const fs::path& dir) {
  const auto it = state.find(key);
  if (it == state.end() || !it->is_number_integer()) {
    throw io::FileError((dir / "stage.json").string() + ": state." + key + " is missing or not an integer");
  }
  return it->get<long long>();
}

std::string get_string(const Json& state, const char* key, const fs::path& dir) {
  const auto it = state.find(key);
  if (it == state.end() || !it->is_string()) {
    throw io::FileError((dir / "stage.json").string() + ": state." + key + " is missing or not a string");
  }
  return it->get<std::string>();
}

bool get_bool(const Json& state, const char* key, const fs::path& dir) {
  const auto it = state.find(key);
  if (it == state.end() || !it->is_boolean()) {
    throw io::FileError((dir / "stage.json").string() + ": state." + key + " is missing or not true/false");
  }
  return it->get<bool>();
}

std::vector<std::string> get_strings(const Json& state, const char* key, const fs::path& dir) {
  const auto it = state.find(key);
  std::vector<std::string> out;
  if (it == state.end() || !it->is_array()) {
    throw io::FileError((dir / "stage.json").string() + ": state." + key + " is missing or not a list");
  }
  for (const auto& item : *it) out.push_back(item.get<std::string>());
  return out;
}

Json vector_json(const Eigen::Vector3d& v) { return Json::array({number(v.x()), number(v.y()), number(v.z())}); }

Eigen::Vector3d get_vector(const Json& state, const char* key, const fs::path& dir) {
  const auto it = state.find(key);
  if (it == state.end() || !it->is_array() || it->size() != 3) {
    throw io::FileError((dir / "stage.json").string() + ": state." + key + " must be three numbers");
  }
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) v[k] = get_number(Json::object({{"v", (*it)[k]}}), "v", dir);
  return v;
}

/// A transform as its top three rows, [[r00, r01, r02, t0], ...], every number exact.
Json transform_json(const Eigen::Isometry3d& T) {
  Json rows = Json::array();
  for (int r = 0; r < 3; ++r) {
    Json row = Json::array();
    for (int c = 0; c < 4; ++c) row.push_back(T.matrix()(r, c));
    rows.push_back(row);
  }
  return rows;
}

Eigen::Isometry3d get_transform(const Json& state, const char* key, const fs::path& dir) {
  const auto it = state.find(key);
  bool ok = it != state.end() && it->is_array() && it->size() == 3;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; ok && r < 3; ++r) {
    const Json& row = (*it)[r];
    ok = row.is_array() && row.size() == 4;
    for (int c = 0; ok && c < 4; ++c) {
      ok = row[c].is_number();
      if (ok) T.matrix()(r, c) = row[c].get<double>();
    }
  }
  if (!ok) {
    throw io::FileError((dir / "stage.json").string() + ": state." + key +
                        " must be a transform's three rows of four numbers");
  }
  return T;
}

/// Columns of a pose: position, then the rotation's columns (the tool's x, y and z axes).
std::vector<std::string> pose_columns() {
  return {"x_mm", "y_mm", "z_mm", "xx", "xy", "xz", "yx", "yy", "yz", "zx", "zy", "zz"};
}

void add_pose(io::CsvWriter& csv, const Eigen::Isometry3d& T) {
  csv.add(Eigen::Vector3d(T.translation()));
  for (int c = 0; c < 3; ++c) csv.add(Eigen::Vector3d(T.linear().col(c)));
}

Eigen::Isometry3d read_pose(const io::CsvTable& table, std::size_t row, std::size_t first) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int k = 0; k < 3; ++k) T.translation()[k] = table.number(row, first + k);
  for (int c = 0; c < 3; ++c) {
    for (int k = 0; k < 3; ++k) T.linear()(k, c) = table.number(row, first + 3 + 3 * c + k);
  }
  return T;
}

/// The first column of a run of `names`, checked to follow each other in the header.
std::size_t columns_of(const io::CsvTable& table, const std::vector<std::string>& names,
                       const fs::path& file) {
  const std::size_t first = table.column(names.front());
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (first + k >= table.header().size() || table.header()[first + k] != names[k]) {
      throw io::FileError(file.string() + ": expected column '" + names[k] + "' after '" +
                          names.front() + "'");
    }
  }
  return first;
}

std::vector<std::string> joint_columns(const std::string& prefix) {
  std::vector<std::string> names;
  for (int j = 1; j <= 6; ++j) names.push_back(prefix + "j" + std::to_string(j) + "_rad");
  return names;
}

void add_joints(io::CsvWriter& csv, const kinematics::Joints& q) {
  for (double v : q) csv.add(v);
}

kinematics::Joints read_joints(const io::CsvTable& table, std::size_t row, std::size_t first) {
  kinematics::Joints q{};
  for (int j = 0; j < 6; ++j) q[j] = table.number(row, first + j);
  return q;
}

std::string loop2_csv(const geometry::Polyline2& loop) {
  io::CsvWriter csv({"i", "x_mm", "y_mm"});
  for (std::size_t i = 0; i < loop.points.size(); ++i) {
    csv.add(i).add(loop.points[i].x()).add(loop.points[i].y());
    csv.end_row();
  }
  return csv.text();
}

geometry::Polyline2 read_loop2(const fs::path& file, bool closed) {
  const io::CsvTable table = io::read_csv(file);
  const std::size_t x = table.column("x_mm"), y = table.column("y_mm");
  geometry::Polyline2 loop;
  loop.closed = closed;
  for (std::size_t r = 0; r < table.rows(); ++r) loop.points.emplace_back(table.number(r, x), table.number(r, y));
  return loop;
}

/// Writes a file the stage's own dump did not already write.
void write_if_missing(const fs::path& file, const std::function<std::string()>& text) {
  std::error_code ec;
  if (!fs::exists(file, ec)) io::write_file_atomic(file, text());
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// State of each stage

void save_state(const io::ImportedMesh& m, const StateContext&, Json& state, const fs::path& dir) {
  state = {{"file_name", fs::path(m.path).filename().string()},  // never an absolute path
           {"format", m.format},
           {"units", m.units},
           {"scale_to_mm", number(m.scale_to_mm)},
           {"sha256", m.sha256},
           {"removed_triangles", m.removed_triangles},
           {"warnings", m.warnings},
           {"mesh_file", "mesh.ply"}};
  write_if_missing(dir / "mesh.ply", [&] { return io::ply_mesh(*m.mesh); });
}

void load_state(const fs::path& dir, const Json& state, StateContext&, io::ImportedMesh& m) {
  io::PlyData ply = io::read_ply_data(dir / get_string(state, "mesh_file", dir));
  if (ply.triangles.empty()) throw io::FileError((dir / "mesh.ply").string() + ": no faces");
  auto mesh = std::make_shared<geometry::TriMesh>();
  mesh->vertices = std::move(ply.points);
  mesh->triangles = std::move(ply.triangles);
  m.mesh = mesh;
  m.caster = std::make_shared<const geometry::RayCaster>(m.mesh);
  m.path = get_string(state, "file_name", dir);
  m.format = get_string(state, "format", dir);
  m.units = get_string(state, "units", dir);
  m.scale_to_mm = get_number(state, "scale_to_mm", dir);
  m.sha256 = get_string(state, "sha256", dir);
  m.removed_triangles = static_cast<int>(get_integer(state, "removed_triangles", dir));
  m.warnings = get_strings(state, "warnings", dir);
}

void save_state(const geometry::SoleFrame& f, const StateContext&, Json& state, const fs::path&) {
  state = {{"T_mesh_sole", transform_json(f.T_mesh_sole)},
           {"method", f.method},
           {"confidence", number(f.confidence)}};
}

void load_state(const fs::path& dir, const Json& state, StateContext&, geometry::SoleFrame& f) {
  f.T_mesh_sole = get_transform(state, "T_mesh_sole", dir);
  f.method = get_string(state, "method", dir);
  f.confidence = get_number(state, "confidence", dir);
}

void save_state(const geometry::Rim& r, const StateContext&, Json& state, const fs::path& dir) {
  state = {{"method", r.method},
           {"section_z_mm", number(r.section_z)},
           {"top_z_mm", number(r.top_z)},
           {"length_mm", number(r.length_mm)},
           {"rim_closed", r.rim.closed},
           {"outline_closed", r.outline.closed},
           {"inset_closed", r.inset.closed},
           {"warnings", r.warnings},
           {"rim_file", "rim.ply"},
           {"outline_file", "outline_sole.csv"},
           {"inset_file", "inset_sole.csv"},
           {"section_loops_file", "state_section_loops.csv"}};
  write_if_missing(dir / "rim.ply", [&] { return io::ply_points(r.rim.points, r.rim.normals); });
  io::CsvWriter loops({"loop", "closed", "z_mm", "x_mm", "y_mm"});
  for (std::size_t l = 0; l < r.section_loops.size(); ++l) {
    const double z = l < r.section_loop_z.size() ? r.section_loop_z[l] : std::nan("");
    for (const auto& p : r.section_loops[l].points) {
      loops.add(l).add(r.section_loops[l].closed ? 1 : 0).add(z).add(p.x()).add(p.y());
      loops.end_row();
    }
  }
  io::write_file_atomic(dir / "state_section_loops.csv", loops.text());
  write_if_missing(dir / "outline_sole.csv", [&] { return loop2_csv(r.outline); });
  write_if_missing(dir / "inset_sole.csv", [&] { return loop2_csv(r.inset); });
}

void load_state(const fs::path& dir, const Json& state, StateContext&, geometry::Rim& r) {
  const fs::path rim_file = dir / get_string(state, "rim_file", dir);
  io::PlyData ply = io::read_ply_data(rim_file);
  if (ply.normals.size() != ply.points.size()) throw io::FileError(rim_file.string() + ": no normals");
  r.rim.points = std::move(ply.points);
  r.rim.normals = std::move(ply.normals);
  r.rim.closed = get_bool(state, "rim_closed", dir);
  r.outline = read_loop2(dir / get_string(state, "outline_file", dir), get_bool(state, "outline_closed", dir));
  r.inset = read_loop2(dir / get_string(state, "inset_file", dir), get_bool(state, "inset_closed", dir));
  r.method = get_string(state, "method", dir);
  r.section_z = get_number(state, "section_z_mm", dir);
  r.top_z = get_number(state, "top_z_mm", dir);
  r.length_mm = get_number(state, "length_mm", dir);
  const fs::path loops_file = dir / get_string(state, "section_loops_file", dir);
  const io::CsvTable loops = io::read_csv(loops_file);
  const std::size_t loop = loops.column("loop"), closed = loops.column("closed"), z = loops.column("z_mm"),
                    x = loops.column("x_mm"), y = loops.column("y_mm");
  for (std::size_t row = 0; row < loops.rows(); ++row) {
    const auto l = static_cast<std::size_t>(loops.integer(row, loop));
    if (l > r.section_loops.size()) throw io::FileError(loops_file.string() + ": loops out of order");
    if (l == r.section_loops.size()) {
      r.section_loops.emplace_back();
      r.section_loops.back().closed = loops.integer(row, closed) != 0;
      r.section_loop_z.push_back(loops.number(row, z));
    }
    r.section_loops.back().points.emplace_back(loops.number(row, x), loops.number(row, y));
  }
  r.warnings = get_strings(state, "warnings", dir);
}

void save_state(const geometry::RimPath& p, const StateContext&, Json& state, const fs::path& dir) {
  state = {{"length_mm", number(p.length)}, {"path_file", "path.csv"}};
  write_if_missing(dir / "path.csv", [&] { return io::path_csv(p); });
}

void load_state(const fs::path& dir, const Json& state, StateContext&, geometry::RimPath& p) {
  const fs::path file = dir / get_string(state, "path_file", dir);
  const io::CsvTable table = io::read_csv(file);
  const std::size_t s = table.column("s_mm"), x = columns_of(table, {"x_mm", "y_mm", "z_mm"}, file),
                    n = columns_of(table, {"nx", "ny", "nz"}, file),
                    t = columns_of(table, {"tx", "ty", "tz"}, file);
  for (std::size_t r = 0; r < table.rows(); ++r) {
    p.s.push_back(table.number(r, s));
    p.points.emplace_back(table.number(r, x), table.number(r, x + 1), table.number(r, x + 2));
    p.normals.emplace_back(table.number(r, n), table.number(r, n + 1), table.number(r, n + 2));
    p.tangents.emplace_back(table.number(r, t), table.number(r, t + 1), table.number(r, t + 2));
  }
  p.length = get_number(state, "length_mm", dir);
}

void save_state(const geometry::ToolPath& t, const StateContext&, Json& state, const fs::path& dir) {
  state = {{"method", t.method},
           {"tangent_axis", t.tangent_axis},
           {"spin_free", t.spin_free},
           {"flips", t.flips},
           {"max_normal_error_deg", number(t.max_normal_error_deg)},
           {"poses_file", "state_poses.csv"}};
  std::vector<std::string> header{"i"};
  for (const auto& name : pose_columns()) header.push_back(name);
  io::CsvWriter csv(header);
  for (std::size_t i = 0; i < t.T_part_tcp.size(); ++i) {
    csv.add(i);
    add_pose(csv, t.T_part_tcp[i]);
    csv.end_row();
  }
  io::write_file_atomic(dir / "state_poses.csv", csv.text());
}

void load_state(const fs::path& dir, const Json& state, StateContext&, geometry::ToolPath& t) {
  const fs::path file = dir / get_string(state, "poses_file", dir);
  const io::CsvTable table = io::read_csv(file);
  const std::size_t pose = columns_of(table, pose_columns(), file);
  for (std::size_t r = 0; r < table.rows(); ++r) t.T_part_tcp.push_back(read_pose(table, r, pose));
  t.method = get_string(state, "method", dir);
  t.tangent_axis = get_string(state, "tangent_axis", dir);
  t.spin_free = get_bool(state, "spin_free", dir);
  t.flips = static_cast<int>(get_integer(state, "flips", dir));
  t.max_normal_error_deg = get_number(state, "max_normal_error_deg", dir);
}

void save_state(const kinematics::JointPath& j, const StateContext& context, Json& state,
                const fs::path& dir) {
  const bool with_poses = j.T_base_tcp.size() == j.q.size();
  const bool with_spin = j.spin.size() == j.q.size() && !j.q.empty();
  state = {{"branch", j.branch},
           {"branch_name", j.branch_name},
           {"reachable", j.reachable},
           {"unreachable", j.unreachable},
           {"max_fk_error_mm", number(j.max_fk_error_mm)},
           {"max_joint_step_deg", number(j.max_joint_step_deg)},
           {"min_wrist_angle_deg", number(j.min_wrist_angle_deg)},
           {"min_clearance", number(j.min_clearance)},
           {"closing_turns", j.closing_turns},
           // The cell as ik completed it (cell.part_pose: auto places the sole), for the later stages.
           {"T_base_part", transform_json(context.cell.T_base_part)},
           {"T_flange_tcp", transform_json(context.cell.T_flange_tcp)},
           {"joints_file", "state_joints.csv"},
           {"with_poses", with_poses},
           {"with_spin", with_spin}};
  std::vector<std::string> header{"i"};
  for (const auto& name : joint_columns("")) header.push_back(name);
  if (with_poses) {
    for (const auto& name : pose_columns()) header.push_back(name);
  }
  if (with_spin) header.push_back("spin_rad");
  io::CsvWriter csv(header);
  for (std::size_t i = 0; i < j.q.size(); ++i) {
    csv.add(i);
    add_joints(csv, j.q[i]);
    if (with_poses) add_pose(csv, j.T_base_tcp[i]);
    if (with_spin) csv.add(j.spin[i]);
    csv.end_row();
  }
  io::write_file_atomic(dir / "state_joints.csv", csv.text());
}

void load_state(const fs::path& dir, const Json& state, StateContext& context, kinematics::JointPath& j) {
  const fs::path file = dir / get_string(state, "joints_file", dir);
  const io::CsvTable table = io::read_csv(file);
  const std::size_t q = columns_of(table, joint_columns(""), file);
  const bool with_poses = get_bool(state, "with_poses", dir);
  const std::size_t pose = with_poses ? columns_of(table, pose_columns(), file) : 0;
  const bool with_spin = get_bool(state, "with_spin", dir);
  const std::size_t spin = with_spin ? table.column("spin_rad") : 0;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    j.q.push_back(read_joints(table, r, q));
    if (with_poses) j.T_base_tcp.push_back(read_pose(table, r, pose));
    if (with_spin) j.spin.push_back(table.number(r, spin));
  }
  j.min_clearance = get_number(state, "min_clearance", dir);
  const auto turns = state.find("closing_turns");
  if (turns == state.end() || !turns->is_array() || turns->size() != 6) {
    throw io::FileError((dir / "stage.json").string() + ": state.closing_turns must be six integers");
  }
  for (int k = 0; k < 6; ++k) j.closing_turns[k] = (*turns)[k].get<int>();
  j.branch = static_cast<int>(get_integer(state, "branch", dir));
  j.branch_name = get_string(state, "branch_name", dir);
  j.reachable = static_cast<int>(get_integer(state, "reachable", dir));
  j.unreachable = static_cast<int>(get_integer(state, "unreachable", dir));
  j.max_fk_error_mm = get_number(state, "max_fk_error_mm", dir);
  j.max_joint_step_deg = get_number(state, "max_joint_step_deg", dir);
  j.min_wrist_angle_deg = get_number(state, "min_wrist_angle_deg", dir);
  context.cell.T_base_part = get_transform(state, "T_base_part", dir);
  context.cell.T_flange_tcp = get_transform(state, "T_flange_tcp", dir);
}

void save_state(const kinematics::Trajectory& t, const StateContext&, Json& state, const fs::path& dir) {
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
}

void load_state(const fs::path& dir, const Json& state, StateContext&, kinematics::Trajectory& t) {
  const fs::path file = dir / get_string(state, "rows_file", dir);
  const io::CsvTable table = io::read_csv(file);
  const std::size_t segment = table.column("segment"), time = table.column("t_s"),
                    pose = columns_of(table, pose_columns(), file),
                    q = columns_of(table, joint_columns(""), file);
  std::vector<std::string> dq_names, ddq_names;
  for (const auto& name : joint_columns("d")) dq_names.push_back(name + "_s");
  for (const auto& name : joint_columns("dd")) ddq_names.push_back(name + "_s2");
  const std::size_t dq = columns_of(table, dq_names, file), ddq = columns_of(table, ddq_names, file);
  for (std::size_t r = 0; r < table.rows(); ++r) {
    kinematics::TrajectoryPoint p;
    const std::string& name = table.text(r, segment);
    bool known = false;
    for (auto s : {kinematics::Segment::approach, kinematics::Segment::process, kinematics::Segment::retract}) {
      if (name == kinematics::to_string(s)) {
        p.segment = s;
        known = true;
      }
    }
    if (!known) throw io::FileError(file.string() + ": line " + std::to_string(r + 2) + ": unknown segment '" + name + "'");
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
    slow.first_row = static_cast<std::size_t>(get_integer(d, "first_row", dir));
    slow.last_row = static_cast<std::size_t>(get_integer(d, "last_row", dir));
    slow.from_mm = get_number(d, "from_mm", dir);
    slow.to_mm = get_number(d, "to_mm", dir);
    slow.min_speed_mm_s = get_number(d, "min_speed_mm_s", dir);
    slow.joint = static_cast<int>(get_integer(d, "joint", dir));
    slow.limit = get_string(d, "limit", dir);
    t.slowdowns.push_back(slow);
  }
  t.warnings = get_strings(state, "warnings", dir);
}

void save_state(const kinematics::TrackingResult& r, const StateContext&, Json& state,
                const fs::path& dir) {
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
  std::vector<std::string> header{"t_s",   "process", "ex_mm", "ey_mm", "ez_mm", "orientation_error_deg",
                                  "tool_plane_angle_deg", "planned_x_mm", "planned_y_mm", "planned_z_mm"};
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
}

void load_state(const fs::path& dir, const Json& state, StateContext&, kinematics::TrackingResult& r) {
  const fs::path file = dir / get_string(state, "samples_file", dir);
  const io::CsvTable table = io::read_csv(file);
  const std::size_t t = table.column("t_s"), process = table.column("process"),
                    e = columns_of(table, {"ex_mm", "ey_mm", "ez_mm"}, file),
                    angle = table.column("orientation_error_deg"), plane = table.column("tool_plane_angle_deg"),
                    planned = columns_of(table, {"planned_x_mm", "planned_y_mm", "planned_z_mm"}, file),
                    ref = columns_of(table, joint_columns("ref_"), file),
                    sim = columns_of(table, joint_columns("sim_"), file);
  for (std::size_t row = 0; row < table.rows(); ++row) {
    kinematics::TrackingSample s;
    s.t = table.number(row, t);
    s.process = table.integer(row, process) != 0;
    s.position_error_mm = {table.number(row, e), table.number(row, e + 1), table.number(row, e + 2)};
    s.orientation_error_deg = table.number(row, angle);
    s.tool_plane_angle_deg = table.number(row, plane);
    s.planned_tcp_mm = {table.number(row, planned), table.number(row, planned + 1), table.number(row, planned + 2)};
    s.q_ref = read_joints(table, row, ref);
    s.q_sim = read_joints(table, row, sim);
    r.samples.push_back(s);
  }
  r.controller = get_string(state, "controller", dir);
  r.plant = get_string(state, "plant", dir);
  r.feedforward = get_bool(state, "feedforward", dir);
  r.paper_start = get_bool(state, "paper_start", dir);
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
  r.warnings = get_strings(state, "warnings", dir);
}

// ---------------------------------------------------------------------------------------------
// The command

namespace {

/// An error of the command itself, before the chain runs.
struct CommandError : std::runtime_error {
  CommandError(int exit_code, const std::string& message) : std::runtime_error(message), code(exit_code) {}
  int code;
};

Json read_json_file(const fs::path& file) {
  const std::string text = io::read_file_bytes(file);
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw io::FileError(file.string() + ": not valid JSON (" + e.what() + ")");
  }
}

/// Which stage first uses an option of the job (its dotted key); -1 when unknown.
int owner_stage(const std::string& dotted) {
  const std::string section = dotted.substr(0, dotted.find('.'));
  if (const int index = stage_index(section); index >= 0) return index;
  // robot, cell and the tool's TCP are ik's inputs first; the standoff and the body go into
  // frames (config.cpp copies tool.standoff_mm and tool.body_* into frames).
  if (dotted == "tool.standoff_mm") return stage_index("frames");
  // The tool's body is export's safety check's, and frames' too when frames.clear_body_mm leans
  // the axis away from the sole for it.
  if (dotted.starts_with("tool.body_") || dotted == "tool.nozzle_length_mm") {
    return stage_index("frames");
  }
  if (section == "robot" || section == "cell" || section == "tool") return stage_index("ik");
  return -1;
}

/// Dotted keys of every leaf that differs between the two trees (present in either).
void changed_keys(const Json& a, const Json& b, const std::string& prefix, std::vector<std::string>& out) {
  if (a.is_object() && b.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
      const auto other = b.find(it.key());
      if (other == b.end()) out.push_back(key);
      else changed_keys(*it, *other, key, out);
    }
    for (auto it = b.begin(); it != b.end(); ++it) {
      if (!a.contains(it.key())) out.push_back(prefix.empty() ? it.key() : prefix + "." + it.key());
    }
    return;
  }
  if (a != b) out.push_back(prefix);
}

/// The job as overrides "key=value" (the value as JSON, which the YAML reader takes as it is).
void flatten(const Json& tree, const std::string& prefix, std::vector<std::string>& out) {
  for (auto it = tree.begin(); it != tree.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) flatten(*it, key, out);
    else out.push_back(key + "=" + it->dump());
  }
}

std::string override_key(const std::string& assignment) {
  return assignment.substr(0, assignment.find('='));
}

/// The dump's effective config as overrides, then the user's. Of the pairs where only one may be
/// set (config.cpp), the effective config holds both, the unused one as 0: drop that one, or both
/// when the user sets either, so the user's choice decides as in a job file.
std::vector<std::string> dump_overrides(Json effective, const std::vector<std::string>& user) {
  const struct {
    const char* section;
    const char* a;
    const char* b;
  } kExclusive[] = {{"resample", "spacing_mm", "points"}, {"trajectory", "speed_mm_s", "sample_time_s"}};
  for (const auto& pair : kExclusive) {
    if (!effective.contains(pair.section) || !effective[pair.section].is_object()) continue;
    Json& section = effective[pair.section];
    bool user_sets = false;
    for (const auto& assignment : user) {
      const std::string key = override_key(assignment);
      user_sets |= key == std::string(pair.section) + "." + pair.a ||
                   key == std::string(pair.section) + "." + pair.b;
    }
    for (const char* key : {pair.a, pair.b}) {
      const auto it = section.find(key);
      if (it == section.end()) continue;
      if (user_sets || (it->is_number() && it->get<double>() == 0)) section.erase(key);
    }
  }
  std::vector<std::string> overrides;
  flatten(effective, "", overrides);
  overrides.insert(overrides.end(), user.begin(), user.end());
  return overrides;
}

struct DumpLocation {
  fs::path debug;    ///< the folder holding NN_stage/
  fs::path run_dir;  ///< the run's output folder (report.json, config.effective.json)
};

DumpLocation locate_dump(const fs::path& input, int index, const std::string& stage) {
  std::error_code ec;
  DumpLocation where;
  const std::string previous = stage_folder_name(index - 1);
  if (fs::exists(input / "stage.json", ec)) {
    const fs::path normal = input.lexically_normal();
    const std::string name = (normal.has_filename() ? normal : normal.parent_path()).filename().string();
    if (name != previous) {
      throw CommandError(2, "--input " + input.string() + ": run-stage " + stage +
                                " starts from the dump of the stage before it, " + previous +
                                " (got " + name + ")");
    }
    where.debug = (normal.has_filename() ? normal : normal.parent_path()).parent_path();
  } else if (fs::is_directory(input / "debug", ec)) {
    where.debug = input / "debug";
  } else if (fs::exists(input / stage_folder_name(0) / "stage.json", ec)) {
    where.debug = input;
  } else {
    throw CommandError(3, "--input " + input.string() + ": not a dump folder (no stage.json; make one with run --dump)");
  }
  if (where.debug.empty()) where.debug = ".";
  where.run_dir = where.debug.parent_path();
  if (where.run_dir.empty()) where.run_dir = ".";
  for (int i = 0; i < index; ++i) {
    const fs::path folder = where.debug / stage_folder_name(i);
    if (!fs::exists(folder / "stage.json", ec)) {
      throw CommandError(3, folder.string() + ": missing from the dump (run-stage " + stage +
                                " needs every stage before it)");
    }
  }
  return where;
}

}  // namespace

int run_stage(const RunStageRequest& request) {
  try {
    const int index = stage_index(request.stage);
    if (index < 0) {
      std::string names;
      for (std::size_t i = 1; i < kStageNames.size(); ++i) {
        if (i > 1) names += ", ";
        names += kStageNames[i];
      }
      throw CommandError(2, "unknown stage '" + request.stage + "' (one of " + names + ")");
    }
    if (index == 0) throw CommandError(2, "import starts from the mesh file, not a dump: use solepath run");
    const DumpLocation where = locate_dump(request.input, index, request.stage);

    std::error_code ec;
    if (fs::exists(fs::path(request.out) / "debug", ec) &&
        fs::equivalent(fs::path(request.out) / "debug", where.debug, ec)) {
      throw CommandError(2, "-o " + request.out + " is the run being read; write to another folder");
    }

    const Json old_effective = read_json_file(where.run_dir / "config.effective.json");
    const Json seed = read_json_file(where.run_dir / "report.json");
    const Json import_stage = read_json_file(where.debug / stage_folder_name(0) / "stage.json");
    if (!import_stage.contains("state") || !import_stage["state"].contains("file_name")) {
      throw CommandError(3, (where.debug / stage_folder_name(0) / "stage.json").string() +
                                ": no state (a dump of an older solepath?); run again with --dump");
    }

    ChainRequest chain;
    chain.mesh = import_stage["state"]["file_name"].get<std::string>();
    chain.out = request.out;
    chain.dump = true;  // OUT is a complete run folder again, so run-stage can start from it
    chain.report_html = true;
    chain.first_stage = index;
    chain.dump_in = where.debug;
    // report.json's sections by the stage whose dump lambda (run.cpp) writes them: those of the
    // loaded stages come from the run read; the rest are written anew.
    const struct {
      const char* stage;
      const char* key;
    } kSections[] = {{"import", "input"}, {"orient", "orient"},     {"extract_rim", "rim"},
                     {"resample", "path"}, {"frames", "frames"},     {"ik", "ik"},
                     {"ik", "cell"},       {"trajectory", "trajectory"}, {"simulate", "simulation"}};
    for (const auto& section : kSections) {
      if (stage_index(section.stage) < index && seed.contains(section.key)) {
        chain.seed_report[section.key] = seed[section.key];
      }
    }
    chain.run_stage_note = {{"stage", request.stage},
                            {"input", where.debug.string()},
                            {"loaded", Json::array()}};
    for (int i = 0; i < index; ++i) chain.run_stage_note["loaded"].push_back(kStageNames[i]);
    chain.load_config = [&]() -> JobConfig {
      std::vector<std::string> user = request.overrides;
      if (request.robot) user.push_back("robot=" + *request.robot);
      const JobConfig config = request.job ? load_job(request.job, user)
                                           : load_job(std::nullopt, dump_overrides(old_effective, user));
      // An option of a loaded stage would be silently ignored: refuse instead.
      std::vector<std::string> changed;
      changed_keys(old_effective, Json::parse(effective_config_json(config)), "", changed);
      for (const auto& key : changed) {
        const int owner = owner_stage(key);
        if (owner < 0) {
          throw ConfigError("'" + key + "' changed, and run-stage cannot tell which stage uses it; use solepath run");
        }
        if (owner < index) {
          throw ConfigError("'" + key + "' changed, but " + std::string(kStageNames[owner]) +
                            " is loaded from the dump, not run again: run-stage " +
                            std::string(kStageNames[owner]) + " to change it");
        }
      }
      return config;
    };
    // The results a loaded stage's own dump wrote beside report.json come from the run read.
    const struct {
      const char* stage;
      const char* file;
    } kResults[] = {{"resample", "path.csv"}, {"trajectory", "trajectory.csv"}};
    for (const auto& result : kResults) {
      if (stage_index(result.stage) >= index) continue;
      const fs::path from = where.run_dir / result.file;
      if (!fs::exists(from, ec)) throw CommandError(3, from.string() + ": missing from the run read");
      io::write_file_atomic(fs::path(request.out) / result.file, io::read_file_bytes(from));
    }
    return run_chain(chain);
  } catch (const CommandError& e) {
    std::cerr << "run-stage: " << e.what() << "\n";
    return e.code;
  } catch (const io::FileError& e) {
    std::cerr << "run-stage: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "run-stage: " << e.what() << "\n";
    return 4;
  }
}

}  // namespace solepath::pipeline
