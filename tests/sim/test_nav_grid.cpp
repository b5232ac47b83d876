// NavGrid: floors, walls, clearance, islands, snapping, sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "nav_test_scenes.hpp"

using namespace fn::sim;
using namespace fn::sim::test;

TEST(NavGrid, OpenRoomInteriorIsNavigableAndWallsKeepClearance) {
  auto s = std::make_shared<Scene>();
  add_room(*s, 0, 0, 4, 4);
  Built b = build(s);
  const NavGrid& g = b.grid;
  EXPECT_TRUE(g.is_navigable(2.0f, 2.0f));
  EXPECT_TRUE(g.is_navigable(0.3f, 0.3f));
  // Wall inner faces are at 0.05 and 3.95; radius 0.1 and cell 0.05: no navigable point is closer
  // than radius - cell / 2 to a wall, and every point at radius + cell is navigable.
  for (float d : {0.0f, 0.03f, 0.06f, 0.074f}) {
    EXPECT_FALSE(g.is_navigable(0.05f + d, 2.0f)) << d;
    EXPECT_FALSE(g.is_navigable(2.0f, 3.95f - d)) << d;
  }
  EXPECT_TRUE(g.is_navigable(0.05f + 0.151f, 2.0f));
  EXPECT_TRUE(g.is_navigable(2.0f, 3.95f - 0.151f));
  EXPECT_FALSE(g.is_navigable(-1.0f, 2.0f));
  EXPECT_FALSE(g.is_navigable(NAN, 2.0f));
  EXPECT_EQ(g.island_count(), 1);
  // A square island of side ~3.6 m: Habitat's radius = centroid to farthest cell ~ half the diagonal.
  const float r = g.island_radius(g.island_of(2, 2));
  EXPECT_NEAR(r, 3.65f * std::sqrt(2.0f) / 2, 0.1f);
  EXPECT_NEAR(g.floor_height(2, 2), 0.0f, 1e-5f);
}

TEST(NavGrid, FurnitureBlocksAndLowObjectsAreWalkedOver) {
  auto s = std::make_shared<Scene>();
  add_room(*s, 0, 0, 6, 6);
  add_box(*s, {1, 0, 1}, {2, 0.75f, 2}, SurfaceKind::Furniture);   // a table-height block
  add_box(*s, {4, 0, 4}, {5, 0.1f, 5}, SurfaceKind::Decoration);  // a 10 cm platform (below max_climb)
  add_box(*s, {3, 1.0f, 1}, {4, 1.2f, 2}, SurfaceKind::Furniture); // a floating shelf at head height
  Built b = build(s);
  EXPECT_FALSE(b.grid.is_navigable(1.5f, 1.5f));
  EXPECT_FALSE(b.grid.is_navigable(2.05f, 1.5f));  // within the radius of the table
  EXPECT_TRUE(b.grid.is_navigable(2.3f, 1.5f));
  EXPECT_TRUE(b.grid.is_navigable(4.5f, 4.5f));
  EXPECT_FALSE(b.grid.is_navigable(3.5f, 1.5f));  // no head room
}

TEST(NavGrid, ThinWallWithoutThicknessStillBlocks) {
  auto s = std::make_shared<Scene>();
  add_room(*s, 0, 0, 6, 4);
  add_quad(*s, SurfaceKind::Wall, {3.02f, 0, 0}, {3.02f, 2.5f, 0}, {3.02f, 2.5f, 4}, {3.02f, 0, 4});
  Built b = build(s);
  EXPECT_EQ(b.grid.island_count(), 2);
  EXPECT_NE(b.grid.island_of(1, 2), b.grid.island_of(5, 2));
  EXPECT_FALSE(b.grid.is_navigable(3.02f, 2.0f));
}

TEST(NavGrid, RaisedFloorBeyondMaxClimbIsSeparated) {
  auto s = std::make_shared<Scene>();
  add_room(*s, 0, 0, 8, 4);
  add_box(*s, {4, 0, 0}, {8, 0.4f, 4}, SurfaceKind::Floor);  // a raised floor slab: a 40 cm step
  Built b = build(s);
  ASSERT_TRUE(b.grid.is_navigable(6, 2));
  EXPECT_NEAR(b.grid.floor_height(6, 2), 0.4f, 1e-4f);
  EXPECT_NE(b.grid.island_of(2, 2), b.grid.island_of(6, 2));
  // With a 0.5 m climb it is one island.
  NavGridConfig cfg;
  cfg.max_climb = 0.5f;
  Built c = build(s, cfg);
  EXPECT_EQ(c.grid.island_of(2, 2), c.grid.island_of(6, 2));
}

