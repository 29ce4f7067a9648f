// ArmCollisionChecker: the arm's bodies placed by link_frames, distances by CollisionScene.
//
// Speed: an exact distance is computed only where it can matter. A pair's distance at a new pose
// is at least its last exact distance minus how far either solid can have moved since (a rigid
// motion moves no point of a solid by more than the shift of its origin plus the turn's angle
// times the solid's reach), and at least the gap between the solids' bounding boxes. When that
// lower bound is beyond the clearance and no more than the slack (kReportSlackMm, and a share of
// the distance beyond the clearance) below the pair's nearest approach so far, the pose cannot
// make a contact nor lower the reported minimum by more than the slack: the query is skipped.
#include "solepath/kinematics/arm_collision.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <cmath>
#include <stdexcept>

namespace solepath::kinematics {

namespace {

// A pair's reported nearest approach is within kReportSlackMm plus kReportSlackShare of its
// distance beyond the clearance of the exact minimum over the poses checked: exact where it
// matters, near the clearance, and cheap for pairs far apart (every contact is still found: the
// skip needs the bound beyond the clearance).
constexpr double kReportSlackMm = 0.1;
constexpr double kReportSlackShare = 0.1;

// Body numbers for the self pairs: links 1..6, the tool 7.
constexpr int kTool = 7;

bool self_pair_checked(int a, int b) {
  if (a > b) std::swap(a, b);
  if ((a == 1 || a == 2) && b >= 4) return true;
  return (a == 1 && b == 3) || (a == 3 && b == kTool);
}

std::string body_name(int body) { return body == kTool ? "tool" : "link" + std::to_string(body); }

/// The part of a capsule (in the TCP frame) with z <= -limit - radius: what is left of it outside
/// the nozzle's exempt length. False when nothing is left.
bool clip_below(Capsule& c, double limit) {
  const double z_max = -limit - c.radius_mm;
  const bool a_in = c.a_mm.z() <= z_max, b_in = c.b_mm.z() <= z_max;
  if (a_in && b_in) return true;
  if (!a_in && !b_in) return false;
  const Eigen::Vector3d& inside = a_in ? c.a_mm : c.b_mm;
  const Eigen::Vector3d& outside = a_in ? c.b_mm : c.a_mm;
  const double f = (z_max - inside.z()) / (outside.z() - inside.z());
  const Eigen::Vector3d cut = inside + f * (outside - inside);
  (a_in ? c.b_mm : c.a_mm) = cut;
  return true;
}

}  // namespace

struct ArmCollisionChecker::Impl {
  struct Moving {
    int scene = -1;
    std::size_t link = 0;  // 0..5: the frame it rides in
    Eigen::Isometry3d T_link_solid = Eigen::Isometry3d::Identity();
    double reach = 0;
    Eigen::Isometry3d T_base = Eigen::Isometry3d::Identity();
  };
  struct SolidPair {
    int pair = 0;
    int a = -1;          // index into moving
    int b = -1;          // index into moving, or -1 for a fixed object
    int scene_b = -1;    // the fixed object's scene index when b is -1
    double allowance = 0;
    bool has_last = false;
    double last = 0;
    Eigen::Isometry3d last_a = Eigen::Isometry3d::Identity(), last_b = Eigen::Isometry3d::Identity();
  };

  Robot robot;
  ArmCollisionOptions options;
  CollisionScene scene;
  std::vector<Moving> moving;
  std::vector<SolidPair> solid_pairs;
  std::vector<PairClearance> pairs;
  std::vector<int> object_scene;  // each cell object's scene index
  int poses = 0;
  int queries = 0;

  double moved(const Moving& m, const Eigen::Isometry3d& before) const {
    const double shift = (m.T_base.translation() - before.translation()).norm();
    const double turn = Eigen::AngleAxisd(before.linear().transpose() * m.T_base.linear()).angle();
    return shift + std::abs(turn) * m.reach;
  }

  void place(const Joints& q) {
    const std::array<Eigen::Isometry3d, 6> frames = link_frames(robot, q);
    for (Moving& m : moving) {
      m.T_base = frames[m.link] * m.T_link_solid;
      scene.move(m.scene, m.T_base);
    }
  }

  double exact(SolidPair& p) {
    ++queries;
    const Moving& a = moving[static_cast<std::size_t>(p.a)];
    const int scene_b = p.b >= 0 ? moving[static_cast<std::size_t>(p.b)].scene : p.scene_b;
    const double d = scene.distance(a.scene, scene_b);
    p.has_last = true;
    p.last = d;
    p.last_a = a.T_base;
    if (p.b >= 0) p.last_b = moving[static_cast<std::size_t>(p.b)].T_base;
    return d;
  }

