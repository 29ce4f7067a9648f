// Synthetic scans (sample_scan.hpp): area-uniform samples of the faces turned toward the scanner,
// kept where a ray toward the scanner is not blocked by the part, then noise, table and strays.
#include "solepath/geometry/sample_scan.hpp"

#include "solepath/geometry/ray_caster.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>

namespace solepath::geometry {

namespace {

void require(bool ok, const char* field, double value, const char* rule) {
  if (ok) return;
  std::ostringstream message;
  message << field << " = " << value << ": " << rule;
  throw std::invalid_argument(message.str());
}

}  // namespace

void ScanOptions::validate() const {
  // A sole has about 5e4 mm^2 of visible surface: 100 points/mm^2 is 5 million points already.
  require(density > 0 && density <= 100, "density", density, "must be above 0 and at most 100 points per mm^2");
  require(noise_mm >= 0 && noise_mm <= 10, "noise_mm", noise_mm, "must be from 0 to 10 mm");
  require(view.allFinite() && view.norm() > 1e-9, "view", view.norm(), "must be a nonzero direction");
  require(table_margin_mm >= 0 && table_margin_mm <= 1000, "table_margin_mm", table_margin_mm,
          "must be from 0 to 1000 mm");
  require(stray_fraction >= 0 && stray_fraction <= 0.5, "stray_fraction", stray_fraction,
          "must be from 0 to 0.5");
  require(std::isfinite(tilt_deg) && std::abs(tilt_deg) <= 180, "tilt_deg", tilt_deg,
          "must be from -180 to 180");
  require(unit_mm > 0 && std::isfinite(unit_mm), "unit_mm", unit_mm, "must be above 0");
}

SampleScan sample_scan(const TriMesh& mesh, const ScanOptions& options) {
  options.validate();
  if (mesh.triangles.empty()) throw std::invalid_argument("sample_scan: the mesh has no triangles");
  SampleScan scan;
  const Eigen::Vector3d view = options.view.normalized();

  // The part tilted, then lowered onto the table (z = 0 at its lowest point).
  const Eigen::Matrix3d tilt(
      Eigen::AngleAxisd(options.tilt_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitX()));
  auto placed = std::make_shared<TriMesh>(mesh);
  double lowest = INFINITY;
  for (auto& v : placed->vertices) {
    v = tilt * v;
    lowest = std::min(lowest, v.z());
  }
  for (auto& v : placed->vertices) v.z() -= lowest;
  scan.part_to_scan = Eigen::Translation3d(0, 0, -lowest) * Eigen::Isometry3d(tilt);
  const RayCaster caster(placed);

  std::mt19937 random(options.seed);
  std::uniform_real_distribution<double> uniform(0, 1);
  std::normal_distribution<double> noise(0, options.noise_mm > 0 ? options.noise_mm : 1);
  const double sigma = options.noise_mm;
  auto add = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    Eigen::Vector3d q = p;
    if (sigma > 0) q += Eigen::Vector3d(noise(random), noise(random), noise(random));
    scan.points.push_back(q / options.unit_mm);
    scan.normals.push_back(n);
  };
  // A ray toward the scanner from just outside the surface: blocked means unseen.
  constexpr double kLift = 1e-3;  // mm, clears the point's own triangle
  auto seen = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    return !caster.first_hit(p + kLift * n, view).hit;
  };
  auto draws = [&](double expected) {
    auto count = static_cast<std::size_t>(expected);
    if (uniform(random) < expected - static_cast<double>(count)) ++count;
    return count;
  };

  Eigen::AlignedBox3d box;
  for (const auto& v : placed->vertices) box.extend(v);
  for (const auto& t : placed->triangles) {
    const Eigen::Vector3d a = placed->vertices[t[0]], b = placed->vertices[t[1]],
                          c = placed->vertices[t[2]];
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    const double twice_area = cross.norm();
    if (!(twice_area > 0)) continue;
    const Eigen::Vector3d n = cross / twice_area;
    if (n.dot(view) < -1e-9) continue;  // faces away; walls seen edge-on are kept
    const std::size_t count = draws(0.5 * twice_area * options.density);
    for (std::size_t k = 0; k < count; ++k) {
      double u = uniform(random), w = uniform(random);
      if (u + w > 1) {
        u = 1 - u;
        w = 1 - w;
      }
      const Eigen::Vector3d p = a + u * (b - a) + w * (c - a);
      if (!seen(p, n)) continue;
      add(p, n);
      ++scan.surface;
    }
  }

  const Eigen::Vector2d margin = Eigen::Vector2d::Constant(options.table_margin_mm);
  const Eigen::Vector2d lo = box.min().head<2>() - margin, hi = box.max().head<2>() + margin;
  if (options.table_margin_mm > 0 && view.z() > 0) {
    const Eigen::Vector2d size = hi - lo;
    const std::size_t count = draws(size.prod() * options.density);
    for (std::size_t k = 0; k < count; ++k) {
      const Eigen::Vector3d p(lo.x() + uniform(random) * size.x(), lo.y() + uniform(random) * size.y(), 0);
      if (!seen(p, Eigen::Vector3d::UnitZ())) continue;
      add(p, Eigen::Vector3d::UnitZ());
      ++scan.table;
    }
  }
  const auto strays = static_cast<std::size_t>(
      options.stray_fraction * static_cast<double>(scan.surface + scan.table));
  const double top = box.max().z() + 30;
  for (std::size_t k = 0; k < strays; ++k) {
    const Eigen::Vector3d p(lo.x() + uniform(random) * (hi.x() - lo.x()),
                            lo.y() + uniform(random) * (hi.y() - lo.y()), uniform(random) * top);
    scan.points.push_back(p / options.unit_mm);
    scan.normals.push_back(view);
    ++scan.strays;
  }
  // Scanners write points in no particular order; shuffled so no reader relies on one.
  std::vector<std::size_t> order(scan.points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), random);
  std::vector<Eigen::Vector3d> points(order.size()), normals(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    points[i] = scan.points[order[i]];
    normals[i] = scan.normals[order[i]];
  }
  scan.points = std::move(points);
  scan.normals = std::move(normals);
  return scan;
}

}  // namespace solepath::geometry
