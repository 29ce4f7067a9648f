// The safety gate before export: each check against a trajectory built so the
// answer is known - joints chosen and their poses from FK, or poses chosen and their joints from
// IK - and the tool body against planes where the contact angle or distance follows by hand.
// Then the paper sample through the real stages, which must pass with the default options.
#include "solepath/geometry/ray_caster.hpp"
#include "solepath/geometry/sample_sole.hpp"
#include "solepath/geometry/stages.hpp"
#include "solepath/io/programs.hpp"
#include "solepath/io/robot_file.hpp"
#include "solepath/kinematics/rotation.hpp"
#include "test_common.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

namespace solepath::io {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;
namespace tol = solepath::test::tol;

// The seed paper's arm, typed in from kinematics/robots/paper2014.yaml (not read from the
// presets, so a change there does not move these answers).
kinematics::Robot paper_arm() {
  kinematics::Robot robot;
  robot.name = "paper2014";
  robot.opw = {150, -60, 0, 300, 260, 260, 195};
  robot.offsets = {0, 0, -90 * kDeg, 0, 0, 0};
  robot.signs = {1, 1, 1, 1, 1, 1};
  const std::array<double, 6> lower = {-170, -120, -150, -185, -120, -350};
  for (std::size_t j = 0; j < 6; ++j) {
    robot.lower[j] = lower[j] * kDeg;
    robot.upper[j] = -lower[j] * kDeg;
  }
  robot.max_speed.fill(4);
  robot.max_accel.fill(20);
  return robot;
}

kinematics::Joints deg(std::array<double, 6> d) {
  kinematics::Joints q{};
  for (std::size_t j = 0; j < 6; ++j) q[j] = d[j] * kDeg;
  return q;
}

kinematics::Segment segment_of(std::size_t i, std::size_t n) {
  if (i == 0) return kinematics::Segment::approach;
  if (i + 1 == n) return kinematics::Segment::retract;
  return kinematics::Segment::process;
}

/// Rows at the given joints; each pose is the joints' FK, so reach holds by construction.
kinematics::Trajectory from_joints(const kinematics::Robot& robot, const kinematics::Cell& cell,
                                   const std::vector<kinematics::Joints>& q) {
  kinematics::Trajectory t;
  for (std::size_t i = 0; i < q.size(); ++i) {
    kinematics::TrajectoryPoint p;
    p.segment = segment_of(i, q.size());
    p.t = 0.1 * static_cast<double>(i);
    p.q = q[i];
    p.T_base_tcp = kinematics::forward_kinematics(robot, q[i]) * cell.T_flange_tcp;
    t.points.push_back(p);
  }
  return t;
}

/// Rows at the given poses (part frame); joints from IK on configuration 0 (front/up/noflip),
/// each joint the turn nearest the previous row's.
kinematics::Trajectory from_poses(const kinematics::Robot& robot, const kinematics::Cell& cell,
                                  const std::vector<Eigen::Isometry3d>& T_part_tcp) {
  kinematics::Trajectory t;
  kinematics::Joints previous{};
  for (std::size_t i = 0; i < T_part_tcp.size(); ++i) {
    kinematics::TrajectoryPoint p;
    p.segment = segment_of(i, T_part_tcp.size());
    p.t = 0.1 * static_cast<double>(i);
    p.T_base_tcp = cell.T_base_part * T_part_tcp[i];
    const auto solutions =
        kinematics::inverse_kinematics(robot, p.T_base_tcp * cell.T_flange_tcp.inverse());
    p.q = solutions[0];
    EXPECT_TRUE(std::all_of(p.q.begin(), p.q.end(), [](double v) { return std::isfinite(v); }))
        << "pose " << i << " out of reach";
    if (i > 0) {
      for (std::size_t j = 0; j < 6; ++j) {
        p.q[j] += 2 * kPi * std::round((previous[j] - p.q[j]) / (2 * kPi));
      }
    }
    EXPECT_EQ(kinematics::configuration_index(robot, p.q), 0);
    previous = p.q;
    t.points.push_back(p);
  }
  return t;
}

/// A smooth path of joints round a comfortable pose of the paper's arm: 40 rows, each joint
/// moving at most ~1 deg between rows.
std::vector<kinematics::Joints> smooth_joints() {
  std::vector<kinematics::Joints> q;
  for (int i = 0; i < 40; ++i) {
    const double s = i / 39.0;
    q.push_back(deg({-10 + 20 * s, 20 + 5 * std::sin(2 * kPi * s), 30 - 10 * s, 15 * s, 50 + 10 * s,
                     -20 + 30 * s}));
  }
  return q;
}

bool has_problem(const SafetyReport& r, const std::string& words) {
  return std::any_of(r.problems.begin(), r.problems.end(),
                     [&](const std::string& p) { return p.find(words) != std::string::npos; });
}

std::string listed(const SafetyReport& r) {
  std::string s;
  for (const auto& p : r.problems) s += "\n  " + p;
  return s.empty() ? " (none)" : s;
}

SafetyReport check(const kinematics::Trajectory& t, const kinematics::Robot& robot,
                   const kinematics::Cell& cell, const SafetyOptions& options = {},
                   const geometry::RayCaster* sole = nullptr,
                   const Eigen::Isometry3d& T_mesh_part = Eigen::Isometry3d::Identity()) {
  return check_program_safety(t, robot, cell, sole, T_mesh_part, options);
}

// ---- joints --------------------------------------------------------------------------------------

TEST(ExportSafety, ASmoothPathInsideEveryLimitIsSafe) {
  const auto robot = paper_arm();
  const kinematics::Cell cell;
  const auto q = smooth_joints();
  const SafetyReport r = check(from_joints(robot, cell, q), robot, cell);
  EXPECT_TRUE(r.safe()) << listed(r);
  EXPECT_EQ(r.configuration, kinematics::configuration_index(robot, q.front()));
  // The figures against the joints as built.
  double step = 0, margin = INFINITY, wrist = INFINITY;
  for (std::size_t i = 0; i < q.size(); ++i) {
    for (std::size_t j = 0; j < 6; ++j) {
      if (i > 0) step = std::max(step, std::abs(q[i][j] - q[i - 1][j]));
      margin = std::min({margin, q[i][j] - robot.lower[j], robot.upper[j] - q[i][j]});
    }
    wrist = std::min(wrist, std::min(std::abs(q[i][4]), kPi - std::abs(q[i][4])));
  }
  EXPECT_NEAR(r.max_joint_step_deg, step / kDeg, tol::exact_zero);
  // The moves between rows may come nearer a limit than the rows; never nearer than the rows.
  EXPECT_LE(r.min_joint_margin_deg, margin / kDeg + tol::exact_zero);
  EXPECT_GT(r.min_joint_margin_deg, margin / kDeg - 1);
  EXPECT_LE(r.min_wrist_deg, wrist / kDeg + tol::exact_zero);
  EXPECT_GT(r.poses_checked, static_cast<int>(q.size()));
  // Following the moves, the joints change by no more than between rows.
  EXPECT_LE(r.max_line_step_deg, r.max_joint_step_deg + 1e-6);
}

TEST(ExportSafety, JointCloserToItsLimitThanTheMarginIsRefused) {
  const auto robot = paper_arm();
  const kinematics::Cell cell;
  auto q = smooth_joints();
  // Joint 2 rises to 0.5 deg below its upper limit (120 deg) at row 20 and back.
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double near = std::abs(static_cast<double>(i) - 20);
    q[i][1] = (119.5 - 0.8 * near) * kDeg;
  }
  const auto t = from_joints(robot, cell, q);
  const SafetyReport r = check(t, robot, cell);
  EXPECT_TRUE(has_problem(r, "row 20 (process): joint 2 = 119.5 deg is 0.5 deg inside its upper limit 120 deg"))
      << listed(r);
  EXPECT_NEAR(r.min_joint_margin_deg, 0.5, 1e-9);
  SafetyOptions smaller;
  smaller.joint_margin_deg = 0.4;
  EXPECT_TRUE(check(t, robot, cell, smaller).safe()) << listed(check(t, robot, cell, smaller));
}

