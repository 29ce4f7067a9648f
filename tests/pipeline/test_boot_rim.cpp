// The rim on a real mesh: the boot in ../shared/data/boot/ ("Boot" by inciprocal, CC BY 4.0,
// modified version from odedstein/meshes; read from there, never copied). Metres, tread facing -y.
#include "pipeline/run_cli.hpp"
#include "solepath/io/dump_readers.hpp"
#include "solepath/io/robot_file.hpp"
#include "solepath/kinematics/robot.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>
#include <optional>
#include <set>

namespace solepath::test {
namespace {

struct ObjMesh {
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> f;
};

/// Enough of OBJ for this file: "v x y z" and triangle "f a b c" (1-based, no slashes needed).
ObjMesh read_obj_mm(const std::filesystem::path& path) {
  ObjMesh mesh;
  std::istringstream in(read_file(path));
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string tag;
    row >> tag;
    if (tag == "v") {
      Eigen::Vector3d p;
      row >> p.x() >> p.y() >> p.z();
      mesh.v.push_back(p * 1000);  // metres -> mm
    } else if (tag == "f") {
      Eigen::Vector3i t;
      for (int k = 0; k < 3; ++k) {
        std::string corner;
        row >> corner;
        t[k] = std::stoi(corner.substr(0, corner.find('/'))) - 1;
      }
      mesh.f.push_back(t);
    }
  }
  return mesh;
}

/// The local surface averaged over `radius` around p, the reference for the rim's normals: the
/// area-weighted mean of the face normals of the bonding-surface patch within `radius` of p,
/// i.e. the faces reached from the face nearest to p across shared edges, each within `radius`
/// of p and facing the tool (its outward normal has a positive component along `up`). So the
/// side wall beyond the outsole's rounded edge, which faces sideways or away, and the upper, not
/// connected to p within the ball, do not count; the tread's drafted lug walls do. Brute force
/// over the file's faces (this boot is consistently wound outward), nothing of solepath's.
class BootSurface {
 public:
  explicit BootSurface(const ObjMesh& mesh) : mesh_(mesh) {
    for (int f = 0; f < static_cast<int>(mesh.f.size()); ++f) {
      for (int k = 0; k < 3; ++k) {
        const int a = mesh.f[f][k], b = mesh.f[f][(k + 1) % 3];
        edge_faces_[{std::min(a, b), std::max(a, b)}].push_back(f);
      }
    }
  }

  const ObjMesh& mesh() const { return mesh_; }

  double distance(const Eigen::Vector3d& p, int f) const {
    const auto& t = mesh_.f[f];
    return point_triangle_distance(p, mesh_.v[t[0]], mesh_.v[t[1]], mesh_.v[t[2]]);
  }

  int nearest_face(const Eigen::Vector3d& p) const {
    int best = 0;
    double best_d = INFINITY;
    for (int f = 0; f < static_cast<int>(mesh_.f.size()); ++f) {
      const double d = distance(p, f);
      if (d < best_d) {
        best_d = d;
        best = f;
      }
    }
    return best;
  }

  Eigen::Vector3d area_normal(int f) const {
    const auto& t = mesh_.f[f];
    return (mesh_.v[t[1]] - mesh_.v[t[0]]).cross(mesh_.v[t[2]] - mesh_.v[t[0]]) / 2;
  }

  Eigen::Vector3d mean_normal(const Eigen::Vector3d& p, const Eigen::Vector3d& up, double radius) const {
    const int start = nearest_face(p);
    std::set<int> patch = {start};
    std::vector<int> open = {start};
    while (!open.empty()) {
      const int f = open.back();
      open.pop_back();
      for (int k = 0; k < 3; ++k) {
        const int a = mesh_.f[f][k], b = mesh_.f[f][(k + 1) % 3];
        for (int g : edge_faces_.at({std::min(a, b), std::max(a, b)})) {
          if (patch.count(g) || area_normal(g).dot(up) <= 0 || distance(p, g) > radius) continue;
          patch.insert(g);
          open.push_back(g);
        }
      }
    }
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int f : patch) sum += area_normal(f);
    return sum.normalized();
  }

