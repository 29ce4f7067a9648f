// Stage trajectory: rows, segments and times of the closed loop with its run-up and run-out, the
// constant TCP speed measured on the interpolated reference, the smooth start, the local
// slow-down where a joint limit binds, and the quintic reference between rows.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "solepath/kinematics/rotation.hpp"
#include "solepath/kinematics/stages.hpp"
#include "test_common.hpp"
#include "test_paths.hpp"
#include "test_robots.hpp"

namespace solepath::kinematics {
namespace {

namespace tol = solepath::test::tol;
constexpr double pi = std::numbers::pi;

constexpr int kPoints = 146;
constexpr double kRadius = 92.6;  // about the paper's 581.9 mm rim
const Eigen::Vector3d kCentre(420, 0, 200);

JointPath circle_path(bool follow_tangent = true) {
  return solve_ik(solepath::test::circle_poses(kCentre, kRadius, kPoints, follow_tangent),
                  solepath::test::paper_robot(), Cell{}, IkOptions{});
}

double chord() { return 2 * kRadius * std::sin(pi / kPoints); }  // exact for the circle
/// The circle's arc between neighbouring points: the TCP's real path per interval. The joint
/// spline's path lies on the circle to 1e-4 mm (ReferenceFollowsTheArcNotTheChords), so lengths
/// measured along it match arcs to about 1e-6 of their length.
double arc() { return 2 * pi * kRadius / kPoints; }
constexpr double kArcRel = 1e-5;

/// A flat "sole" with a round heel and a sharp toe: the convex hull of a circle of radius
/// `heel` at the origin and one of radius `toe` at (length, 0), counter-clockwise seen from
/// above, sampled every `spacing` mm of arc, tool z down, tool x along +x (fixed spin), shifted
/// to `offset`. Arc-length positions of the toe arc's ends are returned through toe_from/toe_to.
std::vector<Eigen::Isometry3d> teardrop_poses(double heel, double toe, double length,
                                              double spacing, const Eigen::Vector3d& offset,
                                              double& toe_from, double& toe_to) {
  // Tangent lines of two circles: the angle of the contact normals from +x.
  const double beta = std::acos((heel - toe) / length);
  // Boundary pieces: heel arc from angle beta to 2 pi - beta (through pi), lower line to the
  // toe, toe arc from -beta to beta (through 0), upper line back.
  const double heel_arc = heel * (2 * pi - 2 * beta), toe_arc = toe * 2 * beta;
  const double line = std::sqrt(length * length - (heel - toe) * (heel - toe));
  const double total = heel_arc + line + toe_arc + line;
  const int n = int(std::round(total / spacing));
  auto point = [&](double s) -> Eigen::Vector3d {
    s = std::fmod(s, total);
    if (s < heel_arc) {
      const double a = beta + s / heel;
      return {heel * std::cos(a), heel * std::sin(a), 0};
    }
    s -= heel_arc;
    const Eigen::Vector3d a(heel * std::cos(-beta), heel * std::sin(-beta), 0);
    const Eigen::Vector3d b(length + toe * std::cos(-beta), toe * std::sin(-beta), 0);
    if (s < line) return a + (b - a) * (s / line);
    s -= line;
    if (s < toe_arc) {
      const double angle = -beta + s / toe;
      return {length + toe * std::cos(angle), toe * std::sin(angle), 0};
    }
    s -= toe_arc;
    const Eigen::Vector3d c(length + toe * std::cos(beta), toe * std::sin(beta), 0);
    const Eigen::Vector3d d(heel * std::cos(beta), heel * std::sin(beta), 0);
    return c + (d - c) * (s / line);
  };
  toe_from = heel_arc + line;
  toe_to = toe_from + toe_arc;
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < n; ++i) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;  // x along +x, z down
    T.translation() = offset + point(total * i / n);
    poses.push_back(T);
  }
  return poses;
}

/// TCP speed of the interpolated reference over consecutive 1 ms intervals in [t0, t1].
std::vector<std::pair<double, double>> speeds(const Trajectory& tr, const Robot& robot, double t0,
                                              double t1) {
  std::vector<std::pair<double, double>> out;
  Eigen::Vector3d previous = forward_kinematics(robot, interpolate_joints(tr, t0).q).translation();
  for (double t = t0 + 0.001; t <= t1 + 1e-12; t += 0.001) {
    const Eigen::Vector3d p = forward_kinematics(robot, interpolate_joints(tr, t).q).translation();
    out.emplace_back(t - 0.0005, (p - previous).norm() / 0.001);
    previous = p;
  }
  return out;
}