TEST(ExportSafety, StepBetweenNeighbouringProcessRowsAboveMaxStepIsRefused) {
  const auto robot = paper_arm();
  const kinematics::Cell cell;
  auto q = smooth_joints();
  for (std::size_t i = 25; i < q.size(); ++i) q[i][0] += 12 * kDeg;  // joint 1 steps 12 deg
  const double step = (q[25][0] - q[24][0]) / kDeg;
  const auto t = from_joints(robot, cell, q);
  const SafetyReport r = check(t, robot, cell);
  EXPECT_TRUE(has_problem(r, "rows 24 to 25: joint 1 moves")) << listed(r);
  EXPECT_NEAR(r.max_joint_step_deg, step, 1e-9);
  SafetyOptions looser;
  looser.max_step_deg = step + 0.1;
  EXPECT_TRUE(check(t, robot, cell, looser).safe()) << listed(check(t, robot, cell, looser));
}

TEST(ExportSafety, RowOnAnotherConfigurationIsRefused) {
  const auto robot = paper_arm();
  const kinematics::Cell cell;
  auto q = smooth_joints();
  // Row 10 in the wrist-flipped solution of its own pose: model (q4 + pi, -q5, q6 + pi) is the
  // same flange pose, so its reach is exact and only the branch differs.
  const auto t0 = from_joints(robot, cell, q);
  q[10][3] -= kPi;
  q[10][4] = -q[10][4];
  q[10][5] += kPi;
  auto t = from_joints(robot, cell, q);
  EXPECT_LT(kinematics::rotation_angle_between(t.points[10].T_base_tcp.linear(),
                                               t0.points[10].T_base_tcp.linear()),
            tol::fk_ik_rad);
  const int branch = kinematics::configuration_index(robot, q[9]);
  const int flipped = kinematics::configuration_index(robot, q[10]);
  EXPECT_EQ(flipped, branch ^ 1);  // the wrist bit of the index
  const SafetyReport r = check(t, robot, cell);
  EXPECT_TRUE(has_problem(r, "row 10 (process): on configuration " +
                                 kinematics::configuration_name(flipped) + ", not " +
                                 kinematics::configuration_name(branch)))
      << listed(r);
  EXPECT_FALSE(has_problem(r, "reach"));
}

