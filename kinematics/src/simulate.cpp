// Stage `simulate`: the seed paper's PID with a first-order filter per joint (Eq. 19) tracking
// the planned joint trajectory, on a chosen plant, and the resulting TCP errors.
//
// Reading of the paper (PAPER.md): Table 1 prints 1000 for tau_f, taken as the filter coefficient
// N = 1/tau_f = 1000 /s (tau_f = 1 ms), SimulateOptions::filter_n. The plant is not given. Per
// joint, with e = q_ref - q:
//   q' = v,  v' = plant(q, v, u_pid + u_ff)               (plant)
//   z' = e                                                (integral state)
//   tau_f u_pid' = -u_pid + Kp e + Ki z + Kd (q_ref' - v) (PID through the filter 1/(tau_f s + 1))
// which is U/E = (Kp + Ki/s + Kd s)/(tau_f s + 1); u_ff (feed-forward, off in the paper) is the
// plant's inverse dynamics on the reference and bypasses the filter. On the double integrator
// (v' = u) the closed loop's characteristic polynomial is tau_f s^4 + s^3 + Kd s^2 + Kp s + Ki:
// with the paper's gains, poles near -Kp/Kd (-3.5 /s), -Ki/Kp (-0.043 /s) and -500 +- 866j /s,
// hence the 1 ms bound on the RK4 step. On the rigid body the fast pair sits near
// |s| = sqrt(mu / tau_f), mu the largest eigenvalue of Kd^1/2 M^-1 Kd^1/2: light wrists push it
// up, and the step is then split into substeps (kMaxStepTimesPole).
#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "dynamics.hpp"
#include "solepath/kinematics/stages.hpp"

namespace solepath::kinematics {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// RK4 on the fast pole pair is accurate to about 1e-9 rad at |h s| = 1 (the double integrator at
// 1 ms, tests/kinematics/test_simulate.cpp); keep |h s| at most this.
constexpr double kMaxStepTimesPole = 1.25;

std::string number(double value) {
  std::ostringstream out;
  out << std::setprecision(6) << value;
  return out.str();
}

// State of all six joints: q, v, z (integral of e), u (filtered PID output).
using State = std::array<double, 24>;

struct Tcp {
  Eigen::Vector3d position;
  Eigen::Vector3d axis;  // tool z
};

Tcp tcp(const Robot& robot, const Cell& cell, const Joints& q) {
  const Eigen::Isometry3d T = forward_kinematics(robot, q) * cell.T_flange_tcp;
  return {T.translation(), T.linear().col(2)};
}

}  // namespace

void SimulateOptions::validate() const {
  options::check_fields(*this);
  if (plant != Plant::double_integrator) return;
  // Routh-Hurwitz for tau s^4 + s^3 + Kd s^2 + Kp s + Ki (the double integrator's loop).
  const double tau = 1 / filter_n;
  for (int j = 0; j < 6; ++j) {
    const double b1 = kd[j] - tau * kp[j];
    if (!(b1 > 0 && kp[j] * b1 > ki[j])) {
      // Built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
      std::string message;
      for (const auto& [name, gains] : {std::pair{"kp", &kp}, std::pair{"ki", &ki}, std::pair{"kd", &kd}}) {
        if (!message.empty()) message += ", ";
        message += name;
        message += '[';
        message += std::to_string(j);
        message += "] = ";
        message += number((*gains)[j]);
      }
      message += " with filter_n = ";
      message += number(filter_n);
      message += ": the closed loop on the double integrator is unstable (Routh-Hurwitz)";
      throw std::invalid_argument(message);
    }
  }
}

namespace {

// The TCP error at every step of the process segment: time and simulated - planned, mm.
using ErrorSeries = std::vector<std::pair<double, Eigen::Vector3d>>;

// The last time the series is at or above `level`, as the time of the sample after it, from t0
// (0 if only the first sample is); `still` when the last sample is.
double last_fall_below(const ErrorSeries& e, const std::vector<double>& magnitude, double level,
                       double t0, double t_end, bool& still) {
  still = false;
  if (!(level > 0)) return 0;  // no error at all
  std::size_t last_above = e.size();
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (magnitude[i] >= level) last_above = i;
  }
  if (last_above == e.size() || (last_above == 0 && e.size() > 1)) return 0;
  if (last_above + 1 < e.size()) return e[last_above + 1].first - t0;
  still = true;
  return t_end - t0;
}

