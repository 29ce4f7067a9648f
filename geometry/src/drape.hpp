// Private: casting points of the sole frame's xy onto the bonding surface, shared by
// extract_rim and resample.
#pragma once

#include "solepath/geometry/ray_caster.hpp"
#include "solepath/geometry/types.hpp"

#include <mutex>
#include <optional>
#include <vector>

namespace solepath::geometry::detail {

/// The faces around every vertex of a mesh (compressed rows), so a normal can be averaged over the
/// surface connected to a ray's hit face. The table is built on the first mean_normal call
/// (O(#F) time and memory; thread-safe), so a smooth mesh whose normals all come from the fit
/// never pays for it.
class SurfacePatches {
 public:
  explicit SurfacePatches(const TriMesh& mesh) : mesh_(&mesh) {}

  /// Area-weighted mean normal (unit, mesh frame, toward `up`) of the bonding-surface patch around
  /// `point` on `face`: the faces reached from `face` across manifold edges that lie within
  /// `radius` of `point` and face the tool (n . up > 0 after orienting each face from its
  /// neighbour, so the file's winding does not matter). A side wall, an undercut and an upper the
  /// ball reaches over an edge face away from the tool or are not connected within the ball, so
  /// they do not count; a tread's drafted lug walls do. `up`: unit, the sole's +z in the mesh frame.
  /// `wall_facing` (unit, toward a wall's ray origin, or null): `face` is on a wall and oriented
  /// toward it; faces facing it are crossed too, but only the tool-facing ones are averaged.
  Eigen::Vector3d mean_normal(int face, const Eigen::Vector3d& point, const Eigen::Vector3d& up,
                              double radius, const Eigen::Vector3d* wall_facing = nullptr) const;

 private:
  void build() const;

  const TriMesh* mesh_;
  mutable std::once_flag built_;
  mutable std::vector<int> first_;  ///< #V + 1 offsets into faces_
  mutable std::vector<int> faces_;  ///< the faces of vertex v: faces_[first_[v] .. first_[v + 1])
};

struct SurfacePoint {
  Eigen::Vector3d point;   ///< mesh frame
  Eigen::Vector3d normal;  ///< unit, mesh frame, toward the tool (+z of the sole)
  bool flipped = false;    ///< the hit face was wound inward
};

/// Casts down along -z of the sole from above the mesh at sole-frame (x, y); on a miss, retries
/// at four points 0.05 mm around. The normal over normal_radius: the gradient of a least-squares
/// cubic through the hits of rays on two rings (radius r/2 and r) where the surface is that
/// smooth, else the patch mean of `patches` (see the .cpp); normal_radius 0 gives the face normal.
std::optional<SurfacePoint> drape_point(const RayCaster& caster, const SurfacePatches& patches,
                                        const SoleFrame& frame, const Eigen::Vector2d& xy_sole,
                                        double start_z_sole, double normal_radius);

/// A point on a wall of the surface that no ray along -z reaches (a vertical or undercut step: a
/// lug's flank, a heel breast): the first hit of a horizontal ray of the sole frame from
/// (`from_xy`, `z_sole`) along `direction_xy` (unit), within `reach` mm. The normal over
/// normal_radius: the mean of the tool-facing faces around it (mean_normal's `wall_facing`; 0:
/// the hit face's normal, turned toward the origin). nullopt when the ray meets nothing within reach.
std::optional<SurfacePoint> wall_point(const RayCaster& caster, const SurfacePatches& patches,
                                       const SoleFrame& frame, const Eigen::Vector2d& from_xy,
                                       const Eigen::Vector2d& direction_xy, double z_sole,
                                       double reach, double normal_radius);

}  // namespace solepath::geometry::detail
