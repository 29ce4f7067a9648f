// Stage `trajectory`: time stamps for constant TCP speed along the TCP's real path round the
// closed loop, a smooth start from rest and stop, lead-in and lead-out along the tool axis, and
// local slow-down where a joint limit binds.
//
// How it is built (the header of plan_trajectory lists the rows):
//  1. rows: the loop unrolled over its closing turn (a joint that turns a whole turn round the loop,
//     e.g. J6 following the tangent, continues past 2 pi rather than jumping back), extended by a
//     run-up before P0 and a run-out after the last process row along the loop's own points;
//  2. geometry: the TCP's path, a C2 cubic spline of its position through the rows over their
//     chord length u with the orientation of a C2 joint spline, the joints that follow it (IK on
//     the branch), and its arc length s(u), so the joints are known as functions of s;
//  3. time law s(t) on a grid of a few samples per row interval: the process speed capped where a
//     joint would pass 95 % of its speed or acceleration limit, each cap blended in and out at
//     the ramp's peak tangential acceleration (the lowest of all blends, which never rises above
//     a cap), and a (1 - cos) ramp from rest at either end; repeated with tighter caps where the
//     law still breaks a limit (the blends add tangential acceleration);
//  4. rows get q, dq = Q' v, ddq = Q'' v^2 + Q' a (derivatives along s); interpolate_joints
//     joins them with quintics;
//  5. the slow-downs are read off the law, and the result is measured on the interpolated
//     reference (TCP speed, even share, joint ratios, chord deviation).
// plan_trajectory runs these phases in order: build_stroke (1), chord_lengths, StrokePath and
// make_law_grid (2), plan_law (3), add_timed_rows (4), find_slowdowns and the measure_*
// functions (5).
#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Sparse>

#include "branch.hpp"
#include "number.hpp"
#include "solepath/kinematics/rotation.hpp"
#include "solepath/kinematics/stages.hpp"

namespace solepath::kinematics {

namespace {

using detail::number;

constexpr double kPi = std::numbers::pi;
constexpr double kRadToDeg = 180 / kPi;

// Added moves (approach, closing, overlap, retract) are followed in steps of at most 1 mm and
// 1 deg; a joint moving more than 10 deg in one such step means the branch broke (a flip or a
// pass through a singularity), which the controller would not do on a linear move.
constexpr double kFollowStepMm = 1.0;
constexpr double kFollowStepRad = kPi / 180;
constexpr double kContinuityRad = 10 * kPi / 180;

// TCP speed and the joint ratios are measured on the interpolated reference at 1 kHz (DESIGN.md).
constexpr double kSampleS = 0.001;

// A slow-down aims at this fraction of a limit, so the smoothing and the blends stay inside it.
constexpr double kLimitTarget = 0.95;
// Samples of the time law per row interval (the caps vary within an interval: Q' is quadratic).
constexpr int kGridPerInterval = 4;
// Passes of cap tightening before giving up with a warning.
constexpr int kMaxLimitPasses = 40;
// The TCP speed counts as even within this fraction of the target (Trajectory::even_speed_share).
constexpr double kEvenSpeedRel = 0.05;
// A ratio this far above 1 still counts as within the limit (rounding).
constexpr double kRatioSlack = 1e-9;

// The rest-to-rest quintic of the approach and retract moves, 10 s^3 - 15 s^4 + 6 s^5: its peak
// speed and acceleration over the mean speed (d/T) and d/T^2.
constexpr double kQuinticPeakSpeed = 1.875;
const double kQuinticPeakAccel = 10 / std::sqrt(3.0);

Eigen::Isometry3d interpolate_pose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                   double f) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = (1 - f) * a.translation() + f * b.translation();
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  T.linear() = qa.slerp(f, qb).toRotationMatrix();
  return T;
}

Eigen::Isometry3d backed_off(const Eigen::Isometry3d& T_base_tcp, double distance_mm) {
  // Tool z points into the surface, so backing off is along -z.
  Eigen::Isometry3d T = T_base_tcp;
  T.translation() -= distance_mm * T_base_tcp.linear().col(2);
  return T;
}

// Joints at `to`, reached from joints q_from at `from` on the same continuous branch.
Joints follow_line(const Robot& robot, const Cell& cell, const Joints& q_from,
                   const Eigen::Isometry3d& from, const Eigen::Isometry3d& to,
                   const std::string& what) {
  const double distance = (to.translation() - from.translation()).norm();
  const double angle = rotation_angle_between(from.linear(), to.linear());
  const int steps = std::max(
      {1, int(std::ceil(distance / kFollowStepMm)), int(std::ceil(angle / kFollowStepRad))});
  const Eigen::Isometry3d T_tcp_flange = cell.T_flange_tcp.inverse();
  Joints q = q_from;
  for (int k = 1; k <= steps; ++k) {
    const Eigen::Isometry3d T = interpolate_pose(from, to, double(k) / steps);
    const detail::Step step = detail::continue_branch(
        robot, inverse_kinematics(robot, T * T_tcp_flange), q, kContinuityRad);
    if (!step.ok) throw std::runtime_error(what + ": " + step.why);
    q = step.q;
  }
  return q;
}

TrajectoryPoint row(Segment segment, const Eigen::Isometry3d& T, const Joints& q) {
  TrajectoryPoint p;
  p.segment = segment;
  p.T_base_tcp = T;
  p.q = q;
  return p;
}

void check_limits(const Robot& robot, const Joints& q, const std::string& what) {
  for (int j = 0; j < 6; ++j) {
    if (q[j] < robot.lower[j] || q[j] > robot.upper[j]) {
      throw std::runtime_error(what + ": joint " + std::to_string(j + 1) + " would be at " +
                               number(q[j] * kRadToDeg) + " deg, outside its limits [" +
                               number(robot.lower[j] * kRadToDeg) + ", " +
                               number(robot.upper[j] * kRadToDeg) + "] deg");
    }
  }
}

// ---- geometry: C2 cubic splines over chord length ---------------------------------------------

