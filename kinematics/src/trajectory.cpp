// Stage `trajectory`: time stamps for constant TCP speed round the closed loop, a smooth start
// from rest and stop, lead-in and lead-out along the tool axis, and local slow-down where a joint
// limit binds.
//
// How it is built (the header of plan_trajectory lists the rows):
//  1. rows: the loop unrolled over its closing turn (a joint that turns a whole turn round the loop,
//     e.g. J6 following the tangent, continues past 2 pi rather than jumping back), extended by a
//     run-up before P0 and a run-out after the last process row along the loop's own points;
//  2. geometry: per joint a C2 cubic spline Q(s) through the rows over the TCP's arc length s;
//  3. time law s(t) on a grid of a few samples per row interval: the process speed capped where a
//     joint would pass 95 % of its speed or acceleration limit, the cap made smooth (an erosion
//     then two box filters of the same reach, which stays below the cap everywhere), and a
//     (1 - cos) ramp from rest at either end; repeated with tighter caps where the smoothed law
//     still breaks a limit (the blends add tangential acceleration);
//  4. rows get q, dq = Q' v, ddq = Q'' v^2 + Q' a; interpolate_joints joins them with quintics;
//  5. the slow-downs are read off the law, and the result is measured on the interpolated
//     reference (TCP speed, joint ratios, chord deviation).
// plan_trajectory runs these phases in order: build_stroke (1), arc_lengths and JointSpline (2),
// plan_law (3), add_timed_rows (4), find_slowdowns and the measure_* functions (5).
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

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

// ---- geometry: a C2 cubic spline per joint over arc length ----------------------------------

// Clamped cubic spline (end slopes from the parabola through the first and last three knots).
class JointSpline {
 public:
  JointSpline(std::vector<double> s, std::vector<Joints> q) : s_(std::move(s)), q_(std::move(q)) {
    const std::size_t n = s_.size();
    m_.assign(n, Joints{});
    if (n < 2) return;
    std::vector<double> h(n - 1);
    for (std::size_t k = 0; k + 1 < n; ++k) h[k] = s_[k + 1] - s_[k];
    for (int j = 0; j < 6; ++j) {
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
  void evaluate(std::size_t k, double s, Joints& q, Joints& d1, Joints& d2) const {
    const double h = s_[k + 1] - s_[k];
    const double u = s - s_[k], w = s_[k + 1] - s;
    for (int j = 0; j < 6; ++j) {
      const double m0 = m_[k][j], m1 = m_[k + 1][j];
      const double c0 = q_[k][j] / h - m0 * h / 6, c1 = q_[k + 1][j] / h - m1 * h / 6;
      q[j] = m0 * w * w * w / (6 * h) + m1 * u * u * u / (6 * h) + c0 * w + c1 * u;
      d1[j] = -m0 * w * w / (2 * h) + m1 * u * u / (2 * h) - c0 + c1;
      d2[j] = (m0 * w + m1 * u) / h;
    }
  }

 private:
  std::vector<double> s_;
  std::vector<Joints> q_, m_;

  // Derivative at the outer end of the parabola through three knots with spacings h0, h1 and
  // chord slopes d0, d1 (at the first knot when `first`, else at the last).
  static double parabola_slope(double h0, double h1, double d0, double d1, bool first) {
    return first ? ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1)
                 : ((2 * h1 + h0) * d1 - h1 * d0) / (h0 + h1);
  }
};

// ---- the time law of the main stroke --------------------------------------------------------

struct LawSample {
  double s = 0;
  std::size_t interval = 0;  // spline interval the sample lies in
  Joints d1{}, d2{};         // Q', Q''
  double cap = 0;            // speed cap from the limits, before smoothing
  int cap_joint = 0;         // 0-based joint and kind of the limit that sets `cap`
  bool cap_is_accel = false;
  double extra = 1;          // tightening factor from earlier passes
  double v = 0, a = 0, t = 0;
};

// Lowest value within +-half of each sample (clipped at the ends): a sliding-window minimum
// (the window's ends only move forward), linear in the number of samples however dense.
std::vector<double> erode(const std::vector<LawSample>& g, const std::vector<double>& f,
                          double half) {
  std::vector<double> out(f.size());
  std::deque<std::size_t> window;  // indices of increasing values
  std::size_t next = 0;            // first sample not yet in the window
  for (std::size_t i = 0; i < f.size(); ++i) {
    while (next < f.size() && g[next].s <= g[i].s + half) {
      while (!window.empty() && f[window.back()] >= f[next]) window.pop_back();
      window.push_back(next++);
    }
    while (g[window.front()].s < g[i].s - half) window.pop_front();
    out[i] = f[window.front()];
  }
  return out;
}

// Mean of the piecewise linear f over [s - half, s + half] (clipped at the ends).
std::vector<double> box(const std::vector<LawSample>& g, const std::vector<double>& f,
                        double half) {
  const std::size_t n = f.size();
  std::vector<double> F(n, 0.0);  // integral from the first sample
  for (std::size_t i = 1; i < n; ++i) F[i] = F[i - 1] + (f[i] + f[i - 1]) / 2 * (g[i].s - g[i - 1].s);
  auto integral_to = [&](double x) {
    if (x <= g.front().s) return 0.0;
    if (x >= g.back().s) return F.back();
    const auto it = std::upper_bound(g.begin(), g.end(), x,
                                     [](double v, const LawSample& p) { return v < p.s; });
    const std::size_t j = std::size_t(it - g.begin()) - 1;
    const double h = g[j + 1].s - g[j].s, u = x - g[j].s;
    return F[j] + f[j] * u + (f[j + 1] - f[j]) * u * u / (2 * h);
  };
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = std::max(g.front().s, g[i].s - half), b = std::min(g.back().s, g[i].s + half);
    out[i] = b > a ? (integral_to(b) - integral_to(a)) / (b - a) : f[i];
  }
  return out;
}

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

