#include "boundary_loop.hpp"
#include "cgal_ops.hpp"
#include "drape.hpp"
#include "polyline_ops.hpp"
#include "solepath/geometry/simplify.hpp"
#include "solepath/geometry/stages.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace solepath::geometry {

namespace {

std::string describe_sections(const std::vector<double>& heights,
                              const std::vector<detail::SectionResult>& sections) {
  int loops = 0, open = 0;
  for (const auto& s : sections) {
    loops += static_cast<int>(s.loops.size());
    open += s.open_pieces;
  }
  std::ostringstream text;
  text << sections.size() << " sections from z = " << heights.front() << " to " << heights.back()
       << " mm found " << loops << " closed loops and " << open << " open pieces";
  // The longest closed loop and its plane, so a user can tell a cavity or a lug from the outline.
  double longest = 0, longest_z = 0;
  for (std::size_t k = 0; k < sections.size(); ++k) {
    for (const auto& loop : sections[k].loops) {
      double length = 0;
      for (std::size_t i = 0, n = loop.points.size(); i < n; ++i) {
        length += (loop.points[(i + 1) % n] - loop.points[i]).norm();
      }
      if (length > longest) {
        longest = length;
        longest_z = heights[k];
      }
    }
  }
  if (loops > 0) text << " (the longest " << longest << " mm long, at z = " << longest_z << " mm)";
  return text.str();
}

/// outline and section: the outline from plane sections of the mesh (see the header).
void outline_from_sections(const TriMesh& mesh, const Eigen::Isometry3d& T_sole_mesh, double z_min,
                           double z_top, const ExtractRimOptions& options, Rim& result) {
  // Planes below the top (the bonding surface's highest point), never on the bottom face.
  std::vector<double> heights;
  const double floor = z_min + 1e-6 * (z_top - z_min);
  if (options.method == RimMethod::section) {
    heights.push_back(std::max(floor, z_top - options.section_depth_mm));
  } else {
    for (double depth = options.section_step_mm / 2; depth <= options.outline_depth_mm;
         depth += options.section_step_mm) {
      if (z_top - depth <= floor) break;
      heights.push_back(z_top - depth);
    }
    if (heights.empty()) heights.push_back((z_top + z_min) / 2);
  }
  const auto sections = detail::section_mesh(mesh, T_sole_mesh, heights);

  std::vector<Polyline2> loops;
  int open_pieces = 0;
  for (std::size_t k = 0; k < sections.size(); ++k) {
    const auto& section = sections[k];
    open_pieces += section.open_pieces;
    for (const auto& loop : section.loops) {
      result.section_loops.push_back(loop);
      result.section_loop_z.push_back(heights[k]);
      // Simplified before the union (half the tolerance here, half after it): sections of
      // a fine mesh carry thousands of collinear points that would slow the exact union.
      Polyline2 clean;
      clean.points = simplify_polyline(detail::drop_duplicates_closed(loop.points, 1e-9), true,
                                       options.outline_tolerance_mm / 2);
      if (clean.points.size() >= 3 && std::abs(detail::signed_area(clean.points)) > 0) {
        loops.push_back(std::move(clean));
      }
    }
  }
  if (loops.empty()) {
    throw std::runtime_error("no closed outline: " + describe_sections(heights, sections));
  }
  if (open_pieces > 0) {
    result.warnings.push_back(std::to_string(open_pieces) +
                              " section pieces did not close (the mesh may have holes)");
  }

  // The outline: the union of everything the loops enclose (cavities and tread loops vanish in
  // it), of which the largest piece.
  const detail::UnionResult joined =
      detail::union_outer_boundaries(loops, options.outline_tolerance_mm / 2);
  if (joined.skipped > 0) {
    result.warnings.push_back(std::to_string(joined.skipped) +
                              " self-intersecting section loops were left out of the outline");
  }
  if (joined.outer_boundaries.empty()) {
    throw std::runtime_error("no simple closed outline: " + describe_sections(heights, sections));
  }
  auto largest = std::max_element(
      joined.outer_boundaries.begin(), joined.outer_boundaries.end(), [](const auto& a, const auto& b) {
        return std::abs(detail::signed_area(a.points)) < std::abs(detail::signed_area(b.points));
      });
  if (joined.outer_boundaries.size() > 1) {
    result.warnings.push_back("the outline has " + std::to_string(joined.outer_boundaries.size()) +
                              " separate pieces; kept the largest");
  }
  result.outline = *largest;
  result.section_z = heights.front();
}

/// boundary: the longest closed boundary loop of the (welded) mesh, seen along the sole's z.
void outline_from_boundary(const TriMesh& mesh, const Eigen::Isometry3d& T_sole_mesh, Rim& result) {
  const detail::BoundaryLoops found = detail::boundary_loops(mesh);
  if (found.loops.empty()) {
    std::ostringstream message;
    message << "method 'boundary' found no boundary loop: ";
    if (found.boundary_edges == 0) {
      message << "every edge of the " << mesh.triangles.size()
              << " faces is shared by two (a closed mesh); the method is for open patches, use "
                 "method 'outline'";
    } else {
      message << "its " << found.boundary_edges << " boundary edges form " << found.open_chains
              << " chains that do not close (a torn mesh)";
    }
    throw std::runtime_error(message.str());
  }
  std::vector<double> lengths;
  for (const auto& loop : found.loops) lengths.push_back(detail::closed_length(loop));
  const std::size_t longest = std::max_element(lengths.begin(), lengths.end()) - lengths.begin();
  if (found.loops.size() > 1) {
    std::ostringstream warning;
    warning << "the mesh has " << found.loops.size() << " boundary loops; kept the longest ("
            << lengths[longest] << " mm)";
    result.warnings.push_back(warning.str());
  }
  double z_sum = 0;
  for (const auto& p_mesh : found.loops[longest]) {
    const Eigen::Vector3d p = T_sole_mesh * p_mesh;
    result.outline.points.emplace_back(p.x(), p.y());
    z_sum += p.z();
  }
  result.section_z = z_sum / found.loops[longest].size();  // the loop's mean height
}

}  // namespace

