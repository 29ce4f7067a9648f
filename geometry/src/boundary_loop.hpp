// Private: the boundary loops of an open mesh, for extract_rim's method `boundary`.
#pragma once

#include "solepath/geometry/types.hpp"

#include <vector>

namespace solepath::geometry::detail {

struct BoundaryLoops {
  std::vector<std::vector<Eigen::Vector3d>> loops;  ///< closed, mesh frame; first point not repeated
  int boundary_edges = 0;  ///< edges used by one face only
  int open_chains = 0;     ///< chains of boundary edges that did not close (a torn mesh)
};

/// The closed loops formed by the edges that only one face uses, after welding vertices at the
/// same position (a file that repeats each corner per face, as STL does, has no boundary
/// otherwise). Edges used by three or more faces are neither boundary nor interior and are
/// ignored. O(#F log #F).
BoundaryLoops boundary_loops(const TriMesh& mesh);

}  // namespace solepath::geometry::detail
