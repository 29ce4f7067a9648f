// `solepath run`: the chain written out in one function, the generic stage runner, the report
// and the per-stage dumps. run-stage enters the same chain at a later stage (the runner loads the
// stages before it from their dumps); run-batch runs it once per file.
#include "report_html.hpp"
#include "run_stage.hpp"
#include "solepath/io/dump_readers.hpp"
#include "solepath/io/error.hpp"
#include "solepath/io/programs.hpp"
#include "solepath/io/robot_file.hpp"
#include "solepath/io/sha256.hpp"
#include "solepath/io/writers.hpp"
#include "solepath/kinematics/rotation.hpp"
#include "solepath/pipeline/commands.hpp"
#include "solepath/pipeline/config.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>

namespace solepath::pipeline {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

namespace {

constexpr double kDeg = 180 / std::numbers::pi;

/// A failure inside a stage, carrying the stage's name and the exit code.
struct StageError : std::runtime_error {
  StageError(const std::string& stage_name, int exit_code, const std::string& message)
      : std::runtime_error(stage_name + ": " + message), stage(stage_name), code(exit_code) {}
  std::string stage;
  int code;
};

Json vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

/// [x, y, z, qw, qx, qy, qz] with qw >= 0.
Json pose_json(const Eigen::Isometry3d& T) {
  Eigen::Quaterniond q(T.linear());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d t = T.translation();
  return Json::array({t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()});
}

Json joints_deg(const kinematics::Joints& q) {
  Json out = Json::array();
  for (double v : q) out.push_back(v * kDeg);
  return out;
}

template <typename T>
concept SavedState = requires(const T& value, const StateContext& context, Json& state,
                              const fs::path& dir) { save_state(value, context, state, dir); };
template <typename T>
concept LoadedState = requires(const fs::path& dir, const Json& state, StateContext& context,
                               T& value) { load_state(dir, state, context, value); };

/// The generic runner: times each stage, logs a line per stage, wraps errors with the stage's
/// name and exit code, and writes the stage's dump folder (its own files, then the exact state
/// run-stage reloads) when dumping. For run-stage, the stages before request.first_stage are
/// loaded from their dump folders (and copied into OUT's) instead of being run. Every output goes
/// to the report page's data as well.
class Runner {
 public:
  Runner(Json& report, std::optional<fs::path> debug_dir, const Json& effective,
         const ChainRequest& request, StateContext& state, ReportData& data)
      : report_(report), debug_(std::move(debug_dir)), effective_(effective), request_(request),
        state_(state), data_(data), log_(*request.log) {}

  template <typename Stage, typename Dump>
  auto run(const char* name, Stage&& stage, Dump&& dump) -> decltype(stage()) {
    using Output = std::decay_t<decltype(stage())>;
    ++index_;
    if (index_ > static_cast<int>(kStageNames.size()) || kStageNames[index_ - 1] != name) {
      throw StageError(name, 4, "internal: the chain's order differs from kStageNames");
    }
    const std::string folder_name = stage_folder_name(index_ - 1);
    if (index_ - 1 < request_.first_stage) {
      if constexpr (LoadedState<Output>) {
        return load<Output>(name, folder_name);
      } else {
        throw StageError(name, 4, "cannot be loaded from a dump");
      }
    }
    const auto start = std::chrono::steady_clock::now();
    auto output = guarded(name, stage);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    report_["timings_ms"][name] = ms;
    log_ << name << ": " << format_ms(ms) << "\n";
    Json stage_json = Json::object();
    stage_json["stage"] = name;
    if (effective_.contains(name)) stage_json["options"] = effective_[name];
    fs::path folder;
    if (debug_) folder = *debug_ / folder_name;
    guarded(name, [&] {
      dump(output, stage_json, folder);
      if (debug_) {
        if constexpr (SavedState<Output>) {
          Json state = Json::object();
          save_state(output, state_, state, folder);
          stage_json["state"] = state;
        }
        io::write_file_atomic(folder / "stage.json", stage_json.dump(2) + "\n");
      }
      return 0;
    });
    data_.add(output);
    return output;
  }

 private:
  Json& report_;
  std::optional<fs::path> debug_;
  const Json& effective_;
  const ChainRequest& request_;
  StateContext& state_;
  ReportData& data_;
  std::ostream& log_;
  int index_ = 0;

