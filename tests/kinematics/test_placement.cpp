// Placement of the part (cell.part_pose: auto): the pose family (z up, lowest point on the
// table), the solved path at the placement, a margin no worse than random placements of the same
// family, the same choice as the exhaustive search, the table height searched (cell.table_z_mm:
// auto), and the failure when nothing fits.
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

#include "solepath/kinematics/placement.hpp"
#include "test_common.hpp"
#include "test_paths.hpp"
#include "test_robots.hpp"

namespace solepath::kinematics {
namespace {

namespace tol = solepath::test::tol;
constexpr double pi = std::numbers::pi;

// A sole-like loop in its part frame: an ellipse 260 x 100 mm at z = 20 (the bonding surface),
// the tool pointing down, x along the travel.
std::vector<Eigen::Isometry3d> sole_loop(int n) {
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * pi * i / n;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d z(0, 0, -1);
    const Eigen::Vector3d x = Eigen::Vector3d(-130 * std::sin(a), 50 * std::cos(a), 0).normalized();
    T.linear().col(0) = x;
    T.linear().col(1) = z.cross(x);
    T.linear().col(2) = z;
    T.translation() = Eigen::Vector3d(130 * std::cos(a), 50 * std::sin(a), 20);
    poses.push_back(T);
  }
  return poses;
}

TEST(Placement, FindsAPlacementOnTheTableWithTheToolDown) {
  const Robot robot = solepath::test::paper_robot();
  const auto poses = sole_loop(100);
  PlacementOptions options;
  options.table_z_mm = 10;
  const double bottom = -5;  // the part's lowest point, in the part frame
  const Placement placed =
      place_part(poses, bottom, robot, Cell{}, IkOptions{}, Spin::free, options);
  EXPECT_EQ(placed.table_z_mm, 10);
  EXPECT_EQ(placed.table_z_range_mm[0], 10);
  EXPECT_EQ(placed.table_z_range_mm[1], 10);
  // Only a turn about the vertical, and the lowest point on the table.
  EXPECT_LT((placed.T_base_part.linear().col(2) - Eigen::Vector3d::UnitZ()).norm(),
            tol::exact_zero);
  EXPECT_NEAR(placed.T_base_part.translation().z(), *options.table_z_mm - bottom, tol::geometry_mm);
  // The path it returns is the one solve_ik gives there.
  Cell cell;
  cell.T_base_part = placed.T_base_part;
  const JointPath again = solve_ik(poses, robot, cell, IkOptions{}, Spin::free);
  EXPECT_EQ(placed.path.q.size(), poses.size());
  EXPECT_NEAR(placed.clearance, again.min_clearance, 1e-12);
  EXPECT_NEAR(placed.clearance, placed.path.min_clearance, 1e-12);
  EXPECT_LT(placed.path.max_fk_error_mm, tol::fk_ik_mm);
  EXPECT_GT(placed.evaluated, 100);
  // Within the searched sector in front of the robot.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& T : poses) centre += T.translation();
  centre = placed.T_base_part * (centre / double(poses.size()));
  EXPECT_LE(std::abs(std::atan2(centre.y(), centre.x())),
            options.azimuth_range_deg * pi / 180 + 1e-9);
}

TEST(Placement, NoWorseThanRandomPlacementsOfTheSameFamily) {
  // Twenty seeded random placements (radius, azimuth within the sector, turn about z) solved in
  // full: the search's margin is at least the best of them.
  const Robot robot = solepath::test::paper_robot();
  const auto poses = sole_loop(80);
  PlacementOptions options;
  options.table_z_mm = 0;  // the random placements' height
  const Placement placed = place_part(poses, 0, robot, Cell{}, IkOptions{}, Spin::free, options);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> radius(150, 650), azimuth(-pi / 2, pi / 2);
  std::uniform_real_distribution<double> turn(0, 2 * pi);
  double best_random = -1;
  int solved = 0;
  for (int sample = 0; sample < 20; ++sample) {
    const double r = radius(rng), a = azimuth(rng), t = turn(rng);
    Cell cell;
    cell.T_base_part.linear() = Eigen::AngleAxisd(t, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    cell.T_base_part.translation() = Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0);
    try {
      const JointPath path = solve_ik(poses, robot, cell, IkOptions{}, Spin::free);
      best_random = std::max(best_random, path.min_clearance);
      ++solved;
    } catch (const std::runtime_error&) {
    }
  }
  EXPECT_GE(placed.clearance, best_random);
  RecordProperty("placement_clearance", std::to_string(placed.clearance));
  RecordProperty("best_random_clearance", std::to_string(best_random));
  RecordProperty("random_solved", std::to_string(solved));
}

/// Every pose of the placed path served on one branch inside the limits: FK of the joints gives
/// the placed poses (turned only about their tool z by the chosen spin), the steps within
/// max_step_deg, the wrist outside its margin, and the path is the one solve_ik gives there.
void expect_served(const Placement& placed, const std::vector<Eigen::Isometry3d>& poses,
                   const Robot& robot, const Cell& tool, const IkOptions& ik, double bottom,
                   Spin spin = Spin::free) {
  ASSERT_EQ(placed.path.q.size(), poses.size());
  EXPECT_EQ(placed.path.reachable, int(poses.size()));
  EXPECT_EQ(placed.path.unreachable, 0);
  EXPECT_NEAR(placed.T_base_part.translation().z(), placed.table_z_mm - bottom, tol::geometry_mm);
  EXPECT_LT((placed.T_base_part.linear().col(2) - Eigen::Vector3d::UnitZ()).norm(),
            tol::exact_zero);
  double largest_step = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Joints& q = placed.path.q[i];
    for (int j = 0; j < 6; ++j) {
      EXPECT_GE(q[j], robot.lower[j]) << "pose " << i << " joint " << j + 1;
      EXPECT_LE(q[j], robot.upper[j]) << "pose " << i << " joint " << j + 1;
      const Joints& before = placed.path.q[(i + poses.size() - 1) % poses.size()];
      const double turn = i == 0 ? 2 * pi * placed.path.closing_turns[j] : 0;
      largest_step = std::max(largest_step, std::abs(q[j] + turn - before[j]));
    }
    const Eigen::Isometry3d wanted = placed.T_base_part * poses[i];
    const Eigen::Isometry3d fk = forward_kinematics(robot, q) * tool.T_flange_tcp;
    EXPECT_LT((fk.translation() - wanted.translation()).norm(), tol::fk_ik_mm) << "pose " << i;
    // The tool axis is the pose's; only the spin about it is chosen.
    EXPECT_LT((fk.linear().col(2) - wanted.linear().col(2)).norm(), tol::fk_ik_rad) << "pose " << i;
    const double q5 = std::abs(wrap_angle(q[4] * robot.signs[4] - robot.offsets[4]));
    EXPECT_GE(std::min(q5, pi - q5), ik.wrist_margin_deg * pi / 180 - 1e-12) << "pose " << i;
  }
  EXPECT_LE(largest_step, ik.max_step_deg * pi / 180 + 1e-12);
  Cell cell = tool;
  cell.T_base_part = placed.T_base_part;
  const JointPath again = solve_ik(poses, robot, cell, ik, spin);
  EXPECT_NEAR(placed.clearance, again.min_clearance, 1e-12);
}

