// Stage ik: one continuous branch inside the limits, the free spin about the tool axis, the
// search against exhaustive enumeration, the failures when there is no branch (IkFailureInfo's
// fields) and their message text.
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>

#include "solepath/kinematics/rotation.hpp"
#include "solepath/kinematics/stages.hpp"
#include "test_common.hpp"
#include "test_paths.hpp"
#include "test_robots.hpp"

namespace solepath::kinematics {
namespace {

namespace tol = solepath::test::tol;
using solepath::test::circle_poses;
using solepath::test::rotation_angle;
constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180;

// UR5e from Universal Robots' published DH table (mm), all joints +-360 deg.
Robot ur5e_robot() {
  Robot robot = solepath::test::make_robot("ur5e", {}, {}, {1, 1, 1, 1, 1, 1});
  robot.kinematic_class = KinematicClass::ur;
  robot.ur = {162.5, -425, -392.2, 133.3, 99.7, 99.6};
  robot.lower.fill(-2 * pi);
  robot.upper.fill(2 * pi);
  return robot;
}

// What solve_ik throws for poses no branch serves; fails the test when it throws nothing, or
// something other than IkFailure.
IkFailureInfo ik_failure_of(const std::vector<Eigen::Isometry3d>& poses, const Robot& robot,
                            const Cell& cell, const IkOptions& options, Spin spin = Spin::fixed) {
  try {
    solve_ik(poses, robot, cell, options, spin);
  } catch (const IkFailure& e) {
    EXPECT_EQ(e.what(), e.info().message());
    return e.info();
  }
  ADD_FAILURE() << "no IkFailure";
  return {};
}

std::vector<int> poses_of(const std::vector<PoseFailure>& failures) {
  std::vector<int> poses;
  for (const PoseFailure& f : failures) poses.push_back(f.pose);
  return poses;
}

double max_abs_step(const Joints& a, const Joints& b) {
  double worst = 0;
  for (int j = 0; j < 6; ++j) worst = std::max(worst, std::abs(a[j] - b[j]));
  return worst;
}

// Independent checks of a solved path: limits, steps, FK against the poses it reports, those
// poses against the targets (the same point and tool axis; only the spin about it may differ,
// and only when it is free), and the fields.
void check_path(const JointPath& path, const std::vector<Eigen::Isometry3d>& T_part_tcp,
                const Robot& robot, const Cell& cell, double max_step_deg,
                Spin spin = Spin::fixed, bool one_configuration = true) {
  const int n = int(T_part_tcp.size());
  ASSERT_EQ(int(path.q.size()), n);
  ASSERT_EQ(int(path.T_base_tcp.size()), n);
  ASSERT_EQ(int(path.spin.size()), n);
  EXPECT_EQ(path.reachable, n);
  EXPECT_EQ(path.unreachable, 0);
  EXPECT_GE(path.branch, 0);
  EXPECT_LT(path.branch, 8);
  EXPECT_EQ(path.branch_name, configuration_name(path.branch));
  double max_step = 0, min_wrist = 1e9, max_fk = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < 6; ++j) {
      EXPECT_GE(path.q[i][j], robot.lower[j]) << "pose " << i << " joint " << j + 1;
      EXPECT_LE(path.q[i][j], robot.upper[j]) << "pose " << i << " joint " << j + 1;
    }
    if (one_configuration || i == 0) {
      EXPECT_EQ(configuration_index(robot, path.q[i]), path.branch) << "pose " << i;
    }
    const Eigen::Isometry3d T_target = cell.T_base_part * T_part_tcp[i];
    const Eigen::Isometry3d& T_solved = path.T_base_tcp[i];
    EXPECT_LT((T_solved.translation() - T_target.translation()).norm(), tol::geometry_mm);
    const Eigen::Vector3d z_target = T_target.linear().col(2), z_solved = T_solved.linear().col(2);
    EXPECT_LT(std::atan2(z_target.cross(z_solved).norm(), z_target.dot(z_solved)), tol::fk_ik_rad)
        << "pose " << i << ": the tool axis must stay";
    // The reported spin turns the target into the solved pose.
    const Eigen::Matrix3d R_spun =
        T_target.linear() * Eigen::AngleAxisd(path.spin[i], Eigen::Vector3d::UnitZ());
    EXPECT_LT(rotation_angle(R_spun, T_solved.linear()), tol::fk_ik_rad) << "pose " << i;
    if (spin == Spin::fixed) {
      EXPECT_EQ(path.spin[i], 0.0);
    }

