// The rigid-body model (recursive Newton-Euler) against independent formulas: link frames derived
// backwards from the OPW forward kinematics (robot.hpp's definition of the link frames), the mass
// matrix and gravity from numerical Jacobians of those frames (Lagrange), the velocity terms from
// the Christoffel symbols of the mass matrix, a pendulum in closed form; and the rigid_body plant.
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Eigenvalues>

#include "solepath/kinematics/rotation.hpp"
#include "solepath/kinematics/stages.hpp"
#include "test_common.hpp"
#include "test_paths.hpp"
#include "test_robots.hpp"

namespace solepath::kinematics {
namespace {

namespace tol = solepath::test::tol;
constexpr double kGravity = 9.80665;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// Six links with unequal masses, off-axis centres and full inertia tensors.
std::vector<LinkInertia> some_links() {
  std::vector<LinkInertia> links(6);
  const double mass[6] = {8, 6.5, 5, 1.8, 0.9, 0.7};
  const double com[6][3] = {{60, 10, 150}, {5, -8, 120}, {-20, 6, 80},
                            {3, 2, -90},   {1, -4, 40},  {2, 3, -50}};
  for (int i = 0; i < 6; ++i) {
    links[i].mass_kg = mass[i];
    links[i].com_mm = Eigen::Vector3d(com[i][0], com[i][1], com[i][2]);
    const double s = 0.02 * mass[i];
    links[i].inertia_kg_m2 << 3 * s, 0.2 * s, -0.1 * s, 0.2 * s, 2.5 * s, 0.15 * s, -0.1 * s,
        0.15 * s, 1.5 * s;
    links[i].armature_kg_m2 = 0.1 * (6 - i);
  }
  return links;
}

Robot with_links(Robot robot) {
  robot.links = some_links();
  return robot;
}

/// Link frames (mm) from the flange pose backwards, by the definition in robot.hpp / dynamics.cpp:
/// R6 = R_flange, R5 = R6 Rz(-m6), R4 = R5 Ry(-m5), R3 = R4 Rz(-m4), R2 = R3 Ry(-m3),
/// R1 = R2 Ry(-m2); C = flange - c4 z6; o3 = C - R3 (a2, b, c3); o2 = o3 - R2 (0, 0, c2).
std::array<Eigen::Isometry3d, 6> frames_from_fk(const Robot& robot, const Joints& q) {
  const Joints m = to_model_joints(robot, q);
  const Eigen::Isometry3d F = forward_kinematics(robot, q);
  auto ry = [](double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); };
  auto rz = [](double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); };
  std::array<Eigen::Matrix3d, 6> R;
  R[5] = F.linear();
  R[4] = R[5] * rz(-m[5]);
  R[3] = R[4] * ry(-m[4]);
  R[2] = R[3] * rz(-m[3]);
  R[1] = R[2] * ry(-m[2]);
  R[0] = R[1] * ry(-m[1]);
  const OpwParameters& p = robot.opw;
  const Eigen::Vector3d C = F.translation() - p.c4 * R[5].col(2);
  const Eigen::Vector3d o3 = C - R[2] * Eigen::Vector3d(p.a2, p.b, p.c3);
  const Eigen::Vector3d o2 = o3 - R[1] * Eigen::Vector3d(0, 0, p.c2);
  const Eigen::Vector3d origins[6] = {Eigen::Vector3d::Zero(), o2, o3, C, C, F.translation()};
  std::array<Eigen::Isometry3d, 6> frames;
  for (int i = 0; i < 6; ++i) {
    frames[i] = Eigen::Isometry3d::Identity();
    frames[i].linear() = R[i];
    frames[i].translation() = origins[i];
  }
  return frames;
}

/// Lagrange: M = sum m Jv^T Jv + Jw^T I Jw (+ armature), gravity = sum m g dz/dq, with the
/// Jacobians from central differences of frames_from_fk.
void lagrange(const Robot& robot, const Joints& q, Matrix6& M, Joints& gravity) {
  const double h = 1e-6;
  M.setZero();
  gravity.fill(0);
  const auto frames = frames_from_fk(robot, q);
  for (int i = 0; i < 6; ++i) {
    const LinkInertia& link = robot.links[i];
    Eigen::Matrix<double, 3, 6> Jv, Jw;
    for (int k = 0; k < 6; ++k) {
      Joints qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      const auto fp = frames_from_fk(robot, qp)[i], fm = frames_from_fk(robot, qm)[i];
      Jv.col(k) = ((fp * link.com_mm) - (fm * link.com_mm)) * 1e-3 / (2 * h);
      const Eigen::Matrix3d W = (fp.linear() - fm.linear()) / (2 * h) * frames[i].linear().transpose();
      Jw.col(k) = Eigen::Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / 2;
    }
    const Eigen::Matrix3d I = frames[i].linear() * link.inertia_kg_m2 * frames[i].linear().transpose();
    M += link.mass_kg * Jv.transpose() * Jv + Jw.transpose() * I * Jw;
    for (int k = 0; k < 6; ++k) gravity[k] += link.mass_kg * kGravity * Jv(2, k);
  }
  for (int i = 0; i < 6; ++i) M(i, i) += robot.links[i].armature_kg_m2;
}