TEST(Placement, ChoosesWhatTheExhaustiveSearchChooses) {
  // Dropping candidates that cannot win changes nothing: the same placement and margin, with
  // fewer candidates scored in full. A spin fixed by the frames and a free one.
  const Robot robot = solepath::test::paper_robot();
  PlacementOptions options;
  options.table_z_mm = 40;
  for (const Spin spin : {Spin::free, Spin::fixed}) {
    // A fixed spin keeps the tool's x axis along the part's x (one that follows the rim's tangent
    // would wind joint 6 a whole turn round the loop).
    auto poses = sole_loop(40);
    if (spin == Spin::fixed) {
      for (auto& T : poses) {
        T.linear().col(0) = Eigen::Vector3d::UnitX();
        T.linear().col(1) = T.linear().col(2).cross(Eigen::Vector3d::UnitX());
      }
    }
    const Placement fast = place_part(poses, -3, robot, Cell{}, IkOptions{}, spin, options);
    const Placement full =
        place_part_exhaustive(poses, -3, robot, Cell{}, IkOptions{}, spin, options);
    EXPECT_LT((fast.T_base_part.matrix() - full.T_base_part.matrix()).norm(), tol::exact_zero);
    EXPECT_EQ(fast.clearance, full.clearance);
    EXPECT_EQ(fast.solved, full.solved);
    expect_served(fast, poses, robot, Cell{}, IkOptions{}, -3, spin);
  }
  options.table_z_mm.reset();
  EXPECT_THROW(
      place_part_exhaustive(sole_loop(10), 0, robot, Cell{}, IkOptions{}, Spin::free, options),
      std::invalid_argument);
}

