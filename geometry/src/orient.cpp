// The `orient` stage: the sole's own frame from the config or from the mesh.
//
// auto, in three decisions, each with a confidence in 0..1:
//  1. the up axis: the thinnest principal direction of the surface (area-weighted second moments
//     of the triangles, so dense and sparse regions count by area, not by vertex count);
//     confidence from how much thinner it is than the next one;
//  2. the up side: of the faces facing each way along that axis, the side whose area is flatter
//     (more of it within 3 deg of the side's mean normal) is the bottom: a sole lies on its flat
//     outsole and the bonding surface is the curved top. The axis is then refined to the flat
//     side's mean normal, so a flat bottom gives z exactly. This is the decision the data can get
//     wrong (a flat bonding surface over a treaded outsole looks the other way round), hence the
//     confidence and the README's advice to set orient.up for such soles;
//  3. the toe: the longest principal direction perpendicular to up, pointing to the wider end.
#include "solepath/geometry/stages.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace solepath::geometry {

namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kFlatDeg = 3;       // a face this close to its side's mean normal is "flat"
constexpr double kSideDeg = 45;      // faces within this of +-axis face that way (walls do not)
// Evidence at which a decision counts as certain (confidence 1); a tie is 0.
constexpr double kCertainSpread = 2.0;    // principal spread ratio (e.g. width / thickness)
constexpr double kCertainFlatness = 0.3;  // difference of the two sides' flat shares
constexpr double kCertainWidth = 1.2;     // wider end / narrower end
constexpr double kMinAngleDeg = 30;       // a given toe must be this far from parallel to up

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  const auto end = text.find_last_not_of(" \t");
  return text.substr(begin, end - begin + 1);
}

/// An axis name or "x,y,z"; std::nullopt for "auto". Throws std::invalid_argument naming `field`.
std::optional<Eigen::Vector3d> parse_direction(const std::string& raw, const char* field) {
  const std::string text = trim(raw);
  if (text == "auto") return std::nullopt;
  static const std::pair<const char*, Eigen::Vector3d> axes[] = {
      {"+x", Eigen::Vector3d::UnitX()},  {"-x", -Eigen::Vector3d::UnitX()},
      {"+y", Eigen::Vector3d::UnitY()},  {"-y", -Eigen::Vector3d::UnitY()},
      {"+z", Eigen::Vector3d::UnitZ()},  {"-z", -Eigen::Vector3d::UnitZ()},
      {"x", Eigen::Vector3d::UnitX()},   {"y", Eigen::Vector3d::UnitY()},
      {"z", Eigen::Vector3d::UnitZ()}};
  for (const auto& [name, axis] : axes) {
    if (text == name) return axis;
  }
  auto bad = [&](const std::string& why) {
    return std::invalid_argument(std::string(field) + " = '" + raw + "': " + why);
  };
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    parts.push_back(trim(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (parts.size() != 3) throw bad("must be auto, one of +x -x +y -y +z -z, or a vector \"x,y,z\"");
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) {
    const std::string& part = parts[k];
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v[k]);
    if (part.empty() || ec != std::errc() || end != part.data() + part.size()) {
      throw bad("'" + part + "' is not a number; expected auto, +x -x +y -y +z -z or \"x,y,z\"");
    }
  }
  if (!v.allFinite() || !(v.norm() > 1e-12)) throw bad("the vector must be finite and non-zero");
  return v.normalized();
}

/// Area-weighted moments of the surface: the centroid and the covariance of a uniform density
/// over the triangles (exact: a triangle's second moment about the origin is
/// A/12 (a a^T + b b^T + c c^T + s s^T) with s = a + b + c).
struct SurfaceMoments {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  double area = 0;
};