TrackingResult run_simulation(const Trajectory& trajectory, const Robot& robot, const Cell& cell,
                              const SimulateOptions& options, ErrorSeries& series) {
  const std::vector<TrajectoryPoint>& rows = trajectory.points;
  if (rows.size() < 2) throw std::runtime_error("the trajectory has fewer than 2 rows");
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (!(rows[k].t >= rows[k - 1].t)) {
      throw std::runtime_error("trajectory times decrease at row " + std::to_string(k));
    }
  }
  const double t_end = rows.back().t;
  if (!(t_end > rows.front().t)) throw std::runtime_error("the trajectory has no duration");

  // The process segment, over which the errors are measured (the whole run if it has none).
  double t_process_start = rows.front().t, t_process_end = t_end;
  bool found = false;
  for (const TrajectoryPoint& p : rows) {
    if (p.segment != Segment::process) continue;
    if (!found) t_process_start = p.t;
    t_process_end = p.t;
    found = true;
  }
  const double t_begin = options.paper_start ? t_process_start : rows.front().t;
  if (!(t_end > t_begin)) throw std::runtime_error("the trajectory has no motion after its start");

  // ---- the plant ----
  const bool rigid = options.plant == Plant::rigid_body;
  std::unique_ptr<detail::RigidBodyModel> body;
  if (rigid) body = std::make_unique<detail::RigidBodyModel>(robot);
  const double tau_f = 1 / options.filter_n;

  // Substeps: the fast closed-loop pair |s| = sqrt(mu / tau_f) (mu = 1 x Kd on the double
  // integrator), over the rows' poses with some margin for the poses between them.
  double mu = 0;
  for (int j = 0; j < 6; ++j) mu = std::max(mu, options.kd[j]);
  if (rigid) {
    Eigen::Matrix<double, 6, 6> sqrt_kd = Eigen::Matrix<double, 6, 6>::Zero();
    for (int j = 0; j < 6; ++j) sqrt_kd(j, j) = std::sqrt(options.kd[j]);
    mu = 0;
    for (const TrajectoryPoint& p : rows) {
      const Eigen::Matrix<double, 6, 6> M = body->mass_matrix(p.q);
      const Eigen::Matrix<double, 6, 6> A = sqrt_kd * M.inverse() * sqrt_kd;
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig((A + A.transpose()) / 2);
      mu = std::max(mu, 1.2 * eig.eigenvalues().maxCoeff());
    }
  }
  const double fast_pole = std::sqrt(mu / tau_f);
  const int substeps =
      std::max(1, int(std::ceil(options.step_s * fast_pole / kMaxStepTimesPole - 1e-9)));
  const double h_sub = options.step_s / substeps;

  auto reference = [&](double t) { return interpolate_joints(trajectory, t); };
  auto feedforward = [&](const JointReference& r) {
    if (!options.feedforward) return Joints{};
    return rigid ? body->inverse_dynamics(r.q, r.dq, r.ddq) : r.ddq;
  };

  const double n = options.filter_n;
  auto derivative = [&](double t, const State& x) {
    const JointReference ref = reference(t);
    const Joints ff = feedforward(ref);
    Joints q{}, v{}, u{};
    for (int j = 0; j < 6; ++j) {
      q[j] = x[j];
      v[j] = x[6 + j];
      u[j] = x[18 + j] + ff[j];
    }
    const Joints accel = rigid ? body->forward_dynamics(q, v, u) : u;
    State dx{};
    for (int j = 0; j < 6; ++j) {
      const double e = ref.q[j] - q[j];
      dx[j] = v[j];
      dx[6 + j] = accel[j];
      dx[12 + j] = e;
      dx[18 + j] = n * (-x[18 + j] + options.kp[j] * e + options.ki[j] * x[12 + j] +
                        options.kd[j] * (ref.dq[j] - v[j]));
    }
    return dx;
  };

  // At rest at the start, holding the pose: no error, and the controller already giving what the
  // plant needs to stand still there (gravity on the rigid body, through the integral term; with
  // Ki = 0 the arm sags by gravity / Kp instead).
  State x{};
  const Joints q_start = reference(t_begin).q;
  const Joints hold = rigid ? body->inverse_dynamics(q_start, Joints{}, Joints{}) : Joints{};
  const Joints ff_start = feedforward(JointReference{q_start, {}, {}});
  for (int j = 0; j < 6; ++j) {
    const double u0 = hold[j] - ff_start[j];  // what the PID must add
    x[j] = q_start[j];
    x[18 + j] = u0;
    if (options.ki[j] > 0) {
      x[12 + j] = u0 / options.ki[j];
    } else {
      x[j] -= u0 / options.kp[j];
    }
  }

  TrackingResult result;
  result.plant = std::string(to_string(options.plant));
  result.feedforward = options.feedforward;
  result.paper_start = options.paper_start;
  result.step_s = h_sub;
  const double h = options.step_s;
  const long steps = long(std::ceil((t_end - t_begin) / h - 1e-9));
  const long record_every = std::max(1L, long(std::lround(options.record_period_s / h)));
  const double window = 1e-6 * h;  // row times and step times meet to rounding

  double sum_squares = 0, sum_angle_squares = 0;
  Eigen::Vector3d sum_axis_squares = Eigen::Vector3d::Zero();
  long process_samples = 0;
  series.clear();
  series.reserve(std::size_t(steps) + 1);

  auto measure = [&](long k, double t) {
    Joints q_sim{};
    for (int j = 0; j < 6; ++j) q_sim[j] = x[j];
    const Joints q_ref = reference(t).q;
    const bool in_process = t >= t_process_start - window && t <= t_process_end + window;
    const bool record = k % record_every == 0 || k == steps;
    if (!in_process && !record) return;
    const Tcp sim = tcp(robot, cell, q_sim), ref = tcp(robot, cell, q_ref);
    const Eigen::Vector3d error = sim.position - ref.position;
    const double angle =
        std::atan2(sim.axis.cross(ref.axis).norm(), sim.axis.dot(ref.axis)) * kRadToDeg;
    if (in_process) {
      const double distance = error.norm();
      if (distance > result.max_position_error_mm) {
        result.max_position_error_mm = distance;
        result.peak_time_s = t - t_process_start;
      }
      result.max_position_error_xyz_mm = result.max_position_error_xyz_mm.cwiseMax(error.cwiseAbs());
      result.max_orientation_error_deg = std::max(result.max_orientation_error_deg, angle);
      sum_squares += distance * distance;
      sum_axis_squares += error.cwiseAbs2();
      sum_angle_squares += angle * angle;
      ++process_samples;
      series.emplace_back(t, error);
    }
    if (record) {
      TrackingSample sample;
      sample.t = t;
      sample.q_ref = q_ref;
      sample.q_sim = q_sim;
      sample.planned_tcp_mm = ref.position;
      sample.position_error_mm = error;
      sample.orientation_error_deg = angle;
      sample.tool_plane_angle_deg = 90 - angle;
      sample.process = in_process;
      result.samples.push_back(sample);
    }
  };

  measure(0, t_begin);
  double t = t_begin;
  for (long k = 1; k <= steps; ++k) {
    const double t_next = k == steps ? t_end : t_begin + double(k) * h;
    const double dt = (t_next - t) / substeps;
    for (int sub = 0; sub < substeps; ++sub) {
      const double ts = t + sub * dt;
      // Classical fourth-order Runge-Kutta.
      const State k1 = derivative(ts, x);
      State y;
      for (int i = 0; i < 24; ++i) y[i] = x[i] + 0.5 * dt * k1[i];
      const State k2 = derivative(ts + 0.5 * dt, y);
      for (int i = 0; i < 24; ++i) y[i] = x[i] + 0.5 * dt * k2[i];
      const State k3 = derivative(ts + 0.5 * dt, y);
      for (int i = 0; i < 24; ++i) y[i] = x[i] + dt * k3[i];
      const State k4 = derivative(ts + dt, y);
      for (int i = 0; i < 24; ++i) {
        x[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
        if (!std::isfinite(x[i]) || std::abs(x[i]) > 1e9) {
          throw std::runtime_error("the integration diverged at t = " + number(ts + dt) +
                                   " s; reduce step_s or check the gains");
        }
      }
    }
    t = t_next;
    measure(k, t);
  }

  if (process_samples > 0) {
    result.rms_position_error_mm = std::sqrt(sum_squares / double(process_samples));
    result.rms_position_error_xyz_mm = (sum_axis_squares / double(process_samples)).cwiseSqrt();
    result.rms_orientation_error_deg = std::sqrt(sum_angle_squares / double(process_samples));
  }
  result.min_tool_plane_angle_deg = 90 - result.max_orientation_error_deg;
  std::vector<double> magnitude(series.size());
  for (std::size_t i = 0; i < series.size(); ++i) magnitude[i] = series[i].second.norm();
  bool still = false;
  result.settle_time_s =
      last_fall_below(series, magnitude, options.settle_fraction * result.max_position_error_mm,
                      t_process_start, t_process_end, still);
  if (still && result.max_position_error_mm > 0) {
    result.warnings.push_back("the position error is still above " +
                              number(100 * options.settle_fraction) +
                              " % of its peak at the end of the process segment");
  }
  return result;
}

}  // namespace

