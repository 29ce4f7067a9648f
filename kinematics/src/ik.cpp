// Stage `ik`: every pose of the tool path on one continuous branch inside the joint limits, with
// the spin about the tool axis chosen per pose when it is free (frames.spin: optimal).
//
// The search is a shortest path over layers (one per pose) of states (configuration, spin
// sample), solved layer by layer: only two layers of labels and one byte of back pointer per
// state are kept, so 1000 poses x 8 x 36 samples take a few megabytes and some tens of ms
// (bench/bench_kinematics.cpp). A label carries the joints unwrapped along its best path and,
// for joints with a range of a turn or more, the path's sweep: such a joint may start on any
// turn, and the path is feasible while some whole-turn shift puts the sweep inside the range.
// Keeping one label per state (the cheapest) makes this a label-setting heuristic, not an exact
// search over sweeps; it is exact when no wide joint's sweep comes near its range. On a closed
// loop a label does not keep paths from other start states, so when some configuration reaches
// the last pose but none of its ends closes the loop, the search runs once more from the start
// states of the ends found only (after select_ends); the spin samples' references are turned so
// that transport round the loop closes (make_grid).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "arm.hpp"
#include "branch.hpp"
#include "solepath/kinematics/stages.hpp"

namespace solepath::kinematics {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTurn = 2 * kPi;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A closing step that winds a joint by a whole turn costs this much more (rad^2) than any path's
// joint motion can, so with a free spin it is taken only when nothing else closes the loop.
constexpr double kWindingPenalty = 1e3;

// Passes of the 1-2-1 filter over the chosen tool x axes (free spin): about a Gaussian of
// sqrt(passes / 2) = 4 poses, enough to spread a one-sample (10 deg) change of spin over a dozen
// poses.
constexpr int kSmoothingPasses = 32;

// Back pointer of a dead state.
constexpr std::int8_t kDead = -128;

std::string number(double value, int precision = 6) {
  std::ostringstream out;
  out << std::setprecision(precision) << value;
  return out.str();
}

bool is_solution(const Joints& q) {
  return std::isfinite(q[0]);
}

// How far the nearest turn of q lies outside [lower, upper], rad (0 when some turn is inside).
double limit_violation(double q, double lower, double upper) {
  double best = kInfinity;
  for (int k = -3; k <= 3; ++k) {
    const double v = q + kTurn * k;
    best = std::min(best, v < lower ? lower - v : (v > upper ? v - upper : 0.0));
  }
  return best;
}

// Whole-turn shifts m with [low + 2 pi m, high + 2 pi m] inside [lower, upper].
struct TurnRange {
  double first = 0, last = -1;
  bool empty() const { return first > last; }
};
TurnRange turn_range(double lower, double upper, double low, double high) {
  constexpr double kSlack = 1e-12;  // a sweep that touches a limit to rounding still fits
  return {std::ceil((lower - low) / kTurn - kSlack), std::floor((upper - high) / kTurn + kSlack)};
}

// The shift of a feasible sweep that puts its middle nearest the middle of the range.
int centred_turn(double lower, double upper, double low, double high) {
  const TurnRange range = turn_range(lower, upper, low, high);
  const double ideal = std::round(((lower + upper) - (low + high)) / 2 / kTurn);
  return int(std::clamp(ideal, range.first, range.last));
}

std::string pose_list(const std::vector<int>& poses) {
  // "3, 7..9, 12" - runs of neighbouring poses as ranges, at most six entries.
  std::string text;
  int entries = 0;
  for (std::size_t a = 0; a < poses.size();) {
    std::size_t b = a;
    while (b + 1 < poses.size() && poses[b + 1] == poses[b] + 1) ++b;
    if (entries == 6) {
      text += ", ...";
      break;
    }
    text += (text.empty() ? "" : ", ") + std::to_string(poses[a]);
    if (b > a) text += ".." + std::to_string(poses[b]);
    ++entries;
    a = b + 1;
  }
  return text;
}

/// The poses of a search and their spin samples. With a free spin, sample k of pose i is the
/// reference frame R_ref[i] turned by 2 pi k / samples about its z axis; R_ref[0] is the first
/// input pose and each next reference is the previous one carried to the next tool axis by the
/// smallest rotation (parallel transport), so one sample keeps the spin nearly constant in space.
/// On a closed loop, transport round the loop does not come back to R_ref[0]: carried from the
/// last pose to the first, the x axis has turned about the first tool axis by the loop's
/// holonomy (the solid angle the tool axis sweeps; tens of degrees with a lead, whatever the
/// spacing). A path that keeps one sample would then need that whole turn in its closing step,
/// and a search that may only move to a neighbouring sample per pose (a 10 deg spin step at 36
/// samples, more than a 5 deg step bound allows) cannot spread it. So the holonomy is spread
/// evenly over the loop's steps instead: reference i is turned back by holonomy * i / n, and
/// every step, the closing one included, carries sample k to sample k.
struct SpinGrid {
  int samples = 1;
  std::vector<Eigen::Isometry3d> reference;
  std::vector<double> cos_k, sin_k;