  template <typename Output>
  Output load(const char* name, const std::string& folder_name) {
    const fs::path from = request_.dump_in / folder_name;
    const auto start = std::chrono::steady_clock::now();
    Output output = guarded(name, [&] {
      const fs::path file = from / "stage.json";
      Json stage_json;
      try {
        stage_json = Json::parse(io::read_file_bytes(file));
      } catch (const Json::parse_error& e) {
        throw io::FileError(file.string() + ": not valid JSON (" + e.what() + ")");
      }
      if (!stage_json.contains("state") || !stage_json["state"].is_object()) {
        throw io::FileError(file.string() + ": no state to reload (dump it again with run --dump)");
      }
      Output value{};
      load_state(from, stage_json["state"], state_, value);
      if (debug_) copy_dump_folder(from, *debug_ / folder_name);
      return value;
    });
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    log_ << name << ": loaded from " << from.string() << " (" << format_ms(ms) << ")\n";
    data_.add(output);
    return output;
  }

  static std::string format_ms(double ms) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f ms", ms);
    return text;
  }

  template <typename F>
  static auto guarded(const char* name, F&& f) -> decltype(f()) {
    try {
      return f();
    } catch (const StageError&) {
      throw;
    } catch (const io::FileError& e) {
      throw StageError(name, 3, e.what());
    } catch (const std::invalid_argument& e) {
      throw StageError(name, 2, e.what());
    } catch (const std::exception& e) {
      throw StageError(name, 4, e.what());
    }
  }
};

Json spacing_stats(const geometry::RimPath& path) {
  const std::size_t n = path.points.size();
  double sum = 0, lo = INFINITY, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = (path.points[(i + 1) % n] - path.points[i]).norm();
    sum += d;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return {{"mean", sum / n}, {"min", lo}, {"max", hi}};
}

std::string csv_loop2(const geometry::Polyline2& loop) {
  io::CsvWriter csv({"i", "x_mm", "y_mm"});
  for (std::size_t i = 0; i < loop.points.size(); ++i) {
    csv.add(i).add(loop.points[i].x()).add(loop.points[i].y());
    csv.end_row();
  }
  return csv.text();
}

/// Removes the program files an earlier run left, so a failed run leaves none behind.
void clear_programs(const fs::path& out) {
  std::error_code ec;
  fs::remove_all(out / "programs", ec);
}

}  // namespace

const char* version() { return SOLEPATH_VERSION; }

int run_job(const RunRequest& request) {
  ChainRequest chain;
  chain.mesh = request.mesh;
  chain.out = request.out;
  chain.dump = request.dump;
  chain.report_html = request.dump || request.report;
  chain.load_config = [&request] {
    auto overrides = request.overrides;
    if (request.robot) overrides.push_back("robot=" + *request.robot);
    return load_job(request.job, overrides);
  };
  return run_chain(chain);
}

