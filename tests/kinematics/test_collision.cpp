// The collision check's distances against geometry worked out by hand (capsule-plane,
// capsule-capsule, cylinder and box), the link frames against forward kinematics, and the arm
// checker on poses whose answer follows from the link lengths: a folded arm, a link over a table.
#include "solepath/kinematics/arm_collision.hpp"
#include "solepath/kinematics/collision.hpp"
#include "test_robots.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace solepath::kinematics {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

Eigen::Isometry3d at(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}

// A box 2000 x 2000 x 40 whose top face is the plane z = top: within its extent the nearest point
// of anything above is straight down.
Solid slab() { return Solid::make_box(Eigen::Vector3d(2000, 2000, 40)); }
Eigen::Isometry3d slab_at(double top) { return at(0, 0, top - 20); }

TEST(Collision, CapsuleToPlaneIsTheLowerEndsHeightLessTheRadius) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-100, 100);
  for (int trial = 0; trial < 20; ++trial) {
    const Capsule c{Eigen::Vector3d(u(random), u(random), 50 + u(random) / 4),
                    Eigen::Vector3d(u(random), u(random), 50 + u(random) / 4), 3 + (u(random) + 100) / 20};
    // Turned and shifted as a whole: the solid's frame carries it.
    const Eigen::Isometry3d T = at(u(random), u(random), 10) *
                                Eigen::AngleAxisd(u(random) / 400, Eigen::Vector3d(1, 2, 3).normalized());
    const double lowest = std::min((T * c.a_mm).z(), (T * c.b_mm).z());
    const double expected = lowest - c.radius_mm - 1.5;
    ASSERT_GT(expected, 0);
    EXPECT_NEAR(solid_distance(Solid::make_capsule(c), T, slab(), slab_at(1.5)), expected, 1e-6)
        << "trial " << trial;
  }
}

TEST(Collision, CapsuleToCapsuleFromTheSegmentsNearestPoints) {
  // Crossing segments 30 mm apart (perpendicular, one above the other): 30 - 5 - 7.
  const Capsule a{{-50, 0, 0}, {50, 0, 0}, 5};
  const Capsule b{{10, -40, 30}, {10, 40, 30}, 7};
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  EXPECT_NEAR(solid_distance(Solid::make_capsule(a), I, Solid::make_capsule(b), I), 18, 1e-6);
  // End to end: the nearest points are a's end (50, 0, 0) and c's end (60, 10, 0).
  const Capsule c{{60, 10, 0}, {60, 50, 0}, 2};
  EXPECT_NEAR(solid_distance(Solid::make_capsule(a), I, Solid::make_capsule(c), I),
              std::sqrt(200.0) - 7, 1e-6);
  // Skew lines: a along x at z = 0; d along (0, 1, 1) through (20, 0, 40). The common
  // perpendicular of x and a line in the plane x = 20 whose direction has no x part is along the
  // cross product (0, -1, 1)/sqrt2: distance |(20, 0, 40) . (0, -1, 1)| / sqrt2 = 40 / sqrt2.
  const Capsule d{{20, -30, 10}, {20, 30, 70}, 4};
  EXPECT_NEAR(solid_distance(Solid::make_capsule(a), I, Solid::make_capsule(d), I),
              40 / std::sqrt(2.0) - 9, 1e-6);
  // Parallel and overlapping in extent: the lines' distance.
  const Capsule e{{-20, 25, 0}, {80, 25, 0}, 3};
  EXPECT_NEAR(solid_distance(Solid::make_capsule(a), I, Solid::make_capsule(e), I), 17, 1e-6);
  // Overlapping capsules touch: 0.
  const Capsule f{{0, 6, 0}, {0, 60, 0}, 3};
  EXPECT_EQ(solid_distance(Solid::make_capsule(a), I, Solid::make_capsule(f), I), 0);
}

