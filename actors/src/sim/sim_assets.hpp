// Read-only simulator state shared by every pipeline through fn::Resources:
// a scene's BVH, renderer and navigation grid, and parsed episode files.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "feudalnav/framework/resources.hpp"
#include "feudalnav/sim/episodes.hpp"
#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/renderer.hpp"

namespace fn::actors {

struct SceneAssets {
  std::shared_ptr<const sim::RayScene> rays;
  std::unique_ptr<sim::Renderer> renderer;
  sim::NavGrid grid;
};

/// The assets of `scene_spec` rendered with `camera`, built once per executor.
std::shared_ptr<const SceneAssets> scene_assets(Resources& resources, const std::string& scene_spec,
                                                const sim::CameraConfig& camera);

/// Every episode of an episode directory (its six category files, interleaved
/// so that the first 6n episodes hold n of each category) or of one file; a
/// comma-separated list of them gives their episodes one source after another.
std::shared_ptr<const std::vector<sim::Episode>> episode_list(Resources& resources, const std::string& paths);

}  // namespace fn::actors
