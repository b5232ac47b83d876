// Read-only simulator state shared by every pipeline through fn::Resources:
// a scene's BVH, renderer and navigation grids (one per storey), and parsed
// episode files.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "feudalnav/framework/resources.hpp"
#include "feudalnav/sim/episodes.hpp"
#include "feudalnav/sim/floors.hpp"
#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/renderer.hpp"

namespace fn::actors {

struct SceneAssets {
  std::shared_ptr<const sim::RayScene> rays;
  std::unique_ptr<sim::Renderer> renderer;
  /// The grid of each storey, built when an episode on it first starts.
  std::unique_ptr<sim::FloorGrids> grids;
  std::string spec;  ///< the scene spec it was loaded from (for messages)

  /// The grid of the storey at height y. Throws naming the scene file when the
  /// scene cannot be gridded.
  const sim::NavGrid& grid_at(float y) const;
};

/// The assets of `scene_spec` rendered with `camera`, built once per executor. `floor_band` > 0
/// keeps only surfaces within that height of each storey's floor (sim::NavGridConfig::band_every_storey);
/// 0 is the default rule. `surface` says where walkable surfaces come from (rays, or Recast's
/// heightfield: sim::WalkableSurface).
std::shared_ptr<const SceneAssets> scene_assets(Resources& resources, const std::string& scene_spec,
                                                const sim::CameraConfig& camera, double floor_band = 0,
                                                sim::WalkableSurface surface = sim::WalkableSurface::Rays);

/// Every episode of an episode directory (its six category files, interleaved
/// so that the first 6n episodes hold n of each category) or of one file; a
/// comma-separated list of them gives their episodes one source after another.
std::shared_ptr<const std::vector<sim::Episode>> episode_list(Resources& resources, const std::string& paths);

}  // namespace fn::actors
