// The only translation unit that sees Embree.
#include "solepath/geometry/ray_caster.hpp"

#include <embree3/rtcore.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace solepath::geometry {

namespace {

// Embree reports its errors through this callback; we keep the first one and throw it after the
// call returns (throwing through Embree's C frames would not be safe).
void record_error(void* user, RTCError code, const char* text) {
  auto* first = static_cast<std::string*>(user);
  if (code != RTC_ERROR_NONE && first->empty()) first->assign(text ? text : "unknown error");
}

/// Moller-Trumbore in double precision, to refine Embree's single-precision hit.
bool intersect_triangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b, const Eigen::Vector3d& c, double& t) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const Eigen::Vector3d p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-300) return false;
  const Eigen::Vector3d s = o - a;
  const Eigen::Vector3d q = s.cross(e1);
  t = e2.dot(q) / det;
  return std::isfinite(t);
}

}  // namespace

struct RayCaster::Impl {
  std::shared_ptr<const TriMesh> mesh;  // shared, so the caster stays valid without a copy
  std::vector<float> vertices;      // x, y, z, pad per vertex (Embree reads 16 bytes)
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::string error;

  void check() const {
    if (!error.empty()) throw std::runtime_error("embree: " + error);
  }

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

RayCaster::RayCaster(std::shared_ptr<const TriMesh> shared_mesh) : impl_(std::make_unique<Impl>()) {
  if (!shared_mesh) throw std::invalid_argument("RayCaster: no mesh");
  Impl& m = *impl_;
  m.mesh = std::move(shared_mesh);
  const TriMesh& mesh = *m.mesh;
  m.vertices.resize(4 * mesh.vertices.size() + 4);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) m.vertices[4 * i + k] = static_cast<float>(mesh.vertices[i][k]);
  }
  m.device = rtcNewDevice(nullptr);
  if (!m.device) throw std::runtime_error("embree: cannot create a device");
  rtcSetDeviceErrorFunction(m.device, record_error, &m.error);
  m.scene = rtcNewScene(m.device);
  // COMPACT: the tree refers to the shared buffers instead of copying the triangles into its
  // leaves (Embree 3, rtcSetSceneFlags), which saves memory on large meshes.
  rtcSetSceneFlags(m.scene, RTC_SCENE_FLAG_COMPACT);
  // LOW: Embree's fast (Morton-code) builder. A run casts a few thousand rays, so building a
  // better tree costs more than it saves (Embree 3 API, rtcSetSceneBuildQuality).
  rtcSetSceneBuildQuality(m.scene, RTC_BUILD_QUALITY_LOW);
  RTCGeometry geometry = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                             m.vertices.data(), 0, 4 * sizeof(float), mesh.vertices.size());
  // The mesh's own triangles are the index buffer: three int32 each, 12 bytes apart, indices
  // checked non-negative by the import; the mesh lives as long as the caster.
  static_assert(sizeof(Eigen::Vector3i) == 3 * sizeof(unsigned), "Vector3i must be packed");
  rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                             mesh.triangles.data(), 0, sizeof(Eigen::Vector3i),
                             mesh.triangles.size());
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(m.scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(m.scene);
  m.check();
}

RayCaster::~RayCaster() = default;
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;

const TriMesh& RayCaster::mesh() const noexcept { return *impl_->mesh; }

RayHit RayCaster::first_hit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                            double t_max) const {
  RayHit result;
  const double length = direction.norm();
  if (!(length > 0) || !origin.allFinite()) return result;
  const Eigen::Vector3d d = direction / length;

  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit ray{};
  ray.ray.org_x = static_cast<float>(origin.x());
  ray.ray.org_y = static_cast<float>(origin.y());
  ray.ray.org_z = static_cast<float>(origin.z());
  ray.ray.dir_x = static_cast<float>(d.x());
  ray.ray.dir_y = static_cast<float>(d.y());
  ray.ray.dir_z = static_cast<float>(d.z());
  ray.ray.tnear = 0.0f;
  ray.ray.tfar = std::isfinite(t_max) ? static_cast<float>(t_max)
                                      : std::numeric_limits<float>::infinity();
  ray.ray.mask = 0xFFFFFFFFu;
  ray.ray.time = 0.0f;
  ray.ray.flags = 0;
  ray.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  ray.hit.primID = RTC_INVALID_GEOMETRY_ID;
  ray.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &ray);
  if (ray.hit.geomID == RTC_INVALID_GEOMETRY_ID) return result;

  const TriMesh& mesh = *impl_->mesh;
  const Eigen::Vector3i& f = mesh.triangles[ray.hit.primID];
  const Eigen::Vector3d& a = mesh.vertices[f[0]];
  const Eigen::Vector3d& b = mesh.vertices[f[1]];
  const Eigen::Vector3d& c = mesh.vertices[f[2]];
  double t = ray.ray.tfar;
  intersect_triangle(origin, d, a, b, c, t);  // keeps Embree's t if the triangle is degenerate
  result.hit = true;
  result.t = t;
  result.point = origin + t * d;
  result.triangle = static_cast<int>(ray.hit.primID);
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double n_norm = n.norm();
  result.face_normal = n_norm > 0 ? Eigen::Vector3d(n / n_norm) : Eigen::Vector3d::Zero();
  return result;
}

}  // namespace solepath::geometry