std::size_t first_of(const Trajectory& tr, Segment segment) {
  for (std::size_t k = 0; k < tr.points.size(); ++k)
    if (tr.points[k].segment == segment) return k;
  return tr.points.size();
}
std::size_t last_of(const Trajectory& tr, Segment segment) {
  for (std::size_t k = tr.points.size(); k-- > 0;)
    if (tr.points[k].segment == segment) return k;
  return tr.points.size();
}

std::string invalid_argument_of(const TrajectoryOptions& options) {
  try {
    options.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no exception";
}

TEST(PlanTrajectory, RowsOfTheLoopWithRunUpRunOutApproachAndRetract) {
  const Robot robot = solepath::test::paper_robot();
  const JointPath path = circle_path();
  const TrajectoryOptions options;  // 40 mm/s, ramp 20 mm/s^2, approach 30 mm, no overlap
  const Trajectory tr = plan_trajectory(path, robot, Cell{}, options);
  const auto& p = tr.points;

  // Run-up: whole chords, the fewest that cover pi v^2 / (4 a).
  const double wanted = pi * 40 * 40 / (4 * 20);
  const int m = int(std::ceil(wanted / chord() - 1e-9));
  ASSERT_EQ(int(p.size()), 1 + m + (kPoints + 1) + m + 1);
  EXPECT_NEAR(tr.ramp_mm, m * arc(), m * arc() * kArcRel);
  const std::size_t P0 = first_of(tr, Segment::process), last = last_of(tr, Segment::process);
  EXPECT_EQ(P0, std::size_t(1 + m));
  EXPECT_EQ(last, P0 + kPoints);
  for (std::size_t k = 0; k < P0; ++k) EXPECT_EQ(p[k].segment, Segment::approach) << k;
  for (std::size_t k = last + 1; k < p.size(); ++k) EXPECT_EQ(p[k].segment, Segment::retract) << k;

  // The run-up rows are the loop's last m points in order, and the run-out its first m after P0.
  for (int k = 0; k < m; ++k) {
    EXPECT_LT((p[1 + k].T_base_tcp.translation() - path.T_base_tcp[kPoints - m + k].translation())
                  .norm(),
              tol::geometry_mm)
        << k;
    EXPECT_LT((p[last + 1 + k].T_base_tcp.translation() - path.T_base_tcp[1 + k].translation())
                  .norm(),
              tol::geometry_mm)
        << k;
  }
  // Approach start: 30 mm back along -tool z (z points down here) above the run-up start.
  EXPECT_LT((p.front().T_base_tcp.translation() -
             (p[1].T_base_tcp.translation() + Eigen::Vector3d(0, 0, 30)))
                .norm(),
            tol::geometry_mm);
  EXPECT_LT((p.back().T_base_tcp.translation() -
             (p[p.size() - 2].T_base_tcp.translation() + Eigen::Vector3d(0, 0, 30)))
                .norm(),
            tol::geometry_mm);
  EXPECT_LT((p[last].T_base_tcp.translation() - p[P0].T_base_tcp.translation()).norm(),
            tol::geometry_mm);

  // Every row's joints reach its pose; the closing row is P0 a turn of J6 later, and the run-up
  // rows carry the turn back (continuous into P0, no jump of 2 pi).
  for (const TrajectoryPoint& row : p) {
    const Eigen::Isometry3d T = forward_kinematics(robot, row.q);
    EXPECT_LT((T.translation() - row.T_base_tcp.translation()).norm(), tol::fk_ik_mm);
    EXPECT_LT(rotation_angle_between(T.linear(), row.T_base_tcp.linear()), tol::fk_ik_rad);
  }
  EXPECT_NEAR(std::abs(p[last].q[5] - path.q[0][5]), 2 * pi, tol::joint_rad);
  for (std::size_t k = 1; k < p.size(); ++k) {
    for (int j = 0; j < 6; ++j) EXPECT_LT(std::abs(p[k].q[j] - p[k - 1].q[j]), 0.2) << k << " " << j;
  }

  // Times strictly increasing from 0; rest (zero dq, ddq) at the four rows where motion stops.
  EXPECT_EQ(p.front().t, 0.0);
  for (std::size_t k = 1; k < p.size(); ++k) EXPECT_GT(p[k].t, p[k - 1].t) << k;
  for (std::size_t k : {std::size_t(0), std::size_t(1), p.size() - 2, p.size() - 1}) {
    for (int j = 0; j < 6; ++j) {
      EXPECT_EQ(p[k].dq[j], 0.0) << k;
      EXPECT_EQ(p[k].ddq[j], 0.0) << k;
    }
  }
  // Approach and retract: approach_mm / approach_speed_mm_s each (no limit binds here).
  EXPECT_NEAR(p[1].t - p[0].t, 0.6, 1e-12);
  EXPECT_NEAR(p.back().t - p[p.size() - 2].t, 0.6, 1e-12);
  // Duration: the loop (the circle, n arcs) at 40 mm/s; total adds the ramps (each 2 d / v) and
  // the moves.
  EXPECT_NEAR(tr.duration_s, kPoints * arc() / 40, kPoints * arc() / 40 * kArcRel);
  EXPECT_NEAR(tr.ramp_s, 2 * m * arc() / 40, 2 * m * arc() / 40 * kArcRel);
  EXPECT_NEAR(tr.total_s, tr.duration_s + 2 * tr.ramp_s + 1.2, 1e-9);
  EXPECT_EQ(tr.target_speed_mm_s, 40.0);
  EXPECT_TRUE(tr.slowdowns.empty());
  EXPECT_TRUE(tr.warnings.empty()) << tr.warnings.front();
}

TEST(PlanTrajectory, ConstantTcpSpeedOnTheInterpolatedReference) {
  // Measured by FK of the interpolated joints at 1 kHz, not from the rows.
  const Robot robot = solepath::test::paper_robot();
  for (bool follow_tangent : {true, false}) {
    const Trajectory tr = plan_trajectory(circle_path(follow_tangent), robot, Cell{},
                                          TrajectoryOptions{});
    const double t0 = tr.points[first_of(tr, Segment::process)].t;
    const double t1 = tr.points[last_of(tr, Segment::process)].t;
    double length = 0;
    for (const auto& [t, v] : speeds(tr, robot, t0, t1)) {
      EXPECT_NEAR(v, 40, 40 * tol::planned_speed_rel) << "t " << t;
      length += v * 0.001;
    }
    // duration = loop length / speed (the circle's own length: the reference follows the arc,
    // slightly longer than the chords, and is timed along it).
    EXPECT_NEAR(tr.duration_s, kPoints * arc() / 40, kPoints * arc() / 40 * kArcRel);
    EXPECT_NEAR(length, 2 * pi * kRadius, 2 * pi * kRadius * tol::planned_speed_rel);
    EXPECT_NEAR(tr.tcp_speed_mm_s, 40, 40 * tol::planned_speed_rel);
    EXPECT_NEAR(tr.tcp_speed_min_mm_s, 40, 40 * tol::planned_speed_rel);
    EXPECT_NEAR(tr.tcp_speed_max_mm_s, 40, 40 * tol::planned_speed_rel);
    EXPECT_EQ(tr.even_speed_share, 1.0);
  }
}

TEST(PlanTrajectory, SmoothFromRestToProcessSpeedAndBack) {
  const Robot robot = solepath::test::paper_robot();
  TrajectoryOptions options;
  options.ramp_accel_mm_s2 = 50;
  const Trajectory tr = plan_trajectory(circle_path(), robot, Cell{}, options);
  const auto& p = tr.points;
  const std::size_t P0 = first_of(tr, Segment::process), last = last_of(tr, Segment::process);

  // No step at P0 or at the last process row: velocity and acceleration continuous across them.
  for (std::size_t k : {P0, last}) {
    const JointReference left = interpolate_joints(tr, p[k].t - 1e-7),
                         right = interpolate_joints(tr, p[k].t + 1e-7);
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(left.dq[j], right.dq[j], 1e-6) << k;
      EXPECT_NEAR(left.ddq[j], right.ddq[j], 1e-3) << k;
    }
  }
  // Along the run-up the speed rises from 0 to 40 mm/s, never faster, and the tangential
  // acceleration peaks at ramp_accel_mm_s2 (the (1 - cos) law: v = V (1 - cos(pi t / T)) / 2).
  const auto up = speeds(tr, robot, p[1].t, p[P0].t);
  double previous = 0, peak_accel = 0;
  for (std::size_t i = 0; i < up.size(); ++i) {
    const double v = up[i].second;
    EXPECT_LE(v, 40 * (1 + tol::planned_speed_rel));
    if (i > 0) peak_accel = std::max(peak_accel, (v - previous) / 0.001);
    previous = v;
  }
  EXPECT_LT(up.front().second, 0.1);
  EXPECT_NEAR(up.back().second, 40, 40 * tol::planned_speed_rel);
  // The ramp is as long as whole chords make it, so its peak is at most the option's value.
  const double T = tr.ramp_s;
  EXPECT_NEAR(peak_accel, 40 * pi / (2 * T), 40 * pi / (2 * T) * 0.02);
  EXPECT_LE(peak_accel, 50 * 1.02);
  // Half-way through the ramp's time the speed is half the process speed.
  const double mid = (p[1].t + p[P0].t) / 2;
  const auto at_mid = speeds(tr, robot, mid - 0.0005, mid + 0.0005);
  EXPECT_NEAR(at_mid.front().second, 20, 20 * 0.02);
  // The run-out mirrors it: at rest at the end.
  const auto down = speeds(tr, robot, p[last].t, p[p.size() - 2].t);
  EXPECT_NEAR(down.front().second, 40, 40 * tol::planned_speed_rel);
  EXPECT_LT(down.back().second, 0.1);
}

