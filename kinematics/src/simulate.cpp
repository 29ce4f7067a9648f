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
//
// One run (run_simulation) is its time span (run_span), the closed loop (ClosedLoop, integrated
// by rk4_step) and the errors measured after every step (ErrorMeasure); simulate_tracking adds a
// second run from the smooth start to isolate the paper start's transient.
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "dynamics.hpp"
#include "number.hpp"
#include "solepath/kinematics/stages.hpp"

namespace solepath::kinematics {

namespace {

using detail::number;

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// RK4 on the fast pole pair is accurate to about 1e-9 rad at |h s| = 1 (the double integrator at
// 1 ms, tests/kinematics/test_simulate.cpp); keep |h s| at most this.
constexpr double kMaxStepTimesPole = 1.25;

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

/// When a run starts and ends, and the process segment over which the errors are measured (the
/// whole run if the trajectory has none). Throws for rows that cannot be followed.
struct RunSpan {
  double t_begin = 0, t_end = 0;
  double t_process_start = 0, t_process_end = 0;
};

RunSpan run_span(const Trajectory& trajectory, const SimulateOptions& options) {
  const std::vector<TrajectoryPoint>& rows = trajectory.points;
  if (rows.size() < 2) throw std::runtime_error("the trajectory has fewer than 2 rows");
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (!(rows[k].t >= rows[k - 1].t)) {
      throw std::runtime_error("trajectory times decrease at row " + std::to_string(k));
    }
  }
  RunSpan span;
  span.t_end = rows.back().t;
  if (!(span.t_end > rows.front().t)) throw std::runtime_error("the trajectory has no duration");
  span.t_process_start = rows.front().t;
  span.t_process_end = span.t_end;
  bool found = false;
  for (const TrajectoryPoint& p : rows) {
    if (p.segment != Segment::process) continue;
    if (!found) span.t_process_start = p.t;
    span.t_process_end = p.t;
    found = true;
  }
  span.t_begin = options.paper_start ? span.t_process_start : rows.front().t;
  if (!(span.t_end > span.t_begin)) {
    throw std::runtime_error("the trajectory has no motion after its start");
  }
  return span;
}

/// The closed loop of plant and controller: the state's derivative, and the state at rest.
class ClosedLoop {
 public:
  ClosedLoop(const Trajectory& trajectory, const Robot& robot, const SimulateOptions& options)
      : trajectory_(trajectory), options_(options) {
    rigid_ = options.plant == Plant::rigid_body;
    if (rigid_) body_ = std::make_unique<detail::RigidBodyModel>(robot);
  }

  JointReference reference(double t) const { return interpolate_joints(trajectory_, t); }

  /// Substeps per integration step: the fast closed-loop pair |s| = sqrt(mu / tau_f) (mu = 1 x
  /// Kd on the double integrator), over the rows' poses with some margin for the poses between
  /// them, kept within kMaxStepTimesPole.
  int substeps() const;

  /// At rest at t, holding the pose: no error, and the controller already giving what the plant
  /// needs to stand still there (gravity on the rigid body, through the integral term; with
  /// Ki = 0 the arm sags by gravity / Kp instead).
  State at_rest(double t) const;

  State derivative(double t, const State& x) const;

 private:
  Joints feedforward(const JointReference& r) const {
    if (!options_.feedforward) return Joints{};
    return rigid_ ? body_->inverse_dynamics(r.q, r.dq, r.ddq) : r.ddq;
  }

