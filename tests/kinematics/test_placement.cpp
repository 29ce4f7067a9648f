// Placement of the part (cell.part_pose: auto): the pose family (z up, lowest point on the
// table), the solved path at the placement, a margin no worse than random placements of the same
// family, and the failure when nothing fits.
#include <cmath>
#include <numbers>
#include <random>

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
  // Only a turn about the vertical, and the lowest point on the table.
  EXPECT_LT((placed.T_base_part.linear().col(2) - Eigen::Vector3d::UnitZ()).norm(),
            tol::exact_zero);
  EXPECT_NEAR(placed.T_base_part.translation().z(), options.table_z_mm - bottom, tol::geometry_mm);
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

TEST(Placement, FailsWhenThePartCannotFit) {
  // A loop far larger than the arm's reach.
  auto poses = sole_loop(40);
  for (auto& T : poses) T.translation() *= 20;
  try {
    place_part(poses, 0, solepath::test::paper_robot(), Cell{}, IkOptions{}, Spin::free,
               PlacementOptions{});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("placement: no place on the table", 0), 0u) << e.what();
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
}

}  // namespace
}  // namespace solepath::kinematics