    const Eigen::Isometry3d T_fk = forward_kinematics(robot, path.q[i]) * cell.T_flange_tcp;
    EXPECT_LT((T_fk.translation() - T_solved.translation()).norm(), tol::fk_ik_mm) << "pose " << i;
    EXPECT_LT(rotation_angle(T_fk.linear(), T_solved.linear()), tol::fk_ik_rad) << "pose " << i;
    max_fk = std::max(max_fk, (T_fk.translation() - T_solved.translation()).norm());
    const double q5 = std::abs(wrap_angle(path.q[i][4] * robot.signs[4] - robot.offsets[4]));
    min_wrist = std::min(min_wrist, q5 / deg);
    if (i > 0) max_step = std::max(max_step, max_abs_step(path.q[i], path.q[i - 1]));
  }
  // The closing step, back to pose 0 with each joint turned by the reported whole turns.
  Joints closing = path.q[0];
  for (int j = 0; j < 6; ++j) closing[j] += 2 * pi * path.closing_turns[j];
  max_step = std::max(max_step, max_abs_step(closing, path.q[n - 1]));
  EXPECT_LE(max_step, max_step_deg * deg);
  EXPECT_NEAR(path.max_joint_step_deg, max_step / deg, 1e-9);
  EXPECT_NEAR(path.min_wrist_angle_deg, min_wrist, 1e-9);
  EXPECT_NEAR(path.max_fk_error_mm, max_fk, 1e-12);
  EXPECT_LT(path.max_fk_error_mm, tol::fk_ik_mm);
  EXPECT_GT(path.min_clearance, 0.0);
  EXPECT_LE(path.min_clearance, 1.0);
}

TEST(SolveIk, CircleOfVerticalToolPosesInFrontOfThePaperRobot) {
  const Robot robot = solepath::test::paper_robot();
  const auto poses = circle_poses({400, 0, 100}, 60, 146, false);
  const JointPath path = solve_ik(poses, robot, Cell{}, IkOptions{});
  check_path(path, poses, robot, Cell{}, 10);
  EXPECT_LT(path.max_joint_step_deg, 10.0);
  // In front, elbow up, and of the two turns of J6 (range +-350 deg) the one nearer the middle
  // (the tool points down with x fixed, so J6 stays near +-180 deg, the other turn near -+180).
  EXPECT_EQ(path.branch_name.substr(0, 9), "front/up/");
  for (const Joints& q : path.q) EXPECT_LE(std::abs(q[5]), 200 * deg);
  for (int turns : path.closing_turns) EXPECT_EQ(turns, 0);
}

TEST(SolveIk, ToolFollowingTheTangentTurnsJ6ByAWholeTurnAndStillCloses) {
  const Robot robot = solepath::test::paper_robot();
  const auto poses = circle_poses({400, 0, 100}, 60, 146, true);
  const JointPath path = solve_ik(poses, robot, Cell{}, IkOptions{});
  check_path(path, poses, robot, Cell{}, 10);
  // Round the loop the tool turns once about its (vertical) axis, and J6 with it.
  EXPECT_GT(std::abs(path.q.back()[5] - path.q.front()[5]), 1.5 * pi);
  EXPECT_EQ(std::abs(path.closing_turns[5]), 1);
}

TEST(SolveIk, FreeSpinOnTheTangentPosesDoesNotWindJ6) {
  // The same poses with the spin left free: the search keeps the tool's spin in space instead, so
  // every joint comes back to where it started.
  const Robot robot = solepath::test::paper_robot();
  const auto poses = circle_poses({400, 0, 100}, 60, 146, true);
  const JointPath path = solve_ik(poses, robot, Cell{}, IkOptions{}, Spin::free);
  check_path(path, poses, robot, Cell{}, 10, Spin::free);
  for (int turns : path.closing_turns) EXPECT_EQ(turns, 0);
  EXPECT_LT(std::abs(path.q.back()[5] - path.q.front()[5]), 10 * deg);
  // Against the tangent, the chosen spin goes once round the other way.
  double winding = 0;
  for (std::size_t i = 0; i < path.spin.size(); ++i) {
    const double next = path.spin[(i + 1) % path.spin.size()];
    winding += std::remainder(next - path.spin[i], 2 * pi);
  }
  EXPECT_NEAR(std::abs(winding), 2 * pi, 1e-6);
}