TrackingResult simulate_tracking(const Trajectory& trajectory, const Robot& robot, const Cell& cell,
                                 const SimulateOptions& options) {
  options.validate();
  robot.validate();
  ErrorSeries series;
  TrackingResult result = run_simulation(trajectory, robot, cell, options, series);
  if (!options.paper_start || series.size() < 2) return result;

  // The start transient: this run's error minus that of the smooth start, at the same times
  // (the smooth run's steps lie elsewhere in time; linear interpolation between them is exact to
  // far below the errors compared).
  SimulateOptions smooth_options = options;
  smooth_options.paper_start = false;
  ErrorSeries smooth;
  run_simulation(trajectory, robot, cell, smooth_options, smooth);
  if (smooth.size() < 2) return result;
  std::vector<double> difference(series.size());
  std::size_t j = 0;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const double t = series[i].first;
    while (j + 2 < smooth.size() && smooth[j + 1].first < t) ++j;
    const double span = smooth[j + 1].first - smooth[j].first;
    const double f = span > 0 ? std::clamp((t - smooth[j].first) / span, 0.0, 1.0) : 0.0;
    const Eigen::Vector3d e_smooth = (1 - f) * smooth[j].second + f * smooth[j + 1].second;
    difference[i] = (series[i].second - e_smooth).norm();
    result.start_transient_peak_mm = std::max(result.start_transient_peak_mm, difference[i]);
  }
  bool still = false;
  result.start_transient_settle_s =
      last_fall_below(series, difference, options.settle_fraction * result.start_transient_peak_mm,
                      series.front().first, series.back().first, still);
  return result;
}

}  // namespace solepath::kinematics
