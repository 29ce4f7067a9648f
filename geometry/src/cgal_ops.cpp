// The only translation unit of geometry/ that includes CGAL.
#include "cgal_ops.hpp"
#include "polyline_ops.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_slicer.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/create_offset_polygons_2.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace solepath::geometry::detail {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using Point2 = Kernel::Point_2;
using SurfaceMesh = CGAL::Surface_mesh<Point3>;
using Polygon2 = CGAL::Polygon_2<Kernel>;

/// The faces `faces` of `mesh`, in the sole frame, as a Surface_mesh; `local` (one entry per vertex of `mesh`, all -1)
/// maps the mesh's vertices to the new mesh's and is left all -1 again.
SurfaceMesh to_surface_mesh(const TriMesh& mesh, const Eigen::Isometry3d& T_sole_mesh,
                            const std::vector<std::int32_t>& faces,
                            std::vector<std::int32_t>& local) {
  std::vector<std::int32_t> used;  // mesh vertices in the order the faces first name them
  used.reserve(faces.size() / 2 + 16);
  for (const std::int32_t f : faces) {
    for (int k = 0; k < 3; ++k) {
      std::int32_t& id = local[static_cast<std::size_t>(mesh.triangles[f][k])];
      if (id < 0) {
        id = static_cast<std::int32_t>(used.size());
        used.push_back(mesh.triangles[f][k]);
      }
    }
  }
  auto corner = [&](std::int32_t f, int k) {
    return static_cast<std::size_t>(local[static_cast<std::size_t>(mesh.triangles[f][k])]);
  };
  SurfaceMesh sm;
  sm.reserve(static_cast<SurfaceMesh::size_type>(used.size()),
             static_cast<SurfaceMesh::size_type>(3 * faces.size() / 2),
             static_cast<SurfaceMesh::size_type>(faces.size()));
  std::vector<SurfaceMesh::Vertex_index> ids;
  ids.reserve(used.size());
  std::vector<Point3> points;
  points.reserve(used.size());
  for (const std::int32_t v : used) {
    const Eigen::Vector3d p = T_sole_mesh * mesh.vertices[static_cast<std::size_t>(v)];
    points.emplace_back(p.x(), p.y(), p.z());
  }
  for (const Point3& p : points) ids.push_back(sm.add_vertex(p));
  bool all_added = true;
  for (const std::int32_t f : faces) {
    all_added &= sm.add_face(ids[corner(f, 0)], ids[corner(f, 1)], ids[corner(f, 2)]) !=
                 SurfaceMesh::null_face();
  }
  if (!all_added) {
    // add_face refuses faces wound against their neighbours or making an edge non-manifold. Such
    // a mesh goes the slower way: CGAL orients the soup consistently (duplicating vertices at
    // non-manifold places), so the sections still close.
    namespace PMP = CGAL::Polygon_mesh_processing;
    std::vector<std::vector<std::size_t>> soup;
    soup.reserve(faces.size());
    for (const std::int32_t f : faces) soup.push_back({corner(f, 0), corner(f, 1), corner(f, 2)});
    PMP::orient_polygon_soup(points, soup);
    sm.clear();
    PMP::polygon_soup_to_polygon_mesh(points, soup, sm);
  }
  for (const std::int32_t v : used) local[static_cast<std::size_t>(v)] = -1;
  return sm;
}