// Clamped cubic spline of D values (end slopes from the parabola through the first and last
// three knots).
template <std::size_t D>
class CubicSpline {
 public:
  using Values = std::array<double, D>;
  CubicSpline(std::vector<double> s, std::vector<Values> q) : s_(std::move(s)), q_(std::move(q)) {
    const std::size_t n = s_.size();
    m_.assign(n, Values{});
    if (n < 2) return;
    std::vector<double> h(n - 1);
    for (std::size_t k = 0; k + 1 < n; ++k) h[k] = s_[k + 1] - s_[k];
    for (std::size_t j = 0; j < D; ++j) {
      auto slope = [&](std::size_t k) { return (q_[k + 1][j] - q_[k][j]) / h[k]; };
      double d_first = slope(0), d_last = slope(n - 2);
      if (n >= 3) {
        d_first = parabola_slope(h[0], h[1], slope(0), slope(1), true);
        d_last = parabola_slope(h[n - 3], h[n - 2], slope(n - 3), slope(n - 2), false);
      }
      // Tridiagonal system for the second derivatives M_k (Thomas algorithm).
      std::vector<double> a(n), b(n), c(n), r(n);
      b[0] = 2 * h[0];
      c[0] = h[0];
      r[0] = 6 * (slope(0) - d_first);
      for (std::size_t k = 1; k + 1 < n; ++k) {
        a[k] = h[k - 1];
        b[k] = 2 * (h[k - 1] + h[k]);
        c[k] = h[k];
        r[k] = 6 * (slope(k) - slope(k - 1));
      }
      a[n - 1] = h[n - 2];
      b[n - 1] = 2 * h[n - 2];
      r[n - 1] = 6 * (d_last - slope(n - 2));
      for (std::size_t k = 1; k < n; ++k) {
        const double w = a[k] / b[k - 1];
        b[k] -= w * c[k - 1];
        r[k] -= w * r[k - 1];
      }
      m_[n - 1][j] = r[n - 1] / b[n - 1];
      for (std::size_t k = n - 1; k-- > 0;) m_[k][j] = (r[k] - c[k] * m_[k + 1][j]) / b[k];
    }
  }

  /// Q, Q' and Q'' at s inside interval k (s_k <= s <= s_k+1).
  void evaluate(std::size_t k, double s, Values& q, Values& d1, Values& d2) const {
    const double h = s_[k + 1] - s_[k];
    const double u = s - s_[k], w = s_[k + 1] - s;
    for (std::size_t j = 0; j < D; ++j) {
      const double m0 = m_[k][j], m1 = m_[k + 1][j];
      const double c0 = q_[k][j] / h - m0 * h / 6, c1 = q_[k + 1][j] / h - m1 * h / 6;
      q[j] = m0 * w * w * w / (6 * h) + m1 * u * u * u / (6 * h) + c0 * w + c1 * u;
      d1[j] = -m0 * w * w / (2 * h) + m1 * u * u / (2 * h) - c0 + c1;
      d2[j] = (m0 * w + m1 * u) / h;
    }
  }

 private:
  std::vector<double> s_;
  std::vector<Values> q_, m_;

  // Derivative at the outer end of the parabola through three knots with spacings h0, h1 and
  // chord slopes d0, d1 (at the first knot when `first`, else at the last).
  static double parabola_slope(double h0, double h1, double d0, double d1, bool first) {
    return first ? ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1)
                 : ((2 * h1 + h0) * d1 - h1 * d0) / (h0 + h1);
  }
};

using JointSpline = CubicSpline<6>;
using PositionSpline = CubicSpline<3>;

/// The TCP's path along the stroke and the joints that follow it, over the rows' chord length u.
/// Along the real path (TimingBasis::real_path) the TCP's position is a C2 cubic spline through
/// the rows' positions, so between two rows it strays from their chord only by the spline's own
/// sagitta (c^2 / (8 R) on a smooth rim, about a tenth of the chord at a right-angled corner),
/// and its orientation is that of the joint spline's FK; the joints solve that pose, on the
/// branch, nearest to the joint spline (which passes through every row's joints). Interpolated
/// in joint space alone the TCP would stray by a quarter of a millimetre and more wherever the
/// joints step by several degrees between rows (the arm's length times the step squared over
/// 8). Over the chords (TimingBasis::chords, the bench's baseline) the joints are the joint
/// spline.
class StrokePath {
 public:
  StrokePath(const std::vector<double>& u, const std::vector<TrajectoryPoint>& rows,
             const Robot& robot, const Cell& cell)
      : joints_(u, joints_of(rows)), position_(u, positions_of(rows)), robot_(robot),
        T_flange_tcp_(cell.T_flange_tcp), T_tcp_flange_(cell.T_flange_tcp.inverse()) {}

  /// The joint spline at u inside interval k, with its derivatives along u.
  void spline_joints(std::size_t k, double u, Joints& q, Joints& d1, Joints& d2) const {
    joints_.evaluate(k, u, q, d1, d2);
  }

  /// The TCP's position on the position spline at u inside interval k, with its derivatives.
  void tcp(std::size_t k, double u, Eigen::Vector3d& p, Eigen::Vector3d& d1,
           Eigen::Vector3d& d2) const {
    std::array<double, 3> x, x1, x2;
    position_.evaluate(k, u, x, x1, x2);
    p = {x[0], x[1], x[2]};
    d1 = {x1[0], x1[1], x1[2]};
    d2 = {x2[0], x2[1], x2[2]};
  }

  /// The joints that put the TCP on the position spline at u inside interval k.
  Joints following_joints(std::size_t k, double u) const {
    Joints near, d1, d2;
    joints_.evaluate(k, u, near, d1, d2);
    Eigen::Isometry3d T = forward_kinematics(robot_, near) * T_flange_tcp_;
    Eigen::Vector3d p, p1, p2;
    tcp(k, u, p, p1, p2);
    T.translation() = p;
    const detail::Step step = detail::continue_branch(
        robot_, inverse_kinematics(robot_, T * T_tcp_flange_), near, kContinuityRad);
    if (!step.ok) {
      throw std::runtime_error("the TCP's path between rows " + std::to_string(k) + " and " +
                               std::to_string(k + 1) + " of the stroke leaves the branch: " +
                               step.why);
    }
    return step.q;
  }

 private:
  JointSpline joints_;
  PositionSpline position_;
  const Robot& robot_;
  Eigen::Isometry3d T_flange_tcp_, T_tcp_flange_;

  static std::vector<Joints> joints_of(const std::vector<TrajectoryPoint>& rows) {
    std::vector<Joints> q;
    for (const TrajectoryPoint& r : rows) q.push_back(r.q);
    return q;
  }
  static std::vector<std::array<double, 3>> positions_of(const std::vector<TrajectoryPoint>& rows) {
    std::vector<std::array<double, 3>> p;
    for (const TrajectoryPoint& r : rows) {
      const Eigen::Vector3d x = r.T_base_tcp.translation();
      p.push_back({x.x(), x.y(), x.z()});
    }
    return p;
  }
};

// ---- the time law of the main stroke --------------------------------------------------------

struct LawSample {
  /// Arc length of the TCP along its real path (FK of the spline), from the stroke's start: the
  /// coordinate of the time law, so that its speed is the TCP's own.
  double s = 0;
  double u = 0;              // the spline's parameter (chord length through the rows)
  std::size_t interval = 0;  // spline interval the sample lies in
  Joints q{};                // the joints on the path here
  Joints d1{}, d2{};         // dQ/ds, d2Q/ds2 along the real arc length
  double cap = std::numeric_limits<double>::infinity();  // speed cap from the limits
  int cap_joint = 0;         // 0-based joint and kind of the limit that sets `cap`
  bool cap_is_accel = false;
  double extra = 1;          // tightening factor from earlier passes
  double v = 0, a = 0, t = 0;
};

