// Douglas-Peucker simplification of a 2D polyline, closed or open: extract_rim thins section
// loops and the outline with it, report.html the lines it traces on a raster.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace solepath::geometry {

/// The subset of `points` (#P, in order, any unit) such that every dropped point lies within
/// `tolerance` (same unit) of the polyline through the kept ones. `closed`: the last point joins
/// the first (which is not repeated); the loop is split at its first point and the point farthest
/// from it, both kept. Open: both ends kept. Fewer than 4 points come back as they are.
std::vector<Eigen::Vector2d> simplify_polyline(const std::vector<Eigen::Vector2d>& points, bool closed,
                                               double tolerance);

}  // namespace solepath::geometry