void ExtractRimOptions::validate() const { options::check_fields(*this); }

Rim extract_rim(const RayCaster& caster, const SoleFrame& frame, const ExtractRimOptions& options) {
  options.validate();
  // The mesh stays in its own frame (no copy); the sections take it to the sole frame.
  const Eigen::Isometry3d T_sole_mesh = frame.T_mesh_sole.inverse();
  double z_min = INFINITY, z_top = -INFINITY;
  for (const auto& v : caster.mesh().vertices) {
    const double z = (T_sole_mesh * v).z();
    z_min = std::min(z_min, z);
    z_top = std::max(z_top, z);
  }
  if (!(z_top - z_min > 0)) throw std::runtime_error("the mesh is flat along the sole's z");

  Rim result;
  result.method = std::string(to_string(options.method));
  result.top_z = z_top;
  if (options.method == RimMethod::boundary) {
    outline_from_boundary(caster.mesh(), T_sole_mesh, result);
  } else {
    outline_from_sections(caster.mesh(), T_sole_mesh, z_min, z_top, options, result);
  }
  result.outline.points = simplify_polyline(
      detail::drop_duplicates_closed(result.outline.points, 1e-6), true, options.outline_tolerance_mm / 2);
  if (detail::signed_area(result.outline.points) < 0) {
    std::reverse(result.outline.points.begin(), result.outline.points.end());
  }
  const double outline_area = detail::signed_area(result.outline.points);

  // The inscribed circle is at most half the outline's narrower extent; an inset that large
  // leaves nothing, and saying so early spares the straight skeleton its most degenerate case.
  Eigen::AlignedBox2d outline_box;
  for (const auto& p : result.outline.points) outline_box.extend(p);
  if (options.inset_mm >= outline_box.sizes().minCoeff() / 2) {
    std::ostringstream message;
    message << "inset_mm = " << options.inset_mm << " swallows the outline ("
            << outline_box.sizes().x() << " x " << outline_box.sizes().y() << " mm)";
    throw std::runtime_error(message.str());
  }
  std::vector<Polyline2> insets;
  try {
    insets = detail::inset_polygon(result.outline, options.inset_mm);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("cannot inset the outline: ") + e.what());
  }
  if (insets.empty()) {
    std::ostringstream message;
    message << "inset_mm = " << options.inset_mm << " swallows the outline (area " << outline_area
            << " mm^2)";
    throw std::runtime_error(message.str());
  }
  auto widest = std::max_element(insets.begin(), insets.end(), [](const auto& a, const auto& b) {
    return std::abs(detail::signed_area(a.points)) < std::abs(detail::signed_area(b.points));
  });
  if (insets.size() > 1) {
    result.warnings.push_back("the inset split the outline into " + std::to_string(insets.size()) +
                              " loops; kept the largest");
  }
  result.inset = *widest;
  if (detail::signed_area(result.inset.points) < 0) {
    std::reverse(result.inset.points.begin(), result.inset.points.end());
  }

  // Drape: the first hit from above is on the bonding surface.
  const std::vector<Eigen::Vector2d> dense =
      detail::densify_closed(result.inset.points, options.drape_spacing_mm);
  const double start_z = z_top + 1.0;
  const detail::SurfacePatches patches(caster.mesh());
  int flipped = 0;
  result.rim.points.reserve(dense.size());
  result.rim.normals.reserve(dense.size());
  for (const auto& p : dense) {
    const auto hit = detail::drape_point(caster, patches, frame, p, start_z, options.normal_radius_mm);
    if (!hit) {
      std::ostringstream message;
      message << "the ray at inset point (" << p.x() << ", " << p.y()
              << ") mm of the sole frame misses the mesh (the bonding surface is missing there)";
      throw std::runtime_error(message.str());
    }
    flipped += hit->flipped;
    result.rim.points.push_back(hit->point);
    result.rim.normals.push_back(hit->normal);
  }
  if (flipped > 0) {
    result.warnings.push_back(std::to_string(flipped) +
                              " rim points hit faces wound inward; their normals were turned");
  }
  result.rim.closed = true;
  result.length_mm = detail::closed_length(result.rim.points);
  return result;
}

}  // namespace solepath::geometry
