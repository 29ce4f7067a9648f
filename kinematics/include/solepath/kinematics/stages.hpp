// The kinematic stages of the chain: ik, trajectory, simulate.
// Each is a pure free function `Out f(const In&, const Options&)`; options validate() throws
// std::invalid_argument naming the field; failure to serve valid input throws std::runtime_error
// (solve_ik: IkFailure, derived from it, with the failure's fields).
#pragma once

#include "solepath/kinematics/robot.hpp"
#include "solepath/options/fields.hpp"

#include <Eigen/Geometry>

#include <array>
#include <concepts>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace solepath::kinematics {

/// Where the part and the tool sit.
struct Cell {
  Eigen::Isometry3d T_base_part = Eigen::Isometry3d::Identity();   ///< the sole frame in the base
  Eigen::Isometry3d T_flange_tcp = Eigen::Isometry3d::Identity();  ///< the tool
};

struct IkOptions {
  double max_step_deg = 10;   ///< largest joint change allowed between neighbouring points
  /// The poses form a closed loop (the rim): the step from the last pose back to the first must
  /// be allowed too, on the same branch, because plan_trajectory closes the loop. With a fixed
  /// spin a joint may come back a whole turn later (J6 following the rim's tangent); with a free
  /// spin the search avoids that (see solve_ik).
  bool closed = true;
  /// Spin candidates per pose when the spin about the tool axis is free, evenly spaced over a
  /// turn (36: every 10 deg); 1 when the spin is fixed by the frames.
  int spin_samples = 36;
  /// Solutions whose wrist is nearer than this to its singularity (model q5 = 0 or 180 deg) are
  /// not used; 0 allows the singularity itself.
  double wrist_margin_deg = 5;
  /// Weight of the clearance term against joint motion in the branch search, rad^2 per pose:
  /// cost = sum of squared joint steps (rad^2) + clearance_weight * sum of (1 - clearance)^2.
  double clearance_weight = 0.01;
  /// With a free spin, smooth the chosen spins along the path after the search (the search's
  /// spins move in whole samples); kept only when the result is valid and no less smooth.
  bool smooth_spin = true;
  /// Weight of the lean of the tool axis from its nominal direction (the axis choices frames
  /// proposes within frames.tolerance_deg), rad^2 of cost per rad^2 of lean per pose. At 1 the
  /// smallest lean frames offers (a third of 15 deg, 5 deg: 0.0076) costs more than the joint
  /// motion of a whole smooth stretch of poses, so the axis stays on the normal unless leaning
  /// saves joint steps of several degrees per pose (a tread's lugs, a heel cup's wall).
  double lean_weight = 1;
  /// Weight of the joint rates at the target speed relative to their limits:
  /// cost += rate_weight * sum over joints of (step / (chord / speed_mm_s) / max_speed)^2 per
  /// step, so the search spreads fast motion onto the joints with room to move. 0 = off.
  double rate_weight = 1;
  /// The process speed the rates are judged at (config: trajectory.speed_mm_s and
  /// trajectory.sample_time_s; with a sample time, the loop's length over points x sample time).
  double speed_mm_s = 40;
  double sample_time_s = 0;
  void validate() const;
};

template <typename Self, typename Visitor>
  requires std::same_as<std::remove_const_t<Self>, IkOptions>
