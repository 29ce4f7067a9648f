// A triangle mesh seen along one axis, on a square grid: the cells it covers and its nearest depth
// in each, and the lines marching squares traces on them (the silhouette's boundary, lines of
// equal depth). report.html draws its top and side views from these, so a view costs the same
// whatever the mesh's size. Coordinates: a view frame with u right, v up and w toward the viewer,
// in mm; the caller projects the mesh into it.
#pragma once

#include "solepath/geometry/types.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace solepath::geometry {

/// Cell (i, j) spans u in u0 + [i, i + 1) cell and v in v0 + [j, j + 1) cell.
struct Raster {
  int width = 0, height = 0;         ///< cells along u and along v
  double u0 = 0, v0 = 0, cell = 1;   ///< the grid's lower corner and the cell size, mm
  std::vector<std::uint8_t> inside;  ///< #width*#height (row j after row j - 1): 1 where covered
  std::vector<float> depth;          ///< same shape: the largest w (nearest the viewer), mm,
                                     ///< where covered (elsewhere any value)
  std::size_t at(int i, int j) const { return static_cast<std::size_t>(j) * width + i; }
  Eigen::Vector2d centre(int i, int j) const { return {u0 + (i + 0.5) * cell, v0 + (j + 0.5) * cell}; }
};

/// The cells the triangles cover. `uvw`: #V vertices in the view frame; `triangles`: #F indices
/// into it; `bounds`: the (u, v) box the grid covers, usually the vertices' own; `cells_long_side`
/// (> 0): cells along the box's longer side. Two empty cells border the box, so every silhouette
/// loop closes inside the grid. A triangle marks the cells whose centre it covers and those of
/// its corners (so triangles smaller than a cell leave no holes); a closing by one cell then fills
/// the pinholes a sparse mesh leaves between cells (a filled cell takes its nearest neighbour's depth).
Raster rasterise(const std::vector<Eigen::Vector3d>& uvw, const std::vector<Eigen::Vector3i>& triangles,
                 const Eigen::AlignedBox2d& bounds, int cells_long_side);

/// The boundary of the covered cells, through the cell centres: closed loops in (u, v), mm, the
/// outer ones and those round holes.
std::vector<Polyline2> silhouette_lines(const Raster& raster);

/// The lines where the depth is `level` (mm), traced only through covered cells: closed loops,
/// or open lines where they meet the silhouette. (u, v), mm.
std::vector<Polyline2> depth_lines(const Raster& raster, double level);

}  // namespace solepath::geometry
