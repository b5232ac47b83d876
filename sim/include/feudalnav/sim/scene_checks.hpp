// Checks that a scene brought from elsewhere is fit to navigate, in words a
// user can act on: `feudalnav topdown --check` and gen-episodes on --scene
// files print them. Each is a heuristic on numbers the project has measured
// (docs/sim-navigation.md, "Your own scenes"); none changes a grid.
#pragma once

#include <string>
#include <vector>

#include "feudalnav/sim/navigation.hpp"

namespace fn::sim {

class RayScene;  // raycast.hpp

/// What the checks measured, for printing beside their warnings.
struct SceneCheckFigures {
  float extent_x = 0, extent_y = 0, extent_z = 0;  ///< the scene's bounding box, metres
  float navigable_m2 = 0;                           ///< the checked grid's navigable area
  float recast_navigable_m2 = 0;                    ///< the same storey's navigable area by Recast's heightfield
  int large_islands = 0;                            ///< islands of at least 1 m2
  float largest_island_share = 0;                   ///< the largest island's share of the navigable area
};

struct SceneCheck {
  SceneCheckFigures figures;
  std::vector<std::string> warnings;  ///< empty when nothing looks wrong
};

/// Checks `rays`' scene and `grid`, one of its storeys' grids:
///  - the up axis: a scene taller (Y) than twice its depth along X or Z, and over 4 m tall, looks
///    Z-up (scenes are Y-up; only .glb files are rotated on load);
///  - the unit: over 300 m across looks like centimetres or millimetres, under 3 m like a model;
///  - islands: 10 or more islands of at least 1 m2, or a largest island under half the area;
///  - for a grid made with rays: a navigable area under 95 % of Recast's on the same storey, as
///    when wall faces point into the solid (the rays then fill corridors; --walkable recast does
///    not read winding). On a sound mesh the rays find 1.5-6 % more than Recast, whose obstacles
///    cover every cell they touch. Builds Recast's grid once.
SceneCheck check_scene(const RayScene& rays, const NavGrid& grid);

}  // namespace fn::sim
