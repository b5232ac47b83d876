// The greedy shortest-path follower reaches its goal with the agent's own actions.
#include <gtest/gtest.h>

#include "feudalnav/sim/follower.hpp"
#include "feudalnav/sim/metrics.hpp"
#include "nav_test_scenes.hpp"

using namespace fn::sim;
using namespace fn::sim::test;

TEST(Follower, ReachesGoalAroundTheLCorner) {
  Built b = build(l_corridor());
  const Eigen::Vector3f S(0.5f, 0, 0.6f), G(7.4f, 0, 7.5f);
  GeodesicField f(b.grid, G);
  FollowerConfig cfg;
  const FollowerResult r = follow_shortest_path(f, AgentState{S, 1.0f}, cfg);
  ASSERT_TRUE(r.reached);
  EXPECT_EQ(r.actions.back(), Action::stop);
  EXPECT_EQ(r.poses.size(), r.actions.size() + 1);
  EXPECT_LE(f.distance(r.poses.back().position), cfg.goal_radius);
  std::vector<Eigen::Vector3f> pts;
  for (const auto& p : r.poses) {
    pts.push_back(p.position);
    EXPECT_TRUE(b.grid.is_navigable(p.position));
  }
  // Near-optimal: travelled at most 10 % more than the geodesic.
  const float geo = f.distance(S);
  EXPECT_LT(path_length(pts), 1.10f * geo);
  EXPECT_LT(static_cast<int>(r.actions.size()), 120);
}

TEST(Follower, ReachesGoalsThroughDoorsInAHouse) {
  Built b = build(small_house());
  std::mt19937_64 rng(5);
  int reached = 0, tried = 0;
  for (int k = 0; k < 20; ++k) {
    const auto s = b.grid.sample_navigable(rng), g = b.grid.sample_navigable(rng);
    ASSERT_TRUE(s && g);
    GeodesicField f(b.grid, *g);
    if (!std::isfinite(f.distance(*s))) continue;
    ++tried;
    const auto r = follow_shortest_path(f, AgentState{*s, 0.0f});
    reached += r.reached;
  }
  EXPECT_GT(tried, 10);
  EXPECT_EQ(reached, tried);
}

TEST(Follower, StopsImmediatelyWhenUnreachable) {
  Built b = build(split_room(false));
  GeodesicField f(b.grid, Eigen::Vector3f(5, 0, 2));
  const auto r = follow_shortest_path(f, AgentState{{1, 0, 2}, 0.0f});
  EXPECT_FALSE(r.reached);
  ASSERT_EQ(r.actions.size(), 1u);
  EXPECT_EQ(r.actions[0], Action::stop);
}

// The oracle takes one action per step. It took only the first action of each
// plan (next_action), so at a corner it could swing between "turn left, then
// forward" and "turn right, then forward" for ever, 0.6-4 m from goals that
// gen-episodes had validated by walking whole plans. ShortestPathPlanner walks
// them the same way: the actions, and so the outcome, are follow_shortest_path's.
TEST(Follower, ThePlannerOneActionAtATimeIsTheFollower) {
  for (const auto& scene : {small_house(), l_corridor()}) {
    Built b = build(scene);
    std::mt19937_64 rng(11);
    int compared = 0;
    for (int k = 0; k < 25; ++k) {
      const auto s = b.grid.sample_navigable(rng), g = b.grid.sample_navigable(rng);
      ASSERT_TRUE(s && g);
      GeodesicField f(b.grid, *g);
      if (!std::isfinite(f.distance(*s))) continue;
      const float yaw = std::uniform_real_distribution<float>(-3.14f, 3.14f)(rng);
      FollowerConfig cfg;
      cfg.goal_radius = 0.05f;  // as gen-episodes
      const FollowerResult walked = follow_shortest_path(f, AgentState{*s, yaw}, cfg);
      ShortestPathPlanner planner(cfg);
      AgentState state{*s, yaw};
      std::vector<Action> one_by_one;
      while (one_by_one.size() < walked.actions.size()) {
        const Action a = planner.next(f, state);
        one_by_one.push_back(a);
        if (a == Action::stop) break;
        state = step(b.grid, state, a, cfg.agent).state;
      }
      ASSERT_EQ(one_by_one, walked.actions) << "pair " << k;
      ++compared;
    }
    EXPECT_GT(compared, 10);
  }
}