int run_chain(const ChainRequest& request) {
  const fs::path out = request.out;
  std::ostream& log = *request.log;
  Json report = Json::object();
  report["solepath_version"] = version();
  std::vector<std::string> program_paths;
  ReportData report_data;
  report_data.input_name = fs::path(request.mesh).filename().string();
  kinematics::Cell cell;
  const bool write_page = request.dump || request.report_html;
  try {
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw StageError("run", 3, out.string() + ": cannot create the output folder");
    clear_programs(out);
    if (request.dump) fs::remove_all(out / "debug", ec);
    std::error_code no_page;
    fs::remove(out / "report.html", no_page);  // never a page of an earlier run beside this report
    for (auto it = request.seed_report.begin(); it != request.seed_report.end(); ++it) {
      report[it.key()] = *it;
    }
    if (!request.run_stage_note.is_null()) report["run_stage"] = request.run_stage_note;

    JobConfig config;
    try {
      config = request.load_config();
    } catch (const io::FileError& e) {
      throw StageError("config", 3, e.what());
    } catch (const std::invalid_argument& e) {
      throw StageError("config", 2, e.what());
    }
    const Json effective = Json::parse(effective_config_json(config));
    io::write_file_atomic(out / "config.effective.json", effective.dump(2) + "\n");
    report_data.effective = effective;

    kinematics::Robot robot;
    try {
      robot = io::load_robot(config.robot);
    } catch (const io::FileError& e) {
      throw StageError("robot", 3, e.what());
    } catch (const std::invalid_argument& e) {
      throw StageError("robot", 2, e.what());
    }
    report_data.robot = robot;
    cell.T_flange_tcp = pose_from_xyzabc(config.tool.tcp, "tool.tcp");

    std::optional<fs::path> debug;
    if (request.dump) debug = out / "debug";
    StateContext state{cell};
    Runner runner(report, debug, effective, request, state, report_data);
    const auto total_start = std::chrono::steady_clock::now();

    // ---- the chain ----------------------------------------------------------------------------
    const io::ImportedMesh imported = runner.run(
        "import", [&] { return io::import_mesh(request.mesh, config.import); },
        [&](const io::ImportedMesh& m, Json& stage, const fs::path& dir) {
          const Eigen::AlignedBox3d box = geometry::bounding_box(*m.mesh);
          const io::MeshChecks& c = m.checks;
          report["input"] = {{"path", m.path},
                             {"format", m.format},
                             {"kind", m.kind},
                             {"reader", m.reader},
                             {"triangles", m.mesh->triangles.size()},
                             {"vertices", m.mesh->vertices.size()},
                             {"faces_in_file", m.faces_in_file},
                             {"units", m.units},
                             {"units_reason", m.units_reason},
                             {"scale_to_mm", m.scale_to_mm},
                             {"bbox_mm", {vec(box.min()), vec(box.max())}},
                             {"sha256", m.sha256},
                             {"checks",
                              {{"degenerate_faces", c.degenerate_faces},
                               {"duplicate_faces", c.duplicate_faces},
                               {"parts", c.parts},
                               {"dropped_parts", c.dropped_parts},
                               {"flipped_faces", c.flipped_faces},
                               {"holes", c.holes},
                               {"open_edges", c.open_edges},
                               {"non_manifold_edges", c.non_manifold_edges}}},
                             {"warnings", m.warnings}};
          if (m.kind == "scan") report["input"]["scan_points_kept"] = m.scan_points_kept;
          stage["summary"] = report["input"];
          stage["summary"]["path"] = fs::path(m.path).filename().string();  // no absolute paths
          if (!dir.empty()) io::write_file_atomic(dir / "mesh.ply", io::ply_mesh(*m.mesh));
        });

    const geometry::SoleFrame frame = runner.run(
        "orient", [&] { return geometry::orient(*imported.mesh, config.orient); },
        [&](const geometry::SoleFrame& f, Json& stage, const fs::path&) {
          // The evidence is measured for the frame whichever way it was chosen, so a configured
          // axis the mesh contradicts shows up in the report.
          const geometry::OrientEvidence e = geometry::orient_evidence(*imported.mesh, f);
          report["orient"] = {{"up_mesh", vec(f.T_mesh_sole.linear().col(2))},
                              {"toe_mesh", vec(f.T_mesh_sole.linear().col(0))},
                              {"up", config.orient.up},
                              {"toe", config.orient.toe},
                              {"method", f.method},
                              {"confidence", f.confidence},
                              {"T_mesh_sole", pose_json(f.T_mesh_sole)},
                              {"evidence",
                               {{"flat_up", e.flat_up},
                                {"flat_down", e.flat_down},
                                {"width_toe_mm", e.width_toe_mm},
                                {"width_heel_mm", e.width_heel_mm},
                                {"thickness_ratio", e.thickness_ratio},
                                {"length_ratio", e.length_ratio},
                                {"up_confidence", e.up_confidence},
                                {"toe_confidence", e.toe_confidence}}},
                              {"reason", e.reason}};
          stage["summary"] = report["orient"];
        });

    const geometry::Rim rim = runner.run(
        "extract_rim",
        [&] { return geometry::extract_rim(*imported.caster, frame, config.extract_rim); },
        [&](const geometry::Rim& r, Json& stage, const fs::path& dir) {
          report["rim"] = {{"method", r.method},
                           {"inset_mm", config.extract_rim.inset_mm},
                           {"length_mm", r.length_mm},
                           {"closed", r.rim.closed},
                           {"section_z_mm", r.section_z},
                           {"outline_points", r.outline.points.size()},
                           {"rim_points", r.rim.points.size()},
                           {"warnings", r.warnings}};
          stage["summary"] = report["rim"];
          if (dir.empty()) return;
          io::write_file_atomic(dir / "outline_sole.csv", csv_loop2(r.outline));
          io::write_file_atomic(dir / "inset_sole.csv", csv_loop2(r.inset));
          io::write_file_atomic(dir / "rim.ply", io::ply_points(r.rim.points, r.rim.normals));
          // The same in the mesh frame, to lay over the mesh in MeshLab or CloudCompare: the
          // section loops at their heights, the outline and the inset at the top's height.
          auto to_mesh = [&](const Eigen::Vector2d& p, double z) {
            return Eigen::Vector3d(frame.T_mesh_sole * Eigen::Vector3d(p.x(), p.y(), z));
          };
          io::CsvWriter sections({"loop", "i", "x_mm", "y_mm", "z_mm"});
          for (std::size_t k = 0; k < r.section_loops.size(); ++k) {
            const auto& loop = r.section_loops[k].points;
            for (std::size_t i = 0; i < loop.size(); ++i) {
              sections.add(k).add(i).add(to_mesh(loop[i], r.section_loop_z[k]));
              sections.end_row();
            }
          }
          io::write_file_atomic(dir / "sections_mesh.csv", sections.text());
          for (const auto& [name, loop] : {std::pair{"outline_mesh.csv", &r.outline},
                                           std::pair{"inset_mesh.csv", &r.inset}}) {
            io::CsvWriter csv({"i", "x_mm", "y_mm", "z_mm"});
            for (std::size_t i = 0; i < loop->points.size(); ++i) {
              csv.add(i).add(to_mesh(loop->points[i], r.top_z));
              csv.end_row();
            }
            io::write_file_atomic(dir / name, csv.text());
          }
        });

    const geometry::RimPath path = runner.run(
        "resample",
        [&] { return geometry::resample(rim, *imported.caster, frame, config.resample); },
        [&](const geometry::RimPath& p, Json& stage, const fs::path& dir) {
          report["path"] = {{"points", p.points.size()},
                            {"spacing_mm", spacing_stats(p)},
                            {"length_mm", p.length}};
          stage["summary"] = report["path"];
          const std::string csv = io::path_csv(p);
          io::write_file_atomic(out / "path.csv", csv);
          if (dir.empty()) return;
          io::write_file_atomic(dir / "path.csv", csv);
          io::write_file_atomic(dir / "path.ply", io::ply_points(p.points, p.normals));
        });

    const geometry::ToolPath tools = runner.run(
        "frames",
        [&] { return geometry::make_frames(path, frame, config.frames, imported.caster.get()); },
        [&](const geometry::ToolPath& t, Json& stage, const fs::path& dir) {
          report["frames"] = {{"method", t.method},
                              {"flips", t.flips},
                              {"max_normal_error_deg", t.max_normal_error_deg},
                              {"tangent_axis", t.tangent_axis},
                              {"spin", config.frames.spin},
                              {"spin_free", t.spin_free},
                              {"body_leaned_points", t.body_leaned_points},
                              {"max_body_lean_deg", t.max_body_lean_deg}};
          stage["summary"] = report["frames"];
          if (dir.empty()) return;
          io::CsvWriter csv({"i", "x_mm", "y_mm", "z_mm", "qw", "qx", "qy", "qz", "xx", "xy", "xz",
                             "zx", "zy", "zz"});
          for (std::size_t i = 0; i < t.T_part_tcp.size(); ++i) {
            const Json pose = pose_json(t.T_part_tcp[i]);
            csv.add(i);
            for (const auto& v : pose) csv.add(v.get<double>());
            csv.add(Eigen::Vector3d(t.T_part_tcp[i].linear().col(0)));
            csv.add(Eigen::Vector3d(t.T_part_tcp[i].linear().col(2)));
            csv.end_row();
          }
          io::write_file_atomic(dir / "frames_part.csv", csv.text());
        });

    // The robot and the cell are known before ik; they go into the report with it.
    // DESIGN.md: "opw" only for OPW robots; a UR arm gives its DH lengths as "ur" instead.
    report["robot"] = {{"name", robot.name},
                       {"vendor", robot.vendor},
                       {"verified", robot.verified},
                       {"class", kinematics::to_string(robot.kinematic_class)},
                       {"offsets_deg", joints_deg(robot.offsets)},
                       {"signs", robot.signs}};
    if (robot.kinematic_class == kinematics::KinematicClass::ur) {
      report["robot"]["ur"] = {{"d1", robot.ur.d1}, {"a2", robot.ur.a2}, {"a3", robot.ur.a3},
                               {"d4", robot.ur.d4}, {"d5", robot.ur.d5}, {"d6", robot.ur.d6}};
    } else {
      report["robot"]["opw"] = {{"a1", robot.opw.a1}, {"a2", robot.opw.a2}, {"b", robot.opw.b},
                                {"c1", robot.opw.c1}, {"c2", robot.opw.c2}, {"c3", robot.opw.c3},
                                {"c4", robot.opw.c4}};
    }

    const kinematics::JointPath joints = runner.run(
        "ik",
        [&] {
          const kinematics::Spin spin =
              tools.spin_free ? kinematics::Spin::free : kinematics::Spin::fixed;
          if (config.cell.part_pose.empty()) {
            // part_pose: auto. The sole rests on the table with its lowest point.
            try {
              config.cell.placement.validate();
            } catch (const std::invalid_argument& e) {
              throw std::invalid_argument(std::string("cell.") + e.what());
            }
            const Eigen::Isometry3d T_sole_mesh = frame.T_mesh_sole.inverse();
            double bottom = INFINITY;
            for (const Eigen::Vector3d& v : imported.mesh->vertices) {
              bottom = std::min(bottom, (T_sole_mesh * v).z());
            }
            kinematics::Placement placement = kinematics::place_part(
                tools.T_part_tcp, bottom, robot, cell, config.ik, spin, config.cell.placement);
            cell.T_base_part = placement.T_base_part;
            report["cell"] = {{"part_pose_base", pose_json(cell.T_base_part)},
                              {"tcp_flange", pose_json(cell.T_flange_tcp)},
                              {"placement", "auto"},
                              {"table_z_mm", config.cell.placement.table_z_mm},
                              {"placement_clearance", placement.clearance},
                              {"placements_evaluated", placement.evaluated}};
            return std::move(placement.path);
          }
          cell.T_base_part = pose_from_xyzabc(config.cell.part_pose, "cell.part_pose");
          report["cell"] = {{"part_pose_base", pose_json(cell.T_base_part)},
                            {"tcp_flange", pose_json(cell.T_flange_tcp)},
                            {"placement", "config"}};
          return kinematics::solve_ik(tools.T_part_tcp, robot, cell, config.ik, spin);
        },
        [&](const kinematics::JointPath& j, Json& stage, const fs::path& dir) {
          report["ik"] = {{"robot", robot.name},
                          {"reachable", j.reachable},
                          {"unreachable", j.unreachable},
                          {"branch", j.branch_name},
                          {"spin", tools.spin_free ? "free" : "fixed"},
                          {"max_fk_error_mm", j.max_fk_error_mm},
                          {"max_joint_step_deg", j.max_joint_step_deg},
                          {"min_wrist_angle_deg", j.min_wrist_angle_deg},
                          {"min_clearance", j.min_clearance},
                          {"closing_turns", j.closing_turns}};
          stage["summary"] = report["ik"];
          if (dir.empty()) return;
          io::CsvWriter csv({"i", "j1_deg", "j2_deg", "j3_deg", "j4_deg", "j5_deg", "j6_deg",
                             "spin_deg"});
          for (std::size_t i = 0; i < j.q.size(); ++i) {
            csv.add(i);
            for (double v : j.q[i]) csv.add(v * kDeg);
            csv.add(i < j.spin.size() ? j.spin[i] * kDeg : 0.0);
            csv.end_row();
          }
          io::write_file_atomic(dir / "joints.csv", csv.text());
        });

    const kinematics::Trajectory trajectory = runner.run(
        "trajectory",
        [&] { return kinematics::plan_trajectory(joints, robot, cell, config.trajectory); },
        [&](const kinematics::Trajectory& t, Json& stage, const fs::path& dir) {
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
          report["trajectory"] = {{"duration_s", t.duration_s},
                                  {"total_s", t.total_s},
                                  {"target_speed_mm_s", t.target_speed_mm_s},
                                  {"tcp_speed_mm_s", t.tcp_speed_mm_s},
                                  {"tcp_speed_min_mm_s", t.tcp_speed_min_mm_s},
                                  {"tcp_speed_max_mm_s", t.tcp_speed_max_mm_s},
                                  {"max_joint_speed_ratio", t.max_joint_speed_ratio},
                                  {"max_joint_accel_ratio", t.max_joint_accel_ratio},
                                  {"required_joint_speed_ratio", t.required_joint_speed_ratio},
                                  {"required_joint_accel_ratio", t.required_joint_accel_ratio},
                                  {"slowdowns", slowdowns},
                                  {"ramp_mm", t.ramp_mm},
                                  {"ramp_s", t.ramp_s},
                                  // The corner tolerance the programs blend with, and how far the
                                  // smooth reference strays from their straight moves.
                                  {"blend_mm", config.export_options.blend_mm},
                                  {"max_chord_deviation_mm", t.max_chord_deviation_mm},
                                  {"rows", t.points.size()},
                                  {"warnings", t.warnings}};
          stage["summary"] = report["trajectory"];
          const std::string csv = io::trajectory_csv(t);
          io::write_file_atomic(out / "trajectory.csv", csv);
          if (dir.empty()) return;
          io::write_file_atomic(dir / "trajectory.csv", csv);
          // The reference as the simulation follows it, every 10 ms: TCP, speed, joint ratios.
          io::CsvWriter ref({"t_s", "x_mm", "y_mm", "z_mm", "speed_mm_s", "joint_speed_ratio",
                             "joint_accel_ratio"});
          auto tcp_at = [&](double time) -> Eigen::Vector3d {
            return (kinematics::forward_kinematics(robot, kinematics::interpolate_joints(t, time).q) *
                    cell.T_flange_tcp)
                .translation();
          };
          const long ticks = std::lround(std::floor(t.total_s / 0.01));
          for (long k = 0; k <= ticks; ++k) {
            const double time = k * 0.01;
            const kinematics::JointReference r = kinematics::interpolate_joints(t, time);
            double speed_ratio = 0, accel_ratio = 0;
            for (int j = 0; j < 6; ++j) {
              speed_ratio = std::max(speed_ratio, std::abs(r.dq[j]) / robot.max_speed[j]);
              accel_ratio = std::max(accel_ratio, std::abs(r.ddq[j]) / robot.max_accel[j]);
            }
            const double a = std::max(0.0, time - 0.0005), b = std::min(t.total_s, time + 0.0005);
            const double speed = b > a ? (tcp_at(b) - tcp_at(a)).norm() / (b - a) : 0.0;
            ref.add(time).add(tcp_at(time)).add(speed).add(speed_ratio).add(accel_ratio);
            ref.end_row();
          }
          io::write_file_atomic(dir / "reference.csv", ref.text());
        });

    runner.run(
        "simulate",
        [&] { return kinematics::simulate_tracking(trajectory, robot, cell, config.simulate); },
        [&](const kinematics::TrackingResult& r, Json& stage, const fs::path& dir) {
          report["simulation"] = {{"controller", r.controller},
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
                                  {"settle_fraction", config.simulate.settle_fraction},
                                  {"start_transient_peak_mm", r.start_transient_peak_mm},
                                  {"start_transient_settle_s", r.start_transient_settle_s},
                                  {"step_s", r.step_s},
                                  {"warnings", r.warnings}};
          stage["summary"] = report["simulation"];
          if (dir.empty()) return;
          io::CsvWriter csv({"t_s", "process", "x_ref_mm", "y_ref_mm", "z_ref_mm", "ex_mm", "ey_mm",
                             "ez_mm", "e_mm", "orientation_error_deg", "tool_plane_angle_deg"});
          for (const auto& s : r.samples) {
            csv.add(s.t).add(s.process ? 1 : 0).add(s.planned_tcp_mm).add(s.position_error_mm);
            csv.add(s.position_error_mm.norm()).add(s.orientation_error_deg);
            csv.add(s.tool_plane_angle_deg);
            csv.end_row();
          }
          io::write_file_atomic(dir / "tracking.csv", csv.text());
        });

    io::SafetyReport safety;
    runner.run(
        "export",
        [&] {
          io::ProgramContext context;
          context.version = version();
          context.input_name = fs::path(request.mesh).filename().string();
          context.input_sha256 = imported.sha256;
          context.config_hash = io::sha256_hex(effective.dump());
          const std::string name = config.export_options.name.empty()
                                       ? io::program_identifier(fs::path(request.mesh).stem().string())
                                       : config.export_options.name;
          // The last line before a program exists (docs/safety.md): the rows as the controller
          // will run them, and the gun's body against the sole mesh.
          safety = io::require_safe_program(trajectory, robot, cell, imported.caster.get(),
                                            frame.T_mesh_sole, config.safety,
                                            config.export_options.force);
          constexpr std::size_t kListed = 10;
          for (std::size_t k = 0; k < std::min(safety.problems.size(), kListed); ++k) {
            context.warnings.push_back(safety.problems[k]);
          }
          auto sets = io::make_programs(trajectory, robot, cell, config.export_options, name, context);
          // All texts exist before the first file is written; a write failure removes them all.
          try {
            for (const auto& set : sets) {
              for (const auto& file : set.files) {
                io::write_file_atomic(out / "programs" / file.file_name, file.text);
                program_paths.push_back("programs/" + file.file_name);
              }
            }
          } catch (...) {
            clear_programs(out);
            throw;
          }
          return sets;
        },
        [&](const std::vector<io::ProgramSet>& sets, Json& stage, const fs::path& dir) {
          Json programs = Json::array();
          for (const auto& set : sets) {
            Json files = Json::array();
            for (const auto& file : set.files) {
              files.push_back("programs/" + file.file_name);
              if (!dir.empty()) io::write_file_atomic(dir / file.file_name, file.text);
            }
            programs.push_back({{"format", set.format}, {"files", files}});
          }
          report["programs"] = programs;
          report["safety"] = {{"safe", safety.safe()},
                              {"problems", safety.problems},
                              {"min_joint_margin_deg", safety.min_joint_margin_deg},
                              {"max_joint_step_deg", safety.max_joint_step_deg},
                              {"max_line_step_deg", safety.max_line_step_deg},
                              {"min_wrist_deg", safety.min_wrist_deg},
                              {"poses_checked", safety.poses_checked},
                              {"body_rays", safety.body_rays}};
          stage["summary"] = {{"programs", programs}, {"safety", report["safety"]}};
        });

    report["timings_ms"]["total"] =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - total_start)
            .count();
    std::string page;
    if (write_page) {
      report_data.report = report;
      report_data.cell = cell;
      try {
        page = report_html(report_data);
      } catch (const std::exception& e) {
        throw StageError("report", 4, std::string("report.html: ") + e.what());
      }
    }
    io::write_file_atomic(out / "report.json", report.dump(2) + "\n");
    if (write_page) {
      try {
        io::write_file_atomic(out / "report.html", page);
      } catch (const io::FileError& e) {
        throw StageError("report", 3, e.what());
      }
    }
    return 0;
  } catch (const StageError& e) {
    log << e.what() << "\n";
    clear_programs(out);
    report["error"] = e.what();
    report.erase("programs");
    try {
      io::write_file_atomic(out / "report.json", report.dump(2) + "\n");
      // The page of what the run made before it failed: where the rim was, how far ik got.
      if (write_page) {
        report_data.report = report;
        report_data.cell = cell;
        io::write_file_atomic(out / "report.html", report_html(report_data));
      }
    } catch (const std::exception&) {
      // The folder itself is unusable; the message above already says what failed.
    }
    return e.code;
  }
}

int validate_job(const std::string& job, const std::vector<std::string>& overrides) {
  try {
    const JobConfig config = load_job(job, overrides);
    io::load_robot(config.robot);
    std::cout << job << ": valid\n";
    return 0;
  } catch (const io::FileError& e) {
    std::cerr << "config: " << e.what() << "\n";
    return 3;
  } catch (const std::invalid_argument& e) {
    std::cerr << "config: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace solepath::pipeline