// Position, speed and acceleration along a (1 - cos) ramp from rest to speed c over distance d
// (T = 2 d / c): v = c (1 - cos(pi t / T)) / 2, a = c pi / (2 T) sin(pi t / T). Returns the
// time at which the ramp has covered x (0 <= x <= d).
double ramp_time(double x, double c, double d) {
  const double T = 2 * d / c;
  if (x <= 0) return 0;
  if (x >= d) return T;
  auto covered = [&](double t) { return c / 2 * (t - T / kPi * std::sin(kPi * t / T)); };
  double lo = 0, hi = T;
  for (int k = 0; k < 200 && hi - lo > 1e-15 * T; ++k) {
    const double mid = (lo + hi) / 2;
    (covered(mid) < x ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

// ---- rows of the main stroke: run-up, loop, overlap, run-out ---------------------------------

/// The process loop: its points indexed by any integer (modulo n), with the joints unrolled over
/// the laps between, so a joint that turns a whole turn round the loop continues past 2 pi.
struct Loop {
  const std::vector<Eigen::Isometry3d>& P;
  const std::vector<Joints>& q;
  int n = 0;
  Joints turn{};  // each joint's whole turns round the loop, rad (closing_joints)

  int index(long i) const { return int(((i % n) + n) % n); }
  /// Length of loop interval i: P[i] -> P[i + 1].
  double chord(long i) const {
    return (P[index(i + 1)].translation() - P[index(i)].translation()).norm();
  }
  Joints unrolled(long i) const {
    const long lap = i >= 0 ? i / n : -((-i + n - 1) / n);
    Joints joints = q[index(i)];
    for (int j = 0; j < 6; ++j) joints[j] += double(lap) * turn[j];
    return joints;
  }
};

/// The rim intervals of the loop, which sample_time_s times: the intermediate poses ik added
/// between rim points where the wrist turns fast (JointPath::input_pose -1) only shape the path.
int rim_intervals(const JointPath& path) {
  const std::vector<int> inputs = input_poses_of(path);
  return int(std::count_if(inputs.begin(), inputs.end(), [](int i) { return i >= 0; }));
}

/// The loop's length along its chords; throws where two neighbouring process points coincide.
double loop_length(const Loop& loop) {
  double loop_mm = 0;
  for (int i = 0; i < loop.n; ++i) {
    if (!(loop.chord(i) > 0)) {
      throw std::runtime_error("process points " + std::to_string(i) + " and " +
                               std::to_string((i + 1) % loop.n) + " coincide");
    }
    loop_mm += loop.chord(i);
  }
  return loop_mm;
}

/// Closing the loop: the joints at P0 after one turn, followed from the last point; sets each
/// joint's whole turns since P0 in loop.turn.
Joints closing_joints(Loop& loop, const Robot& robot, const Cell& cell) {
  const int n = loop.n;
  const Joints q_closing =
      follow_line(robot, cell, loop.q[n - 1], loop.P[n - 1], loop.P[0], "closing the loop");
  for (int j = 0; j < 6; ++j) {
    const double turns = std::round((q_closing[j] - loop.q[0][j]) / (2 * kPi));
    if (std::abs(q_closing[j] - loop.q[0][j] - 2 * kPi * turns) > 1e-6) {
      throw std::runtime_error("closing the loop: joint " + std::to_string(j + 1) +
                               " returns to P0 at " + number(q_closing[j] * kRadToDeg) +
                               " deg, not a whole turn from " + number(loop.q[0][j] * kRadToDeg) +
                               " deg (the branch changed)");
    }
    loop.turn[j] = 2 * kPi * turns;
  }
  return q_closing;
}

/// The rows from R0 to R1, at rest at both ends: run-up, the closed loop, overlap, run-out.
struct Stroke {
  std::vector<TrajectoryPoint> rows;
  std::size_t first_process = 0, last_process = 0;  // P0 and the last process row
  double run_up = 0, run_out = 0;                   // mm along the loop before and after them
};

Stroke build_stroke(const Loop& loop, const Joints& q_closing, const Robot& robot,
                    const Cell& cell, const TrajectoryOptions& options, double ramp_wanted) {
  const int n = loop.n;
  const std::vector<Eigen::Isometry3d>& P = loop.P;
  Stroke stroke;
  std::vector<TrajectoryPoint>& rows = stroke.rows;
  // Run-up: whole chords back from P0 until the ramp fits.
  long first = 0;
  while (stroke.run_up < ramp_wanted) stroke.run_up += loop.chord(--first);
  for (long i = first; i < 0; ++i) {
    rows.push_back(row(Segment::approach, P[loop.index(i)], loop.unrolled(i)));
    check_limits(robot, rows.back().q, "the run-up before P0 (row at loop point " +
                                           std::to_string(loop.index(i)) + ")");
  }
  stroke.first_process = rows.size();
  for (long i = 0; i < n; ++i) rows.push_back(row(Segment::process, P[i], loop.unrolled(i)));
  rows.push_back(row(Segment::process, P[0], q_closing));
  // Overlap: whole chords past P0, the last one cut so the overlap is exactly overlap_mm.
  long at = n;  // unrolled index of the last process row, or of the chord it lies on
  double cut = 0;  // fraction of chord `at` covered by the last process row (0: on point `at`)
  for (double remaining = options.overlap_mm; remaining > 1e-9;) {
    const double length = loop.chord(at);
    if (remaining >= length - 1e-9) {
      ++at;
      rows.push_back(row(Segment::process, P[loop.index(at)], loop.unrolled(at)));
      remaining -= length;
    } else {
      cut = remaining / length;
      const Eigen::Isometry3d T = interpolate_pose(P[loop.index(at)], P[loop.index(at + 1)], cut);
      rows.push_back(row(Segment::process, T,
                         follow_line(robot, cell, rows.back().q, rows.back().T_base_tcp, T,
                                     "overlap")));
      remaining = 0;
    }
  }
  stroke.last_process = rows.size() - 1;
  // Run-out: on along the loop until the ramp fits.
  stroke.run_out = cut > 0 ? (1 - cut) * loop.chord(at) : 0;
  if (cut > 0) {
    ++at;
    rows.push_back(row(Segment::retract, P[loop.index(at)], loop.unrolled(at)));
  }
  while (stroke.run_out < ramp_wanted) {
    stroke.run_out += loop.chord(at);
    ++at;
    rows.push_back(row(Segment::retract, P[loop.index(at)], loop.unrolled(at)));
    check_limits(robot, rows.back().q,
                 "the run-out after the last process row (row at loop point " +
                     std::to_string(loop.index(at)) + ")");
  }
  return stroke;
}

/// Chord length of the TCP at each row, from the first (the spline's parameter); throws where
/// two rows coincide.
std::vector<double> chord_lengths(const std::vector<TrajectoryPoint>& rows) {
  const std::size_t K = rows.size();
  std::vector<double> s(K, 0.0);
  for (std::size_t k = 1; k < K; ++k) {
    s[k] = s[k - 1] +
           (rows[k].T_base_tcp.translation() - rows[k - 1].T_base_tcp.translation()).norm();
    if (!(s[k] > s[k - 1])) {
      throw std::runtime_error("rows " + std::to_string(k - 1) + " and " + std::to_string(k) +
                               " of the loop coincide");
    }
  }
  return s;
}

// ---- the time law of the stroke ---------------------------------------------------------------

/// s(t) on a grid over the stroke, and where its rows lie on it.
struct Law {
  std::vector<LawSample> g;
  std::vector<std::size_t> knot_sample;  // grid index of each row
  double ramp_up_s = 0;
  double required_speed_ratio = 0, required_accel_ratio = 0;  // at constant process speed
};

/// The grid, kGridPerInterval samples per row interval and one at the end, each with the TCP's
/// arc length s along its path (StrokePath), the joints' derivatives along s and the speed cap
/// of the joint limits.
///
/// With s' = |p'(u)| and s'' = p'.p'' / |p'| (p the position spline, derivatives along the
/// chord parameter u), the joints along s are
///   dQ/ds = q' / s',   d2Q/ds2 = (q'' - q' s'' / s') / s'^2,
/// q' and q'' central differences of the following joints (step 1e-2 of the row interval: the
/// IK's rounding stays far below the truncation), s Simpson's rule over each grid step. Over
/// the chords s = u and the derivatives are the joint spline's.
void make_law_grid(Law& law, const std::vector<double>& u, const StrokePath& path,
                   const Robot& robot, TimingBasis basis) {
  std::vector<LawSample>& g = law.g;
  const std::size_t K = u.size();
  for (std::size_t k = 0; k + 1 < K; ++k) {
    for (int m = 0; m < kGridPerInterval; ++m) {
      LawSample sample;
      sample.u = u[k] + (u[k + 1] - u[k]) * m / kGridPerInterval;
      sample.interval = k;
      g.push_back(sample);
    }
  }
  {
    LawSample last;
    last.u = u.back();
    last.interval = K - 2;
    g.push_back(last);
  }
  law.knot_sample.resize(K);
  for (std::size_t k = 0; k < K; ++k) {
    law.knot_sample[k] = std::min(g.size() - 1, k * kGridPerInterval);
  }
  const bool chords = basis == TimingBasis::chords;
  auto rate_at = [&](std::size_t k, double at) {
    Eigen::Vector3d p, p1, p2;
    path.tcp(k, at, p, p1, p2);
    return p1.norm();
  };
  double previous_rate = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    LawSample& x = g[i];
    Joints q1, q2;
    double rate = 1, rate_change = 0;
    if (chords) {
      path.spline_joints(x.interval, x.u, x.q, q1, q2);
    } else {
      const double h = 1e-2 * (u[x.interval + 1] - u[x.interval]);
      const Joints before = path.following_joints(x.interval, x.u - h);
      const Joints here = path.following_joints(x.interval, x.u);
      x.q = here;
      const Joints after = path.following_joints(x.interval, x.u + h);
      for (int j = 0; j < 6; ++j) {
        q1[j] = (after[j] - before[j]) / (2 * h);
        q2[j] = (after[j] - 2 * here[j] + before[j]) / (h * h);
      }
      Eigen::Vector3d p, p1, p2;
      path.tcp(x.interval, x.u, p, p1, p2);
      rate = p1.norm();
      // The TCP standing still (turning on the spot) has no speed to keep.
      if (!(rate > 1e-6)) {
        throw std::runtime_error("the TCP stands still between rows " +
                                 std::to_string(x.interval) + " and " +
                                 std::to_string(x.interval + 1) + " of the stroke");
      }
      rate_change = p1.dot(p2) / rate;
    }
    if (i > 0) {
      const LawSample& w = g[i - 1];
      const double mid = chords ? 1 : rate_at(w.interval, (w.u + x.u) / 2);
      x.s = w.s + (x.u - w.u) / 6 * (previous_rate + 4 * mid + rate);
    }
    previous_rate = rate;
    for (int j = 0; j < 6; ++j) {
      x.d1[j] = q1[j] / rate;
      x.d2[j] = (q2[j] - q1[j] * rate_change / rate) / (rate * rate);
    }
    for (int j = 0; j < 6; ++j) {
      const double by_speed = kLimitTarget * robot.max_speed[j] / std::abs(x.d1[j]);
      const double by_accel = std::sqrt(kLimitTarget * robot.max_accel[j] / std::abs(x.d2[j]));
      if (by_speed < x.cap) {
        x.cap = by_speed;
        x.cap_joint = j;
        x.cap_is_accel = false;
      }
      if (by_accel < x.cap) {
        x.cap = by_accel;
        x.cap_joint = j;
        x.cap_is_accel = true;
      }
    }
  }
}

/// The speed allowed along the grid: `speed`, lowered to each sample's cap with a blend in and
/// out whose peak tangential acceleration is `accel`. A blend from speed V down to a cap c and
/// back is v^2 = c^2 + (V^2 - c^2) (1 - cos(pi x)) / 2, x = |s - s_cap| / d, over a half width
/// d = pi (V^2 - c^2) / (4 accel): then v dv/ds peaks at accel, so a shallow dip is short and a
/// deep one long. The envelope is the lowest of all blends, never above a cap at its sample.
std::vector<double> slowdown_envelope(const std::vector<LawSample>& g,
                                      const std::vector<double>& cap, double speed,
                                      double accel) {
  const std::size_t N = g.size();
  const double V2 = speed * speed;
  std::vector<double> v2(N, V2);
  for (std::size_t i = 0; i < N; ++i) {
    if (!(cap[i] < speed)) continue;
    const double c2 = cap[i] * cap[i];
    const double half = kPi * (V2 - c2) / (4 * accel);
    auto blend = [&](std::size_t j) {
      const double x = std::abs(g[j].s - g[i].s) / half;
      if (x >= 1) return false;
      v2[j] = std::min(v2[j], c2 + (V2 - c2) * (1 - std::cos(kPi * x)) / 2);
      return true;
    };
    for (std::size_t j = i; blend(j) && j > 0;) --j;
    for (std::size_t j = i + 1; j < N && blend(j); ++j) {
    }
  }
  std::vector<double> v(N);
  for (std::size_t i = 0; i < N; ++i) v[i] = std::sqrt(v2[i]);
  return v;
}

/// One pass of the law: the caps (with the tightening so far) as an envelope of blends, the
/// ramps at the lowest speed of the envelope over either of them, and t, v and a at every
/// sample.
void time_law_pass(Law& law, double speed, double s_start, double s_end, double accel) {
  std::vector<LawSample>& g = law.g;
  const double L = g.back().s;
  std::vector<double> cap(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) cap[i] = std::min(speed, g[i].cap) * g[i].extra;
  // The ramps run at one speed each, the lowest the envelope leaves over them. Capping the
  // ramps' samples there and making the envelope again keeps it flat over the ramps and blends
  // it from there into the loop (the second round changes those speeds no further).
  double c_up = speed, c_down = speed;
  std::vector<double> v;
  for (int round = 0; round < 2; ++round) {
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (g[i].s <= s_start) cap[i] = std::min(cap[i], c_up);
      if (g[i].s >= s_end) cap[i] = std::min(cap[i], c_down);
    }
    v = slowdown_envelope(g, cap, speed, accel);
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (g[i].s <= s_start) c_up = std::min(c_up, v[i]);
      if (g[i].s >= s_end) c_down = std::min(c_down, v[i]);
    }
  }
  // Ramps: (1 - cos) from rest to c_up over [0, s_start] and back to rest over [s_end, L].
  const double T_up = 2 * s_start / c_up, T_down = 2 * (L - s_end) / c_down;
  law.ramp_up_s = T_up;
  double t_middle = T_up;
  for (std::size_t i = 0; i < g.size(); ++i) {
    LawSample& x = g[i];
    if (x.s <= s_start) {
      x.t = ramp_time(x.s, c_up, s_start);
      x.v = c_up / 2 * (1 - std::cos(kPi * x.t / T_up));
      x.a = c_up * kPi / (2 * T_up) * std::sin(kPi * x.t / T_up);
    } else if (x.s < s_end) {
      const double v0 = g[i - 1].s <= s_start ? c_up : v[i - 1], v1 = v[i];
      const double ds = x.s - g[i - 1].s;
      t_middle += std::abs(v1 - v0) > 1e-12 * v0 ? ds * std::log(v1 / v0) / (v1 - v0)
                                                  : 2 * ds / (v0 + v1);
      x.t = t_middle;
      x.v = v1;
      const double vr = g[i + 1].s >= s_end ? c_down : v[i + 1];
      x.a = x.v * (vr - v0) / (g[i + 1].s - g[i - 1].s);
    } else {
      if (g[i - 1].s < s_end) {  // the first sample at or past s_end closes the middle
        const double v0 = g[i - 1].s <= s_start ? c_up : v[i - 1];
        const double ds = s_end - g[i - 1].s;
        t_middle += std::abs(c_down - v0) > 1e-12 * v0
                        ? ds * std::log(c_down / v0) / (c_down - v0)
                        : 2 * ds / (v0 + c_down);
      }
      // Mirror of the run-up, measured back from the end.
      const double back = ramp_time(L - x.s, c_down, L - s_end);
      x.t = t_middle + T_down - back;
      x.v = c_down / 2 * (1 - std::cos(kPi * back / T_down));
      x.a = -c_down * kPi / (2 * T_down) * std::sin(kPi * back / T_down);
    }
  }
}

