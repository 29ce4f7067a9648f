#include "solepath/geometry/stages.hpp"
#include "solepath/geometry/tool_body.hpp"

#include <algorithm>
#include <tbb/parallel_for.h>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace solepath::geometry {

void FramesOptions::validate() const {
  options::check_fields(*this);
  if (method == FramesMethod::paper && (lead_deg != 0 || tilt_deg != 0)) {
    throw std::invalid_argument("lead_deg and tilt_deg apply to method 'surface' only");
  }
  if (method == FramesMethod::paper && smooth_mm != 0) {
    throw std::invalid_argument("smooth_mm applies to method 'surface' only");
  }
  if (method == FramesMethod::paper && clear_body_mm != 0) {
    throw std::invalid_argument("clear_body_mm applies to method 'surface' only");
  }
  if (clear_body_mm > 0 && body_radius_mm > 0 && !(body_length_mm > 0)) {
    throw std::invalid_argument("clear_body_mm needs a valid tool body (body_radius_mm = " +
                                std::to_string(body_radius_mm) + ", body_length_mm = " +
                                std::to_string(body_length_mm) + ")");
  }
}

namespace {

constexpr double kDeg = std::numbers::pi / 180;

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) / kDeg;
}

/// Rotation with columns x, y, z (x and z orthonormal on entry; y completes a right-handed frame).
Eigen::Matrix3d frame_from_xz(const Eigen::Vector3d& x, const Eigen::Vector3d& z) {
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

/// Unit vectors of the path's points (its normals, its tangents) averaged along it with Gaussian
/// weights of standard deviation `sigma` (mm of arc length, cyclic round the closed rim), over
/// +-3 sigma: on a tread or over a step the surface's normal turns faster than a robot's wrist
/// can follow at the path's spacing.
std::vector<Eigen::Vector3d> smoothed_along(const RimPath& path, const std::vector<Eigen::Vector3d>& values,
                                            double sigma) {
  const std::size_t n = values.size();
  std::vector<Eigen::Vector3d> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d sum = values[i];
    for (int side : {-1, 1}) {
      for (std::size_t k = 1; 2 * k < n; ++k) {
        const std::size_t j = (i + n + side * static_cast<std::ptrdiff_t>(k)) % n;
        double ds = std::abs(path.s[j] - path.s[i]);
        ds = std::min(ds, path.length - ds);
        if (ds > 3 * sigma) break;
        sum += std::exp(-0.5 * (ds / sigma) * (ds / sigma)) * values[j];
      }
    }
    out[i] = sum.normalized();
  }
  return out;
}

// ---- leaning the tool axis so that the gun's body clears the sole (clear_body_mm) ------------

// The body tested here is a little larger than export's (docs/safety.md): the leans are chosen
// at the path points, and export also checks the moves between them and casts its own rays.
constexpr double kBodyMarginMm = 1.5;       // added to the radius
constexpr double kNozzleMarginMm = 1.5;     // taken off the nozzle (the body starts nearer)
constexpr double kLeanStepDeg = 2.5;        // the lean searched in these steps...
constexpr double kMaxLeanDeg = 60;          // ...up to this (frames' own lead and tilt bound)
constexpr int kLeanDirections = 36;         // directions of lean tried round the axis
constexpr double kMaxAxisToNormalDeg = 75;  // a leaned axis stays this close to the normal
constexpr int kLeanRounds = 10;             // re-test and lean further, at most this often
constexpr double kLeanedDeg = 1;            // a point counts as leaned from this (the tails)

