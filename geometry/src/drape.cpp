#include "drape.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_set>
#include <vector>

namespace solepath::geometry::detail {

namespace {

/// Distance from p to the triangle abc: to its plane where p projects inside it, else to the
/// nearest of its three edges.
double distance_to_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double n2 = n.squaredNorm();
  if (n2 > 0) {
    const Eigen::Vector3d q = p - n * (n.dot(p - a) / n2);  // projection onto the plane
    const bool inside = n.dot((b - a).cross(q - a)) >= 0 && n.dot((c - b).cross(q - b)) >= 0 &&
                        n.dot((a - c).cross(q - c)) >= 0;
    if (inside) return (p - q).norm();
  }
  auto to_segment = [&p](const Eigen::Vector3d& s, const Eigen::Vector3d& e) {
    const Eigen::Vector3d d = e - s;
    const double u = d.squaredNorm() > 0 ? std::clamp((p - s).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    return (s + u * d - p).norm();
  };
  return std::min({to_segment(a, b), to_segment(b, c), to_segment(c, a)});
}

struct Hit {
  Eigen::Vector3d point, normal;
  int triangle = -1;
  bool flipped = false;
};

std::optional<Hit> cast_down(const RayCaster& caster, const SoleFrame& frame,
                             const Eigen::Vector2d& xy, double start_z) {
  const Eigen::Vector3d origin = frame.T_mesh_sole * Eigen::Vector3d(xy.x(), xy.y(), start_z);
  const Eigen::Vector3d up = frame.T_mesh_sole.linear().col(2);
  const RayHit hit = caster.first_hit(origin, -up);
  if (!hit.hit) return std::nullopt;
  Hit out{hit.point, hit.face_normal, hit.triangle, false};
  if (out.normal.dot(up) < 0) {  // a face wound inward: its normal must face the tool
    out.normal = -out.normal;
    out.flipped = true;
  }
  return out;
}

}  // namespace

void SurfacePatches::build() const {
  const TriMesh& mesh = *mesh_;
  first_.assign(mesh.vertices.size() + 1, 0);
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++first_[t[k] + 1];
  }
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) first_[v + 1] += first_[v];
  faces_.resize(3 * mesh.triangles.size());
  std::vector<int> next(first_.begin(), first_.end() - 1);
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) faces_[next[mesh.triangles[f][k]]++] = static_cast<int>(f);
  }
}

Eigen::Vector3d SurfacePatches::mean_normal(int face, const Eigen::Vector3d& point,
                                            const Eigen::Vector3d& up, double radius,
                                            const Eigen::Vector3d* wall_facing) const {
  std::call_once(built_, [this] { build(); });
  const auto& V = mesh_->vertices;
  const auto& T = mesh_->triangles;
  auto area_normal = [&](int f) {  // twice the area times the unit normal, by the file's winding
    return Eigen::Vector3d((V[T[f][1]] - V[T[f][0]]).cross(V[T[f][2]] - V[T[f][0]]));
  };
  // Each face carries a sign that turns it to agree with the face it was reached from (across a
  // shared edge, two consistently wound faces run the edge in opposite directions); the start
  // face, hit from the tool's side, is turned toward the tool.
  struct Entry {
    int face;
    double sign;
  };
  const Eigen::Vector3d& seed_toward = wall_facing ? *wall_facing : up;
  std::vector<Entry> stack = {{face, area_normal(face).dot(seed_toward) < 0 ? -1.0 : 1.0}};
  std::unordered_set<int> seen = {face};
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), wall_sum = Eigen::Vector3d::Zero();
  while (!stack.empty()) {
    const Entry e = stack.back();
    stack.pop_back();
    const Eigen::Vector3d oriented = e.sign * area_normal(e.face);
    (wall_facing && oriented.dot(up) <= 0 ? wall_sum : sum) += oriented;
    const Eigen::Vector3i& t = T[e.face];
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      int neighbour = -1, count = 0;
      for (int i = first_[a]; i < first_[a + 1]; ++i) {
        const int g = faces_[i];
        if (g == e.face) continue;
        const Eigen::Vector3i& u = T[g];
        if (u[0] == b || u[1] == b || u[2] == b) {
          neighbour = g;
          ++count;
        }
      }
      if (count != 1 || seen.count(neighbour)) continue;  // a border or a non-manifold edge
      const Eigen::Vector3i& u = T[neighbour];
      int ia = 0;
      while (u[ia] != a) ++ia;
      const bool same_direction = u[(ia + 1) % 3] == b;  // a -> b in both: wound against
      const double sign = same_direction ? -e.sign : e.sign;
      const Eigen::Vector3d facing = sign * area_normal(neighbour);
      const bool crossed = facing.dot(up) > 0 || (wall_facing && facing.dot(*wall_facing) > 0);
      if (!crossed) continue;  // faces away from the tool (and from a wall's ray)
      if (distance_to_triangle(point, V[u[0]], V[u[1]], V[u[2]]) > radius) continue;
      seen.insert(neighbour);
      stack.push_back({neighbour, sign});
    }
  }
  // A wall point takes the mean of the floor and top around it; only the wall when none is in reach.
  return (sum.squaredNorm() > 0 ? sum : wall_sum).normalized();
}