std::vector<Joints> random_joints(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-2.5, 2.5);
  std::vector<Joints> out(count);
  for (Joints& q : out)
    for (double& v : q) v = angle(rng);
  return out;
}

TEST(RigidBody, MassMatrixAndGravityAgreeWithLagrange) {
  for (const Robot& bare : solepath::test::formats_robots()) {
    const Robot robot = with_links(bare);
    for (const Joints& q : random_joints(5, 7)) {
      Matrix6 M_expected;
      Joints g_expected;
      lagrange(robot, q, M_expected, g_expected);
      const Matrix6 M = rigid_body_mass_matrix(robot, q);
      EXPECT_LT((M - M_expected).cwiseAbs().maxCoeff(), 1e-6 * (1 + M.cwiseAbs().maxCoeff()))
          << robot.name << "\n" << M << "\n\n" << M_expected;
      EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), tol::exact_zero);
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6>(M).eigenvalues().minCoeff(), 0.0);
      const Joints g = rigid_body_inverse_dynamics(robot, q, Joints{}, Joints{});
      for (int k = 0; k < 6; ++k)
        EXPECT_NEAR(g[k], g_expected[k], 1e-6 * (1 + std::abs(g_expected[k]))) << robot.name << k;
    }
  }
}

TEST(RigidBody, VelocityTermsAreTheChristoffelSymbolsOfTheMassMatrix) {
  // c_i = sum_jk (dM_ij/dq_k - 1/2 dM_jk/dq_i) dq_j dq_k = ID(q, dq, 0) - ID(q, 0, 0).
  const Robot robot = with_links(solepath::test::formats_robots()[2]);  // KUKA: signs and offsets
  const double h = 1e-5;
  for (const Joints& q : random_joints(4, 11)) {
    std::array<Matrix6, 6> dM;
    for (int k = 0; k < 6; ++k) {
      Joints qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      dM[k] = (rigid_body_mass_matrix(robot, qp) - rigid_body_mass_matrix(robot, qm)) / (2 * h);
    }
    const Joints dq{0.7, -0.4, 0.9, 1.3, -0.8, 1.1};
    const Joints with = rigid_body_inverse_dynamics(robot, q, dq, Joints{});
    const Joints without = rigid_body_inverse_dynamics(robot, q, Joints{}, Joints{});
    for (int i = 0; i < 6; ++i) {
      double c = 0;
      for (int j = 0; j < 6; ++j)
        for (int k = 0; k < 6; ++k) c += (dM[k](i, j) - 0.5 * dM[i](j, k)) * dq[j] * dq[k];
      EXPECT_NEAR(with[i] - without[i], c, 1e-5 * (1 + std::abs(c))) << i;
    }
    // And the acceleration part is M ddq.
    const Joints ddq{0.3, 1.2, -0.6, 0.2, 0.9, -1.5};
    const Joints full = rigid_body_inverse_dynamics(robot, q, dq, ddq);
    const Matrix6 M = rigid_body_mass_matrix(robot, q);
    for (int i = 0; i < 6; ++i) {
      double m_ddq = 0;
      for (int k = 0; k < 6; ++k) m_ddq += M(i, k) * ddq[k];
      EXPECT_NEAR(full[i] - with[i], m_ddq, 1e-9 * (1 + std::abs(m_ddq))) << i;
    }
  }
}