/// True when the gun's body on the axis `a` (unit, pointing out of the surface, away from the
/// TCP) behind `tcp` meets the mesh (geometry::body_cut's cage). `with_margin`: the body
/// enlarged by kBodyMarginMm and kNozzleMarginMm, the target of a lean; without, the body export
/// checks, which decides whether a point needs one.
bool body_meets_sole(const RayCaster& sole, const FramesOptions& o, const Eigen::Vector3d& tcp,
                     const Eigen::Vector3d& a, bool with_margin = true) {
  // The body starts kContactToleranceMm behind the nozzle's end (which may rest on the surface),
  // and the enlarged body no nearer the TCP than that.
  const BodyCylinder body{o.body_radius_mm + (with_margin ? kBodyMarginMm : 0.0),
                          with_margin ? std::max(kContactToleranceMm, o.nozzle_length_mm - kNozzleMarginMm)
                                      : o.nozzle_length_mm + kContactToleranceMm,
                          o.nozzle_length_mm + o.body_length_mm};
  return body_cut(sole, tcp, a, a.unitOrthogonal(), body, true) >= 0;
}

/// The smallest lean of axis `a` that clears the body, as a rotation vector (rad); of the
/// directions that clear at that angle, the middle of the widest arc of them, so the lean has
/// room on both sides. Zero when none up to kMaxLeanDeg does.
Eigen::Vector3d clearing_lean(const RayCaster& sole, const FramesOptions& o,
                              const Eigen::Vector3d& tcp, const Eigen::Vector3d& a,
                              const Eigen::Vector3d& normal, double max_lean_deg = kMaxLeanDeg,
                              double max_to_normal_deg = kMaxAxisToNormalDeg) {
  const Eigen::Vector3d u = a.unitOrthogonal(), w = a.cross(u);
  for (double lean = kLeanStepDeg; lean <= max_lean_deg + 1e-9; lean += kLeanStepDeg) {
    std::array<bool, kLeanDirections> clear{};
    bool any = false;
    for (int k = 0; k < kLeanDirections; ++k) {
      const double t = 2 * std::numbers::pi * k / kLeanDirections;
      const Eigen::Vector3d towards = std::cos(t) * u + std::sin(t) * w;
      const Eigen::Vector3d b = std::cos(lean * kDeg) * a + std::sin(lean * kDeg) * towards;
      if (angle_deg(b, normal) > max_to_normal_deg) continue;
      clear[k] = !body_meets_sole(sole, o, tcp, b);
      any = any || clear[k];
    }
    if (!any) continue;
    // The widest cyclic run of clear directions, and its middle.
    int best_start = 0, best_length = 0;
    for (int start = 0; start < kLeanDirections; ++start) {
      if (!clear[start] || clear[(start + kLeanDirections - 1) % kLeanDirections]) continue;
      int length = 0;
      while (length < kLeanDirections && clear[(start + length) % kLeanDirections]) ++length;
      if (length > best_length) {
        best_length = length;
        best_start = start;
      }
    }
    const double t = best_length == 0 || best_length == kLeanDirections
                         ? 0.0  // every direction clears (a full ring): any will do
                         : 2 * std::numbers::pi * (best_start + (best_length - 1) / 2.0) /
                               kLeanDirections;
    const Eigen::Vector3d towards = std::cos(t) * u + std::sin(t) * w;
    return lean * kDeg * a.cross(towards).normalized();
  }
  return Eigen::Vector3d::Zero();
}

Eigen::Vector3d rotated(const Eigen::Vector3d& lean, const Eigen::Vector3d& v) {
  const double angle = lean.norm();
  if (angle < 1e-15) return v;
  return Eigen::AngleAxisd(angle, lean / angle) * v;
}

