// Storeys of mesh scenes built like scans (geometry only, no surface kinds):
// two floors apart, a roof terrace that is not a floor, tables and beds that
// belong to their floor, and episodes that start on floors only.
#include <gtest/gtest.h>

#include <cmath>

#include "feudalnav/sim/episodes.hpp"
#include "feudalnav/sim/floors.hpp"
#include "feudalnav/sim/follower.hpp"
#include "feudalnav/sim/geodesic.hpp"
#include "nav_test_scenes.hpp"

using namespace fn::sim;
using namespace fn::sim::test;

namespace {

/// One storey whose roof (2.8 m) is a terrace with a 1 m parapet.
std::shared_ptr<Scene> roof_terrace() {
  auto s = std::make_shared<Scene>();
  s->name = "roof_terrace";
  add_slab(*s, 0, 0, 6, 5, -0.2f, 0.0f);
  add_walls(*s, 0, 0, 6, 5, 0.0f, 2.6f);
  add_slab(*s, 0, 0, 6, 5, 2.6f, 2.8f);
  add_walls(*s, 0, 0, 6, 5, 2.8f, 3.8f);
  return s;
}

/// A room with a ceiling, a table on legs, a bed and a rug, as a scan has them.
std::shared_ptr<Scene> furnished_room() {
  auto s = std::make_shared<Scene>();
  s->name = "furnished_room";
  add_slab(*s, 0, 0, 8, 6, -0.2f, 0.0f);
  add_walls(*s, 0, 0, 8, 6, 0.0f, 2.6f);
  add_slab(*s, 0, 0, 8, 6, 2.6f, 2.8f);
  add_box(*s, {2.0f, 0.72f, 1.5f}, {3.6f, 0.75f, 2.4f});  // table top
  for (float x : {2.05f, 3.5f})
    for (float z : {1.55f, 2.3f}) add_box(*s, {x, 0.0f, z}, {x + 0.05f, 0.72f, z + 0.05f});
  add_box(*s, {5.0f, 0.0f, 3.0f}, {7.0f, 0.55f, 4.6f});  // bed
  add_box(*s, {1.0f, 0.0f, 4.0f}, {3.0f, 0.01f, 5.5f});  // rug
  return s;
}

/// Every navigable cell of `grid` stands within `tol` of height y.
::testing::AssertionResult all_cells_at(const NavGrid& grid, float y, float tol) {
  std::size_t n = 0;
  for (int j = 0; j < grid.height(); ++j)
    for (int i = 0; i < grid.width(); ++i)
      if (grid.navigable_cell(i, j)) {
        ++n;
        if (std::abs(grid.floor_y(i, j) - y) > tol)
          return ::testing::AssertionFailure() << "cell " << i << "," << j << " stands at " << grid.floor_y(i, j);
      }
  if (n == 0) return ::testing::AssertionFailure() << "no navigable cell";
  return ::testing::AssertionSuccess();
}

std::vector<Episode> episodes_on(const NavGrid& grid, std::uint64_t seed) {
  EpisodeGenerator gen(grid, EpisodeProtocol::paper(), "x", seed);
  std::array<int, 6> quota;
  quota.fill(8);
  return gen.generate(quota, 3000);
}

/// The simulator's judge: the grid the simulator picks for the episode (by its
/// start's height) and the oracle walking it one action at a time.
bool oracle_reaches(const FloorGrids& grids, const Episode& e) {
  const NavGrid& grid = grids.at(e.start_position.y());
  const GeodesicField field(grid, e.goal_position);
  FollowerConfig cfg;
  ShortestPathPlanner planner(cfg);
  AgentState state{e.start_position, quaternion_to_yaw(e.start_rotation)};
  for (int k = 0; k < 500; ++k) {
    const Action a = planner.next(field, state);
    if (a == Action::stop) return (state.position - e.goal_position).norm() < 1.0f;
    state = step(grid, state, a, cfg.agent).state;
  }
  return false;
}

}  // namespace

TEST(Floors, TwoStoreysHaveAGridEachAndEpisodesStayOnOne) {
  Built b = build(two_storeys());
  const auto levels = find_floor_levels(*b.rays);
  ASSERT_EQ(levels.size(), 3u);
  EXPECT_NEAR(levels[0].y, 0.0f, 0.01f);
  EXPECT_NEAR(levels[1].y, 2.8f, 0.01f);
  EXPECT_NEAR(levels[2].y, 5.6f, 0.01f);
  EXPECT_TRUE(levels[0].indoor());
  EXPECT_TRUE(levels[1].indoor());
  EXPECT_FALSE(levels[2].indoor()) << "the roof is open to the sky";
  EXPECT_EQ(default_floors(levels).size(), 2u);

  const FloorGrids grids(std::shared_ptr<const RayScene>(b.scene, b.rays.get()));
  const NavGrid& ground = grids.at(0.0f);
  const NavGrid& upper = grids.at(2.8f);
  EXPECT_TRUE(all_cells_at(ground, 0.0f, 0.05f));
  EXPECT_TRUE(all_cells_at(upper, 2.8f, 0.05f));
  EXPECT_TRUE(upper.is_navigable(7.5f, 2.5f)) << "the part over nothing belongs to the upper storey";
  EXPECT_FALSE(ground.is_navigable(7.5f, 2.5f));
  // One lowest-floor grid would hold both storeys (the overhang at 2.8 m beside the ground floor).
  EXPECT_NEAR(b.grid.floor_height(7.5f, 2.5f), 2.8f, 0.01f);
  EXPECT_EQ(&grids.lowest(), &ground) << "without a height, the lowest storey";

  int reached = 0, total = 0;
  for (const auto& [grid, y] : {std::pair{&ground, 0.0f}, std::pair{&upper, 2.8f}}) {
    const auto eps = episodes_on(*grid, 5);
    ASSERT_GT(eps.size(), 10u);
    for (const Episode& e : eps) {
      EXPECT_NEAR(e.start_position.y(), y, 0.05f);
      EXPECT_NEAR(e.goal_position.y(), y, 0.05f);
      reached += oracle_reaches(grids, e);
      ++total;
    }
  }
  EXPECT_EQ(reached, total) << "the oracle on the simulator's grid reaches every goal";
}