/// Checks the limits on the grid and tightens the caps where they break; true when every
/// sample is within them. Also measures the ratios the process speed itself would need.
bool check_and_tighten(Law& law, const Robot& robot, double speed, double s_start,
                       double s_end) {
  bool within = true;
  law.required_speed_ratio = law.required_accel_ratio = 0;
  for (LawSample& x : law.g) {
    double rv = 0, ra = 0;
    for (int j = 0; j < 6; ++j) {
      rv = std::max(rv, std::abs(x.d1[j] * x.v) / robot.max_speed[j]);
      ra = std::max(ra, std::abs(x.d2[j] * x.v * x.v + x.d1[j] * x.a) / robot.max_accel[j]);
      if (x.s >= s_start && x.s <= s_end) {
        law.required_speed_ratio = std::max(
            law.required_speed_ratio, std::abs(x.d1[j] * speed) / robot.max_speed[j]);
        law.required_accel_ratio = std::max(
            law.required_accel_ratio, std::abs(x.d2[j] * speed * speed) / robot.max_accel[j]);
      }
    }
    if (rv > 1 + kRatioSlack || ra > 1 + kRatioSlack) {
      within = false;
      x.extra *= 0.98 * std::min(rv > 1 ? 1 / rv : 1.0, ra > 1 ? 1 / std::sqrt(ra) : 1.0);
    }
  }
  return within;
}