TEST(ExportSafety, JointsThatMissTheirPoseAreRefused) {
  const auto robot = paper_arm();
  const kinematics::Cell cell;
  auto t = from_joints(robot, cell, smooth_joints());
  t.points[7].T_base_tcp.translation().x() += 0.1;
  const SafetyReport r = check(t, robot, cell);
  EXPECT_TRUE(has_problem(r, "row 7 (process): its joints reach 0.1 mm")) << listed(r);
}

TEST(ExportSafety, AUrArmsRowsOffItsReachAreRefusedLikeAnyArms) {
  // UR arms are not OPW arms; the gate's reach check uses kinematics::forward_kinematics, which
  // knows both, so it is made for them too (chosen by the kinematic class, not the vendor).
  const kinematics::Robot ur = load_robot("ur5e");
  ASSERT_EQ(ur.kinematic_class, kinematics::KinematicClass::ur);
  const kinematics::Cell cell;
  auto t = from_joints(ur, cell, smooth_joints());
  const SafetyReport clean = check(t, ur, cell);
  EXPECT_FALSE(has_problem(clean, "reach")) << listed(clean);
  // Rows 10 to 14 planned 50 mm farther out than their joints take the TCP.
  for (std::size_t i = 10; i < 15; ++i) t.points[i].T_base_tcp.translation().x() += 50;
  const SafetyReport r = check(t, ur, cell);
  EXPECT_TRUE(has_problem(r, "row 10 (process): its joints reach 50 mm")) << listed(r);
  EXPECT_TRUE(has_problem(r, "(5 places in all)")) << listed(r);
  try {
    require_safe_program(t, ur, cell, nullptr, Eigen::Isometry3d::Identity(), {}, false);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no program written"), std::string::npos) << e.what();
  }
}

TEST(ExportSafety, WristNearItsSingularityIsRefused) {
  const auto robot = paper_arm();
  const kinematics::Cell cell;
  auto q = smooth_joints();
  // Joint 5 (model q5, no offset) comes down to 0.5 deg at row 30: still no flip, but the wrist
  // is all but aligned.
  for (std::size_t i = 0; i < q.size(); ++i) {
    q[i][4] = (0.5 + 1.0 * std::abs(static_cast<double>(i) - 30)) * kDeg;
  }
  const SafetyReport r = check(from_joints(robot, cell, q), robot, cell);
  EXPECT_TRUE(has_problem(r, "row 30 (process): the wrist is 0.5 deg from its singularity")) << listed(r);
  EXPECT_NEAR(r.min_wrist_deg, 0.5, 1e-9);
}

// ---- moves ----------------------------------------------------------------------------------------

/// Tool pointing straight down (base -z), TCP at (x, y, z) in the base frame.
Eigen::Isometry3d down_at(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

/// Four process rows 4 mm apart round azimuth `from_deg`, then a retract move straight across to
/// azimuth from_deg + 180 (radius 250 mm, TCP 305 mm up), passing `miss_mm` beside axis 1. The
/// wrist centre is 195 mm above the TCP (tool straight down, c4 = 195): the line of wrist centres
/// passes miss_mm from axis 1 too.
std::vector<Eigen::Isometry3d> across_the_base(double miss_mm) {
  const double a = -80 * kDeg;
  const Eigen::Vector3d along(-std::cos(a), -std::sin(a), 0);  // toward the far side
  const Eigen::Vector3d beside(-std::sin(a), std::cos(a), 0);
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k < 5; ++k) {
    const Eigen::Vector3d p = -(250.0 - 4 * k) * along + miss_mm * beside;
    poses.push_back(down_at(p.x(), p.y(), 305));
  }
  const Eigen::Vector3d far = 250.0 * along + miss_mm * beside;
  poses.push_back(down_at(far.x(), far.y(), 305));
  return poses;
}