TEST(PlanTrajectory, SampleTimeSetsTheSpeedFromTheLoop) {
  TrajectoryOptions options;
  options.speed_mm_s = 0;
  options.sample_time_s = 0.1;  // the paper: 146 intervals of 0.1 s
  const Trajectory tr =
      plan_trajectory(circle_path(), solepath::test::paper_robot(), Cell{}, options);
  EXPECT_NEAR(tr.duration_s, 14.6, 1e-9);
  EXPECT_NEAR(tr.target_speed_mm_s, 2 * pi * kRadius / 14.6, 2 * pi * kRadius / 14.6 * kArcRel);
  const std::size_t P0 = first_of(tr, Segment::process);
  for (int i = 1; i <= kPoints; ++i) {
    EXPECT_NEAR(tr.points[P0 + i].t - tr.points[P0 + i - 1].t, 0.1, 0.1 * kArcRel);  // equal arcs
  }
  EXPECT_NEAR(tr.tcp_speed_mm_s, tr.target_speed_mm_s,
              tr.target_speed_mm_s * tol::planned_speed_rel);

  // Unequal intervals (a teardrop: 2 mm spacing rounded to whole points, tight toe, and a path
  // where the real arc differs from the chords most at the toe): still points x 0.1 s, the
  // speed along the real path constant.
  double toe_from = 0, toe_to = 0;
  const auto poses = teardrop_poses(60, 6, 200, 2, {340, -40, 200}, toe_from, toe_to);
  const Robot robot = solepath::test::paper_robot();
  const Trajectory drop =
      plan_trajectory(solve_ik(poses, robot, Cell{}, IkOptions{}), robot, Cell{}, options);
  EXPECT_NEAR(drop.duration_s, 0.1 * double(poses.size()), 1e-9);
  EXPECT_TRUE(drop.slowdowns.empty());
  EXPECT_NEAR(drop.tcp_speed_min_mm_s, drop.target_speed_mm_s,
              drop.target_speed_mm_s * tol::planned_speed_rel);
  EXPECT_NEAR(drop.tcp_speed_max_mm_s, drop.target_speed_mm_s,
              drop.target_speed_mm_s * tol::planned_speed_rel);
}

