// Kinematics benchmarks: all 8 IK solutions of one pose (target: at most 0.25 us on the project
// machine), FK of one joint vector, the branch search of solve_ik over 1000 poses x
// 8 configurations x 36 spin samples (target: under 50 ms), and the placement search
// (cell.part_pose: auto) on the rims of the paper and classic samples and the boot, beside the
// exhaustive search it replaced (target: at most 0.2 x its time, at the same table height;
// `/auto_table` also searches the height). The rims come from the chain's own stages up to
// frames, run in-process with the jobs' defaults (the boot: the shared data folder,
// $SOLEPATH_SHARED or ../shared, with orient.up=-y).
//
//   cmake -S . -B build-bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DSOLEPATH_BUILD_BENCH=ON
//   ninja -C build-bench bench_kinematics
//   build-bench/bench/bench_kinematics --benchmark_repetitions=5
//     --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "solepath/io/robot_file.hpp"
#include "solepath/kinematics/placement.hpp"
#include "solepath/kinematics/robot.hpp"
#include "solepath/kinematics/stages.hpp"
#include "stages/stage.hpp"
// The baseline's ZYZ wrist extraction: a test helper, not part of the library.
#include "../tests/kinematics/test_rotations.hpp"

namespace {

using namespace solepath::kinematics;
using solepath::test::to_zyz;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

// The robots typed in from their sources (FORMATS.md, PAPER.md, Universal Robots' DH table), with
// the presets' limits where the benchmark needs them.
Robot paper_robot() {
  Robot robot;
  robot.name = "paper2014";
  robot.opw = {150, -60, 0, 300, 260, 260, 195};
  robot.offsets = {0, 0, -kPi / 2, 0, 0, 0};
  robot.lower = {-170 * kDeg, -120 * kDeg, -150 * kDeg, -185 * kDeg, -120 * kDeg, -350 * kDeg};
  robot.upper = {170 * kDeg, 120 * kDeg, 150 * kDeg, 185 * kDeg, 120 * kDeg, 350 * kDeg};
  robot.max_speed.fill(4);
  robot.max_accel.fill(20);
  return robot;
}

Robot kr6_robot() {
  Robot robot = paper_robot();
  robot.name = "kuka_kr6_r700";
  robot.opw = {25, -35, 0, 400, 315, 365, 80};
  robot.offsets = {0, -kPi / 2, 0, 0, 0, 0};
  robot.signs = {-1, 1, 1, -1, 1, -1};
  return robot;
}

Robot ur5e_robot() {
  Robot robot = paper_robot();
  robot.name = "ur5e";
  robot.kinematic_class = KinematicClass::ur;
  robot.ur = {162.5, -425, -392.2, 133.3, 99.7, 99.6};
  robot.offsets = {};
  robot.lower.fill(-2 * kPi);
  robot.upper.fill(2 * kPi);
  return robot;
}

/// The same-machine baseline: the OPW inverse written plainly, one solution at a time, from the
/// same closed form (std::atan2/acos/sin/cos per branch, Eigen rotations and the ZYZ extraction
/// for the wrist), so the benchmark shows what the batched evaluation of opw.cpp gains. The load
/// on a shared machine moves absolute figures by a factor of two or more; the ratio to this
/// baseline does not.
std::array<Joints, 8> plain_inverse(const Robot& robot, const Eigen::Isometry3d& T) {
  std::array<Joints, 8> solutions;
  Joints none;
  none.fill(std::numeric_limits<double>::quiet_NaN());
  solutions.fill(none);
  const OpwParameters& p = robot.opw;
  const Eigen::Matrix3d R = T.linear();
  const Eigen::Vector3d C = T.translation() - p.c4 * R.col(2);
  const double psi3 = std::atan2(p.a2, p.c3);
  const double k = std::hypot(p.a2, p.c3);
  const double rho2 = C.x() * C.x() + C.y() * C.y();
  if (rho2 < p.b * p.b) return solutions;
  const double r = std::sqrt(std::max(rho2 - p.b * p.b, 0.0));
  const double azimuth = std::atan2(C.y(), C.x());
  for (int shoulder = 0; shoulder < 2; ++shoulder) {
    const double cx1 = shoulder == 0 ? r : -r;
    const double q1 = azimuth - std::atan2(p.b, cx1);
    const double u = cx1 - p.a1, w = C.z() - p.c1;
    double cos_gamma = (u * u + w * w - p.c2 * p.c2 - k * k) / (2 * p.c2 * k);
    if (std::abs(cos_gamma) > 1 + 1e-12) continue;
    cos_gamma = std::clamp(cos_gamma, -1.0, 1.0);
    const double gamma_abs = std::acos(cos_gamma);
    for (int elbow = 0; elbow < 2; ++elbow) {
      const double gamma = (elbow == 0) == (shoulder == 0) ? gamma_abs : -gamma_abs;
      const double q3 = gamma - psi3;
      const double q2 =
          std::atan2(u, w) - std::atan2(k * std::sin(gamma), p.c2 + k * std::cos(gamma));
      const Eigen::Matrix3d R_arm =
          (Eigen::AngleAxisd(q1, Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(q2 + q3, Eigen::Vector3d::UnitY()))
              .toRotationMatrix();
      const Eigen::Vector3d wrist = to_zyz(R_arm.transpose() * R);
      const int index = 4 * shoulder + 2 * elbow;
      solutions[index] = from_model_joints(robot, {q1, q2, q3, wrist[0], wrist[1], wrist[2]});
      solutions[index + 1] =
          from_model_joints(robot, {q1, q2, q3, wrist[0] + kPi, -wrist[1], wrist[2] + kPi});
      for (int i : {index, index + 1}) {
        for (double& angle : solutions[i]) angle = wrap_angle(angle);
      }
    }
  }
  return solutions;
}

/// Reachable flange poses from random joints (a fixed seed, so runs compare).
std::vector<Eigen::Isometry3d> random_poses(const Robot& robot, int count) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < count; ++i) {
    Joints q;
    for (double& v : q) v = angle(rng);
    poses.push_back(forward_kinematics(robot, q));
  }
  return poses;
}