  Eigen::Isometry3d pose(int i, int k) const {
    Eigen::Isometry3d T = reference[i];
    if (k == 0) return T;
    const Eigen::Vector3d x = reference[i].linear().col(0), y = reference[i].linear().col(1);
    T.linear().col(0) = cos_k[k] * x + sin_k[k] * y;
    T.linear().col(1) = -sin_k[k] * x + cos_k[k] * y;
    return T;
  }
};

/// The frame `from` carried to the tool axis `z` by the smallest rotation (parallel transport).
Eigen::Matrix3d transported(const Eigen::Matrix3d& from, const Eigen::Vector3d& z,
                            const Eigen::Vector3d& fallback_x) {
  const Eigen::Vector3d carried = Eigen::Quaterniond::FromTwoVectors(from.col(2), z) * from.col(0);
  Eigen::Vector3d x = carried - carried.dot(z) * z;
  if (x.norm() < 1e-9) x = fallback_x;  // cannot happen for unit axes
  x.normalize();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

SpinGrid make_grid(const std::vector<Eigen::Isometry3d>& T_base_tcp, int samples, bool closes) {
  SpinGrid grid;
  grid.samples = samples;
  grid.reference = T_base_tcp;
  for (int k = 0; k < samples; ++k) {
    grid.cos_k.push_back(std::cos(kTurn * k / samples));
    grid.sin_k.push_back(std::sin(kTurn * k / samples));
  }
  if (samples == 1) return grid;
  const std::size_t n = grid.reference.size();
  for (std::size_t i = 1; i < n; ++i) {
    grid.reference[i].linear() = transported(grid.reference[i - 1].linear(),
                                             T_base_tcp[i].linear().col(2),
                                             T_base_tcp[i].linear().col(0));
  }
  if (!closes || n < 2) return grid;
  // The holonomy: the turn about the first tool axis from R_ref[0]'s x to the last reference's
  // x carried there.
  const Eigen::Matrix3d& R0 = grid.reference[0].linear();
  const Eigen::Vector3d back =
      transported(grid.reference[n - 1].linear(), R0.col(2), R0.col(0)).col(0);
  const double holonomy = std::atan2(back.dot(R0.col(1)), back.dot(R0.col(0)));
  for (std::size_t i = 1; i < n; ++i) {
    // Turning a frame about its own z commutes with carrying it to the next axis, so turning
    // reference i by -holonomy * i / n takes exactly holonomy / n out of every step.
    const double a = -holonomy * double(i) / double(n);
    Eigen::Matrix3d R = grid.reference[i].linear();
    const Eigen::Vector3d x = std::cos(a) * R.col(0) + std::sin(a) * R.col(1);
    R.col(1) = R.col(2).cross(x);
    R.col(0) = x;
    grid.reference[i].linear() = R;
  }
  return grid;
}

/// A label of the search: the cheapest path found to a state.
struct Label {
  double cost = kInfinity;  // infinity: no path
  int origin = -1;          // state at pose 0 (8 * spin sample + configuration)
  Joints u{};               // joints unwrapped along the path (not-wide joints: inside the range)
  Joints low{}, high{};     // sweep of the wide joints
};

/// Joint step from `from` to candidate value `to`: plain for joints that are not wide (both are
/// inside the range, and a step across the gap would leave it), the shorter way round otherwise.
inline double joint_step(bool wide, double to, double from) {
  return wide ? detail::wrap_near(to - from) : to - from;
}

/// Closing step of a closed loop: from the last label back to the start state.
struct Closing {
  bool ok = false;
  double cost = 0;
  double step = 0;            // largest |dq|, rad
  std::array<int, 6> turns{};
  int step_joint = 0;
};

Closing close_loop(const Robot& robot, const std::array<bool, 6>& wide, const Label& last,
                   const Joints& start, double max_step, bool allow_winding) {
  Closing c;
  bool wound = false;
  for (int j = 0; j < 6; ++j) {
    double d = start[j] - last.u[j];  // back to where the path started: no winding
    if (wide[j] && std::abs(d) > max_step && allow_winding) {
      const double wrapped = detail::wrap_near(d);
      const int turns = int(std::lround((last.u[j] + wrapped - start[j]) / kTurn));
      // The loop ends a whole turn away: the closing row (start + turns) must fit the range too.
      const double end = start[j] + kTurn * turns;
      if (turn_range(robot.lower[j], robot.upper[j], std::min(last.low[j], end),
                     std::max(last.high[j], end))
              .empty()) {
        c.step = std::max(c.step, std::abs(d));
        c.step_joint = j;
        return c;
      }
      d = wrapped;
      c.turns[j] = turns;
      wound = wound || turns != 0;
    }
    if (std::abs(d) > c.step) {
      c.step = std::abs(d);
      c.step_joint = j;
    }
    c.cost += d * d;
  }
  c.ok = c.step <= max_step;
  if (wound) c.cost += kWindingPenalty;
  return c;
}

/// Why poses that no state serves fail, for the error message.
std::string pose_failure(const Robot& robot, const SpinGrid& grid, int i,
                         const Eigen::Isometry3d& T_tcp_flange, double margin) {
  bool any_valid = false, any_in_limits = false;
  double least_violation = kInfinity, violation_value = 0;
  int violation_solution = -1, violation_joint = -1;
  double best_wrist = -1;
  for (int k = 0; k < grid.samples; ++k) {
    const auto solutions = inverse_kinematics(robot, grid.pose(i, k) * T_tcp_flange);
    for (int s = 0; s < 8; ++s) {
      const detail::Candidate c = detail::judge(robot, solutions[s], margin);
      if (!c.valid) continue;
      any_valid = true;
      if (c.in_limits) {
        any_in_limits = true;
        best_wrist = std::max(best_wrist, detail::wrist_clearance(robot, c.value));
        continue;
      }
      // The closest solution is the one whose worst joint is least outside its range.
      double worst = 0;
      int worst_joint = -1;
      for (int j = 0; j < 6; ++j) {
        const double v = limit_violation(solutions[s][j], robot.lower[j], robot.upper[j]);
        if (v > worst) {
          worst = v;
          worst_joint = j;
        }
      }
      if (worst_joint >= 0 && worst < least_violation) {
        least_violation = worst;
        violation_solution = s;
        violation_joint = worst_joint;
        violation_value = solutions[s][worst_joint];
      }
    }
  }
  if (!any_valid) return "out of reach (no inverse kinematics solution)";
  if (!any_in_limits) {
    const int j = violation_joint;
    return "joint limits (closest: " + configuration_name(violation_solution) + " with joint " +
           std::to_string(j + 1) + " at " + number(violation_value * kRadToDeg) + " deg, range " +
           number(robot.lower[j] * kRadToDeg) + ".." + number(robot.upper[j] * kRadToDeg) +
           " deg)";
  }
  return "wrist singularity (the best solution inside the limits has its wrist " +
         number(best_wrist * kRadToDeg) + " deg from it, wrist_margin_deg = " +
         number(margin * kRadToDeg) + ")";
}

/// The search's result for one configuration.
struct Branch {
  bool ok = false;
  double cost = kInfinity;
  int end_state = -1;
  Closing closing;
};

/// A reconstructed path of one configuration.
struct Route {
  std::vector<Joints> q;
  std::vector<int> spin_sample;
  std::vector<int> config;  // configuration per pose (changes only across the wrist singularity)
  std::array<int, 6> turns{};
  double min_clearance = 0;
  double max_step = 0;
};

double route_max_step(const std::vector<Joints>& q, const std::array<int, 6>& turns, bool closes) {
  double worst = 0;
  for (std::size_t i = 1; i < q.size(); ++i) {
    for (int j = 0; j < 6; ++j) worst = std::max(worst, std::abs(q[i][j] - q[i - 1][j]));
  }
  if (closes) {
    for (int j = 0; j < 6; ++j) {
      worst = std::max(worst, std::abs(q.front()[j] + kTurn * turns[j] - q.back()[j]));
    }
  }
  return worst;
}

/// Re-solves the poses with smoothed tool x axes on the route's configurations, following its
/// joints (same turns); empty when any constraint breaks.
std::vector<Joints> smoothed_route(const Robot& robot, const std::vector<Eigen::Isometry3d>& poses,
                                   const Eigen::Isometry3d& T_tcp_flange, const Route& route,
                                   const std::array<bool, 6>& wide, double max_step,
                                   double margin, bool closes) {
  const int n = int(poses.size());
  std::vector<Joints> q(n);
  for (int i = 0; i < n; ++i) {
    const auto solutions = inverse_kinematics(robot, poses[i] * T_tcp_flange);
    const detail::Candidate c = detail::judge(robot, solutions[route.config[i]], margin);
    if (!c.ok) return {};
    const Joints& reference = i == 0 ? route.q[0] : q[i - 1];
    for (int j = 0; j < 6; ++j) {
      q[i][j] = wide[j] ? reference[j] + detail::wrap_near(c.value[j] - reference[j]) : c.value[j];
      if (q[i][j] < robot.lower[j] || q[i][j] > robot.upper[j]) return {};
      if (i > 0 && std::abs(q[i][j] - q[i - 1][j]) > max_step) return {};
    }
  }
  if (closes) {
    for (int j = 0; j < 6; ++j) {
      if (std::abs(q[0][j] + kTurn * route.turns[j] - q[n - 1][j]) > max_step) return {};
    }
  }
  return q;
}

}  // namespace

void IkOptions::validate() const { options::check_fields(*this); }

namespace detail {

bool nearest_turn(double q, double reference, double lower, double upper, double& out) noexcept {
  const double turn = 2 * kPi;
  const double k_low = std::ceil((lower - q) / turn);
  const double k_high = std::floor((upper - q) / turn);
  if (!(k_low <= k_high)) return false;
  // Distance to the reference grows with |k - k*|, so the nearest allowed k is k* clamped.
  const double k = std::clamp(std::round((reference - q) / turn), k_low, k_high);
  out = q + turn * k;
  return true;
}

double wrist_clearance(const Robot& robot, const Joints& q) noexcept {
  const double q5 = std::abs(wrap_angle(q[4] * robot.signs[4] - robot.offsets[4]));
  return std::min(q5, kPi - q5);
}

bool wide_joint(const Robot& robot, int j) noexcept {
  return robot.upper[j] - robot.lower[j] >= kTurn;
}

double clearance(const Robot& robot, const Joints& q, bool wide_joints_too) noexcept {
  const SingularityDistance singular = singularity_distance(robot, q);
  double worst = std::min(singular.wrist, singular.elbow) / (kPi / 2);
  for (int j = 0; j < 6; ++j) {
    if (!wide_joints_too && wide_joint(robot, j)) continue;
    const double range = robot.upper[j] - robot.lower[j];
    worst = std::min(worst, 2 * std::min(q[j] - robot.lower[j], robot.upper[j] - q[j]) / range);
  }
  return std::max(worst, 0.0);
}

Candidate judge(const Robot& robot, const Joints& solution, double wrist_margin_rad) noexcept {
  Candidate c;
  c.valid = is_solution(solution);
  if (!c.valid) return c;
  c.value = solution;
  c.in_limits = true;
  for (int j = 0; j < 6; ++j) {
    if (wide_joint(robot, j)) continue;
    const double middle = (robot.lower[j] + robot.upper[j]) / 2;
    if (!nearest_turn(solution[j], middle, robot.lower[j], robot.upper[j], c.value[j])) {
      c.in_limits = false;
      return c;
    }
  }
  c.ok = wrist_clearance(robot, c.value) >= wrist_margin_rad;
  c.clearance = clearance(robot, c.value, false);
  return c;
}

Step continue_branch(const Robot& robot, const std::array<Joints, 8>& solutions,
                     const Joints& previous, double max_step_rad) {
  Step best;
  best.step = kInfinity;
  int best_joint = 0;
  bool any_solution = false;
  // For the message when every solution breaks a limit: the one that breaks it least.
  double least_violation = kInfinity;
  int violation_solution = -1, violation_joint = -1;

  for (int i = 0; i < 8; ++i) {
    const Joints& s = solutions[i];
    if (!is_solution(s)) continue;
    any_solution = true;
    Joints candidate{};
    double worst_violation = 0;
    int worst_joint = -1;
    for (int j = 0; j < 6; ++j) {
      if (!nearest_turn(s[j], previous[j], robot.lower[j], robot.upper[j], candidate[j])) {
        const double v = limit_violation(s[j], robot.lower[j], robot.upper[j]);
        if (v > worst_violation) {
          worst_violation = v;
          worst_joint = j;
        }
      }
    }
    if (worst_joint >= 0) {
      if (worst_violation < least_violation) {
        least_violation = worst_violation;
        violation_solution = i;
        violation_joint = worst_joint;
      }
      continue;
    }
    double step = 0;
    int step_joint = 0;
    for (int j = 0; j < 6; ++j) {
      const double d = std::abs(candidate[j] - previous[j]);
      if (d > step) {
        step = d;
        step_joint = j;
      }
    }
    if (step < best.step) {
      best.q = candidate;
      best.index = i;
      best.step = step;
      best_joint = step_joint;
    }
  }

  if (!any_solution) {
    best.why =
        "unreachable: no inverse kinematics solution (the wrist centre is out of the arm's reach)";
    return best;
  }
  if (best.index < 0) {
    const int j = violation_joint;
    best.why = "joint limits: every solution has a joint outside its range (closest: " +
               configuration_name(violation_solution) + " with joint " + std::to_string(j + 1) +
               " at " + number(wrap_angle(solutions[violation_solution][j]) * kRadToDeg) +
               " deg, range " + number(robot.lower[j] * kRadToDeg) + ".." +
               number(robot.upper[j] * kRadToDeg) + " deg)";
    return best;
  }
  if (best.step > max_step_rad) {
    best.why = "step: the nearest solution inside the limits (" + configuration_name(best.index) +
               ") moves joint " + std::to_string(best_joint + 1) + " by " +
               number(best.step * kRadToDeg) +
               " deg, more than max_step_deg = " + number(max_step_rad * kRadToDeg);
    return best;
  }
  best.ok = true;
  return best;
}

}  // namespace detail

JointPath solve_ik(const std::vector<Eigen::Isometry3d>& T_part_tcp, const Robot& robot,
                   const Cell& cell, const IkOptions& options, Spin spin) {
  options.validate();
  robot.validate();
  const int n = int(T_part_tcp.size());
  if (n == 0) throw std::runtime_error("no poses to solve");
  const bool free_spin = spin == Spin::free;
  const int N = free_spin ? options.spin_samples : 1;
  const double max_step = options.max_step_deg / kRadToDeg;
  const double margin = options.wrist_margin_deg / kRadToDeg;
  const bool closes = options.closed && n > 1;
  const bool cross_wrist = options.wrist_margin_deg == 0;
  const Eigen::Isometry3d T_tcp_flange = cell.T_flange_tcp.inverse();

  std::vector<Eigen::Isometry3d> T_base_tcp(n);
  for (int i = 0; i < n; ++i) T_base_tcp[i] = cell.T_base_part * T_part_tcp[i];
  const SpinGrid grid = make_grid(T_base_tcp, N, closes);
  std::array<bool, 6> wide{};
  for (int j = 0; j < 6; ++j) wide[j] = detail::wide_joint(robot, j);

  // ---- the search, layer by layer ------------------------------------------------------------
  const int states = N * 8;  // state = 8 * spin sample + configuration
  std::vector<detail::Candidate> first(states), previous(states), current(states);
  std::vector<Label> labels(states), next_labels(states);
  std::vector<std::int8_t> back(std::size_t(n) * states, kDead);
  std::vector<int> failing;  // poses no state serves
  // Per configuration: the last pose it reached, and why it got no further.
  std::array<int, 8> last_alive;
  last_alive.fill(-1);
  std::array<double, 8> died_step;      // smallest largest-joint step that was needed there
  std::array<int, 8> died_step_joint{};
  std::array<int, 8> died_range_joint;  // a wide joint whose sweep would leave its range

  // One pass of the search. `allowed_start` (one flag per state), when given, keeps only those
  // states alive at pose 0: the second pass of a closed loop (below).
  const auto search = [&](const std::vector<char>* allowed_start) {
    std::fill(labels.begin(), labels.end(), Label{});
    std::fill(back.begin(), back.end(), kDead);
    last_alive.fill(-1);
    died_step.fill(kInfinity);
    died_step_joint.fill(0);
    died_range_joint.fill(-1);
    for (int i = 0; i < n; ++i) {
      bool any_ok = false;
      for (int k = 0; k < N; ++k) {
        const auto solutions = inverse_kinematics(robot, grid.pose(i, k) * T_tcp_flange);
        for (int s = 0; s < 8; ++s) {
          current[8 * k + s] = detail::judge(robot, solutions[s], margin);
          any_ok = any_ok || current[8 * k + s].ok;
        }
      }
      if (!any_ok) failing.push_back(i);
      if (!failing.empty()) continue;  // the search cannot succeed; only collect the failing poses

      if (i == 0) {
        for (int st = 0; st < states; ++st) {
          const detail::Candidate& c = current[st];
          if (!c.ok || (allowed_start && !(*allowed_start)[st])) continue;
          Label& l = labels[st];
          l.cost = options.clearance_weight * (1 - c.clearance) * (1 - c.clearance);
          l.origin = st;
          l.u = l.low = l.high = c.value;
          back[st] = 0;
          last_alive[st % 8] = 0;
        }
        first = current;
      } else {
        std::array<bool, 8> alive{};
        std::array<double, 8> needed;
        needed.fill(kInfinity);
        std::array<int, 8> needed_joint{};
        std::array<int, 8> range_joint;
        range_joint.fill(-1);
        for (int k = 0; k < N; ++k) {
          // Predecessors: the same spin sample and its neighbours (once each for small N).
          const int from[3] = {k, (k + N - 1) % N, (k + 1) % N};
          const int count = N == 1 ? 1 : (N == 2 ? 2 : 3);
          // Without a wrist margin a branch may pass the wrist singularity itself, where the
          // no-flip and flip solutions meet: the wrist partner (s ^ 1) is then a predecessor too.
          const int partners = cross_wrist ? 2 : 1;
          for (int s = 0; s < 8; ++s) {
            const int st = 8 * k + s;
            Label& best = next_labels[st];
            best.cost = kInfinity;
            const detail::Candidate& c = current[st];
            if (!c.ok) continue;
            const double state_cost =
                options.clearance_weight * (1 - c.clearance) * (1 - c.clearance);
            for (int e = 0; e < count * partners; ++e) {
              const int p = e % count, w = e / count;
              const int pst = 8 * from[p] + (s ^ w);
              const Label& l = labels[pst];
              if (l.cost == kInfinity) continue;
              const Joints& v0 = previous[pst].value;
              double cost = l.cost + state_cost, worst = 0;
              int worst_joint = 0;
              Joints d;
              for (int j = 0; j < 6; ++j) {
                d[j] = joint_step(wide[j], c.value[j], v0[j]);
                cost += d[j] * d[j];
                if (std::abs(d[j]) > worst) {
                  worst = std::abs(d[j]);
                  worst_joint = j;
                }
              }
              if (worst > max_step) {
                if (worst < needed[s]) {
                  needed[s] = worst;
                  needed_joint[s] = worst_joint;
                }
                continue;
              }
              if (!(cost < best.cost)) continue;
              Label candidate;
              bool fits = true;
              for (int j = 0; j < 6 && fits; ++j) {
                candidate.u[j] = l.u[j] + d[j];
                candidate.low[j] = std::min(l.low[j], candidate.u[j]);
                candidate.high[j] = std::max(l.high[j], candidate.u[j]);
                if (wide[j] && turn_range(robot.lower[j], robot.upper[j], candidate.low[j],
                                          candidate.high[j])
                                   .empty()) {
                  fits = false;
                  range_joint[s] = j;
                }
              }
              if (!fits) continue;
              candidate.cost = cost;
              candidate.origin = l.origin;
              best = candidate;
              const int dk = from[p] == k ? 0 : (from[p] == (k + 1) % N ? 1 : -1);
              back[std::size_t(i) * states + st] = std::int8_t(dk + 1 + 3 * w);
              alive[s] = true;
            }
          }
        }
        for (int s = 0; s < 8; ++s) {
          if (alive[s]) {
            last_alive[s] = i;
          } else if (last_alive[s] == i - 1) {
            died_step[s] = needed[s];
            died_step_joint[s] = needed_joint[s];
            died_range_joint[s] = range_joint[s];
          }
        }
        std::swap(labels, next_labels);
      }
      std::swap(previous, current);
    }
  };
  search(nullptr);

  if (!failing.empty()) {
    // Group the failing poses by kind of reason; the details are those of the group's first pose.
    struct Group {
      std::string kind, detail;
      std::vector<int> poses;
    };
    std::vector<Group> groups;
    for (int i : failing) {
      const std::string why = pose_failure(robot, grid, i, T_tcp_flange, margin);
      const std::string kind = why.substr(0, why.find(" ("));
      auto it = std::find_if(groups.begin(), groups.end(),
                             [&](const Group& g) { return g.kind == kind; });
      if (it == groups.end()) groups.push_back({kind, why, {i}});
      else it->poses.push_back(i);
    }
    std::string message;
    if (failing.size() == 1) {
      message = "pose " + std::to_string(failing[0]) + " (of " + std::to_string(n) +
                ") cannot be reached: " + groups[0].detail;
    } else {
      message = std::to_string(failing.size()) + " of " + std::to_string(n) +
                " poses cannot be reached:";
      for (std::size_t g = 0; g < groups.size(); ++g) {
        const Group& group = groups[g];
        message += (g ? "; " : " ") + std::string(group.poses.size() > 1 ? "poses " : "pose ") +
                   pose_list(group.poses) + ": " + group.kind;
        if (group.detail.size() > group.kind.size()) {
          message += " (pose " + std::to_string(group.poses[0]) + ": " +
                     group.detail.substr(group.kind.size() + 2);
        }
      }
    }
    throw std::runtime_error(message);
  }

  // ---- the end of each configuration, and the closing step -------------------------------------
  std::array<Branch, 8> branches;
  double closing_needed = kInfinity;
  int closing_joint = 0;
  // Per configuration, the cheapest end that does not close the loop (-1: none, or one closes).
  std::array<int, 8> open_end;
  const auto select_ends = [&] {
    branches = {};
    open_end.fill(-1);
    for (int s = 0; s < 8; ++s) {
      for (int k = 0; k < N; ++k) {
        const int st = 8 * k + s;
        const Label& l = labels[st];
        if (l.cost == kInfinity) continue;
        Closing closing;
        closing.ok = true;
        if (closes) {
          const Joints& start = first[l.origin].value;
          closing = close_loop(robot, wide, l, start, max_step, true);
          if (!closing.ok) {
            if (closing.step < closing_needed) {
              closing_needed = closing.step;
              closing_joint = closing.step_joint;
            }
            if (open_end[s] < 0 || l.cost < labels[open_end[s]].cost) open_end[s] = st;
            continue;
          }
        }
        const double total = l.cost + closing.cost;
        if (total < branches[s].cost) branches[s] = {true, total, st, closing};
      }
      if (branches[s].ok) open_end[s] = -1;
    }
  };
  select_ends();
  // A label keeps only the cheapest path to its state, whatever state it started from, so on a
  // closed loop with a free spin the cheapest paths may all have drifted in spin away from where
  // they started (the paper case with a 25 deg lead: 90 deg over the loop), and the paths that
  // close were dropped on the way. Then the search runs once more with pose 0 restricted to the
  // start states of the ends found (per configuration: its closing end, else its cheapest one):
  // every end then starts there, and the end at the start's own spin closes whenever some path
  // from that start can. Only such loops pay for the second pass.
  if (closes && N > 1 &&
      std::any_of(open_end.begin(), open_end.end(), [](int st) { return st >= 0; })) {
    std::vector<char> allowed(states, 0);
    for (int s = 0; s < 8; ++s) {
      if (branches[s].ok) allowed[labels[branches[s].end_state].origin] = 1;
      else if (open_end[s] >= 0) allowed[labels[open_end[s]].origin] = 1;
    }
    search(&allowed);
    select_ends();
  }

  // ---- paths of the configurations that served every pose ---------------------------------------
  int chosen = -1, chosen_start = -1;  // end configuration of the best route, and its start
  Route best_route;
  for (int s = 0; s < 8; ++s) {
    if (!branches[s].ok) continue;
    Route route;
    route.spin_sample.assign(n, 0);
    route.config.assign(n, s);
    int k = branches[s].end_state / 8, config = s;
    for (int i = n - 1; i >= 0; --i) {
      route.spin_sample[i] = k;
      route.config[i] = config;
      const int code = back[std::size_t(i) * states + 8 * k + config];
      k = (k + code % 3 - 1 + N) % N;
      config ^= code / 3;
    }
    std::vector<Joints> u(n);
    for (int i = 0; i < n; ++i) {
      const auto solutions =
          inverse_kinematics(robot, grid.pose(i, route.spin_sample[i]) * T_tcp_flange);
      const Joints v = detail::judge(robot, solutions[route.config[i]], margin).value;
      if (i == 0) {
        u[0] = v;
      } else {
        for (int j = 0; j < 6; ++j) u[i][j] = u[i - 1][j] + joint_step(wide[j], v[j], u[i - 1][j]);
      }
    }
    route.turns = branches[s].closing.turns;
    Joints shift{};
    for (int j = 0; j < 6; ++j) {
      if (!wide[j]) continue;
      double low = kInfinity, high = -kInfinity;
      for (const Joints& q : u) {
        low = std::min(low, q[j]);
        high = std::max(high, q[j]);
      }
      const double end = u[0][j] + kTurn * route.turns[j];
      low = std::min(low, end);
      high = std::max(high, end);
      shift[j] = kTurn * centred_turn(robot.lower[j], robot.upper[j], low, high);
    }
    route.q = u;
    route.min_clearance = kInfinity;
    for (Joints& q : route.q) {
      for (int j = 0; j < 6; ++j) q[j] += shift[j];
      route.min_clearance = std::min(route.min_clearance, detail::clearance(robot, q));
    }
    route.max_step = route_max_step(route.q, route.turns, closes);
    constexpr double kTie = 1e-12;
    if (chosen < 0 || route.min_clearance > best_route.min_clearance + kTie ||
        (route.min_clearance > best_route.min_clearance - kTie &&
         branches[s].cost < branches[chosen].cost)) {
      chosen = s;
      best_route = std::move(route);
      chosen_start = best_route.config[0];
    }
  }

  if (chosen < 0) {
    int furthest = -1, furthest_config = 0;
    for (int s = 0; s < 8; ++s) {
      if (last_alive[s] > furthest) {
        furthest = last_alive[s];
        furthest_config = s;
      }
    }
    if (furthest == n - 1) {
      throw std::runtime_error(
          "closing the loop from pose " + std::to_string(n - 1) +
          " back to pose 0 fails on every continuous branch: the smallest closing step moves "
          "joint " +
          std::to_string(closing_joint + 1) + " by " + number(closing_needed * kRadToDeg) +
          " deg (max_step_deg = " + number(options.max_step_deg) + ") or leaves its range");
    }
    ++furthest;  // the first pose not reached
    const int s = furthest_config;
    std::string why;
    if (died_range_joint[s] >= 0 && !(died_step[s] < kInfinity)) {
      why = "joint limits: joint " + std::to_string(died_range_joint[s] + 1) +
            " would have to sweep beyond its range to get there";
    } else if (died_step[s] < kInfinity) {
      why = "step: every continuation inside the limits moves joint " +
            std::to_string(died_step_joint[s] + 1) + " by " + number(died_step[s] * kRadToDeg) +
            " deg or more, more than max_step_deg = " + number(options.max_step_deg);
    } else {
      why = "no solution of this configuration inside the limits and the wrist margin";
    }
    throw std::runtime_error("pose " + std::to_string(furthest) + " (of " + std::to_string(n) +
                             ") is not reached on any continuous branch: " + why +
                             " (the branch that got furthest is " + configuration_name(s) + ")");
  }

  // ---- the chosen path, smoothed when the spin is free ----------------------------------------
  std::vector<Eigen::Isometry3d> poses(n);
  for (int i = 0; i < n; ++i) poses[i] = grid.pose(i, best_route.spin_sample[i]);
  if (free_spin && options.smooth_spin && n > 2) {
    std::vector<Eigen::Vector3d> x(n), smoothed(n);
    for (int i = 0; i < n; ++i) x[i] = poses[i].linear().col(0);
    for (int pass = 0; pass < kSmoothingPasses; ++pass) {
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d& before = closes ? x[(i + n - 1) % n] : x[std::max(i - 1, 0)];
        const Eigen::Vector3d& after = closes ? x[(i + 1) % n] : x[std::min(i + 1, n - 1)];
        const Eigen::Vector3d z = poses[i].linear().col(2);
        Eigen::Vector3d v = before + 2 * x[i] + after;
        v -= v.dot(z) * z;
        smoothed[i] = v.norm() > 1e-9 ? v.normalized() : x[i];
      }
      std::swap(x, smoothed);
    }
    std::vector<Eigen::Isometry3d> smooth_poses = poses;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d z = poses[i].linear().col(2);
      smooth_poses[i].linear().col(0) = x[i];
      smooth_poses[i].linear().col(1) = z.cross(x[i]);
    }
    std::vector<Joints> q = smoothed_route(robot, smooth_poses, T_tcp_flange, best_route,
                                           wide, max_step, margin, closes);
    if (!q.empty()) {
      const double step = route_max_step(q, best_route.turns, closes);
      if (step <= best_route.max_step + 1e-12) {
        poses = std::move(smooth_poses);
        best_route.q = std::move(q);
        best_route.max_step = step;
        best_route.min_clearance = kInfinity;
        for (const Joints& qi : best_route.q) {
          best_route.min_clearance =
              std::min(best_route.min_clearance, detail::clearance(robot, qi));
        }
      }
    }
  }

  JointPath path;
  path.q = std::move(best_route.q);
  path.T_base_tcp = std::move(poses);
  path.branch = chosen_start;
  path.branch_name = configuration_name(chosen_start);
  path.reachable = n;
  path.unreachable = 0;
  path.max_joint_step_deg = best_route.max_step * kRadToDeg;
  path.min_clearance = best_route.min_clearance;
  path.closing_turns = best_route.turns;
  path.min_wrist_angle_deg = kInfinity;
  path.spin.resize(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Matrix3d& R_in = T_base_tcp[i].linear();
    const Eigen::Vector3d x = path.T_base_tcp[i].linear().col(0);
    path.spin[i] = std::atan2(x.dot(R_in.col(1)), x.dot(R_in.col(0)));
    const Eigen::Isometry3d T_fk = forward_kinematics(robot, path.q[i]) * cell.T_flange_tcp;
    path.max_fk_error_mm = std::max(path.max_fk_error_mm,
                                    (T_fk.translation() - path.T_base_tcp[i].translation()).norm());
    const double q5 = std::abs(wrap_angle(path.q[i][4] * robot.signs[4] - robot.offsets[4]));
    path.min_wrist_angle_deg = std::min(path.min_wrist_angle_deg, q5 * kRadToDeg);
  }
  return path;
}

}  // namespace solepath::kinematics