TEST(Collision, CylinderAndBoxAndMeshDistancesByHand) {
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  // A cylinder (r 10, h 40, along z) above the slab, lying on its side (turned 90 deg about x).
  const Eigen::Isometry3d lying = at(0, 0, 30) * Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX());
  EXPECT_NEAR(solid_distance(Solid::make_cylinder(10, 40), lying, slab(), slab_at(0)), 20, 1e-6);
  // Beside a box (edges 20, 40, 60 centred at the origin): a sphere 30 mm out along x.
  EXPECT_NEAR(solid_distance(Solid::make_capsule({{40, 0, 0}, {40, 0, 0}, 5}), I,
                             Solid::make_box(Eigen::Vector3d(20, 40, 60)), I),
              40 - 10 - 5, 1e-6);
  // A triangle mesh (two triangles: the square [0, 100]^2 at z = 0) below a capsule.
  auto square = std::make_shared<CollisionMesh>();
  square->vertices = {{0, 0, 0}, {100, 0, 0}, {100, 100, 0}, {0, 100, 0}};
  square->triangles = {{0, 1, 2}, {0, 2, 3}};
  EXPECT_NEAR(solid_distance(Solid::make_capsule({{30, 40, 12}, {60, 70, 25}, 2}), I,
                             Solid::make_mesh(square), I),
              10, 1e-6);
}

TEST(Collision, InvalidSolidsAreRefused) {
  CollisionScene scene;
  EXPECT_THROW(scene.add(Solid::make_capsule({{0, 0, 0}, {1, 0, 0}, 0}), Eigen::Isometry3d::Identity()),
               std::invalid_argument);
  EXPECT_THROW(scene.add(Solid::make_box(Eigen::Vector3d(1, -1, 1)), Eigen::Isometry3d::Identity()),
               std::invalid_argument);
  auto broken = std::make_shared<CollisionMesh>();
  broken->vertices = {{0, 0, 0}};
  broken->triangles = {{0, 1, 2}};
  EXPECT_THROW(scene.add(Solid::make_mesh(broken), Eigen::Isometry3d::Identity()), std::invalid_argument);
}

TEST(LinkFrames, TheLastIsTheFlangeAndTheWristFramesSitAtTheWristCentre) {
  const Robot robot = test::paper_robot();
  std::mt19937 random(3);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int trial = 0; trial < 50; ++trial) {
    const Joints q{u(random), u(random), u(random), u(random), u(random), u(random)};
    const auto frames = link_frames(robot, q);
    const Eigen::Isometry3d flange = forward_kinematics(robot, q);
    EXPECT_LT((frames[5].matrix() - flange.matrix()).norm(), 1e-9);
    const Eigen::Vector3d centre = flange.translation() - robot.opw.c4 * flange.linear().col(2);
    EXPECT_LT((frames[3].translation() - centre).norm(), 1e-9);
    EXPECT_LT((frames[4].translation() - centre).norm(), 1e-9);
    // Axis 2 turns with joint 1 only: at (a1, 0, c1) turned by the model's q1.
    const double m1 = q[0];
    EXPECT_LT((frames[1].translation() - Eigen::Vector3d(150 * std::cos(m1), 150 * std::sin(m1), 300)).norm(), 1e-9);
    EXPECT_NEAR((frames[2].translation() - frames[1].translation()).norm(), 260, 1e-9);
  }
}

TEST(LinkFrames, UrFramesEndAtTheFlange) {
  Robot ur;
  ur.name = "ur5e";
  ur.kinematic_class = KinematicClass::ur;
  ur.ur = {162.5, -425, -392.2, 133.3, 99.7, 99.6};
  std::mt19937 random(5);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int trial = 0; trial < 50; ++trial) {
    const Joints q{u(random), u(random), u(random), u(random), u(random), u(random)};
    const auto frames = link_frames(ur, q);
    EXPECT_LT((frames[5].matrix() - forward_kinematics(ur, q).matrix()).norm(), 1e-9);
    EXPECT_NEAR(frames[0].translation().z(), 162.5, 1e-9);  // the shoulder, d1 above the base
    EXPECT_NEAR((frames[2].translation() - frames[1].translation()).norm(), 392.2, 1e-9);
  }
}

