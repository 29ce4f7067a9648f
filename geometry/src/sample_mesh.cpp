// The mesh of a sample sole: a structured ring mesh of the solid (top and bottom caps, a
// vertical wall; the bottom flat at z = 0 or, for a shell, the top lowered), watertight, manifold and oriented outward, with about the triangle count asked.
#include "sample_sole_parts.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace solepath::geometry {
namespace {

using detail::kTwoPi;

// The mesh. The caps are rings between the outline and a skeleton: the centre line between the
// heel and toe circle centres, x in [x_heel, x_toe]. Ring rho in [0, 1] is the image of the
// outline under c(t) + rho (S(t) - c(t)), where S(t) is the skeleton point at the same x in the
// middle of the sole (so those radials are vertical lines), and the heel or toe skeleton end for
// the round parts beyond it (radial fans). Each ring carries points at equal arc length; two
// neighbouring rings are zipped by their common parameter t, which the map keeps in order, so the
// strip never folds. The innermost strip closes onto the skeleton, traversed out and back.

struct Skeleton {
  double x_heel = 0, x_toe = 0;
  Eigen::Vector2d heel, toe;
};

Skeleton make_skeleton(const SampleShape& shape) {
  Skeleton s;
  s.x_heel = shape.heel_radius();
  s.x_toe = shape.length - shape.toe_radius();
  s.heel = {s.x_heel, shape.centre_line(s.x_heel)};
  s.toe = {s.x_toe, shape.centre_line(s.x_toe)};
  return s;
}

Eigen::Vector2d skeleton_partner(const SampleShape& shape, const Skeleton& skeleton,
                                 const Eigen::Vector2d& c) {
  if (c.x() <= skeleton.x_heel) return skeleton.heel;
  if (c.x() >= skeleton.x_toe) return skeleton.toe;
  return {c.x(), shape.centre_line(c.x())};
}

Eigen::Vector2d ring_point(const SampleShape& shape, const Skeleton& skeleton, double t,
                           double rho) {
  const Eigen::Vector2d c = shape.outline(t);
  return c + rho * (skeleton_partner(shape, skeleton, c) - c);
}

// Lateral-side parameter of the outline point at x (x(t) = L (1 - cos t) / 2 on t in [0, pi]).
double lateral_parameter(const SampleShape& shape, double x) {
  return std::acos(std::clamp(1 - 2 * x / shape.length, -1.0, 1.0));
}

// Cumulative polyline length of ring rho over t_j = 2 pi j / samples, j = 0..samples.
std::vector<double> ring_arc_lengths(const SampleShape& shape, const Skeleton& skeleton,
                                     double rho, int samples) {
  std::vector<double> cumulative(samples + 1, 0.0);
  Eigen::Vector2d previous = ring_point(shape, skeleton, 0, rho);
  for (int j = 1; j <= samples; ++j) {
    const Eigen::Vector2d p = ring_point(shape, skeleton, kTwoPi * j / samples, rho);
    cumulative[j] = cumulative[j - 1] + (p - previous).norm();
    previous = p;
  }
  return cumulative;
}

// A closed ring of mesh points: point j sits at parameter t[j] (increasing from t[0] = 0 for
// ordinary rings) and owns the parameters [owner_from[j], owner_from[j + 1]); owner_from has one
// entry more than the ring, owner_from.back() = owner_from.front() + 2 pi.
struct Ring {
  std::vector<double> t;
  std::vector<int> index;
  std::vector<double> owner_from;
};

int ring_size(double length, double spacing) {
  return std::max(3, static_cast<int>(std::lround(length / spacing)));
}

// Ring rho with points at equal arc length (to the sampling), the first at t = 0; appends the
// points to `plane` and records their indices.
Ring make_ring(const SampleShape& shape, const Skeleton& skeleton, double rho, double spacing,
               double length_estimate, std::vector<Eigen::Vector2d>& plane) {
  // Four samples per point keep the equal-arc placement within a few per cent; the points
  // themselves are evaluated exactly on the map.
  const int samples = std::max(512, 4 * ring_size(length_estimate, spacing));
  const std::vector<double> cumulative = ring_arc_lengths(shape, skeleton, rho, samples);
  const double length = cumulative.back();
  const int n = ring_size(length, spacing);
  Ring ring;
  ring.t.resize(n);
  ring.index.resize(n);
  std::size_t j = 0;
  for (int i = 0; i < n; ++i) {
    const double target = length * i / n;
    while (j + 1 < cumulative.size() - 1 && cumulative[j + 1] <= target) ++j;
    const double span = cumulative[j + 1] - cumulative[j];
    const double fraction = span > 0 ? (target - cumulative[j]) / span : 0;
    ring.t[i] = kTwoPi * (static_cast<double>(j) + fraction) / samples;
    ring.index[i] = static_cast<int>(plane.size());
    plane.push_back(ring_point(shape, skeleton, ring.t[i], rho));
  }
  ring.owner_from.resize(n + 1);
  ring.owner_from[0] = (ring.t[n - 1] - kTwoPi) / 2;
  for (int i = 1; i < n; ++i) ring.owner_from[i] = (ring.t[i - 1] + ring.t[i]) / 2;
  ring.owner_from[n] = ring.owner_from[0] + kTwoPi;
  return ring;
}

// The skeleton as the last ring: heel end, lateral pass, toe end, medial pass back. Each
// skeleton point owns the outline parameters whose x is nearer to it than to its neighbours; the
// two ends also own the round heel and toe.
Ring make_skeleton_ring(const SampleShape& shape, const Skeleton& skeleton, double spacing,
                        std::vector<Eigen::Vector2d>& plane) {
  const int m = std::max(1, static_cast<int>(std::lround((skeleton.x_toe - skeleton.x_heel) /
                                                         spacing)));
  std::vector<int> vertex(m + 1);
  std::vector<double> middle(m);  // lateral parameter of the x midway between points j and j+1
  const double dx = (skeleton.x_toe - skeleton.x_heel) / m;
  for (int j = 0; j <= m; ++j) {
    const double x = skeleton.x_heel + j * dx;
    vertex[j] = static_cast<int>(plane.size());
    plane.emplace_back(x, shape.centre_line(x));
    if (j < m) middle[j] = lateral_parameter(shape, x + dx / 2);
  }
  Ring ring;
  ring.index.reserve(2 * m);
  ring.owner_from.reserve(2 * m + 1);
  ring.index.push_back(vertex[0]);
  ring.owner_from.push_back(-middle[0]);
  for (int j = 1; j <= m; ++j) {
    ring.index.push_back(vertex[j]);
    ring.owner_from.push_back(middle[j - 1]);
  }
  for (int j = m - 1; j >= 1; --j) {
    ring.index.push_back(vertex[j]);
    ring.owner_from.push_back(kTwoPi - middle[j]);
  }
  ring.owner_from.push_back(ring.owner_from.front() + kTwoPi);
  return ring;
}

// Triangles between an outer ring and the next ring inward, counter-clockwise seen from +z. The
// two rings advance together; a new edge may only join points whose parameter ranges overlap,
// which keeps the strip in the order of the map (so it cannot fold), and where both steps are
// allowed the shorter diagonal wins (the better-shaped pair of triangles).
void zip(const Ring& outer, const Ring& inner, const std::vector<Eigen::Vector2d>& plane,
         std::vector<Eigen::Vector3i>& triangles) {
  const std::size_t na = outer.index.size(), nb = inner.index.size();
  // Ranges and points with indices past the end continuing on the next lap (+ 2 pi).
  const auto outer_from = [&](std::size_t i) {
    return outer.owner_from[i % na] + kTwoPi * static_cast<double>(i / na);
  };
  const auto inner_from = [&](std::size_t j) {
    return inner.owner_from[j % nb] + kTwoPi * static_cast<double>(j / nb);
  };
  const auto overlap = [&](std::size_t i, std::size_t j) {
    return outer_from(i) < inner_from(j + 1) && inner_from(j) < outer_from(i + 1);
  };
  const auto a = [&](std::size_t i) { return outer.index[i % na]; };
  const auto b = [&](std::size_t j) { return inner.index[j % nb]; };
  const auto counter_clockwise = [&](int p, int q, int r) {
    const Eigen::Vector2d u = plane[q] - plane[p], v = plane[r] - plane[p];
    return u.x() * v.y() - u.y() * v.x() > 0;
  };
  std::size_t i = 0, j = 0;
  while (i < na || j < nb) {
    bool step_outer = j == nb;
    if (i < na && j < nb) {
      const bool outer_ok = overlap(i + 1, j) && counter_clockwise(a(i), a(i + 1), b(j));
      const bool inner_ok = overlap(i, j + 1) && counter_clockwise(a(i), b(j + 1), b(j));
      if (outer_ok && inner_ok) {
        step_outer = (plane[a(i + 1)] - plane[b(j)]).squaredNorm() <
                     (plane[a(i)] - plane[b(j + 1)]).squaredNorm();
      } else if (outer_ok || inner_ok) {
        step_outer = outer_ok;
      } else {
        const double next_outer = i + 1 < na ? outer.t[i + 1] : kTwoPi;
        step_outer = next_outer < inner_from(j + 1);
      }
    }
    if (step_outer) {
      triangles.emplace_back(a(i), a(i + 1), b(j));
      ++i;
    } else {
      triangles.emplace_back(a(i), b(j + 1), b(j));
      ++j;
    }
  }
}

// What the mesh needs to know about the shape before choosing its spacing.
struct MeshPlan {
  std::vector<double> ring_lengths;  // ring length at rho = k / (size - 1)
  double mean_radial = 0;            // arc-length mean of |S(t) - c(t)|, mm
  double mean_wall = 0;              // arc-length mean of the wall height, mm
  double skeleton_length = 0;        // x span of the skeleton, mm
};

MeshPlan plan_mesh(const SampleShape& shape, const Skeleton& skeleton) {
  constexpr int kRhoSteps = 32, kSamples = 4096;
  MeshPlan plan;
  for (int k = 0; k <= kRhoSteps; ++k) {
    const double rho = static_cast<double>(k) / kRhoSteps;
    plan.ring_lengths.push_back(ring_arc_lengths(shape, skeleton, rho, kSamples).back());
  }
  double perimeter = 0;
  Eigen::Vector2d previous = shape.outline(0);
  for (int j = 1; j <= kSamples; ++j) {
    const Eigen::Vector2d c = shape.outline(kTwoPi * j / kSamples);
    const double ds = (c - previous).norm();
    perimeter += ds;
    plan.mean_radial += ds * (skeleton_partner(shape, skeleton, c) - c).norm();
    plan.mean_wall += ds * (shape.top(c.x(), c.y()) - shape.bottom(c.x(), c.y()));
    previous = c;
  }
  plan.mean_radial /= perimeter;
  plan.mean_wall /= perimeter;
  plan.skeleton_length = skeleton.x_toe - skeleton.x_heel;
  return plan;
}

struct Layout {
  int rings = 0;      // K: rings at rho = k / K, k = 0..K-1, then the skeleton
  int wall_rows = 0;  // R: rows of quads up the side wall
};

Layout layout_for(const MeshPlan& plan, double spacing) {
  Layout layout;
  layout.rings = std::max(2, static_cast<int>(std::lround(plan.mean_radial / spacing)));
  layout.wall_rows = std::max(1, static_cast<int>(std::lround(plan.mean_wall / spacing)));
  return layout;
}

double planned_ring_length(const MeshPlan& plan, double rho) {
  const double position = rho * static_cast<double>(plan.ring_lengths.size() - 1);
  const std::size_t k = std::min(static_cast<std::size_t>(position), plan.ring_lengths.size() - 2);
  const double fraction = position - static_cast<double>(k);
  return (1 - fraction) * plan.ring_lengths[k] + fraction * plan.ring_lengths[k + 1];
}

// The triangle count the mesh will have at this spacing (the rings' sizes from the planned
// lengths; the built rings can differ by a point or so each).
double predicted_triangles(const MeshPlan& plan, double spacing) {
  const Layout layout = layout_for(plan, spacing);
  const double skeleton_ring =
      2.0 * std::max(1, static_cast<int>(std::lround(plan.skeleton_length / spacing)));
  double cap = 0;
  double previous = ring_size(plan.ring_lengths.front(), spacing);
  for (int k = 1; k <= layout.rings; ++k) {
    const double current =
        k < layout.rings
            ? ring_size(planned_ring_length(plan, static_cast<double>(k) / layout.rings), spacing)
            : skeleton_ring;
    cap += previous + current;
    previous = current;
  }
  const double outline = ring_size(plan.ring_lengths.front(), spacing);
  return 2 * cap + 2 * outline * layout.wall_rows;
}

// The spacing whose predicted count is nearest the request (bisection in log spacing; the count
// falls with the spacing, in steps).
double choose_spacing(const MeshPlan& plan, int triangles) {
  double fine = 1e-3, coarse = plan.mean_radial;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double middle = std::sqrt(fine * coarse);
    if (predicted_triangles(plan, middle) > triangles) {
      fine = middle;
    } else {
      coarse = middle;
    }
    if (coarse / fine < 1 + 1e-9) break;
  }
  const double miss_fine = std::abs(predicted_triangles(plan, fine) - triangles);
  const double miss_coarse = std::abs(predicted_triangles(plan, coarse) - triangles);
  return miss_fine < miss_coarse ? fine : coarse;
}

}  // namespace