TEST(PlanTrajectory, OverlapContinuesAlongTheLoopByExactlyItsLength) {
  TrajectoryOptions options;
  options.overlap_mm = 10;  // 2.5 chords of about 4 mm
  const JointPath path = circle_path();
  const Trajectory tr = plan_trajectory(path, solepath::test::paper_robot(), Cell{}, options);
  const std::size_t closing = first_of(tr, Segment::process) + kPoints;
  const std::size_t last = last_of(tr, Segment::process);
  const int full = int(std::floor(10 / chord()));  // whole chords in the overlap
  ASSERT_EQ(last, closing + full + 1);
  double along = 0;
  for (std::size_t k = closing + 1; k <= last; ++k) {
    along +=
        (tr.points[k].T_base_tcp.translation() - tr.points[k - 1].T_base_tcp.translation()).norm();
  }
  EXPECT_NEAR(along, 10, tol::geometry_mm);
  for (int k = 1; k <= full; ++k) {
    EXPECT_LT(
        (tr.points[closing + k].T_base_tcp.translation() - path.T_base_tcp[k].translation()).norm(),
        tol::geometry_mm);
  }
  // The overlap's 10 mm of chords is 10 mm x arc / chord of the circle.
  const double overlap_arc = 10 * arc() / chord();
  EXPECT_NEAR(tr.duration_s, (kPoints * arc() + overlap_arc) / 40,
              (kPoints * arc() + overlap_arc) / 40 * kArcRel);
  // The run-out starts with the rest of the cut chord and goes on along the loop.
  EXPECT_EQ(tr.points[last + 1].segment, Segment::retract);
  EXPECT_LT((tr.points[last + 1].T_base_tcp.translation() - path.T_base_tcp[full + 1].translation())
                .norm(),
            tol::geometry_mm);

  options.overlap_mm = 600;  // longer than the loop
  EXPECT_THROW(plan_trajectory(path, solepath::test::paper_robot(), Cell{}, options),
               std::runtime_error);
}