TEST(ExportSafety, LongMovePastTheShoulderSingularityIsRefused) {
  // Both ends front/up/noflip and inside the limits (joint 1 at -80 and +100 deg); on the way the
  // wrist centre passes 0.5 mm beside axis 1, where joint 1 must turn half a turn within a few
  // mm (and joint 6 the other way, the tool keeping its orientation).
  const auto robot = paper_arm();
  const kinematics::Cell cell;
  const auto t = from_poses(robot, cell, across_the_base(0.5));
  const SafetyReport r = check(t, robot, cell);
  const auto jump = std::find_if(r.problems.begin(), r.problems.end(), [](const std::string& p) {
    return p.find(" jumps ") != std::string::npos;
  });
  ASSERT_NE(jump, r.problems.end()) << listed(r);
  EXPECT_EQ(jump->rfind("the move from row 4 to 5, ", 0), 0u) << *jump;
  EXPECT_TRUE(jump->find("joint 1 jumps") != std::string::npos ||
              jump->find("joint 6 jumps") != std::string::npos)
      << *jump;
  // The rows alone pass: the step check scales with the 500 mm move, the branch is one.
  EXPECT_FALSE(has_problem(r, "rows 4 to 5")) << listed(r);
  EXPECT_FALSE(has_problem(r, "on configuration")) << listed(r);
  // The same move 150 mm beside the axis turns joint 1 smoothly.
  const SafetyReport wide = check(from_poses(robot, cell, across_the_base(150)), robot, cell);
  EXPECT_FALSE(has_problem(wide, "jumps")) << listed(wide);
}

TEST(ExportSafety, RowAWholeTurnAwayFromWhereTheMoveArrivesIsRefused) {
  const auto robot = paper_arm();
  const kinematics::Cell cell;
  auto q = smooth_joints();
  for (auto& row : q) row[5] += 15 * kDeg;  // joint 6 ends at 25 deg
  q.back()[5] -= 2 * kPi;  // a turn back at the last row (range +-350 deg): the same pose
  ASSERT_GT(q.back()[5], robot.lower[5]);
  const SafetyReport r = check(from_joints(robot, cell, q), robot, cell);
  EXPECT_TRUE(has_problem(r, "the move from row 38 to 39: the controller following the straight "
                             "move arrives with joint 6 360 deg from the row's"))
      << listed(r);
}

TEST(ExportSafety, TcpOutsideTheWorkspaceBoxIsRefused) {
  const auto robot = paper_arm();
  const kinematics::Cell cell;
  const auto t = from_joints(robot, cell, smooth_joints());
  Eigen::AlignedBox3d all;
  for (const auto& p : t.points) all.extend(p.T_base_tcp.translation());
  SafetyOptions options;
  options.workspace_base_mm = Eigen::AlignedBox3d(all.min().array() - 1, all.max().array() + 1);
  EXPECT_TRUE(check(t, robot, cell, options).safe());
  // The box cut 1 um short of the highest TCP: that row alone falls outside (the moves are
  // straight, so no pose between rows is higher than both its rows).
  std::size_t top = 0;
  for (std::size_t i = 0; i < t.points.size(); ++i) {
    if (t.points[i].T_base_tcp.translation().z() > t.points[top].T_base_tcp.translation().z()) top = i;
  }
  Eigen::Vector3d hi = all.max().array() + 1;
  hi.z() = all.max().z() - 1e-3;
  options.workspace_base_mm = Eigen::AlignedBox3d(all.min().array() - 1, hi);
  const SafetyReport r = check(t, robot, cell, options);
  EXPECT_TRUE(has_problem(r, "row " + std::to_string(top) + " (") &&
              has_problem(r, "outside the workspace box"))
      << listed(r);
}

// ---- the tool body ----------------------------------------------------------------------------

/// A square (part frame, mm) as two triangles: corners a, a + u, a + u + v, a + v.
std::shared_ptr<geometry::TriMesh> square(const Eigen::Vector3d& a, const Eigen::Vector3d& u,
                                          const Eigen::Vector3d& v) {
  auto mesh = std::make_shared<geometry::TriMesh>();
  mesh->vertices = {a, a + u, a + u + v, a + v};
  mesh->triangles = {{0, 1, 2}, {0, 2, 3}};
  return mesh;
}

// The sole (part) frame 300 mm in front of the paper's arm, 200 mm up (paper.yaml's cell).
kinematics::Cell paper_cell() {
  kinematics::Cell cell;
  cell.T_base_part.translation() = Eigen::Vector3d(300, 0, 200);
  return cell;
}

/// Tool on the plate z = 0 (part frame), pointing into it, leaning `lean_deg` about the part's y
/// axis; five rows along y, 4 mm apart.
std::vector<Eigen::Isometry3d> leaning_on_the_plate(double lean_deg) {
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k < 5; ++k) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = (Eigen::AngleAxisd(lean_deg * kDeg, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    T.translation() = Eigen::Vector3d(0, -8 + 4 * k, 0);
    poses.push_back(T);
  }
  return poses;
}

SafetyOptions gun(double radius, double length, double nozzle) {
  SafetyOptions options;
  options.body_radius_mm = radius;
  options.body_length_mm = length;
  options.nozzle_length_mm = nozzle;
  return options;
}

