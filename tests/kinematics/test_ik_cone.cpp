// Stage ik with axis choices (frames.tolerance_deg) and the motion between poses checked at
// intermediate poses: the axis stays nominal where nothing asks it to lean, leans within the cone
// where the nominal axes turn faster than the step bound allows, and a fast but continuous wrist
// turn is served by intermediate poses that lie on the controller's linear move.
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
using solepath::test::circle_poses;
using solepath::test::rotation_angle;
constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180;

double axis_angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::Vector3d za = a.col(2), zb = b.col(2);
  return std::atan2(za.cross(zb).norm(), za.dot(zb));
}

// The cone as the test builds it, independently of frames: the nominal axis and two rings of
// six leans (half and the whole tolerance) about axes square to the pose's tool z.
std::vector<std::vector<AxisChoice>> cone_choices(const std::vector<Eigen::Isometry3d>& poses,
                                                  double tolerance_deg) {
  std::vector<std::vector<AxisChoice>> all;
  for (const Eigen::Isometry3d& T : poses) {
    std::vector<AxisChoice> cone{AxisChoice{}};
    const Eigen::Vector3d x = T.linear().col(0), y = T.linear().col(1);
    for (double fraction : {0.5, 1.0}) {
      for (int k = 0; k < 6; ++k) {
        const double t = 2 * pi * k / 6;
        const double lean = fraction * tolerance_deg * deg;
        cone.push_back({Eigen::AngleAxisd(lean, std::cos(t) * x + std::sin(t) * y).toRotationMatrix(),
                        lean});
      }
    }
    all.push_back(cone);
  }
  return all;
}

// Every pose: FK within 1e-6 mm of the pose reported, joints inside the limits; every step
// between checked poses (closing included) at most max_step_deg; the rim points' positions
// where they were asked for.
void check_checked_motion(const JointPath& path, const std::vector<Eigen::Isometry3d>& asked,
                          const Robot& robot, double max_step_deg) {
  const std::vector<int> inputs = input_poses_of(path);
  ASSERT_EQ(inputs.size(), path.q.size());
  ASSERT_EQ(path.T_base_tcp.size(), path.q.size());
  int rim = 0;
  for (std::size_t r = 0; r < path.q.size(); ++r) {
    const Eigen::Isometry3d T_fk = forward_kinematics(robot, path.q[r]);
    EXPECT_LT((T_fk.translation() - path.T_base_tcp[r].translation()).norm(), tol::fk_ik_mm);
    EXPECT_LT(rotation_angle(T_fk.linear(), path.T_base_tcp[r].linear()), tol::fk_ik_rad);
    for (int j = 0; j < 6; ++j) {
      EXPECT_GE(path.q[r][j], robot.lower[j]);
      EXPECT_LE(path.q[r][j], robot.upper[j]);
    }
    if (inputs[r] >= 0) {
      EXPECT_EQ(inputs[r], rim++);
      EXPECT_LT((path.T_base_tcp[r].translation() - asked[inputs[r]].translation()).norm(),
                tol::geometry_mm);
    }
    const std::size_t next = (r + 1) % path.q.size();
    for (int j = 0; j < 6; ++j) {
      const double to = path.q[next][j] + (next == 0 ? 2 * pi * path.closing_turns[j] : 0.0);
      EXPECT_LE(std::abs(to - path.q[r][j]), max_step_deg * deg + 1e-12)
          << "rows " << r << " to " << next << ", joint " << j + 1;
    }
  }
  EXPECT_EQ(rim, int(asked.size()));
  EXPECT_EQ(path.reachable, int(asked.size()));
}

TEST(IkCone, OnASmoothLoopTheAxisStaysNominalAndTheJointsAreThoseWithoutAChoice) {
  const Robot robot = solepath::test::paper_robot();
  const auto poses = circle_poses({400, 0, 100}, 60, 146, false);
  const JointPath plain = solve_ik(poses, robot, Cell{}, IkOptions{}, Spin::free);
  const JointPath coned =
      solve_ik(poses, robot, Cell{}, IkOptions{}, Spin::free, cone_choices(poses, 15));
  ASSERT_EQ(coned.q.size(), plain.q.size());
  EXPECT_EQ(coned.added_poses, 0);
  EXPECT_EQ(coned.max_lean_deg, 0.0);
  EXPECT_EQ(coned.p95_lean_deg, 0.0);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(coned.axis_choice[i], 0) << "pose " << i;
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(coned.q[i][j], plain.q[i][j], tol::joint_rad);
  }
}