/// Leans the axes (unit, out of the surface, mesh frame) where the body meets the sole. Each
/// point whose body meets the sole asks for the smallest lean that clears the enlarged body; the
/// leans are spread over +-2 sigma of arc length around each point that asked (the largest
/// request wins), then averaged with Gaussian weights of standard deviation sigma, so a point
/// that asked keeps about its lean while the lean comes and goes at a rate the wrist can follow.
/// Then every point is tested again and the ones still colliding ask for more, up to
/// kLeanRounds times. The leans are kept only when every point's body then clears the sole: a
/// lean spread onto neighbours can make them collide (a wide body behind a short nozzle digs its
/// edge into a crowned top when tilted), and a partial fix is no fix, so otherwise the axes stay
/// as they were and export's check decides.
void lean_away(const RimPath& path, const std::vector<Eigen::Vector3d>& tcp,
               const RayCaster& sole, const FramesOptions& o, std::vector<Eigen::Vector3d>& axes,
               ToolPath& out) {
  const std::size_t n = axes.size();
  const double sigma = o.clear_body_mm;
  const std::vector<Eigen::Vector3d> base = axes;
  // Leans are kept in each point's own frame - components along the path's direction and across
  // it, square to the axis before leaning - so that a lean spread to a neighbour round a curve
  // leans it the same way relative to the path (outward stays outward), not the same way in space.
  // The direction is the tangent averaged over sigma: on a tread the point-to-point tangent swings
  // by tens of degrees, and a lean spread in frames that swing with it would swing too.
  const std::vector<Eigen::Vector3d> direction = smoothed_along(path, path.tangents, sigma);
  std::vector<Eigen::Vector3d> along(n), across(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d t = direction[i] - direction[i].dot(base[i]) * base[i];
    if (t.norm() < 1e-9) t = base[i].unitOrthogonal();
    along[i] = t.normalized();
    across[i] = base[i].cross(along[i]);
  }
  auto to_local = [&](std::size_t i, const Eigen::Vector3d& v) {
    return Eigen::Vector2d(v.dot(along[i]), v.dot(across[i]));
  };
  auto to_space = [&](std::size_t i, const Eigen::Vector2d& c) {
    return Eigen::Vector3d(c.x() * along[i] + c.y() * across[i]);
  };
  std::vector<Eigen::Vector2d> asked(n, Eigen::Vector2d::Zero()), lean(n, Eigen::Vector2d::Zero());
  auto cyclic_distance = [&](std::size_t i, std::size_t j) {
    const double ds = std::abs(path.s[j] - path.s[i]);
    return std::min(ds, path.length - ds);
  };
  for (int round = 0; round < kLeanRounds; ++round) {
    bool any = false;
    for (std::size_t i = 0; i < n; ++i) {
      // A point that has asked before keeps to the enlarged body; the others ask only when the
      // body itself meets the sole, so a path export finds clear is left as it is.
      if (!body_meets_sole(sole, o, tcp[i], axes[i], !asked[i].isZero())) continue;
      const Eigen::Vector3d more = clearing_lean(sole, o, tcp[i], axes[i], path.normals[i]);
      if (more.isZero()) continue;  // nothing clears here: export will say so
      // Rotation vectors of small leans about nearly the same point add (to first order); the
      // re-test of the next round corrects what that approximation leaves.
      asked[i] = lean[i] + to_local(i, more);
      any = true;
    }
    if (!any) break;
    std::vector<Eigen::Vector2d> spread(n, Eigen::Vector2d::Zero());
    for (std::size_t i = 0; i < n; ++i) {
      if (asked[i].isZero()) continue;
      for (std::size_t j = 0; j < n; ++j) {
        if (cyclic_distance(i, j) <= 2 * sigma && asked[i].norm() > spread[j].norm()) {
          spread[j] = asked[i];
        }
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      double weights = 0;
      for (std::size_t j = 0; j < n; ++j) {
        const double ds = cyclic_distance(i, j);
        if (ds > 3 * sigma) continue;
        const double g = std::exp(-0.5 * (ds / sigma) * (ds / sigma));
        sum += g * spread[j];
        weights += g;
      }
      lean[i] = sum / weights;
      axes[i] = rotated(to_space(i, lean[i]), base[i]);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (body_meets_sole(sole, o, tcp[i], axes[i], false)) {
      axes = base;
      return;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double degrees = angle_deg(axes[i], base[i]);
    if (degrees > kLeanedDeg) ++out.body_leaned_points;
    out.max_body_lean_deg = std::max(out.max_body_lean_deg, degrees);
  }
}

// ---- the cone of axes ik may choose from (tolerance_deg) ---------------------------------------

// The cone is sampled on rings at these fractions of the tolerance, kConeDirections directions
// each, round the nominal axis: 1 + 2 x 6 = 13 axes, so ik's state per point is 13 axes x its
// spin samples x 8 configurations. Each next ring is turned by half a direction, so that the
// outer ring fills the gaps of the inner one.
constexpr std::array<double, 2> kConeRings{0.5, 1.0};
constexpr int kConeDirections = 6;
// Where no axis of the cone clears the gun's body, the smallest lean that does is searched up to
// this (a 30 mm body behind a 10 mm nozzle beside the boot's 17 mm heel breast needs 65 deg),
// the axis staying this close to the surface normal (it must still point into the surface).
constexpr double kMaxBeyondLeanDeg = 80;
constexpr double kMaxBeyondToNormalDeg = 85;
// ... offered in this many directions round the axis, at most this many axes per point.
constexpr int kBeyondDirections = 12;
constexpr std::size_t kBeyondChoices = 12;

/// The candidate axes of one point: the nominal axis `a` (unit, out of the surface) and the
/// rings round it, leaning toward directions measured from `along` (the path's direction, square
/// to the axis), each labelled with whether the gun's body clears the sole there. Where none
/// clears, the smallest lean that does (clearing_lean, beyond the tolerance) is offered instead.
std::vector<AxisCandidate> cone_candidates(const FramesOptions& o, const Eigen::Vector3d& a,
                                           const Eigen::Vector3d& along, const Eigen::Vector3d& tcp,
                                           const Eigen::Vector3d& normal, const RayCaster* sole,
                                           bool& beyond) {
  const bool test_body = sole && o.body_radius_mm > 0 && o.body_length_mm > 0;
  const Eigen::Vector3d across = a.cross(along);
  std::vector<AxisCandidate> out;
  auto add = [&](const Eigen::Vector3d& rotation_vector) {
    AxisCandidate c;
    const double angle = rotation_vector.norm();
    if (angle > 0) c.lean = Eigen::AngleAxisd(angle, rotation_vector / angle).toRotationMatrix();
    c.lean_deg = angle / kDeg;
    c.body_clear = !test_body || !body_meets_sole(*sole, o, tcp, c.lean * a);
    out.push_back(c);
  };
  // Beyond the cone only axes that clear are offered.
  auto add_if_clear = [&](const Eigen::Vector3d& rotation_vector) {
    add(rotation_vector);
    if (out.back().body_clear) return true;
    out.pop_back();
    return false;
  };
  add(Eigen::Vector3d::Zero());
  for (std::size_t r = 0; r < kConeRings.size(); ++r) {
    const double lean = kConeRings[r] * o.tolerance_deg * kDeg;
    for (int k = 0; k < kConeDirections; ++k) {
      const double t = 2 * std::numbers::pi * (k + 0.5 * double(r)) / kConeDirections;
      const Eigen::Vector3d towards = std::cos(t) * along + std::sin(t) * across;
      add(lean * a.cross(towards));
    }
  }
  beyond = std::none_of(out.begin(), out.end(), [](const AxisCandidate& c) { return c.body_clear; });
  if (beyond) {
    // The smallest lean at which some direction clears, then every twelfth of a turn at that lean
    // and the next two steps that clears: ik needs a choice of direction so that neighbouring
    // points beyond the cone lean alike (one direction per point - the middle of its widest
    // clear arc - leaves the wrist to swing between them).
    const Eigen::Vector3d more =
        clearing_lean(*sole, o, tcp, a, normal, kMaxBeyondLeanDeg, kMaxBeyondToNormalDeg);
    const double smallest = more.norm();
    const std::size_t before = out.size();
    // The middle of the widest clear arc, which may fall between two of clearing_lean's samples:
    // leaned further that way until the body clears.
    for (double lean = smallest; smallest > 0 && lean <= kMaxBeyondLeanDeg * kDeg + 1e-9;
         lean += kLeanStepDeg * kDeg) {
      if (add_if_clear(lean * more.normalized())) break;
    }
    for (int level = 0; smallest > 0 && level < 3 && out.size() - before < kBeyondChoices; ++level) {
      const double lean = smallest + level * kLeanStepDeg * kDeg;
      if (lean > kMaxBeyondLeanDeg * kDeg + 1e-9) break;
      for (int k = 0; k < kBeyondDirections && out.size() - before < kBeyondChoices; ++k) {
        const double t = 2 * std::numbers::pi * k / kBeyondDirections;
        const Eigen::Vector3d towards = std::cos(t) * along + std::sin(t) * across;
        if (angle_deg(std::cos(lean) * a + std::sin(lean) * towards, normal) > kMaxBeyondToNormalDeg) {
          continue;
        }
        add_if_clear(lean * a.cross(towards));
      }
    }
  }
  return out;
}

ToolPath surface_frames(const RimPath& path, const SoleFrame& frame, const FramesOptions& options,
                        const RayCaster* sole) {
  ToolPath out;
  out.method = "surface";
  out.tangent_axis = "x";
  // optimal: the tangent spin as the starting point; ik chooses the turn about z per point.
  out.spin_free = options.spin == SpinRule::optimal;
  const Eigen::Isometry3d T_sole_mesh = frame.T_mesh_sole.inverse();
  const Eigen::Vector3d toe_mesh = frame.T_mesh_sole.linear().col(0);
  // Lead tilts the tool about its y axis, tilt about its x axis; signs per DESIGN.md's
  // conventions (lead > 0: the gun leans forward along the travel, tool z gains -x; tilt > 0: it
  // leans to the left, tool z gains +y, since y = z x x points to the right of the travel).
  const Eigen::Matrix3d R_lean =
      (Eigen::AngleAxisd(-options.lead_deg * kDeg, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(-options.tilt_deg * kDeg, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  std::vector<Eigen::Vector3d> axes =
      options.smooth_mm > 0 ? smoothed_along(path, path.normals, options.smooth_mm) : path.normals;
  if (options.clear_body_mm > 0 && options.body_radius_mm > 0) {
    if (!sole) throw std::invalid_argument("clear_body_mm needs the sole's mesh (ray caster)");
    std::vector<Eigen::Vector3d> tcp(path.points.size());
    for (std::size_t i = 0; i < tcp.size(); ++i) {
      tcp[i] = path.points[i] + options.standoff_mm * path.normals[i];
    }
    lean_away(path, tcp, *sole, options, axes, out);
  }
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    const Eigen::Vector3d z = -axes[i];
    const Eigen::Vector3d along = options.spin == SpinRule::fixed ? toe_mesh : path.tangents[i];
    Eigen::Vector3d x = along - along.dot(z) * z;
    if (x.norm() < 1e-9) {
      throw std::runtime_error("point " + std::to_string(i) +
                               ": the spin reference is parallel to the surface normal");
    }
    x.normalize();
    Eigen::Isometry3d T_mesh_tcp = Eigen::Isometry3d::Identity();
    T_mesh_tcp.linear() = frame_from_xz(x, z) * R_lean;
    T_mesh_tcp.translation() = path.points[i] + options.standoff_mm * path.normals[i];
    out.max_normal_error_deg = std::max(out.max_normal_error_deg, angle_deg(z, -path.normals[i]));
    out.T_part_tcp.push_back(T_sole_mesh * T_mesh_tcp);
  }
  if (options.tolerance_deg > 0) {
    // The cone round each pose's own axis (lead and tilt included), in the mesh frame, then its
    // leans turned into the part frame. The points are independent (the ray caster is safe to
    // query from several threads) and each casts some thousand rays: in parallel.
    const std::size_t n = path.points.size();
    out.candidates.resize(n);
    std::vector<char> beyond(n, 0);
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
      const Eigen::Isometry3d T_mesh_tcp = frame.T_mesh_sole * out.T_part_tcp[i];
      const Eigen::Vector3d a = -T_mesh_tcp.linear().col(2);
      Eigen::Vector3d along = path.tangents[i] - path.tangents[i].dot(a) * a;
      along = along.norm() > 1e-9 ? along.normalized() : a.unitOrthogonal();
      bool past = false;
      std::vector<AxisCandidate> cone = cone_candidates(
          options, a, along, T_mesh_tcp.translation(), path.normals[i], sole, past);
      for (AxisCandidate& c : cone) {
        c.lean = T_sole_mesh.linear() * c.lean * T_sole_mesh.linear().transpose();
      }
      beyond[i] = past;
      out.candidates[i] = std::move(cone);
    });
    out.beyond_tolerance_points = int(std::count(beyond.begin(), beyond.end(), 1));
  }
  out.tolerance_deg = options.tolerance_deg;
  return out;
}

/// The seed paper's three-point method (PAPER.md), errata fixed: for each point the triple
/// (i-1, i, i+1) of the closed loop; approach a = the normal of the triple's plane, turned into the
/// surface once for the whole path (the paper keeps one sign); tangent o = Q'(1/2) of the corrected
/// quadratic, which is P(i+1) - P(i-1); n = o x a, so R = [n o a] is right-handed.
ToolPath paper_frames(const RimPath& path, const SoleFrame& frame, const FramesOptions& options) {
  ToolPath out;
  out.method = "paper";
  out.tangent_axis = "y";
  // The paper fixes the spin by its tangent; optimal leaves it to ik as for surface frames (the
  // approach vector, which is what the paper's method is about, stays).
  out.spin_free = options.spin == SpinRule::optimal;
  const Eigen::Isometry3d T_sole_mesh = frame.T_mesh_sole.inverse();
  const std::size_t n = path.points.size();
  // For a path counter-clockwise seen from the tool the triple's normal points toward the tool.
  const double into_surface = -1.0;
  Eigen::Vector3d previous_a = Eigen::Vector3d::Zero();
  bool previous_outward = false;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& p0 = path.points[(i + n - 1) % n];
    const Eigen::Vector3d& p1 = path.points[i];
    const Eigen::Vector3d& p2 = path.points[(i + 1) % n];
    Eigen::Vector3d a = into_surface * (p1 - p0).cross(p2 - p1);
    if (a.norm() < 1e-12) {
      if (previous_a.isZero()) a = -path.normals[i];  // collinear start: no plane to take
      else a = previous_a;
    }
    a.normalize();
    const Eigen::Vector3d o = (p2 - p0).normalized();
    const Eigen::Vector3d x = o.cross(a);
    Eigen::Matrix3d R;
    R.col(0) = x;
    R.col(1) = o;
    R.col(2) = a;
    const bool outward = a.dot(path.normals[i]) > 0;  // pointing out of the surface
    if (i > 0 && outward != previous_outward) ++out.flips;
    previous_outward = outward;
    previous_a = a;
    Eigen::Isometry3d T_mesh_tcp = Eigen::Isometry3d::Identity();
    T_mesh_tcp.linear() = R;
    T_mesh_tcp.translation() = p1 + options.standoff_mm * path.normals[i];
    out.max_normal_error_deg = std::max(out.max_normal_error_deg, angle_deg(a, -path.normals[i]));
    out.T_part_tcp.push_back(T_sole_mesh * T_mesh_tcp);
  }
  return out;
}

}  // namespace

ToolPath make_frames(const RimPath& path, const SoleFrame& frame, const FramesOptions& options,
                     const RayCaster* sole) {
  options.validate();
  if (path.points.size() < 3) throw std::runtime_error("the path has fewer than 3 points");
  return options.method == FramesMethod::paper ? paper_frames(path, frame, options)
                                   : surface_frames(path, frame, options, sole);
}

}  // namespace solepath::geometry
