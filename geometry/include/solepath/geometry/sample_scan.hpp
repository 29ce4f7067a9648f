// Synthetic scans with a known answer: what a scanner sees of a mesh - the faces it looks at,
// sampled at a given density, each point kept only where a ray toward the scanner leaves the part
// unobstructed, with Gaussian noise - plus the table the part lies on and stray points, the part
// optionally tilted on the table, in a chosen length unit. `solepath sample --scan` writes these
// with the true rim beside them (docs/samples.md, "Scans").
#pragma once

#include "solepath/geometry/types.hpp"

#include <Eigen/Geometry>

#include <vector>

namespace solepath::geometry {

struct ScanOptions {
  double density = 3;            ///< points per mm^2 of surface area (of what the scanner sees)
  double noise_mm = 0.2;         ///< Gaussian noise, sigma of each coordinate, mm
  Eigen::Vector3d view{0, 0, 1}; ///< toward the scanner, scan frame (orthographic; table z = 0)
  double table_margin_mm = 30;   ///< table seen this far around the part's footprint; 0 = none
  double stray_fraction = 0.005; ///< stray points, as a fraction of the others, in the box above
  double tilt_deg = 0;           ///< part turned about its x axis (heel to toe) on the table
  double unit_mm = 1;            ///< the file's length unit in mm (1 mm, 10 cm, 1000 m, 25.4 in)
  unsigned seed = 1;
  void validate() const;         ///< throws std::invalid_argument naming the field
};

struct SampleScan {
  std::vector<Eigen::Vector3d> points;   ///< in the file's unit, scan frame
  std::vector<Eigen::Vector3d> normals;  ///< unit, the true surface normal at each point (+z: table, strays)
  std::size_t surface = 0, table = 0, strays = 0;
  /// Part frame (the mesh's, mm) to scan frame (mm): the tilt, then the part set on the table
  /// (z = 0 is the table, the part's lowest point touches it). Apply it to the true rim.
  Eigen::Isometry3d part_to_scan = Eigen::Isometry3d::Identity();
};

/// Scans `mesh` (mm, oriented outward): tilted, set on the table, seen along -view (the default
/// looks straight down on the table; a tilt of 180 deg shows the part's underside).
SampleScan sample_scan(const TriMesh& mesh, const ScanOptions& options);

}  // namespace solepath::geometry