// Loops at 260 mm in front of the paper robot and 100 mm below its base, where the vertical tool
// keeps the wrist about 50 deg from its singularity (nearer the base's height the small arm has
// it within 15 deg, where any tilt turns joints 4 and 6 by tens of degrees).
// A loop whose nominal tool axis swings +-20 deg about the travel direction from one pose to the
// next (a tread's lugs under a 4 mm spacing): the nominal axes need wrist steps of about 40 deg.
std::vector<Eigen::Isometry3d> zigzag_poses(int n, double swing_deg) {
  std::vector<Eigen::Isometry3d> poses = circle_poses({260, 0, -100}, 40, n, true);
  for (int i = 0; i < n; ++i) {
    const double side = (i % 2 == 0 ? 1 : -1) * swing_deg * deg;
    poses[i].linear() = poses[i].linear() * Eigen::AngleAxisd(side, Eigen::Vector3d::UnitX());
  }
  return poses;
}

TEST(IkCone, NormalsSwingingFasterThanTheStepBoundAreServedByLeansWithinTheCone) {
  const Robot robot = solepath::test::paper_robot();
  const auto poses = zigzag_poses(80, 20);
  IkOptions options;
  options.max_step_deg = 10;
  const JointPath path =
      solve_ik(poses, robot, Cell{}, options, Spin::free, cone_choices(poses, 15));
  check_checked_motion(path, poses, robot, 10);
  // Within the cone at every rim point, by the angle between the solved and the asked axes.
  const std::vector<int> inputs = input_poses_of(path);
  double largest = 0;
  for (std::size_t r = 0; r < path.q.size(); ++r) {
    if (inputs[r] < 0) continue;
    const double lean = axis_angle(path.T_base_tcp[r].linear(), poses[inputs[r]].linear());
    EXPECT_LE(lean, 15 * deg + 1e-9) << "pose " << inputs[r];
    EXPECT_NEAR(lean, path.lean[r], 1e-9);
    largest = std::max(largest, lean);
  }
  EXPECT_NEAR(path.max_lean_deg, largest / deg, 1e-6);
  // Leaning toward the loop's mean axis is what serves it: the swing of +-20 deg is cut to
  // +-5 deg by the 15 deg ring, so the axis leans at nearly every point.
  EXPECT_GT(path.p95_lean_deg, 7.0);
}

TEST(IkCone, AFastWristTurnIsCheckedAtIntermediatePosesOnTheLinearMove) {
  // Tool axis vertical, then tilted 20 deg inward over a third of the loop: two 20 deg turns of
  // the axis between neighbouring poses, a legitimate fast wrist motion.
  const Robot robot = solepath::test::paper_robot();
  const int n = 60;
  auto poses = circle_poses({260, 0, -100}, 40, n, true);
  for (int i = 20; i < 40; ++i) {
    poses[i].linear() = poses[i].linear() * Eigen::AngleAxisd(-20 * deg, Eigen::Vector3d::UnitX());
  }
  IkOptions options;
  options.max_step_deg = 5;
  const JointPath path = solve_ik(poses, robot, Cell{}, options, Spin::fixed);
  check_checked_motion(path, poses, robot, 5);
  EXPECT_GT(path.added_poses, 0);
  EXPECT_LE(path.max_joint_step_deg, 5 + 1e-9);
  // Each intermediate pose lies on the move between its rim points: position on the chord and
  // rotation the slerp of the two frames, at the fraction its position gives.
  const std::vector<int> inputs = input_poses_of(path);
  for (std::size_t r = 0; r < path.q.size(); ++r) {
    if (inputs[r] >= 0) continue;
    std::size_t a = r, b = r;
    while (inputs[a] < 0) --a;
    while (b < path.q.size() && inputs[b] < 0) ++b;
    const Eigen::Isometry3d& Ta = path.T_base_tcp[a];
    const Eigen::Isometry3d& Tb = path.T_base_tcp[b % path.q.size()];
    const Eigen::Vector3d chord = Tb.translation() - Ta.translation();
    const double t = (path.T_base_tcp[r].translation() - Ta.translation()).dot(chord) /
                     chord.squaredNorm();
    EXPECT_LT((Ta.translation() + t * chord - path.T_base_tcp[r].translation()).norm(), 1e-9);
    const Eigen::Matrix3d R =
        Eigen::Quaterniond(Ta.linear()).slerp(t, Eigen::Quaterniond(Tb.linear())).toRotationMatrix();
    EXPECT_LT(rotation_angle(R, path.T_base_tcp[r].linear()), 1e-9) << "row " << r;
  }
}

TEST(IkCone, APoseWithChoicesElsewhereButNoneOfItsOwnFailsNamingTheGunBody) {
  const Robot robot = solepath::test::paper_robot();
  const auto poses = circle_poses({400, 0, 100}, 60, 30, false);
  auto choices = cone_choices(poses, 15);
  choices[7].clear();
  try {
    solve_ik(poses, robot, Cell{}, IkOptions{}, Spin::free, choices);
    ADD_FAILURE() << "no IkFailure";
  } catch (const IkFailure& e) {
    ASSERT_EQ(e.info().unreachable.size(), 1u);
    EXPECT_EQ(e.info().unreachable[0].reason, IkFailureReason::no_axis);
    EXPECT_EQ(e.info().unreachable[0].pose, 7);
    EXPECT_NE(std::string(e.what()).find("gun body"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace solepath::kinematics
