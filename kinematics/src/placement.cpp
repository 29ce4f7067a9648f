// Placement of the part in the cell (cell.part_pose: auto), see placement.hpp.
//
// The full branch search costs milliseconds per placement, so the grid is scored by a cheaper
// bound, the candidate margin: on a subset of the poses and spin samples, per configuration, the
// worst over the poses of the best clearance some spin sample reaches (continuity between poses
// is not checked there). Only the refined best candidates are solved in full.
//
// Most of the time goes into the candidate margin, and most candidates lose: a grid cell that
// cannot enter the best cells, a compass step that does not improve. The margin is a minimum over
// the poses, so once every configuration's running minimum is below what the candidate must beat
// it can only lose, and the rest of its poses is skipped; likewise, within a pose, the spin
// samples stop once no configuration can lower its minimum there any more. A dropped candidate
// keeps the upper bound it had reached, below the bar, so the cells kept, the compass moves and
// the placement are those of the exhaustive search (place_part_exhaustive, the bench baseline).
// The grid is scored in chunks so the bar (the score of the last cell kept so far) is known to
// every thread of a chunk and the result does not depend on the thread count.
#include "solepath/kinematics/placement.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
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
constexpr double kInf = std::numeric_limits<double>::infinity();

// Grid and search sizes: about 1250 cheap scores per table height on a subset of the poses, 6
// refinements scored on every pose, and 6 full solves.
constexpr int kRadii = 8;
constexpr int kAzimuths = 13;
constexpr int kTurns = 12;            // rotations about z, every 30 deg
constexpr int kHeights = 3;           // table heights of the grid when cell.table_z_mm is auto
constexpr int kFallbackHeights = 5;   // fixed heights searched when the auto search serves none
constexpr int kScoredPoses = 24;      // poses scored per candidate
constexpr int kScoredSpins = 12;      // spin samples per scored pose when the spin is free
constexpr int kRefined = 6;           // grid cells refined and solved in full
constexpr int kRefineHalvings = 4;
constexpr int kRefineBatches = 4;     // batches of kRefined cells tried while every one fails
constexpr int kKept = kRefined * kRefineBatches;  // grid cells the refinement may need
constexpr std::size_t kGridChunk = 64;            // grid cells scored between raises of the bar
constexpr double kImprovement = 1e-9;             // a compass step must gain more than this