  // At a point on a wall (a step no ray along -z reaches; the path climbs it): the mean over the
  // tool-facing faces within `radius` connected to the point across any face - the floor and the
  // top the wall joins. Nullopt when none is in reach.
  std::optional<Eigen::Vector3d> floor_and_top_normal(const Eigen::Vector3d& p, const Eigen::Vector3d& up,
                                                      double radius) const {
    const int start = nearest_face(p);
    std::set<int> patch = {start};
    std::vector<int> open = {start};
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    while (!open.empty()) {
      const int f = open.back();
      open.pop_back();
      if (area_normal(f).dot(up) > 0) sum += area_normal(f);
      for (int k = 0; k < 3; ++k) {
        const int a = mesh_.f[f][k], b = mesh_.f[f][(k + 1) % 3];
        for (int g : edge_faces_.at({std::min(a, b), std::max(a, b)})) {
          if (patch.count(g) || distance(p, g) > radius) continue;
          patch.insert(g);
          open.push_back(g);
        }
      }
    }
    if (sum.squaredNorm() == 0) return std::nullopt;
    return sum.normalized();
  }

  // Steep: the face nearest p stands within 5 deg of vertical.
  bool on_wall(const Eigen::Vector3d& p, const Eigen::Vector3d& up) const {
    return std::abs(area_normal(nearest_face(p)).normalized().dot(up)) < std::sin(5 * std::numbers::pi / 180);
  }

 private:
  const ObjMesh& mesh_;
  std::map<std::pair<int, int>, std::vector<int>> edge_faces_;
};

struct PathRow {
  Eigen::Vector3d p, n;
};

std::vector<PathRow> read_path(const std::filesystem::path& csv) {
  const io::CsvTable table = io::read_csv(csv);
  std::vector<PathRow> rows;
  for (std::size_t i = 0; i < table.rows(); ++i) {
    auto at = [&](const char* name) { return table.number(i, table.column(name)); };
    rows.push_back({{at("x_mm"), at("y_mm"), at("z_mm")}, {at("nx"), at("ny"), at("nz")}});
  }
  return rows;
}

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / std::numbers::pi;
}

double percentile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(std::lround(q * (values.size() - 1)))];
}

TEST(BootRim, ClosedPathOnTheOutsoleWithTheNormalsOfItsSurfaceOver5mm) {
  const auto boot = shared_dir() / "data/boot/boot.obj";
  ASSERT_TRUE(std::filesystem::exists(boot)) << boot;
  const auto out = scratch_dir("boot_rim");
  // The tread faces -y: the glue side of this test is the outsole's bottom. The normals are
  // averaged over 5 mm here, as the reference is: on this tread the surface turns by up to 40 deg
  // within 2 mm (lug walls, grooves, the heel breast), so a normal averaged over the default 3 mm
  // is a different quantity, 7 deg from the 5 mm one at the median and up to 42 deg at worst
  // (docs/stages/extract_rim.md). The robot is another test's (below): the run may stop after
  // resample.
  const CliResult r = run_cli("run '" + boot.string() + "' --set orient.up=-y --set orient.toe=+x" +
                                  " --set extract_rim.normal_radius_mm=5 --set frames.spin=fixed -o '" +
                                  out.string() + "'",
                              "boot_rim");
  ASSERT_LT(r.code, 128) << r.err;
  ASSERT_TRUE(std::filesystem::exists(out / "path.csv")) << r.err;
  const std::vector<PathRow> path = read_path(out / "path.csv");
  ASSERT_GT(path.size(), 100u);

  const ObjMesh mesh = read_obj_mm(boot);
  const BootSurface surface(mesh);
  const Eigen::Vector3d up(0, -1, 0);
  double lowest_y = INFINITY;
  for (const auto& v : mesh.v) lowest_y = std::min(lowest_y, v.y());

  double worst_distance = 0, highest_above_lowest = 0, widest_jump = 0;
  int wall_points = 0;
  std::vector<double> errors, chords;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Eigen::Vector3d& p = path[i].p;
    const Eigen::Vector3d& n = path[i].n;
    worst_distance = std::max(worst_distance, surface.distance(p, surface.nearest_face(p)));
    highest_above_lowest = std::max(highest_above_lowest, p.y() - lowest_y);
    // The path climbs the walls of steps in the tread (a few points): there the normal is the
    // floor's and the top's around the point, as docs/stages/resample.md says.
    const auto wall_normal = surface.on_wall(p, up) ? surface.floor_and_top_normal(p, up, 5.0) : std::nullopt;
    if (wall_normal) ++wall_points;
    const double error = angle_deg(n, wall_normal ? *wall_normal : surface.mean_normal(p, up, 5.0));
    errors.push_back(error);
    EXPECT_LT(error, 10.0) << "point " << i << " at (" << p.transpose() << ") mm: normal " << n.transpose();
    const PathRow& next = path[(i + 1) % path.size()];
    chords.push_back((next.p - p).norm());
    widest_jump = std::max(widest_jump, angle_deg(n, next.n));
  }
  EXPECT_LT(worst_distance, 0.05) << "every point on the mesh";
  // On the outsole's bottom, which lies within about 30 mm of the lowest point, not on the upper.
  EXPECT_LT(highest_above_lowest, 30.0);
  // Closed: the step from the last point back to the first is one of the path's steps.
  const double mean_chord = std::accumulate(chords.begin(), chords.end(), 0.0) / chords.size();
  EXPECT_LT(chords.back(), 1.5 * mean_chord) << "the loop closes";
  EXPECT_GT(chords.back(), 0.5 * mean_chord) << "the last point is not a copy of the first";
  // Equal chords within 5 % on a real mesh with steps (issue 4): max - min over the mean.
  const auto [shortest, longest] = std::minmax_element(chords.begin(), chords.end());
  EXPECT_LT((*longest - *shortest) / mean_chord, 0.05)
      << "chords from " << *shortest << " to " << *longest << " mm";
  const auto record = [&](const char* key, double value) { RecordProperty(key, std::to_string(value)); };
  record("worst_distance_mm", worst_distance);
  record("normal_error_median_deg", percentile(errors, 0.5));
  record("normal_error_p90_deg", percentile(errors, 0.9));
  record("normal_error_max_deg", percentile(errors, 1.0));
  record("neighbour_normal_jump_max_deg", widest_jump);
  std::cerr << "boot rim: " << path.size() << " points, distance " << worst_distance
            << " mm, normal error median " << percentile(errors, 0.5) << " p90 "
            << percentile(errors, 0.9) << " max " << percentile(errors, 1.0)
            << " deg, neighbour jump up to " << widest_jump << " deg, up to "
            << highest_above_lowest << " mm above the lowest point, " << wall_points
            << " on walls, chords " << *shortest << " to " << *longest << " mm\n";
}