TEST(ExportSafety, ToolBodyLeaningIntoTheSoleIsRefusedAtTheAngleGeometryPredicts) {
  // A cylinder of radius r whose end face sits n behind the TCP, the TCP on a plane, leaning by
  // theta: the lowest point of the end face's rim is n cos(theta) - r sin(theta) above the plane,
  // so the body cuts in for theta > atan(n / r) = 33.69 deg (n = 10, r = 15).
  const auto robot = paper_arm();
  const kinematics::Cell cell = paper_cell();
  const geometry::RayCaster plate(square({-100, -100, 0}, {200, 0, 0}, {0, 200, 0}));
  const SafetyOptions options = gun(15, 150, 10);
  const double threshold = std::atan(10.0 / 15.0) / kDeg;
  ASSERT_NEAR(threshold, 33.69, 0.01);
  for (double lean : {0.0, 20.0, threshold - 2}) {
    const SafetyReport r = check(from_poses(robot, cell, leaning_on_the_plate(lean)), robot, cell,
                                 options, &plate);
    EXPECT_FALSE(has_problem(r, "tool body")) << "lean " << lean << listed(r);
    EXPECT_GT(r.body_rays, 0);
  }
  for (double lean : {threshold + 2, 50.0}) {
    const SafetyReport r = check(from_poses(robot, cell, leaning_on_the_plate(lean)), robot, cell,
                                 options, &plate);
    EXPECT_TRUE(has_problem(r, "row 0 (approach): the tool body (cylinder 1, radius 15 mm) meets the sole mesh"))
        << "lean " << lean << listed(r);
  }
  // No nozzle, tool square to the plate: the body's end face rests on it, touching, not cutting.
  const SafetyReport resting = check(from_poses(robot, cell, leaning_on_the_plate(0)), robot, cell,
                                     gun(15, 150, 0), &plate);
  EXPECT_FALSE(has_problem(resting, "tool body")) << listed(resting);
}

TEST(ExportSafety, ToolBodyAgainstAWallBesideThePathIsRefusedInsideItsRadius) {
  // A wall x = d (part frame) standing beside the path; the upright body (radius 15) reaches it
  // when d < 15.
  const auto robot = paper_arm();
  const kinematics::Cell cell = paper_cell();
  const auto poses = leaning_on_the_plate(0);
  for (double d : {16.0, 14.0}) {
    const geometry::RayCaster wall(square({d, -100, 1}, {0, 200, 0}, {0, 0, 300}));
    const SafetyReport r = check(from_poses(robot, cell, poses), robot, cell, gun(15, 150, 0), &wall);
    EXPECT_EQ(has_problem(r, "tool body"), d < 15) << "wall at " << d << listed(r);
  }
}

TEST(ExportSafety, TheSoleMeshIsPlacedByTheMeshToPartTransform) {
  // The plate given in a mesh frame turned and shifted against the part frame: the same answer
  // as the plate in the part frame, because check_program_safety maps poses by T_mesh_part.
  const auto robot = paper_arm();
  const kinematics::Cell cell = paper_cell();
  Eigen::Isometry3d T_mesh_part = Eigen::Isometry3d::Identity();
  T_mesh_part.linear() = kinematics::from_zyx(Eigen::Vector3d(30, -20, 10) * kDeg);
  T_mesh_part.translation() = Eigen::Vector3d(40, -70, 25);
  auto plate_mesh = square({-100, -100, 0}, {200, 0, 0}, {0, 200, 0});
  for (auto& v : plate_mesh->vertices) v = T_mesh_part * v;
  const geometry::RayCaster plate(plate_mesh);
  const SafetyOptions options = gun(15, 150, 10);
  EXPECT_FALSE(has_problem(check(from_poses(robot, cell, leaning_on_the_plate(30)), robot, cell,
                                 options, &plate, T_mesh_part),
                           "tool body"));
  EXPECT_TRUE(has_problem(check(from_poses(robot, cell, leaning_on_the_plate(37)), robot, cell,
                                options, &plate, T_mesh_part),
                          "tool body"));
}

// ---- options and the throwing form ------------------------------------------------------------

// The gate's options come from other sections (derived fields), so their messages name the
// option a user sets.
TEST(ExportSafety, OptionsNameTheFieldAndValue) {
  auto message = [](const SafetyOptions& o) {
    try {
      o.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(valid)");
  };
  SafetyOptions o;
  EXPECT_EQ(message(o), "(valid)");
  o.joint_margin_deg = -1;
  EXPECT_EQ(message(o), "export.joint_margin_deg = -1: must be at least 0");
  o = {};
  o.max_step_deg = 0;
  EXPECT_EQ(message(o), "ik.max_step_deg = 0: must be above 0 and at most 180");
  o = {};
  o.wrist_margin_deg = 90;
  EXPECT_EQ(message(o), "export.wrist_margin_deg = 90: must be at least 0 and below 90");
  o = {};
  o.body_radius_mm = 10;
  EXPECT_EQ(message(o), "body_length_mm = 0: must be positive when body_radius_mm is set");
  o = {};
  o.line_step_mm = 0;
  EXPECT_EQ(message(o), "line_step_mm = 0: must be positive");
  o = {};
  o.nozzle_length_mm = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message(o), "tool.nozzle_length_mm = nan: must be at least 0");
  o = {};
  o.workspace_base_mm = Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, -1, 1));
  EXPECT_NE(message(o).find("workspace_base_mm = [[0, 0, 0], [1, -1, 1]]: must be finite"),
            std::string::npos);
  // The body check without a mesh to check against.
  const auto robot = paper_arm();
  EXPECT_THROW(check(from_joints(robot, {}, smooth_joints()), robot, {}, gun(10, 100, 0)),
               std::invalid_argument);
}