void run_ik(benchmark::State& state, const Robot& robot) {
  const auto poses = random_poses(robot, 1024);
  std::size_t i = 0;
  for (auto _ : state) {
    auto solutions = inverse_kinematics(robot, poses[i++ & 1023]);
    benchmark::DoNotOptimize(solutions);
  }
}

void run_fk(benchmark::State& state, const Robot& robot) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::vector<Joints> joints(1024);
  for (Joints& q : joints) {
    for (double& v : q) v = angle(rng);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    Eigen::Isometry3d T = forward_kinematics(robot, joints[i++ & 1023]);
    benchmark::DoNotOptimize(T);
  }
}

void BM_IkAll8Opw(benchmark::State& state) { run_ik(state, kr6_robot()); }
void BM_IkAll8OpwPlainBaseline(benchmark::State& state) {
  const Robot robot = kr6_robot();
  const auto poses = random_poses(robot, 1024);
  std::size_t i = 0;
  for (auto _ : state) {
    auto solutions = plain_inverse(robot, poses[i++ & 1023]);
    benchmark::DoNotOptimize(solutions);
  }
}
void BM_IkAll8OpwPaper(benchmark::State& state) { run_ik(state, paper_robot()); }
void BM_IkAll8Ur(benchmark::State& state) { run_ik(state, ur5e_robot()); }
void BM_FkOpw(benchmark::State& state) { run_fk(state, kr6_robot()); }
void BM_FkUr(benchmark::State& state) { run_fk(state, ur5e_robot()); }

/// solve_ik on a closed loop of 1000 poses (a 60 mm circle in front of the paper's robot, tool
/// pointing down) with the spin free over 36 samples: 1000 x 8 x 36 states.
void BM_BranchSearch1000x8x36(benchmark::State& state) {
  const Robot robot = paper_robot();
  std::vector<Eigen::Isometry3d> poses;
  const int n = 1000;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d z(0, 0, -1), x(-std::sin(a), std::cos(a), 0);
    T.linear().col(0) = x;
    T.linear().col(1) = z.cross(x);
    T.linear().col(2) = z;
    T.translation() =
        Eigen::Vector3d(400, 0, 100) + 60 * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
    poses.push_back(T);
  }
  IkOptions options;
  options.spin_samples = 36;
  for (auto _ : state) {
    JointPath path = solve_ik(poses, robot, Cell{}, options, Spin::free);
    benchmark::DoNotOptimize(path);
  }
}

/// A rim as ik receives it: the chain's stages import..frames run on the mesh with the job.
struct PlacementCase {
  std::vector<Eigen::Isometry3d> T_part_tcp;
  double bottom = 0;  // the part's lowest point in the sole frame
  Robot robot;
  Cell cell;          // the job's tool
  IkOptions ik;
  Spin spin = Spin::fixed;
  PlacementOptions placement;  // the job's (a fixed table height: the baseline's)
};

