// The walkable surface by Recast's heightfield: the same cells whatever the
// faces' winding, walls that block when the mesh is open, the same storeys as
// the rays find, and the checks that warn about a scene the rays misread.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <memory>
#include <random>

#include "feudalnav/sim/floors.hpp"
#include "feudalnav/sim/house_generator.hpp"
#include "feudalnav/sim/scene_checks.hpp"
#include "nav_test_scenes.hpp"

using namespace fn::sim;
using namespace fn::sim::test;

namespace {

NavGridConfig recast_config() {
  NavGridConfig cfg;
  cfg.surface = WalkableSurface::Recast;
  return cfg;
}

NavGrid grid_of(const Scene& scene, const NavGridConfig& cfg) {
  const RayScene rays(std::make_shared<Scene>(scene));
  return NavGrid::build(rays, cfg);
}

/// The house as a mesh exported from a tool that keeps no surface kinds (an OBJ): every mesh
/// is Other, so what may be stood on comes from the slope alone.
Scene without_kinds(Scene s) {
  for (Mesh& m : s.meshes) m.kind = SurfaceKind::Other;
  return s;
}

/// Every triangle wound the other way (faces point into the solids), or, with `share` < 1, a
/// seeded random share of them (a mesh stitched from parts exported differently).
Scene flipped(Scene s, double share = 1.0, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution pick(share);
  for (Mesh& m : s.meshes)
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3)
      if (pick(rng)) std::swap(m.indices[t + 1], m.indices[t + 2]);
  return s;
}

/// Only the walls wound the other way, as in meshes exported with walls facing into the solid.
Scene inward_walls(Scene s) {
  for (Mesh& m : s.meshes)
    if (m.kind == SurfaceKind::Wall)
      for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) std::swap(m.indices[t + 1], m.indices[t + 2]);
  return s;
}

/// The walls' boxes opened: their top faces and one vertical side gone, so that each wall is a
/// sheet with a lip, and no wall encloses a volume (a scan, or a floor plan extruded as planes).
Scene open_walls(Scene s) {
  for (Mesh& m : s.meshes) {
    if (m.kind != SurfaceKind::Wall) continue;
    std::vector<std::uint32_t> kept;
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      const Eigen::Vector3f a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                            c = m.positions[m.indices[t + 2]];
      const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
      if (n.y() > 0.9f || n.x() > 0.9f || n.z() > 0.9f) continue;  // top, +x and +z sides
      kept.insert(kept.end(), {m.indices[t], m.indices[t + 1], m.indices[t + 2]});
    }
    m.indices = std::move(kept);
  }
  return s;
}

std::size_t differing_cells(const NavGrid& a, const NavGrid& b) {
  EXPECT_EQ(a.width(), b.width());
  EXPECT_EQ(a.height(), b.height());
  std::size_t n = 0;
  for (int j = 0; j < a.height(); ++j)
    for (int i = 0; i < a.width(); ++i) n += a.navigable_cell(i, j) != b.navigable_cell(i, j);
  return n;
}

const Scene& test_house() {
  static const Scene house = generate_house(split_seed("test", 0));
  return house;
}

}  // namespace

TEST(NavRecast, TheSameHouseGivesTheSameCellsWhateverTheWinding) {
  for (const bool kinds : {true, false}) {
    SCOPED_TRACE(kinds ? "with surface kinds (Floor meshes)" : "without surface kinds (as an OBJ)");
    const Scene normal = kinds ? test_house() : without_kinds(test_house());
    const NavGrid a = grid_of(normal, recast_config());
    ASSERT_GT(a.navigable_cell_count(), 20000u);
    EXPECT_EQ(differing_cells(a, grid_of(flipped(normal), recast_config())), 0u);
    EXPECT_EQ(differing_cells(a, grid_of(flipped(normal, 0.5), recast_config())), 0u);
  }
}

TEST(NavRecast, TheRaysLoseCorridorsWhenFacesPointInwardAndRecastDoesNot) {
  const Scene normal = without_kinds(test_house()), inward = without_kinds(inward_walls(test_house()));
  const NavGrid rays = grid_of(normal, NavGridConfig{});
  const NavGrid rays_inward = grid_of(inward, NavGridConfig{});
  const NavGrid recast = grid_of(normal, recast_config());
  // What the checks warn about: inward faces make the rays fill the space between walls.
  EXPECT_LT(double(rays_inward.navigable_cell_count()), 0.9 * double(rays.navigable_cell_count()));
  EXPECT_EQ(differing_cells(recast, grid_of(inward, recast_config())), 0u);
  // On a sound mesh Recast marks every cell a face touches, the rays the cells whose centre is
  // covered: obstacles are up to a cell wider, so a few per cent less is navigable.
  const double ratio = double(recast.navigable_cell_count()) / double(rays.navigable_cell_count());
  EXPECT_GT(ratio, 0.92);
  EXPECT_LE(ratio, 1.0);
  EXPECT_LT(double(differing_cells(rays, recast)), 0.08 * double(rays.navigable_cell_count()));
}

