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
// states of the ends found only (Ends::start_states); the spin samples' references are turned so
// that transport round the loop closes (make_grid).
//
// BranchSearch runs it in four parts: the layered search (LayeredSearch), the end of each
// configuration with its closing step (Ends), the routes rebuilt from the back pointers and the
// best one smoothed (Route), and, when no route serves every pose, the explanation (IkFailure).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <set>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "arm.hpp"
#include "branch.hpp"
#include "number.hpp"
#include "solepath/kinematics/stages.hpp"
#include "spin_grid.hpp"

namespace solepath::kinematics {

namespace {

using detail::number;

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
constexpr std::int16_t kDead = -1;

// The search lets a joint move this many times max_step_deg between input poses (at most half
// a turn); larger steps of the route are then checked at intermediate poses (solve_ik). Six:
// the tool axis may turn 60 deg between two rim points 4 mm apart (a tread's lug wall) with the
// default 10 deg, and the step's cost keeps such moves to where the part asks for them.
constexpr double kSearchStepFactor = 6;
// Halving a step of continuous motion about halves the joints' largest change; a jump (a branch
// change) keeps it. A halving that leaves more than this fraction is taken for a jump.
constexpr double kShrinkRatio = 0.75;
// At most this many intermediate poses per step, and this many searches again without the
// transitions the intermediate poses refused.
constexpr int kMaxSubdivision = 256;
constexpr int kMaxResearches = 24;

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

/// What one call of solve_ik searches: the options turned into the search's units, the poses in
/// the base frame with their spin samples, and which joints are wide. Fixed once built
/// (make_problem).
struct Problem {
  const Robot& robot;
  const Cell& cell;
  const IkOptions& options;
  int n = 0;                 // poses
  bool free_spin = false;
  int samples = 1;           // spin samples per pose (1 when the spin is fixed)
  int choices = 1;           // axis choices per pose (the most any pose has)
  // Per pose: state = 8 * (samples * axis choice + spin sample) + configuration.
  int states = 8;
  double max_step = 0;       // rad, between checked poses
  double search_step = 0;    // rad, between input poses in the search
  double margin = 0;         // wrist margin, rad
  bool closes = false;       // a closed loop of two or more poses
  bool cross_wrist = false;  // no wrist margin: a branch may pass the wrist singularity
  Eigen::Isometry3d T_tcp_flange = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Isometry3d> T_base_tcp{};
  detail::SpinGrid grid{};
  std::array<bool, 6> wide{};  // joints with a turn or more of range (detail::wide_joint)
  // Per pose and axis choice (index i * choices + c): the lean as a rotation in the base frame,
  // its angle, and whether the choice exists (poses with fewer choices are padded).
  std::vector<Eigen::Matrix3d> lean;
  std::vector<double> lean_rad;
  std::vector<char> has_choice;
  bool any_choice_list = false;  // axis choices were given (else only the poses themselves)
  // Per step into pose i (the closing step into pose 0): the weight of each joint's squared
  // step, 1 + rate_weight * (speed / (chord * max_speed))^2.
  std::vector<Joints> step_weight;
  // Transitions refused at intermediate poses: (pose, state before, state) of the step into
  // pose (pose 0: the closing step), and the search skips them.
  std::set<std::tuple<int, int, int>> refused;

  static int state(int samples, int c, int k, int s) { return 8 * (samples * c + k) + s; }
  int choice_of(int st) const { return st / 8 / samples; }
  int spin_of(int st) const { return st / 8 % samples; }

