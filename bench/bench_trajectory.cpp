// Timing and tracking simulation of the paper case: plan_trajectory, simulate_tracking
// at 1 kHz, and the two together (target: under 0.2 s for about 15 s of motion).
//
// The paper case without the geometry stages: the true rim of samples/paper_sole (581.9 mm, the
// dense CSV `solepath sample` wrote) resampled to 146 equal arc-length points, tool z into the
// surface, x along the sole's heel-to-toe axis (fixed spin), placed as samples/paper.yaml places
// the sole (sole frame at [300, 0, 200] mm, turned 90 deg about z), solved for the paper's arm;
// 0.1 s per interval.
#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "solepath/kinematics/stages.hpp"

namespace {

using namespace solepath::kinematics;

struct RimSample {
  Eigen::Vector3d p, n, t;
  double s = 0;
};

std::vector<RimSample> read_rim(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file);
  std::string line;
  std::getline(in, line);  // i,s_mm,x_mm,y_mm,z_mm,nx,ny,nz,tx,ty,tz
  std::vector<RimSample> rim;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(row, cell, ',')) v.push_back(std::stod(cell));
    if (v.size() < 11) continue;
    rim.push_back({{v[2], v[3], v[4]}, {v[5], v[6], v[7]}, {v[8], v[9], v[10]}, v[1]});
  }
  return rim;
}

JointPath paper_case(const Robot& robot) {
  const std::vector<RimSample> rim =
      read_rim(std::string(SOLEPATH_SOURCE_DIR) + "/samples/paper_sole.rim.csv");
  double length = rim.back().s + (rim.front().p - rim.back().p).norm();
  Eigen::Isometry3d T_base_part = Eigen::Isometry3d::Identity();
  T_base_part.translation() = Eigen::Vector3d(300, 0, 200);
  T_base_part.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d top(0, 0, rim.front().p.z());  // the sole frame's origin height
  std::vector<Eigen::Isometry3d> poses;
  std::size_t k = 0;
  for (int i = 0; i < 146; ++i) {
    const double s = length * i / 146;
    while (k + 1 < rim.size() && rim[k + 1].s <= s) ++k;
    const RimSample& a = rim[k];
    const Eigen::Vector3d z = -a.n.normalized();
    // Fixed spin (samples/paper.yaml): x along the sole's heel-to-toe axis, in the tangent plane.
    const Eigen::Vector3d toe = Eigen::Vector3d::UnitX();
    const Eigen::Vector3d x = (toe - toe.dot(z) * z).normalized();
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear().col(0) = x;
    T.linear().col(1) = z.cross(x);
    T.linear().col(2) = z;
    T.translation() = a.p + (s - a.s) * a.t - top;
    poses.push_back(T_base_part * T);
  }
  return solve_ik(poses, robot, Cell{}, IkOptions{});
}

Robot paper_robot() {
  constexpr double deg = std::numbers::pi / 180;
  Robot robot;
  robot.name = "paper2014";
  robot.opw = {150, -60, 0, 300, 260, 260, 195};
  robot.offsets = {0, 0, -90 * deg, 0, 0, 0};
  robot.lower = {-170 * deg, -120 * deg, -150 * deg, -185 * deg, -120 * deg, -350 * deg};
  robot.upper = {170 * deg, 120 * deg, 150 * deg, 185 * deg, 120 * deg, 350 * deg};
  robot.max_speed = {250 * deg, 250 * deg, 250 * deg, 400 * deg, 400 * deg, 600 * deg};
  robot.max_accel = {1000 * deg, 1000 * deg, 1000 * deg, 2000 * deg, 2000 * deg, 3000 * deg};
  return robot;
}

TrajectoryOptions paper_timing() {
  TrajectoryOptions options;
  options.speed_mm_s = 0;
  options.sample_time_s = 0.1;
  return options;
}

void BM_PlanTrajectoryPaperCase(benchmark::State& state) {
  const Robot robot = paper_robot();
  const JointPath path = paper_case(robot);
  for (auto _ : state) benchmark::DoNotOptimize(plan_trajectory(path, robot, Cell{}, paper_timing()));
}
BENCHMARK(BM_PlanTrajectoryPaperCase)->Unit(benchmark::kMillisecond);

// Today's timing beside the one it replaced (the same law over the chords between the rows,
// TimingBasis::chords): what measuring the real path costs, and the TCP speed either gives.
void plan_with(benchmark::State& state, const JointPath& path, const Robot& robot, const Cell& cell,
               const TrajectoryOptions& options, TimingBasis basis) {
  Trajectory tr;
  for (auto _ : state) {
    tr = solepath::kinematics::detail::plan_trajectory(path, robot, cell, options, basis);
    benchmark::DoNotOptimize(tr);
  }
  state.counters["v_min_mm_s"] = tr.tcp_speed_min_mm_s;
  state.counters["v_max_mm_s"] = tr.tcp_speed_max_mm_s;
  state.counters["even_share"] = tr.even_speed_share;
  state.counters["slowdowns"] = double(tr.slowdowns.size());
}