/// For each plane (heights in any order), the faces whose range of vertex heights `z` touches it (ends included),
/// in the mesh's face order. A face that only touches a plane at a vertex or an edge is kept, so
/// every vertex and edge on the plane comes with all the faces around it and the section of
/// this part is the section of the whole mesh.
std::vector<std::vector<std::int32_t>> faces_per_plane(const TriMesh& mesh,
                                                       const std::vector<double>& z,
                                                       const std::vector<double>& heights) {
  std::vector<std::size_t> order(heights.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return heights[a] < heights[b];
  });
  std::vector<double> sorted(heights.size());
  for (std::size_t i = 0; i < order.size(); ++i) sorted[i] = heights[order[i]];
  std::vector<std::vector<std::int32_t>> faces(heights.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Eigen::Vector3i& t = mesh.triangles[f];
    const double a = z[t[0]], b = z[t[1]], c = z[t[2]];
    const double lo = std::min({a, b, c}), hi = std::max({a, b, c});
    auto k = std::lower_bound(sorted.begin(), sorted.end(), lo) - sorted.begin();
    for (; k < static_cast<std::ptrdiff_t>(sorted.size()) && sorted[k] <= hi; ++k) {
      faces[order[k]].push_back(static_cast<std::int32_t>(f));
    }
  }
  return faces;
}

/// Counter-clockwise, starting at the lowest (x, then y) point: where the slicer starts a loop
/// depends on its tree, and the outline's simplification depends on the start, so this makes
/// the outline depend on the geometry alone.
void canonical_start(Polyline2& loop) {
  auto& p = loop.points;
  if (signed_area(p) < 0) std::reverse(p.begin(), p.end());
  const auto lowest = std::min_element(p.begin(), p.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::rotate(p.begin(), lowest, p.end());
}

}  // namespace

std::vector<SectionResult> section_mesh(const TriMesh& mesh, const Eigen::Isometry3d& T_sole_mesh,
                                        const std::vector<double>& heights) {
  // Each plane is cut through the faces that touch it only: the slicer's AABB tree over every
  // edge of the whole mesh took most of extract_rim's time and memory on large meshes, while a
  // plane meets a thin ring of faces.
  std::vector<double> vertex_z;
  vertex_z.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) vertex_z.push_back((T_sole_mesh * v).z());
  const auto faces = faces_per_plane(mesh, vertex_z, heights);
  std::vector<std::int32_t> local(mesh.vertices.size(), -1);
  std::vector<SectionResult> results;
  results.reserve(heights.size());
  for (std::size_t plane = 0; plane < heights.size(); ++plane) {
    const double z = heights[plane];
    SectionResult section;
    if (faces[plane].empty()) {
      results.push_back(std::move(section));
      continue;
    }
    const SurfaceMesh sm = to_surface_mesh(mesh, T_sole_mesh, faces[plane], local);
    CGAL::Polygon_mesh_slicer<SurfaceMesh, Kernel> slicer(sm);
    std::vector<std::vector<Point3>> polylines;
    slicer(Kernel::Plane_3(0, 0, 1, -z), std::back_inserter(polylines));
    for (const auto& line : polylines) {
      const bool closed = line.size() >= 4 && line.front() == line.back();
      if (!closed) {
        ++section.open_pieces;
        continue;
      }
      Polyline2 loop;
      loop.points.reserve(line.size() - 1);
      for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        loop.points.emplace_back(line[i].x(), line[i].y());
      }
      canonical_start(loop);
      section.loops.push_back(std::move(loop));
    }
    results.push_back(std::move(section));
  }
  return results;
}

std::vector<Polyline2> inset_polygon(const Polyline2& outline, double distance) {
  Polygon2 polygon;
  for (const auto& p : outline.points) polygon.push_back(Point2(p.x(), p.y()));
  if (!polygon.is_simple()) {
    throw std::runtime_error("the outline intersects itself (" +
                             std::to_string(outline.points.size()) + " vertices)");
  }
  if (polygon.is_clockwise_oriented()) polygon.reverse_orientation();
  const auto offsets = CGAL::create_interior_skeleton_and_offset_polygons_2(distance, polygon);
  std::vector<Polyline2> loops;
  for (const auto& offset : offsets) {
    Polyline2 loop;
    for (auto it = offset->vertices_begin(); it != offset->vertices_end(); ++it) {
      loop.points.emplace_back(it->x(), it->y());
    }
    if (loop.points.size() >= 3) loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace solepath::geometry::detail
