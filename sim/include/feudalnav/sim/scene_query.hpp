// Geometric queries on a scene that tools need without a navigation grid:
// a free standing spot for a default camera pose.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "feudalnav/sim/raycast.hpp"

namespace fn::sim {

/// True if an agent of `radius` can stand at floor point `p` (x, z; y is
/// found): a floor within 0.25 m above to 0.5 m below p.y, nothing within `radius` at
/// knee, waist and head height, and head room up to `height`. Returns the
/// standing position (on the floor) when free.
std::optional<Eigen::Vector3f> standing_spot(const RayScene& scene, const Eigen::Vector3f& p, float radius = 0.25f,
                                             float height = 1.5f);

/// A free standing spot near the scene centre (or, for generated houses, the
/// first room with one), searched outward in a spiral. nullopt if none.
std::optional<Eigen::Vector3f> default_spot(const RayScene& scene);

/// A free standing spot within `max_radius` of `centre` (x, z; floor found below), spiral search.
std::optional<Eigen::Vector3f> free_spot_near(const RayScene& scene, const Eigen::Vector3f& centre,
                                              float max_radius = 3.0f);

}  // namespace fn::sim

namespace fn::sim {
/// The yaw (radians) from `position` with the most open view: the one of
/// `steps` headings whose horizontal depth samples have the largest median.
float most_open_yaw(const RayScene& scene, const Eigen::Vector3f& position, float eye_height = 1.25f, int steps = 12);
}  // namespace fn::sim