TEST(ExportSafety, RequireRefusesAnUnsafeProgramUnlessForced) {
  const auto robot = paper_arm();
  const kinematics::Cell cell;
  auto q = smooth_joints();
  for (std::size_t i = 25; i < q.size(); ++i) q[i][0] += 12 * kDeg;
  q[5][1] = 119.9 * kDeg;
  const auto t = from_joints(robot, cell, q);
  try {
    require_safe_program(t, robot, cell, nullptr, Eigen::Isometry3d::Identity(), {}, false);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("joint 2"), std::string::npos) << what;
    EXPECT_NE(what.find(" more); no program written (export.force writes it anyway)"),
              std::string::npos)
        << what;
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
  const SafetyReport forced =
      require_safe_program(t, robot, cell, nullptr, Eigen::Isometry3d::Identity(), {}, true);
  EXPECT_GE(forced.problems.size(), 2u);
  const auto clean = from_joints(robot, cell, smooth_joints());
  EXPECT_TRUE(require_safe_program(clean, robot, cell, nullptr, Eigen::Isometry3d::Identity(), {},
                                   false)
                  .safe());
}

// ---- the paper sample through the real stages ----------------------------------------------------

TEST(ExportSafety, ThePaperSampleIsSafeWithTheDefaultsAndAGunBody) {
  geometry::SampleOptions sample;
  sample.triangles = 20000;
  auto mesh = std::make_shared<const geometry::TriMesh>(geometry::make_sample_sole(sample).mesh);
  const geometry::RayCaster caster(mesh);
  geometry::OrientOptions orient;
  orient.up = "+z";
  orient.toe = "+x";
  const geometry::SoleFrame frame = geometry::orient(*mesh, orient);
  const geometry::Rim rim = geometry::extract_rim(caster, frame, {});
  geometry::ResampleOptions resample;
  resample.spacing_mm = 0;
  resample.points = 146;
  const geometry::RimPath path = geometry::resample(rim, caster, frame, resample);
  geometry::FramesOptions frames;
  frames.spin = geometry::SpinRule::fixed;
  const geometry::ToolPath tools = geometry::make_frames(path, frame, frames);
  const auto robot = paper_arm();
  kinematics::Cell cell;
  cell.T_base_part.translation() = Eigen::Vector3d(300, 0, 200);
  cell.T_base_part.linear() = kinematics::from_zyx(Eigen::Vector3d(90, 0, 0) * kDeg);
  const kinematics::JointPath joints = kinematics::solve_ik(tools.T_part_tcp, robot, cell, {});
  kinematics::TrajectoryOptions timing;
  timing.speed_mm_s = 0;
  timing.sample_time_s = 0.1;
  const kinematics::Trajectory trajectory = kinematics::plan_trajectory(joints, robot, cell, timing);
  // A glue gun: 15 mm radius, 150 mm long, behind a 10 mm nozzle (docs/safety.md).
  const SafetyReport r = check(trajectory, robot, cell, gun(15, 150, 10), &caster, frame.T_mesh_sole);
  EXPECT_TRUE(r.safe()) << listed(r);
  EXPECT_EQ(r.configuration, joints.branch);
  RecordProperty("min_joint_margin_deg", std::to_string(r.min_joint_margin_deg));
  RecordProperty("max_joint_step_deg", std::to_string(r.max_joint_step_deg));
  RecordProperty("min_wrist_deg", std::to_string(r.min_wrist_deg));
  RecordProperty("poses_checked", std::to_string(r.poses_checked));
  RecordProperty("body_rays", std::to_string(r.body_rays));
  // The classic golden case (tests/golden/classic/job.yaml): 5 deg lead, 1 mm standoff, 4 mm
  // spacing at 40 mm/s - safe as well.
  {
    geometry::SampleOptions classic_sample;
    classic_sample.shape = "classic";
    classic_sample.triangles = 20000;
    auto classic = std::make_shared<const geometry::TriMesh>(geometry::make_sample_sole(classic_sample).mesh);
    const geometry::RayCaster classic_caster(classic);
    const geometry::SoleFrame classic_frame = geometry::orient(*classic, orient);
    const geometry::Rim classic_rim = geometry::extract_rim(classic_caster, classic_frame, {});
    const geometry::RimPath classic_path =
        geometry::resample(classic_rim, classic_caster, classic_frame, {});
    geometry::FramesOptions lead = frames;
    lead.lead_deg = 5;
    lead.standoff_mm = 1;
    const geometry::ToolPath classic_tools = geometry::make_frames(classic_path, classic_frame, lead);
    const kinematics::Trajectory classic_trajectory = kinematics::plan_trajectory(
        kinematics::solve_ik(classic_tools.T_part_tcp, robot, cell, {}), robot, cell, {});
    const SafetyReport c = check(classic_trajectory, robot, cell, gun(15, 150, 10), &classic_caster,
                                 classic_frame.T_mesh_sole);
    EXPECT_TRUE(c.safe()) << listed(c);
  }
  // A body sitting on the TCP (no nozzle) and leaning 40 deg forward cuts into the sole.
  frames.lead_deg = 40;
  const geometry::ToolPath leaning = geometry::make_frames(path, frame, frames);
  const kinematics::JointPath lean_joints = kinematics::solve_ik(leaning.T_part_tcp, robot, cell, {});
  const kinematics::Trajectory lean = kinematics::plan_trajectory(lean_joints, robot, cell, timing);
  EXPECT_TRUE(has_problem(check(lean, robot, cell, gun(15, 150, 0), &caster, frame.T_mesh_sole),
                          "tool body"));
}

