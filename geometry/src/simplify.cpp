#include "solepath/geometry/simplify.hpp"

#include <cmath>
#include <utility>

namespace solepath::geometry {

std::vector<Eigen::Vector2d> simplify_polyline(const std::vector<Eigen::Vector2d>& points, bool closed,
                                               double tolerance) {
  const std::size_t n = points.size();
  if (n < 4) return points;
  std::vector<char> keep(n, 0);
  keep[0] = 1;
  // Index ranges [a, b] still to simplify; on a closed loop b may be n, which is point 0 again.
  std::vector<std::pair<std::size_t, std::size_t>> stack;
  if (closed) {
    std::size_t far = 0;
    for (std::size_t i = 1; i < n; ++i) {
      if ((points[i] - points[0]).squaredNorm() > (points[far] - points[0]).squaredNorm()) far = i;
    }
    keep[far] = 1;
    stack = {{0, far}, {far, n}};
  } else {
    keep[n - 1] = 1;
    stack = {{0, n - 1}};
  }
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    if (b <= a + 1) continue;
    const Eigen::Vector2d& pa = points[a % n];
    const Eigen::Vector2d& pb = points[b % n];
    const Eigen::Vector2d d = pb - pa;
    const double length = d.norm();
    double worst = -1;
    std::size_t worst_i = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const Eigen::Vector2d r = points[i % n] - pa;
      const double distance = length > 0 ? std::abs(d.x() * r.y() - d.y() * r.x()) / length : r.norm();
      if (distance > worst) {
        worst = distance;
        worst_i = i;
      }
    }
    if (worst > tolerance) {
      keep[worst_i % n] = 1;
      stack.push_back({a, worst_i});
      stack.push_back({worst_i, b});
    }
  }
  std::vector<Eigen::Vector2d> kept;
  for (std::size_t i = 0; i < n; ++i) {
    if (keep[i]) kept.push_back(points[i]);
  }
  return kept;
}

}  // namespace solepath::geometry