SurfaceMoments surface_moments(const TriMesh& mesh) {
  // About a point inside the mesh, so large coordinates do not cost precision.
  const Eigen::Vector3d shift = mesh.vertices.front();
  SurfaceMoments m;
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]] - shift, b = mesh.vertices[t[1]] - shift,
                          c = mesh.vertices[t[2]] - shift;
    const double area = 0.5 * (b - a).cross(c - a).norm();
    const Eigen::Vector3d s = a + b + c;
    m.area += area;
    m.centroid += area * s / 3;
    second += area / 12 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  if (!(m.area > 0)) throw std::runtime_error("the mesh has no area");
  m.centroid /= m.area;
  m.covariance = second / m.area - m.centroid * m.centroid.transpose();
  m.centroid += shift;
  return m;
}

/// Principal directions of `covariance` restricted to the plane perpendicular to `normal`:
/// (largest, smaller) spread directions and their variances.
struct PlaneAxes {
  Eigen::Vector3d major, minor;
  double major_variance = 0, minor_variance = 0;
};

PlaneAxes plane_axes(const Eigen::Matrix3d& covariance, const Eigen::Vector3d& normal) {
  const Eigen::Vector3d u = normal.unitOrthogonal(), v = normal.cross(u);
  Eigen::Matrix<double, 3, 2> B;
  B << u, v;
  const Eigen::Matrix2d C = B.transpose() * covariance * B;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(C);
  PlaneAxes axes;
  axes.major = (B * solver.eigenvectors().col(1)).normalized();
  axes.minor = (B * solver.eigenvectors().col(0)).normalized();
  axes.major_variance = std::max(solver.eigenvalues()[1], 0.0);
  axes.minor_variance = std::max(solver.eigenvalues()[0], 0.0);
  return axes;
}

/// The faces facing each way along an axis: mean normal and the flat share of the area.
struct SideEvidence {
  Eigen::Vector3d mean_normal = Eigen::Vector3d::Zero();  ///< unit (zero when no faces)
  double area = 0;
  double flat = 0;  ///< share of `area` within kFlatDeg of mean_normal
};

std::pair<SideEvidence, SideEvidence> sides(const TriMesh& mesh, const Eigen::Vector3d& axis) {
  SideEvidence plus, minus;
  const double facing = std::cos(kSideDeg * kDeg);
  // Unit normal and area of each face; computed again in the second pass rather than stored
  // (32 bytes a face, which on a large mesh cost more in memory traffic than the arithmetic).
  auto for_each_face = [&mesh](auto&& visit) {
    for (const auto& t : mesh.triangles) {
      const Eigen::Vector3d n2 = (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                                     .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
      const double twice_area = n2.norm();
      if (!(twice_area > 0)) continue;
      visit(Eigen::Vector3d(n2 / twice_area), twice_area / 2);
    }
  };
  for_each_face([&](const Eigen::Vector3d& n, double area) {
    const double c = n.dot(axis);
    if (c > facing) {
      plus.mean_normal += n * area;
      plus.area += area;
    } else if (c < -facing) {
      minus.mean_normal += n * area;
      minus.area += area;
    }
  });
  const double flat = std::cos(kFlatDeg * kDeg);
  for (SideEvidence* side : {&plus, &minus}) {
    if (side->mean_normal.norm() > 0) side->mean_normal.normalize();
  }
  double plus_flat = 0, minus_flat = 0;
  for_each_face([&](const Eigen::Vector3d& n, double area) {
    if (plus.area > 0 && n.dot(plus.mean_normal) > flat) plus_flat += area;
    if (minus.area > 0 && n.dot(minus.mean_normal) > flat) minus_flat += area;
  });
  plus.flat = plus.area > 0 ? plus_flat / plus.area : 0;
  minus.flat = minus.area > 0 ? minus_flat / minus.area : 0;
  return {plus, minus};
}

std::pair<double, double> end_widths(const TriMesh& mesh, const Eigen::Vector3d& toe,
                                     const Eigen::Vector3d& side) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& v : mesh.vertices) {
    lo = std::min(lo, toe.dot(v));
    hi = std::max(hi, toe.dot(v));
  }
  const double middle = (lo + hi) / 2;
  double front_min = INFINITY, front_max = -INFINITY, back_min = INFINITY, back_max = -INFINITY;
  for (const auto& v : mesh.vertices) {
    const double s = side.dot(v);
    if (toe.dot(v) >= middle) {
      front_min = std::min(front_min, s);
      front_max = std::max(front_max, s);
    } else {
      back_min = std::min(back_min, s);
      back_max = std::max(back_max, s);
    }
  }
  return {std::max(0.0, front_max - front_min), std::max(0.0, back_max - back_min)};
}

