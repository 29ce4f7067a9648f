// The failure of solve_ik as one message: IkFailureInfo::message and the IkFailure exception.
// Every text that solve_ik's failures print is written here, and only here.
#include <algorithm>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "number.hpp"
#include "solepath/kinematics/stages.hpp"

namespace solepath::kinematics {

namespace {

using detail::number;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// "3, 7..9, 12" - runs of neighbouring poses as ranges, at most six entries.
std::string pose_list(const std::vector<int>& poses) {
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

// The name of an unreachable pose's reason in the message, which groups poses by it.
std::string unreachable_kind(IkFailureReason reason) {
  switch (reason) {
    case IkFailureReason::out_of_reach: return "out of reach";
    case IkFailureReason::joint_limits: return "joint limits";
    case IkFailureReason::no_axis: return "gun body";
    default: return "wrist singularity";
  }
}

// What the message says in parentheses after an unreachable pose's kind.
std::string unreachable_details(const PoseFailure& f, const IkFailureInfo& info) {
  switch (f.reason) {
    case IkFailureReason::out_of_reach: return "no inverse kinematics solution";
    case IkFailureReason::joint_limits:
      return "closest: " + configuration_name(f.configuration) + " with joint " +
             std::to_string(f.joint + 1) + " at " + number(f.joint_rad * kRadToDeg) +
             " deg, range " + number(f.lower_rad * kRadToDeg) + ".." +
             number(f.upper_rad * kRadToDeg) + " deg";
    case IkFailureReason::no_axis:
      return "every tool axis within the tolerance makes the gun's body meet the part";
    default:
      return "the best solution inside the limits has its wrist " +
             number(f.wrist_rad * kRadToDeg) + " deg from it, wrist_margin_deg = " +
             number(info.wrist_margin_rad * kRadToDeg);
  }
}

std::string unreachable_message(const IkFailureInfo& info) {
  const std::vector<PoseFailure>& failing = info.unreachable;
  if (failing.size() == 1) {
    const PoseFailure& f = failing.front();
    return "pose " + std::to_string(f.pose) + " (of " + std::to_string(info.pose_count) +
           ") cannot be reached: " + unreachable_kind(f.reason) + " (" +
           unreachable_details(f, info) + ")";
  }
  // One group per reason, in the order the reasons first occur; the details are those of the
  // group's first pose.
  struct Group {
    const PoseFailure* first;
    std::vector<int> poses;
  };
  std::vector<Group> groups;
  for (const PoseFailure& f : failing) {
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const Group& g) { return g.first->reason == f.reason; });
    if (it == groups.end()) groups.push_back({&f, {f.pose}});
    else it->poses.push_back(f.pose);
  }
  std::string message = std::to_string(failing.size()) + " of " +
                        std::to_string(info.pose_count) + " poses cannot be reached:";
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const Group& group = groups[g];
    message += (g ? "; " : " ") + std::string(group.poses.size() > 1 ? "poses " : "pose ") +
               pose_list(group.poses) + ": " + unreachable_kind(group.first->reason) +
               " (pose " + std::to_string(group.poses[0]) + ": " +
               unreachable_details(*group.first, info) + ")";
  }
  return message;
}

// "60 deg, 6 x max_step_deg = 10": the step the search allows between input poses.
std::string search_bound(const IkFailureInfo& info) {
  return number(info.search_step_deg) + " deg, " +
         number(info.max_step_deg > 0 ? info.search_step_deg / info.max_step_deg : 0) +
         " x max_step_deg = " + number(info.max_step_deg);
}

std::string closing_message(const IkFailureInfo& info) {
  const PoseFailure& f = info.branch_end;
  return "closing the loop from pose " + std::to_string(f.pose) +
         " back to pose 0 fails on every continuous branch: the smallest closing step moves "
         "joint " +
         std::to_string(f.joint + 1) + " by " + number(f.step_rad * kRadToDeg) +
         " deg (the search allows " + search_bound(info) + ") or leaves its range";
}

std::string branch_end_message(const IkFailureInfo& info) {
  const PoseFailure& f = info.branch_end;
  std::string why;
  switch (f.reason) {
    case IkFailureReason::discontinuous:
      return "the move into pose " + std::to_string(f.pose) + " (of " +
             std::to_string(info.pose_count) +
             ") jumps on every continuous branch tried: halving the step does not shrink the "
             "joints' change (a branch change, or the wrist singularity on the way)";
    case IkFailureReason::joint_range:
      why = "joint limits: joint " + std::to_string(f.joint + 1) +
            " would have to sweep beyond its range to get there";
      break;
    case IkFailureReason::step_too_large:
      why = "step: every continuation inside the limits moves joint " +
            std::to_string(f.joint + 1) + " by " + number(f.step_rad * kRadToDeg) +
            " deg or more, more than the search allows (" + search_bound(info) + ")";
      break;
    default:
      why = "no solution of this configuration inside the limits and the wrist margin";
  }
  return "pose " + std::to_string(f.pose) + " (of " + std::to_string(info.pose_count) +
         ") is not reached on any continuous branch: " + why +
         " (the branch that got furthest is " + configuration_name(f.configuration) + ")";
}

}  // namespace

std::string IkFailureInfo::message() const {
  if (!unreachable.empty()) return unreachable_message(*this);
  if (branch_end.reason == IkFailureReason::closing_step) return closing_message(*this);
  return branch_end_message(*this);
}

IkFailure::IkFailure(IkFailureInfo info)
    : std::runtime_error(info.message()),
      info_(std::make_shared<const IkFailureInfo>(std::move(info))) {}

}  // namespace solepath::kinematics