struct Candidate {
  double r = 0, alpha = 0, theta = 0;
  double table_z = 0;  // the table's height in the base frame
  double score = -kInf;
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

/// The indices 0..n-1 in an order that spreads the first ones round the loop (the golden-ratio
/// sequence): a candidate that fails somewhere on the rim is caught after few poses.
std::vector<int> spread_order(int n) {
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  const double phi = (std::sqrt(5.0) - 1) / 2;
  std::vector<double> key(n);
  for (int i = 0; i < n; ++i) key[i] = std::fmod(i * phi, 1.0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
  return order;
}

class Search {
 public:
  /// `early_exit` false: every candidate is scored on all its poses and spin samples (the
  /// baseline).
  Search(const std::vector<Eigen::Isometry3d>& T_part_tcp, double part_bottom_z_mm,
         const Robot& robot, const Cell& cell, const IkOptions& ik_options, Spin spin,
         bool early_exit)
      : poses_(T_part_tcp), robot_(robot), T_tcp_flange_(cell.T_flange_tcp.inverse()),
        bottom_(part_bottom_z_mm), margin_(ik_options.wrist_margin_deg * kDeg),
        early_exit_(early_exit) {
    centre_.setZero();
    for (const auto& T : poses_) centre_ += T.translation().head<2>();
    centre_ /= double(poses_.size());
    const int n = int(poses_.size());
    const int m = std::min(n, kScoredPoses);
    for (int i = 0; i < m; ++i) subset_.push_back(int(std::size_t(i) * n / m));
    for (int i = 0; i < n; ++i) all_.push_back(i);
    if (early_exit_) {
      const std::vector<int> subset_order = spread_order(m), all_order = spread_order(n);
      std::vector<int> reordered;
      for (int i : subset_order) reordered.push_back(subset_[i]);
      subset_ = reordered;
      all_ = all_order;
    }
    spins_ = spin == Spin::free ? kScoredSpins : 1;
  }

  Eigen::Isometry3d T_base_part(const Candidate& c) const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(c.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d target(c.r * std::cos(c.alpha), c.r * std::sin(c.alpha),
                                 c.table_z - bottom_);
    T.translation() = target - T.linear() * Eigen::Vector3d(centre_.x(), centre_.y(), 0);
    return T;
  }

  /// The placement margin of a candidate, the cheap score: > 0 the bound on the clearance
  /// (per configuration the worst over the scored poses of the best clearance a spin sample
  /// reaches, the best configuration's); <= 0 minus the fraction of scored poses no
  /// configuration serves (-1 when each is served but no one configuration serves all).
  /// With early exit, scoring stops once the result is known to be below `bar`; the score is
  /// then an upper bound below `bar`. `order` gives the poses in the order they are scored
  /// (nullptr: the search's own); `critical`, when given, receives per scored pose the best
  /// clearance the leading configuration reached there (for the next candidate's order).
  double candidate_margin(Candidate& c, double bar = -kInf, const std::vector<int>* order = nullptr,
                          std::vector<double>* critical = nullptr) {
    evaluated_.fetch_add(1, std::memory_order_relaxed);
    const std::vector<int>& scored = order ? *order : (all_poses_ ? all_ : subset_);
    const double unserved_step = 1.0 / double(scored.size());
    const Eigen::Isometry3d T_base = T_base_part(c);
    std::array<double, 8> worst;
    worst.fill(kInf);
    std::vector<std::array<double, 8>> per_pose;
    if (critical) per_pose.resize(scored.size());
    int unserved = 0;
    int first_spin = 0;
    for (std::size_t p = 0; p < scored.size(); ++p) {
      if (early_exit_ && p > 0) {
        // What the candidate can still reach: fewer served poses only lower it.
        double bound = -unserved_step * unserved;
        if (unserved == 0) {
          bound = -unserved_step;
          for (double w : worst) bound = std::max(bound, w);
        }
        if (bound < bar) return c.score = bound;
      }
      std::array<double, 8> best;
      best.fill(-1);
      const Eigen::Isometry3d T = T_base * poses_[scored[p]];
      int best_spin = first_spin;
      double best_value = -1;
      for (int step = 0; step < spins_; ++step) {
        const int k = (first_spin + step) % spins_;
        Eigen::Isometry3d Tk = T;
        Tk.linear() = T.linear() * Eigen::AngleAxisd(2 * kPi * k / spins_, Eigen::Vector3d::UnitZ())
                                       .toRotationMatrix();
        const auto solutions = inverse_kinematics(robot_, Tk * T_tcp_flange_);
        for (int s = 0; s < 8; ++s) {
          const detail::Candidate judged = detail::judge(robot_, solutions[s], margin_);
          if (!judged.ok) continue;
          best[s] = std::max(best[s], judged.clearance);
          if (early_exit_ && judged.clearance > best_value) {
            best_value = judged.clearance;
            best_spin = k;
          }
        }
        // The pose can lower no configuration's running minimum any more, and it is served:
        // further spins change nothing that can still decide.
        if (early_exit_ && best_value >= 0) {
          bool settled = true;
          for (int s = 0; s < 8 && settled; ++s) {
            settled = worst[s] < bar || best[s] >= worst[s];
          }
          if (settled) break;
        }
      }
      first_spin = best_spin;
      bool served = false;
      for (int s = 0; s < 8; ++s) {
        worst[s] = std::min(worst[s], best[s]);
        served = served || best[s] >= 0;
      }
      if (critical) per_pose[p] = best;
      unserved += !served;
    }
    if (unserved > 0) return c.score = -unserved_step * unserved;
    c.score = -1;
    int leading = 0;
    for (int s = 0; s < 8; ++s) {
      if (worst[s] > c.score) {
        c.score = worst[s];
        leading = s;
      }
    }
    if (critical) {
      critical->resize(scored.size());
      for (std::size_t p = 0; p < scored.size(); ++p) (*critical)[p] = per_pose[p][leading];
    }
    return c.score;
  }

  /// Compass search from c, scored on every pose, over (r, alpha, theta, table height) with the
  /// given first steps (dz = 0: the height stays).
  Candidate refine(Candidate c, double dr, double dalpha, double dtheta, double dz, double r_max,
                   double alpha_max, double z_low, double z_high) {
    // With early exit the poses are scored worst-first for the current best candidate, so a
    // step that does not improve is found out after few of them.
    std::vector<int> order = all_;
    std::vector<double> critical;
    candidate_margin(c, -kInf, &order, early_exit_ ? &critical : nullptr);
    if (early_exit_) reorder(order, critical);
    for (int h = 0; h < kRefineHalvings; ++h) {
      bool moved = true;
      while (moved) {
        moved = false;
        const double steps[4] = {dr, dalpha, dtheta, dz};
        for (int axis = 0; axis < 4; ++axis) {
          if (steps[axis] == 0) continue;
          for (double sign : {1.0, -1.0}) {
            Candidate t = c;
            double* value = axis == 0 ? &t.r : axis == 1 ? &t.alpha : axis == 2 ? &t.theta
                                                                                 : &t.table_z;
            *value += sign * steps[axis];
            if (t.r < 0 || t.r > r_max || std::abs(t.alpha) > alpha_max || t.table_z < z_low ||
                t.table_z > z_high) {
              continue;
            }
            const double bar = c.score + kImprovement;
            if (candidate_margin(t, bar, &order, early_exit_ ? &critical : nullptr) > bar) {
              c = t;
              moved = true;
              if (early_exit_) reorder(order, critical);
            }
          }
        }
      }
      dr /= 2;
      dalpha /= 2;
      dtheta /= 2;
      dz /= 2;
    }
    return c;
  }

  int evaluated() const { return evaluated_.load(); }
  /// Score every pose from now on (refinement), not the grid's subset.
  void score_all_poses() { all_poses_ = true; }

 private:
  /// Sorts `order` by `critical` (the values per position of `order`), lowest first.
  static void reorder(std::vector<int>& order, const std::vector<double>& critical) {
    if (critical.size() != order.size()) return;
    std::vector<std::size_t> index(order.size());
    std::iota(index.begin(), index.end(), std::size_t{0});
    std::stable_sort(index.begin(), index.end(),
                     [&](std::size_t a, std::size_t b) { return critical[a] < critical[b]; });
    std::vector<int> sorted(order.size());
    for (std::size_t i = 0; i < index.size(); ++i) sorted[i] = order[index[i]];
    order = sorted;
  }

  const std::vector<Eigen::Isometry3d>& poses_;
  const Robot& robot_;
  Eigen::Isometry3d T_tcp_flange_;
  double bottom_;
  double margin_;
  bool early_exit_;
  Eigen::Vector2d centre_;
  std::vector<int> subset_, all_;  // the poses scored on the grid, and in refinement
  bool all_poses_ = false;
  int spins_ = 1;
  std::atomic<int> evaluated_{0};  // candidate_margin() runs on several threads
};

void check_input(const std::vector<Eigen::Isometry3d>& T_part_tcp, double part_bottom_z_mm,
                 const Robot& robot, const IkOptions& ik_options,
                 const PlacementOptions& options) {
  options.validate();
  ik_options.validate();
  robot.validate();
  if (T_part_tcp.empty()) throw std::runtime_error("no poses to place");
  if (!std::isfinite(part_bottom_z_mm)) {
    throw std::runtime_error("the part's lowest point is not finite");
  }
}

double mean_rim_height(const std::vector<Eigen::Isometry3d>& T_part_tcp, double part_bottom_z_mm) {
  double sum = 0;
  for (const auto& T : T_part_tcp) sum += T.translation().z();
  return sum / double(T_part_tcp.size()) - part_bottom_z_mm;
}

/// The search over table heights [z_low, z_high] (one height when equal).
Placement search_placement(const std::vector<Eigen::Isometry3d>& T_part_tcp,
                           double part_bottom_z_mm, const Robot& robot, const Cell& cell,
                           const IkOptions& ik_options, Spin spin,
                           const PlacementOptions& options, double z_low, double z_high,
                           bool early_exit, const std::vector<std::vector<AxisChoice>>& axes) {
  Search search(T_part_tcp, part_bottom_z_mm, robot, cell, ik_options, spin, early_exit);

  const double r_max = reach_mm(robot, cell);
  const double alpha_max = options.azimuth_range_deg * kDeg;
  const double dr = r_max / kRadii;
  const double dalpha = kAzimuths > 1 ? 2 * alpha_max / (kAzimuths - 1) : 0;
  const double dtheta = 2 * kPi / kTurns;
  const int heights = z_high > z_low ? kHeights : 1;
  const double dz = heights > 1 ? (z_high - z_low) / (heights - 1) : 0;
  const std::size_t per_height = std::size_t{kRadii} * kAzimuths * kTurns;
  std::vector<Candidate> grid(per_height * heights);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const std::size_t cell_index = i % per_height;
    const auto a = int(cell_index / (kAzimuths * kTurns)),
               b = int(cell_index / kTurns % kAzimuths), c = int(cell_index % kTurns);
    Candidate& candidate = grid[i];
    candidate.r = (a + 0.5) * dr;
    candidate.alpha = -alpha_max + b * dalpha;
    candidate.theta = c * dtheta;
    candidate.table_z = z_low + double(i / per_height) * dz;
  }
  // Every candidate is scored on its own and the results are reduced in a fixed order, so the
  // parallel loops (TBB) choose exactly what a sequential search would. With early exit the grid
  // is scored in chunks; after each, the bar rises to the kKept-th best score so far, and a later
  // candidate is dropped once it falls below the bar. Dropped scores stay below the final
  // kKept-th best, so the cells kept are the exhaustive search's. The chunks visit the grid in a
  // scattered order, so good cells (and a high bar) come early.
  const std::size_t cells_total = grid.size();
  std::vector<std::size_t> visit(cells_total);
  std::iota(visit.begin(), visit.end(), std::size_t{0});
  if (early_exit) {
    // A stride coprime with the grid's size visits every cell once.
    std::size_t stride = std::size_t(double(cells_total) * 0.618) | 1;
    while (std::gcd(stride, cells_total) != 1) stride += 2;
    for (std::size_t i = 0; i < cells_total; ++i) visit[i] = i * stride % cells_total;
  }
  double bar = -kInf;
  std::vector<double> kept_scores;
  const std::size_t chunk = early_exit ? kGridChunk : cells_total;
  for (std::size_t start = 0; start < cells_total; start += chunk) {
    const std::size_t end = std::min(cells_total, start + chunk);
    tbb::parallel_for(start, end,
                      [&](std::size_t v) { search.candidate_margin(grid[visit[v]], bar); });
    if (!early_exit) continue;
    for (std::size_t v = start; v < end; ++v) kept_scores.push_back(grid[visit[v]].score);
    // The bar may be raised only to a score every candidate kept must reach: the kKept-th best.
    if (kept_scores.size() >= std::size_t{kKept}) {
      std::nth_element(kept_scores.begin(), kept_scores.begin() + (kKept - 1), kept_scores.end(),
                       std::greater<>());
      kept_scores.resize(kKept);
      bar = *std::min_element(kept_scores.begin(), kept_scores.end());
    }
  }
  std::stable_sort(grid.begin(), grid.end(),
                   [](const Candidate& x, const Candidate& y) { return x.score > y.score; });

  struct Refined {
    Eigen::Isometry3d T_base_part = Eigen::Isometry3d::Identity();
    double table_z = 0;
    std::optional<JointPath> path;
    std::string error;
  };
  // The cheap score does not check continuity between poses, so on a hard path (a large sole
  // for a small arm) every one of the best few cells can still fail the full solve; then the
  // next few are tried, up to kRefineBatches batches, in the score's order.
  const int cells = std::min<int>(kKept, int(grid.size()));
  std::vector<Refined> results;
  std::atomic<int> solved{0};
  search.score_all_poses();
  for (int batch_start = 0; batch_start < cells; batch_start += kRefined) {
    const int batch = std::min(kRefined, cells - batch_start);
    const std::size_t offset = results.size();
    results.resize(offset + static_cast<std::size_t>(batch));
    tbb::parallel_for(0, batch, [&](int b) {
      const int i = batch_start + b;
      Refined& out = results[offset + static_cast<std::size_t>(b)];
      const Candidate c = search.refine(grid[i], dr / 2, dalpha / 2, dtheta / 2, dz / 2, r_max,
                                        alpha_max, z_low, z_high);
      if (c.score < 0) {  // even the cheap bound fails somewhere
        out.error = "every configuration misses " + number(-100 * c.score) + " % of the poses";
        return;
      }
      Cell placed = cell;
      placed.T_base_part = search.T_base_part(c);
      out.T_base_part = placed.T_base_part;
      out.table_z = c.table_z;
      solved.fetch_add(1, std::memory_order_relaxed);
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
      best.table_z_mm = r.table_z;
      best.clearance = r.path->min_clearance;
      best.path = std::move(*r.path);
    }
  }
  best.evaluated = search.evaluated();
  best.solved = solved.load();
  best.table_z_range_mm = {z_low, z_high};
  if (best.clearance < 0) {
    const std::string table =
        z_high > z_low ? "table_z_mm from " + number(z_low) + " to " + number(z_high) + " (auto)"
                       : "table_z_mm = " + number(z_low);
    throw std::runtime_error(
        "placement: no place on the table (" + table + ", within " +
        number(options.azimuth_range_deg) + " deg of the base x axis) serves every pose on one "
        "branch" +
        (first_error.empty() ? std::string() : " (best candidate: " + first_error + ")"));
  }
  return best;
}

}  // namespace

void PlacementOptions::validate() const { options::check_fields(*this); }

std::array<double, 2> auto_table_z_range_mm(const Robot& robot, const Cell& cell,
                                            double rim_height_mm) {
  double shoulder = 0, arm = 0, wrist = 0;
  if (robot.kinematic_class == KinematicClass::ur) {
    shoulder = robot.ur.d1;
    arm = std::abs(robot.ur.a2) + std::abs(robot.ur.a3);
    wrist = std::abs(robot.ur.d5) + std::abs(robot.ur.d6);
  } else {
    shoulder = robot.opw.c1;
    arm = robot.opw.c2 + std::hypot(robot.opw.a2, robot.opw.c3);
    wrist = robot.opw.c4;
  }
  // The flange's height above the TCP with the tool pointing down: the flange origin's offset
  // along the TCP z axis.
  const double tool = std::abs(cell.T_flange_tcp.linear().col(2).dot(
      cell.T_flange_tcp.translation()));
  const double above_table = rim_height_mm + tool + wrist;  // wrist above the table top
  return {shoulder - arm / 2 - above_table, shoulder + arm / 2 - above_table};
}

Placement place_part(const std::vector<Eigen::Isometry3d>& T_part_tcp, double part_bottom_z_mm,
                     const Robot& robot, const Cell& cell, const IkOptions& ik_options,
                     Spin spin, const PlacementOptions& options,
                     const std::vector<std::vector<AxisChoice>>& axes) {
  check_input(T_part_tcp, part_bottom_z_mm, robot, ik_options, options);
  if (options.table_z_mm) {
    return search_placement(T_part_tcp, part_bottom_z_mm, robot, cell, ik_options, spin, options,
                            *options.table_z_mm, *options.table_z_mm, true, axes);
  }
  const std::array<double, 2> range =
      auto_table_z_range_mm(robot, cell, mean_rim_height(T_part_tcp, part_bottom_z_mm));
  try {
    return search_placement(T_part_tcp, part_bottom_z_mm, robot, cell, ik_options, spin, options,
                            range[0], range[1], true, axes);
  } catch (const std::runtime_error& searched) {
    // The cheap score misses continuity, and with the height free its best cells can all end
    // where the full solve fails (a small arm with tight joint steps: samples/boot.yaml) while
    // a height between them serves. Then each of kFallbackHeights fixed heights over the range
    // is searched on its own, and the best placement any of them serves is kept.
    std::optional<Placement> best;
    int evaluated = 0, solved = 0;
    for (int k = 0; k < kFallbackHeights; ++k) {
      const double z = range[0] + (range[1] - range[0]) * k / (kFallbackHeights - 1);
      try {
        Placement p = search_placement(T_part_tcp, part_bottom_z_mm, robot, cell, ik_options,
                                       spin, options, z, z, true, axes);
        evaluated += p.evaluated;
        solved += p.solved;
        if (!best || p.clearance > best->clearance) best = std::move(p);
      } catch (const std::runtime_error&) {
      }
    }
    if (!best) {
      throw std::runtime_error(std::string(searched.what()) + "; nor at any of " +
                               std::to_string(kFallbackHeights) + " fixed heights over that range");
    }
    best->table_z_range_mm = range;
    best->evaluated = evaluated;
    best->solved = solved;
    return *best;
  }
}

Placement place_part_exhaustive(const std::vector<Eigen::Isometry3d>& T_part_tcp,
                                double part_bottom_z_mm, const Robot& robot, const Cell& cell,
                                const IkOptions& ik_options, Spin spin,
                                const PlacementOptions& options,
                                const std::vector<std::vector<AxisChoice>>& axes) {
  if (!options.table_z_mm) {
    throw std::invalid_argument("place_part_exhaustive: table_z_mm must be a number, not auto");
  }
  check_input(T_part_tcp, part_bottom_z_mm, robot, ik_options, options);
  return search_placement(T_part_tcp, part_bottom_z_mm, robot, cell, ik_options, spin, options,
                          *options.table_z_mm, *options.table_z_mm, false, axes);
}

}  // namespace solepath::kinematics