TEST(SolveIk, FreeSpinFramesHaveNoJumps) {
  // Smoothness of the chosen frames: neighbouring poses differ by no more than the turn of the
  // input tool axis (zero here: all vertical) plus what the tangent's turn per step allows
  // (2 pi / 146 = 2.5 deg), far from a spin sample's 10 deg.
  const Robot robot = solepath::test::paper_robot();
  const int n = 146;
  const auto poses = circle_poses({400, 0, 100}, 60, n, true);
  const JointPath path = solve_ik(poses, robot, Cell{}, IkOptions{}, Spin::free);
  double worst = 0;
  for (int i = 0; i < n; ++i) {
    worst = std::max(worst, rotation_angle(path.T_base_tcp[i].linear(),
                                           path.T_base_tcp[(i + 1) % n].linear()));
  }
  EXPECT_LT(worst, 2 * pi / n);
  RecordProperty("max_frame_step_deg", std::to_string(worst / deg));
}

/// A circle's poses with the tool leaned forward along the travel by `lead_deg`, as
/// frames.lead_deg does (about the tool y axis): the tool axis then sweeps a cone round the loop,
/// and the spin kept by parallel transport comes back turned by the cone's solid angle,
/// 2 pi (1 - cos lead) (33.7 deg at 25 deg). At 200 mm up and 300 mm out the paper robot's wrist
/// stays 24 deg from its singularity all round (lower or further out, it passes within a few
/// degrees of it, and joints 4 and 6 step 10 deg and more whatever the spin).
std::vector<Eigen::Isometry3d> leaning_circle(double lead_deg) {
  auto poses = circle_poses({300, 0, 200}, 60, 146, true);
  for (Eigen::Isometry3d& T : poses) {
    T.linear() = T.linear() * Eigen::AngleAxisd(-lead_deg * deg, Eigen::Vector3d::UnitY());
  }
  return poses;
}

TEST(SolveIk, FreeSpinClosesTheLoopWhenTheToolLeansAlongTheTravel) {
  // The paper case with frames.lead_deg = 25 (IkClosure.*): transport round the cone that the
  // leaning tool axis sweeps comes back turned, so a search that did not spread that turn over
  // the loop (make_grid) would end joint 6 34.8 deg from where it started and fail to close.
  const Robot robot = solepath::test::paper_robot();
  const auto poses = leaning_circle(25);
  const JointPath path = solve_ik(poses, robot, Cell{}, IkOptions{}, Spin::free);
  check_path(path, poses, robot, Cell{}, 10, Spin::free);
  for (int turns : path.closing_turns) EXPECT_EQ(turns, 0);
  // The closing step is no larger than the path's own steps allow (check_path: <= 10 deg); on
  // this smooth loop it is a few degrees.
  EXPECT_LT(max_abs_step(path.q.back(), path.q.front()), 5 * deg);
  RecordProperty("max_joint_step_deg", std::to_string(path.max_joint_step_deg));
}

TEST(SolveIk, FreeSpinSpreadsTheSpinsTurnRoundALoopWhereNoSpinSampleChangeFits) {
  // With max_step_deg = 5 a change of spin sample (10 deg at 36 samples) moves joint 6 too far,
  // so the search keeps one sample all the way: that sample has to close the loop itself,
  // although parallel transport comes back 33.7 deg turned (the boot's case on the KR 6 R700).
  const Robot robot = solepath::test::paper_robot();
  const auto poses = leaning_circle(25);
  IkOptions options;
  options.max_step_deg = 5;
  const JointPath path = solve_ik(poses, robot, Cell{}, options, Spin::free);
  check_path(path, poses, robot, Cell{}, 5, Spin::free);
  for (int turns : path.closing_turns) EXPECT_EQ(turns, 0);
  RecordProperty("max_joint_step_deg", std::to_string(path.max_joint_step_deg));
}