TEST(PlanTrajectory, NoApproachMeansTheRunUpStartsTheMotion) {
  TrajectoryOptions options;
  options.approach_mm = 0;
  const Trajectory tr =
      plan_trajectory(circle_path(), solepath::test::paper_robot(), Cell{}, options);
  EXPECT_EQ(tr.points.front().segment, Segment::approach);  // the run-up's first row, at rest
  EXPECT_EQ(tr.points.front().t, 0.0);
  EXPECT_EQ(tr.points.back().segment, Segment::retract);
  EXPECT_NEAR(tr.total_s, tr.duration_s + 2 * tr.ramp_s, 1e-9);
  const Trajectory with = plan_trajectory(circle_path(), solepath::test::paper_robot(), Cell{},
                                          TrajectoryOptions{});
  EXPECT_EQ(tr.points.size() + 2, with.points.size());
}

TEST(PlanTrajectory, ASharpToeAtHighSpeedIsSlowedOnlyThere) {
  // 60 mm heel, 6 mm toe, 200 mm apart; at 150 mm/s the toe needs about 3.75 m/s^2 of the TCP,
  // beyond what the joints' acceleration limits (a fifth of the paper robot's) allow.
  Robot robot = solepath::test::paper_robot();
  for (double& a : robot.max_accel) a /= 5;
  double toe_from = 0, toe_to = 0;
  const auto poses = teardrop_poses(60, 6, 200, 2, {340, -40, 200}, toe_from, toe_to);
  const JointPath path = solve_ik(poses, robot, Cell{}, IkOptions{});
  TrajectoryOptions options;
  options.speed_mm_s = 150;
  options.ramp_accel_mm_s2 = 500;
  const Trajectory tr = plan_trajectory(path, robot, Cell{}, options);

  EXPECT_GT(tr.required_joint_accel_ratio, 1.0);  // the speed asked for would break the limit
  EXPECT_LE(tr.max_joint_speed_ratio, 1.0 + 1e-6);
  EXPECT_LE(tr.max_joint_accel_ratio, 1.0 + 1e-6);
  ASSERT_EQ(tr.slowdowns.size(), 1u);
  const SlowDown& sd = tr.slowdowns.front();
  EXPECT_EQ(sd.limit, "acceleration");
  EXPECT_GE(sd.joint, 1);
  EXPECT_LE(sd.joint, 6);
  EXPECT_LT(sd.min_speed_mm_s, 150 * 0.9);
  // The stretch covers the toe and stays within a ramp's reach of it.
  EXPECT_LE(sd.from_mm, toe_from);
  EXPECT_GE(sd.to_mm, toe_to);
  EXPECT_GE(sd.from_mm, toe_from - tr.ramp_mm - 2);
  EXPECT_LE(sd.to_mm, toe_to + tr.ramp_mm + 2);
  EXPECT_FALSE(tr.warnings.empty());
  EXPECT_NE(tr.warnings.front().find("limit"), std::string::npos) << tr.warnings.front();

  // Elsewhere on the process segment the speed is the target (1 kHz, interpolated reference).
  const std::size_t P0 = first_of(tr, Segment::process), last = last_of(tr, Segment::process);
  std::vector<double> s_of_row(tr.points.size(), 0.0);
  for (std::size_t k = P0 + 1; k <= last; ++k) {
    s_of_row[k] = s_of_row[k - 1] + (tr.points[k].T_base_tcp.translation() -
                                     tr.points[k - 1].T_base_tcp.translation()).norm();
  }
  std::size_t away = 0, slow = 0;
  for (std::size_t k = P0; k < last; ++k) {
    if (s_of_row[k] >= sd.from_mm - 2 && s_of_row[k + 1] <= sd.to_mm + 2) {
      ++slow;
      continue;
    }
    const auto v = speeds(tr, robot, tr.points[k].t, tr.points[k + 1].t);
    for (const auto& [t, speed] : v) EXPECT_NEAR(speed, 150, 150 * tol::planned_speed_rel) << t;
    ++away;
  }
  EXPECT_GT(away, 2 * slow);  // most of the loop runs at full speed
}

/// The circle with the tool axis leaning sideways (about the direction of travel) by up to
/// `lean_deg` over a short stretch: 0 -> lean over `rise_mm`, held `hold_mm`, back over
/// `rise_mm`, starting `from_mm` after P0. With a gun 150 mm long the flange swings several
/// times as far as the TCP moves there, so the joints turn fast between rows.
std::vector<Eigen::Isometry3d> leaning_circle(double lean_deg, double from_mm, double rise_mm,
                                              double hold_mm) {
  std::vector<Eigen::Isometry3d> poses =
      solepath::test::circle_poses(kCentre, kRadius, kPoints, true);
  for (int i = 0; i < kPoints; ++i) {
    const double s = 2 * pi * kRadius * i / kPoints - from_mm;
    double f = 0;  // 0..1, smooth (1 - cos) rise and fall
    if (s > 0 && s < rise_mm) f = (1 - std::cos(pi * s / rise_mm)) / 2;
    if (s >= rise_mm && s <= rise_mm + hold_mm) f = 1;
    const double back = s - rise_mm - hold_mm;
    if (back > 0 && back < rise_mm) f = (1 + std::cos(pi * back / rise_mm)) / 2;
    const Eigen::Vector3d tangent = poses[i].linear().col(0);
    poses[i].linear() = Eigen::AngleAxisd(f * lean_deg * pi / 180, tangent) * poses[i].linear();
  }
  return poses;
}

