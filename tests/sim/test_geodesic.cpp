// Geodesic distance: walls block, doors open, accuracy against analytic lengths.
#include <gtest/gtest.h>

#include <cmath>

#include "feudalnav/sim/geodesic.hpp"
#include "nav_test_scenes.hpp"

using namespace fn::sim;
using namespace fn::sim::test;

TEST(Geodesic, WallBlocksDoorOpens) {
  const Eigen::Vector3f a(1.0f, 0, 1.0f), c(5.0f, 0, 1.0f);
  Built closed = build(split_room(false));
  EXPECT_TRUE(std::isinf(geodesic_distance(closed.grid, a, c)));
  EXPECT_NEAR(geodesic_distance(closed.grid, a, Eigen::Vector3f(2.0f, 0, 3.0f)), std::hypot(1.0f, 2.0f), 0.03f);
  Built open = build(split_room(true));
  const float d = geodesic_distance(open.grid, a, c);
  ASSERT_TRUE(std::isfinite(d));
  // Through the door at z in [1.5, 2.5]: at least the two straight legs to the door's near post.
  const float via = std::hypot(2.0f, 0.55f + 0.125f) * 2;
  EXPECT_GT(d, 4.0f);
  EXPECT_NEAR(d, via, 0.05f * via);
}

TEST(Geodesic, OpenRoomMatchesEuclideanInAllDirections) {
  auto s = std::make_shared<Scene>();
  add_room(*s, 0, 0, 10, 10);
  Built b = build(s);
  const Eigen::Vector3f goal(5.02f, 0, 4.97f);
  GeodesicField f(b.grid, goal);
  for (int k = 0; k < 16; ++k) {
    const float th = static_cast<float>(k) * 0.3927f + 0.1f;
    const Eigen::Vector3f p = goal + 4.0f * Eigen::Vector3f(std::cos(th), 0, std::sin(th));
    EXPECT_NEAR(f.distance(p), 4.0f, 0.04f) << "direction " << th;  // within 1 %
  }
  EXPECT_NEAR(f.distance(goal), 0.0f, 1e-4f);
}

TEST(Geodesic, LShapedCorridorWithinOnePercentOfAnalytic) {
  Built b = build(l_corridor());
  const Eigen::Vector3f S(0.5f, 0, 0.4f), G(7.6f, 0, 7.5f), C(6.8f, 0, 1.2f);
  ASSERT_TRUE(b.grid.is_navigable(S));
  ASSERT_TRUE(b.grid.is_navigable(G));
  // Taut string around the inner corner, kept rho = radius + half a cell away from it.
  const float rho = 0.125f;
  const Eigen::Vector2f cs(S.x() - C.x(), S.z() - C.z()), cg(G.x() - C.x(), G.z() - C.z());
  const float ls = cs.norm(), lg = cg.norm();
  const float free_angle = 2 * 3.14159265f - std::acos(cs.dot(cg) / (ls * lg));  // around the corner's free side
  const float arc = free_angle - std::acos(rho / ls) - std::acos(rho / lg);
  const float analytic = std::sqrt(ls * ls - rho * rho) + std::sqrt(lg * lg - rho * rho) + rho * arc;
  const float d = geodesic_distance(b.grid, S, G);
  EXPECT_NEAR(d, analytic, 0.01f * analytic) << "analytic " << analytic << " fmm " << d;
  // Axis-aligned legs too (start and goal in the corridor centres).
  const Eigen::Vector3f S2(0.6f, 0, 0.6f), G2(7.4f, 0, 7.4f);
  const float d2 = geodesic_distance(b.grid, S2, G2);
  const Eigen::Vector2f a(S2.x() - C.x(), S2.z() - C.z()), c(G2.x() - C.x(), G2.z() - C.z());
  const float fa = 2 * 3.14159265f - std::acos(a.dot(c) / (a.norm() * c.norm()));
  const float an2 = std::sqrt(a.squaredNorm() - rho * rho) + std::sqrt(c.squaredNorm() - rho * rho) +
                    rho * (fa - std::acos(rho / a.norm()) - std::acos(rho / c.norm()));
  EXPECT_NEAR(d2, an2, 0.01f * an2) << "analytic " << an2 << " fmm " << d2;
  // Symmetric within the same tolerance.
  EXPECT_NEAR(geodesic_distance(b.grid, G, S), d, 0.01f * d);
}

TEST(Geodesic, UnreachableAndInvalidGoalAreInfinite) {
  Built b = build(split_room(false));
  GeodesicField f(b.grid, Eigen::Vector3f(-5, 0, -5));
  EXPECT_FALSE(f.goal_valid());
  EXPECT_TRUE(std::isinf(f.distance(Eigen::Vector3f(1, 0, 1))));
  GeodesicField g(b.grid, Eigen::Vector3f(1, 0, 1));
  EXPECT_TRUE(std::isinf(g.distance(Eigen::Vector3f(5, 0, 1))));
  EXPECT_TRUE(std::isinf(g.distance(Eigen::Vector3f(NAN, 0, 1))));
}

// Through a door and a 0.25 m gap (which a 0.1 m agent just passes): the taut
// string through the gap's passable part, within 1 %.
TEST(Geodesic, ThroughADoorAndANarrowGapWithinOnePercentOfAnalytic) {
  auto s = std::make_shared<Scene>();
  add_floor(*s, 0, 0, 8, 4);
  add_box(*s, {-0.1f, 0, -0.1f}, {8.1f, 2.5f, 0.0f});
  add_box(*s, {-0.1f, 0, 4.0f}, {8.1f, 2.5f, 4.1f});
  add_box(*s, {-0.1f, 0, -0.1f}, {0.0f, 2.5f, 4.1f});
  add_box(*s, {8.0f, 0, -0.1f}, {8.1f, 2.5f, 4.1f});
  // x = 4 wall: a 0.9 m door at z in [0.5, 1.4] and a 0.25 m gap at z in [3.0, 3.25].
  add_box(*s, {3.95f, 0, 0.0f}, {4.05f, 2.5f, 0.5f});
  add_box(*s, {3.95f, 0, 1.4f}, {4.05f, 2.5f, 3.0f});
  add_box(*s, {3.95f, 0, 3.25f}, {4.05f, 2.5f, 4.0f});
  Built b = build(s);
  // Through the door: the straight line from S to G crosses x = 4 inside it.
  const Eigen::Vector3f S(0.6f, 0, 0.4f), G(7.4f, 0, 1.6f);
  const float straight = (G - S).norm();
  EXPECT_NEAR(geodesic_distance(b.grid, S, G), straight, 0.01f * straight);
  // Through the gap: its passable part is the row of cell centres at z = 3.125 (0.125 m
  // from both posts' cells), from x = 3.825 to 4.175; start and goal are off that line.
  const Eigen::Vector3f S2(2.0f, 0, 3.6f), G2(6.0f, 0, 2.7f);
  const Eigen::Vector3f in(3.825f, 0, 3.125f), out(4.175f, 0, 3.125f);
  const float taut = (in - S2).norm() + (out - in).norm() + (G2 - out).norm();
  const float d = geodesic_distance(b.grid, S2, G2);
  EXPECT_NEAR(d, taut, 0.01f * taut) << "analytic " << taut << " fmm " << d;
}