// ---- the whole-arm collision check (docs/safety.md, "Collisions") ---------------------------

/// The paper arm with its preset's collision model (the gun as link 6: a 15 mm capsule from 10 to
/// 160 mm behind the tip, which is the flange).
kinematics::Robot paper_arm_with_capsules() {
  kinematics::Robot robot = paper_arm();
  robot.collision = load_robot("paper2014").collision;
  EXPECT_EQ(robot.collision.size(), 6u);
  return robot;
}

/// The gun pointing straight down at TCP (450, y, 150) for y from -40 to 40 in 20 mm steps.
std::vector<Eigen::Isometry3d> line_pointing_down() {
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k < 5; ++k) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();  // z down, x along base x
    T.translation() = Eigen::Vector3d(450, -40 + 20 * k, 150);
    poses.push_back(T);
  }
  return poses;
}

const kinematics::PairClearance* pair_of(const SafetyReport& r, const std::string& a,
                                         const std::string& b) {
  for (const auto& p : r.clearance) {
    if (p.a == a && p.b == b) return &p;
  }
  return nullptr;
}

TEST(ExportSafety, CollisionAPathPassing4mmFromAnObstacleIsRefusedAnd6mmAccepted) {
  // The gun's capsule (radius 15, vertical, from 25 to 145 mm above the TCP on its axis) passes a
  // box whose face stands parallel to the path at x = 450 + 15 + gap, spanning z from 30 to 80 mm
  // above the TCP (within the capsule's straight part): the nearest approach is the gap itself.
  const kinematics::Robot robot = paper_arm_with_capsules();
  const kinematics::Cell cell;
  const kinematics::Trajectory t = from_poses(robot, cell, line_pointing_down());
  for (const double gap : {4.0, 6.0}) {
    CollisionSetup setup;
    kinematics::CellObject wall;
    wall.name = "cell.obstacles[0]";
    wall.solid = kinematics::Solid::make_box(Eigen::Vector3d(100, 400, 50));
    wall.T_base_object = Eigen::Isometry3d(Eigen::Translation3d(450 + 15 + gap + 50, 0, 150 + 55));
    setup.cell = {wall};
    const SafetyReport r = check_program_safety(t, robot, cell, nullptr, Eigen::Isometry3d::Identity(),
                                                {}, &setup);
    const kinematics::PairClearance* p = pair_of(r, "link6", "cell.obstacles[0]");
    ASSERT_NE(p, nullptr);
    EXPECT_NEAR(p->min_distance_mm, gap, 1e-3);
    EXPECT_EQ(has_problem(r, "link6 and cell.obstacles[0] are"), gap < 5) << listed(r);
    if (gap < 5) EXPECT_TRUE(has_problem(r, "row 0 (approach): link6 and cell.obstacles[0] are 4 mm apart")) << listed(r);
    // Nothing else comes near: the other links stay clear of the box.
    for (const auto& other : r.clearance) {
      if (other.a != "link6") EXPECT_GT(other.min_distance_mm, gap) << other.a << "/" << other.b;
    }
  }
}