TEST(NavGrid, SnapAndSeededSampling) {
  Built b = build(split_room(false));
  const NavGrid& g = b.grid;
  auto p = g.snap({3.0f, 5.0f, 2.0f}, 0.5f);
  ASSERT_TRUE(p);
  EXPECT_TRUE(g.is_navigable(*p));
  EXPECT_FALSE(g.snap({3.0f, 0.0f, 2.0f}, 0.05f));
  std::mt19937_64 r1(7), r2(7);
  for (int k = 0; k < 200; ++k) {
    auto a = g.sample_navigable(r1, 1.0f), c = g.sample_navigable(r2, 1.0f);
    ASSERT_TRUE(a && c);
    EXPECT_EQ(*a, *c);
    EXPECT_TRUE(g.is_navigable(*a));
    EXPECT_GE(g.island_radius(g.island_of(a->x(), a->z())), 1.0f);
  }
  std::mt19937_64 r3(1);
  EXPECT_FALSE(g.sample_navigable(r3, 50.0f));
}

TEST(NavGrid, FromCells) {
  std::vector<CellState> cells(10 * 5, CellState::Navigable);
  for (int j = 0; j < 5; ++j) cells[static_cast<std::size_t>(j * 10 + 5)] = CellState::Blocked;
  NavGrid g = NavGrid::from_cells(10, 5, 0.1f, {0, 0}, cells);
  EXPECT_EQ(g.island_count(), 2);
  EXPECT_THROW(NavGrid::from_cells(10, 5, 0.1f, {0, 0}, std::vector<CellState>(3)), std::runtime_error);
}

TEST(NavGrid, IslandRadiusReachesTheOutermostPoint) {
  // habitat-sim: radius = largest distance from the island centroid to a navmesh vertex, i.e. to
  // the island's outermost point. A 2 m x 1 m rectangle of cells: half its diagonal, exactly.
  const int w = 40, h = 20;
  std::vector<CellState> st(static_cast<std::size_t>(w + 4) * (h + 4), CellState::Blocked);
  for (int j = 2; j < h + 2; ++j)
    for (int i = 2; i < w + 2; ++i) st[static_cast<std::size_t>(j) * (w + 4) + i] = CellState::Navigable;
  const NavGrid g = NavGrid::from_cells(w + 4, h + 4, 0.05f, {0, 0}, st);
  ASSERT_EQ(g.island_count(), 1);
  EXPECT_NEAR(g.island_radius(0), std::sqrt(1.0f + 0.25f), 1e-4f);
}

// A scan-like mesh: no Floor meshes, so walkability comes from the surfaces.
// A ceiling's underside used to count as walkable (any near-horizontal
// surface, whichever way it faced) and the head-room check ignored what was
// within 0.2 m overhead: over a cabinet too tall to stand beside, the agent
// "stood" on the ceiling, 2.6 m up under a black sky.
TEST(NavGrid, ACeilingIsNeverWalkedOnAndHeadRoomCountsEverythingAbove) {
  auto s = std::make_shared<Scene>();
  add_quad(*s, SurfaceKind::Other, {0, 0, 0}, {0, 0, 10}, {10, 0, 10}, {10, 0, 0});        // floor, facing up
  add_quad(*s, SurfaceKind::Other, {0, 2.6f, 0}, {10, 2.6f, 0}, {10, 2.6f, 10}, {0, 2.6f, 10});  // ceiling, facing down
  for (auto [lo, hi] : {std::pair<Eigen::Vector3f, Eigen::Vector3f>{{-0.2f, 0, -0.2f}, {10.2f, 2.6f, 0}},
                        {{-0.2f, 0, 10}, {10.2f, 2.6f, 10.2f}}, {{-0.2f, 0, 0}, {0, 2.6f, 10}}, {{10, 0, 0}, {10.2f, 2.6f, 10}}})
    add_box(*s, lo, hi, SurfaceKind::Other);
  add_box(*s, {2, 0, 2}, {6, 1.2f, 6}, SurfaceKind::Other);      // a 4 x 4 m cabinet block, 1.2 m high
  add_box(*s, {7, 0, 7}, {9.5f, 2.45f, 9.5f}, SurfaceKind::Other);  // a block 0.15 m under the ceiling
  Built b = build(s);
  int high = 0;
  for (int j = 0; j < b.grid.height(); ++j)
    for (int i = 0; i < b.grid.width(); ++i)
      if (b.grid.navigable_cell(i, j) && b.grid.floor_y(i, j) > 0.3f) ++high;
  EXPECT_EQ(high, 0) << "navigable cells above the floor";
  EXPECT_FALSE(b.grid.is_navigable(4, 4));
  EXPECT_FALSE(b.grid.is_navigable(8.2f, 8.2f));
  EXPECT_TRUE(b.grid.is_navigable(1, 8));
  EXPECT_EQ(b.grid.island_count(), 1);
}