  /// Pose i turned to spin sample k and axis choice c, base frame.
  Eigen::Isometry3d pose(int i, int c, int k) const {
    Eigen::Isometry3d T = grid.pose(i, k);
    T.linear() = lean[std::size_t(i) * choices + c] * T.linear();
    return T;
  }
  /// The IK solutions of that pose.
  std::array<Joints, 8> solutions(int i, int c, int k) const {
    return inverse_kinematics(robot, pose(i, c, k) * T_tcp_flange);
  }
  bool choice_exists(int i, int c) const { return has_choice[std::size_t(i) * choices + c]; }
  /// The clearance and lean terms of a state's cost.
  double state_cost(const detail::Candidate& cand, int i, int c) const {
    const double l = lean_rad[std::size_t(i) * choices + c];
    return options.clearance_weight * (1 - cand.clearance) * (1 - cand.clearance) +
           options.lean_weight * l * l;
  }
};

/// The process speed the joint rates are judged at: the speed asked for, or with a sample time
/// the loop's length over the poses' intervals (0: unknown, no rate term).
double judged_speed(const IkOptions& options, const std::vector<Eigen::Isometry3d>& T, bool closes) {
  if (options.speed_mm_s > 0) return options.speed_mm_s;
  if (!(options.sample_time_s > 0) || T.size() < 2) return 0;
  double length = 0;
  for (std::size_t i = 1; i < T.size(); ++i) {
    length += (T[i].translation() - T[i - 1].translation()).norm();
  }
  if (closes) length += (T.front().translation() - T.back().translation()).norm();
  return length / (double(closes ? T.size() : T.size() - 1) * options.sample_time_s);
}

/// Per step into pose i (the closing step into pose 0): the weight of each joint's squared step in
/// the search's cost, 1 + rate_weight * (speed / (chord * max_speed))^2.
std::vector<Joints> step_weights(const std::vector<Eigen::Isometry3d>& T, const Robot& robot,
                                 const IkOptions& options, bool closes) {
  const int n = int(T.size());
  const double speed = judged_speed(options, T, closes);
  std::vector<Joints> weight(n, Joints{1, 1, 1, 1, 1, 1});
  for (int i = 0; i < n && speed > 0 && options.rate_weight > 0; ++i) {
    const int before = (i + n - 1) % n;
    const double chord = (T[i].translation() - T[before].translation()).norm();
    if (!(chord > 0)) continue;
    for (int j = 0; j < 6; ++j) {
      if (!(robot.max_speed[j] > 0)) continue;
      const double per_rad = speed / (chord * robot.max_speed[j]);  // rate ratio per rad of step
      weight[i][j] = 1 + options.rate_weight * per_rad * per_rad;
    }
  }
  return weight;
}

Problem make_problem(const std::vector<Eigen::Isometry3d>& T_part_tcp, const Robot& robot,
                     const Cell& cell, const IkOptions& options, Spin spin,
                     const std::vector<std::vector<AxisChoice>>& axes) {
  Problem p{.robot = robot, .cell = cell, .options = options};
  p.n = int(T_part_tcp.size());
  p.free_spin = spin == Spin::free;
  p.samples = p.free_spin ? options.spin_samples : 1;
  p.any_choice_list = !axes.empty();
  if (p.any_choice_list && int(axes.size()) != p.n) {
    throw std::invalid_argument("axis choices for " + std::to_string(axes.size()) + " of " +
                                std::to_string(p.n) + " poses");
  }
  p.choices = 1;
  for (const auto& list : axes) p.choices = std::max(p.choices, int(list.size()));
  p.states = p.samples * p.choices * 8;
  p.max_step = options.max_step_deg / kRadToDeg;
  p.search_step = std::min(kPi, kSearchStepFactor * p.max_step);
  const Eigen::Matrix3d R_base_part = cell.T_base_part.linear();
  p.lean.assign(std::size_t(p.n) * p.choices, Eigen::Matrix3d::Identity());
  p.lean_rad.assign(p.lean.size(), 0.0);
  p.has_choice.assign(p.lean.size(), p.any_choice_list ? 0 : 1);
  for (int i = 0; p.any_choice_list && i < p.n; ++i) {
    for (std::size_t c = 0; c < axes[i].size(); ++c) {
      const std::size_t at = std::size_t(i) * p.choices + c;
      // A lean about the TCP in the part frame, as seen from the base.
      p.lean[at] = R_base_part * axes[i][c].lean * R_base_part.transpose();
      p.lean_rad[at] = axes[i][c].lean_rad;
      p.has_choice[at] = 1;
    }
  }
  p.margin = options.wrist_margin_deg / kRadToDeg;
  p.closes = options.closed && p.n > 1;
  p.cross_wrist = options.wrist_margin_deg == 0;
  p.T_tcp_flange = cell.T_flange_tcp.inverse();
  p.T_base_tcp.resize(p.n);
  for (int i = 0; i < p.n; ++i) p.T_base_tcp[i] = cell.T_base_part * T_part_tcp[i];
  p.grid = detail::make_grid(p.T_base_tcp, p.samples, p.closes);
  for (int j = 0; j < 6; ++j) p.wide[j] = detail::wide_joint(robot, j);
  p.step_weight = step_weights(p.T_base_tcp, robot, options, p.closes);
  return p;
}

// ---- the search, layer by layer ---------------------------------------------------------------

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

/// The shortest-path search over the layers of states. After run(): the labels of the last pose,
/// the back pointers of every pose, and per configuration how far it got and why not further;
/// or, when some pose has no usable state at all, those poses (and nothing else is valid).
class LayeredSearch {
 public:
  explicit LayeredSearch(const Problem& problem);

  /// One pass of the search. `allowed_start` (one flag per state), when given, keeps only those
  /// states alive at pose 0: the second pass of a closed loop (BranchSearch::solve).
  void run(const std::vector<char>* allowed_start);

  const std::vector<int>& failing() const { return failing_; }
  const std::vector<Label>& last_labels() const { return labels_; }
  const detail::Candidate& start_candidate(int state) const { return first_[state]; }
  /// Back pointer of `state` at pose i: (spin sample step + 1) + 3 * (wrist partner taken) +
  /// 6 * (axis choice before), or kDead.
  std::int16_t back(int i, int state) const {
    return back_[std::size_t(i) * problem_.states + state];
  }
  /// The last pose configuration s reached (-1: none).
  int last_alive(int s) const { return last_alive_[s]; }
  double died_step(int s) const { return died_step_[s]; }
  int died_step_joint(int s) const { return died_step_joint_[s]; }
  int died_range_joint(int s) const { return died_range_joint_[s]; }

 private:
  // Judges every state of pose i into current_; false when none is usable.
  bool judge_layer(int i);
  void start(const std::vector<char>* allowed_start);
  void advance(int i);

