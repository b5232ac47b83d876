// RayScene: the Embree BVH of a Scene, built once and shared read-only by
// every renderer and navigation query (Embree's rtcIntersect is thread-safe on
// a committed scene). Embree headers stay out of this header on purpose.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "feudalnav/sim/scene.hpp"

namespace fn::sim {

/// The closest hit of a ray, or `hit == false`.
struct RayHit {
  bool hit = false;
  float t = 0.0f;                      ///< distance along the (normalised) direction
  int mesh = -1;                       ///< index into Scene::meshes
  int triangle = -1;                   ///< triangle within that mesh
  Eigen::Vector3f normal{0, 0, 0};     ///< geometric normal, unit length, facing the ray origin
  /// True when the triangle's own (winding) normal faces the ray origin: for a closed,
  /// outward-wound solid, the ray enters it here; false where it leaves.
  bool front_face = true;
  Eigen::Vector2f barycentric{0, 0};   ///< Embree's (u, v)
};

class RayScene {
 public:
  /// Builds the BVH. Throws std::runtime_error if Embree fails or the scene is empty.
  explicit RayScene(std::shared_ptr<const Scene> scene);
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  /// Closest hit along origin + t * dir for t in [t_near, t_far]; dir need not be unit.
  /// The range is in units of `dir` (so (a, b - a, 0, 1) is the segment a-b); the returned
  /// RayHit::t is metres along the normalised direction (equal when dir is unit).
  RayHit intersect(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float t_near = 0.0f,
                   float t_far = 1e30f) const;
  /// True if anything lies along origin + t * dir, t in [t_near, t_far] (units of `dir`).
  bool occluded(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float t_near, float t_far) const;

  const Scene& scene() const { return *scene_; }
  std::shared_ptr<const Scene> scene_ptr() const { return scene_; }

  /// Opaque Embree handles for code inside sim/ that traces packets or streams
  /// (renderer, raw-throughput benchmark). Cast to RTCScene / RTCDevice there.
  void* embree_scene() const;
  void* embree_device() const;

 private:
  struct Impl;
  std::shared_ptr<const Scene> scene_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fn::sim
