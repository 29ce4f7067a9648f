#include "drape.hpp"
#include "polyline_ops.hpp"
#include "solepath/geometry/stages.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace solepath::geometry {

void ResampleOptions::validate() const {
  options::check_fields(*this);
  if ((spacing_mm > 0) == (points > 0)) {
    throw std::invalid_argument("set exactly one of spacing_mm and points");
  }
}

namespace {

/// Arc-length position of the heel: the smallest sole x along the loop, refined by a least-squares
/// parabola x(s) over the vertices within a few millimetres, so it neither snaps to the draping
/// grid nor follows the tiny edges a polygon offset can leave.
double heel_position(const std::vector<double>& x_sole, const std::vector<double>& s_vertex,
                     double length) {
  constexpr double window = 3.0;  // mm each side
  const std::size_t n = x_sole.size();
  const std::size_t i0 = std::min_element(x_sole.begin(), x_sole.end()) - x_sole.begin();
  const double s0 = s_vertex[i0];
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    double u = s_vertex[i] - s0;
    if (u > length / 2) u -= length;
    if (u < -length / 2) u += length;
    if (std::abs(u) > window) continue;
    const Eigen::Vector3d basis(u * u, u, 1);
    normal += basis * basis.transpose();
    rhs += basis * (x_sole[i] - x_sole[i0]);
  }
  double offset = 0;
  const Eigen::Vector3d abc = normal.ldlt().solve(rhs);
  if (abc.allFinite() && abc[0] > 0) offset = std::clamp(-abc[1] / (2 * abc[0]), -window, window);
  double s = s0 + offset;
  if (s < 0) s += length;
  if (s >= length) s -= length;
  return s;
}

/// Arc-length position where the loop crosses the line x = x_cut on the side chosen by `above`
/// (y greater than the other crossing) - the medial or lateral start.
double crossing_position(const std::vector<Eigen::Vector2d>& xy, const std::vector<double>& s_vertex,
                         double length, double x_cut, bool upper) {
  const std::size_t n = xy.size();
  double best_s = -1, best_y = upper ? -INFINITY : INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = xy[i];
    const Eigen::Vector2d& b = xy[(i + 1) % n];
    if ((a.x() - x_cut) * (b.x() - x_cut) > 0 || a.x() == b.x()) continue;
    const double u = (x_cut - a.x()) / (b.x() - a.x());
    const double y = a.y() + u * (b.y() - a.y());
    const double seg = (i + 1 < n ? s_vertex[i + 1] : length) - s_vertex[i];
    if (upper ? y > best_y : y < best_y) {
      best_y = y;
      best_s = s_vertex[i] + u * seg;
    }
  }
  return best_s;
}

double start_position(StartRule rule, const std::vector<Eigen::Vector2d>& xy,
                      const std::vector<double>& s_vertex, double length) {
  const std::size_t n = xy.size();
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = rule == StartRule::toe ? -xy[i].x() : xy[i].x();
  if (rule == StartRule::heel || rule == StartRule::toe) return heel_position(x, s_vertex, length);
  // Medial / lateral: at the middle of the sole's length, the arch side is the one whose rim
  // comes closer to the centre line of the sole's width (the arch is concave).
  Eigen::AlignedBox2d box;
  for (const auto& p : xy) box.extend(p);
  const double x_mid = box.center().x(), y_mid = box.center().y();
  const double s_up = crossing_position(xy, s_vertex, length, x_mid, true);
  const double s_down = crossing_position(xy, s_vertex, length, x_mid, false);
  double y_up = -INFINITY, y_down = INFINITY;
  for (std::size_t i = 0; i < n; ++i) {  // the crossings' y, for the side test
    const Eigen::Vector2d& a = xy[i];
    const Eigen::Vector2d& b = xy[(i + 1) % n];
    if ((a.x() - x_mid) * (b.x() - x_mid) > 0 || a.x() == b.x()) continue;
    const double y = a.y() + (x_mid - a.x()) / (b.x() - a.x()) * (b.y() - a.y());
    y_up = std::max(y_up, y);
    y_down = std::min(y_down, y);
  }
  const bool medial_is_up = (y_up - y_mid) < (y_mid - y_down);
  const bool want_up = (rule == StartRule::medial) == medial_is_up;
  return want_up ? s_up : s_down;
}

}  // namespace