TEST(Placement, AutoTableHeightRangeFollowsTheArm) {
  // The wrist centre (c4 above the flange, the tool's length above the TCP) within half the
  // arm's length of the shoulder: computed here from the paper arm's numbers.
  const Robot robot = solepath::test::paper_robot();
  Cell cell;
  cell.T_flange_tcp.translation() = Eigen::Vector3d(0, 0, 150);
  const double arm = 260 + std::hypot(60.0, 260.0);
  const auto range = auto_table_z_range_mm(robot, cell, 20);
  EXPECT_NEAR(range[0], 300 - arm / 2 - (20 + 150 + 195), tol::geometry_mm);
  EXPECT_NEAR(range[1], 300 + arm / 2 - (20 + 150 + 195), tol::geometry_mm);
  // A tool tilted 90 deg sideways at the same offset: the flange is no higher above the TCP.
  cell.T_flange_tcp.linear() =
      Eigen::AngleAxisd(pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const auto sideways = auto_table_z_range_mm(robot, cell, 20);
  EXPECT_NEAR(sideways[0], 300 - arm / 2 - (20 + 195), tol::geometry_mm);
}

TEST(Placement, AutoTableHeightServesARimTooLowForTheArmAtTableZero) {
  // The paper arm on a 600 mm pedestal (shoulder at 900 mm): with the table at the base's height
  // the wrist would have to reach 685 mm below the shoulder, beyond the arm's 527 mm; the
  // searched height puts the sole where the arm reaches it.
  Robot robot = solepath::test::paper_robot();
  robot.opw.c1 = 900;
  const auto poses = sole_loop(60);
  PlacementOptions options;
  options.table_z_mm = 0;
  try {
    place_part(poses, 0, robot, Cell{}, IkOptions{}, Spin::free, options);
    FAIL() << "the table at 0 was served";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("table_z_mm = 0"), std::string::npos) << e.what();
  }
  options.table_z_mm.reset();
  const Placement placed = place_part(poses, 0, robot, Cell{}, IkOptions{}, Spin::free, options);
  const auto range = auto_table_z_range_mm(robot, Cell{}, 20);
  EXPECT_EQ(placed.table_z_range_mm, range);
  EXPECT_GE(placed.table_z_mm, range[0]);
  EXPECT_LE(placed.table_z_mm, range[1]);
  EXPECT_GT(placed.table_z_mm, 200);
  EXPECT_GT(placed.clearance, 0);
  expect_served(placed, poses, robot, Cell{}, IkOptions{}, 0);
}

