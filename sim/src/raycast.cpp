// RayScene: one Embree device and scene per Scene; each Mesh becomes one
// triangle geometry whose geometry id equals its index in Scene::meshes, so a
// hit's geomID is directly the mesh index.
#include "feudalnav/sim/raycast.hpp"

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace fn::sim {

struct RayScene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {
void check_device(RTCDevice device, const char* what) {
  RTCError err = rtcGetDeviceError(device);
  if (err != RTC_ERROR_NONE)
    throw std::runtime_error(std::string("Embree error ") + std::to_string(static_cast<int>(err)) + " during " + what);
}
}  // namespace

RayScene::RayScene(std::shared_ptr<const Scene> scene) : scene_(std::move(scene)), impl_(std::make_unique<Impl>()) {
  if (!scene_) throw std::runtime_error("RayScene: null scene");
  if (scene_->triangle_count() == 0) throw std::runtime_error("RayScene: scene '" + scene_->name + "' has no triangles");
  // Threads are owned by the project's pool; Embree's build threads are fine at build time only.
  impl_->device = rtcNewDevice(nullptr);
  if (!impl_->device) throw std::runtime_error("RayScene: rtcNewDevice failed");
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  for (std::size_t i = 0; i < scene_->meshes.size(); ++i) {
    const Mesh& m = scene_->meshes[i];
    RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    const std::size_t nv = m.positions.size(), nt = m.indices.size() / 3;
    // Embree wants at least one triangle per geometry to be meaningful; an empty
    // mesh still gets a (disabled) geometry so ids stay aligned with indices.
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), std::max<std::size_t>(nv, 1)));
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                               3 * sizeof(unsigned), std::max<std::size_t>(nt, 1)));
    if (!v || !idx) {
      rtcReleaseGeometry(geom);
      check_device(impl_->device, "buffer allocation");
      throw std::runtime_error("RayScene: buffer allocation failed");
    }
    for (std::size_t k = 0; k < nv; ++k) {
      v[3 * k] = m.positions[k].x();
      v[3 * k + 1] = m.positions[k].y();
      v[3 * k + 2] = m.positions[k].z();
    }
    if (nv == 0) v[0] = v[1] = v[2] = 0.0f;
    for (std::size_t k = 0; k < 3 * nt; ++k) {
      if (m.indices[k] >= nv)
        throw std::runtime_error("RayScene: mesh '" + m.name + "' has an index out of range");
      idx[k] = m.indices[k];
    }
    if (nt == 0) idx[0] = idx[1] = idx[2] = 0;
    rtcCommitGeometry(geom);
    if (nt == 0) rtcDisableGeometry(geom);
    rtcAttachGeometryByID(impl_->scene, geom, static_cast<unsigned>(i));
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(impl_->scene);
  check_device(impl_->device, "scene build");
}

RayScene::~RayScene() = default;

RayHit RayScene::intersect(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float t_near,
                           float t_far) const {
  RayHit out;
  const float len = dir.norm();
  if (!(len > 0.0f) || !std::isfinite(len)) return out;
  const Eigen::Vector3f d = dir / len;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  rh.ray.org_x = origin.x();
  rh.ray.org_y = origin.y();
  rh.ray.org_z = origin.z();
  rh.ray.dir_x = d.x();
  rh.ray.dir_y = d.y();
  rh.ray.dir_z = d.z();
  // t_near/t_far are given in units of `dir`; convert to the unit direction.
  rh.ray.tnear = t_near * len;
  rh.ray.tfar = t_far >= 1e29f ? std::numeric_limits<float>::infinity() : t_far * len;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.time = 0.0f;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return out;
  out.hit = true;
  out.t = rh.ray.tfar;  // metres along the unit direction, as RayHit documents
  out.mesh = static_cast<int>(rh.hit.geomID);
  out.triangle = static_cast<int>(rh.hit.primID);
  Eigen::Vector3f n(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
  const float nn = n.norm();
  n = nn > 0 ? Eigen::Vector3f(n / nn) : Eigen::Vector3f(-d);
  out.front_face = n.dot(d) <= 0;
  if (!out.front_face) n = -n;
  out.normal = n;
  out.barycentric = Eigen::Vector2f(rh.hit.u, rh.hit.v);
  return out;
}

bool RayScene::occluded(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float t_near,
                        float t_far) const {
  const float len = dir.norm();
  if (!(len > 0.0f) || !std::isfinite(len)) return false;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r;
  r.org_x = origin.x();
  r.org_y = origin.y();
  r.org_z = origin.z();
  r.dir_x = dir.x() / len;
  r.dir_y = dir.y() / len;
  r.dir_z = dir.z() / len;
  r.tnear = t_near * len;
  r.tfar = t_far >= 1e29f ? std::numeric_limits<float>::infinity() : t_far * len;
  r.mask = 0xFFFFFFFFu;
  r.time = 0.0f;
  r.flags = 0;
  rtcOccluded1(impl_->scene, &ctx, &r);
  return r.tfar < 0.0f;  // Embree sets tfar = -inf on an occlusion
}

void* RayScene::embree_scene() const { return impl_->scene; }
void* RayScene::embree_device() const { return impl_->device; }

}  // namespace fn::sim