void BM_PlanTrajectoryPaperCaseOverChords(benchmark::State& state) {
  const Robot robot = paper_robot();
  plan_with(state, paper_case(robot), robot, Cell{}, paper_timing(), TimingBasis::chords);
}
BENCHMARK(BM_PlanTrajectoryPaperCaseOverChords)->Unit(benchmark::kMillisecond);

void BM_PlanTrajectoryPaperCaseAlongRealPath(benchmark::State& state) {
  const Robot robot = paper_robot();
  plan_with(state, paper_case(robot), robot, Cell{}, paper_timing(), TimingBasis::real_path);
}
BENCHMARK(BM_PlanTrajectoryPaperCaseAlongRealPath)->Unit(benchmark::kMillisecond);

// The paper case with a 150 mm gun (TCP along the flange's z) whose axis leans 30 deg sideways
// within 8 mm and back, twice round the loop: the wrist turns fast between rows there.
JointPath leaning_case(const Robot& robot, const Cell& cell) {
  const JointPath flat = paper_case(robot);
  std::vector<Eigen::Isometry3d> poses;
  const int n = int(flat.T_base_tcp.size());
  for (int i = 0; i < n; ++i) {
    Eigen::Isometry3d T = flat.T_base_tcp[i];
    const int k = i % (n / 2);  // two leans, 4 mm apart points: 0 -> 30 deg over points 10..12
    const double f = k < 10 ? 0 : k < 12 ? (k - 9) / 3.0 : k < 16 ? 1 : k < 19 ? (19 - k) / 3.0 : 0;
    const Eigen::Vector3d tangent =
        (flat.T_base_tcp[(i + 1) % n].translation() - T.translation()).normalized();
    T.linear() = Eigen::AngleAxisd(f * std::numbers::pi / 6, tangent) * T.linear();
    poses.push_back(T);
  }
  IkOptions ik;
  ik.max_step_deg = 30;
  return solve_ik(poses, robot, cell, ik);
}

Cell gun_cell() {
  Cell cell;
  cell.T_flange_tcp.translation() = Eigen::Vector3d(0, 0, 150);
  return cell;
}

void BM_PlanTrajectoryLeaningGunOverChords(benchmark::State& state) {
  const Robot robot = paper_robot();
  plan_with(state, leaning_case(robot, gun_cell()), robot, gun_cell(), TrajectoryOptions{},
            TimingBasis::chords);
}
BENCHMARK(BM_PlanTrajectoryLeaningGunOverChords)->Unit(benchmark::kMillisecond);

void BM_PlanTrajectoryLeaningGunAlongRealPath(benchmark::State& state) {
  const Robot robot = paper_robot();
  plan_with(state, leaning_case(robot, gun_cell()), robot, gun_cell(), TrajectoryOptions{},
            TimingBasis::real_path);
}
BENCHMARK(BM_PlanTrajectoryLeaningGunAlongRealPath)->Unit(benchmark::kMillisecond);

void BM_SimulatePaperCase1kHz(benchmark::State& state) {
  const Robot robot = paper_robot();
  const Trajectory tr = plan_trajectory(paper_case(robot), robot, Cell{}, paper_timing());
  for (auto _ : state) benchmark::DoNotOptimize(simulate_tracking(tr, robot, Cell{}, SimulateOptions{}));
  state.counters["motion_s"] = tr.total_s;
}
BENCHMARK(BM_SimulatePaperCase1kHz)->Unit(benchmark::kMillisecond);

void BM_TimingPlusSimulationPaperCase(benchmark::State& state) {
  const Robot robot = paper_robot();
  const JointPath path = paper_case(robot);
  for (auto _ : state) {
    const Trajectory tr = plan_trajectory(path, robot, Cell{}, paper_timing());
    benchmark::DoNotOptimize(simulate_tracking(tr, robot, Cell{}, SimulateOptions{}));
  }
}
BENCHMARK(BM_TimingPlusSimulationPaperCase)->Unit(benchmark::kMillisecond);

void BM_InterpolateJoints(benchmark::State& state) {
  const Robot robot = paper_robot();
  const Trajectory tr = plan_trajectory(paper_case(robot), robot, Cell{}, paper_timing());
  double t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(interpolate_joints(tr, t));
    t = std::fmod(t + 0.00123, tr.total_s);
  }
}
BENCHMARK(BM_InterpolateJoints);

}  // namespace

BENCHMARK_MAIN();