  double lower_bound(const SolidPair& p) const {
    const Moving& a = moving[static_cast<std::size_t>(p.a)];
    const int scene_b = p.b >= 0 ? moving[static_cast<std::size_t>(p.b)].scene : p.scene_b;
    double bound = scene.box_distance(a.scene, scene_b);
    if (p.has_last) {
      double motion = moved(a, p.last_a);
      if (p.b >= 0) motion += moved(moving[static_cast<std::size_t>(p.b)], p.last_b);
      bound = std::max(bound, p.last - motion);
    }
    return bound;
  }
};

ArmCollisionChecker::ArmCollisionChecker(const Robot& robot, const Eigen::Isometry3d& T_flange_tcp,
                                         const std::vector<ToolSolid>& tool,
                                         const std::vector<CellObject>& cell,
                                         const ArmCollisionOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.robot = robot;
  m.options = options;
  if (robot.collision.size() != 6) {
    throw std::invalid_argument("robot " + robot.name +
                                " has no collision model (key 'collision' of its robot file)");
  }
  if (!(std::isfinite(options.clearance_mm) && options.clearance_mm >= 0)) {
    throw std::invalid_argument("clearance_mm must be 0 or positive");
  }
  const Eigen::Isometry3d T_tcp_flange = T_flange_tcp.inverse();

  // Each body: its solids in the scene, riding in link frame `link`; the sole sees the link-6
  // bodies' capsules cut by the nozzle's exempt length (a second solid where the cut changes it).
  struct Body {
    int number;
    std::vector<int> solids, against_sole;
  };
  std::vector<Body> bodies;
  auto add_moving = [&](const Solid& solid, std::size_t link, const Eigen::Isometry3d& T_link_solid) {
    Impl::Moving mv;
    mv.scene = m.scene.add(solid, Eigen::Isometry3d::Identity());
    mv.link = link;
    mv.T_link_solid = T_link_solid;
    mv.reach = solid.reach_mm();
    m.moving.push_back(mv);
    return static_cast<int>(m.moving.size()) - 1;
  };
  // The nozzle's exempt length cuts the capsules that ride with the TCP: link 6's, and link 5's
  // too when the tool is on the flange's axis (joint 6 turns link 5 about that axis, which leaves
  // a cut square to it where it is).
  std::array<std::optional<Eigen::Isometry3d>, 6> T_tcp_link;
  if (options.nozzle_length_mm > 0) {
    T_tcp_link[5] = T_tcp_flange;
    const bool axial = T_flange_tcp.linear().col(2).dot(Eigen::Vector3d::UnitZ()) > 1 - 1e-9 &&
                       T_flange_tcp.translation().head<2>().norm() < 1e-6;
    if (axial) {
      const std::array<Eigen::Isometry3d, 6> zero = link_frames(robot, Joints{});
      T_tcp_link[4] = T_tcp_flange * zero[5].inverse() * zero[4];
    }
  }
  for (std::size_t i = 0; i < 6; ++i) {
    Body body{static_cast<int>(i) + 1, {}, {}};
    for (const Capsule& c : robot.collision[i]) {
      const int index = add_moving(Solid::make_capsule(c), i, Eigen::Isometry3d::Identity());
      body.solids.push_back(index);
      if (!T_tcp_link[i]) {
        body.against_sole.push_back(index);
        continue;
      }
      // In the TCP frame: cut, then back into the link's frame.
      const Eigen::Isometry3d& T = *T_tcp_link[i];
      Capsule in_tcp{T * c.a_mm, T * c.b_mm, c.radius_mm};
      const Capsule original = in_tcp;
      if (!clip_below(in_tcp, options.nozzle_length_mm)) continue;
      if (in_tcp.a_mm == original.a_mm && in_tcp.b_mm == original.b_mm) {
        body.against_sole.push_back(index);
      } else {
        const Capsule cut{T.inverse() * in_tcp.a_mm, T.inverse() * in_tcp.b_mm, c.radius_mm};
        body.against_sole.push_back(add_moving(Solid::make_capsule(cut), i, Eigen::Isometry3d::Identity()));
      }
    }
    bodies.push_back(std::move(body));
  }
  Body tool_body{kTool, {}, {}};
  for (const ToolSolid& t : tool) {
    tool_body.solids.push_back(add_moving(t.solid, 5, T_flange_tcp * t.T_tcp_solid));
  }
  if (options.tool_against_sole) tool_body.against_sole = tool_body.solids;
  bodies.push_back(std::move(tool_body));

  auto new_pair = [&](const std::string& a, const std::string& b) {
    PairClearance p;
    p.a = a;
    p.b = b;
    m.pairs.push_back(p);
    return static_cast<int>(m.pairs.size()) - 1;
  };
  for (const CellObject& object : cell) {
    const int scene = m.scene.add(object.solid, object.T_base_object);
    m.object_scene.push_back(scene);
    for (const Body& body : bodies) {
      const std::vector<int>& solids = object.is_sole ? body.against_sole : body.solids;
      if (solids.empty()) continue;
      const int pair = new_pair(body_name(body.number), object.name);
      for (int s : solids) {
        Impl::SolidPair sp;
        sp.pair = pair;
        sp.a = s;
        sp.scene_b = scene;
        sp.allowance = object.allowance_mm;
        m.solid_pairs.push_back(sp);
      }
    }
  }
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    for (std::size_t j = i + 1; j < bodies.size(); ++j) {
      if (!self_pair_checked(bodies[i].number, bodies[j].number)) continue;
      if (bodies[i].solids.empty() || bodies[j].solids.empty()) continue;
      const int pair = new_pair(body_name(bodies[i].number), body_name(bodies[j].number));
      for (int a : bodies[i].solids) {
        for (int b : bodies[j].solids) {
          Impl::SolidPair sp;
          sp.pair = pair;
          sp.a = a;
          sp.b = b;
          m.solid_pairs.push_back(sp);
        }
      }
    }
  }
}