double spread_confidence(double major_variance, double minor_variance) {
  if (!(minor_variance > 0)) return 1;
  const double ratio = std::sqrt(major_variance / minor_variance);
  return std::clamp((ratio - 1) / (kCertainSpread - 1), 0.0, 1.0);
}

std::string fixed(double v, int digits = 2) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

/// Frame from axes (z = up, x = toe made perpendicular) and the origin rule.
SoleFrame make_frame(const TriMesh& mesh, const Eigen::Vector3d& up, const Eigen::Vector3d& toe) {
  Eigen::Matrix3d R_mesh_sole;
  R_mesh_sole.col(2) = up.normalized();
  R_mesh_sole.col(0) = (toe - toe.dot(R_mesh_sole.col(2)) * R_mesh_sole.col(2)).normalized();
  R_mesh_sole.col(1) = R_mesh_sole.col(2).cross(R_mesh_sole.col(0));
  Eigen::AlignedBox3d box_sole;
  for (const auto& v : mesh.vertices) box_sole.extend(R_mesh_sole.transpose() * v);
  Eigen::Vector3d origin_sole = box_sole.center();
  origin_sole.z() = box_sole.max().z();
  SoleFrame frame;
  frame.T_mesh_sole.linear() = R_mesh_sole;
  frame.T_mesh_sole.translation() = R_mesh_sole * origin_sole;
  return frame;
}

}  // namespace

Eigen::AlignedBox3d bounding_box(const TriMesh& mesh) {
  if (mesh.vertices.empty()) throw std::invalid_argument("the mesh has no vertices");
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices) box.extend(v);
  return box;
}

void OrientOptions::validate() const {
  const auto u = parse_direction(up, "up");
  const auto t = parse_direction(toe, "toe");
  if (u && t && std::abs(u->dot(*t)) > std::cos(kMinAngleDeg * kDeg)) {
    throw std::invalid_argument("toe = '" + toe + "' is not perpendicular to up = '" + up +
                                "' (they must be at least " + fixed(kMinAngleDeg, 0) +
                                " deg from parallel)");
  }
}

SoleFrame orient(const TriMesh& mesh, const OrientOptions& options) {
  options.validate();
  if (mesh.vertices.empty() || mesh.triangles.empty()) throw std::runtime_error("the mesh is empty");
  const std::optional<Eigen::Vector3d> given_up = parse_direction(options.up, "up");
  const std::optional<Eigen::Vector3d> given_toe = parse_direction(options.toe, "toe");
  if (given_up && given_toe) {
    SoleFrame frame = make_frame(mesh, *given_up, *given_toe);
    frame.method = "config";
    frame.confidence = 1;
    return frame;
  }

  const SurfaceMoments moments = surface_moments(mesh);
  double confidence = 1;
  Eigen::Vector3d up;
  if (given_up) {
    up = *given_up;
  } else {
    // 1. The thinnest direction (perpendicular to a given toe).
    Eigen::Vector3d axis;
    if (given_toe) {
      const PlaneAxes across = plane_axes(moments.covariance, *given_toe);
      axis = across.minor;
      confidence = std::min(confidence, spread_confidence(across.major_variance, across.minor_variance));
    } else {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(moments.covariance);
      axis = solver.eigenvectors().col(0).normalized();
      confidence = std::min(confidence, spread_confidence(std::max(solver.eigenvalues()[1], 0.0),
                                                          std::max(solver.eigenvalues()[0], 0.0)));
    }
    // 2. The flatter side is the bottom; refine the axis to its mean normal.
    const auto [plus, minus] = sides(mesh, axis);
    const bool plus_is_bottom = plus.flat > minus.flat;
    const SideEvidence& bottom = plus_is_bottom ? plus : minus;
    const SideEvidence& top = plus_is_bottom ? minus : plus;
    up = bottom.area > 0 ? Eigen::Vector3d(-bottom.mean_normal) : (plus_is_bottom ? -axis : axis);
    if (given_toe) up = (up - up.dot(*given_toe) * *given_toe).normalized();
    if (up.dot(plus_is_bottom ? -axis : axis) < std::cos(kSideDeg * kDeg)) {
      up = plus_is_bottom ? -axis : axis;  // the mean normal strayed: keep the principal axis
    }
    confidence = std::min(confidence, std::clamp((bottom.flat - top.flat) / kCertainFlatness, 0.0, 1.0));
  }

  Eigen::Vector3d toe;
  if (given_toe) {
    toe = *given_toe;
  } else {
    // 3. The longest direction across up, toward the wider end.
    const PlaneAxes plane = plane_axes(moments.covariance, up);
    confidence = std::min(confidence, spread_confidence(plane.major_variance, plane.minor_variance));
    toe = plane.major;
    const auto [front, back] = end_widths(mesh, toe, up.cross(toe));
    if (back > front) toe = -toe;
    const double wide = std::max(front, back), narrow = std::min(front, back);
    const double ratio = narrow > 0 ? wide / narrow : kCertainWidth;
    confidence = std::min(confidence, std::clamp((ratio - 1) / (kCertainWidth - 1), 0.0, 1.0));
  }
  SoleFrame frame = make_frame(mesh, up, toe);
  frame.method = "auto";
  frame.confidence = confidence;
  return frame;
}

