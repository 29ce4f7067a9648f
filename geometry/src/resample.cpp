// resample: the rim's start point and direction of travel, then equal-chord points along it
// (the walk and its closing solve are in resample_walk.cpp).
#include "polyline_ops.hpp"
#include "resample_walk.hpp"
#include "solepath/geometry/stages.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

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

/// The rim's points in the direction of travel (counter-clockwise seen from the tool, +z of the
/// sole) with their sole-frame xy and arc lengths.
detail::TravelLoop travel_loop(const std::vector<Eigen::Vector3d>& pts, const Eigen::Isometry3d& T_sole_mesh) {
  const std::size_t n = pts.size();
  detail::TravelLoop loop;
  loop.points = pts;
  loop.xy.reserve(n);
  for (const auto& p : loop.points) loop.xy.push_back((T_sole_mesh * p).head<2>());
  if (detail::signed_area(loop.xy) < 0) {
    std::reverse(loop.points.begin(), loop.points.end());
    std::reverse(loop.xy.begin(), loop.xy.end());
  }
  loop.s_vertex.assign(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    loop.s_vertex[i] = loop.s_vertex[i - 1] + (loop.points[i] - loop.points[i - 1]).norm();
  }
  loop.length = loop.s_vertex.back() + (loop.points.front() - loop.points.back()).norm();
  if (!(loop.length > 0)) throw std::runtime_error("the rim has zero length");
  return loop;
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
  const detail::TravelLoop loop = travel_loop(pts, frame.T_mesh_sole.inverse());
  const double s_start = start_position(options.start, loop.xy, loop.s_vertex, loop.length);
  const int count = options.points > 0
                        ? options.points
                        : std::max(3, static_cast<int>(std::lround(loop.length / options.spacing_mm)));
  detail::ChordWalk walk(caster, frame, loop, s_start, count);
  walk.close_loop();
  return walk.path(options.normal_radius_mm);
}

}  // namespace solepath::geometry