void visit_fields(Self& o, Visitor& v) {
  using options::Range;
  v.number({"max_step_deg", "deg", "largest change of any joint between neighbouring poses"}, o.max_step_deg, Range{0, 180, true});
  v.flag({"closed", "", "the poses form a closed loop: the step back to pose 0 must pass too"}, o.closed);
  v.integer({"spin_samples", "", "spin candidates per pose when the spin is free (36: every 10 deg)"}, o.spin_samples, Range{1, 3600});
  v.number({"wrist_margin_deg", "deg", "solutions nearer the wrist singularity are not used; 0 allows passing it"}, o.wrist_margin_deg, Range{0, 90, false, true});
  v.number({"clearance_weight", "rad^2", "weight of the clearance term against joint motion in the branch search"}, o.clearance_weight, options::kNonNegative);
  v.flag({"smooth_spin", "", "smooth the chosen spins after the search (free spin)"}, o.smooth_spin);
  v.number({"lean_weight", "rad^2/rad^2", "weight of the tool axis's lean from its nominal direction (frames.tolerance_deg) in the branch search"}, o.lean_weight, options::kNonNegative);
  v.number({"rate_weight", "", "weight of the joint rates at the process speed relative to their limits in the branch search; 0 = off"}, o.rate_weight, options::kNonNegative);
  v.number({"speed_mm_s", "mm/s", "process speed the joint rates are judged at", "trajectory.speed_mm_s"}, o.speed_mm_s, options::kNonNegative);
  v.number({"sample_time_s", "s", "time per rim interval when the speed follows from it", "trajectory.sample_time_s"}, o.sample_time_s, options::kNonNegative);
}

/// Another tool axis ik may choose for one pose (frames.tolerance_deg proposes them): the
/// nominal pose turned about its TCP by `lean` (a rotation in the part frame, applied on the
/// left of the pose's rotation), `lean_rad` the angle between the turned and the nominal tool
/// axes. Choice 0 of a pose is usually the nominal pose itself (identity).
struct AxisChoice {
  Eigen::Matrix3d lean = Eigen::Matrix3d::Identity();
  double lean_rad = 0;
};

/// Whether the tool's spin about its z axis is fixed by the poses or free for ik to choose
/// (geometry::ToolPath::spin_free, frames.spin: optimal).
enum class Spin { fixed, free };

struct JointPath {
  std::vector<Joints> q;              ///< robot joints per pose, one continuous branch
  /// The poses solved, in the base frame: the input poses, turned about their tool z axis by
  /// `spin` when the spin is free. Trajectory and export use these.
  std::vector<Eigen::Isometry3d> T_base_tcp;
  std::vector<double> spin;           ///< rad, turn of each pose about its tool z (0 when fixed)
  int branch = -1;                    ///< index 0..7 of the branch (the same at every pose)
  std::string branch_name;            ///< e.g. "front/up/noflip"
  int reachable = 0;
  int unreachable = 0;
  double max_fk_error_mm = 0;
  double max_joint_step_deg = 0;      ///< the closing step of a closed loop included
  double min_wrist_angle_deg = 0;     ///< smallest |q5| of the model, distance from the singularity
  /// Smallest clearance along the path, 0..1 (1: every joint mid-range, wrist and elbow at
  /// 90 deg from their singularities; see solve_ik).
  double min_clearance = 0;
  /// Whole turns each joint makes round a closed loop (0: it comes back to where it started).
  std::array<int, 6> closing_turns{};
  /// Per pose: the index of the input pose it serves, or -1 for a pose added between two input
  /// poses (see solve_ik: where a joint moves more than max_step_deg between input poses, the
  /// motion between them is checked at intermediate poses, which the trajectory follows too).
  /// Empty means every pose is an input pose, in order.
  std::vector<int> input_pose;
  /// Per pose: the angle between the tool axis solved and the nominal one (rad; at an added
  /// pose, the nominal axis interpolated like the pose), and per input pose the axis choice taken.
  std::vector<double> lean;
  std::vector<int> axis_choice;
  double max_lean_deg = 0;  ///< over every pose
  double p95_lean_deg = 0;  ///< 95th percentile over the input poses
  int added_poses = 0;      ///< intermediate poses (input_pose -1)
};

/// The input pose each pose of `path` serves (JointPath::input_pose, filled in when empty).
std::vector<int> input_poses_of(const JointPath& path);