ArmCollisionChecker::~ArmCollisionChecker() = default;
ArmCollisionChecker::ArmCollisionChecker(ArmCollisionChecker&&) noexcept = default;

std::vector<Contact> ArmCollisionChecker::check(const Joints& q, const std::string& where) {
  Impl& m = *impl_;
  ++m.poses;
  m.place(q);
  std::vector<double> nearest(m.pairs.size(), std::numeric_limits<double>::infinity());
  for (Impl::SolidPair& p : m.solid_pairs) {
    PairClearance& pair = m.pairs[static_cast<std::size_t>(p.pair)];
    const double contact_below = m.options.clearance_mm + p.allowance;
    const double beyond = std::max(0.0, pair.min_distance_mm - m.options.clearance_mm);
    const double report_below =
        pair.min_distance_mm + p.allowance - kReportSlackMm - kReportSlackShare * beyond;
    const double bound = m.lower_bound(p);
    if (bound >= contact_below && bound >= report_below) continue;
    const double d = m.exact(p) - p.allowance;
    auto& n = nearest[static_cast<std::size_t>(p.pair)];
    n = std::min(n, std::max(0.0, d));
  }
  std::vector<Contact> contacts;
  for (std::size_t k = 0; k < m.pairs.size(); ++k) {
    if (!std::isfinite(nearest[k])) continue;
    PairClearance& pair = m.pairs[k];
    if (nearest[k] < pair.min_distance_mm) {
      pair.min_distance_mm = nearest[k];
      pair.q = q;
      pair.where = where;
    }
    if (nearest[k] < m.options.clearance_mm) contacts.push_back({static_cast<int>(k), nearest[k]});
  }
  return contacts;
}

std::vector<Contact> ArmCollisionChecker::check_motion(const Joints& a, const Joints& b,
                                                       double max_step_rad,
                                                       const std::string& where) {
  if (!(max_step_rad > 0)) throw std::invalid_argument("check_motion: max_step_rad must be positive");
  double largest = 0;
  for (std::size_t j = 0; j < 6; ++j) largest = std::max(largest, std::abs(b[j] - a[j]));
  const int samples = std::max(1, static_cast<int>(std::ceil(largest / max_step_rad)));
  std::vector<Contact> contacts;
  for (int k = 1; k <= samples; ++k) {
    const double f = double(k) / samples;
    Joints q;
    for (std::size_t j = 0; j < 6; ++j) q[j] = a[j] + f * (b[j] - a[j]);
    const std::vector<Contact> found = check(q, where);
    contacts.insert(contacts.end(), found.begin(), found.end());
  }
  return contacts;
}

double ArmCollisionChecker::margin_mm(const Joints& q) {
  Impl& m = *impl_;
  m.place(q);
  double best = std::numeric_limits<double>::infinity();
  for (const Impl::SolidPair& p : m.solid_pairs) {
    const int a = m.moving[static_cast<std::size_t>(p.a)].scene;
    const int b = p.b >= 0 ? m.moving[static_cast<std::size_t>(p.b)].scene : p.scene_b;
    // A pair whose boxes are farther apart than the best so far cannot hold this pose's smallest.
    if (m.scene.box_distance(a, b) - p.allowance >= best) continue;
    ++m.queries;
    best = std::min(best, m.scene.distance(a, b) - p.allowance);
  }
  return std::max(0.0, best) - m.options.clearance_mm;
}

void ArmCollisionChecker::move_object(std::size_t index, const Eigen::Isometry3d& T_base_object) {
  Impl& m = *impl_;
  const int scene = m.object_scene.at(index);
  m.scene.move(scene, T_base_object);
  // The bounds from earlier exact distances no longer hold for its pairs.
  for (Impl::SolidPair& p : m.solid_pairs) {
    if (p.b < 0 && p.scene_b == scene) p.has_last = false;
  }
}

const std::vector<PairClearance>& ArmCollisionChecker::pairs() const { return impl_->pairs; }
int ArmCollisionChecker::poses_checked() const { return impl_->poses; }
int ArmCollisionChecker::distance_queries() const { return impl_->queries; }

}  // namespace solepath::kinematics