TEST(RigidBody, PendulumOnTheUpperArm) {
  // One point mass m on link 2 at l along its z: gravity turns joint 2 on with m g l sin(m2), so
  // the joint holds -m g l sin(m2) (V = m g l cos(m2) up to a constant: tau = dV/dq), and
  // sees the inertia m l^2 (plus the armature); joints 4 to 6 feel nothing.
  Robot robot = solepath::test::paper_robot();
  robot.links.assign(6, LinkInertia{});
  const double m = 3, l = 0.2;  // kg, m
  robot.links[1].mass_kg = m;
  robot.links[1].com_mm = Eigen::Vector3d(0, 0, 1000 * l);
  for (double angle : {-1.0, 0.3, 1.2}) {
    Joints q{0.4, angle, 0.1, 0.2, 0.3, 0.4};
    const Joints tau = rigid_body_inverse_dynamics(robot, q, Joints{}, Joints{});
    EXPECT_NEAR(tau[1], -m * kGravity * l * std::sin(angle), 1e-12) << angle;
    EXPECT_NEAR(tau[0], 0, 1e-12);
    for (int j = 2; j < 6; ++j) EXPECT_NEAR(tau[j], 0, 1e-12);
    const Matrix6 M = rigid_body_mass_matrix(robot, q);
    EXPECT_NEAR(M(1, 1), m * l * l, 1e-12);
    // About axis 1 the mass sits at a1 + l sin(q2) from the axis.
    const double r = 0.150 + l * std::sin(angle);
    EXPECT_NEAR(M(0, 0), m * r * r, 1e-12);
  }
}

TEST(RigidBody, RequiresLinkMassesAndAnOpwArm) {
  const Robot bare = solepath::test::paper_robot();
  try {
    rigid_body_mass_matrix(bare, Joints{});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("paper2014 has no link masses"), std::string::npos)
        << e.what();
  }
  Robot ur = with_links(bare);
  ur.kinematic_class = KinematicClass::ur;
  EXPECT_THROW(rigid_body_mass_matrix(ur, Joints{}), std::runtime_error);
}

TEST(RigidBodyPlant, UnitInertiaWithoutGravityIsTheDoubleIntegrator) {
  // No masses, unit armature: M = I, no gravity, no coupling.
  Robot robot = solepath::test::paper_robot();
  robot.links.assign(6, LinkInertia{});
  for (LinkInertia& link : robot.links) link.armature_kg_m2 = 1;
  const JointPath path = solve_ik(solepath::test::circle_poses({420, 0, 200}, 92.6, 146, true),
                                  robot, Cell{}, IkOptions{});
  const Trajectory tr = plan_trajectory(path, robot, Cell{}, TrajectoryOptions{});
  SimulateOptions options;
  const TrackingResult di = simulate_tracking(tr, robot, Cell{}, options);
  options.plant = Plant::rigid_body;
  const TrackingResult rb = simulate_tracking(tr, robot, Cell{}, options);
  EXPECT_EQ(rb.plant, "rigid_body");
  EXPECT_EQ(rb.step_s, di.step_s);
  EXPECT_NEAR(rb.max_position_error_mm, di.max_position_error_mm, 1e-12);
  EXPECT_NEAR(rb.rms_position_error_mm, di.rms_position_error_mm, 1e-12);
}

TEST(RigidBodyPlant, HoldsItsPoseAndTracksWithFeedForward) {
  const Robot robot = with_links(solepath::test::paper_robot());
  // At rest on a constant reference: the integral term carries gravity from the start.
  const Joints home{0.1, 0.4, 0.2, 0.3, 0.8, -0.2};
  Trajectory still;
  for (double t : {0.0, 0.2, 0.4}) {
    TrajectoryPoint p;
    p.t = t;
    p.q = home;
    still.points.push_back(p);
  }
  SimulateOptions options;
  options.plant = Plant::rigid_body;
  const TrackingResult held = simulate_tracking(still, robot, Cell{}, options);
  EXPECT_LT(held.max_position_error_mm, 1e-9);
  EXPECT_LT(held.step_s, 0.001);  // light wrist links: substeps

  // Along the circle: the paper's PID alone lags behind gravity and inertia; the reference's
  // inverse dynamics as feed-forward removes that to the integration's error.
  const JointPath path = solve_ik(solepath::test::circle_poses({420, 0, 200}, 92.6, 146, true),
                                  robot, Cell{}, IkOptions{});
  TrajectoryOptions timing;  // faster than the paper, to keep the test short
  timing.speed_mm_s = 100;
  timing.ramp_accel_mm_s2 = 500;
  const Trajectory tr = plan_trajectory(path, robot, Cell{}, timing);
  const TrackingResult lag = simulate_tracking(tr, robot, Cell{}, options);
  options.feedforward = true;
  const TrackingResult ff = simulate_tracking(tr, robot, Cell{}, options);
  EXPECT_LT(ff.max_position_error_mm, 1e-6);
  EXPECT_LT(ff.max_orientation_error_deg, 1e-6);
  EXPECT_GT(lag.max_position_error_mm, 1e3 * ff.max_position_error_mm);
  RecordProperty("rigid_body_max_position_error_mm", std::to_string(lag.max_position_error_mm));
}

}  // namespace
}  // namespace solepath::kinematics
