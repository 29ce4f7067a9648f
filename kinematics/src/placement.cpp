// Placement of the part in the cell (cell.part_pose: auto), see placement.hpp.
//
// The full branch search costs milliseconds per placement, so the grid is scored by a cheaper
// bound: on a subset of the poses and spin samples, per configuration, the worst over the poses
// of the best clearance some spin sample reaches (continuity between poses is not checked there).
// Only the refined best candidates are solved in full.
#include "solepath/kinematics/placement.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "branch.hpp"
#include "number.hpp"

namespace solepath::kinematics {

namespace {

using detail::number;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

// Grid and search sizes: about 1250 cheap scores on a subset of the poses, 6 refinements scored
// on every pose, and 6 full solves: under a second for the paper's 146 poses.
constexpr int kRadii = 8;
constexpr int kAzimuths = 13;
constexpr int kTurns = 12;            // rotations about z, every 30 deg
constexpr int kScoredPoses = 24;      // poses scored per candidate
constexpr int kScoredSpins = 12;      // spin samples per scored pose when the spin is free
constexpr int kRefined = 6;           // grid cells refined and solved in full
constexpr int kRefineHalvings = 4;
constexpr int kRefineBatches = 4;     // batches of kRefined cells tried while every one fails

struct Candidate {
  double r = 0, alpha = 0, theta = 0;
  double score = -std::numeric_limits<double>::infinity();
};

/// Horizontal reach of the tool centre with the tool pointing down, mm (an upper bound).
double reach_mm(const Robot& robot, const Cell& cell) {
  const double tool = cell.T_flange_tcp.translation().head<2>().norm();
  if (robot.kinematic_class == KinematicClass::ur) {
    return std::abs(robot.ur.a2) + std::abs(robot.ur.a3) + std::abs(robot.ur.d5) + tool;
  }
  const OpwParameters& p = robot.opw;
  return std::abs(p.a1) + p.c2 + std::hypot(p.a2, p.c3) + std::abs(p.b) + tool;
}

class Search {
 public:
  Search(const std::vector<Eigen::Isometry3d>& T_part_tcp, double part_bottom_z_mm,
         const Robot& robot, const Cell& cell, const IkOptions& ik_options, Spin spin,
         double table_z_mm)
      : poses_(T_part_tcp), robot_(robot), T_tcp_flange_(cell.T_flange_tcp.inverse()),
        z_(table_z_mm - part_bottom_z_mm),
        margin_(ik_options.wrist_margin_deg * kDeg) {
    centre_.setZero();
    for (const auto& T : poses_) centre_ += T.translation().head<2>();
    centre_ /= double(poses_.size());
    const int n = int(poses_.size());
    const int m = std::min(n, kScoredPoses);
    for (int i = 0; i < m; ++i) subset_.push_back(int(std::size_t(i) * n / m));
    for (int i = 0; i < n; ++i) all_.push_back(i);
    spins_ = spin == Spin::free ? kScoredSpins : 1;
  }

  Eigen::Isometry3d T_base_part(const Candidate& c) const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(c.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d target(c.r * std::cos(c.alpha), c.r * std::sin(c.alpha), z_);
    T.translation() = target - T.linear() * Eigen::Vector3d(centre_.x(), centre_.y(), 0);
    return T;
  }

  /// The cheap score: > 0 the bound on the clearance; <= 0 minus the fraction of scored poses no
  /// configuration serves.
  double score(Candidate& c) {
    evaluated_.fetch_add(1, std::memory_order_relaxed);
    const std::vector<int>& scored_ = all_poses_ ? all_ : subset_;
    const Eigen::Isometry3d T_base = T_base_part(c);
    std::array<double, 8> worst;
    worst.fill(std::numeric_limits<double>::infinity());
    int unserved = 0;
    for (int i : scored_) {
      std::array<double, 8> best;
      best.fill(-1);
      const Eigen::Isometry3d T = T_base * poses_[i];
      for (int k = 0; k < spins_; ++k) {
        Eigen::Isometry3d Tk = T;
        Tk.linear() = T.linear() * Eigen::AngleAxisd(2 * kPi * k / spins_, Eigen::Vector3d::UnitZ())
                                       .toRotationMatrix();
        const auto solutions = inverse_kinematics(robot_, Tk * T_tcp_flange_);
        for (int s = 0; s < 8; ++s) {
          const detail::Candidate judged = detail::judge(robot_, solutions[s], margin_);
          if (judged.ok) best[s] = std::max(best[s], judged.clearance);
        }
      }
      bool served = false;
      for (int s = 0; s < 8; ++s) {
        worst[s] = std::min(worst[s], best[s]);
        served = served || best[s] >= 0;
      }
      unserved += !served;
    }
    if (unserved > 0) return c.score = -double(unserved) / double(scored_.size());
    c.score = -1;
    for (double w : worst) c.score = std::max(c.score, w);
    return c.score;
  }

  /// Compass search from c over (r, alpha, theta) with the given first steps.
  Candidate refine(Candidate c, double dr, double dalpha, double dtheta, double r_max,
                   double alpha_max) {
    for (int h = 0; h < kRefineHalvings; ++h) {
      bool moved = true;
      while (moved) {
        moved = false;
        const double steps[3] = {dr, dalpha, dtheta};
        for (int axis = 0; axis < 3; ++axis) {
          for (double sign : {1.0, -1.0}) {
            Candidate t = c;
            double* value = axis == 0 ? &t.r : (axis == 1 ? &t.alpha : &t.theta);
            *value += sign * steps[axis];
            if (t.r < 0 || t.r > r_max || std::abs(t.alpha) > alpha_max) continue;
            if (score(t) > c.score + 1e-9) {
              c = t;
              moved = true;
            }
          }
        }
      }
      dr /= 2;
      dalpha /= 2;
      dtheta /= 2;
    }
    return c;
  }

