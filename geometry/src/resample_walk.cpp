#include "resample_walk.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace solepath::geometry::detail {

ChordWalk::ChordWalk(const RayCaster& caster, const SoleFrame& frame, const TravelLoop& loop, double s_start,
                     int count)
    : caster_(caster),
      frame_(frame),
      loop_(loop),
      T_sole_mesh_(frame.T_mesh_sole.inverse()),
      patches_(caster.mesh()),
      s_start_(s_start),
      s_end_(s_start + loop.length),
      count_(count),
      step_(loop.length / count),
      s_points_(count + 1),
      points_(count + 1),
      walls_(count + 1) {
  top_z_ = -INFINITY;
  for (const auto& v : caster.mesh().vertices) top_z_ = std::max(top_z_, (T_sole_mesh_ * v).z());
  top_z_ += 1.0;
}

// The rim's sole-frame xy at arc position s (any real s: the loop wraps).
Eigen::Vector2d ChordWalk::xy_at(double s) const {
  const auto& s_vertex = loop_.s_vertex;
  const double length = loop_.length;
  const std::size_t n = s_vertex.size();
  s = std::fmod(s, length);
  if (s < 0) s += length;
  const std::size_t i = std::upper_bound(s_vertex.begin(), s_vertex.end(), s) - s_vertex.begin() - 1;
  const double end = i + 1 < n ? s_vertex[i + 1] : length;
  const double u = end > s_vertex[i] ? (s - s_vertex[i]) / (end - s_vertex[i]) : 0.0;
  return Eigen::Vector2d((1 - u) * loop_.xy[i] + u * loop_.xy[(i + 1) % n]);
}

// Cast again at the resampled position: interpolating between hits would cut corners.
SurfacePoint ChordWalk::cast(double s, double normal_radius, int k) const {
  const Eigen::Vector2d p = xy_at(s);
  const auto hit = drape_point(caster_, patches_, frame_, p, top_z_, normal_radius);
  if (!hit) {
    std::ostringstream message;
    message << "point " << k << " at (" << p.x() << ", " << p.y()
            << ") mm of the sole frame does not project onto the mesh";
    throw std::runtime_error(message.str());
  }
  return *hit;
}