TEST(ExportSafety, CollisionAPoseThatDrivesTheForearmThroughTheTableIsRefused) {
  const kinematics::Robot robot = paper_arm_with_capsules();
  const kinematics::Cell cell;
  const kinematics::Joints q = deg({0, 40, 20, 0, 40, 0});
  // The forearm's lowest point by hand: the lower end of link 3's capsules less their radius.
  const Eigen::Isometry3d T_link3 = kinematics::link_frames(robot, q)[2];
  double lowest = INFINITY;
  for (const kinematics::Capsule& c : robot.collision[2]) {
    lowest = std::min({lowest, (T_link3 * c.a_mm).z() - c.radius_mm, (T_link3 * c.b_mm).z() - c.radius_mm});
  }
  const kinematics::Trajectory t = from_joints(robot, cell, {q, q, q});
  auto table_at = [&](double top) {
    CollisionSetup setup;
    kinematics::CellObject table;
    table.name = "table";
    table.solid = kinematics::Solid::make_box(Eigen::Vector3d(3000, 3000, 40));
    // Its near edge 150 mm in front of the base, out of link 1's way.
    table.T_base_object = Eigen::Isometry3d(Eigen::Translation3d(150 + 1500, 0, top - 20));
    setup.cell = {table};
    return setup;
  };
  auto with_table_top = [&](double top) {
    const CollisionSetup setup = table_at(top);
    return check_program_safety(t, robot, cell, nullptr, Eigen::Isometry3d::Identity(), {}, &setup);
  };
  // 3 mm below the forearm: the pair's distance is those 3 mm, nearer than the 5 mm clearance.
  const SafetyReport near = with_table_top(lowest - 3);
  ASSERT_NE(pair_of(near, "link3", "table"), nullptr);
  EXPECT_NEAR(pair_of(near, "link3", "table")->min_distance_mm, 3, 1e-6);
  EXPECT_TRUE(has_problem(near, "link3 and table are 3 mm apart")) << listed(near);
  // 30 mm into it: touching (0), refused, the row named.
  const SafetyReport through = with_table_top(lowest + 30);
  EXPECT_TRUE(has_problem(through, "row 0 (approach): link3 and table are 0 mm apart")) << listed(through);
  const CollisionSetup deep = table_at(lowest + 30);
  EXPECT_THROW(require_safe_program(t, robot, cell, nullptr, Eigen::Isometry3d::Identity(), {}, false,
                                    &deep),
               std::runtime_error);
}

TEST(ExportSafety, CollisionTheJointMoveFromHomeIsSampledAtOneDegree) {
  // From home (all joints 0) to row 0: joint 1 turns 40 deg, so the move is 40 samples; a
  // cylinder standing where the gun passes half way round (joint 1 at 20 deg) is met on the way
  // though neither end comes near it.
  const kinematics::Robot robot = paper_arm_with_capsules();
  const kinematics::Cell cell;
  const kinematics::Joints row = deg({40, 30, 10, 0, 30, 0});
  const kinematics::Trajectory t = from_joints(robot, cell, {row, row, row});
  kinematics::Joints halfway = row;
  halfway[0] = 20 * kDeg;
  for (std::size_t j = 1; j < 6; ++j) halfway[j] = row[j] / 2;
  const Eigen::Vector3d gun = kinematics::link_frames(robot, halfway)[5] * Eigen::Vector3d(0, 0, -80);
  CollisionSetup setup;
  setup.home = kinematics::Joints{};
  kinematics::CellObject post;
  post.name = "cell.obstacles[0]";
  post.solid = kinematics::Solid::make_cylinder(10, 40);
  post.T_base_object = Eigen::Isometry3d(Eigen::Translation3d(gun));
  setup.cell = {post};
  const SafetyReport r = check_program_safety(t, robot, cell, nullptr, Eigen::Isometry3d::Identity(), {}, &setup);
  EXPECT_TRUE(has_problem(r, "the joint move from home to row 0 (sample ")) << listed(r);
  EXPECT_TRUE(has_problem(r, " of 40): link6 and cell.obstacles[0] are 0 mm apart")) << listed(r);
  EXPECT_FALSE(has_problem(r, "row 0 (approach)")) << listed(r);  // the move's end is clear
  EXPECT_GE(r.collision_poses, 41);
}

TEST(ExportSafety, CollisionTheToolBodyStartsAtTheFlange) {
  // A 150 mm body behind a 10 mm nozzle with the TCP 100 mm out of the flange: 90 mm of it is in
  // front of the flange (z from -100 to -10 in the TCP frame); at the flange itself, none.
  const Eigen::Isometry3d out100(Eigen::Translation3d(0, 0, 100));
  const auto solids = tool_body_solids(15, 150, 10, out100);
  ASSERT_EQ(solids.size(), 1u);
  EXPECT_NEAR(solids[0].solid.height_mm, 90, 1e-12);
  EXPECT_NEAR(solids[0].T_tcp_solid.translation().z(), -55, 1e-12);
  EXPECT_TRUE(tool_body_solids(15, 150, 10, Eigen::Isometry3d::Identity()).empty());
  EXPECT_TRUE(tool_body_solids(0, 150, 10, out100).empty());
}

}  // namespace
}  // namespace solepath::io
