// Stage simulate: the paper's filtered PID on the double integrator against the exact solution
// of the linear closed loop (matrix exponential) for step and ramp references, its poles, the
// error measures, the paper's start, and feed-forward.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

#include "solepath/kinematics/stages.hpp"
#include "test_common.hpp"
#include "test_paths.hpp"
#include "test_robots.hpp"

namespace solepath::kinematics {
namespace {

namespace tol = solepath::test::tol;
constexpr double pi = std::numbers::pi;

// A nonsingular pose of the paper robot to hold the other joints at.
constexpr Joints kHome{0.1, 0.4, 0.2, 0.3, 0.8, -0.2};

TrajectoryPoint point(double t, const Joints& q, Segment segment = Segment::process) {
  TrajectoryPoint p;
  p.t = t;
  p.q = q;
  p.segment = segment;
  return p;
}

// Joint 1 moves by delta over T seconds and then holds: rows at rest, so the reference is the
// minimum-jerk quintic r(t) = delta (10 u^3 - 15 u^4 + 6 u^5), u = t / T, then constant.
Trajectory one_joint_move(double delta, double T, double hold = 0) {
  Trajectory tr;
  Joints end = kHome;
  end[0] += delta;
  tr.points = {point(0, kHome), point(T, end)};
  if (hold > 0) tr.points.push_back(point(T + hold, end));
  return tr;
}

// The closed loop of one joint with its reference generator: y' = M y with
// y = [q, v, z, u, r, r', r'', r''', r'''', r''''']; the generator rows are left out (zero)
// when the reference holds still.
Eigen::Matrix<double, 10, 10> loop_matrix(double kp, double ki, double kd, double n,
                                          bool generator) {
  Eigen::Matrix<double, 10, 10> M = Eigen::Matrix<double, 10, 10>::Zero();
  M(0, 1) = 1;                // q' = v
  M(1, 3) = 1;                // v' = u
  M(2, 4) = 1, M(2, 0) = -1;  // z' = r - q
  M(3, 3) = -n;               // u' = n (-u + kp (r - q) + ki z + kd (r' - v))
  M(3, 4) = n * kp, M(3, 0) = -n * kp;
  M(3, 2) = n * ki;
  M(3, 5) = n * kd, M(3, 1) = -n * kd;
  if (generator) {
    for (int k = 4; k < 9; ++k) M(k, k + 1) = 1;
  }
  return M;
}

// Exact q(t) of joint 1 (from kHome) for one_joint_move(delta, T, ...).
double exact_step_q(double t, double delta, double T, double kp, double ki, double kd, double n) {
  Eigen::Matrix<double, 10, 1> y = Eigen::Matrix<double, 10, 1>::Zero();
  y(7) = 60 * delta / std::pow(T, 3);
  y(8) = -360 * delta / std::pow(T, 4);
  y(9) = 720 * delta / std::pow(T, 5);
  const Eigen::Matrix<double, 10, 10> moving = loop_matrix(kp, ki, kd, n, true);
  if (t <= T) return (Eigen::Matrix<double, 10, 10>(moving * t).exp() * y)(0);
  y = Eigen::Matrix<double, 10, 10>(moving * T).exp() * y;
  y(4) = delta;  // the reference holds: r = delta, its derivatives 0
  for (int k = 5; k < 10; ++k) y(k) = 0;
  return (Eigen::Matrix<double, 10, 10>(loop_matrix(kp, ki, kd, n, false) * (t - T)).exp() * y)(0);
}

// Exact q(t) - r(t) ... of the ramp r = w t from rest at q = 0.
double exact_ramp_error(double t, double w, double kp, double ki, double kd, double n) {
  Eigen::Matrix<double, 10, 1> y = Eigen::Matrix<double, 10, 1>::Zero();
  y(5) = w;
  const Eigen::Matrix<double, 10, 1> yt =
      Eigen::Matrix<double, 10, 10>(loop_matrix(kp, ki, kd, n, true) * t).exp() * y;
  return yt(4) - yt(0);
}

double worst_deviation_from_exact(const SimulateOptions& options, double delta, double T) {
  const TrackingResult r =
      simulate_tracking(one_joint_move(delta, T), solepath::test::paper_robot(), Cell{}, options);
  double worst = 0;
  for (const TrackingSample& s : r.samples) {
    const double exact =
        exact_step_q(s.t, delta, T, options.kp[0], options.ki[0], options.kd[0], options.filter_n);
    worst = std::max(worst, std::abs((s.q_sim[0] - kHome[0]) - exact));
  }
  return worst;
}

TEST(SimulateTracking, ConstantReferenceGivesZeroError) {
  Trajectory tr;
  tr.points = {point(0, kHome, Segment::approach), point(0.5, kHome), point(1.5, kHome),
               point(2, kHome, Segment::retract)};
  const TrackingResult r =
      simulate_tracking(tr, solepath::test::paper_robot(), Cell{}, SimulateOptions{});
  EXPECT_EQ(r.controller, "pid");
  EXPECT_EQ(r.plant, "double_integrator");
  EXPECT_LT(r.max_position_error_mm, tol::exact_zero);
  EXPECT_LT(r.rms_position_error_mm, tol::exact_zero);
  EXPECT_LT(r.max_orientation_error_deg, tol::exact_zero);
  EXPECT_EQ(r.settle_time_s, 0.0);
  EXPECT_EQ(r.min_tool_plane_angle_deg, 90.0);
  EXPECT_EQ(r.step_s, 0.001);
  // Decimated to 10 ms: 0, 0.01, ..., 2.0.
  ASSERT_EQ(r.samples.size(), 201u);
  EXPECT_NEAR(r.samples[1].t, 0.01, 1e-12);
  EXPECT_NEAR(r.samples.back().t, 2.0, 1e-12);
  EXPECT_FALSE(r.samples.front().process);
  EXPECT_TRUE(r.samples[100].process);
}

TEST(SimulateTracking, SmoothStepMatchesTheExactResponseOfTheLinearLoop) {
  // The paper's gains, N = 1000 /s; a slow move at 1 ms, and one close to a step (50 ms) at a
  // step as fine relative to its duration.
  for (double T : {1.0, 0.05}) {
    SimulateOptions options;
    options.step_s = 0.001 * T;
    const double delta = 0.2;
    const TrackingResult r = simulate_tracking(one_joint_move(delta, T, 2.0),
                                               solepath::test::paper_robot(), Cell{}, options);
    ASSERT_GT(r.samples.size(), 100u);
    for (const TrackingSample& s : r.samples) {
      const double u = std::min(1.0, s.t / T);
      EXPECT_NEAR(s.q_ref[0] - kHome[0], delta * (10 * std::pow(u, 3) - 15 * std::pow(u, 4) + 6 * std::pow(u, 5)),
                  tol::exact_zero)
          << "t " << s.t;
      const double exact = exact_step_q(s.t, delta, T, 3500, 150, 1000, 1000);
      EXPECT_NEAR(s.q_sim[0] - kHome[0], exact, tol::simulate_rk4_rad) << "T " << T << " t " << s.t;
      for (int j = 1; j < 6; ++j) EXPECT_EQ(s.q_sim[j], kHome[j]);
    }
    EXPECT_GT(r.max_position_error_mm, 0.0);  // the D term alone cannot keep up
  }
}

// Joint 1 at constant velocity w from t = 1 on, after a smooth run-up from rest over [0, 1].
Trajectory one_joint_ramp(double w, double until) {
  Trajectory tr;
  Joints q = kHome;
  TrajectoryPoint start = point(0, q, Segment::approach);
  tr.points.push_back(start);
  for (double t = 1; t <= until + 1e-9; t += 0.5) {
    q[0] = kHome[0] + w / 2 + w * (t - 1);  // the quintic from rest reaches w after w / 2
    TrajectoryPoint p = point(t, q);
    p.dq[0] = w;
    tr.points.push_back(p);
  }
  return tr;
}

TEST(SimulateTracking, PaperStartIsTheRampResponseOfTheLinearLoop) {
  // With paper_start the arm rests on the first process row while the reference already moves:
  // the response to a ramp. Feed-forward keeps the smooth run's own error at zero, so the start
  // transient is that ramp response alone.
  const double w = 0.1;  // rad/s
  const Trajectory tr = one_joint_ramp(w, 4);
  SimulateOptions options;
  options.paper_start = true;
  options.feedforward = true;
  // The velocity step excites the filter's fast poles fully (a smooth reference hardly does):
  // RK4 resolves them to about 1 % at 1 ms, so compare at 0.1 ms.
  options.step_s = 1e-4;
  options.record_period_s = 0.001;
  const TrackingResult r = simulate_tracking(tr, solepath::test::paper_robot(), Cell{}, options);
  ASSERT_FALSE(r.samples.empty());
  EXPECT_NEAR(r.samples.front().t, 1.0, 1e-12);
  for (const TrackingSample& s : r.samples) {
    const double e = exact_ramp_error(s.t - 1, w, 3500, 150, 1000, 1000);
    EXPECT_NEAR(s.q_ref[0] - s.q_sim[0], e, tol::simulate_rk4_rad) << "t " << s.t;
  }
  // The exact error on the simulation's own 0.1 ms grid (exact propagation by exp(M h)): its
  // peak, and the first sample after the last one at or above 5 % of it.
  const Eigen::Matrix<double, 10, 10> step =
      Eigen::Matrix<double, 10, 10>(loop_matrix(3500, 150, 1000, 1000, true) * 1e-4).exp();
  Eigen::Matrix<double, 10, 1> y = Eigen::Matrix<double, 10, 1>::Zero();
  y(5) = w;
  std::vector<double> exact{0.0};
  for (int k = 1; k <= 30000; ++k) {
    y = step * y;
    exact.push_back(std::abs(y(4) - y(0)));
  }
  const double peak = *std::max_element(exact.begin(), exact.end());
  double settle = 0;
  for (std::size_t k = 0; k + 1 < exact.size(); ++k) {
    if (exact[k] >= 0.05 * peak) settle = (k + 1) * 1e-4;
  }
  // A single joint moves, so the TCP error is the joint error times its lever: the same 5 %
  // crossing (a little under three time constants Kd/Kp: the slow mode has the opposite sign).
  EXPECT_NEAR(r.start_transient_settle_s, settle, 2e-4);
  EXPECT_NEAR(r.settle_time_s, settle, 2e-4);
  EXPECT_NEAR(r.start_transient_peak_mm, r.max_position_error_mm, 1e-6);
  EXPECT_GT(r.start_transient_peak_mm, 0.0);
  RecordProperty("settle_s", std::to_string(settle));
}

TEST(SimulateTracking, ErrorShrinksWithTheStepAndConverges) {
  // Against the exact response: a quarter of the step, far less error. (Below about 1e-10 rad
  // the exact solution itself is uncertain: the loop's stiffness, |M| ~ 1e6, costs digits.)
  // On a 1 s move RK4 at 1 ms is within the tolerance; a 0.2 s move shows the order above that
  // floor.
  SimulateOptions options;
  options.step_s = 1e-3;
  EXPECT_LT(worst_deviation_from_exact(options, 0.2, 1.0), tol::simulate_rk4_rad);
  const double coarse = worst_deviation_from_exact(options, 0.2, 0.2);
  options.step_s = 2.5e-4;
  const double fine = worst_deviation_from_exact(options, 0.2, 0.2);
  EXPECT_LT(fine, coarse / 4) << coarse << " " << fine;

  // Self-convergence: successive halvings of the step change the result ever less (fourth order
  // divides the change by 16; demand 8).
  const Trajectory tr = one_joint_move(0.2, 0.2);
  std::vector<std::vector<TrackingSample>> runs;
  for (double step : {1e-3, 5e-4, 2.5e-4}) {
    options.step_s = step;
    runs.push_back(simulate_tracking(tr, solepath::test::paper_robot(), Cell{}, options).samples);
  }
  double change[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    ASSERT_EQ(runs[k].size(), runs[k + 1].size());
    for (std::size_t i = 0; i < runs[k].size(); ++i) {
      ASSERT_NEAR(runs[k][i].t, runs[k + 1][i].t, tol::exact_zero);
      change[k] = std::max(change[k], std::abs(runs[k][i].q_sim[0] - runs[k + 1][i].q_sim[0]));
    }
  }
  EXPECT_LT(change[1], change[0] / 8) << change[0] << " " << change[1];
}

TEST(SimulateTracking, ClosedLoopPoleNearMinusKpOverKd) {
  // After the reference stops, the error decays with the slowest well-excited pole. With the
  // paper's joint-1 gains that is the root of Kd s^2 + Kp s + Ki near -Kp/Kd (-3.46 /s); the pole
  // near -Ki/Kp almost cancels for reference tracking. Measure the decay rate 0.5 to 1 s after
  // the reference comes to rest (rows at rest: constant from 0.5 s on).
  const Trajectory tr = one_joint_move(0.2, 0.5, 2.5);
  const TrackingResult r =
      simulate_tracking(tr, solepath::test::paper_robot(), Cell{}, SimulateOptions{});
  auto error_at = [&](double t) {
    for (const TrackingSample& s : r.samples) {
      if (std::abs(s.t - t) < 1e-9) return s.q_ref[0] - s.q_sim[0];
    }
    return std::nan("");
  };
  // The slow pole's part is nearly constant over 0.1 s, so differences 0.1 s apart suppress it.
  const double d1 = error_at(1.6) - error_at(1.5), d2 = error_at(2.1) - error_at(2.0);
  ASSERT_TRUE(std::isfinite(d1) && std::isfinite(d2));
  const double rate = std::log(std::abs(d2 / d1)) / 0.5;
  const double kp = 3500, ki = 150, kd = 1000;
  const double fast_root = (-kp - std::sqrt(kp * kp - 4 * kd * ki)) / (2 * kd);
  EXPECT_NEAR(rate, fast_root, tol::pole_rel * std::abs(fast_root)) << "rate " << rate;
  EXPECT_NEAR(fast_root, -kp / kd, tol::pole_rel * kp / kd);
  RecordProperty("decay_rate_per_s", std::to_string(rate));
}

JointPath paper_circle(const Robot& robot) {
  return solve_ik(solepath::test::circle_poses({420, 0, 200}, 92.6, 146, true), robot, Cell{},
                  IkOptions{});
}

Trajectory paper_timing(const JointPath& path, const Robot& robot) {
  TrajectoryOptions timing;
  timing.speed_mm_s = 0;
  timing.sample_time_s = 0.1;  // the paper's experiment: 146 x 0.1 s
  return plan_trajectory(path, robot, Cell{}, timing);
}

TEST(SimulateTracking, ErrorsAreTheTcpDifferencesOverTheProcessSegment) {
  const Robot robot = solepath::test::paper_robot();
  const Trajectory tr = paper_timing(paper_circle(robot), robot);
  const TrackingResult r = simulate_tracking(tr, robot, Cell{}, SimulateOptions{});
  ASSERT_FALSE(r.samples.empty());
  double worst_recorded = 0;
  Eigen::Vector3d worst_axis = Eigen::Vector3d::Zero();
  for (const TrackingSample& s : r.samples) {
    const Eigen::Isometry3d sim = forward_kinematics(robot, s.q_sim);
    const Eigen::Isometry3d ref = forward_kinematics(robot, s.q_ref);
    EXPECT_LT((s.planned_tcp_mm - ref.translation()).norm(), 1e-9);
    EXPECT_LT((s.position_error_mm - (sim.translation() - ref.translation())).norm(), 1e-9);
    const Eigen::Vector3d a = sim.linear().col(2), b = ref.linear().col(2);
    EXPECT_NEAR(s.orientation_error_deg, std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / pi, 1e-9);
    // The paper's view: the tool axis against the plane normal to the planned axis.
    // (|a.b| of two unit axes may round to just above 1 where they agree.)
    EXPECT_NEAR(s.tool_plane_angle_deg, std::asin(std::min(1.0, std::abs(a.dot(b)))) * 180 / pi,
                1e-6);
    if (s.process) {
      worst_recorded = std::max(worst_recorded, s.position_error_mm.norm());
      worst_axis = worst_axis.cwiseMax(s.position_error_mm.cwiseAbs());
    }
  }
  // The statistics use every step, the record every 10 ms: the maximum can only be larger.
  EXPECT_GE(r.max_position_error_mm, worst_recorded);
  for (int i = 0; i < 3; ++i) {
    EXPECT_GE(r.max_position_error_xyz_mm(i), worst_axis(i));
    EXPECT_LE(r.max_position_error_xyz_mm(i), r.max_position_error_mm);
  }
  EXPECT_NEAR(r.rms_position_error_xyz_mm.norm(), r.rms_position_error_mm, 1e-12);
  EXPECT_LE(r.rms_position_error_mm, r.max_position_error_mm);
  EXPECT_NEAR(r.min_tool_plane_angle_deg, 90 - r.max_orientation_error_deg, 1e-12);
  EXPECT_GE(r.settle_time_s, 0.0);
  EXPECT_LE(r.settle_time_s, tr.duration_s);
  EXPECT_EQ(r.start_transient_peak_mm, 0.0);  // only with paper_start
  // On a circle the TCP's acceleration is v^2 / R all round; with no feed-forward the error is
  // about that over Kp (mid-band E/R = s^2 / Kp): 17 mm/s^2 / 3500-4000 /s^2.
  const double v = tr.target_speed_mm_s, a_tcp = v * v / 92.6;
  EXPECT_GT(r.max_position_error_mm, a_tcp / 4000 * 0.5);
  EXPECT_LT(r.max_position_error_mm, a_tcp / 3500 * 1.5);
  RecordProperty("max_position_error_mm", std::to_string(r.max_position_error_mm));
  RecordProperty("rms_position_error_mm", std::to_string(r.rms_position_error_mm));
  RecordProperty("max_orientation_error_deg", std::to_string(r.max_orientation_error_deg));
}

TEST(SimulateTracking, FeedForwardTracksTheCircleExactly) {
  // Acceleration feed-forward on the double integrator cancels the error dynamics' input: what is
  // left is the integration's own error, orders of magnitude inside 0.001 mm and 0.001 deg.
  const Robot robot = solepath::test::paper_robot();
  const Trajectory tr = paper_timing(paper_circle(robot), robot);
  SimulateOptions options;
  options.feedforward = true;
  const TrackingResult r = simulate_tracking(tr, robot, Cell{}, options);
  EXPECT_TRUE(r.feedforward);
  EXPECT_LT(r.max_position_error_mm, 1e-6);
  EXPECT_LT(r.max_orientation_error_deg, 1e-6);
  const TrackingResult without = simulate_tracking(tr, robot, Cell{}, SimulateOptions{});
  EXPECT_GT(without.max_position_error_mm, 1000 * r.max_position_error_mm);
}

TEST(SimulateTracking, PlantsAndOptions) {
  const Trajectory tr = one_joint_move(0.1, 1.0);
  SimulateOptions rigid;
  rigid.plant = Plant::rigid_body;
  try {
    simulate_tracking(tr, solepath::test::paper_robot(), Cell{}, rigid);  // no link masses
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("has no link masses"), std::string::npos) << e.what();
  }
  auto message = [](const SimulateOptions& o) {
    try {
      o.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  SimulateOptions o;
  EXPECT_EQ(message(o), "no exception");
  o.plant = static_cast<Plant>(7);  // not a value of the table (a job file cannot name one)
  EXPECT_EQ(message(o).rfind("plant = 7: must be double_integrator or rigid_body", 0), 0u) << message(o);
  o = SimulateOptions{};
  o.step_s = 0.002;
  EXPECT_EQ(message(o).rfind("step_s = 0.002", 0), 0u) << message(o);
  o.step_s = 0;
  EXPECT_EQ(message(o).rfind("step_s = 0", 0), 0u) << message(o);
  o = SimulateOptions{};
  o.kd[2] = 1;  // Kd < tau Kp: unstable
  EXPECT_NE(message(o).find("unstable"), std::string::npos) << message(o);
  o = SimulateOptions{};
  o.filter_n = -5;
  EXPECT_EQ(message(o).rfind("filter_n = -5", 0), 0u) << message(o);
  o = SimulateOptions{};
  o.settle_fraction = 1;
  EXPECT_EQ(message(o).rfind("settle_fraction = 1", 0), 0u) << message(o);
}

}  // namespace
}  // namespace solepath::kinematics