RimPath resample(const Rim& rim, const RayCaster& caster, const SoleFrame& frame,
                 const ResampleOptions& options) {
  options.validate();
  const auto& pts = rim.rim.points;
  const std::size_t n = pts.size();
  if (n < 3) {
    throw std::runtime_error("the rim has " + std::to_string(n) + " points; a loop needs 3");
  }
  const Eigen::Isometry3d T_sole_mesh = frame.T_mesh_sole.inverse();

  // Direction of travel: counter-clockwise seen from the tool (+z of the sole).
  std::vector<Eigen::Vector3d> loop = pts;
  std::vector<Eigen::Vector2d> xy;
  xy.reserve(n);
  for (const auto& p : loop) xy.push_back((T_sole_mesh * p).head<2>());
  if (detail::signed_area(xy) < 0) {
    std::reverse(loop.begin(), loop.end());
    std::reverse(xy.begin(), xy.end());
  }

  std::vector<double> s_vertex(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) s_vertex[i] = s_vertex[i - 1] + (loop[i] - loop[i - 1]).norm();
  const double length = s_vertex.back() + (loop.front() - loop.back()).norm();
  if (!(length > 0)) throw std::runtime_error("the rim has zero length");

  const double s_start = start_position(options.start, xy, s_vertex, length);

  const int count = options.points > 0
                        ? options.points
                        : std::max(3, static_cast<int>(std::lround(length / options.spacing_mm)));
  const double step = length / count;

  double top_z = -INFINITY;  // start every recast ray above the mesh
  for (const auto& v : caster.mesh().vertices) top_z = std::max(top_z, (T_sole_mesh * v).z());
  top_z += 1.0;

  const detail::SurfacePatches patches(caster.mesh());
  // The rim's sole-frame xy at arc position s (any real s: the loop wraps).
  auto xy_at = [&](double s) {
    s = std::fmod(s, length);
    if (s < 0) s += length;
    const std::size_t i = std::upper_bound(s_vertex.begin(), s_vertex.end(), s) - s_vertex.begin() - 1;
    const double end = i + 1 < n ? s_vertex[i + 1] : length;
    const double u = end > s_vertex[i] ? (s - s_vertex[i]) / (end - s_vertex[i]) : 0.0;
    return Eigen::Vector2d((1 - u) * xy[i] + u * xy[(i + 1) % n]);
  };
  // Cast again at the resampled position: interpolating between hits would cut corners.
  auto cast = [&](double s, double normal_radius, int k) {
    const Eigen::Vector2d p = xy_at(s);
    const auto hit = detail::drape_point(caster, patches, frame, p, top_z, normal_radius);
    if (!hit) {
      std::ostringstream message;
      message << "point " << k << " at (" << p.x() << ", " << p.y()
              << ") mm of the sole frame does not project onto the mesh";
      throw std::runtime_error(message.str());
    }
    return *hit;
  };

  // Equal chords, not equal arc: on a tread the draped rim dips into every groove, so equal arc
  // lengths give chords from 60 % to 100 % of the spacing. A walk from the start puts each next
  // point at the first position along the rim whose cast point lies the chord from the last
  // (stepping a quarter chord, then bisecting).
  const double s_end = s_start + length;
  std::vector<double> s_points(count + 1);
  std::vector<Eigen::Vector3d> points(count + 1);
  // A point on a wall of the surface (below): the horizontal ray that found it, cast again at the
  // end for its normal.
  struct WallRay {
    Eigen::Vector2d from, direction;
    double z, reach;
  };
  std::vector<std::optional<WallRay>> walls(count + 1);
  auto sole_z = [&](const Eigen::Vector3d& p) { return (T_sole_mesh * p).z(); };

  // A step in the surface (a lug's flank, a heel breast) is vertical or undercut, so the rays
  // along -z jump from its foot to its top and the walk's two ends stay apart however close they
  // come along the rim. The rim there runs up (or down) the wall, where the vertical curtain over
  // the inset outline meets it: a horizontal ray along the outline at height z finds that point,
  // and bisecting z puts it the chord c from `last`. Starts from `last` when `last` is on this wall
  // already (a wall taller than a chord holds several points). nullopt where the wall cannot be
  // followed (no hit within reach, the chord not bracketed, or the wall itself has a gap): the walk
  // then takes the end nearer the chord.
  auto wall_search = [&](double s_step, const Eigen::Vector3d& at_lo, const Eigen::Vector3d& at_hi,
                         const Eigen::Vector3d& last, bool last_on_wall,
                         double c) -> std::optional<std::pair<WallRay, Eigen::Vector3d>> {
    const double offset = std::min(0.5, c / 8);  // the ray's origin this far before the wall, mm
    const Eigen::Vector2d before = xy_at(s_step - offset), after = xy_at(s_step + offset);
    if ((after - before).norm() < 1e-9) return std::nullopt;
    const Eigen::Vector2d along = (after - before).normalized();
    const double z_lo = sole_z(last_on_wall ? last : at_lo), z_hi = sole_z(at_hi);
    const bool rising = z_hi > z_lo;  // a rising wall faces back along the rim, a falling one ahead
    WallRay ray{rising ? before : after, rising ? along : Eigen::Vector2d(-along), 0.0, 2 * offset + 2.0};
    // The origin must be above the surface below it, or the ray starts inside the sole.
    const auto floor = detail::drape_point(caster, patches, frame, ray.from, top_z, 0);
    if (!floor) return std::nullopt;
    constexpr double margin = 1e-4;  // mm off the foot and the top, so the ray does not graze them
    const double foot = std::max(rising ? z_lo : z_hi, sole_z(floor->point)) + margin;
    const double z_start = rising ? std::max(z_lo, foot) : z_lo - margin;
    const double z_stop = rising ? z_hi - margin : foot;
    if (rising ? z_stop <= z_start : z_start <= z_stop) return std::nullopt;
    auto at = [&](double u) {
      WallRay r = ray;
      r.z = z_start + u * (z_stop - z_start);
      const auto hit = detail::wall_point(caster, patches, frame, r.from, r.direction, r.z, r.reach, 0);
      return std::make_pair(r, hit ? std::optional<Eigen::Vector3d>(hit->point) : std::nullopt);
    };
    auto lo = at(0.0), hi = at(1.0);
    if (!lo.second || !hi.second || (*lo.second - last).norm() >= c || (*hi.second - last).norm() < c) {
      return std::nullopt;
    }
    double u_lo = 0, u_hi = 1;
    for (int it = 0; it < 32; ++it) {  // a wall < 100 mm tall: below 3e-8 mm
      const double u = 0.5 * (u_lo + u_hi);
      auto mid = at(u);
      if (!mid.second) return std::nullopt;
      if ((*mid.second - last).norm() < c) {
        lo = mid;
        u_lo = u;
      } else {
        hi = mid;
        u_hi = u;
      }
    }
    if ((*hi.second - *lo.second).norm() > 1e-3) return std::nullopt;  // the wall has a gap too
    return std::make_pair(hi.first, *hi.second);
  };

  // Steps from + 1 .. count with chord c, from the point of step `from`. Returns where step
  // `count` ends (the start again, ideally).
  auto walk = [&](int from, double c) {
    for (int k = from + 1; k <= count; ++k) {
      const Eigen::Vector3d last = points[k - 1];
      double lo = s_points[k - 1], hi = lo;
      Eigen::Vector3d at_lo = last, at_hi = last;
      for (int tries = 0; (at_hi - last).norm() < c; ++tries) {
        if (tries > 64) {  // 16 chords of rim without getting c away: the rim stalls here
          throw std::runtime_error("the rim near arc position " + std::to_string(lo - s_start) +
                                   " mm stays within " + std::to_string(c) + " mm of point " +
                                   std::to_string(k - 1) + " for 16 spacings");
        }
        lo = hi;
        at_lo = at_hi;
        hi += c / 4;
        at_hi = cast(hi, 0, k).point;
      }
      for (int it = 0; it < 24; ++it) {  // c / 4 / 2^24: below 1e-6 mm for any spacing < 60 mm
        const double mid = 0.5 * (lo + hi);
        const Eigen::Vector3d at_mid = cast(mid, 0, k).point;
        if ((at_mid - last).norm() < c) {
          lo = mid;
          at_lo = at_mid;
        } else {
          hi = mid;
          at_hi = at_mid;
        }
      }
      walls[k].reset();
      if ((at_hi - at_lo).norm() > 1e-3) {  // a step: bisection in s closes no gap in space
        const bool last_on_wall = walls[k - 1] && std::abs(s_points[k - 1] - lo) < 1e-4;
        if (const auto wall = wall_search(lo, at_lo, at_hi, last, last_on_wall, c)) {
          s_points[k] = lo;
          points[k] = wall->second;
          walls[k] = wall->first;
          continue;
        }
      }
      const bool low = std::abs((at_lo - last).norm() - c) < std::abs((at_hi - last).norm() - c);
      s_points[k] = low ? lo : hi;
      points[k] = low ? at_lo : at_hi;
    }
    return s_points[count];
  };
  // One chord c for every step, solved (regula falsi, Illinois) so that `count` steps close the
  // loop. Chord <= arc, so c = arc / steps overshoots or lands, and half of it falls short.
  // Where the distance from a point has a hump that just reaches the chord, the walk's first
  // crossing jumps from the hump to beyond it as c grows, so the miss jumps and no one chord
  // closes the loop: the steps up to that one are kept as walked with the shorter chord (the
  // hump caught), and the rest solved again for their own chord, which takes up the residue
  // (at most the hump's width, spread over the steps after it).
  s_points[0] = s_start;
  points[0] = cast(s_start, 0, 0).point;
  for (int fixed = 0; fixed < count;) {
    auto miss = [&](double c) { return walk(fixed, c) - s_end; };  // > 0: too long
    const double arc_step = (s_end - s_points[fixed]) / (count - fixed);
    double c_hi = arc_step, f_hi = miss(c_hi);
    // Cast points may lie a hair farther apart than the polyline between them is long, where the
    // surface bulges between the rim's vertices: widen the bracket a little then.
    for (int widen = 0; f_hi < 0 && widen < 8; ++widen) f_hi = miss(c_hi *= 1.02);
    double c_lo = 0.5 * arc_step, f_lo = miss(c_lo);
    if (f_hi < 0 || f_lo > 0) {
      throw std::runtime_error("the rim folds back on itself: no equal chord closes it in " +
                               std::to_string(count) + " points");
    }
    double c = c_hi, f = f_hi;
    int kept = 0;  // Illinois: halve the weight of an end kept twice in a row
    for (int it = 0; it < 60 && c_hi - c_lo > 1e-9 * step && std::abs(f) > 1e-7 * step; ++it) {
      c = (c_lo * f_hi - c_hi * f_lo) / (f_hi - f_lo);
      f = miss(c);
      if (f > 0) {
        c_hi = c, f_hi = f;
        if (kept == 1) f_lo /= 2;
        kept = 1;
      } else {
        c_lo = c, f_lo = f;
        if (kept == -1) f_hi /= 2;
        kept = -1;
      }
    }
    if (std::abs(f) <= 1e-7 * step) {
      walk(fixed, c);
      break;
    }
    walk(fixed, c_hi);
    const std::vector<double> passed = s_points;
    walk(fixed, c_lo);
    int parted = fixed + 1;
    while (parted < count && std::abs(s_points[parted] - passed[parted]) < 0.01 * step) ++parted;
    fixed = parted;  // count: the walks part only at the closing step, nothing is left to spread
  }

  RimPath path;
  path.length = length;
  for (int k = 0; k < count; ++k) {
    // A wall point's ray is cast again as the walk cast it, so it hits again (the same ray).
    const auto on_wall =
        walls[k] ? detail::wall_point(caster, patches, frame, walls[k]->from, walls[k]->direction,
                                      walls[k]->z, walls[k]->reach, options.normal_radius_mm)
                 : std::nullopt;
    if (walls[k] && !on_wall) {
      throw std::logic_error("point " + std::to_string(k) + ": the wall ray the walk found misses");
    }
    const detail::SurfacePoint hit = on_wall ? *on_wall : cast(s_points[k], options.normal_radius_mm, k);
    path.points.push_back(hit.point);
    path.normals.push_back(hit.normal);
    path.s.push_back(s_points[k] - s_start);  // arc position along the rim
  }

  // Tangents by central differences of the resampled points (second-order on equal spacing).
  path.tangents.resize(count);
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3d d = path.points[(k + 1) % count] - path.points[(k + count - 1) % count];
    path.tangents[k] = d.normalized();
  }
  return path;
}

}  // namespace solepath::geometry
