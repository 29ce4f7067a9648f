#include "solepath/geometry/tool_body.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace solepath::geometry {

namespace {

// The cage's spacing round and along the cylinder: a cut smaller than one cell can be missed.
constexpr double kRaySpacingMm = 3;
constexpr double kRingSpacingMm = 5;
constexpr int kMinGenerators = 12;

/// The cage round the cylinder from `near_end` to `far_end` (radius r, `radial` square to its
/// axis); the depth of a hit is measured from `tcp` along `depth_axis`.
double cage_cut(const RayCaster& sole, const Eigen::Vector3d& tcp, const Eigen::Vector3d& depth_axis,
                const Eigen::Vector3d& near_end, const Eigen::Vector3d& far_end,
                const Eigen::Vector3d& radial, double r, bool first_only, int* rays) {
  const double length = (far_end - near_end).norm();
  const Eigen::Vector3d axis = (far_end - near_end) / length;
  const Eigen::Vector3d x = radial, y = axis.cross(radial);
  const int generators = std::max(
      kMinGenerators, static_cast<int>(std::ceil(2 * std::numbers::pi * r / kRaySpacingMm)));
  auto around = [&](double radius, int k, int count) -> Eigen::Vector3d {
    const double a = 2 * std::numbers::pi * k / count;
    return radius * (std::cos(a) * x + std::sin(a) * y);
  };
  // The points round the body at its radius, once: every ring and every line uses them.
  std::vector<Eigen::Vector3d> rim(generators + 1);
  for (int k = 0; k <= generators; ++k) rim[k] = around(r, k, generators);
  double depth = -1;
  // Returns true when the search may stop.
  auto cast = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    const Eigen::Vector3d d = to - from;
    const double span = d.norm();
    if (!(span > 0)) return false;
    if (rays) ++*rays;
    const RayHit hit = sole.first_hit(from, d / span, span);
    if (!hit.hit) return false;
    depth = std::max(depth, (hit.point - tcp).dot(depth_axis));
    return first_only;
  };
  // Diameters across the end next to the nozzle, then the lines along the body toward it.
  for (int k = 0; k < 4; ++k) {
    if (cast(near_end + around(r, k, 8), near_end + around(r, k + 4, 8))) return depth;
  }
  if (cast(far_end, near_end)) return depth;
  for (int k = 0; k < generators; ++k) {
    if (cast(far_end + rim[k], near_end + rim[k])) return depth;
  }
  const int inner = std::max(6, generators / 2);
  for (int k = 0; k < inner; ++k) {
    const Eigen::Vector3d o = around(r / 2, k, inner);
    if (cast(far_end + o, near_end + o)) return depth;
  }
  // Rings round the body, from the nozzle's end.
  const int rings = std::max(1, static_cast<int>(std::ceil(length / kRingSpacingMm)));
  for (int m = 0; m <= rings; ++m) {
    const Eigen::Vector3d centre = near_end + (far_end - near_end) * (double(m) / rings);
    for (int k = 0; k < generators; ++k) {
      if (cast(centre + rim[k], centre + rim[k + 1])) return depth;
    }
  }
  return depth;
}

std::string cylinder_number(std::size_t k) { return "cylinder " + std::to_string(k + 1); }

}  // namespace

double body_cut(const RayCaster& sole, const Eigen::Vector3d& tcp, const Eigen::Vector3d& out_axis,
                const Eigen::Vector3d& radial, const BodyCylinder& body, bool first_only,
                int* rays) {
  return cage_cut(sole, tcp, out_axis, tcp + body.near_mm * out_axis, tcp + body.far_mm * out_axis,
                  radial, body.radius_mm, first_only, rays);
}

double body_cut(const RayCaster& sole, const Eigen::Isometry3d& T_mesh_tcp,
                const GunCylinder& cylinder, double near_trim_mm, bool first_only, int* rays) {
  const Eigen::Vector3d axis_tcp = (cylinder.to_mm - cylinder.from_mm).normalized();
  const Eigen::Vector3d near_tcp = cylinder.from_mm + near_trim_mm * axis_tcp;
  // The generators start from the direction nearest the TCP frame's x, so the coaxial cylinder's
  // cage is the one the axis-only overload casts.
  Eigen::Vector3d radial_tcp = Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX().dot(axis_tcp) * axis_tcp;
  if (radial_tcp.norm() < 1e-6) radial_tcp = axis_tcp.unitOrthogonal();
  const Eigen::Matrix3d& R = T_mesh_tcp.linear();
  return cage_cut(sole, T_mesh_tcp.translation(), -R.col(2), T_mesh_tcp * near_tcp,
                  T_mesh_tcp * cylinder.to_mm, R * radial_tcp.normalized(), cylinder.radius_mm,
                  first_only, rays);
}

void check_extra_cylinders(const std::vector<double>& extra) {
  if (extra.size() % kCylinderNumbers != 0) {
    throw std::invalid_argument("extra_cylinders has " + std::to_string(extra.size()) +
                                " numbers: must be 7 per cylinder (from x, y, z, to x, y, z, radius)");
  }
  for (std::size_t k = 0; k < extra.size() / kCylinderNumbers; ++k) {
    const double* c = extra.data() + k * kCylinderNumbers;
    for (std::size_t i = 0; i < kCylinderNumbers; ++i) {
      if (!std::isfinite(c[i])) {
        throw std::invalid_argument("extra_cylinders " + cylinder_number(k) + ": not finite");
      }
    }
    const Eigen::Vector3d from(c[0], c[1], c[2]), to(c[3], c[4], c[5]);
    if (!((to - from).norm() > 1e-6)) {
      throw std::invalid_argument("extra_cylinders " + cylinder_number(k) + ": its ends coincide");
    }
    if (!(c[6] > 0)) {
      throw std::invalid_argument("extra_cylinders " + cylinder_number(k) + ": radius must be positive");
    }
  }
}

std::vector<GunCylinder> gun_body(double radius_mm, double body_length_mm, double nozzle_length_mm,
                                  const std::vector<double>& extra_cylinders) {
  check_extra_cylinders(extra_cylinders);
  std::vector<GunCylinder> body;
  if (radius_mm > 0 && body_length_mm > 0) {
    body.push_back({Eigen::Vector3d(0, 0, -nozzle_length_mm),
                    Eigen::Vector3d(0, 0, -nozzle_length_mm - body_length_mm), radius_mm});
  }
  for (std::size_t k = 0; k < extra_cylinders.size() / kCylinderNumbers; ++k) {
    const double* c = extra_cylinders.data() + k * kCylinderNumbers;
    body.push_back({Eigen::Vector3d(c[0], c[1], c[2]), Eigen::Vector3d(c[3], c[4], c[5]), c[6]});
  }
  return body;
}

}  // namespace solepath::geometry