  const Trajectory& trajectory_;
  const SimulateOptions& options_;
  bool rigid_ = false;
  std::unique_ptr<detail::RigidBodyModel> body_;
};

int ClosedLoop::substeps() const {
  const double tau_f = 1 / options_.filter_n;
  double mu = 0;
  for (int j = 0; j < 6; ++j) mu = std::max(mu, options_.kd[j]);
  if (rigid_) {
    Eigen::Matrix<double, 6, 6> sqrt_kd = Eigen::Matrix<double, 6, 6>::Zero();
    for (int j = 0; j < 6; ++j) sqrt_kd(j, j) = std::sqrt(options_.kd[j]);
    mu = 0;
    for (const TrajectoryPoint& p : trajectory_.points) {
      const Eigen::Matrix<double, 6, 6> M = body_->mass_matrix(p.q);
      const Eigen::Matrix<double, 6, 6> A = sqrt_kd * M.inverse() * sqrt_kd;
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig((A + A.transpose()) / 2);
      mu = std::max(mu, 1.2 * eig.eigenvalues().maxCoeff());
    }
  }
  const double fast_pole = std::sqrt(mu / tau_f);
  return std::max(1, int(std::ceil(options_.step_s * fast_pole / kMaxStepTimesPole - 1e-9)));
}

State ClosedLoop::at_rest(double t) const {
  State x{};
  const Joints q_start = reference(t).q;
  const Joints hold = rigid_ ? body_->inverse_dynamics(q_start, Joints{}, Joints{}) : Joints{};
  const Joints ff_start = feedforward(JointReference{q_start, {}, {}});
  for (int j = 0; j < 6; ++j) {
    const double u0 = hold[j] - ff_start[j];  // what the PID must add
    x[j] = q_start[j];
    x[18 + j] = u0;
    if (options_.ki[j] > 0) {
      x[12 + j] = u0 / options_.ki[j];
    } else {
      x[j] -= u0 / options_.kp[j];
    }
  }
  return x;
}

State ClosedLoop::derivative(double t, const State& x) const {
  const double n = options_.filter_n;
  const JointReference ref = reference(t);
  const Joints ff = feedforward(ref);
  Joints q{}, v{}, u{};
  for (int j = 0; j < 6; ++j) {
    q[j] = x[j];
    v[j] = x[6 + j];
    u[j] = x[18 + j] + ff[j];
  }
  const Joints accel = rigid_ ? body_->forward_dynamics(q, v, u) : u;
  State dx{};
  for (int j = 0; j < 6; ++j) {
    const double e = ref.q[j] - q[j];
    dx[j] = v[j];
    dx[6 + j] = accel[j];
    dx[12 + j] = e;
    dx[18 + j] = n * (-x[18 + j] + options_.kp[j] * e + options_.ki[j] * x[12 + j] +
                      options_.kd[j] * (ref.dq[j] - v[j]));
  }
  return dx;
}

/// One classical fourth-order Runge-Kutta step of dt from ts; throws when the state diverges.
void rk4_step(const ClosedLoop& loop, double ts, double dt, State& x) {
  const State k1 = loop.derivative(ts, x);
  State y;
  for (int i = 0; i < 24; ++i) y[i] = x[i] + 0.5 * dt * k1[i];
  const State k2 = loop.derivative(ts + 0.5 * dt, y);
  for (int i = 0; i < 24; ++i) y[i] = x[i] + 0.5 * dt * k2[i];
  const State k3 = loop.derivative(ts + 0.5 * dt, y);
  for (int i = 0; i < 24; ++i) y[i] = x[i] + dt * k3[i];
  const State k4 = loop.derivative(ts + dt, y);
  for (int i = 0; i < 24; ++i) {
    x[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    if (!std::isfinite(x[i]) || std::abs(x[i]) > 1e9) {
      throw std::runtime_error("the integration diverged at t = " + number(ts + dt) +
                               " s; reduce step_s or check the gains");
    }
  }
}

/// The errors of a run, measured after every step: the process segment's maxima, sums for the
/// RMS values and error series, and the decimated record.
class ErrorMeasure {
 public:
  ErrorMeasure(const Robot& robot, const Cell& cell, const RunSpan& span, long steps,
               long record_every, double window, TrackingResult& result, ErrorSeries& series)
      : robot_(robot), cell_(cell), span_(span), steps_(steps), record_every_(record_every),
        window_(window), result_(result), series_(series) {
    series_.clear();
    series_.reserve(std::size_t(steps) + 1);
  }

  /// After step k, at time t, with the simulated state x and the reference there.
  void measure(long k, double t, const State& x, const Joints& q_ref);
  /// The RMS values and the settle time (with a warning when the error is still high at the end).
  void finish(const SimulateOptions& options);

 private:
  const Robot& robot_;
  const Cell& cell_;
  const RunSpan& span_;
  long steps_, record_every_;
  double window_;  // row times and step times meet to rounding
  TrackingResult& result_;
  ErrorSeries& series_;
  double sum_squares_ = 0, sum_angle_squares_ = 0;
  Eigen::Vector3d sum_axis_squares_ = Eigen::Vector3d::Zero();
  long process_samples_ = 0;
};

void ErrorMeasure::measure(long k, double t, const State& x, const Joints& q_ref) {
  Joints q_sim{};
  for (int j = 0; j < 6; ++j) q_sim[j] = x[j];
  const bool in_process =
      t >= span_.t_process_start - window_ && t <= span_.t_process_end + window_;
  const bool record = k % record_every_ == 0 || k == steps_;
  if (!in_process && !record) return;
  const Tcp sim = tcp(robot_, cell_, q_sim), ref = tcp(robot_, cell_, q_ref);
  const Eigen::Vector3d error = sim.position - ref.position;
  const double angle =
      std::atan2(sim.axis.cross(ref.axis).norm(), sim.axis.dot(ref.axis)) * kRadToDeg;
  if (in_process) {
    const double distance = error.norm();
    if (distance > result_.max_position_error_mm) {
      result_.max_position_error_mm = distance;
      result_.peak_time_s = t - span_.t_process_start;
    }
    result_.max_position_error_xyz_mm =
        result_.max_position_error_xyz_mm.cwiseMax(error.cwiseAbs());
    result_.max_orientation_error_deg = std::max(result_.max_orientation_error_deg, angle);
    sum_squares_ += distance * distance;
    sum_axis_squares_ += error.cwiseAbs2();
    sum_angle_squares_ += angle * angle;
    ++process_samples_;
    series_.emplace_back(t, error);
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
    result_.samples.push_back(sample);
  }
}

void ErrorMeasure::finish(const SimulateOptions& options) {
  if (process_samples_ > 0) {
    result_.rms_position_error_mm = std::sqrt(sum_squares_ / double(process_samples_));
    result_.rms_position_error_xyz_mm = (sum_axis_squares_ / double(process_samples_)).cwiseSqrt();
    result_.rms_orientation_error_deg = std::sqrt(sum_angle_squares_ / double(process_samples_));
  }
  result_.min_tool_plane_angle_deg = 90 - result_.max_orientation_error_deg;
  std::vector<double> magnitude(series_.size());
  for (std::size_t i = 0; i < series_.size(); ++i) magnitude[i] = series_[i].second.norm();
  bool still = false;
  result_.settle_time_s =
      last_fall_below(series_, magnitude, options.settle_fraction * result_.max_position_error_mm,
                      span_.t_process_start, span_.t_process_end, still);
  if (still && result_.max_position_error_mm > 0) {
    result_.warnings.push_back("the position error is still above " +
                               number(100 * options.settle_fraction) +
                               " % of its peak at the end of the process segment");
  }
}

/// One run: fixed steps of step_s (each split into substeps) from rest at the span's start to its
/// end, the errors measured after every step into `series`.
TrackingResult run_simulation(const Trajectory& trajectory, const Robot& robot, const Cell& cell,
                              const SimulateOptions& options, ErrorSeries& series) {
  const RunSpan span = run_span(trajectory, options);
  const ClosedLoop loop(trajectory, robot, options);
  const int substeps = loop.substeps();
  State x = loop.at_rest(span.t_begin);

  TrackingResult result;
  result.plant = std::string(to_string(options.plant));
  result.feedforward = options.feedforward;
  result.paper_start = options.paper_start;
  result.step_s = options.step_s / substeps;
  const double h = options.step_s;
  const long steps = long(std::ceil((span.t_end - span.t_begin) / h - 1e-9));
  const long record_every = std::max(1L, long(std::lround(options.record_period_s / h)));
  ErrorMeasure errors(robot, cell, span, steps, record_every, 1e-6 * h, result, series);

  errors.measure(0, span.t_begin, x, loop.reference(span.t_begin).q);
  double t = span.t_begin;
  for (long k = 1; k <= steps; ++k) {
    const double t_next = k == steps ? span.t_end : span.t_begin + double(k) * h;
    const double dt = (t_next - t) / substeps;
    for (int sub = 0; sub < substeps; ++sub) rk4_step(loop, t + sub * dt, dt, x);
    t = t_next;
    errors.measure(k, t, x, loop.reference(t).q);
  }
  errors.finish(options);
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