Cell gun_cell() {
  Cell cell;
  cell.T_flange_tcp.translation() = Eigen::Vector3d(0, 0, 150);
  return cell;
}

/// The lean of 20 deg within 16 mm, held 12 mm, from 100 mm after P0.
JointPath leaning_path(const Robot& robot) {
  IkOptions ik;
  ik.max_step_deg = 30;
  return solve_ik(leaning_circle(20, 100, 16, 12), robot, gun_cell(), ik);
}

/// TCP speed (with the cell's tool) of the interpolated reference over consecutive 1 ms
/// intervals of the process segment, each with the path length run before it.
struct SpeedSample {
  double along_mm = 0, speed = 0;
};
std::vector<SpeedSample> process_speeds(const Trajectory& tr, const Robot& robot,
                                        const Cell& cell) {
  auto tcp = [&](double t) -> Eigen::Vector3d {
    return (forward_kinematics(robot, interpolate_joints(tr, t).q) * cell.T_flange_tcp)
        .translation();
  };
  const double t0 = tr.points[first_of(tr, Segment::process)].t;
  const double t1 = tr.points[last_of(tr, Segment::process)].t;
  std::vector<SpeedSample> out;
  double along = 0;
  Eigen::Vector3d previous = tcp(t0);
  for (double t = t0 + 0.001; t <= t1 + 1e-12; t += 0.001) {
    const Eigen::Vector3d p = tcp(t);
    const double d = (p - previous).norm();
    out.push_back({along, d / 0.001});
    along += d;
    previous = p;
  }
  return out;
}

TEST(PlanTrajectory, TargetSpeedAlongTheRealPathThroughAFastWristTurn) {
  // A 20 deg lean within 16 mm with a 150 mm gun: the flange swings 52 mm there. The joints
  // interpolated over the chords (the timing this replaced) move the TCP unevenly there;
  // along the TCP's real path the speed stays the target.
  const Robot robot = solepath::test::paper_robot();
  const JointPath path = leaning_path(robot);
  const Trajectory over_chords = solepath::kinematics::detail::plan_trajectory(
      path, robot, gun_cell(), TrajectoryOptions{}, TimingBasis::chords);
  EXPECT_TRUE(over_chords.tcp_speed_min_mm_s < 40 * 0.95 || over_chords.tcp_speed_max_mm_s > 40 * 1.05)
      << over_chords.tcp_speed_min_mm_s << " to " << over_chords.tcp_speed_max_mm_s;
  const Trajectory tr = plan_trajectory(path, robot, gun_cell(), TrajectoryOptions{});
  ASSERT_TRUE(tr.slowdowns.empty()) << tr.warnings.front();
  double length = 0;
  for (const SpeedSample& x : process_speeds(tr, robot, gun_cell())) {
    EXPECT_NEAR(x.speed, 40, 40 * tol::planned_speed_rel) << "at " << x.along_mm << " mm";
    length += x.speed * 0.001;
  }
  EXPECT_NEAR(tr.tcp_speed_min_mm_s, 40, 40 * tol::planned_speed_rel);
  EXPECT_NEAR(tr.tcp_speed_max_mm_s, 40, 40 * tol::planned_speed_rel);
  EXPECT_NEAR(tr.duration_s, length / 40, 1e-3);
  EXPECT_EQ(tr.even_speed_share, 1.0);
  // The path the reference runs is near the circle: its length is the circle's to 0.1 %.
  EXPECT_NEAR(length, 2 * pi * kRadius, 2 * pi * kRadius * 1e-3);
}