/// The true rim of a sample (samples/NAME.rim.csv, dense) at n equal arc-length points, in the
/// sole frame: tool z into the surface, x along the rim.
std::vector<Eigen::Isometry3d> sample_rim_poses(const std::string& name, int n) {
  std::ifstream in(solepath::test::source_dir() / "samples" / (name + ".rim.csv"));
  EXPECT_TRUE(in.good()) << name;
  std::string line;
  std::getline(in, line);  // i,s_mm,x_mm,y_mm,z_mm,nx,ny,nz,tx,ty,tz
  std::vector<std::array<double, 11>> rows;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    std::array<double, 11> v{};
    int k = 0;
    while (k < 11 && std::getline(row, cell, ',')) v[k++] = std::stod(cell);
    if (k == 11) rows.push_back(v);
  }
  std::vector<Eigen::Isometry3d> poses;
  if (rows.empty()) return poses;
  const Eigen::Vector3d first(rows.front()[2], rows.front()[3], rows.front()[4]);
  const Eigen::Vector3d last(rows.back()[2], rows.back()[3], rows.back()[4]);
  const double length = rows.back()[1] + (first - last).norm();
  std::size_t k = 0;
  for (int i = 0; i < n; ++i) {
    const double s = length * i / n;
    while (k + 1 < rows.size() && rows[k + 1][1] <= s) ++k;
    const auto& r = rows[k];
    const Eigen::Vector3d z = -Eigen::Vector3d(r[5], r[6], r[7]).normalized();
    const Eigen::Vector3d t(r[8], r[9], r[10]);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear().col(0) = (t - t.dot(z) * z).normalized();
    T.linear().col(1) = z.cross(T.linear().col(0));
    T.linear().col(2) = z;
    T.translation() = Eigen::Vector3d(r[2], r[3], r[4]) + (s - r[1]) * t;
    poses.push_back(T);
  }
  return poses;
}

TEST(Placement, MarginOnTheSampleRimsAtLeastTheExhaustiveSearchs) {
  // The paper sample at its job's 200 mm table and the classic sole at the old default of 0: the
  // search at that height gives the exhaustive search's margin, and the auto height at least it.
  const Robot robot = solepath::test::paper_robot();
  for (const auto& [name, table] : {std::pair{"paper_sole", 200.0}, {"classic_sole", 0.0}}) {
    const auto poses = sample_rim_poses(name, 40);
    ASSERT_EQ(poses.size(), 40u) << name;
    double bottom = INFINITY;  // the sole's lowest point is below its rim: use the rim's, less 10
    for (const auto& T : poses) bottom = std::min(bottom, T.translation().z() - 10);
    PlacementOptions options;
    options.table_z_mm = table;
    const Placement today =
        place_part_exhaustive(poses, bottom, robot, Cell{}, IkOptions{}, Spin::free, options);
    const Placement fixed = place_part(poses, bottom, robot, Cell{}, IkOptions{}, Spin::free, options);
    EXPECT_GE(fixed.clearance, today.clearance) << name;
    options.table_z_mm.reset();
    const Placement searched =
        place_part(poses, bottom, robot, Cell{}, IkOptions{}, Spin::free, options);
    EXPECT_GE(searched.clearance, today.clearance) << name;
    expect_served(searched, poses, robot, Cell{}, IkOptions{}, bottom);
    RecordProperty(std::string(name) + "_exhaustive", std::to_string(today.clearance));
    RecordProperty(std::string(name) + "_auto_table", std::to_string(searched.clearance));
  }
}

TEST(Placement, FailsWhenThePartCannotFit) {
  // A loop far larger than the arm's reach.
  // Few poses: with the height auto a failing search also tries 5 fixed heights.
  auto poses = sole_loop(8);
  for (auto& T : poses) T.translation() *= 20;
  try {
    place_part(poses, 0, solepath::test::paper_robot(), Cell{}, IkOptions{}, Spin::free,
               PlacementOptions{});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    // The message says what was searched: the auto table's range.
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("placement: no place on the table (table_z_mm from ", 0), 0u) << message;
    EXPECT_NE(message.find(" (auto)"), std::string::npos) << message;
    EXPECT_NE(message.find("nor at any of 5 fixed heights"), std::string::npos) << message;
  }
}

TEST(Placement, OptionsValidateNamesTheField) {
  PlacementOptions options;
  options.azimuth_range_deg = 200;
  try {
    options.validate();
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("azimuth_range_deg = 200", 0), 0u) << e.what();
  }
  options = {};
  options.table_z_mm = INFINITY;
  EXPECT_THROW(options.validate(), std::invalid_argument);
  options.table_z_mm.reset();  // auto
  EXPECT_NO_THROW(options.validate());
}

}  // namespace
}  // namespace solepath::kinematics