TEST(SolveIk, SearchFindsTheCheapestPathOfExhaustiveEnumeration) {
  // Six poses, tool down, eight spin samples, every joint range under a turn (so the search's
  // labels are exact) and no clearance term: the search's cost must equal the minimum over every
  // spin sequence that moves at most one sample per step (round the loop), on its configuration.
  Robot robot = solepath::test::paper_robot();
  robot.lower[3] = robot.lower[5] = -175 * deg;
  robot.upper[3] = robot.upper[5] = 175 * deg;
  auto poses = circle_poses({400, 0, 100}, 40, 6, true);
  const int N = 8, n = int(poses.size());
  IkOptions options;
  options.spin_samples = N;
  // The search allows 6 x 15 = 90 deg between poses; larger steps of its route are checked
  // at intermediate poses, which the cost below leaves out (it is the search's, over the poses).
  options.max_step_deg = 15;
  options.rate_weight = 0;
  options.clearance_weight = 0;
  options.smooth_spin = false;
  options.wrist_margin_deg = 0;
  const JointPath path = solve_ik(poses, robot, Cell{}, options, Spin::free);
  auto step_cost = [](const Joints& a, const Joints& b) {
    double c = 0;
    for (int j = 0; j < 6; ++j) c += (a[j] - b[j]) * (a[j] - b[j]);
    return c;
  };
  std::vector<Joints> at_poses;
  const std::vector<int> inputs = input_poses_of(path);
  for (std::size_t r = 0; r < path.q.size(); ++r) {
    if (inputs[r] >= 0) at_poses.push_back(path.q[r]);
  }
  ASSERT_EQ(int(at_poses.size()), n);
  double found = 0;
  for (int i = 0; i < n; ++i) found += step_cost(at_poses[(i + 1) % n], at_poses[i]);

  // Candidate joints of configuration `branch` per pose and spin: all tool axes are vertical, so
  // the search's reference frame is pose 0's, carried unchanged.
  const Eigen::Matrix3d R0 = poses[0].linear();
  std::vector<std::vector<std::optional<Joints>>> table(n, std::vector<std::optional<Joints>>(N));
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < N; ++k) {
      Eigen::Isometry3d T = poses[i];
      T.linear() = R0 * Eigen::AngleAxisd(2 * pi * k / N, Eigen::Vector3d::UnitZ());
      const Joints q = inverse_kinematics(robot, T)[path.branch];
      bool inside = std::isfinite(q[0]);
      for (int j = 0; j < 6 && inside; ++j) {
        inside = q[j] >= robot.lower[j] && q[j] <= robot.upper[j];
      }
      if (inside) table[i][k] = q;
    }
  }
  double best = INFINITY;
  std::vector<int> ks(n);
  std::function<void(int, double)> walk = [&](int i, double cost) {
    if (i == n) {
      const Joints& last = *table[n - 1][ks[n - 1]];
      const Joints& start = *table[0][ks[0]];
      // The closing step is judged by the joints alone, as the search does.
      if (max_abs_step(start, last) > 6 * options.max_step_deg * deg) return;
      best = std::min(best, cost + step_cost(start, last));
      return;
    }
    for (int k = 0; k < N; ++k) {
      if (!table[i][k]) continue;
      if (i > 0) {
        const int dk = (k - ks[i - 1] + N) % N;
        if (dk != 0 && dk != 1 && dk != N - 1) continue;
        if (max_abs_step(*table[i][k], *table[i - 1][ks[i - 1]]) > 6 * options.max_step_deg * deg) {
          continue;
        }
      }
      ks[i] = k;
      walk(i + 1, i > 0 ? cost + step_cost(*table[i][k], *table[i - 1][ks[i - 1]]) : 0);
    }
  };
  walk(0, 0);
  ASSERT_TRUE(std::isfinite(best));
  EXPECT_NEAR(found, best, 1e-9);
}

