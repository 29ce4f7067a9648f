// Synthetic scans of the procedural soles, for the tests that feed scans to the chain: what a
// scanner above the sole sees (top and walls, Gaussian noise, stray outliers, the floor around
// it), and writers of the scan formats import reads (PCD 0.7 ASCII, PLY binary point set, XYZ).
#pragma once

#include "solepath/geometry/sample_sole.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace solepath::test {

using Points = std::vector<Eigen::Vector3d>;

struct Scan {
  Points points;
  std::size_t surface = 0, floor = 0, outliers = 0;
};

inline bool inside(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  bool in = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const auto &a = polygon[i], &b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      in = !in;
    }
  }
  return in;
}

/// What a scanner above the sole sees: faces not facing down, sampled uniformly by area at
/// `density` points per mm^2, plus the floor (z = 0) in a 30 mm margin outside the outline, plus
/// uniform outliers in the box above it; every coordinate with Gaussian noise of `sigma`.
inline Scan simulate_scan(const geometry::SampleSole& sole, double density, double sigma, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(0, 1);
  std::normal_distribution<double> noise(0, sigma);
  auto noisy = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(p.x() + noise(random), p.y() + noise(random), p.z() + noise(random));
  };
  Scan scan;
  const auto& m = sole.mesh;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.normalized().z() < -0.5) continue;  // the bottom lies on the floor, unseen
    const double expected = 0.5 * n.norm() * density;
    std::size_t count = static_cast<std::size_t>(expected);
    if (uniform(random) < expected - static_cast<double>(count)) ++count;
    for (std::size_t k = 0; k < count; ++k) {
      double u = uniform(random), v = uniform(random);
      if (u + v > 1) {
        u = 1 - u;
        v = 1 - v;
      }
      scan.points.push_back(noisy(a + u * (b - a) + v * (c - a)));
      ++scan.surface;
    }
  }
  std::vector<Eigen::Vector2d> outline;
  for (int i = 0; i < 4000; ++i) outline.push_back(sole.shape.outline(2 * std::numbers::pi * i / 4000));
  Eigen::AlignedBox2d box;
  for (const auto& p : outline) box.extend(p);
  box.extend(box.min() - Eigen::Vector2d(30, 30));
  box.extend(box.max() + Eigen::Vector2d(30, 30));
  const double floor_area = box.sizes().prod();
  const auto floor_samples = static_cast<std::size_t>(floor_area * density);
  for (std::size_t k = 0; k < floor_samples; ++k) {
    const Eigen::Vector2d p(box.min().x() + uniform(random) * box.sizes().x(),
                            box.min().y() + uniform(random) * box.sizes().y());
    if (inside(outline, p)) continue;
    scan.points.push_back(noisy({p.x(), p.y(), 0}));
    ++scan.floor;
  }
  const std::size_t outliers = (scan.surface + scan.floor) / 200;  // 0.5 %
  for (std::size_t k = 0; k < outliers; ++k) {
    scan.points.emplace_back(box.min().x() + uniform(random) * box.sizes().x(),
                             box.min().y() + uniform(random) * box.sizes().y(), 60 * uniform(random));
    ++scan.outliers;
  }
  std::shuffle(scan.points.begin(), scan.points.end(), random);
  return scan;
}

// ---- scan file writers (PCD 0.7 ASCII, PLY binary point set, XYZ text) -----------------------

inline std::string pcd(const Points& points) {
  std::ostringstream s;
  s << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\n"
    << "TYPE F F F\nCOUNT 1 1 1\nWIDTH " << points.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
    << "POINTS " << points.size() << "\nDATA ascii\n";
  s.precision(9);
  for (const auto& p : points) s << p.x() << " " << p.y() << " " << p.z() << "\n";
  return s.str();
}

inline std::string ply_points(const Points& points) {
  std::string out = "ply\nformat binary_little_endian 1.0\nelement vertex " +
                    std::to_string(points.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  for (const auto& p : points) {
    for (int k = 0; k < 3; ++k) {
      const auto f = static_cast<float>(p[k]);
      out.append(reinterpret_cast<const char*>(&f), 4);
    }
  }
  return out;
}

inline std::string xyz(const Points& points) {
  std::ostringstream s;
  s << "x,y,z\n";  // a header row, as spreadsheets write them
  s.precision(9);
  for (const auto& p : points) s << p.x() << "," << p.y() << "," << p.z() << "\n";
  return s.str();
}

}  // namespace solepath::test
