// check_scene: extents, islands and the rays grid against Recast's.
#include "feudalnav/sim/scene_checks.hpp"

#include <algorithm>
#include <cstdio>

#include "feudalnav/sim/raycast.hpp"
#include "feudalnav/sim/scene.hpp"

namespace fn::sim {

namespace {

std::string format(const char* fmt, double a, double b = 0, double c = 0) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

}  // namespace

SceneCheck check_scene(const RayScene& rays, const NavGrid& grid) {
  SceneCheck out;
  SceneCheckFigures& f = out.figures;
  Eigen::Vector3f lo, hi;
  rays.scene().bounds(lo, hi);
  const Eigen::Vector3f ext = hi - lo;
  f.extent_x = ext.x(), f.extent_y = ext.y(), f.extent_z = ext.z();
  if (ext.y() > 4.0f && (2.0f * ext.x() < ext.y() || 2.0f * ext.z() < ext.y()))
    out.warnings.push_back(format("the scene is %.1f m tall (Y) but %.1f m across X and %.1f m across Z: it looks "
                                  "Z-up; scenes are Y-up (only .glb files are rotated on load): re-export it Y-up",
                                  ext.y(), ext.x(), ext.z()));
  const float widest = ext.maxCoeff();
  if (widest > 300.0f)
    out.warnings.push_back(format("the scene spans %.0f m: in centimetres or millimetres? Scenes are in metres", widest));
  else if (widest < 3.0f)
    out.warnings.push_back(format("the scene spans only %.2f m, too small for an agent of 1.5 m: scenes are in metres",
                                  widest));

  const float cell_m2 = grid.cell_size() * grid.cell_size();
  f.navigable_m2 = float(grid.navigable_cell_count()) * cell_m2;
  std::size_t largest = 0;
  for (int k = 0; k < grid.island_count(); ++k) {
    const std::size_t cells = grid.island_cell_count(k);
    largest = std::max(largest, cells);
    if (float(cells) * cell_m2 >= 1.0f) ++f.large_islands;
  }
  f.largest_island_share = grid.navigable_cell_count() ? float(largest) / float(grid.navigable_cell_count()) : 0.0f;
  if (grid.navigable_cell_count() == 0)
    out.warnings.push_back("nothing is navigable on this storey: no floor with 1.5 m of head room was found");
  else if (f.large_islands >= 10 || f.largest_island_share < 0.5f)
    out.warnings.push_back(format("the navigable floor is split into %.0f islands of at least 1 m2, the largest holding "
                                  "%.0f %% of it: corridors or doors may be lost (walls wound inward? try --walkable "
                                  "recast), or the scene is several buildings",
                                  f.large_islands, 100.0 * f.largest_island_share));

  NavGridConfig reference = grid.config();
  reference.surface = WalkableSurface::Recast;
  const NavGrid& recast = grid.config().surface == WalkableSurface::Recast ? grid : NavGrid::build(rays, reference);
  f.recast_navigable_m2 = float(recast.navigable_cell_count()) * cell_m2;
  if (grid.config().surface == WalkableSurface::Rays && f.recast_navigable_m2 > 0 &&
      f.navigable_m2 < 0.95f * f.recast_navigable_m2)
    out.warnings.push_back(format("the rays find %.1f m2 navigable, %.0f %% of the %.1f m2 Recast's heightfield finds: "
                                  "wall faces probably point into the solid (the rays then fill the space between "
                                  "them); use --walkable recast (sim.walkable=recast for runs)",
                                  f.navigable_m2, 100.0 * f.navigable_m2 / f.recast_navigable_m2, f.recast_navigable_m2));
  return out;
}

}  // namespace fn::sim