TEST(SolveIk, PartPoseAndToolOffsetAreApplied) {
  const Robot robot = solepath::test::paper_robot();
  Cell cell;
  cell.T_base_part.translation() = Eigen::Vector3d(380, 20, -40);
  cell.T_base_part.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  cell.T_flange_tcp.translation() = Eigen::Vector3d(0, 10, 60);
  const auto poses = circle_poses({0, 0, 0}, 50, 100, false);
  // This loop passes through the wrist singularity: allowed without a margin only, and then the
  // branch goes from no flip to flip (or back) with joints 4 and 6 continuous.
  IkOptions options;
  options.wrist_margin_deg = 0;
  const JointPath path = solve_ik(poses, robot, cell, options);
  check_path(path, poses, robot, cell, 10, Spin::fixed, false);
  EXPECT_LT(path.min_wrist_angle_deg, 5.0);
  const IkFailureInfo failure = ik_failure_of(poses, robot, cell, IkOptions{});
  ASSERT_FALSE(failure.unreachable.empty());
  for (const PoseFailure& f : failure.unreachable) {
    EXPECT_EQ(f.reason, IkFailureReason::wrist_singularity) << "pose " << f.pose;
    EXPECT_LT(f.wrist_rad, 5 * deg) << "pose " << f.pose;
  }
  EXPECT_DOUBLE_EQ(failure.wrist_margin_rad, 5 * deg);
}

TEST(SolveIk, OutOfReachPoseThrowsNamingItsIndex) {
  const Robot robot = solepath::test::paper_robot();
  auto poses = circle_poses({400, 0, 100}, 60, 146, false);
  poses[37].translation() = Eigen::Vector3d(2000, 0, 0);
  const IkFailureInfo one = ik_failure_of(poses, robot, Cell{}, IkOptions{});
  ASSERT_EQ(one.unreachable.size(), 1u);
  EXPECT_EQ(one.headline().reason, IkFailureReason::out_of_reach);
  EXPECT_EQ(one.headline().pose, 37);
  EXPECT_EQ(one.pose_count, 146);

  poses = circle_poses({400, 0, 100}, 60, 146, false);
  for (int i : {0, 1, 2, 90}) poses[i].translation() = Eigen::Vector3d(0, 0, 3000);
  const IkFailureInfo several = ik_failure_of(poses, robot, Cell{}, IkOptions{}, Spin::free);
  EXPECT_EQ(poses_of(several.unreachable), (std::vector<int>{0, 1, 2, 90}));
  for (const PoseFailure& f : several.unreachable) {
    EXPECT_EQ(f.reason, IkFailureReason::out_of_reach) << "pose " << f.pose;
  }
}

TEST(SolveIk, CallersCatchingRuntimeErrorGetTheWholeMessage) {
  // Callers that catch std::runtime_error (the pipeline, placement) get the whole message.
  const Robot robot = solepath::test::paper_robot();
  auto poses = circle_poses({400, 0, 100}, 60, 146, false);
  for (int i : {0, 1, 2, 90}) poses[i].translation() = Eigen::Vector3d(0, 0, 3000);
  try {
    solve_ik(poses, robot, Cell{}, IkOptions{}, Spin::free);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "4 of 146 poses cannot be reached: poses 0..2, 90: out of reach (pose 0: "
                           "no inverse kinematics solution)");
  }
}

TEST(SolveIk, JointLimitsAndStepsAreReported) {
  Robot narrow = solepath::test::paper_robot();
  narrow.lower[0] = -10 * deg;
  narrow.upper[0] = 10 * deg;
  // At 45 deg azimuth, axis 1 needs 45 deg (front) or -135 deg (back).
  const auto poses = circle_poses({300, 300, 100}, 40, 50, false);
  const IkFailureInfo limits = ik_failure_of(poses, narrow, Cell{}, IkOptions{});
  ASSERT_EQ(limits.unreachable.size(), 50u);
  for (const PoseFailure& f : limits.unreachable) {
    EXPECT_EQ(f.reason, IkFailureReason::joint_limits) << "pose " << f.pose;
    EXPECT_EQ(f.joint, 0) << "pose " << f.pose;
    EXPECT_DOUBLE_EQ(f.lower_rad, -10 * deg);
    EXPECT_DOUBLE_EQ(f.upper_rad, 10 * deg);
  }
  const PoseFailure& first = limits.headline();
  EXPECT_EQ(first.pose, 0);
  EXPECT_EQ(configuration_name(first.configuration), "front/up/noflip");
  EXPECT_NEAR(first.joint_rad / deg, 41.4237, 1e-4);

  IkOptions tiny;
  tiny.max_step_deg = 0.01;
  const IkFailureInfo step = ik_failure_of(circle_poses({400, 0, 100}, 60, 146, false),
                                           solepath::test::paper_robot(), Cell{}, tiny);
  EXPECT_TRUE(step.unreachable.empty());
  EXPECT_EQ(step.branch_end.reason, IkFailureReason::step_too_large);
  EXPECT_EQ(step.branch_end.pose, 1);
  EXPECT_GT(step.branch_end.step_rad, 0.01 * deg);
  EXPECT_EQ(step.max_step_deg, 0.01);
}