/// The time law on the grid: passes of time_law_pass and check_and_tighten until the limits
/// hold (a warning when kMaxLimitPasses do not get there).
void plan_law(Law& law, const Robot& robot, double speed, double s_start, double s_end,
              double accel, std::vector<std::string>& warnings) {
  for (int pass = 0;; ++pass) {
    time_law_pass(law, speed, s_start, s_end, accel);
    if (check_and_tighten(law, robot, speed, s_start, s_end)) break;
    if (pass + 1 == kMaxLimitPasses) {
      warnings.push_back("the slow-down did not bring every joint within its limits in " +
                         std::to_string(kMaxLimitPasses) + " passes; see the joint ratios");
      break;
    }
  }
}

// ---- rows with times and derivatives ----------------------------------------------------------

/// Rest-to-rest time of a straight move of `distance` at approach_speed_mm_s, stretched (with a
/// warning naming `what`) where a joint would break a limit.
double move_time(const Robot& robot, const TrajectoryOptions& options, const Joints& qa,
                 const Joints& qb, double distance, const char* what,
                 std::vector<std::string>& warnings) {
  double T = distance / options.approach_speed_mm_s;
  double stretch = 1;
  int joint = -1;
  for (int j = 0; j < 6; ++j) {
    const double dq = std::abs(qb[j] - qa[j]);
    const double by_speed = kQuinticPeakSpeed * dq / (T * robot.max_speed[j]) / kLimitTarget;
    const double by_accel =
        std::sqrt(kQuinticPeakAccel * dq / (T * T * robot.max_accel[j]) / kLimitTarget);
    if (std::max(by_speed, by_accel) > stretch) {
      stretch = std::max(by_speed, by_accel);
      joint = j;
    }
  }
  if (joint >= 0) {
    warnings.push_back(std::string(what) + " takes " + number(T * stretch) + " s instead of " +
                       number(T) + " s: joint " + std::to_string(joint + 1) +
                       " would pass its limit at approach_speed_mm_s");
  }
  return T * stretch;
}

