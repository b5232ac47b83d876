// Agent: Habitat's yaw / quaternion convention, actions, sliding, never off the navigable area.
#include <gtest/gtest.h>

#include <cmath>

#include "feudalnav/sim/agent.hpp"
#include "nav_test_scenes.hpp"

using namespace fn::sim;
using namespace fn::sim::test;

namespace {
constexpr float kPi = 3.14159265358979323846f;
}

TEST(Agent, YawConventionMatchesHabitat) {
  EXPECT_TRUE(yaw_forward(0.0f).isApprox(Eigen::Vector3f(0, 0, -1), 1e-6f));
  EXPECT_TRUE(yaw_forward(kPi / 2).isApprox(Eigen::Vector3f(-1, 0, 0), 1e-6f));  // +90 deg looks toward -X
  const Eigen::Vector4f q = yaw_to_quaternion(kPi / 2);
  EXPECT_NEAR(q[0], 0, 1e-7f);
  EXPECT_NEAR(q[1], std::sin(kPi / 4), 1e-6f);
  EXPECT_NEAR(q[2], 0, 1e-7f);
  EXPECT_NEAR(q[3], std::cos(kPi / 4), 1e-6f);
  for (float yaw : {-3.0f, -1.0f, 0.0f, 0.5f, 2.0f, 3.1f})
    EXPECT_NEAR(wrap_angle(quaternion_to_yaw(yaw_to_quaternion(yaw)) - yaw), 0.0f, 1e-5f);
  EXPECT_NEAR(wrap_angle(3 * kPi), kPi, 1e-5f);
  EXPECT_EQ(action_from_name("turn_left"), Action::turn_left);
  EXPECT_STREQ(action_name(Action::move_forward), "move_forward");
  EXPECT_EQ(static_cast<int>(Action::stop), 0);
  EXPECT_FALSE(action_from_name("jump"));
}

TEST(Agent, ActionsHaveReferenceMagnitudes) {
  auto s = std::make_shared<Scene>();
  add_room(*s, 0, 0, 6, 6);
  Built b = build(s);
  AgentState st{{3, 0, 3}, 0.0f};
  StepResult r = step(b.grid, st, Action::move_forward, {});
  EXPECT_FALSE(r.collided);
  EXPECT_TRUE(r.state.position.isApprox(Eigen::Vector3f(3, 0, 2.75f), 1e-5f));
  EXPECT_NEAR(r.distance_moved, 0.25f, 1e-5f);
  r = step(b.grid, st, Action::turn_left, {});
  EXPECT_NEAR(r.state.yaw, 15 * kPi / 180, 1e-6f);
  EXPECT_EQ(r.state.position, st.position);
  r = step(b.grid, st, Action::turn_right, {});
  EXPECT_NEAR(r.state.yaw, -15 * kPi / 180, 1e-6f);
  r = step(b.grid, st, Action::stop, {});
  EXPECT_EQ(r.state.position, st.position);
  // Turn left then forward from yaw 0: moves toward -X (counter-clockwise from above).
  AgentState t = step(b.grid, st, Action::turn_left, {}).state;
  t = step(b.grid, t, Action::move_forward, {}).state;
  EXPECT_LT(t.position.x(), 3.0f);
}

TEST(Agent, SlidesAlongWallOrCancels) {
  auto s = std::make_shared<Scene>();
  add_room(*s, 0, 0, 6, 6);
  Built b = build(s);
  // Facing the north wall (-Z) at 45 deg toward -X, right at the edge of the navigable area.
  float z = 0.5f;
  while (b.grid.is_navigable(3.0f, z - 0.01f)) z -= 0.01f;
  const AgentState st{{3.0f, 0, z}, kPi / 4};
  AgentConfig slide;
  const StepResult r = step(b.grid, st, Action::move_forward, slide);
  EXPECT_TRUE(r.collided);
  EXPECT_TRUE(b.grid.is_navigable(r.state.position));
  // Slid along the wall: moved ~0.25 * cos 45 in -X and (almost) not in Z.
  EXPECT_NEAR(r.state.position.x(), 3.0f - 0.25f * std::cos(kPi / 4), 0.03f);
  EXPECT_NEAR(r.state.position.z(), z, 0.03f);
  AgentConfig cancel;
  cancel.collision = CollisionMode::Cancel;
  const StepResult q = step(b.grid, st, Action::move_forward, cancel);
  EXPECT_TRUE(q.collided);
  EXPECT_EQ(q.state.position, st.position);
  // Head-on into the wall: no motion in either mode.
  const StepResult h = step(b.grid, AgentState{st.position, 0.0f}, Action::move_forward, slide);
  EXPECT_TRUE(h.collided);
  EXPECT_NEAR((h.state.position - st.position).norm(), 0.0f, 0.03f);
}

