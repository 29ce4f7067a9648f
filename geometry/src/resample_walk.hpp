// Private to resample: the walk that puts the path's points equal chords apart along the rim,
// casting each onto the surface again (drape.hpp), and the solve for the chord that closes the
// loop in the asked number of points.
#pragma once

#include "drape.hpp"

#include <optional>
#include <utility>
#include <vector>

namespace solepath::geometry::detail {

/// The rim as resample walks it: a closed loop counter-clockwise seen from the tool (+z of the
/// sole), which does not repeat its first point.
struct TravelLoop {
  std::vector<Eigen::Vector3d> points;  ///< #N, mesh frame, mm
  std::vector<Eigen::Vector2d> xy;      ///< #N, the points' sole-frame xy, mm
  std::vector<double> s_vertex;         ///< #N, arc length at each point from point 0, mm
  double length = 0;                    ///< closed length, mm (> 0)
};

/// `count` points along `loop` from arc position `s_start`, each cast onto `caster`'s mesh, the
/// straight-line distance (chord) between neighbours equal. The caster, the frame and the loop
/// must outlive the walk.
class ChordWalk {
 public:
  ChordWalk(const RayCaster& caster, const SoleFrame& frame, const TravelLoop& loop, double s_start, int count);

  /// Finds the chord with which `count` steps end at the start again, and walks it. Where no one
  /// chord closes the loop (see the .cpp), the steps up to the trouble keep a shorter chord and
  /// the rest get their own. Throws std::runtime_error when the rim stalls or folds back.
  void close_loop();

  /// The walked points with their normals over `normal_radius_mm` (cast again there), arc
  /// positions from the start, and tangents by central differences.
  RimPath path(double normal_radius_mm) const;

 private:
  /// A point on a wall of the surface: the horizontal ray that found it (drape.hpp's wall_point),
  /// cast again at the end for its normal.
  struct WallRay {
    Eigen::Vector2d from, direction;
    double z, reach;
  };

  Eigen::Vector2d xy_at(double s) const;
  SurfacePoint cast(double s, double normal_radius, int k) const;
  double sole_z(const Eigen::Vector3d& p) const { return (T_sole_mesh_ * p).z(); }
  std::optional<std::pair<WallRay, Eigen::Vector3d>> wall_search(double s_step, const Eigen::Vector3d& at_lo,
                                                                  const Eigen::Vector3d& at_hi,
                                                                  const Eigen::Vector3d& last, bool last_on_wall,
                                                                  double c) const;
  double walk(int from, double c);

  const RayCaster& caster_;
  const SoleFrame& frame_;
  const TravelLoop& loop_;
  const Eigen::Isometry3d T_sole_mesh_;
  const SurfacePatches patches_;
  const double s_start_, s_end_;
  const int count_;
  const double step_;  ///< arc length over count, mm
  double top_z_;       ///< sole-frame z above the mesh, where every recast ray starts
  std::vector<double> s_points_;           ///< #count + 1 arc positions of the walked points
  std::vector<Eigen::Vector3d> points_;    ///< #count + 1 walked points, mesh frame
  std::vector<std::optional<WallRay>> walls_;  ///< #count + 1, set where a point is on a wall
};

}  // namespace solepath::geometry::detail