OrientEvidence orient_evidence(const TriMesh& mesh, const SoleFrame& frame) {
  if (mesh.vertices.empty() || mesh.triangles.empty()) throw std::runtime_error("the mesh is empty");
  const Eigen::Matrix3d R = frame.T_mesh_sole.linear();
  const Eigen::Vector3d x = R.col(0), y = R.col(1), z = R.col(2);
  OrientEvidence e;
  const auto [plus, minus] = sides(mesh, z);
  e.flat_up = plus.flat;
  e.flat_down = minus.flat;
  const auto [front, back] = end_widths(mesh, x, y);
  e.width_toe_mm = front;
  e.width_heel_mm = back;
  const SurfaceMoments m = surface_moments(mesh);
  const double vx = x.dot(m.covariance * x), vy = y.dot(m.covariance * y), vz = z.dot(m.covariance * z);
  e.thickness_ratio = vz > 0 ? std::sqrt(std::min(vx, vy) / vz) : INFINITY;
  e.length_ratio = vy > 0 ? std::sqrt(vx / vy) : INFINITY;
  auto clamp01 = [](double v) { return std::clamp(v, 0.0, 1.0); };
  e.up_confidence = std::min(clamp01((e.thickness_ratio - 1) / (kCertainSpread - 1)),
                             clamp01((e.flat_down - e.flat_up) / kCertainFlatness));
  const double width_ratio = e.width_heel_mm > 0 ? e.width_toe_mm / e.width_heel_mm : kCertainWidth;
  e.toe_confidence = std::min(clamp01((e.length_ratio - 1) / (kCertainSpread - 1)),
                              clamp01((width_ratio - 1) / (kCertainWidth - 1)));

  std::ostringstream why;
  why << "flat share of the faces facing +z " << fixed(e.flat_up) << ", -z " << fixed(e.flat_down);
  if (e.flat_up > e.flat_down) why << " (+z looks like the flat outsole: is up reversed?)";
  else if (e.flat_down - e.flat_up < 0.1) why << " (both sides similar: set orient.up if unsure)";
  why << "; width at the toe " << fixed(e.width_toe_mm, 1) << " mm, heel " << fixed(e.width_heel_mm, 1)
      << " mm";
  if (e.width_toe_mm < e.width_heel_mm) why << " (the heel is wider: is toe reversed?)";
  if (e.thickness_ratio < kCertainSpread) {
    why << "; z is not clearly the thinnest direction (ratio " << fixed(e.thickness_ratio)
        << "): for a whole shoe or an upper set orient.up";
  }
  e.reason = why.str();
  return e;
}

}  // namespace solepath::geometry