/// Solve every pose (part frame) on one continuous branch inside the limits.
/// T_base_flange = T_base_part * T_part_tcp * T_flange_tcp^-1.
///
/// A shortest-path search over (poses) x (the 8 configurations x spin samples): with Spin::free
/// each pose may turn about its tool z by 360 deg * k / spin_samples, measured from a reference x
/// axis carried along the path by parallel transport (so a constant sample keeps the tool's spin
/// nearly constant in space); transitions go to the same or a neighbouring spin sample. A
/// transition is allowed when no joint moves by more than max_step_deg; a state when it lies
/// inside the joint limits (joints with more than a turn of range may take any turn: the whole
/// path's sweep must fit the range) and outside the wrist margin. Cost: sum of squared joint
/// steps plus clearance_weight * (1 - clearance)^2 per pose, where clearance = min over joints of
/// 2 * distance to the nearer limit / range, |wrist| / 90 deg and |elbow| / 90 deg
/// (singularity_distance). A configuration is kept for the whole path (changing it means passing a
/// singularity), except that with wrist_margin_deg = 0 a branch may pass the wrist singularity
/// itself (no flip <-> flip, joints 4 and 6 continuous); `branch` is then the one at pose 0.
/// On a closed loop the step back to pose 0 must pass as well; with Spin::free a
/// closing step that winds a joint a whole turn is taken only when no other closes.
/// Of the configurations that serve every pose, the one kept has the largest min_clearance (ties:
/// lower cost). With Spin::free the chosen spins are then smoothed along the path (kept when the
/// result is still valid and its largest joint step is not larger).
/// Throws IkFailure (a std::runtime_error) when no branch serves every pose: naming the poses
/// that no solution serves and why (out of reach, joint limits, wrist singularity), else the pose
/// where the furthest branch stopped (step too large, joint range), or the closing step.
///
/// Axis choices (`axes`, empty = only the poses given): pose i may instead be served turned by
/// any of axes[i] (its lean costs lean_weight * lean^2); a pose with an empty list of choices
/// while others have some is served by none (IkFailureReason::no_axis). The state is then
/// (axis choice, configuration, spin sample), and a transition may go to any axis choice.
///
/// Continuity on the real motion: the search lets a joint move up to kSearchStepFactor *
/// max_step_deg between input poses; where a step of the route exceeds max_step_deg, the motion
/// between the two poses is checked at intermediate poses (position on the chord, rotation by
/// slerp of the whole frame, as a controller's linear move interpolates it) solved on the same
/// configuration, halving until no joint moves more than max_step_deg between checked poses.
/// A jump that does not shrink as the step is halved (a branch change) or an intermediate pose
/// within the wrist margin or outside the limits rejects that transition, and the search runs
/// again without it. The intermediate poses are part of the result (input_pose -1).
JointPath solve_ik(const std::vector<Eigen::Isometry3d>& T_part_tcp, const Robot& robot,
                   const Cell& cell, const IkOptions& options, Spin spin = Spin::fixed,
                   const std::vector<std::vector<AxisChoice>>& axes = {});

/// Why solve_ik found no branch.
enum class IkFailureReason {
  // A pose that no IK solution serves:
  out_of_reach,       ///< no solution at all (the wrist centre is out of the arm's reach)
  joint_limits,       ///< every solution has a joint without a turn inside its range
  wrist_singularity,  ///< the solutions inside the limits are all within the wrist margin
  // Every pose has solutions, but the branch that got furthest stops before the last pose:
  joint_range,            ///< a joint of a turn or more of range would sweep beyond it
  step_too_large,         ///< every continuation moves a joint by more than max_step_deg
  no_solution_on_branch,  ///< the branch's own configuration has no solution there
  // Every branch reaches the last pose, but none steps back to pose 0:
  closing_step,  ///< the closing step moves a joint by more than max_step_deg or out of range
  // A pose with axis choices elsewhere but none of its own (every axis within the tolerance
  // makes the gun's body meet the part):
  no_axis,
  // The route's step into `pose` (0: the closing step) jumps between its intermediate poses (a
  // branch change or the wrist singularity on the way) on every route the search tried:
  discontinuous,
};