TEST(PlanTrajectory, ASlowDownNamesTheJointAndLimitAndBlendsAtItsOwnAcceleration) {
  // The wrist turn at 40 mm/s needs some joint to move far faster than anywhere else; with that
  // joint's speed limit at 60 % of what the turn needs, the turn (and only the turn) is slowed.
  Robot robot = solepath::test::paper_robot();
  const JointPath path = leaning_path(robot);
  TrajectoryOptions options;
  options.ramp_accel_mm_s2 = 50;
  const Trajectory free_run = plan_trajectory(path, robot, gun_cell(), options);
  int joint = 0;
  double peak = 0;  // that joint's peak speed, rad/s, over the process rows
  for (std::size_t k = first_of(free_run, Segment::process);
       k <= last_of(free_run, Segment::process); ++k) {
    for (int j = 0; j < 6; ++j) {
      if (std::abs(free_run.points[k].dq[j]) / robot.max_speed[j] > peak / robot.max_speed[joint]) {
        joint = j;
        peak = std::abs(free_run.points[k].dq[j]);
      }
    }
  }
  robot.max_speed[joint] = 0.6 * peak;
  const Trajectory tr = plan_trajectory(path, robot, gun_cell(), options);

  EXPECT_GT(tr.required_joint_speed_ratio, 1.5);
  EXPECT_LE(tr.max_joint_speed_ratio, 1.0 + 1e-6);
  ASSERT_GE(tr.slowdowns.size(), 1u);
  const double v = 40, A = options.ramp_accel_mm_s2;
  for (const SlowDown& sd : tr.slowdowns) {
    EXPECT_EQ(sd.joint, joint + 1);
    EXPECT_EQ(sd.limit, "speed");
    // The joint's speed is |dQ/ds| v: at 60 % of the limit the turn runs at most 0.6 x 0.95 v.
    EXPECT_LT(sd.min_speed_mm_s, 0.6 * v);
    EXPECT_GT(sd.min_speed_mm_s, 0.2 * v);
    // Within the lean's stretch (100 to 144 mm) widened by the blend, pi (v^2 - c^2) / (4 A).
    const double blend = pi * (v * v - sd.min_speed_mm_s * sd.min_speed_mm_s) / (4 * A);
    EXPECT_GT(sd.to_mm, 100);
    EXPECT_LT(sd.from_mm, 144);
    EXPECT_GT(sd.from_mm, 100 - blend - 2);
    EXPECT_LT(sd.to_mm, 144 + blend + 2);
  }
  // Measured on the reference: the target outside the slow-downs, never above it; the blends'
  // tangential acceleration peaks near A and not above it.
  const std::vector<SpeedSample> v_of = process_speeds(tr, robot, gun_cell());
  double peak_accel = 0, slow_mm = 0;
  auto inside = [&](double s) {
    for (const SlowDown& sd : tr.slowdowns)
      if (s >= sd.from_mm - 0.5 && s <= sd.to_mm + 0.5) return true;
    return false;
  };
  for (std::size_t i = 0; i < v_of.size(); ++i) {
    EXPECT_LE(v_of[i].speed, v * (1 + tol::planned_speed_rel)) << v_of[i].along_mm;
    if (!inside(v_of[i].along_mm)) {
      EXPECT_NEAR(v_of[i].speed, v, v * tol::planned_speed_rel) << v_of[i].along_mm;
    }
    // Tangential acceleration v dv/ds over 100 ms (4 mm at most), where the 1 % ripple of the
    // interpolated speed does not swamp it.
    if (i >= 100) {
      const SpeedSample& before = v_of[i - 100];
      peak_accel = std::max(peak_accel,
                            std::abs(v_of[i].speed * v_of[i].speed - before.speed * before.speed) /
                                (2 * (v_of[i].along_mm - before.along_mm)));
    }
  }
  EXPECT_LE(peak_accel, A * 1.1);
  EXPECT_GT(peak_accel, A * 0.5);
  for (const SlowDown& sd : tr.slowdowns) slow_mm += sd.to_mm - sd.from_mm;
  const double loop = v_of.back().along_mm;
  EXPECT_NEAR(tr.even_speed_share, 1 - slow_mm / loop, 0.01);
  EXPECT_LT(tr.even_speed_share, 1.0);
}

TEST(PlanTrajectory, ReferenceFollowsTheArcNotTheChords) {
  // The programs move on chords; the reference (joint spline) follows the circle, so it strays
  // from each chord by the chord's sagitta c^2 / (8 R).
  const Trajectory tr =
      plan_trajectory(circle_path(), solepath::test::paper_robot(), Cell{}, TrajectoryOptions{});
  const double sagitta = chord() * chord() / (8 * kRadius);
  EXPECT_NEAR(tr.max_chord_deviation_mm, sagitta, 0.01 * sagitta);
  const std::size_t P0 = first_of(tr, Segment::process);
  for (int k = 0; k < kPoints; k += 13) {
    const double t = (tr.points[P0 + k].t + tr.points[P0 + k + 1].t) / 2;
    const Eigen::Vector3d p =
        forward_kinematics(solepath::test::paper_robot(), interpolate_joints(tr, t).q).translation();
    EXPECT_NEAR((p - kCentre).norm(), kRadius, 1e-4) << k;
    EXPECT_NEAR(p.z(), kCentre.z(), 1e-4) << k;
  }
}

