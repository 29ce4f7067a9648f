// Plain value types that pass between the geometry stages.
// Units: millimetres and radians. Frames are named in the member names (see DESIGN.md).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace solepath::geometry {

/// Indexed triangle mesh with shared vertices, in the mesh frame (file coordinates scaled to mm).
/// Triangles are counter-clockwise seen from outside the material.
struct TriMesh {
  std::vector<Eigen::Vector3d> vertices;   ///< #V positions, mm
  std::vector<Eigen::Vector3i> triangles;  ///< #F vertex indices into `vertices`
};


/// The sole's own frame: x heel to toe, z out of the bonding surface (toward the tool).
struct SoleFrame {
  Eigen::Isometry3d T_mesh_sole = Eigen::Isometry3d::Identity();
  std::string method = "config";  ///< "auto" or "config"
  double confidence = 1.0;        ///< 0..1, how clearly the data decided the axes
};

/// A closed or open 2D polyline (sole frame xy, mm). A closed loop does not repeat its first point.
struct Polyline2 {
  std::vector<Eigen::Vector2d> points;
  bool closed = true;
};

/// A 3D polyline on the surface with the unit surface normal at every point (pointing out of the
/// material, toward the tool). Mesh frame, mm. A closed loop does not repeat its first point.
struct Polyline3 {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> normals;
  bool closed = true;
};

/// Output of `extract_rim`: the draped rim plus what it was made from, for dumps and reports.
struct Rim {
  Polyline3 rim;               ///< on the bonding surface, mesh frame
  Polyline2 outline;           ///< the sole's outline, sole frame xy
  Polyline2 inset;             ///< the outline inset by the glue margin, sole frame xy
  std::vector<Polyline2> section_loops;  ///< every closed section loop, sole frame xy
  std::vector<double> section_loop_z;     ///< sole-frame z of each of them, mm
  std::string method;          ///< "outline" or "section"
  double section_z = 0;        ///< sole-frame z of the highest section plane, mm
  double top_z = 0;            ///< sole-frame z of the mesh's highest point, mm
  double length_mm = 0;        ///< 3D length of the closed rim
  std::vector<std::string> warnings;
};

/// Output of `resample`: equal arc-length points on the rim, in the direction of travel.
struct RimPath {
  std::vector<Eigen::Vector3d> points;    ///< mesh frame, mm
  std::vector<Eigen::Vector3d> normals;   ///< unit, out of the material
  std::vector<Eigen::Vector3d> tangents;  ///< unit, direction of travel
  std::vector<double> s;                  ///< arc length from the start point, mm
  double length = 0;                      ///< closed-loop length, mm
};

/// A tool axis ik may choose at a path point instead of the nominal one (frames.tolerance_deg):
/// the nominal pose turned about its TCP by `lean` (a rotation in the part frame, applied on the
/// left of the pose's rotation), with what geometry knows of it.
struct AxisCandidate {
  Eigen::Matrix3d lean = Eigen::Matrix3d::Identity();
  double lean_deg = 0;     ///< angle between this axis and the nominal one
  /// The gun's body (a cylinder round the tool axis, so the same at every spin) clears the sole
  /// with this axis; true when it was not tested (no body, or no mesh).
  bool body_clear = true;
};

/// Output of `frames`: one tool pose per path point, in the part frame (= the sole frame).
/// Tool z points into the surface (the approach axis); the position is the TCP target.
struct ToolPath {
  std::vector<Eigen::Isometry3d> T_part_tcp;
  std::string method;          ///< "surface" or "paper"
  std::string tangent_axis;    ///< which tool axis carries the path tangent: "x" or "y"
  /// The spin about the tool z axis is left to ik (frames.spin: optimal): the poses carry the
  /// tangent spin as a starting point, and ik may turn each one about its z axis.
  bool spin_free = false;
  int flips = 0;               ///< sign changes of the approach vector (paper method)
  double max_normal_error_deg = 0;
  /// frames.clear_body_mm: points whose tool axis was leaned (by more than 1 deg) away from the
  /// sole so that the gun's body clears it, and the largest lean (deg, from the axis before).
  int body_leaned_points = 0;
  double max_body_lean_deg = 0;
  /// frames.tolerance_deg: per point, the tool axes ik may choose instead of the pose's own
  /// (empty: only the poses themselves - method paper, or tolerance 0).
  std::vector<std::vector<AxisCandidate>> candidates;
  double tolerance_deg = 0;
  /// Points where no axis within the tolerance clears the gun's body, so that the candidates
  /// offered lean further (the smallest lean that clears, up to 80 deg).
  int beyond_tolerance_points = 0;
};

}  // namespace solepath::geometry