/// One place where solve_ik fails and why. Fields that do not apply to the reason keep their
/// defaults; joints and configurations are 0-based (messages print joints 1-based).
struct PoseFailure {
  IkFailureReason reason = IkFailureReason::out_of_reach;
  /// The pose (0-based) no solution serves, or the first pose the furthest branch does not
  /// reach; closing_step: the last pose, whose step back to pose 0 fails.
  int pose = -1;
  /// joint_limits: the joint furthest outside its range in the closest solution; joint_range:
  /// the joint whose sweep leaves its range; step_too_large, closing_step: the joint that makes
  /// the smallest too-large step. -1 where none applies.
  int joint = -1;
  /// joint_limits: the closest solution (0..7, see configuration_name); joint_range,
  /// step_too_large, no_solution_on_branch: the configuration of the branch that got furthest.
  int configuration = -1;
  double joint_rad = 0;  ///< joint_limits: that joint's angle in the closest solution, as solved
  double lower_rad = 0;  ///< joint_limits: that joint's range
  double upper_rad = 0;
  /// step_too_large, closing_step: the smallest largest-joint step that any continuation needs.
  double step_rad = 0;
  /// wrist_singularity: the wrist's distance from it in the best solution inside the limits.
  double wrist_rad = 0;
};

/// Everything solve_ik knows about its failure, and the message made of it.
struct IkFailureInfo {
  int pose_count = 0;            ///< poses solved
  double max_step_deg = 0;       ///< IkOptions::max_step_deg of the search
  /// The largest step the search allows between input poses (kSearchStepFactor x max_step_deg,
  /// at most 180 deg), the motion then checked at intermediate poses.
  double search_step_deg = 0;
  double wrist_margin_rad = 0;   ///< IkOptions::wrist_margin_deg of the search, in rad
  /// The poses that no solution serves, in pose order, each with out_of_reach, joint_limits or
  /// wrist_singularity; empty when every pose has a solution.
  std::vector<PoseFailure> unreachable;
  /// When `unreachable` is empty: where the furthest branch stopped, or the closing step.
  PoseFailure branch_end;

  /// The failure the message leads with: the first unreachable pose, else branch_end.
  const PoseFailure& headline() const noexcept {
    return unreachable.empty() ? branch_end : unreachable.front();
  }
  /// The text of IkFailure::what(): with several unreachable poses, one group per reason (runs of
  /// poses as ranges, the details of the group's first pose).
  std::string message() const;
};

/// What solve_ik throws when no branch serves every pose.
class IkFailure : public std::runtime_error {
 public:
  explicit IkFailure(IkFailureInfo info);
  const IkFailureInfo& info() const noexcept { return *info_; }

 private:
  std::shared_ptr<const IkFailureInfo> info_;  // shared: copying an exception must not throw
};

struct TrajectoryOptions {
  double speed_mm_s = 40;            ///< process TCP speed (0 = use sample_time_s)
  /// Time per rim interval (0 = use speed_mm_s): the process speed is then the length of the
  /// TCP's real path round the loop over (rim intervals x sample_time_s), so the loop takes rim
  /// intervals x sample_time_s (the paper: 146 x 0.1 s) and the speed stays constant although
  /// the intervals differ slightly.
  double sample_time_s = 0;
  double approach_mm = 30;           ///< lead-in and lead-out along the tool axis (0 = none)
  double approach_speed_mm_s = 50;   ///< speed the programs give the lead-in and lead-out moves
  double overlap_mm = 0;             ///< past the start point, for a closed bead
  /// Peak TCP acceleration (mm/s^2) of the run-up from rest to process speed, along the loop
  /// before P0, and of the run-out after the last process point back to rest. The run-up length
  /// follows: pi v^2 / (4 ramp_accel_mm_s2), rounded up to whole chords of the loop. A local
  /// slow-down (where a joint limit binds) from v to c blends in and out at the same peak
  /// acceleration, over pi (v^2 - c^2) / (4 ramp_accel_mm_s2) either side.
  double ramp_accel_mm_s2 = 20;
  void validate() const;
};