/// The rows' dq and ddq that make the quintics between them (interpolate_joints) follow the
/// planned joints best: where the path bends sharply within a row interval (a corner of 90 deg
/// and more) the planned joints are far from a quintic in time, and the law's own derivatives at
/// the rows give quintics whose TCP runs 25 to 59 mm/s at 40 there (the boot's tread). Per joint,
/// a linear least-squares fit to every grid sample of the stroke's law, of the position and (times
/// the interval's duration) the velocity, with a weak pull (1e-3) towards the law's derivatives
/// at the rows; the rows at rest keep zero. The normal equations are banded (each interval
/// couples two rows), solved sparse.
void fit_row_derivatives(std::vector<TrajectoryPoint>& rows, std::size_t first, const Law& law) {
  const std::size_t K = law.knot_sample.size();
  if (K < 3) return;
  const long size = long(2 * (K - 2));  // dq, ddq of rows 1 .. K-2 of the stroke
  auto unknown = [](std::size_t k, int which) { return long(2 * (k - 1) + std::size_t(which)); };
  for (int j = 0; j < 6; ++j) {
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(size);
    // One residual: the sum of coefficient x unknown over `terms`, minus `target`.
    auto add = [&](const std::vector<std::pair<long, double>>& terms, double target) {
      for (const auto& [a, ca] : terms) {
        rhs[a] += ca * target;
        for (const auto& [b, cb] : terms) entries.emplace_back(a, b, ca * cb);
      }
    };
    for (std::size_t k = 0; k + 1 < K; ++k) {
      const TrajectoryPoint& A = rows[first + k];
      const TrajectoryPoint& B = rows[first + k + 1];
      const double h = B.t - A.t;
      for (std::size_t i = law.knot_sample[k]; i <= law.knot_sample[k + 1]; ++i) {
        const LawSample& x = law.g[i];
        const double u = (x.t - law.g[law.knot_sample[k]].t) / h;
        const double u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
        // The quintic Hermite basis of interpolate_joints and its derivative along u:
        // q = H0 qA + H1 h dqA + H2 h^2 ddqA + H3 qB + H4 h dqB + H5 h^2 ddqB.
        const double H[6] = {1 - 10 * u3 + 15 * u4 - 6 * u5, u - 6 * u3 + 8 * u4 - 3 * u5,
                             (u2 - 3 * u3 + 3 * u4 - u5) / 2, 10 * u3 - 15 * u4 + 6 * u5,
                             -4 * u3 + 7 * u4 - 3 * u5, (u3 - 2 * u4 + u5) / 2};
        const double D[6] = {-30 * u2 + 60 * u3 - 30 * u4, 1 - 18 * u2 + 32 * u3 - 15 * u4,
                             u - 4.5 * u2 + 6 * u3 - 2.5 * u4, 30 * u2 - 60 * u3 + 30 * u4,
                             -12 * u2 + 28 * u3 - 15 * u4, 1.5 * u2 - 4 * u3 + 2.5 * u4};
        for (const bool velocity : {false, true}) {
          const double* c = velocity ? D : H;  // velocity x h = D . (the same terms)
          double target = velocity ? h * x.d1[j] * x.v : x.q[j];
          target -= c[0] * A.q[j] + c[3] * B.q[j];
          std::vector<std::pair<long, double>> terms;
          if (k >= 1) {
            terms.push_back({unknown(k, 0), c[1] * h});
            terms.push_back({unknown(k, 1), c[2] * h * h});
          }
          if (k + 1 <= K - 2) {
            terms.push_back({unknown(k + 1, 0), c[4] * h});
            terms.push_back({unknown(k + 1, 1), c[5] * h * h});
          }
          add(terms, target);
        }
      }
    }
    for (std::size_t k = 1; k + 1 < K; ++k) {
      const double h = rows[first + k + 1].t - rows[first + k].t;
      add({{unknown(k, 0), 1e-3 * h}}, 1e-3 * h * rows[first + k].dq[j]);
      add({{unknown(k, 1), 1e-3 * h * h}}, 1e-3 * h * h * rows[first + k].ddq[j]);
    }
    Eigen::SparseMatrix<double> normal(size, size);
    normal.setFromTriplets(entries.begin(), entries.end());
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
    if (solver.info() != Eigen::Success) return;  // keep the law's own derivatives
    const Eigen::VectorXd x = solver.solve(rhs);
    for (std::size_t k = 1; k + 1 < K; ++k) {
      rows[first + k].dq[j] = x[unknown(k, 0)];
      rows[first + k].ddq[j] = x[unknown(k, 1)];
    }
  }
}

/// The trajectory's rows: the approach start (with approach_mm), the stroke's rows at the law's
/// times with q, dq and ddq (at rest at both ends; with `fit`, dq and ddq fitted so the quintics
/// follow the law between the rows), and the retract end.
void add_timed_rows(Trajectory& out, const Stroke& stroke, const Law& law, const Robot& robot,
                    const Cell& cell, const TrajectoryOptions& options, bool fit) {
  const bool approach = options.approach_mm > 0;
  const std::size_t K = stroke.rows.size();
  std::vector<TrajectoryPoint>& rows = out.points;
  double t0 = 0;
  if (approach) {
    const TrajectoryPoint& first = stroke.rows.front();
    const Eigen::Isometry3d T = backed_off(first.T_base_tcp, options.approach_mm);
    rows.push_back(row(Segment::approach, T,
                       follow_line(robot, cell, first.q, first.T_base_tcp, T, "approach start")));
    t0 = move_time(robot, options, rows.back().q, first.q, options.approach_mm, "the approach",
                   out.warnings);
  }
  for (std::size_t k = 0; k < K; ++k) {
    TrajectoryPoint p = stroke.rows[k];
    const LawSample& x = law.g[law.knot_sample[k]];
    p.t = t0 + x.t;
    for (int j = 0; j < 6; ++j) {
      p.dq[j] = x.d1[j] * x.v;
      p.ddq[j] = x.d2[j] * x.v * x.v + x.d1[j] * x.a;
    }
    if (k == 0 || k + 1 == K) p.dq = p.ddq = Joints{};  // at rest
    rows.push_back(p);
  }
  if (fit) fit_row_derivatives(rows, rows.size() - K, law);
  if (approach) {
    const TrajectoryPoint& last = rows.back();
    const Eigen::Isometry3d T = backed_off(last.T_base_tcp, options.approach_mm);
    TrajectoryPoint end = row(Segment::retract, T,
                              follow_line(robot, cell, last.q, last.T_base_tcp, T, "retract end"));
    end.t = last.t + move_time(robot, options, last.q, end.q, options.approach_mm, "the retract",
                               out.warnings);
    rows.push_back(end);
  }
}

// ---- slow-downs, where and by how much --------------------------------------------------------

/// The stretches of the process segment where the law runs below the target speed, each with
/// the joint and kind of limit of its tightest cap; row indices shifted by row_offset (the
/// approach start row).
std::vector<SlowDown> find_slowdowns(const Law& law, double speed, double s_start, double s_end,
                                     std::size_t row_offset, std::size_t K) {
  const std::vector<LawSample>& g = law.g;
  std::vector<SlowDown> slowdowns;
  for (std::size_t i = 0; i < g.size();) {
    const bool slow = g[i].s >= s_start && g[i].s <= s_end && g[i].v < speed * (1 - 1e-3);
    if (!slow) {
      ++i;
      continue;
    }
    SlowDown sd;
    std::size_t lowest = i, binding = i;
    std::size_t j = i;
    for (; j < g.size() && g[j].s <= s_end && g[j].v < speed * (1 - 1e-3); ++j) {
      if (g[j].v < g[lowest].v) lowest = j;
      if (g[j].cap * g[j].extra < g[binding].cap * g[binding].extra) binding = j;
    }
    sd.from_mm = g[i].s - s_start;
    sd.to_mm = g[j - 1].s - s_start;
    sd.first_row = row_offset + g[i].interval;
    sd.last_row = row_offset + std::min(K - 1, g[j - 1].interval + 1);
    sd.min_speed_mm_s = g[lowest].v;
    sd.joint = g[binding].cap_joint + 1;
    sd.limit = g[binding].cap_is_accel ? "acceleration" : "speed";
    slowdowns.push_back(sd);
    i = j;
  }
  return slowdowns;
}

