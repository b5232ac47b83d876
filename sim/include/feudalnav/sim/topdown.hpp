// Top-down map of a scene, like Habitat's: navigable area, obstacles, and
// optionally a trajectory with start and goal, as an RGB8 image.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "feudalnav/sim/image.hpp"
#include "feudalnav/sim/scene.hpp"

namespace fn::sim {

class NavGrid;  // navigation.hpp

/// What to draw on a top-down map. Points are world positions (x, y, z); y is ignored.
struct TopDownOverlay {
  std::vector<Eigen::Vector3f> trajectory;
  bool has_start = false, has_goal = false;
  Eigen::Vector3f start{0, 0, 0}, goal{0, 0, 0};
  float start_yaw = 0.0f;  ///< radians, Habitat convention (yaw about +Y, 0 looks down -Z)
};

/// Draws the grid's navigable cells, obstacles and the overlay, `pixels_per_meter` scale.
Image8 draw_topdown_map(const NavGrid& grid, const TopDownOverlay& overlay, float pixels_per_meter = 40.0f);

}  // namespace fn::sim