TriMesh detail::sample_mesh(const SampleShape& shape, int triangles) {
  const Skeleton skeleton = make_skeleton(shape);
  const MeshPlan plan = plan_mesh(shape, skeleton);
  const double spacing = choose_spacing(plan, triangles);
  const Layout layout = layout_for(plan, spacing);

  // One cap in the plane (CCW seen from +z); the top and the bottom are copies of it.
  std::vector<Eigen::Vector2d> plane;
  std::vector<Eigen::Vector3i> cap;
  const double expected = predicted_triangles(plan, spacing);
  plane.reserve(static_cast<std::size_t>(expected * 0.3) + 16);
  cap.reserve(static_cast<std::size_t>(expected * 0.55) + 16);
  Ring outer = make_ring(shape, skeleton, 0, spacing, plan.ring_lengths.front(), plane);
  const Ring outline = outer;  // ring 0: its points are the outline's, exactly on c(t)
  for (int k = 1; k <= layout.rings; ++k) {
    const double rho = static_cast<double>(k) / layout.rings;
    Ring inner = k < layout.rings
                     ? make_ring(shape, skeleton, rho, spacing, planned_ring_length(plan, rho),
                                 plane)
                     : make_skeleton_ring(shape, skeleton, spacing, plane);
    zip(outer, inner, plane, cap);
    outer = std::move(inner);
  }

  const int n_plane = static_cast<int>(plane.size());
  const int n_outline = static_cast<int>(outline.index.size());
  const int rows = layout.wall_rows;
  TriMesh mesh;
  mesh.vertices.reserve(2 * plane.size() + static_cast<std::size_t>(n_outline) * (rows - 1));
  mesh.triangles.reserve(2 * cap.size() + 2 * static_cast<std::size_t>(n_outline) * rows);
  std::vector<double> top_z(plane.size()), bottom_z(plane.size());
  for (int v = 0; v < n_plane; ++v) {
    top_z[v] = shape.top(plane[v].x(), plane[v].y());
    bottom_z[v] = shape.bottom(plane[v].x(), plane[v].y());
    mesh.vertices.emplace_back(plane[v].x(), plane[v].y(), top_z[v]);
  }
  for (int v = 0; v < n_plane; ++v) mesh.vertices.emplace_back(plane[v].x(), plane[v].y(), bottom_z[v]);
  for (int r = 1; r < rows; ++r) {
    const double fraction = static_cast<double>(r) / rows;
    for (int i = 0; i < n_outline; ++i) {
      const int v = outline.index[i];
      mesh.vertices.emplace_back(plane[v].x(), plane[v].y(),
                                 bottom_z[v] + fraction * (top_z[v] - bottom_z[v]));
    }
  }
  for (const Eigen::Vector3i& f : cap) mesh.triangles.push_back(f);  // top: normal +z
  for (const Eigen::Vector3i& f : cap) {                            // bottom: normal -z
    mesh.triangles.emplace_back(f[0] + n_plane, f[2] + n_plane, f[1] + n_plane);
  }
  // Wall row r of the outline point i: r = 0 is the bottom cap, r = rows the top cap.
  const auto wall = [&](int r, int i) {
    if (r == 0) return outline.index[i] + n_plane;
    if (r == rows) return outline.index[i];
    return 2 * n_plane + (r - 1) * n_outline + i;
  };
  for (int i = 0; i < n_outline; ++i) {
    const int next = (i + 1) % n_outline;
    for (int r = 0; r < rows; ++r) {
      // The outline runs counter-clockwise, so (along, up) faces outward.
      mesh.triangles.emplace_back(wall(r, i), wall(r, next), wall(r + 1, next));
      mesh.triangles.emplace_back(wall(r, i), wall(r + 1, next), wall(r + 1, i));
    }
  }
  return mesh;
}

}  // namespace solepath::geometry