TEST(SolveIk, AWideJointsSweepStopsTheBranchWhereItLeavesTheRange) {
  // The tool follows the tangent round an open loop, so joint 6 turns a whole turn with it. Cut
  // to +-185 deg its range is still a turn or more (wide: any start turn), but the sweep from
  // the angle it starts at reaches a limit about three quarters of the way round.
  Robot robot = solepath::test::paper_robot();
  robot.lower[5] = -185 * deg;
  robot.upper[5] = 185 * deg;
  IkOptions open;
  open.closed = false;
  const IkFailureInfo failure =
      ik_failure_of(circle_poses({400, 0, 100}, 60, 200, true), robot, Cell{}, open);
  EXPECT_TRUE(failure.unreachable.empty());
  EXPECT_EQ(failure.branch_end.reason, IkFailureReason::joint_range);
  EXPECT_EQ(failure.branch_end.joint, 5);
  EXPECT_EQ(failure.branch_end.pose, 149);
  EXPECT_EQ(configuration_name(failure.branch_end.configuration), "front/up/noflip");
}

TEST(SolveIk, ClosingTheLoopIsCheckedWhenClosed) {
  // The tool turns a whole turn round the loop; give J6 just the range the open path sweeps, so
  // the closing step (one more interval, back to pose 0 a turn later) leaves it.
  Robot robot = solepath::test::paper_robot();
  const auto poses = circle_poses({400, 0, 100}, 60, 146, true);
  const JointPath wide = solve_ik(poses, robot, Cell{}, IkOptions{});
  double low = 1e9, high = -1e9;
  for (const Joints& q : wide.q) {
    low = std::min(low, q[5]);
    high = std::max(high, q[5]);
  }
  robot.lower[5] = low - 0.5 * deg;
  robot.upper[5] = high + 0.5 * deg;
  IkOptions open;
  open.closed = false;
  const JointPath path = solve_ik(poses, robot, Cell{}, open);
  EXPECT_EQ(int(path.q.size()), 146);
  const IkFailureInfo failure = ik_failure_of(poses, robot, Cell{}, IkOptions{});
  EXPECT_TRUE(failure.unreachable.empty());
  EXPECT_EQ(failure.branch_end.reason, IkFailureReason::closing_step);
  EXPECT_EQ(failure.branch_end.pose, 145);
  EXPECT_EQ(failure.branch_end.joint, 5);
  EXPECT_GT(failure.branch_end.step_rad, 10 * deg);
}

TEST(IkFailureMessage, GroupsUnreachablePosesByReasonWithTheFirstPosesDetails) {
  IkFailureInfo info;
  info.pose_count = 30;
  info.max_step_deg = 10;
  info.wrist_margin_rad = 5 * deg;
  PoseFailure limits;
  limits.reason = IkFailureReason::joint_limits;
  limits.configuration = 2;
  limits.joint = 3;
  limits.joint_rad = 100 * deg;
  limits.lower_rad = -90 * deg;
  limits.upper_rad = 90 * deg;
  PoseFailure reach;
  reach.reason = IkFailureReason::out_of_reach;
  for (int pose : {3, 4, 5, 6, 8, 10, 12, 14, 16, 18, 20}) {
    PoseFailure f = pose == 3 || pose == 5 || pose == 6 ? limits : reach;
    f.pose = pose;
    if (pose == 5) f.joint_rad = 120 * deg;  // only the group's first pose is detailed
    info.unreachable.push_back(f);
  }
  EXPECT_EQ(info.message(),
            "11 of 30 poses cannot be reached: poses 3, 5..6: joint limits (pose 3: closest: "
            "front/down/noflip with joint 4 at 100 deg, range -90..90 deg); poses 4, 8, 10, 12, "
            "14, 16, ...: out of reach (pose 4: no inverse kinematics solution)");

  info.unreachable.resize(1);
  info.unreachable[0].reason = IkFailureReason::wrist_singularity;
  info.unreachable[0].wrist_rad = 2.5 * deg;
  EXPECT_EQ(info.message(),
            "pose 3 (of 30) cannot be reached: wrist singularity (the best solution inside the "
            "limits has its wrist 2.5 deg from it, wrist_margin_deg = 5)");
}