// A step in the surface (a lug's flank, a heel breast) is vertical or undercut, so the rays
// along -z jump from its foot to its top and the walk's two ends stay apart however close they
// come along the rim. The rim there runs up (or down) the wall, where the vertical curtain over
// the inset outline meets it: a horizontal ray along the outline at height z finds that point,
// and bisecting z puts it the chord c from `last`. Starts from `last` when `last` is on this wall
// already (a wall taller than a chord holds several points). nullopt where the wall cannot be
// followed (no hit within reach, the chord not bracketed, or the wall itself has a gap): the walk
// then takes the end nearer the chord.
std::optional<std::pair<ChordWalk::WallRay, Eigen::Vector3d>> ChordWalk::wall_search(
    double s_step, const Eigen::Vector3d& at_lo, const Eigen::Vector3d& at_hi, const Eigen::Vector3d& last,
    bool last_on_wall, double c) const {
  const double offset = std::min(0.5, c / 8);  // the ray's origin this far before the wall, mm
  const Eigen::Vector2d before = xy_at(s_step - offset), after = xy_at(s_step + offset);
  if ((after - before).norm() < 1e-9) return std::nullopt;
  const Eigen::Vector2d along = (after - before).normalized();
  const double z_lo = sole_z(last_on_wall ? last : at_lo), z_hi = sole_z(at_hi);
  const bool rising = z_hi > z_lo;  // a rising wall faces back along the rim, a falling one ahead
  WallRay ray{rising ? before : after, rising ? along : Eigen::Vector2d(-along), 0.0, 2 * offset + 2.0};
  // The origin must be above the surface below it, or the ray starts inside the sole.
  const auto floor = drape_point(caster_, patches_, frame_, ray.from, top_z_, 0);
  if (!floor) return std::nullopt;
  constexpr double margin = 1e-4;  // mm off the foot and the top, so the ray does not graze them
  const double foot = std::max(rising ? z_lo : z_hi, sole_z(floor->point)) + margin;
  const double z_start = rising ? std::max(z_lo, foot) : z_lo - margin;
  const double z_stop = rising ? z_hi - margin : foot;
  if (rising ? z_stop <= z_start : z_start <= z_stop) return std::nullopt;
  auto at = [&](double u) {
    WallRay r = ray;
    r.z = z_start + u * (z_stop - z_start);
    const auto hit = wall_point(caster_, patches_, frame_, r.from, r.direction, r.z, r.reach, 0);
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
}

// Equal chords, not equal arc: on a tread the draped rim dips into every groove, so equal arc
// lengths give chords from 60 % to 100 % of the spacing. A walk from the start puts each next
// point at the first position along the rim whose cast point lies the chord from the last
// (stepping a quarter chord, then bisecting). Steps from + 1 .. count with chord c, from the
// point of step `from`. Returns where step `count` ends (the start again, ideally).
double ChordWalk::walk(int from, double c) {
  for (int k = from + 1; k <= count_; ++k) {
    const Eigen::Vector3d last = points_[k - 1];
    double lo = s_points_[k - 1], hi = lo;
    Eigen::Vector3d at_lo = last, at_hi = last;
    for (int tries = 0; (at_hi - last).norm() < c; ++tries) {
      if (tries > 64) {  // 16 chords of rim without getting c away: the rim stalls here
        throw std::runtime_error("the rim near arc position " + std::to_string(lo - s_start_) +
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
    walls_[k].reset();
    if ((at_hi - at_lo).norm() > 1e-3) {  // a step: bisection in s closes no gap in space
      const bool last_on_wall = walls_[k - 1] && std::abs(s_points_[k - 1] - lo) < 1e-4;
      if (const auto wall = wall_search(lo, at_lo, at_hi, last, last_on_wall, c)) {
        s_points_[k] = lo;
        points_[k] = wall->second;
        walls_[k] = wall->first;
        continue;
      }
    }
    const bool low = std::abs((at_lo - last).norm() - c) < std::abs((at_hi - last).norm() - c);
    s_points_[k] = low ? lo : hi;
    points_[k] = low ? at_lo : at_hi;
  }
  return s_points_[count_];
}

// One chord c for every step, solved (regula falsi, Illinois) so that `count` steps close the
// loop. Chord <= arc, so c = arc / steps overshoots or lands, and half of it falls short.
// Where the distance from a point has a hump that just reaches the chord, the walk's first
// crossing jumps from the hump to beyond it as c grows, so the miss jumps and no one chord
// closes the loop: the steps up to that one are kept as walked with the shorter chord (the
// hump caught), and the rest solved again for their own chord, which takes up the residue
// (at most the hump's width, spread over the steps after it).
void ChordWalk::close_loop() {
  s_points_[0] = s_start_;
  points_[0] = cast(s_start_, 0, 0).point;
  for (int fixed = 0; fixed < count_;) {
    auto miss = [&](double c) { return walk(fixed, c) - s_end_; };  // > 0: too long
    const double arc_step = (s_end_ - s_points_[fixed]) / (count_ - fixed);
    double c_hi = arc_step, f_hi = miss(c_hi);
    // Cast points may lie a hair farther apart than the polyline between them is long, where the
    // surface bulges between the rim's vertices: widen the bracket a little then.
    for (int widen = 0; f_hi < 0 && widen < 8; ++widen) f_hi = miss(c_hi *= 1.02);
    double c_lo = 0.5 * arc_step, f_lo = miss(c_lo);
    if (f_hi < 0 || f_lo > 0) {
      throw std::runtime_error("the rim folds back on itself: no equal chord closes it in " +
                               std::to_string(count_) + " points");
    }
    double c = c_hi, f = f_hi;
    int kept = 0;  // Illinois: halve the weight of an end kept twice in a row
    for (int it = 0; it < 60 && c_hi - c_lo > 1e-9 * step_ && std::abs(f) > 1e-7 * step_; ++it) {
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
    if (std::abs(f) <= 1e-7 * step_) {
      walk(fixed, c);
      break;
    }
    walk(fixed, c_hi);
    const std::vector<double> passed = s_points_;
    walk(fixed, c_lo);
    int parted = fixed + 1;
    while (parted < count_ && std::abs(s_points_[parted] - passed[parted]) < 0.01 * step_) ++parted;
    fixed = parted;  // count: the walks part only at the closing step, nothing is left to spread
  }
}

RimPath ChordWalk::path(double normal_radius_mm) const {
  RimPath path;
  path.length = loop_.length;
  for (int k = 0; k < count_; ++k) {
    // A wall point's ray is cast again as the walk cast it, so it hits again (the same ray).
    const auto on_wall = walls_[k] ? wall_point(caster_, patches_, frame_, walls_[k]->from, walls_[k]->direction,
                                                walls_[k]->z, walls_[k]->reach, normal_radius_mm)
                                   : std::nullopt;
    if (walls_[k] && !on_wall) {
      throw std::logic_error("point " + std::to_string(k) + ": the wall ray the walk found misses");
    }
    const SurfacePoint hit = on_wall ? *on_wall : cast(s_points_[k], normal_radius_mm, k);
    path.points.push_back(hit.point);
    path.normals.push_back(hit.normal);
    path.s.push_back(s_points_[k] - s_start_);  // arc position along the rim
  }

  // Tangents by central differences of the resampled points (second-order on equal spacing).
  path.tangents.resize(count_);
  for (int k = 0; k < count_; ++k) {
    const Eigen::Vector3d d = path.points[(k + 1) % count_] - path.points[(k + count_ - 1) % count_];
    path.tangents[k] = d.normalized();
  }
  return path;
}

}  // namespace solepath::geometry::detail
