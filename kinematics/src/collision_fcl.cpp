// CollisionScene on FCL 0.7 (Debian's libfcl-dev, the library MoveIt and Tesseract check with):
// the only file that includes FCL. Capsules, boxes and cylinders are FCL's primitives (each
// centred on its own frame, a capsule and a cylinder along z), a mesh a bounding volume hierarchy
// of rectangle-swept spheres (RSS).
//
// A capsule against a mesh is the distance of its core segment to the mesh less its radius, the
// segment entered as a second hierarchy of one sliver triangle: FCL then takes its mesh-to-mesh
// path (closed-form triangle distances) instead of GJK against every nearby triangle. On the paper
// sole (20 000 triangles) with the gun 10 mm above it that is 15 us a query instead of 3 ms,
// with the same distance to 1e-6 mm.
#include "solepath/kinematics/collision.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/RSS.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace solepath::kinematics {

namespace {

// FCL's iterative solvers (GJK for the pairs without a closed form, capsule-box and anything
// against a triangle) stop within this of the distance; the closed forms (capsule-capsule) are
// exact to rounding. 1e-9 mm is far below anything the check decides on.
constexpr double kDistanceTolerance = 1e-9;
// The sliver triangle standing for a capsule's core segment is this wide (mm): its distances
// differ from the segment's by at most this.
constexpr double kSliverMm = 1e-7;

using MeshModel = fcl::BVHModel<fcl::RSSd>;

bool positive(double v) { return std::isfinite(v) && v > 0; }

/// A segment's frame: the origin at its middle, z along it.
Eigen::Isometry3d segment_frame(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = (a + b) / 2;
  const Eigen::Vector3d d = b - a;
  if (d.norm() > 0) {
    T.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
  }
  return T;
}

struct FclSolid {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  Eigen::Isometry3d T_solid_fcl = Eigen::Isometry3d::Identity();  // FCL's frame in the solid's
  std::shared_ptr<MeshModel> core;  // a capsule's core segment, in the solid's frame
  double core_radius = 0;
  bool is_mesh = false;
};

std::shared_ptr<MeshModel> sliver(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  // Any direction square to the segment (for a point, any at all).
  Eigen::Vector3d side = d.norm() > 0 ? d.unitOrthogonal() : Eigen::Vector3d::UnitX();
  const std::vector<Eigen::Vector3d> vertices = {a, b, b + kSliverMm * side};
  const std::vector<fcl::Triangle> triangles = {fcl::Triangle(0, 1, 2)};
  auto model = std::make_shared<MeshModel>();
  model->beginModel(1, 3);
  model->addSubModel(vertices, triangles);
  model->endModel();
  model->computeLocalAABB();
  return model;
}

FclSolid to_fcl(const Solid& solid) {
  FclSolid out;
  switch (solid.kind) {
    case Solid::Kind::capsule: {
      const Capsule& c = solid.capsule;
      if (!positive(c.radius_mm) || !c.a_mm.allFinite() || !c.b_mm.allFinite()) {
        throw std::invalid_argument("a capsule needs a positive radius and finite ends");
      }
      const double length = (c.b_mm - c.a_mm).norm();
      out.T_solid_fcl = segment_frame(c.a_mm, c.b_mm);
      if (length > 0) {
        out.geometry = std::make_shared<fcl::Capsuled>(c.radius_mm, length);
      } else {
        out.geometry = std::make_shared<fcl::Sphered>(c.radius_mm);
      }
      out.core = sliver(c.a_mm, c.b_mm);
      out.core_radius = c.radius_mm;
      break;
    }
    case Solid::Kind::box:
      if (!(positive(solid.box_mm.x()) && positive(solid.box_mm.y()) && positive(solid.box_mm.z()))) {
        throw std::invalid_argument("a box needs three positive edges");
      }
      out.geometry = std::make_shared<fcl::Boxd>(solid.box_mm.x(), solid.box_mm.y(), solid.box_mm.z());
      break;
    case Solid::Kind::cylinder:
      if (!positive(solid.radius_mm) || !positive(solid.height_mm)) {
        throw std::invalid_argument("a cylinder needs a positive radius and height");
      }
      out.geometry = std::make_shared<fcl::Cylinderd>(solid.radius_mm, solid.height_mm);
      break;
    case Solid::Kind::mesh: {
      if (!solid.mesh || solid.mesh->triangles.empty()) {
        throw std::invalid_argument("a mesh solid needs triangles");
      }
      const CollisionMesh& m = *solid.mesh;
      const int n = static_cast<int>(m.vertices.size());
      std::vector<fcl::Triangle> triangles;
      triangles.reserve(m.triangles.size());
      for (const Eigen::Vector3i& t : m.triangles) {
        if ((t.array() < 0).any() || (t.array() >= n).any()) {
          throw std::invalid_argument("a mesh solid's triangle indexes a vertex it does not have");
        }
        triangles.emplace_back(t.x(), t.y(), t.z());
      }
      auto model = std::make_shared<MeshModel>();
      model->beginModel(static_cast<int>(triangles.size()), n);
      model->addSubModel(m.vertices, triangles);
      model->endModel();
      model->computeLocalAABB();
      out.geometry = model;
      out.is_mesh = true;
      break;
    }
  }
  return out;
}

fcl::DistanceRequestd request() {
  fcl::DistanceRequestd r;
  r.enable_nearest_points = false;
  r.enable_signed_distance = false;
  r.distance_tolerance = kDistanceTolerance;
  r.gjk_solver_type = fcl::GST_INDEP;
  return r;
}

double fcl_distance(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  static const fcl::DistanceRequestd kRequest = request();
  fcl::DistanceResultd result;
  const double d = fcl::distance(&a, &b, kRequest, result);
  return std::max(0.0, d);
}

}  // namespace

