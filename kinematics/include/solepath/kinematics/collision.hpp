// Distances between solids: the narrow interface in front of FCL (the Flexible Collision Library,
// kinematics/src/collision_fcl.cpp is the one file that includes it). Plain Eigen types in and
// out; units mm; every pose is the solid's own frame in a common frame (the robot base).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <vector>

namespace solepath::kinematics {

/// The points within radius_mm of the segment from a_mm to b_mm (a sphere when a = b).
struct Capsule {
  Eigen::Vector3d a_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d b_mm = Eigen::Vector3d::Zero();
  double radius_mm = 0;
};

/// A triangle mesh as a solid's surface (its inside is not filled: a distance is to the surface).
struct CollisionMesh {
  std::vector<Eigen::Vector3d> vertices;   ///< mm, the solid's frame
  std::vector<Eigen::Vector3i> triangles;  ///< indices into vertices
};

/// One solid in its own frame.
struct Solid {
  enum class Kind { capsule, box, cylinder, mesh };
  Kind kind = Kind::capsule;
  Capsule capsule;                                          ///< kind capsule
  Eigen::Vector3d box_mm = Eigen::Vector3d::Zero();         ///< kind box: edge lengths, centred
  double radius_mm = 0, height_mm = 0;                      ///< kind cylinder: along z, centred
  std::shared_ptr<const CollisionMesh> mesh;                ///< kind mesh

  static Solid make_capsule(const Capsule& capsule);
  static Solid make_box(const Eigen::Vector3d& size_mm);
  static Solid make_cylinder(double radius_mm, double height_mm);
  static Solid make_mesh(std::shared_ptr<const CollisionMesh> mesh);
  /// The largest distance of a point of the solid from its frame's origin (the reach a rotation
  /// about the origin moves it by).
  double reach_mm() const;
};

/// Solids at poses, and the distance between any two. Built once; the moving ones are moved.
class CollisionScene {
 public:
  CollisionScene();
  ~CollisionScene();
  CollisionScene(CollisionScene&&) noexcept;
  CollisionScene& operator=(CollisionScene&&) noexcept;

  /// Adds a solid at pose T_base_solid; returns its index. Throws std::invalid_argument for a
  /// solid without volume or surface (a radius or edge not positive, a mesh without triangles,
  /// an index out of range).
  int add(const Solid& solid, const Eigen::Isometry3d& T_base_solid);
  void move(int index, const Eigen::Isometry3d& T_base_solid);
  int size() const;

  /// Distance between the surfaces of solids i and j, mm; 0 when they touch or overlap (FCL
  /// reports no depth for an overlap of these solids, only that there is one).
  double distance(int i, int j) const;
  /// A lower bound of distance(i, j) from the solids' axis-aligned boxes, cheap: 0 when the boxes
  /// overlap.
  double box_distance(int i, int j) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The distance between two solids at poses (one query, no scene kept).
double solid_distance(const Solid& a, const Eigen::Isometry3d& T_a, const Solid& b,
                      const Eigen::Isometry3d& T_b);

}  // namespace solepath::kinematics