template <typename Self, typename Visitor>
  requires std::same_as<std::remove_const_t<Self>, TrajectoryOptions>
void visit_fields(Self& o, Visitor& v) {
  using options::Range;
  const Range positive_or_zero{0, options::kInf, true, false, true};
  v.number({"speed_mm_s", "mm/s", "process TCP speed (0 = use sample_time_s)"}, o.speed_mm_s, positive_or_zero);
  v.number({"sample_time_s", "s", "time per process interval, the paper's 0.1 s (0 = use speed_mm_s); sets the speed from the loop's length"}, o.sample_time_s, positive_or_zero);
  v.number({"approach_mm", "mm", "lead-in and lead-out distance along the tool axis (0 = none)"}, o.approach_mm, options::kNonNegative);
  v.number({"approach_speed_mm_s", "mm/s", "speed of the lead-in and lead-out moves"}, o.approach_speed_mm_s, options::kPositive);
  v.number({"overlap_mm", "mm", "distance past the start point, for a closed bead; less than the loop"}, o.overlap_mm, options::kNonNegative);
  v.number({"ramp_accel_mm_s2", "mm/s^2", "peak TCP acceleration of the run-up and run-out; also how gently a slow-down blends in"}, o.ramp_accel_mm_s2, options::kPositive);
}

enum class Segment { approach, process, retract };
const char* to_string(Segment segment) noexcept;

struct TrajectoryPoint {
  Segment segment = Segment::process;
  double t = 0;                       ///< s, 0 at the first row
  Eigen::Isometry3d T_base_tcp = Eigen::Isometry3d::Identity();
  Joints q{};
  /// The reference's joint velocity (rad/s) and acceleration (rad/s^2) at this row; zero at the
  /// rows where the motion rests (see interpolate_joints). A hand-made trajectory that leaves
  /// them zero stops at every row.
  Joints dq{};
  Joints ddq{};
};

/// A stretch of the process segment slowed below the target speed because a joint limit binds.
struct SlowDown {
  std::size_t first_row = 0;      ///< rows (indices into Trajectory::points) below the target
  std::size_t last_row = 0;
  double from_mm = 0, to_mm = 0;  ///< arc length along the process segment from P0, mm
  double min_speed_mm_s = 0;      ///< slowest TCP speed in the stretch
  int joint = 0;                  ///< 1-based joint whose limit sets the slowest speed
  std::string limit;              ///< "speed" or "acceleration"
};

struct Trajectory {
  std::vector<TrajectoryPoint> points;  ///< every programmed point, in order
  double duration_s = 0;                ///< process segment
  double total_s = 0;                   ///< with approach and retract
  double target_speed_mm_s = 0;         ///< process speed asked for (speed_mm_s or from sample_time_s)
  double tcp_speed_mm_s = 0;            ///< mean over the process segment (FK at 1 kHz)
  double tcp_speed_min_mm_s = 0;        ///< slowest and fastest 1 ms interval of the process
  double tcp_speed_max_mm_s = 0;
  /// Share of the process segment's path length (FK at 1 kHz) run within 5 % of the target
  /// speed, the slow-downs' stretches (their blends included) counted as uneven: 1 = even bead.
  double even_speed_share = 0;
  /// Largest |joint velocity| / max_speed and |joint acceleration| / max_accel of the reference
  /// (sampled at 1 kHz and at every row) over the whole motion, after any slow-down.
  double max_joint_speed_ratio = 0;
  double max_joint_accel_ratio = 0;
  /// The same ratios at constant process speed before any slow-down (what the speed asked for
  /// would need); above 1 the speed was lowered locally, listed in slowdowns.
  double required_joint_speed_ratio = 0;
  double required_joint_accel_ratio = 0;
  std::vector<SlowDown> slowdowns;
  double ramp_mm = 0;                   ///< run-up (before P0) and run-out lengths along the TCP path
  double ramp_s = 0;                    ///< time of the run-up from rest to process speed
  /// Largest distance of the reference TCP (the smooth curve the simulation follows) from the
  /// straight moves between process rows that the programs command: the chord sagitta.
  double max_chord_deviation_mm = 0;
  std::vector<std::string> warnings;
};

