// The RGB-D camera: a pinhole camera that ray-traces a shared RayScene with
// Embree packets and shades hits with the scene's materials.
//
// Conventions (Habitat's): metres, Y up; at yaw 0 the camera looks down -Z;
// yaw theta turns about +Y (counter-clockwise seen from above), so yaw +90 deg
// looks toward -X. Rotations as quaternions are [x, y, z, w].
//
// Depth is z-depth (distance along the optical axis, not along the ray), in
// metres, like Habitat's depth sensor.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "feudalnav/sim/raycast.hpp"

namespace fn::sim {

/// Camera intrinsics, mounting and depth range.
///
/// Defaults follow the paper (640 x 480, 120 deg HFOV) and habitat-lab's default
/// agent: the RGB and depth sensors sit at POSITION [0, 1.25, 0] (1.25 m above
/// the agent's floor position), depth MIN_DEPTH 0, MAX_DEPTH 10 m. NRNS uses
/// habitat-lab's defaults for these.
struct CameraConfig {
  int width = 640;
  int height = 480;
  float hfov_deg = 120.0f;
  float sensor_height = 1.25f;  ///< metres above the agent's (floor) position
  float pitch_deg = 0.0f;       ///< camera tilt about its x axis; + looks up
  float min_depth = 0.0f;       ///< metres
  float max_depth = 10.0f;      ///< metres
  /// Depth outside [min_depth, max_depth], and rays that hit nothing:
  /// false (default) = clamp into the range, as habitat-lab's DepthSensor does
  /// with np.clip (so nothing-hit reads max_depth); true = write 0, as a real
  /// sensor reports "no return".
  bool zero_out_of_range = false;
  /// Lighting: direction *toward* the light (normalised internally).
  Eigen::Vector3f light_dir{0.35f, 0.85f, 0.4f};
  float ambient = 0.38f;    ///< constant term
  float diffuse = 0.32f;    ///< times max(0, n . light_dir)
  float headlight = 0.42f;  ///< times |n . view|, so surfaces facing the camera read brighter
};

/// Where the agent is: floor position (the camera is sensor_height above it) and yaw.
struct Pose {
  Eigen::Vector3f position{0, 0, 0};
  float yaw = 0.0f;  ///< radians about +Y
};

/// An RGB-D observation. rgb: width*height*3 bytes, row-major, top-left origin.
/// depth: width*height floats, metres (see CameraConfig for the range rules).
struct RgbdFrame {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  std::vector<float> depth;
};

/// Quaternion [x, y, z, w] of a yaw about +Y: [0, sin(yaw/2), 0, cos(yaw/2)].
Eigen::Vector4f yaw_to_quaternion(float yaw);
/// Yaw about +Y of a quaternion [x, y, z, w] (its heading; tilt is ignored).
float quaternion_to_yaw(const Eigen::Vector4f& xyzw);
/// The camera's forward direction (unit, horizontal) for a yaw: (-sin yaw, 0, -cos yaw).
Eigen::Vector3f yaw_forward(float yaw);

class Renderer {
 public:
  /// Throws std::invalid_argument for a non-positive size, an HFOV outside
  /// (0, 180) deg, or an empty depth range.
  Renderer(std::shared_ptr<const RayScene> scene, CameraConfig config = {});

  const CameraConfig& config() const { return config_; }
  const RayScene& ray_scene() const { return *scene_; }
  /// Focal length in pixels: (width / 2) / tan(hfov / 2).
  float focal_px() const { return focal_; }

  /// Renders RGB and depth. Const and thread-safe: any number of threads may
  /// render from one Renderer (or several Renderers on one RayScene) at once.
  RgbdFrame render(const Pose& pose) const;
  /// Same, reusing `out`'s buffers (no allocation once sized).
  void render(const Pose& pose, RgbdFrame& out) const;
  /// Same, into caller-owned buffers (a message's, say, so the frame is not
  /// copied again): `rgb` holds width*height*3 bytes, `depth` width*height floats.
  void render(const Pose& pose, std::uint8_t* rgb, float* depth) const;
  /// Depth only (no shading), for callers that need no colour.
  void render_depth(const Pose& pose, std::vector<float>& depth) const;

  /// Traces exactly the rays render() traces, with no shading and no depth
  /// post-processing; writes the raw hit distance per pixel (units of the
  /// camera-space ray whose z is -1, i.e. z-depth; inf for a miss). This is
  /// the raw-Embree baseline of the throughput benchmark.
  void trace_primary(const Pose& pose, std::vector<float>& t) const;

  /// Camera centre in the world for a pose.
  Eigen::Vector3f camera_position(const Pose& pose) const;
  /// World-space direction of the ray through pixel coordinates (px, py)
  /// (continuous; pixel (i, j)'s centre is (i + 0.5, j + 0.5)); its camera-space z is -1.
  Eigen::Vector3f pixel_ray(const Pose& pose, float px, float py) const;
  /// Projects a world point to continuous pixel coordinates; false if it is behind the camera.
  bool project(const Pose& pose, const Eigen::Vector3f& world, Eigen::Vector2f& pixel, float* z_depth = nullptr) const;

 public:
  struct Shading;  // per-mesh lookups and baked textures, shared per RayScene (renderer.cpp)

 private:
  std::shared_ptr<const RayScene> scene_;
  CameraConfig config_;
  float focal_ = 1.0f;
  std::shared_ptr<const Shading> shading_;
  std::shared_ptr<const std::vector<float>> ray_len_;  ///< 1 / camera-space ray length per pixel
};

}  // namespace fn::sim