TEST(NavRecast, OpenWallsStillBlock) {
  const NavGrid closed = grid_of(test_house(), recast_config());
  const NavGrid open = grid_of(open_walls(test_house()), recast_config());
  // A wall that lost its top and a side is a sheet a cell thick where the box was two or three:
  // the free floor grows by at most that along each wall, and no room joins another through a wall.
  EXPECT_LT(double(differing_cells(closed, open)), 0.08 * double(closed.navigable_cell_count()));
  EXPECT_EQ(open.island_count(), closed.island_count());
}

TEST(NavRecast, FindsTheSameStoreysAsTheRays) {
  const RayScene rays(two_storeys());
  const auto by_rays = find_floor_levels(rays, NavGridConfig{});
  const auto by_recast = find_floor_levels(rays, recast_config());
  ASSERT_EQ(by_rays.size(), 3u);  // ground, upper storey, roof
  ASSERT_EQ(by_recast.size(), by_rays.size());
  for (std::size_t k = 0; k < by_rays.size(); ++k) {
    EXPECT_NEAR(by_recast[k].y, by_rays[k].y, 0.01f);
    EXPECT_NEAR(by_recast[k].area_m2, by_rays[k].area_m2, 0.05f * by_rays[k].area_m2);
    EXPECT_EQ(by_recast[k].indoor(), by_rays[k].indoor());
  }
  // Each storey's grid stands on its own floor, at the floor's height (refined from the voxels),
  // and the upper one reaches over nothing to x = 9 as the rays' does.
  const NavGrid upper = NavGrid::build(rays, floor_config(by_recast, 2.8f, recast_config()));
  const Eigen::Vector2i c = upper.cell_of(7.5f, 2.5f);
  ASSERT_TRUE(upper.navigable_cell(c.x(), c.y()));
  EXPECT_NEAR(upper.floor_y(c.x(), c.y()), 2.8f, 1e-3f);
  const NavGrid ground = NavGrid::build(rays, floor_config(by_recast, 0.0f, recast_config()));
  EXPECT_TRUE(ground.is_navigable(3.0f, 2.5f));
  EXPECT_FALSE(ground.is_navigable(7.5f, 2.5f));
}

TEST(NavRecast, IslandsUnderHabitatsRegionSizeAreDropped) {
  Scene s;
  add_room(s, 0, 0, 6, 4);
  // A 0.6 x 0.6 m alcove walled off from the room: 12 x 12 cells before clearance, an island
  // far under 400 cells after it.
  add_floor(s, 7, 0, 7.8f, 0.8f);
  const NavGrid rays = grid_of(s, NavGridConfig{});
  const NavGrid recast = grid_of(s, recast_config());
  EXPECT_EQ(rays.island_count(), 2);
  EXPECT_EQ(recast.island_count(), 1);
  NavGridConfig keep = recast_config();
  keep.recast_min_region = 0;
  EXPECT_EQ(grid_of(s, keep).island_count(), 2);
}

TEST(SceneChecks, ASoundHouseHasNoWarnings) {
  const RayScene rays(std::make_shared<Scene>(without_kinds(test_house())));
  const NavGrid grid = NavGrid::build(rays, NavGridConfig{});
  const SceneCheck check = check_scene(rays, grid);
  EXPECT_TRUE(check.warnings.empty()) << check.warnings.front();
  EXPECT_GT(check.figures.recast_navigable_m2, 40.0f);
}

TEST(SceneChecks, InwardFacesZUpAndCentimetresAreEachNamed) {
  auto warned = [](const Scene& s, const NavGridConfig& cfg, const std::string& words) {
    const RayScene rays(std::make_shared<Scene>(s));
    const SceneCheck check = check_scene(rays, NavGrid::build(rays, cfg));
    for (const std::string& w : check.warnings)
      if (w.find(words) != std::string::npos) return true;
    return false;
  };
  const Scene house = without_kinds(test_house()), inward = without_kinds(inward_walls(test_house()));
  EXPECT_TRUE(warned(inward, NavGridConfig{}, "point into the solid"));
  EXPECT_FALSE(warned(inward, recast_config(), "point into the solid"));  // Recast is not misled
  Scene zup = house, cm = house;
  for (Mesh& m : zup.meshes)
    for (Eigen::Vector3f& p : m.positions) p = Eigen::Vector3f(p.x(), -p.z(), p.y());
  for (Mesh& m : cm.meshes)
    for (Eigen::Vector3f& p : m.positions) p *= 100.0f;
  EXPECT_TRUE(warned(zup, recast_config(), "looks Z-up"));
  NavGridConfig coarse = recast_config();
  coarse.cell_size = 5.0f;  // a grid of 5 m cells: the check is about the extent, not the grid
  coarse.agent_radius = 10.0f;
  coarse.recast_cell_height = 1.0f;
  EXPECT_TRUE(warned(cm, coarse, "centimetres or millimetres"));
}