  int evaluated() const { return evaluated_.load(); }
  /// Score every pose from now on (refinement), not the grid's subset.
  void score_all_poses() { all_poses_ = true; }

 private:
  const std::vector<Eigen::Isometry3d>& poses_;
  const Robot& robot_;
  Eigen::Isometry3d T_tcp_flange_;
  double z_;
  double margin_;
  Eigen::Vector2d centre_;
  std::vector<int> subset_, all_;  // the poses scored on the grid, and in refinement
  bool all_poses_ = false;
  int spins_ = 1;
  std::atomic<int> evaluated_{0};  // score() runs on several threads
};

}  // namespace

void PlacementOptions::validate() const { options::check_fields(*this); }

Placement place_part(const std::vector<Eigen::Isometry3d>& T_part_tcp, double part_bottom_z_mm,
                     const Robot& robot, const Cell& cell, const IkOptions& ik_options,
                     Spin spin, const PlacementOptions& options,
                     const std::vector<std::vector<AxisChoice>>& axes) {
  options.validate();
  ik_options.validate();
  robot.validate();
  if (T_part_tcp.empty()) throw std::runtime_error("no poses to place");
  if (!std::isfinite(part_bottom_z_mm)) {
    throw std::runtime_error("the part's lowest point is not finite");
  }
  Search search(T_part_tcp, part_bottom_z_mm, robot, cell, ik_options, spin, options.table_z_mm);

  const double r_max = reach_mm(robot, cell);
  const double alpha_max = options.azimuth_range_deg * kDeg;
  const double dr = r_max / kRadii;
  const double dalpha = kAzimuths > 1 ? 2 * alpha_max / (kAzimuths - 1) : 0;
  const double dtheta = 2 * kPi / kTurns;
  // Every candidate is scored on its own and the results are reduced in a fixed order, so the
  // parallel loops (TBB) choose exactly what a sequential search would.
  std::vector<Candidate> grid(std::size_t{kRadii} * kAzimuths * kTurns);
  tbb::parallel_for(std::size_t{0}, grid.size(), [&](std::size_t i) {
    const auto a = int(i / (kAzimuths * kTurns)), b = int(i / kTurns % kAzimuths),
               c = int(i % kTurns);
    Candidate& candidate = grid[i];
    candidate.r = (a + 0.5) * dr;
    candidate.alpha = -alpha_max + b * dalpha;
    candidate.theta = c * dtheta;
    search.score(candidate);
  });
  std::stable_sort(grid.begin(), grid.end(),
                   [](const Candidate& x, const Candidate& y) { return x.score > y.score; });

  struct Refined {
    Eigen::Isometry3d T_base_part = Eigen::Isometry3d::Identity();
    std::optional<JointPath> path;
    std::string error;
  };
  // The cheap score does not check continuity between poses, so on a hard path (a large sole
  // for a small arm) every one of the best few cells can still fail the full solve; then the
  // next few are tried, up to kRefineBatches batches, in the score's order.
  const int cells = std::min<int>(kRefined * kRefineBatches, int(grid.size()));
  std::vector<Refined> results;
  search.score_all_poses();
  for (int batch_start = 0; batch_start < cells; batch_start += kRefined) {
    const int batch = std::min(kRefined, cells - batch_start);
    const std::size_t offset = results.size();
    results.resize(offset + static_cast<std::size_t>(batch));
    tbb::parallel_for(0, batch, [&](int b) {
      const int i = batch_start + b;
      Refined& out = results[offset + static_cast<std::size_t>(b)];
      search.score(grid[i]);  // on every pose now
      const Candidate c = search.refine(grid[i], dr / 2, dalpha / 2, dtheta / 2, r_max, alpha_max);
      if (c.score < 0) {  // even the cheap bound fails somewhere
        out.error = "every configuration misses " + number(-100 * c.score) + " % of the poses";
        return;
      }
      Cell placed = cell;
      placed.T_base_part = search.T_base_part(c);
      out.T_base_part = placed.T_base_part;
      try {
        out.path = solve_ik(T_part_tcp, robot, placed, ik_options, spin, axes);
      } catch (const std::runtime_error& e) {
        out.error = e.what();
      }
    });
    if (std::any_of(results.begin(), results.end(), [](const Refined& r) { return r.path; })) break;
  }
  Placement best;
  best.clearance = -1;
  std::string first_error;  // of the best-scored candidate that failed
  for (Refined& r : results) {
    if (!r.path) {
      if (first_error.empty()) first_error = r.error;
      continue;
    }
    if (r.path->min_clearance > best.clearance) {
      best.T_base_part = r.T_base_part;
      best.clearance = r.path->min_clearance;
      best.path = std::move(*r.path);
    }
  }
  best.evaluated = search.evaluated();
  if (best.clearance < 0) {
    throw std::runtime_error(
        "placement: no place on the table (table_z_mm = " + number(options.table_z_mm) +
        ", within " + number(options.azimuth_range_deg) + " deg of the base x axis) serves every "
        "pose on one branch" +
        (first_error.empty() ? std::string() : " (best candidate: " + first_error + ")"));
  }
  return best;
}

}  // namespace solepath::kinematics
