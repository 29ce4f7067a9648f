// Private helpers on polylines shared by the geometry stages.
#pragma once

#include "solepath/geometry/types.hpp"

#include <cmath>
#include <vector>

namespace solepath::geometry::detail {

/// Shoelace area of a closed loop; positive when counter-clockwise.
inline double signed_area(const std::vector<Eigen::Vector2d>& loop) {
  double twice = 0;
  for (std::size_t i = 0, n = loop.size(); i < n; ++i) {
    const auto& a = loop[i];
    const auto& b = loop[(i + 1) % n];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return twice / 2;
}

/// Length of a closed 3D loop (the last point joins the first).
inline double closed_length(const std::vector<Eigen::Vector3d>& loop) {
  double length = 0;
  for (std::size_t i = 0, n = loop.size(); i < n; ++i) length += (loop[(i + 1) % n] - loop[i]).norm();
  return length;
}

/// The closed loop with extra points on every edge, so no two neighbours are more than
/// `max_spacing` apart. Original vertices are kept.
inline std::vector<Eigen::Vector2d> densify_closed(const std::vector<Eigen::Vector2d>& loop,
                                                   double max_spacing) {
  std::vector<Eigen::Vector2d> dense;
  for (std::size_t i = 0, n = loop.size(); i < n; ++i) {
    const Eigen::Vector2d& a = loop[i];
    const Eigen::Vector2d& b = loop[(i + 1) % n];
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / max_spacing)));
    for (int k = 0; k < pieces; ++k) dense.push_back(a + (b - a) * (double(k) / pieces));
  }
  return dense;
}

/// Drops consecutive points closer than `min_distance` (and a last point equal to the first).
inline std::vector<Eigen::Vector2d> drop_duplicates_closed(const std::vector<Eigen::Vector2d>& loop,
                                                           double min_distance) {
  std::vector<Eigen::Vector2d> kept;
  for (const auto& p : loop) {
    if (kept.empty() || (p - kept.back()).norm() >= min_distance) kept.push_back(p);
  }
  while (kept.size() > 1 && (kept.back() - kept.front()).norm() < min_distance) kept.pop_back();
  return kept;
}

}  // namespace solepath::geometry::detail