TEST(IkFailureMessage, NamesWhereTheFurthestBranchStopped) {
  IkFailureInfo info;
  info.pose_count = 117;
  info.max_step_deg = 7.5;
  info.search_step_deg = 45;
  auto message_of = [&](const PoseFailure& branch_end) {
    info.branch_end = branch_end;
    return info.message();
  };
  using enum IkFailureReason;
  EXPECT_EQ(message_of({.reason = no_solution_on_branch, .pose = 28, .configuration = 1}),
            "pose 28 (of 117) is not reached on any continuous branch: no solution of this "
            "configuration inside the limits and the wrist margin (the branch that got furthest "
            "is front/up/flip)");
  EXPECT_EQ(message_of({.reason = step_too_large, .pose = 28, .joint = 5, .configuration = 1,
                        .step_rad = 12.5 * deg}),
            "pose 28 (of 117) is not reached on any continuous branch: step: every continuation "
            "inside the limits moves joint 6 by 12.5 deg or more, more than the search allows "
            "(45 deg, 6 x max_step_deg = 7.5) (the branch that got furthest is front/up/flip)");
  EXPECT_EQ(message_of({.reason = closing_step, .pose = 116, .joint = 5, .step_rad = 90 * deg}),
            "closing the loop from pose 116 back to pose 0 fails on every continuous branch: the "
            "smallest closing step moves joint 6 by 90 deg (the search allows 45 deg, 6 x "
            "max_step_deg = 7.5) or leaves its range");
  EXPECT_EQ(message_of({.reason = discontinuous, .pose = 40, .configuration = 1}),
            "the move into pose 40 (of 117) jumps on every continuous branch tried: halving the "
            "step does not shrink the joints' change (a branch change, or the wrist singularity "
            "on the way)");
}

TEST(SolveIk, UrArmFollowsALoopWithEveryJointWide) {
  // UR joints have +-360 deg each: every joint may start on either turn, and the search must
  // still return joints inside the limits with a closed loop.
  const Robot robot = ur5e_robot();
  const auto poses = circle_poses({450, 150, 100}, 60, 120, true);
  for (Spin spin : {Spin::fixed, Spin::free}) {
    const JointPath path = solve_ik(poses, robot, Cell{}, IkOptions{}, spin);
    check_path(path, poses, robot, Cell{}, 10, spin);
    if (spin == Spin::free) {
      for (int turns : path.closing_turns) EXPECT_EQ(turns, 0);
    }
  }
}

TEST(SolveIk, OptionsValidateNamesTheField) {
  auto message = [](const IkOptions& options) {
    try {
      options.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  IkOptions options;
  options.max_step_deg = -1;
  EXPECT_EQ(message(options).rfind("max_step_deg = -1", 0), 0u) << message(options);
  options = {};
  options.spin_samples = 0;
  EXPECT_EQ(message(options).rfind("spin_samples = 0", 0), 0u) << message(options);
  options = {};
  options.wrist_margin_deg = -2;
  EXPECT_EQ(message(options).rfind("wrist_margin_deg = -2", 0), 0u) << message(options);
  options = {};
  options.clearance_weight = std::nan("");
  EXPECT_EQ(message(options).rfind("clearance_weight = nan", 0), 0u) << message(options);
  EXPECT_THROW(solve_ik({}, solepath::test::paper_robot(), Cell{}, IkOptions{}),
               std::runtime_error);
}

}  // namespace
}  // namespace solepath::kinematics