Solid Solid::make_capsule(const Capsule& capsule) {
  Solid s;
  s.kind = Kind::capsule;
  s.capsule = capsule;
  return s;
}

Solid Solid::make_box(const Eigen::Vector3d& size_mm) {
  Solid s;
  s.kind = Kind::box;
  s.box_mm = size_mm;
  return s;
}

Solid Solid::make_cylinder(double radius_mm, double height_mm) {
  Solid s;
  s.kind = Kind::cylinder;
  s.radius_mm = radius_mm;
  s.height_mm = height_mm;
  return s;
}

Solid Solid::make_mesh(std::shared_ptr<const CollisionMesh> mesh) {
  Solid s;
  s.kind = Kind::mesh;
  s.mesh = std::move(mesh);
  return s;
}

double Solid::reach_mm() const {
  switch (kind) {
    case Kind::capsule:
      return std::max(capsule.a_mm.norm(), capsule.b_mm.norm()) + capsule.radius_mm;
    case Kind::box:
      return box_mm.norm() / 2;
    case Kind::cylinder:
      return std::hypot(radius_mm, height_mm / 2);
    case Kind::mesh: {
      double r = 0;
      if (mesh) {
        for (const Eigen::Vector3d& v : mesh->vertices) r = std::max(r, v.norm());
      }
      return r;
    }
  }
  return 0;
}

struct CollisionScene::Impl {
  std::vector<Eigen::Isometry3d> T_solid_fcl;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> cores;  // null but for capsules
  std::vector<double> core_radius;
  std::vector<char> is_mesh;
};

CollisionScene::CollisionScene() : impl_(std::make_unique<Impl>()) {}
CollisionScene::~CollisionScene() = default;
CollisionScene::CollisionScene(CollisionScene&&) noexcept = default;
CollisionScene& CollisionScene::operator=(CollisionScene&&) noexcept = default;

int CollisionScene::add(const Solid& solid, const Eigen::Isometry3d& T_base_solid) {
  FclSolid s = to_fcl(solid);
  impl_->objects.push_back(std::make_unique<fcl::CollisionObjectd>(s.geometry));
  impl_->T_solid_fcl.push_back(s.T_solid_fcl);
  impl_->cores.push_back(s.core ? std::make_unique<fcl::CollisionObjectd>(s.core) : nullptr);
  impl_->core_radius.push_back(s.core_radius);
  impl_->is_mesh.push_back(s.is_mesh);
  const int index = static_cast<int>(impl_->objects.size()) - 1;
  move(index, T_base_solid);
  return index;
}

void CollisionScene::move(int index, const Eigen::Isometry3d& T_base_solid) {
  const auto i = static_cast<std::size_t>(index);
  fcl::CollisionObjectd& object = *impl_->objects.at(i);
  const Eigen::Isometry3d T = T_base_solid * impl_->T_solid_fcl[i];
  object.setTransform(T.linear(), T.translation());
  object.computeAABB();
  if (fcl::CollisionObjectd* core = impl_->cores[i].get()) {
    core->setTransform(T_base_solid.linear(), T_base_solid.translation());
    core->computeAABB();
  }
}

int CollisionScene::size() const { return static_cast<int>(impl_->objects.size()); }

double CollisionScene::distance(int i, int j) const {
  const Impl& m = *impl_;
  auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
  if (m.is_mesh.at(a) && m.cores.at(b)) std::swap(a, b);
  if (m.is_mesh.at(b) && m.cores.at(a)) {
    return std::max(0.0, fcl_distance(*m.cores[a], *m.objects[b]) - m.core_radius[a]);
  }
  return fcl_distance(*m.objects.at(a), *m.objects.at(b));
}

double CollisionScene::box_distance(int i, int j) const {
  const fcl::AABBd& a = impl_->objects.at(static_cast<std::size_t>(i))->getAABB();
  const fcl::AABBd& b = impl_->objects.at(static_cast<std::size_t>(j))->getAABB();
  const Eigen::Vector3d gap =
      (a.min_ - b.max_).cwiseMax(b.min_ - a.max_).cwiseMax(Eigen::Vector3d::Zero());
  return gap.norm();
}

double solid_distance(const Solid& a, const Eigen::Isometry3d& T_a, const Solid& b,
                      const Eigen::Isometry3d& T_b) {
  CollisionScene scene;
  const int i = scene.add(a, T_a);
  const int j = scene.add(b, T_b);
  return scene.distance(i, j);
}

}  // namespace solepath::kinematics