/// The loop's length; throws where two neighbouring process points coincide.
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

/// Arc length of the TCP at each row, from the first; throws where two rows coincide.
std::vector<double> arc_lengths(const std::vector<TrajectoryPoint>& rows) {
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

/// The grid, kGridPerInterval samples per row interval and one at the end, with Q', Q'' and the
/// speed cap of the joint limits at each sample.
void make_law_grid(Law& law, const std::vector<double>& s, const JointSpline& spline,
                   const Robot& robot, double speed) {
  std::vector<LawSample>& g = law.g;
  const std::size_t K = s.size();
  for (std::size_t k = 0; k + 1 < K; ++k) {
    for (int m = 0; m < kGridPerInterval; ++m) {
      LawSample sample;
      sample.s = s[k] + (s[k + 1] - s[k]) * m / kGridPerInterval;
      sample.interval = k;
      g.push_back(sample);
    }
  }
  {
    LawSample last;
    last.s = s.back();
    last.interval = K - 2;
    g.push_back(last);
  }
  law.knot_sample.resize(K);
  for (std::size_t k = 0; k < K; ++k) {
    law.knot_sample[k] = std::min(g.size() - 1, k * kGridPerInterval);
  }
  for (LawSample& sample : g) {
    Joints q;
    spline.evaluate(sample.interval, sample.s, q, sample.d1, sample.d2);
    sample.cap = speed;
    for (int j = 0; j < 6; ++j) {
      const double by_speed = kLimitTarget * robot.max_speed[j] / std::abs(sample.d1[j]);
      const double by_accel = std::sqrt(kLimitTarget * robot.max_accel[j] / std::abs(sample.d2[j]));
      if (by_speed < sample.cap) {
        sample.cap = by_speed;
        sample.cap_joint = j;
        sample.cap_is_accel = false;
      }
      if (by_accel < sample.cap) {
        sample.cap = by_accel;
        sample.cap_joint = j;
        sample.cap_is_accel = true;
      }
    }
  }
}

/// One pass of the law: the caps (with the tightening so far) smoothed, the ramps at the lowest
/// cap near either end, and t, v and a at every sample.
void time_law_pass(Law& law, double speed, double s_start, double s_end, double reach) {
  std::vector<LawSample>& g = law.g;
  const double L = g.back().s;
  std::vector<double> cap(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) cap[i] = std::min(speed, g[i].cap) * g[i].extra;
  // The ramps run at one speed each: the lowest cap from the stroke's end to two reaches past
  // the ramp, which keeps the smoothed law flat over the whole ramp.
  double c_up = speed, c_down = speed;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (g[i].s <= s_start + 3 * reach) c_up = std::min(c_up, cap[i]);
    if (g[i].s >= s_end - 3 * reach) c_down = std::min(c_down, cap[i]);
  }
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (g[i].s <= s_start + 2 * reach) cap[i] = std::min(cap[i], c_up);
    if (g[i].s >= s_end - 2 * reach) cap[i] = std::min(cap[i], c_down);
  }
  std::vector<double> v = box(g, box(g, erode(g, cap, reach), reach / 2), reach / 2);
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