/// Time the closed process loop for constant TCP speed, with a smooth start and stop.
/// `path` holds the process poses (first point not repeated), solved on one branch.
///
/// Rows (each one programmed point, in order):
///   approach start      R0 backed off approach_mm along -tool z      (approach; at rest)
///   R0                  the loop ramp_mm before P0                   (approach; at rest)
///   run-up rows         the loop's own points from R0 up to P0      (approach; accelerating)
///   P0 .. P(n-1), P0    the loop, closed                            (process)
///   overlap rows        P1, P2, ... and a last one interpolated so the overlap is exactly
///                       overlap_mm                                  (process)
///   run-out rows        the loop's points on past the last process row, up to R1 (retract)
///   R1                  ramp_mm past the last process row            (retract; at rest)
///   retract end         R1 backed off approach_mm                    (retract; at rest)
/// With approach_mm = 0 the approach start and retract end rows are left out.
///
/// Timing: between rest rows the joints follow q(t) = Q(s(t)): the TCP's path is a C2 cubic
/// spline of its position through the rows' positions (over their chord length), so it strays
/// from each chord only by that spline's sagitta, with the orientation of a C2 cubic spline of
/// the rows' joints; Q solves that path's poses on the branch, nearest to the joint spline, and
/// s is the TCP's arc length along the path, so that ds/dt is the TCP's real speed; s(t) a time
/// law: a run-up whose speed rises as (1 - cos) from rest to the process speed with zero
/// acceleration at both ends, the process speed, the mirrored run-out. The process speed with
/// sample_time_s is the real path's length round the loop over (rim intervals x sample_time_s).
/// Where the process speed would need more than 95 % of a joint's speed or acceleration limit,
/// the speed is lowered there, below every such cap, each blended in and out with a peak
/// tangential acceleration of ramp_accel_mm_s2 (so a shallow dip is short, a deep one long), and
/// the stretch listed in slowdowns. The approach and retract moves take approach_mm /
/// approach_speed_mm_s (longer if a joint limit needs it), rest to rest.
/// Rows carry the resulting q, dq, ddq (dq and ddq a least-squares fit that makes the quintics
/// of interpolate_joints follow the planned joints and speed between the rows, or the law's own
/// derivatives where the fitted ones would pass a joint limit). Where the reference's TCP speed
/// still strays beyond 5 % of the target outside the slow-downs (sharp corners), a warning says
/// over how much of the path. Joints of rows the loop does not provide (closing P0, the last
/// overlap row, approach start, retract end): the IK solution nearest to the neighbouring row,
/// followed along the move in 1 mm steps so that a branch change on the way is caught.
/// Throws std::runtime_error when an added row cannot be reached on the branch or within limits.
Trajectory plan_trajectory(const JointPath& path, const Robot& robot, const Cell& cell,
                           const TrajectoryOptions& options);

/// The reference plan_trajectory builds: along the TCP's real path (the position spline and the
/// joints that follow it, what plan_trajectory does), or the joint spline timed over the chords
/// between the rows (the timing before issue 16, whose TCP strays from the chords and from the
/// target speed where the joints step by several degrees; kept as the bench's baseline).
enum class TimingBasis { real_path, chords };
namespace detail {
Trajectory plan_trajectory(const JointPath& path, const Robot& robot, const Cell& cell,
                           const TrajectoryOptions& options, TimingBasis basis);
}  // namespace detail

