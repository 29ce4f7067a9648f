// Private: the geometry module's CGAL operations, kept in one translation unit (cgal_ops.cpp)
// because a CGAL translation unit costs about 13 s and 1 GB to compile.
#pragma once

#include "solepath/geometry/types.hpp"

#include <vector>

namespace solepath::geometry::detail {

struct SectionResult {
  std::vector<Polyline2> loops;   ///< closed loops, xy of the plane z = height
  int open_pieces = 0;            ///< polylines that did not close
};

/// Sections of `mesh` by the planes z = heights[i] of the sole frame (T_sole_mesh takes the
/// mesh's points there; the loops are in the sole frame). Each plane is cut with CGAL's
/// Polygon_mesh_slicer over the faces that touch it only, so its AABB tree stays small.
std::vector<SectionResult> section_mesh(const TriMesh& mesh, const Eigen::Isometry3d& T_sole_mesh,
                                        const std::vector<double>& heights);

/// The interior offset of a simple counter-clockwise polygon by `distance` (> 0), by the straight
/// skeleton. Returns every resulting loop, counter-clockwise; empty when the inset swallows it.
std::vector<Polyline2> inset_polygon(const Polyline2& outline, double distance);

struct UnionResult {
  std::vector<Polyline2> outer_boundaries;  ///< one per connected piece of the union, CCW
  int skipped = 0;                          ///< loops that were not simple polygons
};

/// The union of the areas the loops enclose (each taken as a simple polygon, either orientation);
/// returns the outer boundary of every connected piece (holes dropped). A loop within `tolerance`
/// of lying inside the union so far is left out. In cgal_union.cpp.
UnionResult union_outer_boundaries(const std::vector<Polyline2>& loops, double tolerance);

}  // namespace solepath::geometry::detail