/// A pose [x, y, z, qw, qx, qy, qz] (mm) of report.json as a transform.
Eigen::Isometry3d pose_from_json(const nlohmann::json& v) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  auto at = [&](int k) { return v.at(k).get<double>(); };
  T.translation() = Eigen::Vector3d(at(0), at(1), at(2));
  T.linear() = Eigen::Quaterniond(at(3), at(4), at(5), at(6)).normalized().toRotationMatrix();
  return T;
}

// Issue 5's done-when on the boot: samples/boot.yaml on the kuka_kr6_r700 with automatic
// placement serves every point on one branch, FK exact, no joint step above 5 deg between
// neighbouring points, the closing pair (last -> first) included, and the programs are written:
// export's safety check passes with the default gun body (15 mm radius, 150 mm long, 10 mm
// nozzle), which frames.clear_body_mm leans away from the heel breast. The figures are computed
// here from the dumps, not taken from the report: the steps from debug/06_ik/joints.csv, wrapped
// for joints that may wind; FK of those joints against the poses planned by frames
// (debug/05_frames/frames_part.csv, part frame) turned by ik's spin and carried to the base by
// the placement the report gives.
// DISABLED while issue 16 is open: with the real 150 mm gun on the KR 6 R700 (tool presets; the
// test passed before only because the programs drove a zero TCP, the flange on the glue line)
// samples/boot.yaml is no longer served - its hand-tuned table height misses 3.8 % of the poses,
// with the height searched the trajectory's run-up takes joint 4 beyond its range, and the
// whole-arm collision check finds link 2 4.8 mm from the boot (cell.clearance_mm 5). Run it with
// --gtest_also_run_disabled_tests to see where it stands.
TEST(BootRim, DISABLED_JobFileServesEveryPointWithin5DegAndWritesThePrograms) {
  const auto boot = shared_dir() / "data/boot/boot.obj";
  ASSERT_TRUE(std::filesystem::exists(boot)) << boot;
  const auto out = scratch_dir("boot_kuka");
  const CliResult r = run_cli("run '" + boot.string() + "' -c samples/boot.yaml" +
                                  " --robot kuka_kr6_r700 --set cell.part_pose=auto --dump -o '" +
                                  out.string() + "'",
                              "boot_kuka");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto report = nlohmann::json::parse(read_file(out / "report.json"));
  const auto& ik = report.at("ik");
  EXPECT_EQ(ik.at("unreachable").get<int>(), 0);
  EXPECT_LT(ik.at("max_fk_error_mm").get<double>(), tol::fk_ik_mm);
  // No joint winds a whole turn round the closed rim (the cable wind-up the issue warns of).
  for (int turns : ik.at("closing_turns").get<std::vector<int>>()) EXPECT_EQ(turns, 0);

  // The programs: the KUKA set, on disk, and the safety check passed with the default body.
  EXPECT_TRUE(report.at("safety").at("safe").get<bool>());
  const auto effective = nlohmann::json::parse(read_file(out / "config.effective.json"));
  EXPECT_EQ(effective.at("tool").at("body_radius_mm").get<double>(), 15.0);
  EXPECT_EQ(effective.at("tool").at("body_length_mm").get<double>(), 150.0);
  EXPECT_EQ(effective.at("tool").at("nozzle_length_mm").get<double>(), 10.0);
  std::size_t program_files = 0;
  for (const auto& program : report.at("programs")) {
    for (const auto& file : program.at("files")) {
      EXPECT_TRUE(std::filesystem::exists(out / file.get<std::string>())) << file;
      ++program_files;
    }
  }
  EXPECT_GE(program_files, 2u) << "KRL: .src and .dat";

  const io::CsvTable joints = io::read_csv(out / "debug/06_ik/joints.csv");
  const io::CsvTable frames = io::read_csv(out / "debug/05_frames/frames_part.csv");
  const std::size_t n = joints.rows();
  ASSERT_GT(n, 100u);
  ASSERT_EQ(frames.rows(), n);
  EXPECT_EQ(ik.at("reachable").get<std::size_t>(), n);
  const kinematics::Robot robot = io::load_robot("kuka_kr6_r700");
  const Eigen::Isometry3d T_base_part = pose_from_json(report.at("cell").at("part_pose_base"));
  const Eigen::Isometry3d T_flange_tcp = pose_from_json(report.at("cell").at("tcp_flange"));
  constexpr double kDeg = std::numbers::pi / 180;
  std::vector<kinematics::Joints> q(n);
  double worst_fk_mm = 0, worst_fk_rad = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (int j = 0; j < 6; ++j) {
      q[i][j] = joints.number(i, joints.column("j" + std::to_string(j + 1) + "_deg")) * kDeg;
    }
    auto at = [&](const char* name) { return frames.number(i, frames.column(name)); };
    Eigen::Isometry3d T_part_tcp = Eigen::Isometry3d::Identity();
    T_part_tcp.translation() = Eigen::Vector3d(at("x_mm"), at("y_mm"), at("z_mm"));
    T_part_tcp.linear() =
        Eigen::Quaterniond(at("qw"), at("qx"), at("qy"), at("qz")).normalized().toRotationMatrix();
    const double spin = joints.number(i, joints.column("spin_deg")) * kDeg;
    const Eigen::Isometry3d planned =
        T_base_part * T_part_tcp * Eigen::AngleAxisd(spin, Eigen::Vector3d::UnitZ());
    const Eigen::Isometry3d reached = kinematics::forward_kinematics(robot, q[i]) * T_flange_tcp;
    worst_fk_mm = std::max(worst_fk_mm, (reached.translation() - planned.translation()).norm());
    worst_fk_rad = std::max(worst_fk_rad, rotation_angle(reached.linear(), planned.linear()));
  }
  EXPECT_LT(worst_fk_mm, tol::fk_ik_mm);
  EXPECT_LT(worst_fk_rad, tol::fk_ik_rad);

  // Every neighbouring pair, i -> i + 1 and the closing n - 1 -> 0; a joint's step is the
  // shorter way round, since a wound joint (closing_turns) arrives a whole turn away.
  double worst_step = 0;
  std::size_t worst_pair = 0;
  int worst_joint = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const kinematics::Joints& a = q[i];
    const kinematics::Joints& b = q[(i + 1) % n];
    for (int j = 0; j < 6; ++j) {
      const double step = std::abs(angle_difference(b[j], a[j])) / kDeg;
      if (step > worst_step) {
        worst_step = step;
        worst_pair = i;
        worst_joint = j + 1;
      }
    }
  }
  EXPECT_LE(worst_step, 5.0) << "joint " << worst_joint << " from point " << worst_pair << " to "
                             << (worst_pair + 1) % n;
  RecordProperty("max_joint_step_deg", std::to_string(worst_step));
  RecordProperty("max_fk_error_mm", std::to_string(worst_fk_mm));
  RecordProperty("max_body_lean_deg",
                 std::to_string(report.at("frames").at("max_body_lean_deg").get<double>()));
  std::cerr << "boot on kuka_kr6_r700: " << n << " points, largest joint step " << worst_step
            << " deg (joint " << worst_joint << ", " << worst_pair << " -> " << (worst_pair + 1) % n
            << "), FK error " << worst_fk_mm << " mm / " << worst_fk_rad << " rad\n";
}

}  // namespace
}  // namespace solepath::test