/// The joint reference at time t, as simulate_tracking follows it and as the TCP speed is
/// measured: between rows i and i+1 the quintic polynomial that matches q, dq and ddq of both
/// rows (C2 across rows; it reproduces the planned time law to the order of the row spacing to
/// the sixth power). Clamped to the first/last row outside [first t, last t], with zero velocity
/// and acceleration there. q in rad, dq in rad/s, ddq in rad/s^2.
struct JointReference {
  Joints q{};
  Joints dq{};
  Joints ddq{};
};
JointReference interpolate_joints(const Trajectory& trajectory, double t) noexcept;

/// The model the tracking simulation drives (see simulate_tracking).
enum class Plant { double_integrator, rigid_body };
inline constexpr options::Choices<Plant, 2> kPlants{
    {{Plant::double_integrator, "double_integrator"}, {Plant::rigid_body, "rigid_body"}}};
constexpr std::string_view to_string(Plant p) noexcept { return options::name_of(kPlants, p); }

struct SimulateOptions {
  Plant plant = Plant::double_integrator;
  double step_s = 0.001;                                   ///< fixed RK4 step
  Joints kp{3500, 4000, 3900, 4000, 3500, 3500};           ///< Table 1 of the seed paper
  Joints ki{150, 180, 170, 200, 150, 150};
  Joints kd{1000, 1100, 900, 1000, 900, 900};
  double filter_n = 1000;                                  ///< 1/tau_f, 1/s (see PAPER.md)
  /// Add the reference's inverse dynamics to the controller output (acceleration feed-forward
  /// on the double integrator; M(q) q'' + C(q, q') q' + g(q) of the reference on the rigid body).
  /// The D term acts on the velocity error, so the reference velocity is fed forward through Kd
  /// either way. The paper has no feed-forward.
  bool feedforward = false;
  /// Start at rest on the first process row with the reference already moving at process speed
  /// (the paper's start, a velocity step), instead of following the run-up from rest.
  bool paper_start = false;
  double settle_fraction = 0.05;   ///< settled once the error stays below this fraction of its peak
  double record_period_s = 0.01;   ///< spacing of TrackingResult::samples
  void validate() const;
};

template <typename Self, typename Visitor>
  requires std::same_as<std::remove_const_t<Self>, SimulateOptions>
void visit_fields(Self& o, Visitor& v) {
  using options::Range;
  const options::ListShape six{6};
  v.choice({"plant", "", "double_integrator (unit inertia per joint) or rigid_body (the arm's own inertia and gravity)"}, o.plant, kPlants);
  // The filter poles near -500 +- 866j /s need a step of 1 ms or less.
  v.number({"step_s", "s", "RK4 step; split further when the plant needs it"}, o.step_s, Range{0, 0.001, true});
  v.numbers({"kp", "1/s^2", "proportional gains per joint (paper Table 1; N m/rad on the rigid body)"}, o.kp, six, options::kPositive);
  v.numbers({"ki", "1/s^3", "integral gains per joint"}, o.ki, six, options::kNonNegative);
  v.numbers({"kd", "1/s", "derivative gains per joint"}, o.kd, six, options::kPositive);
  v.number({"filter_n", "1/s", "filter coefficient N = 1/tau_f"}, o.filter_n, options::kPositive);
  v.flag({"feedforward", "", "add the reference's inverse dynamics (not in the paper)"}, o.feedforward);
  v.flag({"paper_start", "", "start at rest on the first process row with the reference at full speed"}, o.paper_start);
  v.number({"settle_fraction", "", "settled when the error stays below this fraction of its peak"}, o.settle_fraction, Range{0, 1, true, true});
  v.number({"record_period_s", "s", "spacing of the recorded samples"}, o.record_period_s, options::kPositive);
}

struct TrackingSample {
  double t = 0;
  Joints q_ref{}, q_sim{};
  Eigen::Vector3d planned_tcp_mm = Eigen::Vector3d::Zero();     ///< FK of q_ref, base frame
  Eigen::Vector3d position_error_mm = Eigen::Vector3d::Zero();  ///< simulated - planned, base
  double orientation_error_deg = 0;                             ///< angle between tool axes
  /// The paper's view: angle between the simulated tool axis and the plane normal to the planned
  /// tool axis (the surface's tangent plane when frames have no lead or tilt), 90 = on target.
  double tool_plane_angle_deg = 90;
  bool process = false;                                         ///< inside the process segment
};