// The paper arm with one capsule per link along its kinematic lengths (radius 20 each), so the
// distances below follow from the lengths: link 1 the column (0, 0, 0)-(0, 0, 300) and the
// shoulder to (150, 0, 300); link 2 the upper arm, (0, 0, 0)-(0, 0, 260) in its frame; link 3
// the forearm to 40 mm short of the wrist centre; link 4 the last 40 mm; links 5 and 6 a sphere
// at the wrist centre and a capsule behind the flange.
Robot capsule_arm() {
  Robot robot = test::paper_robot();
  robot.collision = {{{{0, 0, 0}, {0, 0, 300}, 20}, {{0, 0, 300}, {150, 0, 300}, 20}},
                     {{{0, 0, 0}, {0, 0, 260}, 20}},
                     {{{0, 0, 0}, {-60, 0, 0}, 20}, {{-60, 0, 0}, {-60, 0, 220}, 20}},
                     {{{0, 0, -40}, {0, 0, 0}, 20}},
                     {{{0, 0, 0}, {0, 0, 0}, 20}},
                     {{{0, 0, -100}, {0, 0, -20}, 20}}};
  return robot;
}

TEST(ArmCollision, AFoldedElbowPutsTheWristIntoTheUpperArm) {
  // Model q3 = 180 deg (robot q3 = 90): the forearm folded back down along the upper arm. The
  // wrist centre lands at the shoulder's height: axis 3 at (150, 0, 560), the wrist offset
  // (a2, 0, c3) = (-60, 0, 260) turned half a turn about y is (60, 0, -260): (210, 0, 300), 60 mm
  // from the upper arm's axis (x = 150) and from the shoulder capsule's end (150, 0, 300).
  const Robot robot = capsule_arm();
  ArmCollisionChecker checker(robot, Eigen::Isometry3d::Identity(), {}, {}, {});
  const Joints folded{0, 0, 90 * kDeg, 0, 0, 0};
  const auto contacts = checker.check(folded, "folded");
  auto distance_of = [&](const std::string& a, const std::string& b) {
    for (const PairClearance& p : checker.pairs()) {
      if (p.a == a && p.b == b) return p.min_distance_mm;
    }
    ADD_FAILURE() << "no pair " << a << "/" << b;
    return 0.0;
  };
  // Link 5 (the sphere of radius 20 at the wrist centre) against link 2 (radius 20): 60 - 40.
  EXPECT_NEAR(distance_of("link2", "link5"), 20, 1e-6);
  EXPECT_NEAR(distance_of("link1", "link5"), 20, 1e-6);
  // Link 4 runs from the wrist centre 40 mm up the folded forearm: (210, 0, 300)-(210, 0, 340).
  EXPECT_NEAR(distance_of("link2", "link4"), 20, 1e-6);
  // With the default 5 mm clearance these are clear; fold further and they meet.
  EXPECT_TRUE(contacts.empty());
  ArmCollisionChecker tight(robot, Eigen::Isometry3d::Identity(), {}, {}, {});
  // Model q3 = 180 + 10 deg turns the forearm past the upper arm: the wrist centre swings toward
  // the upper arm's axis.
  const auto folded_more = tight.check({0, 0, 100 * kDeg, 0, 0, 0}, "folded more");
  bool upper_arm_hit = false;
  for (const Contact& c : folded_more) {
    const PairClearance& p = tight.pairs()[static_cast<std::size_t>(c.pair)];
    if (p.a == "link2" && (p.b == "link4" || p.b == "link5")) upper_arm_hit = true;
  }
  EXPECT_TRUE(upper_arm_hit);
}