TEST(PlanTrajectory, OptionsValidateNamesTheFields) {
  TrajectoryOptions both;
  both.sample_time_s = 0.1;
  std::string message = invalid_argument_of(both);
  EXPECT_NE(message.find("speed_mm_s = 40 and sample_time_s = 0.1"), std::string::npos) << message;
  TrajectoryOptions neither;
  neither.speed_mm_s = 0;
  message = invalid_argument_of(neither);
  EXPECT_NE(message.find("speed_mm_s = 0 and sample_time_s = 0"), std::string::npos) << message;
  TrajectoryOptions approach;
  approach.approach_speed_mm_s = 0;
  EXPECT_EQ(invalid_argument_of(approach).rfind("approach_speed_mm_s = 0", 0), 0u);
  TrajectoryOptions overlap;
  overlap.overlap_mm = -1;
  EXPECT_EQ(invalid_argument_of(overlap).rfind("overlap_mm = -1", 0), 0u);
  TrajectoryOptions ramp;
  ramp.ramp_accel_mm_s2 = 0;
  EXPECT_EQ(invalid_argument_of(ramp).rfind("ramp_accel_mm_s2 = 0", 0), 0u);
  EXPECT_EQ(invalid_argument_of(TrajectoryOptions{}), "no exception");

  // A run-up longer than the loop cannot be served.
  TrajectoryOptions gentle;
  gentle.ramp_accel_mm_s2 = 1;  // pi 40^2 / 4 = 1257 mm
  try {
    plan_trajectory(circle_path(), solepath::test::paper_robot(), Cell{}, gentle);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("raise trajectory.ramp_accel_mm_s2"), std::string::npos)
        << e.what();
  }
}

TEST(InterpolateJoints, QuinticThroughTheRowsWithContinuousAcceleration) {
  const Trajectory tr =
      plan_trajectory(circle_path(), solepath::test::paper_robot(), Cell{}, TrajectoryOptions{});
  const auto& p = tr.points;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const JointReference at = interpolate_joints(tr, p[k].t);
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(at.q[j], p[k].q[j], 1e-12) << "row " << k;
      EXPECT_NEAR(at.dq[j], p[k].dq[j], 1e-9) << "row " << k;
      EXPECT_NEAR(at.ddq[j], p[k].ddq[j], 1e-7) << "row " << k;
    }
  }
  // Velocity and acceleration are the derivatives of position (central differences).
  const double d = 1e-5;
  for (std::size_t k = 1; k + 1 < p.size(); k += 7) {
    const double t_mid = (p[k].t + p[k + 1].t) / 2;
    const JointReference mid = interpolate_joints(tr, t_mid);
    const JointReference plus = interpolate_joints(tr, t_mid + d),
                         minus = interpolate_joints(tr, t_mid - d);
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(mid.dq[j], (plus.q[j] - minus.q[j]) / (2 * d), 1e-7) << "row " << k;
      EXPECT_NEAR(mid.ddq[j], (plus.dq[j] - minus.dq[j]) / (2 * d), 1e-5) << "row " << k;
    }
  }
  // A hand-made trajectory that leaves dq and ddq zero stops at every row: between two rows the
  // minimum-jerk quintic 10 u^3 - 15 u^4 + 6 u^5.
  Trajectory rows;
  for (int k = 0; k < 3; ++k) {
    TrajectoryPoint point;
    point.t = 2.0 * k;
    point.q.fill(0.5 * k);
    rows.points.push_back(point);
  }
  for (double t : {0.3, 1.0, 2.0, 2.7}) {
    const double u = std::fmod(t, 2.0) / 2, base = 0.5 * std::floor(t / 2);
    const JointReference r = interpolate_joints(rows, t);
    EXPECT_NEAR(r.q[3], base + 0.5 * (10 * std::pow(u, 3) - 15 * std::pow(u, 4) + 6 * std::pow(u, 5)),
                1e-15)
        << t;
    EXPECT_NEAR(r.dq[3], 0.5 * (30 * u * u - 60 * std::pow(u, 3) + 30 * std::pow(u, 4)) / 2, 1e-14)
        << t;
  }
  // Clamped outside: at rest on the first and last rows.
  EXPECT_EQ(interpolate_joints(rows, -1.0).q[0], 0.0);
  EXPECT_EQ(interpolate_joints(rows, 9.0).q[0], 1.0);
  EXPECT_EQ(interpolate_joints(rows, 9.0).dq[0], 0.0);
}

}  // namespace
}  // namespace solepath::kinematics