struct TrackingResult {
  std::string controller = "pid";
  std::string plant;
  bool feedforward = false;
  bool paper_start = false;
  std::vector<TrackingSample> samples;   ///< decimated record for dumps and plots
  // Over the process segment, at every integration step:
  double max_position_error_mm = 0;      ///< |simulated TCP - planned TCP|
  double rms_position_error_mm = 0;
  Eigen::Vector3d max_position_error_xyz_mm = Eigen::Vector3d::Zero();  ///< per base axis, |.|
  Eigen::Vector3d rms_position_error_xyz_mm = Eigen::Vector3d::Zero();
  double max_orientation_error_deg = 0;  ///< angle between simulated and planned tool axes
  double rms_orientation_error_deg = 0;
  double min_tool_plane_angle_deg = 90;  ///< the paper's view: 90 - max_orientation_error_deg
  double peak_time_s = 0;                ///< when the position error peaks, from the process start
  /// When the position error last falls below settle_fraction of its peak, from the process
  /// start (0 when it never rises above it again after the start).
  double settle_time_s = 0;
  /// With paper_start: the start transient alone, the difference between this run's TCP error
  /// and that of the same reference followed from the smooth run-up (the tracking is linear in
  /// the joints, so the difference is the response to the velocity step): its peak, and when it
  /// last falls below settle_fraction of that peak, from the process start. 0 without paper_start.
  double start_transient_peak_mm = 0;
  double start_transient_settle_s = 0;
  double step_s = 0;                     ///< the integration step used (step_s / substeps)
  std::vector<std::string> warnings;
};

/// The paper's controller per joint, U/E = (Kp + Ki/s + Kd s) / (tau_f s + 1) with
/// tau_f = 1 / filter_n, on the plant named by options.plant:
/// - "double_integrator": unit inertia per joint, q'' = u (no gravity, no coupling);
/// - "rigid_body": M(q) q'' + C(q, q') q' + g(q) = u, the arm's own inertia (link masses and
///   inertias plus reflected motor inertia from Robot::links, recursive Newton-Euler, see
///   rigid_body_inverse_dynamics) and gravity; u in N m, so the paper's gains act as N m/rad.
///   The arm holds its first pose at the start (the integral term carries gravity).
/// Fixed-step RK4 from rest on the first row (the first process row with paper_start) to the last
/// row's time; the reference (and its velocity for the D term) is interpolate_joints. When the
/// plant's fastest closed-loop poles need it (rigid body with light wrist links), each step is
/// split into equal substeps. Errors compare the simulated TCP (FK(q_sim) * T_flange_tcp) with
/// the planned one (FK(q_ref) * T_flange_tcp), every step, over the process segment.
/// Throws std::runtime_error when the plant cannot be built (no link masses) or the integration
/// diverges.
TrackingResult simulate_tracking(const Trajectory& trajectory, const Robot& robot,
                                 const Cell& cell, const SimulateOptions& options);

/// Joint torques (N m, robot joints) of the rigid-body model for robot joints q (rad), velocities
/// dq (rad/s) and accelerations ddq (rad/s^2): recursive Newton-Euler over the OPW chain with the
/// link masses, centres of mass and inertias of Robot::links plus each joint's armature, and
/// gravity along -z of the base (9.80665 m/s^2). Throws std::runtime_error when the robot has no
/// link masses or is not an OPW arm.
Joints rigid_body_inverse_dynamics(const Robot& robot, const Joints& q, const Joints& dq,
                                   const Joints& ddq);
/// The joint-space mass matrix M(q) of the same model (kg m^2), robot joints.
Eigen::Matrix<double, 6, 6> rigid_body_mass_matrix(const Robot& robot, const Joints& q);

}  // namespace solepath::kinematics