std::string slowdown_warning(const SlowDown& sd, double speed) {
  return "slowed to " + number(sd.min_speed_mm_s) + " mm/s (" +
         number(100 * sd.min_speed_mm_s / speed) + " % of " + number(speed) + ") from " +
         number(sd.from_mm) + " to " + number(sd.to_mm) + " mm after P0 (rows " +
         std::to_string(sd.first_row) + " to " + std::to_string(sd.last_row) + "): joint " +
         std::to_string(sd.joint) + " " + sd.limit + " limit";
}

// ---- measures on the interpolated reference ---------------------------------------------------

Eigen::Vector3d reference_tcp(const Trajectory& trajectory, const Robot& robot, const Cell& cell,
                              double t) {
  return (forward_kinematics(robot, interpolate_joints(trajectory, t).q) * cell.T_flange_tcp)
      .translation();
}

/// TCP speed at 1 kHz over the process segment (rows first_row to last_row): its mean, slowest
/// and fastest interval, and the share of the path's length run within kEvenSpeedRel of the
/// target outside the slow-downs (whose blends count as uneven even where they are shallow).
void measure_tcp_speed(Trajectory& out, const Robot& robot, const Cell& cell,
                       std::size_t first_row, std::size_t last_row) {
  const double t_a = out.points[first_row].t, t_b = out.points[last_row].t;
  const int samples = std::max(1, int(std::ceil((t_b - t_a) / kSampleS - 1e-9)));
  Eigen::Vector3d previous = reference_tcp(out, robot, cell, t_a);
  double length = 0, even = 0, slowest = std::numeric_limits<double>::infinity(), fastest = 0;
  // Outside the slow-downs and beyond kEvenSpeedRel of the target: length, slowest, fastest.
  double uneven_mm = 0, uneven_slowest = std::numeric_limits<double>::infinity(),
         uneven_fastest = 0;
  auto in_slowdown = [&](double from_mm, double to_mm) {
    for (const SlowDown& sd : out.slowdowns)
      if (to_mm > sd.from_mm && from_mm < sd.to_mm) return true;
    return false;
  };
  for (int k = 1; k <= samples; ++k) {
    const double ta = t_a + (k - 1) * kSampleS;
    const double tb = std::min(t_b, t_a + k * kSampleS);
    const Eigen::Vector3d p = reference_tcp(out, robot, cell, tb);
    const double d = (p - previous).norm();
    if (tb > ta) {
      const double v = d / (tb - ta);
      slowest = std::min(slowest, v);
      fastest = std::max(fastest, v);
      const bool slowed = in_slowdown(length, length + d);
      if (std::abs(v - out.target_speed_mm_s) <= kEvenSpeedRel * out.target_speed_mm_s) {
        if (!slowed) even += d;
      } else if (!slowed) {
        uneven_mm += d;
        uneven_slowest = std::min(uneven_slowest, v);
        uneven_fastest = std::max(uneven_fastest, v);
      }
    }
    length += d;
    previous = p;
  }
  out.tcp_speed_mm_s = out.duration_s > 0 ? length / out.duration_s : 0;
  out.tcp_speed_min_mm_s = std::isfinite(slowest) ? slowest : 0;
  out.tcp_speed_max_mm_s = fastest;
  out.even_speed_share = length > 0 ? even / length : 0;
  // The quintics between rows follow the planned path closely only where it bends gently; at a
  // corner of much more than 45 deg between two rows they stray from its constant speed.
  if (uneven_mm > 1e-3 * length) {
    out.warnings.push_back("the TCP speed strays more than 5 % from " +
                           number(out.target_speed_mm_s) + " mm/s outside any slow-down over " +
                           number(uneven_mm) + " mm of the path (" +
                           number(100 * uneven_mm / length) + " %, from " +
                           number(uneven_slowest) + " to " + number(uneven_fastest) +
                           " mm/s), at its sharpest corners");
  }
}

/// Joint speed and acceleration ratios over the whole motion, at 1 kHz and at the rows.
void measure_joint_ratios(Trajectory& out, const Robot& robot) {
  auto ratios = [&](const JointReference& r) {
    for (int j = 0; j < 6; ++j) {
      out.max_joint_speed_ratio =
          std::max(out.max_joint_speed_ratio, std::abs(r.dq[j]) / robot.max_speed[j]);
      out.max_joint_accel_ratio =
          std::max(out.max_joint_accel_ratio, std::abs(r.ddq[j]) / robot.max_accel[j]);
    }
  };
  const long ticks = long(std::ceil(out.total_s / kSampleS));
  for (long k = 0; k <= ticks; ++k) {
    ratios(interpolate_joints(out, std::min(out.total_s, k * kSampleS)));
  }
  for (const TrajectoryPoint& p : out.points) ratios(JointReference{p.q, p.dq, p.ddq});
}

/// Distance of the reference TCP from the programs' straight moves between process rows.
void measure_chord_deviation(Trajectory& out, const Robot& robot, const Cell& cell,
                             std::size_t first_row, std::size_t last_row) {
  const std::vector<TrajectoryPoint>& rows = out.points;
  for (std::size_t k = first_row; k < last_row; ++k) {
    const Eigen::Vector3d a = rows[k].T_base_tcp.translation();
    const Eigen::Vector3d b = rows[k + 1].T_base_tcp.translation();
    const Eigen::Vector3d ab = b - a;
    for (int m = 1; m < 8; ++m) {
      const double t = rows[k].t + (rows[k + 1].t - rows[k].t) * m / 8;
      const Eigen::Vector3d p = reference_tcp(out, robot, cell, t);
      const double f = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      out.max_chord_deviation_mm = std::max(out.max_chord_deviation_mm, (p - (a + f * ab)).norm());
    }
  }
}

}  // namespace

const char* to_string(Segment segment) noexcept {
  switch (segment) {
    case Segment::approach: return "approach";
    case Segment::process: return "process";
    case Segment::retract: return "retract";
  }
  return "unknown";
}

void TrajectoryOptions::validate() const {
  options::check_fields(*this);
  if ((speed_mm_s > 0) == (sample_time_s > 0)) {
    throw std::invalid_argument("speed_mm_s = " + number(speed_mm_s) + " and sample_time_s = " +
                                number(sample_time_s) + ": set exactly one of them, the other to 0");
  }
}