/// The time law of the stroke: passes of time_law_pass and check_and_tighten until the limits
/// hold (a warning when kMaxLimitPasses do not get there).
Law plan_law(const std::vector<double>& s, const JointSpline& spline, const Robot& robot,
             double speed, double s_start, double s_end, double ramp_wanted,
             std::vector<std::string>& warnings) {
  Law law;
  make_law_grid(law, s, spline, robot, speed);
  const double reach = ramp_wanted / 2;  // how far a slow-down blends out on either side
  for (int pass = 0;; ++pass) {
    time_law_pass(law, speed, s_start, s_end, reach);
    if (check_and_tighten(law, robot, speed, s_start, s_end)) break;
    if (pass + 1 == kMaxLimitPasses) {
      warnings.push_back("the slow-down did not bring every joint within its limits in " +
                         std::to_string(kMaxLimitPasses) + " passes; see the joint ratios");
      break;
    }
  }
  return law;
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

/// The trajectory's rows: the approach start (with approach_mm), the stroke's rows at the law's
/// times with q, dq and ddq (at rest at both ends), and the retract end.
void add_timed_rows(Trajectory& out, const Stroke& stroke, const Law& law, const Robot& robot,
                    const Cell& cell, const TrajectoryOptions& options) {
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
/// and fastest interval.
void measure_tcp_speed(Trajectory& out, const Robot& robot, const Cell& cell,
                       std::size_t first_row, std::size_t last_row) {
  const double t_a = out.points[first_row].t, t_b = out.points[last_row].t;
  const int samples = std::max(1, int(std::ceil((t_b - t_a) / kSampleS - 1e-9)));
  Eigen::Vector3d previous = reference_tcp(out, robot, cell, t_a);
  double length = 0, slowest = std::numeric_limits<double>::infinity(), fastest = 0;
  for (int k = 1; k <= samples; ++k) {
    const double ta = t_a + (k - 1) * kSampleS;
    const double tb = std::min(t_b, t_a + k * kSampleS);
    const Eigen::Vector3d p = reference_tcp(out, robot, cell, tb);
    const double d = (p - previous).norm();
    length += d;
    if (tb > ta) {
      slowest = std::min(slowest, d / (tb - ta));
      fastest = std::max(fastest, d / (tb - ta));
    }
    previous = p;
  }
  out.tcp_speed_mm_s = out.duration_s > 0 ? length / out.duration_s : 0;
  out.tcp_speed_min_mm_s = std::isfinite(slowest) ? slowest : 0;
  out.tcp_speed_max_mm_s = fastest;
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
  // sample_time_s is the time per rim interval: poses ik added between rim points do not count.
  const std::vector<int> inputs = input_poses_of(path);
  const auto rim_points = std::count_if(inputs.begin(), inputs.end(), [](int i) { return i >= 0; });
  const double speed = options.sample_time_s > 0
                           ? loop_mm / (double(rim_points) * options.sample_time_s)
                           : options.speed_mm_s;
  const double ramp_wanted = kPi * speed * speed / (4 * options.ramp_accel_mm_s2);
  if (ramp_wanted >= loop_mm) {
    throw std::runtime_error("the run-up from rest to " + number(speed) + " mm/s at " +
                             number(options.ramp_accel_mm_s2) + " mm/s^2 needs " +
                             number(ramp_wanted) + " mm, not shorter than the loop (" +
                             number(loop_mm) + " mm); raise trajectory.ramp_accel_mm_s2");
  }

  const Joints q_closing = closing_joints(loop, robot, cell);
  const Stroke stroke = build_stroke(loop, q_closing, robot, cell, options, ramp_wanted);

  // Geometry: Q(s) over the stroke.
  const std::size_t K = stroke.rows.size();
  const std::vector<double> s = arc_lengths(stroke.rows);
  std::vector<Joints> knots_q(K);
  for (std::size_t k = 0; k < K; ++k) knots_q[k] = stroke.rows[k].q;
  const JointSpline spline(s, knots_q);
  const double s_start = s[stroke.first_process], s_end = s[stroke.last_process];

  Trajectory out;
  const Law law = plan_law(s, spline, robot, speed, s_start, s_end, ramp_wanted, out.warnings);
  out.required_joint_speed_ratio = law.required_speed_ratio;
  out.required_joint_accel_ratio = law.required_accel_ratio;

  add_timed_rows(out, stroke, law, robot, cell, options);
  const std::size_t row_offset = options.approach_mm > 0 ? 1 : 0;  // the approach start row
  const std::size_t first_row = row_offset + stroke.first_process;
  const std::size_t last_row = row_offset + stroke.last_process;
  out.duration_s = out.points[last_row].t - out.points[first_row].t;
  out.total_s = out.points.back().t;
  out.target_speed_mm_s = speed;
  out.ramp_mm = std::min(stroke.run_up, stroke.run_out);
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
