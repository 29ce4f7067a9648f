// OPW forward and inverse kinematics: round-trip properties for every preset, the published
// KR 6 R700 check value, the paper's own geometric IK, and the order of the 8 solutions.
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <optional>
#include <random>

#include "solepath/kinematics/robot.hpp"
#include "solepath/kinematics/rotation.hpp"
#include "test_common.hpp"
#include "ik_checks.hpp"
#include "test_robots.hpp"

namespace solepath::kinematics {
namespace {

using solepath::test::angle_difference;
namespace tol = solepath::test::tol;
constexpr double pi = std::numbers::pi;

using solepath::test::is_valid;
using solepath::test::max_joint_difference;

// Distances from the three singularities of an OPW arm, for skipping near-singular samples.
struct Singularity {
  double wrist;     // |sin q5| of the model
  double shoulder;  // wrist centre's distance from axis 1 beyond the lateral offset, mm
  double elbow;     // |sin gamma|, gamma the elbow angle (stretched or folded arm at 0)
};

Singularity singularity(const Robot& robot, const Joints& q) {
  const Joints m = to_model_joints(robot, q);
  const Eigen::Isometry3d T = forward_kinematics(robot, q);
  const Eigen::Vector3d c = T.translation() - robot.opw.c4 * T.linear().col(2);
  const double rho2 = c.x() * c.x() + c.y() * c.y();
  return {std::abs(std::sin(m[4])), std::sqrt(std::max(rho2 - robot.opw.b * robot.opw.b, 0.0)),
          std::abs(std::sin(m[2] + std::atan2(robot.opw.a2, robot.opw.c3)))};
}

TEST(Opw, ForwardInverseForwardRoundTripForEveryPreset) {
  for (const Robot& robot : solepath::test::formats_robots()) {
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> angle(-pi, pi);
    int checked = 0, skipped = 0;
    for (int sample = 0; sample < 2000; ++sample) {
      Joints q;
      for (double& v : q) v = angle(rng);
      const Singularity s = singularity(robot, q);
      if (s.wrist < 1e-3 || s.shoulder < 1.0 || s.elbow < 1e-3) {
        ++skipped;  // near a singularity the inverse is ill-conditioned by nature
        continue;
      }
      const Eigen::Isometry3d T = forward_kinematics(robot, q);
      const auto solutions = inverse_kinematics(robot, T);
      int valid = 0;
      for (int i = 0; i < 8; ++i) {
        if (!is_valid(solutions[i])) continue;
        ++valid;
        const Eigen::Isometry3d T_back = forward_kinematics(robot, solutions[i]);
        ASSERT_LT((T_back.translation() - T.translation()).norm(), tol::fk_ik_mm)
            << robot.name << " sample " << sample << " solution " << i;
        ASSERT_LT(rotation_angle_between(T_back.linear(), T.linear()), tol::fk_ik_rad)
            << robot.name << " sample " << sample << " solution " << i;
        EXPECT_EQ(configuration_index(robot, solutions[i]), i)
            << robot.name << " sample " << sample << " solution " << i;
        for (double v : solutions[i]) {
          EXPECT_GT(v, -pi - 1e-15);
          EXPECT_LE(v, pi);
        }
      }
      // The configuration the joints came from is among the solutions, and it is q itself.
      const int own = configuration_index(robot, q);
      ASSERT_TRUE(is_valid(solutions[own])) << robot.name << " sample " << sample;
      EXPECT_LT(max_joint_difference(solutions[own], q), tol::joint_rad)
          << robot.name << " sample " << sample << " configuration " << own;
      EXPECT_GE(valid, 2);
      ++checked;
    }
    EXPECT_GT(checked, 1500) << robot.name << " skipped " << skipped;
  }
}

TEST(Opw, PublishedKr6R700CheckValue) {
  // FORMATS.md: all six joints at 0.2 rad, flange pose printed to 7 significant digits, and the
  // model's value to 8 decimals.
  const Robot robot = solepath::test::formats_robots()[2];
  ASSERT_EQ(robot.name, "kuka_kr6_r700");
  const Eigen::Isometry3d T = forward_kinematics(robot, {0.2, 0.2, 0.2, 0.2, 0.2, 0.2});
  EXPECT_LT((T.translation() - Eigen::Vector3d(734.1169, -152.0347, 182.639)).norm(),
            tol::published_7_digits_mm);
  EXPECT_LT((T.translation() - Eigen::Vector3d(734.11693897, -152.03465213, 182.63900666)).norm(),
            tol::fk_ik_mm);
  Eigen::Matrix3d R_published;
  R_published << -0.5965795, 0.000371195, 0.8025539, -0.2724458, 0.9405218, -0.202958, -0.7548948,
      -0.3397331, -0.5609949;
  // The printed matrix is orthonormal only to its 7 digits; compare with its nearest rotation.
  const Eigen::Quaterniond q_published(R_published);
  EXPECT_LT(rotation_angle_between(q_published.normalized().toRotationMatrix(), T.linear()),
            tol::published_7_digits_rad);
}

// ---- The paper's robot (PAPER.md Table 1) and its own geometric IK, Eqs. (13)-(18) ----------
// Written independently of opw.cpp: standard Denavit-Hartenberg frames and the paper's formulas,
// with the errata fixed (atan2 throughout, both shoulder solutions, theta5 from atan2 with the
// root, O2C = sqrt(a3^2 + d4^2)).
struct PaperArm {
  double a1 = 150, d1 = 300, a2 = 260, a3 = 60, d4 = 260, d7 = 195;
};

using solepath::test::dh;

// DH table consistent with the paper's R03 (Eq. 16) and R36 = Rz(t4) Ry(t5) Rz(t6) (Eq. 18).
Eigen::Isometry3d paper_fk(const PaperArm& p, const Joints& t) {
  const Eigen::Matrix4d T = dh(t[0], p.d1, p.a1, pi / 2) * dh(t[1], 0, p.a2, 0) *
                            dh(t[2], 0, p.a3, pi / 2) * dh(t[3], p.d4, 0, -pi / 2) *
                            dh(t[4], 0, 0, pi / 2) * dh(t[5], p.d7, 0, 0);
  Eigen::Isometry3d result;
  result.matrix() = T;
  return result;
}

std::vector<Joints> paper_ik(const PaperArm& p, const Eigen::Isometry3d& T) {
  std::vector<Joints> out;
  const Eigen::Matrix3d R = T.linear();
  const Eigen::Vector3d C = T.translation() - p.d7 * R.col(2);  // wrist point
  const double O2C = std::sqrt(p.a3 * p.a3 + p.d4 * p.d4);      // erratum: a3, not a2
  const double O1O2 = p.a2;
  for (int shoulder = 0; shoulder < 2; ++shoulder) {
    // Eq. (13) with atan2; the second shoulder solution theta1 + pi reaches back (r < 0).
    const double theta1 = std::atan2(C.y(), C.x()) + (shoulder ? pi : 0);
    const double r = (shoulder ? -1 : 1) * std::hypot(C.x(), C.y());
    const double O1C = std::hypot(r - p.a1, C.z() - p.d1);
    const double D = (O1O2 * O1O2 + O1C * O1C - O2C * O2C) / (2 * O1O2 * O1C);
    const double E = (O1C * O1C - O1O2 * O1O2 - O2C * O2C) / (2 * O1O2 * O2C);
    if (std::abs(D) > 1 || std::abs(E) > 1) continue;
    for (double sign : {1.0, -1.0}) {
      // Eq. (14) and the theta3 formula with the same choice of root.
      const double theta2 =
          std::atan2(C.z() - p.d1, r - p.a1) + std::atan2(sign * std::sqrt(1 - D * D), D);
      const double theta3 = std::atan2(p.d4, p.a3) - std::atan2(sign * std::sqrt(1 - E * E), E);
      const double c1 = std::cos(theta1), s1 = std::sin(theta1);
      const double c23 = std::cos(theta2 + theta3), s23 = std::sin(theta2 + theta3);
      Eigen::Matrix3d R03_T;  // Eq. (16), the transpose of 0R3
      R03_T << c1 * c23, s1 * c23, s23, s1, -c1, 0, c1 * s23, s1 * s23, -c23;
      const Eigen::Matrix3d S = R03_T * R;
      for (double wrist : {1.0, -1.0}) {
        // Eq. (18) with theta5 = atan2(+-sqrt(s13^2 + s23^2), s33) (erratum).
        const double theta4 = std::atan2(wrist * S(1, 2), wrist * S(0, 2));
        const double theta5 = std::atan2(wrist * std::hypot(S(0, 2), S(1, 2)), S(2, 2));
        const double theta6 = std::atan2(wrist * S(2, 1), -wrist * S(2, 0));
        out.push_back({theta1, theta2, theta3, theta4, theta5, theta6});
      }
    }
  }
  return out;
}

// The paper's joint angles in the paper2014 preset's robot convention: theta2 is measured from
// the horizontal (preset: from the vertical, positive forward), theta3 = 0 puts the forearm at
// right angles to the upper arm (preset: the same, with the opposite sense), and the paper's
// wrist frame 3 is the OPW arm frame turned half a turn about the forearm.
Joints paper_to_robot(const Joints& t) {
  return {t[0], pi / 2 - t[1], -t[2], t[3] + pi, t[4], t[5]};
}

TEST(Opw, PaperRobotAgreesWithThePapersOwnGeometricIk) {
  const Robot robot = solepath::test::paper_robot();
  const PaperArm arm;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-pi, pi);
  int checked = 0;
  for (int sample = 0; sample < 1000; ++sample) {
    Joints theta;
    for (double& v : theta) v = angle(rng);
    const Joints q = paper_to_robot(theta);
    const Singularity s = singularity(robot, q);
    if (s.wrist < 1e-3 || s.shoulder < 1.0 || s.elbow < 1e-3) continue;

    // Same arm: the paper's DH chain and the OPW model give the same flange pose.
    const Eigen::Isometry3d T = paper_fk(arm, theta);
    const Eigen::Isometry3d T_opw = forward_kinematics(robot, q);
    ASSERT_LT((T.translation() - T_opw.translation()).norm(), tol::fk_ik_mm) << "sample " << sample;
    ASSERT_LT(rotation_angle_between(T.linear(), T_opw.linear()), tol::fk_ik_rad)
        << "sample " << sample;

    // Same solutions: every one of the paper's is one of ours, and the counts agree.
    const auto ours = inverse_kinematics(robot, T);
    const std::vector<Joints> papers = paper_ik(arm, T);
    int valid_ours = 0;
    for (const Joints& sol : ours) valid_ours += is_valid(sol);
    EXPECT_EQ(int(papers.size()), valid_ours) << "sample " << sample;
    for (const Joints& t : papers) {
      const Eigen::Isometry3d T_paper = paper_fk(arm, t);
      ASSERT_LT((T_paper.translation() - T.translation()).norm(), tol::fk_ik_mm)
          << "sample " << sample;
      ASSERT_LT(rotation_angle_between(T_paper.linear(), T.linear()), tol::fk_ik_rad);
      const Joints mapped = paper_to_robot(t);
      double nearest = 1e9;
      for (const Joints& sol : ours) {
        if (is_valid(sol)) nearest = std::min(nearest, max_joint_difference(sol, mapped));
      }
      EXPECT_LT(nearest, tol::joint_rad) << "sample " << sample;
    }
    ++checked;
  }
  EXPECT_GT(checked, 700);
}

TEST(Opw, PaperGeometryNeedsNegativeA2) {
  // The sign of a2 is a convention of OPW; only a2 = -60 reproduces the paper's arm, whose elbow
  // offset a3 points up when the forearm points forward (see docs/robots.md).
  Robot wrong = solepath::test::paper_robot();
  wrong.opw.a2 = +60;
  const Joints theta{0.3, 1.0, 0.2, 0.4, 0.8, -0.5};
  const Eigen::Isometry3d T = paper_fk(PaperArm{}, theta);
  EXPECT_GT(
      (forward_kinematics(wrong, paper_to_robot(theta)).translation() - T.translation()).norm(),
      10.0);
  EXPECT_LT(
      (forward_kinematics(solepath::test::paper_robot(), paper_to_robot(theta)).translation() -
       T.translation())
          .norm(),
      tol::fk_ik_mm);
}

TEST(Opw, EightDistinctSolutionsInTheDocumentedOrder) {
  const Robot robot = solepath::test::paper_robot();
  // Wrist centre 200 mm from axis 1 (beyond axis 2 at a1 = 150) and close enough for the
  // back-reaching solutions to exist too.
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = from_zyx({0.4, 0.3, -2.8});
  T.translation() = Eigen::Vector3d(160, 120, 420) + 195 * T.linear().col(2);
  const auto solutions = inverse_kinematics(robot, T);
  for (int i = 0; i < 8; ++i) {
    ASSERT_TRUE(is_valid(solutions[i])) << "solution " << i;
    EXPECT_EQ(configuration_index(robot, solutions[i]), i);
    const Eigen::Isometry3d T_back = forward_kinematics(robot, solutions[i]);
    EXPECT_LT((T_back.translation() - T.translation()).norm(), tol::fk_ik_mm);
    EXPECT_LT(rotation_angle_between(T_back.linear(), T.linear()), tol::fk_ik_rad);
    for (int j = 0; j < i; ++j) {
      EXPECT_GT(max_joint_difference(solutions[i], solutions[j]), 0.1) << i << " vs " << j;
    }
  }
  for (int base : {0, 2, 4, 6}) {
    // Wrist flip: q1..q3 equal, q4 and q6 half a turn apart, q5 negated.
    const Joints& a = solutions[base];
    const Joints& b = solutions[base + 1];
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(angle_difference(a[i], b[i]), 0, tol::joint_rad);
    EXPECT_NEAR(std::abs(angle_difference(a[3], b[3])), pi, tol::joint_rad);
    EXPECT_NEAR(angle_difference(a[4], -b[4]), 0, tol::joint_rad);
    EXPECT_NEAR(std::abs(angle_difference(a[5], b[5])), pi, tol::joint_rad);
    EXPECT_GE(a[4], 0.0);  // no flip: q5 in [0, pi] (offset 0, sign +1 on this robot)
  }
  for (int i : {0, 1, 2, 3}) {
    // Shoulder: with b = 0 the back solutions turn axis 1 half a turn.
    EXPECT_NEAR(std::abs(angle_difference(solutions[i][0], solutions[i + 4][0])), pi,
                tol::joint_rad);
  }
  // Elbow up has axis 3 above the line from axis 2 to the wrist centre.
  for (int i : {0, 2, 4, 6}) {
    const Joints m = to_model_joints(robot, solutions[i]);
    const Eigen::Vector3d elbow =
        Eigen::AngleAxisd(m[0], Eigen::Vector3d::UnitZ()) *
        Eigen::Vector3d(150 + 260 * std::sin(m[1]), 0, 300 + 260 * std::cos(m[1]));
    const Eigen::Vector3d shoulder =
        Eigen::AngleAxisd(m[0], Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(150, 0, 300);
    const Eigen::Vector3d wrist = T.translation() - 195 * T.linear().col(2);
    const double t = (elbow - shoulder).dot(wrist - shoulder) / (wrist - shoulder).squaredNorm();
    const double height_above_line = elbow.z() - (shoulder + t * (wrist - shoulder)).z();
    if (i == 0 || i == 4) {
      EXPECT_GT(height_above_line, 0) << "solution " << i;
    } else {
      EXPECT_LT(height_above_line, 0) << "solution " << i;
    }
  }
}

TEST(Opw, UnreachablePoseGivesNanRows) {
  for (const Robot& robot : solepath::test::formats_robots()) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(10000, 0, 0);
    for (const Joints& q : inverse_kinematics(robot, T)) {
      for (double v : q) EXPECT_TRUE(std::isnan(v)) << robot.name;
    }
  }
}

TEST(Opw, ConfigurationNames) {
  EXPECT_EQ(configuration_name(0), "front/up/noflip");
  EXPECT_EQ(configuration_name(3), "front/down/flip");
  EXPECT_EQ(configuration_name(4), "back/up/noflip");
  EXPECT_EQ(configuration_name(7), "back/down/flip");
  EXPECT_EQ(configuration_name(8), "none");
}

TEST(Opw, WrapAngle) {
  EXPECT_DOUBLE_EQ(wrap_angle(pi), pi);
  EXPECT_DOUBLE_EQ(wrap_angle(-pi), pi);
  EXPECT_NEAR(wrap_angle(3 * pi / 2), -pi / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(-7.0), -7.0 + 2 * pi, 1e-15);
}

TEST(RobotValidate, NamesTheField) {
  Robot robot = solepath::test::paper_robot();
  EXPECT_NO_THROW(robot.validate());
  auto message = [](const Robot& r) {
    try {
      r.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  Robot bad = robot;
  bad.lower[1] = bad.upper[1];
  EXPECT_NE(message(bad).find("lower_deg[1] = 120"), std::string::npos) << message(bad);
  bad = robot;
  bad.signs[3] = 2;
  EXPECT_NE(message(bad).find("signs[3] = 2"), std::string::npos) << message(bad);
  bad = robot;
  bad.max_speed[5] = 0;
  EXPECT_NE(message(bad).find("max_speed_deg_s[5] = 0"), std::string::npos) << message(bad);
  bad = robot;
  bad.max_accel[0] = -1;
  EXPECT_NE(message(bad).find("max_accel_deg_s2[0]"), std::string::npos) << message(bad);
  bad = robot;
  bad.opw.c2 = 0;
  EXPECT_NE(message(bad).find("opw.c2 = 0"), std::string::npos) << message(bad);
  bad = robot;
  bad.vendor = "yaskawa";
  EXPECT_NE(message(bad).find("vendor = 'yaskawa'"), std::string::npos) << message(bad);
  bad = robot;
  bad.name = "";
  EXPECT_NE(message(bad).find("name"), std::string::npos) << message(bad);
  bad = robot;
  bad.upper[2] = std::nan("");
  EXPECT_NE(message(bad).find("upper_deg[2]"), std::string::npos) << message(bad);
}


// ---- Accuracy over 100,000 seeded poses per preset, singular neighbourhoods included --------
namespace accuracy {

struct Worst {
  double mm = 0, rad = 0, own_joint_rad = 0;
  int poses = 0, solutions = 0, own_missing = 0, order_wrong = 0, regular = 0;
  Joints worst_q{};  // a reproducer of the largest FK(IK) error
  int worst_kind = -1, worst_solution = -1;
};

using solepath::test::to_sci;
using solepath::test::to_text;

// Joints of a sample: uniform, or placed in one singularity's neighbourhood (distance 10^-u rad
// for u uniform in [0, 12], or exactly on it) - wrist (model q5 at 0 or pi), elbow (stretched or
// folded arm) or shoulder (wrist centre over axis 1, beyond the lateral offset).
Joints sample_joints(const Robot& robot, std::mt19937& rng, int kind) {
  std::uniform_real_distribution<double> angle(-pi, pi), exponent(0, 12), unit(0, 1);
  Joints m;
  for (double& v : m) v = angle(rng);
  auto near = [&](double at) {
    const double e = unit(rng) < 0.05 ? 0.0 : std::pow(10.0, -exponent(rng));
    return at + (unit(rng) < 0.5 ? e : -e);
  };
  const OpwParameters& p = robot.opw;
  const double psi3 = std::atan2(p.a2, p.c3), k = std::hypot(p.a2, p.c3);
  if (kind == 1) m[4] = near(unit(rng) < 0.5 ? 0 : pi);
  if (kind == 2) m[2] = near((unit(rng) < 0.5 ? 0 : pi) - psi3);
  if (kind == 3) {
    // cx1 = a1 + c2 sin m2 + k sin(m2 + gamma) = 0: R sin(m2 + phi) = -a1.
    const double gamma = m[2] + psi3;
    const double A = p.c2 + k * std::cos(gamma), B = k * std::sin(gamma);
    const double R = std::hypot(A, B);
    if (std::abs(p.a1) <= R) m[1] = near(std::asin(-p.a1 / R) - std::atan2(B, A));
  }
  return from_model_joints(robot, m);
}

Worst check_preset(const Robot& robot, int count) {
  std::mt19937 rng(20240 + int(robot.name.size()));
  Worst w;
  for (int sample = 0; sample < count; ++sample) {
    const int kind = sample % 10 < 7 ? 0 : 1 + sample % 10 - 7;  // 70 % uniform, 10 % each
    Joints q = sample_joints(robot, rng, kind);
    for (double& v : q) v = wrap_angle(v);
    const Eigen::Isometry3d T = forward_kinematics(robot, q);
    const auto solutions = inverse_kinematics(robot, T);
    ++w.poses;
    for (int i = 0; i < 8; ++i) {
      if (!is_valid(solutions[i])) continue;
      ++w.solutions;
      const Eigen::Isometry3d T_back = forward_kinematics(robot, solutions[i]);
      const double mm = (T_back.translation() - T.translation()).norm();
      if (mm > w.mm) {
        w.worst_q = q;
        w.worst_kind = kind;
        w.worst_solution = i;
      }
      w.mm = std::max(w.mm, mm);
      w.rad = std::max(w.rad, rotation_angle_between(T_back.linear(), T.linear()));
    }
    // No pose dropped: the configuration the joints are in has its solution.
    const int own = configuration_index(robot, q);
    if (!is_valid(solutions[own])) {
      ++w.own_missing;
      continue;
    }
    const Singularity s = singularity(robot, q);
    if (kind == 0 && s.wrist > 1e-3 && s.shoulder > 1.0 && s.elbow > 1e-3) {
      // Complete and in order away from singularities: the sampled joints are the solution of
      // their configuration, and every solution is in its own configuration.
      ++w.regular;
      w.own_joint_rad = std::max(w.own_joint_rad, max_joint_difference(solutions[own], q));
      for (int i = 0; i < 8; ++i) {
        if (is_valid(solutions[i]) && configuration_index(robot, solutions[i]) != i) {
          ++w.order_wrong;
        }
      }
    }
  }
  return w;
}

}  // namespace accuracy

TEST(OpwAccuracy, HundredThousandPosesPerPresetIncludingSingularNeighbourhoods) {
  for (const Robot& robot : solepath::test::formats_robots()) {
    const accuracy::Worst w = accuracy::check_preset(robot, 100000);
    SCOPED_TRACE(robot.name + ": worst FK(IK) at joints " + accuracy::to_text(w.worst_q) +
                 " (sample kind " + std::to_string(w.worst_kind) + ", solution " +
                 std::to_string(w.worst_solution) + ")");
    EXPECT_EQ(w.poses, 100000);
    EXPECT_LT(w.mm, tol::fk_ik_mm);
    EXPECT_LT(w.rad, tol::fk_ik_rad);
    EXPECT_EQ(w.own_missing, 0);
    EXPECT_EQ(w.order_wrong, 0);
    EXPECT_LT(w.own_joint_rad, tol::joint_rad);
    EXPECT_GT(w.regular, 50000);
    RecordProperty(robot.name + "_worst_mm", accuracy::to_sci(w.mm));
    RecordProperty(robot.name + "_worst_rad", accuracy::to_sci(w.rad));
  }
}

TEST(OpwAccuracy, SolutionSetsAreCompleteAgainstSampledSolutions) {
  // Completeness: solutions found by an independent numerical solver from randomly sampled
  // starting joints must all be among the closed form's solutions of the pose.
  for (const Robot& robot : solepath::test::formats_robots()) {
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> angle(-pi, pi);
    int found = 0, checked_poses = 0;
    for (int sample = 0; sample < 60; ++sample) {
      Joints q;
      for (double& v : q) v = angle(rng);
      const Singularity s = singularity(robot, q);
      if (s.wrist < 0.05 || s.shoulder < 20 || s.elbow < 0.05) continue;  // well-conditioned only
      ++checked_poses;
      const Eigen::Isometry3d T = forward_kinematics(robot, q);
      found += solepath::test::expect_numerical_solutions_among(
          robot, T, inverse_kinematics(robot, T), rng, 24, "sample " + std::to_string(sample));
    }
    EXPECT_GT(checked_poses, 20) << robot.name;
    EXPECT_GT(found, 10 * checked_poses) << robot.name;  // the sampler does find solutions
  }
}

}  // namespace
}  // namespace solepath::kinematics