TEST(ArmCollision, ALinkOverATableIsItsHeightAboveTheTopLessItsRadius) {
  const Robot robot = capsule_arm();
  // Arm stretched forward and level (model q2 = 90 deg, q3 = 0 deg - robot q3 = -90): axis 3 at
  // (410, 0, 300), the forearm along x at z = 300 + 60 (a2 = -60 along the turned x is up).
  const Joints q{0, 90 * kDeg, -90 * kDeg, 0, 0, 0};
  const auto frames = link_frames(robot, q);
  ASSERT_NEAR(frames[2].translation().x(), 410, 1e-9);
  const double top = 200;
  // The slab from x = 100 to 2100: link 1's column (x = 0, radius 20) stays 80 mm off its edge.
  std::vector<CellObject> cell = {{"table", slab(), at(1100, 0, top - 20), 0, false}};
  ArmCollisionChecker checker(robot, Eigen::Isometry3d::Identity(), {}, cell, {});
  checker.check(q, "level");
  for (const PairClearance& p : checker.pairs()) {
    if (p.b != "table") continue;
    if (p.a == "link2") {
      // The upper arm lies along x from (150, 0, 300) to (410, 0, 300): 300 - 20 - top.
      EXPECT_NEAR(p.min_distance_mm, 300 - 20 - top, 1e-6);
    }
    if (p.a == "link3") {
      // The elbow piece from axis 3 to (410, 0, 360): its lowest end is axis 3 at z = 300.
      EXPECT_NEAR(p.min_distance_mm, 300 - 20 - top, 1e-6);
    }
  }
  // Raise the table through the forearm: refused with the pair named.
  // Its top at 350: through the elbow piece (z 300 to 360) and into the forearm tube (z 340 to 380).
  std::vector<CellObject> high = {{"table", slab(), at(1100, 0, 350 - 20), 0, false}};
  ArmCollisionChecker through(robot, Eigen::Isometry3d::Identity(), {}, high, {});
  bool forearm_in_table = false;
  for (const Contact& c : through.check(q, "level")) {
    const PairClearance& p = through.pairs()[static_cast<std::size_t>(c.pair)];
    if (p.a == "link3" && p.b == "table") forearm_in_table = c.distance_mm == 0;
  }
  EXPECT_TRUE(forearm_in_table);
}

TEST(ArmCollision, SkippedQueriesNeverHideAContactAndTheMinimumStaysWithinTheSlack) {
  // Sweep joint 1 over a slab: the pair's distance changes with the pose; the pruned checker's
  // nearest approach equals the one of a checker asked pose by pose, to the report's slack.
  const Robot robot = capsule_arm();
  std::vector<CellObject> cell = {{"slab", slab(), at(0, 0, -20 + 100), 0, false}};
  ArmCollisionChecker swept(robot, Eigen::Isometry3d::Identity(), {}, cell, {});
  double exact = INFINITY;
  for (int k = 0; k <= 200; ++k) {
    const Joints q{k * 0.5 * kDeg, 60 * kDeg, -30 * kDeg + k * 0.2 * kDeg, 0, 40 * kDeg, 0};
    swept.check(q, "k");
    ArmCollisionChecker fresh(robot, Eigen::Isometry3d::Identity(), {}, cell, {});
    fresh.check(q, "k");
    for (const PairClearance& p : fresh.pairs()) exact = std::min(exact, p.min_distance_mm);
  }
  double pruned = INFINITY;
  for (const PairClearance& p : swept.pairs()) pruned = std::min(pruned, p.min_distance_mm);
  EXPECT_GE(pruned, exact - 1e-9);
  // Within the slack: 0.1 mm plus a tenth of the distance beyond the 5 mm clearance.
  EXPECT_LE(pruned, exact + 0.1 + 0.1 * std::max(0.0, exact - 5));
  // 21 pairs of solids (links 1 and 3 have two capsules each: 8 against the slab, 13 of the
  // arm against itself) at 201 poses: the bounds spared some of the exact queries.
  EXPECT_LT(swept.distance_queries(), 201 * 21);
}

TEST(ArmCollision, TheMarginAndMovedObjectsForAPlacementSearch) {
  // Folded as above: the nearest pairs are 20 mm apart, the margin 20 - 5. A slab far below does
  // not change that; moved up to z = 95 it cuts link 1's column (0 to 300 mm high): 0 - 5.
  const Robot robot = capsule_arm();
  std::vector<CellObject> cell = {{"slab", slab(), slab_at(-1000), 0, false}};
  ArmCollisionChecker checker(robot, Eigen::Isometry3d::Identity(), {}, cell, {});
  const Joints folded{0, 0, 90 * kDeg, 0, 0, 0};
  EXPECT_NEAR(checker.margin_mm(folded), 15, 1e-6);
  checker.move_object(0, slab_at(95));
  EXPECT_NEAR(checker.margin_mm(folded), -5, 1e-9);
  checker.move_object(0, slab_at(-1000));
  EXPECT_NEAR(checker.margin_mm(folded), 15, 1e-6);
  EXPECT_TRUE(checker.pairs().front().where.empty());  // margin_mm records nothing
}

}  // namespace
}  // namespace solepath::kinematics
