// A coarser copy of a triangle mesh with a bound on how far it strays from the original, for
// checks that need the surface's whereabouts but not its detail (the collision check's sole).
#pragma once

#include "solepath/geometry/types.hpp"

#include <cstddef>

namespace solepath::geometry {

struct DecimatedMesh {
  TriMesh mesh;
  /// Every point of the original surface lies within this of the copy (mm): a distance measured
  /// to the copy, less this, is a lower bound of the distance to the original.
  double error_mm = 0;
};

/// The mesh itself (error 0) when it has at most `max_triangles`; otherwise vertex clustering on
/// a grid, coarsened until at most `max_triangles` remain: every vertex moves to the mean of its
/// cell's vertices, a triangle follows its corners (its points move no further than the farthest
/// corner, so error_mm is the largest vertex move). Triangles that collapse to an edge stay (an
/// edge is still surface); one collapsed to a point stays only where no other triangle keeps that
/// point. Memory: a few ints per vertex besides the copy. Throws std::invalid_argument for
/// max_triangles 0.
DecimatedMesh decimate_mesh(const TriMesh& mesh, std::size_t max_triangles);

}  // namespace solepath::geometry