std::optional<SurfacePoint> drape_point(const RayCaster& caster, const SurfacePatches& patches,
                                        const SoleFrame& frame, const Eigen::Vector2d& xy_sole,
                                        double start_z_sole, double normal_radius) {
  std::optional<Hit> centre = cast_down(caster, frame, xy_sole, start_z_sole);
  constexpr double retry = 0.05;  // mm: a ray through an edge or a pinhole
  const Eigen::Vector2d offsets[] = {{retry, 0}, {-retry, 0}, {0, retry}, {0, -retry}};
  for (const auto& offset : offsets) {
    if (centre) break;
    centre = cast_down(caster, frame, xy_sole + offset, start_z_sole);
  }
  if (!centre) return std::nullopt;

  SurfacePoint out{centre->point, centre->normal, centre->flipped};
  if (normal_radius <= 0) return out;
  // Two estimates of the normal over the neighbourhood:
  // - the area-weighted mean of the face normals of the bonding-surface patch within the radius
  //   (SurfacePatches::mean_normal): on a tread the drafted lug walls and the groove floors
  //   balance to the surface's overall direction, and neither the side wall beyond the
  //   outsole's edge nor the upper counts;
  // - a least-squares cubic z(x, y) (10 coefficients) through the hits of 19 rays, at the point
  //   and on two rings of radius r/2 and r (sole frame, centred on the point), whose gradient at
  //   the centre gives the normal without the bias a curved surface gives a mean (the cubic
  //   terms halve the quadric's error on the wavy sample: 0.29 against 0.42 deg), and without
  //   the faceting of a coarse mesh.
  // The fit is used where it fits (a smooth surface: residual under 1 % of the radius), the
  // mean elsewhere (treads, steps, scan noise).
  const Eigen::Vector3d up = frame.T_mesh_sole.linear().col(2);
  auto patch_mean = [&] {
    out.normal = patches.mean_normal(centre->triangle, centre->point, up, normal_radius);
    return out;
  };

  const Eigen::Isometry3d T_sole_mesh = frame.T_mesh_sole.inverse();
  const Eigen::Vector3d centre_sole = T_sole_mesh * centre->point;
  std::vector<Eigen::Vector3d> offsets_sole = {Eigen::Vector3d::Zero()};
  for (int ring = 1; ring <= 2; ++ring) {
    const double r = normal_radius * ring / 2;
    const int count = 6 * ring;
    for (int k = 0; k < count; ++k) {
      const double a = 2 * std::numbers::pi * (k + 0.5 * (ring - 1)) / count;
      const auto hit =
          cast_down(caster, frame, xy_sole + r * Eigen::Vector2d(std::cos(a), std::sin(a)), start_z_sole);
      // A hit far from the point is another layer (a step's foot, a lug's floor): not smooth.
      if (!hit || (hit->point - centre->point).norm() > 2 * normal_radius) return patch_mean();
      offsets_sole.push_back(T_sole_mesh * hit->point - centre_sole);
    }
  }
  using Basis = Eigen::Matrix<double, 10, 1>;
  Eigen::Matrix<double, 10, 10> normal_matrix = Eigen::Matrix<double, 10, 10>::Zero();
  Basis rhs = Basis::Zero();
  auto basis_of = [](const Eigen::Vector3d& d) {
    const double x = d.x(), y = d.y();
    Basis basis;
    basis << 1, x, y, x * x, x * y, y * y, x * x * x, x * x * y, x * y * y, y * y * y;
    return basis;
  };
  for (const auto& d : offsets_sole) {
    const auto basis = basis_of(d);
    normal_matrix += basis * basis.transpose();
    rhs += basis * d.z();
  }
  const Basis q = normal_matrix.ldlt().solve(rhs);
  if (!q.allFinite()) return patch_mean();
  double squared = 0;
  for (const auto& d : offsets_sole) squared += std::pow(basis_of(d).dot(q) - d.z(), 2);
  const double residual = std::sqrt(squared / offsets_sole.size());
  if (residual > 0.01 * normal_radius) return patch_mean();
  out.normal = frame.T_mesh_sole.linear() * Eigen::Vector3d(-q[1], -q[2], 1).normalized();
  return out;
}

std::optional<SurfacePoint> wall_point(const RayCaster& caster, const SurfacePatches& patches,
                                       const SoleFrame& frame, const Eigen::Vector2d& from_xy,
                                       const Eigen::Vector2d& direction_xy, double z_sole,
                                       double reach, double normal_radius) {
  const Eigen::Vector3d origin = frame.T_mesh_sole * Eigen::Vector3d(from_xy.x(), from_xy.y(), z_sole);
  const Eigen::Vector3d direction =
      frame.T_mesh_sole.linear() * Eigen::Vector3d(direction_xy.x(), direction_xy.y(), 0);
  const RayHit hit = caster.first_hit(origin, direction, reach);
  if (!hit.hit) return std::nullopt;
  // The wall faces the ray's origin, whatever the file's winding says.
  SurfacePoint out{hit.point, hit.face_normal, hit.face_normal.dot(direction) > 0};
  if (out.flipped) out.normal = -out.normal;
  if (normal_radius <= 0) return out;
  // The tool meets a wall point as it meets the surface around it: the normal is the mean of the
  // faces within the radius that face the tool (the floor and the top the wall joins, reached
  // across the wall), the wall's own only when no such face is in reach.
  const Eigen::Vector3d up = frame.T_mesh_sole.linear().col(2);
  const Eigen::Vector3d facing = -direction.normalized();
  out.normal = patches.mean_normal(hit.triangle, hit.point, up, normal_radius, &facing);
  return out;
}

}  // namespace solepath::geometry::detail