TEST(Floors, ARoofTerraceIsALevelButNotAFloor) {
  Built b = build(roof_terrace());
  const auto levels = find_floor_levels(*b.rays);
  ASSERT_EQ(levels.size(), 2u);
  EXPECT_TRUE(levels[0].indoor());
  EXPECT_NEAR(levels[1].y, 2.8f, 0.01f);
  EXPECT_FALSE(levels[1].indoor());
  ASSERT_EQ(default_floors(levels).size(), 1u);
  // The room keeps the single lowest-floor grid, and no episode starts on the terrace.
  EXPECT_FALSE(floor_config(levels, 0.0f).floor_level);
  EXPECT_TRUE(all_cells_at(b.grid, 0.0f, 0.05f));
  for (const Episode& e : episodes_on(b.grid, 7)) EXPECT_NEAR(e.start_position.y(), 0.0f, 0.05f);
  // Asked for by height, the terrace has its own grid.
  const NavGridConfig terrace = floor_config(levels, 3.0f);
  ASSERT_TRUE(terrace.floor_level);
  const NavGrid g = NavGrid::build(*b.rays, terrace);
  EXPECT_TRUE(all_cells_at(g, 2.8f, 0.05f));
  EXPECT_GT(g.navigable_cell_count(), 4000u);  // 5.6 x 4.6 m inside the parapet, less the clearance
}

TEST(Floors, TablesBedsAndRugsBelongToTheFloorAndStartsAreOnIt) {
  Built b = build(furnished_room());
  const auto levels = find_floor_levels(*b.rays);
  ASSERT_EQ(default_floors(levels).size(), 1u) << "furniture tops are no storey";
  EXPECT_NEAR(default_floors(levels)[0].y, 0.0f, 0.01f);
  // Under the table there is no head room; the rug is walked over.
  EXPECT_FALSE(b.grid.is_navigable(2.8f, 1.95f) && b.grid.floor_height(2.8f, 1.95f) < 0.1f);
  EXPECT_TRUE(b.grid.is_navigable(2.0f, 4.75f));
  EXPECT_NEAR(b.grid.floor_height(2.0f, 4.75f), 0.01f, 1e-3f);
  // A bed top, as in Habitat's navmesh, is walkable but a small island: no start there.
  const int bed = b.grid.island_of(6.0f, 3.8f);
  ASSERT_GE(bed, 0) << "the bed top is walkable";
  EXPECT_LT(b.grid.island_radius(bed), 1.5f);
  const auto eps = episodes_on(b.grid, 9);
  ASSERT_GT(eps.size(), 10u);
  for (const Episode& e : eps) {
    EXPECT_LT(e.start_position.y(), 0.05f) << "episode " << e.episode_id;
    EXPECT_LT(e.goal_position.y(), 0.05f) << "episode " << e.episode_id;
  }
}

TEST(Floors, ANarrowFloorBandKeepsTheWalkingSurfaceOnly) {
  Built b = build(furnished_room());
  NavGridConfig walking;
  walking.floor_band = 0.2f;
  walking.band_every_storey = true;
  const auto levels = find_floor_levels(*b.rays);
  const NavGridConfig cfg = floor_config(levels, levels.front().y, walking);
  ASSERT_TRUE(cfg.floor_level) << "the band applies on a one-storey scene too";
  const NavGrid w = NavGrid::build(*b.rays, cfg);
  // The bed top is left out; the floor and the rug on it (1 cm) are kept, cell for cell.
  EXPECT_TRUE(b.grid.is_navigable(6.0f, 3.8f));
  EXPECT_FALSE(w.is_navigable(6.0f, 3.8f));
  EXPECT_TRUE(w.is_navigable(2.0f, 4.75f));
  EXPECT_NEAR(w.floor_height(2.0f, 4.75f), 0.01f, 1e-3f);
  std::size_t kept = 0, lost_on_floor = 0;
  for (int j = 0; j < b.grid.height(); ++j)
    for (int i = 0; i < b.grid.width(); ++i) {
      const bool before = b.grid.state(i, j) == CellState::Navigable, after = w.state(i, j) == CellState::Navigable;
      const bool on_floor = b.grid.cell_center(i, j).y() < 0.2f;
      if (before && after) ++kept;
      if (before && !after && on_floor) ++lost_on_floor;
      EXPECT_FALSE(after && !before) << "cell " << i << ", " << j << " became navigable";
      if (after) {
        EXPECT_LT(w.cell_center(i, j).y(), 0.2f) << "cell " << i << ", " << j;
      }
    }
  EXPECT_EQ(lost_on_floor, 0u);
  EXPECT_LT(w.navigable_cell_count(), b.grid.navigable_cell_count());
  EXPECT_EQ(kept, w.navigable_cell_count());
}