  const Problem& problem_;
  std::vector<detail::Candidate> first_, previous_, current_;
  std::vector<Label> labels_, next_labels_;
  std::vector<std::int16_t> back_;
  std::vector<int> failing_;  // poses no state serves
  // Per configuration: the last pose it reached, and why it got no further.
  std::array<int, 8> last_alive_;
  std::array<double, 8> died_step_;       // smallest largest-joint step needed to go on
  std::array<int, 8> died_step_joint_{};
  std::array<int, 8> died_range_joint_;   // a wide joint whose sweep would leave its range
};

LayeredSearch::LayeredSearch(const Problem& problem)
    : problem_(problem),
      first_(problem.states),
      previous_(problem.states),
      current_(problem.states),
      labels_(problem.states),
      next_labels_(problem.states),
      back_(std::size_t(problem.n) * problem.states, kDead) {
  last_alive_.fill(-1);
}

void LayeredSearch::run(const std::vector<char>* allowed_start) {
  std::fill(labels_.begin(), labels_.end(), Label{});
  std::fill(back_.begin(), back_.end(), kDead);
  last_alive_.fill(-1);
  died_step_.fill(kInfinity);
  died_step_joint_.fill(0);
  died_range_joint_.fill(-1);
  for (int i = 0; i < problem_.n; ++i) {
    if (!judge_layer(i)) failing_.push_back(i);
    if (!failing_.empty()) continue;  // the search cannot succeed; only collect the failing poses
    if (i == 0) {
      start(allowed_start);
    } else {
      advance(i);
    }
    std::swap(previous_, current_);
  }
}

bool LayeredSearch::judge_layer(int i) {
  bool any_ok = false;
  for (int c = 0; c < problem_.choices; ++c) {
    for (int k = 0; k < problem_.samples; ++k) {
      const int first = Problem::state(problem_.samples, c, k, 0);
      if (!problem_.choice_exists(i, c)) {
        for (int s = 0; s < 8; ++s) current_[first + s] = detail::Candidate{};
        continue;
      }
      const auto solutions = problem_.solutions(i, c, k);
      for (int s = 0; s < 8; ++s) {
        current_[first + s] = detail::judge(problem_.robot, solutions[s], problem_.margin);
        any_ok = any_ok || current_[first + s].ok;
      }
    }
  }
  return any_ok;
}

void LayeredSearch::start(const std::vector<char>* allowed_start) {
  for (int st = 0; st < problem_.states; ++st) {
    const detail::Candidate& c = current_[st];
    if (!c.ok || (allowed_start && !(*allowed_start)[st])) continue;
    Label& l = labels_[st];
    l.cost = problem_.state_cost(c, 0, problem_.choice_of(st));
    l.origin = st;
    l.u = l.low = l.high = c.value;
    back_[st] = 0;
    last_alive_[st % 8] = 0;
  }
  first_ = current_;
}

void LayeredSearch::advance(int i) {
  // Locals, not members, in the hot loop: stores into the labels cannot change them.
  const Robot& robot = problem_.robot;
  const std::array<bool, 6> wide = problem_.wide;
  const int N = problem_.samples, states = problem_.states, C = problem_.choices;
  const double max_step = problem_.search_step;
  const Joints weight = problem_.step_weight[i];
  const bool any_refused = !problem_.refused.empty();
  std::array<bool, 8> alive{};
  std::array<double, 8> needed;
  needed.fill(kInfinity);
  std::array<int, 8> needed_joint{};
  std::array<int, 8> range_joint;
  range_joint.fill(-1);
  for (int st = 0; st < states; ++st) {
    const int s = st % 8, k = problem_.spin_of(st), a = problem_.choice_of(st);
    // Predecessors: any axis choice, at the same spin sample and its neighbours (once each for
    // small N).
    const int from[3] = {k, (k + N - 1) % N, (k + 1) % N};
    const int count = N == 1 ? 1 : (N == 2 ? 2 : 3);
    // Without a wrist margin a branch may pass the wrist singularity itself, where the
    // no-flip and flip solutions meet: the wrist partner (s ^ 1) is then a predecessor too.
    const int partners = problem_.cross_wrist ? 2 : 1;
    {
      Label& best = next_labels_[st];
      best.cost = kInfinity;
      const detail::Candidate& c = current_[st];
      if (!c.ok) continue;
      const double state_cost = problem_.state_cost(c, i, a);
      for (int e = 0; e < count * partners * C; ++e) {
        const int p = e % count, w = e / count % partners, b = e / (count * partners);
        const int pst = Problem::state(N, b, from[p], s ^ w);
        const Label& l = labels_[pst];
        if (l.cost == kInfinity) continue;
        if (any_refused && problem_.refused.count({i, pst, st})) continue;
        const Joints& v0 = previous_[pst].value;
        double cost = l.cost + state_cost, worst = 0;
        int worst_joint = 0;
        Joints d;
        for (int j = 0; j < 6; ++j) {
          d[j] = joint_step(wide[j], c.value[j], v0[j]);
          cost += weight[j] * d[j] * d[j];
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
        back_[std::size_t(i) * states + st] = std::int16_t(dk + 1 + 3 * w + 6 * b);
        alive[s] = true;
      }
    }
  }
  for (int s = 0; s < 8; ++s) {
    if (alive[s]) {
      last_alive_[s] = i;
    } else if (last_alive_[s] == i - 1) {
      died_step_[s] = needed[s];
      died_step_joint_[s] = needed_joint[s];
      died_range_joint_[s] = range_joint[s];
    }
  }
  std::swap(labels_, next_labels_);
}

// ---- the end of each configuration, and the closing step --------------------------------------

/// Closing step of a closed loop: from the last label back to the start state.
struct Closing {
  bool ok = false;
  double cost = 0;
  double step = 0;            // largest |dq|, rad
  std::array<int, 6> turns{};
  int step_joint = 0;
};

Closing close_loop(const Robot& robot, const std::array<bool, 6>& wide, const Label& last,
                   const Joints& start, double max_step, bool allow_winding,
                   const Joints& weight) {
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
    c.cost += weight[j] * d * d;
  }
  c.ok = c.step <= max_step;
  if (wound) c.cost += kWindingPenalty;
  return c;
}

/// The search's result for one configuration.
struct Branch {
  bool ok = false;
  double cost = kInfinity;
  int end_state = -1;
  Closing closing;
};

/// The end of each configuration's path: the cheapest label at the last pose that closes the
/// loop (any label on an open path), and the smallest closing step seen where none closes.
struct Ends {
  std::array<Branch, 8> branches;
  /// Per configuration, the cheapest end that does not close the loop (-1: none, or one closes).
  std::array<int, 8> open_end;
  /// The smallest closing step over every pass of select (which never resets it), and its joint.
  double closing_needed = kInfinity;
  int closing_joint = 0;