JointReference interpolate_joints(const Trajectory& trajectory, double t) noexcept {
  const std::vector<TrajectoryPoint>& p = trajectory.points;
  JointReference out;
  if (p.empty()) return out;
  if (p.size() == 1 || t <= p.front().t) {
    out.q = p.front().q;
    return out;
  }
  if (t >= p.back().t) {
    out.q = p.back().q;
    return out;
  }
  const auto after = std::upper_bound(
      p.begin(), p.end(), t, [](double v, const TrajectoryPoint& point) { return v < point.t; });
  const std::size_t i = std::size_t(after - p.begin()) - 1;
  const double h = p[i + 1].t - p[i].t;
  if (!(h > 0)) {
    out.q = p[i + 1].q;
    return out;
  }
  // Quintic x(u) = c0 + c1 u + ... + c5 u^5 on u = (t - t_i) / h matching position, velocity and
  // acceleration at both rows.
  const double u = (t - p[i].t) / h;
  for (int j = 0; j < 6; ++j) {
    const double c0 = p[i].q[j], c1 = h * p[i].dq[j], c2 = h * h * p[i].ddq[j] / 2;
    const double A = p[i + 1].q[j] - (c0 + c1 + c2);
    const double B = h * p[i + 1].dq[j] - (c1 + 2 * c2);
    const double C = h * h * p[i + 1].ddq[j] - 2 * c2;
    const double c3 = 10 * A - 4 * B + C / 2, c4 = -15 * A + 7 * B - C, c5 = 6 * A - 3 * B + C / 2;
    out.q[j] = c0 + u * (c1 + u * (c2 + u * (c3 + u * (c4 + u * c5))));
    out.dq[j] = (c1 + u * (2 * c2 + u * (3 * c3 + u * (4 * c4 + u * 5 * c5)))) / h;
    out.ddq[j] = (2 * c2 + u * (6 * c3 + u * (12 * c4 + u * 20 * c5))) / (h * h);
  }
  return out;
}

Trajectory plan_trajectory(const JointPath& path, const Robot& robot, const Cell& cell,
                           const TrajectoryOptions& options) {
  return detail::plan_trajectory(path, robot, cell, options, TimingBasis::real_path);
}

Trajectory detail::plan_trajectory(const JointPath& path, const Robot& robot, const Cell& cell,
                                   const TrajectoryOptions& options, TimingBasis basis) {
  options.validate();
  robot.validate();
  const int n = int(path.q.size());
  if (n < 2)
    throw std::runtime_error("the joint path has " + std::to_string(n) +
                             " poses; a loop needs 2 or more");
  if (int(path.T_base_tcp.size()) != n) {
    throw std::runtime_error("the joint path has " + std::to_string(n) + " joint rows but " +
                             std::to_string(path.T_base_tcp.size()) + " poses");
  }
  Loop loop{path.T_base_tcp, path.q, n};
  const double loop_mm = loop_length(loop);
  if (options.overlap_mm >= loop_mm) {
    throw std::runtime_error("overlap_mm = " + number(options.overlap_mm) +
                             " is not shorter than the loop (" + number(loop_mm) + " mm)");
  }
  // The run-up's length follows from the speed, and with sample_time_s the speed from the real
  // path's length, known once the stroke is built: a first guess from the chords, the stroke
  // built again longer when the real speed needs a longer run-up.
  const int intervals = rim_intervals(path);
  double speed =
      options.sample_time_s > 0 ? loop_mm / (intervals * options.sample_time_s) : options.speed_mm_s;
  double ramp_wanted = kPi * speed * speed / (4 * options.ramp_accel_mm_s2);
  const Joints q_closing = closing_joints(loop, robot, cell);
  Stroke stroke;
  Law law;
  double s_start = 0, s_end = 0;
  for (int attempt = 0;; ++attempt) {
    if (ramp_wanted >= loop_mm) {
      throw std::runtime_error("the run-up from rest to " + number(speed) + " mm/s at " +
                               number(options.ramp_accel_mm_s2) + " mm/s^2 needs " +
                               number(ramp_wanted) + " mm, not shorter than the loop (" +
                               number(loop_mm) + " mm); raise trajectory.ramp_accel_mm_s2");
    }
    stroke = build_stroke(loop, q_closing, robot, cell, options, ramp_wanted);
    // Geometry: the TCP's path over the stroke's chord length u, and its arc length along it.
    const std::vector<double> u = chord_lengths(stroke.rows);
    law = Law{};
    make_law_grid(law, u, StrokePath(u, stroke.rows, robot, cell), robot, basis);
    const auto real_s = [&](std::size_t row) { return law.g[law.knot_sample[row]].s; };
    s_start = real_s(stroke.first_process);
    s_end = real_s(stroke.last_process);
    if (options.sample_time_s > 0) {
      const double loop_real = real_s(stroke.first_process + std::size_t(n)) - s_start;
      speed = loop_real / (intervals * options.sample_time_s);
    }
    const double needed = kPi * speed * speed / (4 * options.ramp_accel_mm_s2);
    const double shortest = std::min(s_start, law.g.back().s - s_end);
    if (shortest >= needed * (1 - 1e-9) || attempt == 3) break;
    ramp_wanted += needed - shortest;
  }

  Trajectory out;
  plan_law(law, robot, speed, s_start, s_end, options.ramp_accel_mm_s2, out.warnings);
  const std::size_t K = stroke.rows.size();

  // The fitted rows follow the law more closely, but are not the law the limits were checked
  // on: where they would pass a limit that the law's own derivatives keep, those are kept.
  const bool fit = basis == TimingBasis::real_path;
  const std::vector<std::string> law_warnings = out.warnings;
  add_timed_rows(out, stroke, law, robot, cell, options, fit);
  out.total_s = out.points.back().t;
  if (fit) {
    measure_joint_ratios(out, robot);
    if (out.max_joint_speed_ratio > 1 + 1e-6 || out.max_joint_accel_ratio > 1 + 1e-6) {
      out = Trajectory{};
      out.warnings = law_warnings;
      add_timed_rows(out, stroke, law, robot, cell, options, false);
    }
    out.max_joint_speed_ratio = out.max_joint_accel_ratio = 0;
  }
  const std::size_t row_offset = options.approach_mm > 0 ? 1 : 0;  // the approach start row
  const std::size_t first_row = row_offset + stroke.first_process;
  const std::size_t last_row = row_offset + stroke.last_process;
  out.duration_s = out.points[last_row].t - out.points[first_row].t;
  out.total_s = out.points.back().t;
  out.target_speed_mm_s = speed;
  out.required_joint_speed_ratio = law.required_speed_ratio;
  out.required_joint_accel_ratio = law.required_accel_ratio;
  out.ramp_mm = std::min(s_start, law.g.back().s - s_end);
  out.ramp_s = law.ramp_up_s;

  out.slowdowns = find_slowdowns(law, speed, s_start, s_end, row_offset, K);
  for (const SlowDown& sd : out.slowdowns) out.warnings.push_back(slowdown_warning(sd, speed));

  measure_tcp_speed(out, robot, cell, first_row, last_row);
  measure_joint_ratios(out, robot);
  measure_chord_deviation(out, robot, cell, first_row, last_row);
  if (out.max_joint_speed_ratio > 1 + 1e-6) {
    out.warnings.push_back("a joint needs " + number(out.max_joint_speed_ratio) +
                           " x its speed limit");
  }
  if (out.max_joint_accel_ratio > 1 + 1e-6) {
    out.warnings.push_back("a joint needs " + number(out.max_joint_accel_ratio) +
                           " x its acceleration limit");
  }
  return out;
}

}  // namespace solepath::kinematics
