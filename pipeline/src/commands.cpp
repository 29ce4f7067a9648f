// The small commands: sample, ik, robots.
#include "csv_table.hpp"
#include "exit_code.hpp"

#include "solepath/geometry/sample_scan.hpp"
#include "solepath/geometry/sample_sole.hpp"
#include "solepath/io/mesh_import.hpp"
#include "solepath/io/error.hpp"
#include "solepath/io/robot_file.hpp"
#include "solepath/io/tool_file.hpp"
#include "solepath/io/writers.hpp"
#include "solepath/kinematics/robot.hpp"
#include "solepath/pipeline/commands.hpp"
#include "solepath/pipeline/config.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <optional>
#include <sstream>

namespace solepath::pipeline {

namespace fs = std::filesystem;

namespace {

constexpr double kDeg = 180 / std::numbers::pi;

/// FILE.stl -> FILE.rim.csv
fs::path rim_path_for(const fs::path& mesh_path) {
  fs::path rim = mesh_path;
  rim.replace_extension(".rim.csv");
  return rim;
}

/// `ik --tool`: six numbers as they are, or a tool preset's or file's TCP; none = the flange.
std::vector<double> ik_tool(const std::vector<std::string>& words) {
  if (words.empty()) return {0, 0, 0, 0, 0, 0};
  if (words.size() == 1) {
    try {
      const io::Tool tool = io::load_tool(words.front());
      return {tool.tcp.begin(), tool.tcp.end()};
    } catch (const io::FileError& e) {
      if (io::names_a_tool_file(words.front())) throw;
      throw ConfigError(std::string("--tool: ") + e.what());  // an unknown name: usage
    }
  }
  if (words.size() != 6) {
    throw ConfigError("--tool: expected six numbers x y z A B C or one tool name, not " +
                      std::to_string(words.size()) + " values");
  }
  std::vector<double> tcp;
  for (const std::string& word : words) {
    const std::optional<double> value = parse_finite_number(word);
    if (!value) throw ConfigError("--tool: '" + word + "' is not a finite number");
    tcp.push_back(*value);
  }
  return tcp;
}

/// The true rim's CSV (the columns of FILE.rim.csv), each row moved by `pose`.
std::string rim_csv(const geometry::TrueRim& rim, const Eigen::Isometry3d& pose) {
  io::CsvWriter csv({"i", "s_mm", "x_mm", "y_mm", "z_mm", "nx", "ny", "nz", "tx", "ty", "tz"});
  for (std::size_t i = 0; i < rim.points.size(); ++i) {
    csv.add(i).add(rim.s[i]).add(Eigen::Vector3d(pose * rim.points[i]));
    csv.add(Eigen::Vector3d(pose.linear() * rim.normals[i]));
    csv.add(Eigen::Vector3d(pose.linear() * rim.tangents[i]));
    csv.end_row();
  }
  return csv.text();
}

fs::path beside(const fs::path& file, const char* extension) {
  fs::path out = file;
  out.replace_extension(extension);
  return out;
}

/// `sample --scan`: a synthetic scan of a sample sole (its true rim beside it, moved as the part
/// was) or of a mesh file, and FILE.scan.json with what it holds.
int make_sample_scan(const SampleRequest& request, const geometry::SampleOptions& options) {
  static constexpr std::pair<std::string_view, double> kUnits[] = {
      {"mm", 1.0}, {"cm", 10.0}, {"m", 1000.0}, {"in", 25.4}};
  geometry::ScanOptions scan;
  const auto unit = std::find_if(std::begin(kUnits), std::end(kUnits),
                                 [&](const auto& u) { return u.first == request.units; });
  std::string format = fs::path(request.out).extension().string();
  std::transform(format.begin(), format.end(), format.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  try {
    if (unit == std::end(kUnits)) {
      throw std::invalid_argument("--units = " + request.units + ": must be mm, cm, m or in");
    }
    if (format != ".ply" && format != ".pcd" && format != ".xyz") {
      throw std::invalid_argument("-o " + request.out + ": a scan is written as .ply, .pcd or .xyz");
    }
    if (request.view.size() != 3) throw std::invalid_argument("--view needs three numbers x,y,z");
    scan.density = request.density;
    scan.noise_mm = request.noise_mm;
    scan.view = Eigen::Vector3d(request.view[0], request.view[1], request.view[2]);
    scan.table_margin_mm = request.table_mm;
    scan.stray_fraction = request.strays;
    scan.tilt_deg = request.tilt_deg;
    scan.unit_mm = unit->second;
    scan.seed = request.seed;
    scan.validate();
  } catch (const std::invalid_argument& e) {
    std::cerr << "sample: " << e.what() << "\n";
    return kExitUsage;
  }
  try {
    std::optional<geometry::SampleSole> sole;
    std::shared_ptr<const geometry::TriMesh> mesh;
    if (request.mesh.empty()) {
      sole = geometry::make_sample_sole(options);
      mesh = std::make_shared<const geometry::TriMesh>(sole->mesh);
    } else {
      io::ImportOptions import;
      import.units = io::Units::mm;
      mesh = io::import_mesh(request.mesh, import).mesh;
    }
    const geometry::SampleScan made = geometry::sample_scan(*mesh, scan);
    std::vector<Eigen::Vector3d> normals;
    if (request.normals) normals = made.normals;
    const std::string bytes = format == ".ply"   ? io::ply_points(made.points, normals)
                              : format == ".pcd" ? io::pcd_points(made.points, normals)
                                                 : io::xyz_points(made.points);
    io::write_file_atomic(request.out, bytes);
    if (sole) io::write_file_atomic(rim_path_for(request.out), rim_csv(sole->rim, made.part_to_scan));
    nlohmann::ordered_json pose = nlohmann::ordered_json::array();
    for (int row = 0; row < 4; ++row) {
      pose.push_back({made.part_to_scan.matrix()(row, 0), made.part_to_scan.matrix()(row, 1),
                      made.part_to_scan.matrix()(row, 2), made.part_to_scan.matrix()(row, 3)});
    }
    const nlohmann::ordered_json info = {
        {"source", sole ? "sample " + options.shape : fs::path(request.mesh).filename().string()},
        {"points", made.points.size()},
        {"surface_points", made.surface},
        {"table_points", made.table},
        {"stray_points", made.strays},
        {"units", request.units},
        {"density_per_mm2", scan.density},
        {"noise_mm", scan.noise_mm},
        {"view", {scan.view.x(), scan.view.y(), scan.view.z()}},
        {"table_mm", scan.table_margin_mm},
        {"tilt_deg", scan.tilt_deg},
        {"seed", scan.seed},
        {"true_rim_mm", sole ? nlohmann::ordered_json(sole->rim.length) : nlohmann::ordered_json()},
        {"part_to_scan", pose}};
    io::write_file_atomic(beside(request.out, ".scan.json"), info.dump(2) + "\n");
    std::cerr << "sample: " << request.out << " (" << made.points.size() << " points: "
              << made.surface << " on the part, " << made.table << " on the table, " << made.strays
              << " strays; " << request.units << ")\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "sample: " << e.what() << "\n";
    return exit_code_for(e);
  }
}

}  // namespace

int make_sample(const SampleRequest& request) {
  if (request.list) {
    for (const auto& [name, description] : geometry::sample_shapes()) {
      std::cout << name << "\t" << description << "\n";
    }
    return 0;
  }
  geometry::SampleOptions options;
  options.shape = request.shape;
  options.triangles = request.triangles;
  options.inset_mm = request.inset_mm;
  options.length_mm = request.length_mm;
  try {
    options.validate();
  } catch (const std::invalid_argument& e) {
    std::cerr << "sample: " << e.what() << "\n";
    return kExitUsage;
  }
  if (request.out.empty()) {
    std::cerr << "sample: -o FILE" << (request.scan ? ".ply" : ".stl") << " is required\n";
    return kExitUsage;
  }
  if (request.scan) return make_sample_scan(request, options);
  if (!request.mesh.empty()) {
    std::cerr << "sample: --mesh is an option of --scan\n";
    return kExitUsage;
  }
  try {
    const geometry::SampleSole sole = geometry::make_sample_sole(options);
    std::ostringstream header;
    header << "solepath sample " << options.shape << " length " << sole.length_mm << " mm";
    io::write_file_atomic(request.out, io::stl_binary(sole.mesh, header.str()));
    io::write_file_atomic(rim_path_for(request.out),
                          rim_csv(sole.rim, Eigen::Isometry3d::Identity()));
    std::cerr << "sample: " << request.out << " (" << sole.mesh.triangles.size()
              << " triangles, length " << sole.length_mm << " mm, rim " << sole.rim.length
              << " mm at inset " << options.inset_mm << " mm)\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "sample: " << e.what() << "\n";
    return exit_code_for(e);
  }
}

int solve_ik_command(const IkRequest& request) {
  try {
    const kinematics::Robot robot = io::load_robot(request.robot);
    const Eigen::Isometry3d T_flange_tcp = pose_from_xyzabc(ik_tool(request.tool), "--tool");
    const Eigen::Isometry3d T_tcp_flange = T_flange_tcp.inverse();

    std::ifstream file;
    if (request.poses) {
      file.open(*request.poses);
      if (!file) throw io::FileError(*request.poses + ": cannot open");
    }
    std::istream& in = request.poses ? static_cast<std::istream&>(file) : std::cin;
    const std::string origin = request.poses ? *request.poses : "stdin";

    std::string line;
    if (!std::getline(in, line)) throw io::FileError(origin + ": empty, expected a header row");
    const std::vector<std::string> expected = {"x_mm", "y_mm", "z_mm", "qw", "qx", "qy", "qz"};
    if (split_csv_line(line) != expected) {
      throw ConfigError(origin + ": header must be x_mm,y_mm,z_mm,qw,qx,qy,qz");
    }

    io::CsvWriter csv({"pose", "solution", "valid", "within_limits", "j1_deg", "j2_deg", "j3_deg",
                       "j4_deg", "j5_deg", "j6_deg"});
    int row = 0;
    while (std::getline(in, line)) {
      if (line.find_first_not_of(" \r\t") == std::string::npos) continue;
      const std::string where = origin + ": row " + std::to_string(row + 1);
      const auto cells = split_csv_line(line);
      if (cells.size() != expected.size()) {
        throw ConfigError(where + ": " + std::to_string(cells.size()) + " values, expected 7");
      }
      std::vector<double> v;
      for (const auto& cell : cells) {
        const std::optional<double> value = parse_finite_number(cell);
        if (!value) throw ConfigError(where + ": '" + cell + "' is not a finite number");
        v.push_back(*value);
      }
      // A quaternion typed to a few digits is accepted and normalised; one far from unit length
      // is a mistake (e.g. the columns in another order).
      Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
      if (std::abs(q.norm() - 1) > 1e-3) {
        throw ConfigError(where + ": quaternion (qw, qx, qy, qz) has norm " +
                          std::to_string(q.norm()) + ", must be 1");
      }
      q.normalize();
      Eigen::Isometry3d T_base_tcp = Eigen::Isometry3d::Identity();
      T_base_tcp.linear() = q.toRotationMatrix();
      T_base_tcp.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
      const auto solutions = kinematics::inverse_kinematics(robot, T_base_tcp * T_tcp_flange);
      for (int s = 0; s < 8; ++s) {
        kinematics::Joints q_out = solutions[s];
        const bool valid = std::isfinite(q_out[0]);
        bool within = valid;
        for (int j = 0; j < 6 && within; ++j) {
          const double wrapped = q_out[j];
          if (wrapped >= robot.lower[j] && wrapped <= robot.upper[j]) continue;
          // The +-360 deg turn inside the limits, if there is one (joints with wide ranges).
          within = false;
          for (double turn : {2 * std::numbers::pi, -2 * std::numbers::pi}) {
            const double other = wrapped + turn;
            if (other >= robot.lower[j] && other <= robot.upper[j]) {
              q_out[j] = other;
              within = true;
              break;
            }
          }
        }
        if (!within) q_out = solutions[s];  // print the solution as solved
        csv.add(row).add(s).add(valid ? 1 : 0).add(within ? 1 : 0);
        for (double angle : q_out) csv.add(angle * kDeg);
        csv.end_row();
      }
      ++row;
    }
    std::cout << csv.text();
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "ik: " << e.what() << "\n";
    return exit_code_for(e);
  }
}

int list_robots() {
  try {
    for (const auto& name : io::robot_preset_names()) {
      const kinematics::Robot r = io::load_robot(name);
      std::cout << name << (r.vendor.empty() ? "" : " (" + r.vendor + ")")
                << (r.verified ? "" : " [unverified]") << "\n";
      if (r.kinematic_class == kinematics::KinematicClass::ur) {
        std::cout << "  ur dh mm: d1=" << r.ur.d1 << " a2=" << r.ur.a2 << " a3=" << r.ur.a3
                  << " d4=" << r.ur.d4 << " d5=" << r.ur.d5 << " d6=" << r.ur.d6 << "\n";
      } else {
        std::cout << "  opw mm: a1=" << r.opw.a1 << " a2=" << r.opw.a2 << " b=" << r.opw.b
                  << " c1=" << r.opw.c1 << " c2=" << r.opw.c2 << " c3=" << r.opw.c3
                  << " c4=" << r.opw.c4 << "\n";
      }
      std::cout << "  joint  offset_deg sign  lower_deg  upper_deg  speed_deg_s\n";
      for (int j = 0; j < 6; ++j) {
        char text[128];
        std::snprintf(text, sizeof text, "  j%d    %10.2f %4d %10.2f %10.2f %12.1f\n", j + 1,
                      r.offsets[j] * kDeg, r.signs[j], r.lower[j] * kDeg, r.upper[j] * kDeg,
                      r.max_speed[j] * kDeg);
        std::cout << text;
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "robots: " << e.what() << "\n";
    return kExitUsage;
  }
}

int list_tools() {
  try {
    auto xyz = [](const Eigen::Vector3d& p) {
      char text[96];
      std::snprintf(text, sizeof text, "[%.3f, %.3f, %.3f]", p.x(), p.y(), p.z());
      return std::string(text);
    };
    for (const auto& name : io::tool_preset_names()) {
      const io::Tool t = io::load_tool(name);
      char line[256];
      std::snprintf(line, sizeof line,
                    "%s\n  tcp (flange frame): x=%.3f y=%.3f z=%.3f mm, A=%.3f B=%.3f C=%.3f deg\n",
                    name.c_str(), t.tcp[0], t.tcp[1], t.tcp[2], t.tcp[3], t.tcp[4], t.tcp[5]);
      std::cout << line << "  nozzle " << t.nozzle_length_mm << " mm, mass " << t.mass_kg
                << " kg, centre of mass (flange frame) " << xyz(t.com_mm) << " mm\n";
      for (std::size_t k = 0; k < t.body.size(); ++k) {
        std::cout << "  body cylinder " << k + 1 << " (TCP frame): " << xyz(t.body[k].from_mm)
                  << " to " << xyz(t.body[k].to_mm) << " mm, radius " << t.body[k].radius_mm
                  << " mm\n";
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "tools: " << e.what() << "\n";
    return kExitUsage;
  }
}

}  // namespace solepath::pipeline