// The documented rule on a mesh, checked against an independent computation: a
// cell is navigable when its centre is on the floor, in no solid, and at least
// radius + cell / 2 from the centre of every cell that is in a solid or off the
// floor. Walls in every direction, a 0.25 m gap (a 0.1 m agent passes) and a
// 0.15 m gap (it does not), a pillar; faces on cell boundaries, so that the
// "in a solid" test is exact.
TEST(NavGrid, MeshNavigableCellsAreExactlyTheClearanceRule) {
  struct Box {
    Eigen::Vector3f lo, hi;
  };
  const std::vector<Box> solids = {
      {{-0.1f, 0, -0.1f}, {6.1f, 2.5f, 0.0f}}, {{-0.1f, 0, 4.0f}, {6.1f, 2.5f, 4.1f}},
      {{-0.1f, 0, -0.1f}, {0.0f, 2.5f, 4.1f}}, {{6.0f, 0, -0.1f}, {6.1f, 2.5f, 4.1f}},
      // x = 3 wall: gaps z in [1.0, 1.25] and [3.0, 3.15]
      {{2.95f, 0, 0.0f}, {3.05f, 2.5f, 1.0f}}, {{2.95f, 0, 1.25f}, {3.05f, 2.5f, 3.0f}},
      {{2.95f, 0, 3.15f}, {3.05f, 2.5f, 4.0f}},
      {{0.8f, 0, 2.5f}, {2.0f, 2.5f, 2.6f}},   // a wall stub along x
      {{4.5f, 0, 2.0f}, {4.65f, 2.5f, 2.2f}},  // a pillar
  };
  auto s = std::make_shared<Scene>();
  add_floor(*s, 0, 0, 6, 4);
  for (const Box& b : solids) add_box(*s, b.lo, b.hi);
  const NavGridConfig cfg;
  Built built = build(s, cfg);
  const NavGrid& g = built.grid;

  const float need = cfg.agent_radius + 0.5f * cfg.cell_size;
  auto obstacle = [&](float x, float z) {
    if (x < 0 || x > 6 || z < 0 || z > 4) return true;  // off the floor
    for (const Box& b : solids)
      if (x > b.lo.x() && x < b.hi.x() && z > b.lo.z() && z < b.hi.z()) return true;
    return false;
  };
  const int reach = static_cast<int>(std::ceil(need / cfg.cell_size));
  int expected = 0, wrong = 0;
  for (int j = 0; j < g.height(); ++j)
    for (int i = 0; i < g.width(); ++i) {
      const Eigen::Vector3f c = g.cell_center(i, j);
      bool rule = !obstacle(c.x(), c.z());
      for (int dj = -reach; rule && dj <= reach; ++dj)
        for (int di = -reach; rule && di <= reach; ++di) {
          const float qx = c.x() + di * cfg.cell_size, qz = c.z() + dj * cfg.cell_size;
          if (obstacle(qx, qz) && std::hypot(qx - c.x(), qz - c.z()) < need - 1e-4f) rule = false;
        }
      expected += rule;
      wrong += g.navigable_cell(i, j) != rule;
    }
  EXPECT_EQ(wrong, 0) << "of " << expected << " cells the rule makes navigable";
  EXPECT_EQ(g.island_count(), 1) << "the 0.25 m gap joins the halves";
  EXPECT_FALSE(g.is_navigable(3.0f, 3.075f)) << "the 0.15 m gap is too narrow";
}
