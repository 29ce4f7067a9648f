#include "solepath/geometry/tool_body.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace solepath::geometry {

namespace {

// The cage's spacing round and along the cylinder: a cut smaller than one cell can be missed.
constexpr double kRaySpacingMm = 3;
constexpr double kRingSpacingMm = 5;
constexpr int kMinGenerators = 12;

}  // namespace

double body_cut(const RayCaster& sole, const Eigen::Vector3d& tcp, const Eigen::Vector3d& out_axis,
                const Eigen::Vector3d& radial, const BodyCylinder& body, bool first_only,
                int* rays) {
  const double r = body.radius_mm;
  const Eigen::Vector3d x = radial, y = out_axis.cross(radial);
  const Eigen::Vector3d near_end = tcp + body.near_mm * out_axis;
  const Eigen::Vector3d far_end = tcp + body.far_mm * out_axis;
  const double length = body.far_mm - body.near_mm;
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
    depth = std::max(depth, (hit.point - tcp).dot(out_axis));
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

}  // namespace solepath::geometry