  void select(const Problem& problem, const LayeredSearch& search);
  /// Whether some configuration reached the last pose but none of its ends closes the loop.
  bool any_open() const {
    return std::any_of(open_end.begin(), open_end.end(), [](int st) { return st >= 0; });
  }
  /// The start states of the ends found, one flag per state: per configuration its closing end,
  /// else its cheapest one.
  std::vector<char> start_states(const Problem& problem, const LayeredSearch& search) const;
};

void Ends::select(const Problem& problem, const LayeredSearch& search) {
  const std::vector<Label>& labels = search.last_labels();
  branches = {};
  open_end.fill(-1);
  for (int s = 0; s < 8; ++s) {
    for (int ck = 0; ck < problem.samples * problem.choices; ++ck) {
      const int st = 8 * ck + s;
      const Label& l = labels[st];
      if (l.cost == kInfinity) continue;
      Closing closing;
      closing.ok = true;
      if (problem.closes) {
        const Joints& start = search.start_candidate(l.origin).value;
        closing = close_loop(problem.robot, problem.wide, l, start, problem.search_step, true,
                             problem.step_weight[0]);
        if (closing.ok && problem.refused.count({0, st, l.origin})) closing.ok = false;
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
}

std::vector<char> Ends::start_states(const Problem& problem, const LayeredSearch& search) const {
  const std::vector<Label>& labels = search.last_labels();
  std::vector<char> allowed(problem.states, 0);
  for (int s = 0; s < 8; ++s) {
    if (branches[s].ok) allowed[labels[branches[s].end_state].origin] = 1;
    else if (open_end[s] >= 0) allowed[labels[open_end[s]].origin] = 1;
  }
  return allowed;
}

// ---- the routes of the configurations that served every pose ----------------------------------

/// A reconstructed path of one configuration.
struct Route {
  std::vector<Joints> q;
  std::vector<int> spin_sample;
  std::vector<int> choice;  // axis choice per pose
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

double route_min_clearance(const Robot& robot, const std::vector<Joints>& q) {
  double least = kInfinity;
  for (const Joints& qi : q) least = std::min(least, detail::clearance(robot, qi));
  return least;
}

/// The route of configuration s, ending at branch's end state: the back pointers followed from
/// the last pose to the first, the joints solved again and unwrapped along the way, and each wide
/// joint shifted by whole turns to put its sweep (closing row included) in the middle of its range.
Route rebuild_route(const Problem& problem, const LayeredSearch& search, const Branch& branch,
                    int s) {
  const int n = problem.n, N = problem.samples;
  const Robot& robot = problem.robot;
  Route route;
  route.spin_sample.assign(n, 0);
  route.choice.assign(n, 0);
  route.config.assign(n, s);
  int k = problem.spin_of(branch.end_state), c = problem.choice_of(branch.end_state), config = s;
  for (int i = n - 1; i >= 0; --i) {
    route.spin_sample[i] = k;
    route.choice[i] = c;
    route.config[i] = config;
    const int code = search.back(i, Problem::state(N, c, k, config));
    k = (k + code % 3 - 1 + N) % N;
    config ^= code / 3 % 2;
    c = code / 6;
  }
  std::vector<Joints> u(n);
  for (int i = 0; i < n; ++i) {
    const auto solutions = problem.solutions(i, route.choice[i], route.spin_sample[i]);
    const Joints v = detail::judge(robot, solutions[route.config[i]], problem.margin).value;
    if (i == 0) {
      u[0] = v;
    } else {
      for (int j = 0; j < 6; ++j) {
        u[i][j] = u[i - 1][j] + joint_step(problem.wide[j], v[j], u[i - 1][j]);
      }
    }
  }
  route.turns = branch.closing.turns;
  Joints shift{};
  for (int j = 0; j < 6; ++j) {
    if (!problem.wide[j]) continue;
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
  for (Joints& q : route.q) {
    for (int j = 0; j < 6; ++j) q[j] += shift[j];
  }
  route.min_clearance = route_min_clearance(robot, route.q);
  route.max_step = route_max_step(route.q, route.turns, problem.closes);
  return route;
}

/// Re-solves the poses with smoothed tool x axes on the route's configurations, following its
/// joints (same turns); empty when any constraint breaks.
std::vector<Joints> smoothed_route(const Problem& problem,
                                   const std::vector<Eigen::Isometry3d>& poses,
                                   const Route& route) {
  const Robot& robot = problem.robot;
  const int n = int(poses.size());
  std::vector<Joints> q(n);
  for (int i = 0; i < n; ++i) {
    const auto solutions = inverse_kinematics(robot, poses[i] * problem.T_tcp_flange);
    const detail::Candidate c = detail::judge(robot, solutions[route.config[i]], problem.margin);
    if (!c.ok) return {};
    const Joints& reference = i == 0 ? route.q[0] : q[i - 1];
    for (int j = 0; j < 6; ++j) {
      q[i][j] = problem.wide[j] ? reference[j] + detail::wrap_near(c.value[j] - reference[j])
                                : c.value[j];
      if (q[i][j] < robot.lower[j] || q[i][j] > robot.upper[j]) return {};
      if (i > 0 && std::abs(q[i][j] - q[i - 1][j]) > problem.search_step) return {};
    }
  }
  if (problem.closes) {
    for (int j = 0; j < 6; ++j) {
      if (std::abs(q[0][j] + kTurn * route.turns[j] - q[n - 1][j]) > problem.search_step) return {};
    }
  }
  return q;
}

/// The tool x axes of `poses` smoothed along the path by the 1-2-1 filter, kept in each pose's
/// tangent plane (round the loop when it closes, clamped at the ends otherwise).
std::vector<Eigen::Isometry3d> smoothed_spins(const std::vector<Eigen::Isometry3d>& poses,
                                              bool closes) {
  const int n = int(poses.size());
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
  return smooth_poses;
}

// ---- why no route serves every pose -----------------------------------------------------------

/// Why pose i, which no state serves, fails: no solution at all, else the solution whose worst
/// joint is least outside its range, else the best wrist distance of those inside the limits.
PoseFailure explain_unreachable_pose(const Problem& problem, int i) {
  const Robot& robot = problem.robot;
  bool any_valid = false, any_in_limits = false;
  double least_violation = kInfinity, violation_value = 0;
  int violation_solution = -1, violation_joint = -1;
  double best_wrist = -1;
  PoseFailure f;
  f.pose = i;
  bool any_choice = false;
  for (int ck = 0; ck < problem.samples * problem.choices; ++ck) {
    const int c = ck / problem.samples, k = ck % problem.samples;
    if (!problem.choice_exists(i, c)) continue;
    any_choice = true;
    const auto solutions = problem.solutions(i, c, k);
    for (int s = 0; s < 8; ++s) {
      const detail::Candidate c = detail::judge(robot, solutions[s], problem.margin);
      if (!c.valid) continue;
      any_valid = true;
      if (c.in_limits) {
        any_in_limits = true;
        best_wrist = std::max(best_wrist, detail::wrist_clearance(robot, c.value));
        continue;
      }
      double worst = 0;
      int worst_joint = -1;
      for (int j = 0; j < 6; ++j) {
        const double v = detail::limit_violation(solutions[s][j], robot.lower[j], robot.upper[j]);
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
  if (!any_choice) {
    f.reason = IkFailureReason::no_axis;
  } else if (!any_valid) {
    f.reason = IkFailureReason::out_of_reach;
  } else if (!any_in_limits) {
    f.reason = IkFailureReason::joint_limits;
    f.configuration = violation_solution;
    f.joint = violation_joint;
    f.joint_rad = violation_value;
    if (violation_joint >= 0) {
      f.lower_rad = robot.lower[violation_joint];
      f.upper_rad = robot.upper[violation_joint];
    }
  } else {
    f.reason = IkFailureReason::wrist_singularity;
    f.wrist_rad = best_wrist;
  }
  return f;
}

/// Where the configuration that got furthest stopped: at the first pose it did not reach (why:
/// the record the search kept when it died there), or, when it reached the last pose, at the
/// closing step.
PoseFailure explain_branch_end(const Problem& problem, const LayeredSearch& search,
                               const Ends& ends) {
  int furthest = -1, furthest_config = 0;
  for (int s = 0; s < 8; ++s) {
    if (search.last_alive(s) > furthest) {
      furthest = search.last_alive(s);
      furthest_config = s;
    }
  }
  PoseFailure f;
  if (furthest == problem.n - 1) {
    f.reason = IkFailureReason::closing_step;
    f.pose = problem.n - 1;
    f.joint = ends.closing_joint;
    f.step_rad = ends.closing_needed;
    return f;
  }
  const int s = furthest_config;
  f.pose = furthest + 1;
  f.configuration = s;
  if (search.died_range_joint(s) >= 0 && !(search.died_step(s) < kInfinity)) {
    f.reason = IkFailureReason::joint_range;
    f.joint = search.died_range_joint(s);
  } else if (search.died_step(s) < kInfinity) {
    f.reason = IkFailureReason::step_too_large;
    f.joint = search.died_step_joint(s);
    f.step_rad = search.died_step(s);
  } else {
    f.reason = IkFailureReason::no_solution_on_branch;
  }
  return f;
}

IkFailureInfo failure_of(const Problem& problem) {
  IkFailureInfo info;
  info.pose_count = problem.n;
  info.max_step_deg = problem.options.max_step_deg;
  info.search_step_deg = problem.search_step * kRadToDeg;
  info.wrist_margin_rad = problem.margin;
  return info;
}

// ---- the motion between the route's poses, checked at intermediate poses ----------------------

/// The pose a controller's linear move passes at fraction t from a to b: position on the chord,
/// rotation by slerp of the whole frame.
Eigen::Isometry3d interpolated(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = (1 - t) * a.translation() + t * b.translation();
  T.linear() = Eigen::Quaterniond(a.linear()).slerp(t, Eigen::Quaterniond(b.linear()))
                   .toRotationMatrix();
  return T;
}

/// The intermediate poses of one step of the route, or why there are none.
struct Subdivision {
  bool ok = false;
  std::vector<Eigen::Isometry3d> T;  // the poses between the two ends, in order
  std::vector<Joints> q;
  double max_step = 0;               // rad, between checked poses, the ends included
};

/// The move from (Ta, qa) to (Tb, qb) checked at m - 1 poses evenly spaced in t, each solved on
/// configuration `config` (or `other`, where the branch may pass the wrist singularity) and
/// turned to follow its predecessor; not ok when a pose has no usable solution there or a joint
/// of a turn or more of range leaves it.
Subdivision sample_move(const Problem& p, const Eigen::Isometry3d& Ta, const Eigen::Isometry3d& Tb,
                        const Joints& qa, const Joints& qb, int config, int other, int m) {
  Subdivision out;
  Joints previous = qa;
  for (int k = 1; k <= m; ++k) {
    Joints q = qb;
    if (k < m) {
      const Eigen::Isometry3d T = interpolated(Ta, Tb, double(k) / m);
      const auto solutions = inverse_kinematics(p.robot, T * p.T_tcp_flange);
      double best = kInfinity;
      for (int s : {config, other}) {
        const detail::Candidate c = detail::judge(p.robot, solutions[s], p.margin);
        if (!c.ok) continue;
        Joints v;
        double worst = 0;
        for (int j = 0; j < 6; ++j) {
          v[j] = previous[j] + joint_step(p.wide[j], c.value[j], previous[j]);
          worst = std::max(worst, std::abs(v[j] - previous[j]));
        }
        if (worst < best) {
          best = worst;
          q = v;
        }
      }
      if (best == kInfinity) return out;
      for (int j = 0; j < 6; ++j) {
        if (p.wide[j] && (q[j] < p.robot.lower[j] || q[j] > p.robot.upper[j])) return out;
      }
      out.T.push_back(T);
      out.q.push_back(q);
    }
    for (int j = 0; j < 6; ++j) out.max_step = std::max(out.max_step, std::abs(q[j] - previous[j]));
    previous = q;
  }
  out.ok = true;
  return out;
}

/// The move from (Ta, qa) to (Tb, qb), halved until no joint moves more than max_step between
/// checked poses. A halving that leaves the largest step at more than kShrinkRatio of what it
/// was is a jump of the solution, not motion: refused, like a pose without a usable solution.
Subdivision subdivide(const Problem& p, const Eigen::Isometry3d& Ta, const Eigen::Isometry3d& Tb,
                      const Joints& qa, const Joints& qb, int config, int other) {
  double step = 0;
  for (int j = 0; j < 6; ++j) step = std::max(step, std::abs(qb[j] - qa[j]));
  int m = std::max(2, int(std::ceil(step / p.max_step - 1e-9)));
  for (; m <= kMaxSubdivision; m *= 2) {
    Subdivision d = sample_move(p, Ta, Tb, qa, qb, config, other, m);
    if (!d.ok || d.max_step <= p.max_step + 1e-12) return d;
    if (d.max_step > kShrinkRatio * step) return {};
    step = d.max_step;
  }
  return {};
}

/// The route with its intermediate poses: per step larger than max_step, the poses between.
struct Expanded {
  bool ok = true;
  int refused_pose = -1;  // when not ok: the step into this pose (0: the closing step)
  std::vector<Eigen::Isometry3d> T;
  std::vector<Joints> q;
  std::vector<int> input_pose;
  double max_step = 0;
};

Expanded expand_route(const Problem& p, const Route& route,
                      const std::vector<Eigen::Isometry3d>& poses) {
  Expanded e;
  const int n = p.n;
  const int steps = p.closes ? n : n - 1;
  for (int i = 0; i < n; ++i) {
    e.T.push_back(poses[i]);
    e.q.push_back(route.q[i]);
    e.input_pose.push_back(i);
    if (i >= steps) break;
    const int next = (i + 1) % n;
    Joints qb = route.q[next];
    if (next == 0) {
      for (int j = 0; j < 6; ++j) qb[j] += kTurn * route.turns[j];
    }
    double step = 0;
    for (int j = 0; j < 6; ++j) step = std::max(step, std::abs(qb[j] - route.q[i][j]));
    if (step <= p.max_step + 1e-12) {
      e.max_step = std::max(e.max_step, step);
      continue;
    }
    const Subdivision d =
        subdivide(p, poses[i], poses[next], route.q[i], qb, route.config[i], route.config[next]);
    if (!d.ok) {
      e.ok = false;
      e.refused_pose = next;
      return e;
    }
    e.max_step = std::max(e.max_step, d.max_step);
    e.T.insert(e.T.end(), d.T.begin(), d.T.end());
    e.q.insert(e.q.end(), d.q.begin(), d.q.end());
    e.input_pose.insert(e.input_pose.end(), d.T.size(), -1);
  }
  return e;
}

// ---- the whole search -------------------------------------------------------------------------

class BranchSearch {
 public:
  BranchSearch(const std::vector<Eigen::Isometry3d>& T_part_tcp, const Robot& robot,
               const Cell& cell, const IkOptions& options, Spin spin,
               const std::vector<std::vector<AxisChoice>>& axes)
      : problem_(make_problem(T_part_tcp, robot, cell, options, spin, axes)),
        search_(problem_) {}

  /// The path of the best route; throws IkFailure when there is none.
  JointPath solve();

 private:
  /// Of the configurations that served every pose, the route with the largest min_clearance
  /// (ties: lower cost); none when no configuration did.
  std::optional<Route> best_route() const;
  /// The route's poses with their spins, and with a free spin its spins smoothed along the path
  /// when the smoothed route is still valid and no less smooth (then `route` takes its joints).
  std::vector<Eigen::Isometry3d> route_poses(Route& route) const;
  JointPath joint_path(const Route& route, Expanded expanded) const;
  /// One search (two passes on a loop whose cheapest ends do not close) and its best route;
  /// throws IkFailure when no configuration serves every pose.
  Route search_route();

  Problem problem_;
  LayeredSearch search_;
  Ends ends_;
};

JointPath BranchSearch::solve() {
  for (int attempt = 0;; ++attempt) {
    Route route = search_route();
    std::vector<Eigen::Isometry3d> poses = route_poses(route);
    Expanded expanded = expand_route(problem_, route, poses);
    if (expanded.ok) return joint_path(route, std::move(expanded));
    // The move into refused_pose jumps or leaves the limits between its poses: search again
    // without that transition.
    const int to = expanded.refused_pose, from = (to + problem_.n - 1) % problem_.n;
    const auto state_at = [&](int i) {
      return Problem::state(problem_.samples, route.choice[i], route.spin_sample[i],
                            route.config[i]);
    };
    if (attempt == kMaxResearches) {
      IkFailureInfo info = failure_of(problem_);
      info.branch_end.reason = IkFailureReason::discontinuous;
      info.branch_end.pose = to;
      info.branch_end.configuration = route.config[from];
      throw IkFailure(std::move(info));
    }
    problem_.refused.insert({to, state_at(from), state_at(to)});
  }
}

Route BranchSearch::search_route() {
  search_.run(nullptr);
  if (!search_.failing().empty()) {
    IkFailureInfo info = failure_of(problem_);
    for (int i : search_.failing()) {
      info.unreachable.push_back(explain_unreachable_pose(problem_, i));
    }
    throw IkFailure(std::move(info));
  }
  ends_.select(problem_, search_);
  // A label keeps only the cheapest path to its state, whatever state it started from, so on a
  // closed loop with a free spin the cheapest paths may all have drifted in spin away from where
  // they started (the paper case with a 25 deg lead: 90 deg over the loop), and the paths that
  // close were dropped on the way. Then the search runs once more with pose 0 restricted to the
  // start states of the ends found (per configuration: its closing end, else its cheapest one):
  // every end then starts there, and the end at the start's own spin closes whenever some path
  // from that start can. Only such loops pay for the second pass.
  if (problem_.closes && problem_.samples > 1 && ends_.any_open()) {
    const std::vector<char> allowed = ends_.start_states(problem_, search_);
    search_.run(&allowed);
    ends_.select(problem_, search_);
  }
  std::optional<Route> route = best_route();
  if (!route) {
    IkFailureInfo info = failure_of(problem_);
    info.branch_end = explain_branch_end(problem_, search_, ends_);
    throw IkFailure(std::move(info));
  }
  return std::move(*route);
}

std::optional<Route> BranchSearch::best_route() const {
  constexpr double kTie = 1e-12;
  int chosen = -1;
  std::optional<Route> best;
  for (int s = 0; s < 8; ++s) {
    const Branch& branch = ends_.branches[s];
    if (!branch.ok) continue;
    Route route = rebuild_route(problem_, search_, branch, s);
    if (chosen < 0 || route.min_clearance > best->min_clearance + kTie ||
        (route.min_clearance > best->min_clearance - kTie &&
         branch.cost < ends_.branches[chosen].cost)) {
      chosen = s;
      best = std::move(route);
    }
  }
  return best;
}

std::vector<Eigen::Isometry3d> BranchSearch::route_poses(Route& route) const {
  const int n = problem_.n;
  std::vector<Eigen::Isometry3d> poses(n);
  for (int i = 0; i < n; ++i) poses[i] = problem_.pose(i, route.choice[i], route.spin_sample[i]);
  if (!(problem_.free_spin && problem_.options.smooth_spin && n > 2)) return poses;
  std::vector<Eigen::Isometry3d> smooth_poses = smoothed_spins(poses, problem_.closes);
  std::vector<Joints> q = smoothed_route(problem_, smooth_poses, route);
  if (q.empty()) return poses;
  const double step = route_max_step(q, route.turns, problem_.closes);
  if (!(step <= route.max_step + 1e-12)) return poses;
  route.q = std::move(q);
  route.max_step = step;
  route.min_clearance = route_min_clearance(problem_.robot, route.q);
  return smooth_poses;
}

JointPath BranchSearch::joint_path(const Route& route, Expanded expanded) const {
  const Robot& robot = problem_.robot;
  const int n = problem_.n;
  const int start_config = route.config[0];
  JointPath path;
  path.q = std::move(expanded.q);
  path.T_base_tcp = std::move(expanded.T);
  path.input_pose = std::move(expanded.input_pose);
  path.branch = start_config;
  path.branch_name = configuration_name(start_config);
  path.reachable = n;
  path.unreachable = 0;
  path.max_joint_step_deg = expanded.max_step * kRadToDeg;
  path.min_clearance = route_min_clearance(robot, path.q);
  path.closing_turns = route.turns;
  path.min_wrist_angle_deg = kInfinity;
  path.axis_choice = route.choice;
  const std::size_t poses = path.q.size();
  path.spin.resize(poses);
  path.lean.resize(poses);
  std::vector<double> input_leans;
  for (std::size_t r = 0; r < poses; ++r) {
    // The nominal frame this pose was made from: the input pose, or at an added pose the input
    // poses on either side interpolated like the pose itself.
    Eigen::Isometry3d nominal;
    const int input = path.input_pose[r];
    if (input >= 0) {
      nominal = problem_.T_base_tcp[input];
    } else {
      std::size_t a = r, b = r;
      while (path.input_pose[a] < 0) --a;
      while (b < poses && path.input_pose[b] < 0) ++b;
      const int before = path.input_pose[a];
      const int after = b < poses ? path.input_pose[b] : 0;
      nominal = interpolated(problem_.T_base_tcp[before], problem_.T_base_tcp[after],
                             double(r - a) / double(b - a));
      ++path.added_poses;
    }
    const Eigen::Matrix3d& R_in = nominal.linear();
    const Eigen::Matrix3d& R = path.T_base_tcp[r].linear();
    path.spin[r] = std::atan2(R.col(0).dot(R_in.col(1)), R.col(0).dot(R_in.col(0)));
    path.lean[r] = std::atan2(R.col(2).cross(R_in.col(2)).norm(), R.col(2).dot(R_in.col(2)));
    if (input >= 0) input_leans.push_back(path.lean[r]);
    path.max_lean_deg = std::max(path.max_lean_deg, path.lean[r] * kRadToDeg);
    const Eigen::Isometry3d T_fk =
        forward_kinematics(robot, path.q[r]) * problem_.cell.T_flange_tcp;
    path.max_fk_error_mm = std::max(path.max_fk_error_mm,
                                    (T_fk.translation() - path.T_base_tcp[r].translation()).norm());
    const double q5 = std::abs(wrap_angle(path.q[r][4] * robot.signs[4] - robot.offsets[4]));
    path.min_wrist_angle_deg = std::min(path.min_wrist_angle_deg, q5 * kRadToDeg);
  }
  // The 95th percentile by the nearest rank.
  std::sort(input_leans.begin(), input_leans.end());
  const std::size_t rank = std::size_t(std::ceil(0.95 * double(input_leans.size())));
  path.p95_lean_deg = input_leans[std::max<std::size_t>(rank, 1) - 1] * kRadToDeg;
  return path;
}

}  // namespace

void IkOptions::validate() const { options::check_fields(*this); }

namespace {

// ---- coarse to fine over the axis choices -----------------------------------------------------

// A lean spreads over neighbouring poses (the route leans in and out), so where a lean may pay
// the fine search offers the cone this many poses either side too.
constexpr int kFineWindow = 8;

/// Whether every pose offers its nominal axis first (choice 0 with no lean): then the coarse
/// search over the nominal axes alone is a search over a subset of the choices.
bool nominal_first(const std::vector<std::vector<AxisChoice>>& axes) {
  return std::all_of(axes.begin(), axes.end(), [](const std::vector<AxisChoice>& cone) {
    return !cone.empty() && cone.front().lean_rad == 0;
  });
}

/// The poses where a lean may lower the cost of `coarse`, the route over the nominal axes: a lean
/// of the axis pays only where the axis or the joints turn fast - where the nominal axis turns
/// between neighbours by more than half the smallest lean offered there, or the coarse route
/// moves a joint into or out of the pose by more than half of max_step_deg (or needed
/// intermediate poses). On a smooth rim (the paper sample's normals turn by at most 1.1 deg per
/// 4 mm, its joints by at most 2 deg) no pose qualifies and the coarse route is the answer.
/// Marked with kFineWindow poses either side, since a lean comes and goes over several poses.
std::vector<char> poses_to_refine(const JointPath& coarse,
                                  const std::vector<std::vector<AxisChoice>>& axes,
                                  const std::vector<Eigen::Isometry3d>& T_base_tcp,
                                  const IkOptions& options) {
  const int n = int(axes.size());
  const bool closes = options.closed && n > 1;
  // The coarse route's largest joint step into each input pose, intermediate poses included.
  std::vector<double> step_into(n, 0.0);
  const std::vector<int> inputs = input_poses_of(coarse);
  const std::size_t rows = coarse.q.size();
  int current = 0;
  for (std::size_t r = 1; r <= rows; ++r) {
    if (r == rows && !closes) break;
    const std::size_t at = r % rows;
    if (inputs[at] >= 0) current = inputs[at];
    else current = (current + 1) % n;  // an intermediate pose belongs to the step into the next
    for (int j = 0; j < 6; ++j) {
      const double to = coarse.q[at][j] + (at == 0 ? kTurn * coarse.closing_turns[j] : 0.0);
      step_into[current] = std::max(step_into[current], std::abs(to - coarse.q[r - 1][j]));
    }
    if (inputs[at] < 0) step_into[current] = kInfinity;  // the move needed intermediate poses
  }
  const double fast_step = 0.5 * options.max_step_deg / kRadToDeg;
  std::vector<char> fine(n, 0);
  for (int i = 0; i < n; ++i) {
    double smallest = kInfinity;
    for (const AxisChoice& c : axes[i]) {
      if (c.lean_rad > 0) smallest = std::min(smallest, c.lean_rad);
    }
    if (smallest == kInfinity) continue;
    bool fast = false;
    for (int d : {-1, 1}) {
      const int k = i + d;
      if (!closes && (k < 0 || k >= n)) continue;
      const Eigen::Vector3d a = T_base_tcp[i].linear().col(2),
                            b = T_base_tcp[(k + n) % n].linear().col(2);
      fast = fast || std::atan2(a.cross(b).norm(), a.dot(b)) > 0.5 * smallest;
    }
    const int next = (i + 1) % n;
    fast = fast || step_into[i] > fast_step || ((i + 1 < n || closes) && step_into[next] > fast_step);
    if (!fast) continue;
    for (int d = -kFineWindow; d <= kFineWindow; ++d) {
      const int k = i + d;
      if (closes) fine[((k % n) + n) % n] = 1;
      else if (k >= 0 && k < n) fine[k] = 1;
    }
  }
  return fine;
}

}  // namespace

JointPath solve_ik(const std::vector<Eigen::Isometry3d>& T_part_tcp, const Robot& robot,
                   const Cell& cell, const IkOptions& options, Spin spin,
                   const std::vector<std::vector<AxisChoice>>& axes) {
  options.validate();
  robot.validate();
  if (T_part_tcp.empty()) throw std::runtime_error("no poses to solve");
  if (axes.empty() || !nominal_first(axes) || int(axes.size()) != int(T_part_tcp.size())) {
    return BranchSearch(T_part_tcp, robot, cell, options, spin, axes).solve();
  }
  // Coarse: the nominal axes alone (choice 0 of every pose). Where it serves the loop, the fine
  // search offers the cone only where a lean may pay; where it does not, everywhere.
  std::vector<std::vector<AxisChoice>> offered = axes;
  try {
    std::vector<std::vector<AxisChoice>> nominal(axes.size());
    for (std::size_t i = 0; i < axes.size(); ++i) nominal[i] = {axes[i].front()};
    JointPath coarse = BranchSearch(T_part_tcp, robot, cell, options, spin, nominal).solve();
    std::vector<Eigen::Isometry3d> T_base_tcp(T_part_tcp.size());
    for (std::size_t i = 0; i < T_part_tcp.size(); ++i) T_base_tcp[i] = cell.T_base_part * T_part_tcp[i];
    const std::vector<char> fine = poses_to_refine(coarse, axes, T_base_tcp, options);
    if (std::none_of(fine.begin(), fine.end(), [](char f) { return f != 0; })) return coarse;
    for (std::size_t i = 0; i < axes.size(); ++i) {
      if (!fine[i]) offered[i] = nominal[i];
    }
  } catch (const IkFailure&) {
    // No route on the nominal axes: the cone everywhere.
  }
  JointPath path = BranchSearch(T_part_tcp, robot, cell, options, spin, offered).solve();
  // The offered lists keep the indices of `axes` (a pose offered only its nominal axis has choice 0).
  return path;
}

std::vector<int> input_poses_of(const JointPath& path) {
  if (!path.input_pose.empty()) return path.input_pose;
  std::vector<int> poses(path.q.size());
  for (std::size_t i = 0; i < poses.size(); ++i) poses[i] = int(i);
  return poses;
}

}  // namespace solepath::kinematics