PlacementCase make_case(const std::string& mesh, const std::optional<std::string>& job,
                        const std::vector<std::string>& overrides) {
  namespace pl = solepath::pipeline;
  pl::ChainRequest request;
  request.mesh = mesh;
  request.out = std::filesystem::temp_directory_path() / "solepath_bench_placement";
  nlohmann::ordered_json report = nlohmann::ordered_json::object();
  pl::ChainState state(request, report);
  state.config = pl::load_job(job, overrides);
  state.robot = solepath::io::load_robot(state.config.robot);
  state.cell.T_flange_tcp = pl::pose_from_xyzabc(state.config.tool.tcp, "tool.tcp");
  const auto& table = pl::stage_table();
  for (int i = 0; i < pl::stage_index("ik"); ++i) table[i]->run(state);
  PlacementCase c;
  c.T_part_tcp = state.tools.T_part_tcp;
  const Eigen::Isometry3d T_sole_mesh = state.frame.T_mesh_sole.inverse();
  c.bottom = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : state.imported.mesh->vertices) {
    c.bottom = std::min(c.bottom, (T_sole_mesh * v).z());
  }
  c.robot = state.robot;
  c.cell = state.cell;
  c.ik = state.config.ik;
  c.spin = state.tools.spin_free ? Spin::free : Spin::fixed;
  c.placement = state.config.cell.placement;
  if (!c.placement.table_z_mm) c.placement.table_z_mm = 0;  // the height today's default used
  return c;
}

const PlacementCase& placement_case(const std::string& name) {
  static std::map<std::string, PlacementCase> cases;
  auto it = cases.find(name);
  if (it != cases.end()) return it->second;
  const std::string source = SOLEPATH_SOURCE_DIR;
  const char* shared_env = std::getenv("SOLEPATH_SHARED");
  const std::string shared = shared_env ? shared_env : source + "/../shared";
  PlacementCase c;
  if (name == "paper") {
    c = make_case(source + "/samples/paper_sole.stl", source + "/samples/paper.yaml", {});
  } else if (name == "classic") {
    c = make_case(source + "/samples/classic_sole.stl", std::nullopt, {});
  } else {
    c = make_case(shared + "/data/boot/boot.obj", std::nullopt, {"orient.up=-y"});
  }
  return cases.emplace(name, std::move(c)).first->second;
}

enum class Search { exhaustive, early_exit, auto_table };

void BM_Placement(benchmark::State& state, const std::string& name, Search search) {
  const PlacementCase& c = placement_case(name);
  PlacementOptions options = c.placement;
  if (search == Search::auto_table) options.table_z_mm.reset();
  double clearance = -1;
  int evaluated = 0;
  for (auto _ : state) {
    try {
      const Placement placed =
          search == Search::exhaustive
              ? place_part_exhaustive(c.T_part_tcp, c.bottom, c.robot, c.cell, c.ik, c.spin, options)
              : place_part(c.T_part_tcp, c.bottom, c.robot, c.cell, c.ik, c.spin, options);
      clearance = placed.clearance;
      evaluated = placed.evaluated;
      state.counters["table_z_mm"] = placed.table_z_mm;
    } catch (const std::runtime_error&) {
      clearance = -1;  // no placement serves the rim (the same search fails the same way)
    }
  }
  state.counters["clearance"] = clearance;
  state.counters["evaluated"] = evaluated;
  state.counters["poses"] = double(c.T_part_tcp.size());
}

BENCHMARK_CAPTURE(BM_Placement, paper/exhaustive, "paper", Search::exhaustive)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Placement, paper/early_exit, "paper", Search::early_exit)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Placement, paper/auto_table, "paper", Search::auto_table)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Placement, classic/exhaustive, "classic", Search::exhaustive)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Placement, classic/early_exit, "classic", Search::early_exit)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Placement, classic/auto_table, "classic", Search::auto_table)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Placement, boot/exhaustive, "boot", Search::exhaustive)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Placement, boot/early_exit, "boot", Search::early_exit)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Placement, boot/auto_table, "boot", Search::auto_table)->Unit(benchmark::kMillisecond);

BENCHMARK(BM_IkAll8Opw);
BENCHMARK(BM_IkAll8OpwPlainBaseline);
BENCHMARK(BM_IkAll8OpwPaper);
BENCHMARK(BM_IkAll8Ur);
BENCHMARK(BM_FkOpw);
BENCHMARK(BM_FkUr);
BENCHMARK(BM_BranchSearch1000x8x36)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
