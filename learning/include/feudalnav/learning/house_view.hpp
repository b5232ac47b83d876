// A generated house ready to be walked and looked at by a demonstration
// tool (the scripted demonstrator, the teleoperation window): its scene, the
// navigation grid, a renderer with the agent's camera, and a start pose on
// the house's largest island.
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <string>

#include "feudalnav/sim/agent.hpp"
#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/raycast.hpp"
#include "feudalnav/sim/renderer.hpp"
#include "feudalnav/sim/scene.hpp"

namespace fn::learning {

struct HouseView {
  std::shared_ptr<const sim::Scene> scene;
  std::shared_ptr<const sim::RayScene> rays;
  sim::NavGrid grid;
  std::unique_ptr<sim::Renderer> renderer;
  int island = 0;  ///< the largest island, where the rooms are

  /// Loads `scene_spec` (throws naming it if it cannot) with a width x height, hfov camera.
  HouseView(const std::string& scene_spec, int width, int height, double hfov_deg);
  /// A random navigable pose on the largest island (island radius >= 1.5 m).
  sim::AgentState random_start(std::mt19937_64& rng) const;
};

}  // namespace fn::learning