TEST(Agent, NoisyRandomWalkNeverLeavesNavigableSpace) {
  Built b = build(small_house());
  AgentConfig cfg;
  cfg.noise_forward_std = 0.05f;
  cfg.noise_lateral_std = 0.05f;
  cfg.noise_turn_std_deg = 3.0f;
  Agent a(b.grid, AgentState{{1.0f, 0, 3.0f}, 0.3f}, cfg, 42);
  ASSERT_TRUE(b.grid.is_navigable(a.state().position));
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> pick(1, 3);
  int collisions = 0;
  for (int k = 0; k < 5000; ++k) {
    const auto r = a.act(static_cast<Action>(pick(rng) == 1 ? 1 : pick(rng)));
    collisions += r.collided;
    ASSERT_TRUE(b.grid.is_navigable(a.state().position)) << "step " << k;
  }
  EXPECT_GT(collisions, 0);
  // Same seed, same trajectory.
  Agent a1(b.grid, AgentState{{1.0f, 0, 3.0f}, 0.3f}, cfg, 9), a2(b.grid, AgentState{{1.0f, 0, 3.0f}, 0.3f}, cfg, 9);
  for (int k = 0; k < 100; ++k) {
    a1.act(Action::move_forward);
    a2.act(Action::move_forward);
  }
  EXPECT_EQ(a1.state().position, a2.state().position);
}

TEST(Agent, NoSlidingStopsAtTheWallLikeHabitat) {
  // habitat-sim with allow_sliding = false (try_step_no_sliding): the agent moves straight until it
  // meets the navigable boundary and stops there; it neither slides nor stays put.
  auto s = std::make_shared<Scene>();
  add_room(*s, 0, 0, 6, 6);
  Built b = build(s);
  float edge = 3.0f;  // last navigable z going north (-Z) from the centre along x = 3
  while (b.grid.is_navigable(3.0f, edge - 0.001f)) edge -= 0.001f;
  AgentConfig stop;
  stop.collision = CollisionMode::Stop;
  // 0.1 m from the boundary, heading straight at it: moves ~0.1 m, not 0.25 m and not 0.
  const AgentState head_on{{3.0f, 0, edge + 0.1f}, 0.0f};
  const StepResult h = step(b.grid, head_on, Action::move_forward, stop);
  EXPECT_TRUE(h.collided);
  EXPECT_TRUE(b.grid.is_navigable(h.state.position));
  EXPECT_NEAR(h.state.position.x(), 3.0f, 1e-5f);
  EXPECT_NEAR(h.state.position.z(), edge, 0.01f);
  EXPECT_NEAR(h.distance_moved, 0.1f, 0.01f);
  // At 45 deg toward -X: the move follows the heading until contact (no sideways slide).
  const AgentState oblique{{3.0f, 0, edge + 0.1f}, kPi / 4};
  const StepResult o = step(b.grid, oblique, Action::move_forward, stop);
  EXPECT_TRUE(o.collided);
  EXPECT_NEAR(o.state.position.z(), edge, 0.01f);
  EXPECT_NEAR(3.0f - o.state.position.x(), 0.1f, 0.01f);  // tan 45 = 1: as far in -X as in -Z
  AgentConfig slide;
  const StepResult sl = step(b.grid, oblique, Action::move_forward, slide);
  EXPECT_GT(3.0f - sl.state.position.x(), 0.15f);  // sliding goes on along the wall
  // Free space: identical to sliding.
  const AgentState open{{3.0f, 0, 3.0f}, 0.3f};
  EXPECT_EQ(step(b.grid, open, Action::move_forward, stop).state.position,
            step(b.grid, open, Action::move_forward, slide).state.position);
}
