#include "solepath/geometry/stages.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace solepath::geometry {

void FramesOptions::validate() const {
  if (method != "surface" && method != "paper") {
    throw std::invalid_argument("method = '" + method + "': must be 'surface' or 'paper'");
  }
  if (spin != "tangent" && spin != "fixed" && spin != "optimal") {
    throw std::invalid_argument("spin = '" + spin + "': must be 'tangent', 'fixed' or 'optimal'");
  }
  auto check_angle = [](double value, const char* name) {
    if (!std::isfinite(value) || std::abs(value) >= 60) {
      throw std::invalid_argument(std::string(name) + " = " + std::to_string(value) +
                                  ": must be within +-60 deg");
    }
  };
  check_angle(lead_deg, "lead_deg");
  check_angle(tilt_deg, "tilt_deg");
  if (!std::isfinite(standoff_mm) || standoff_mm < 0) {
    throw std::invalid_argument("standoff_mm = " + std::to_string(standoff_mm) +
                                ": must be zero or positive");
  }
  if (method == "paper" && (lead_deg != 0 || tilt_deg != 0)) {
    throw std::invalid_argument("lead_deg and tilt_deg apply to method 'surface' only");
  }
  if (!std::isfinite(smooth_mm) || smooth_mm < 0 || smooth_mm > 1000) {
    throw std::invalid_argument("smooth_mm = " + std::to_string(smooth_mm) + ": must be 0..1000");
  }
  if (method == "paper" && smooth_mm != 0) {
    throw std::invalid_argument("smooth_mm applies to method 'surface' only");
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

/// The path's normals averaged along it with Gaussian weights of standard deviation `sigma` (mm
/// of arc length, cyclic round the closed rim), over +-3 sigma: on a tread or over a step the
/// surface's normal turns faster than a robot's wrist can follow at the path's spacing.
std::vector<Eigen::Vector3d> smoothed_normals(const RimPath& path, double sigma) {
  const std::size_t n = path.normals.size();
  std::vector<Eigen::Vector3d> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d sum = path.normals[i];
    for (int side : {-1, 1}) {
      for (std::size_t k = 1; 2 * k < n; ++k) {
        const std::size_t j = (i + n + side * static_cast<std::ptrdiff_t>(k)) % n;
        double ds = std::abs(path.s[j] - path.s[i]);
        ds = std::min(ds, path.length - ds);
        if (ds > 3 * sigma) break;
        sum += std::exp(-0.5 * (ds / sigma) * (ds / sigma)) * path.normals[j];
      }
    }
    out[i] = sum.normalized();
  }
  return out;
}

ToolPath surface_frames(const RimPath& path, const SoleFrame& frame, const FramesOptions& options) {
  ToolPath out;
  out.method = "surface";
  out.tangent_axis = "x";
  // optimal: the tangent spin as the starting point; ik chooses the turn about z per point.
  out.spin_free = options.spin == "optimal";
  const Eigen::Isometry3d T_sole_mesh = frame.T_mesh_sole.inverse();
  const Eigen::Vector3d toe_mesh = frame.T_mesh_sole.linear().col(0);
  // Lead tilts the tool about its y axis, tilt about its x axis; signs per DESIGN.md's
  // conventions (lead > 0: the gun leans forward along the travel, tool z gains -x; tilt > 0: it
  // leans to the left, tool z gains +y, since y = z x x points to the right of the travel).
  const Eigen::Matrix3d R_lean =
      (Eigen::AngleAxisd(-options.lead_deg * kDeg, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(-options.tilt_deg * kDeg, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  const std::vector<Eigen::Vector3d> axes =
      options.smooth_mm > 0 ? smoothed_normals(path, options.smooth_mm) : path.normals;
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    const Eigen::Vector3d z = -axes[i];
    const Eigen::Vector3d along = options.spin == "fixed" ? toe_mesh : path.tangents[i];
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
  out.spin_free = options.spin == "optimal";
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

ToolPath make_frames(const RimPath& path, const SoleFrame& frame, const FramesOptions& options) {
  options.validate();
  if (path.points.size() < 3) throw std::runtime_error("the path has fewer than 3 points");
  return options.method == "paper" ? paper_frames(path, frame, options)
                                   : surface_frames(path, frame, options);
}

}  // namespace solepath::geometry
