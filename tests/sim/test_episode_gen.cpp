// Episode generation obeys every threshold of the NRNS protocol (both variants).
#include <gtest/gtest.h>

#include <cmath>

#include "feudalnav/sim/episodes.hpp"
#include "feudalnav/sim/geodesic.hpp"
#include "nav_test_scenes.hpp"

using namespace fn::sim;
using namespace fn::sim::test;

namespace {
constexpr float kPi = 3.14159265358979323846f;

void check_protocol(const EpisodeProtocol& P) {
  Built b = build(small_house());
  EpisodeGenerator gen(b.grid, P, scene_id_for("gen:test/3"), 11);
  std::array<int, 6> quota;
  quota.fill(6);
  const auto eps = gen.generate(quota, 3000);
  ASSERT_FALSE(eps.empty());
  std::array<int, 6> count{};
  for (const Episode& e : eps) {
    ASSERT_TRUE(e.category);
    ++count[static_cast<std::size_t>(e.category->index())];
    EXPECT_EQ(e.scene_id, "data/scene_datasets/feudalnav/test_3.glb");
    EXPECT_TRUE(b.grid.is_navigable(e.start_position));
    EXPECT_TRUE(b.grid.is_navigable(e.goal_position));
    EXPECT_GE(b.grid.island_radius(b.grid.island_of(e.start_position.x(), e.start_position.z())), 1.5f);
    EXPECT_LE(std::abs(e.goal_position.y() - e.start_position.y()), 0.35f);
    const float geo = geodesic_distance(b.grid, e.start_position, e.goal_position);
    EXPECT_NEAR(geo, e.length_shortest, 0.02f * geo + 0.02f);
    EXPECT_GE(e.length_shortest, 1.5f);
    EXPECT_LE(e.length_shortest, 10.0f);
    EXPECT_LT(e.follower_actions, 500);
    const float euc = (e.goal_position - e.start_position).norm();  // 3-D, as NRNS measures it
    EXPECT_NEAR(euc, e.euclidean_distance, 1e-4f);
    const float dh = std::abs(wrap_angle(quaternion_to_yaw(e.goal_rotation) - quaternion_to_yaw(e.start_rotation))) * 180 / kPi;
    EXPECT_NEAR(dh, e.heading_difference_deg, 1e-2f);
    const bool straight = e.length_shortest / euc < 1.2f &&
                          (P.variant == ProtocolVariant::Code ? dh <= 35.01f : dh < 44.99f);
    EXPECT_EQ(e.category->path_type, straight ? PathType::Straight : PathType::Curved) << e.episode_id;
    const float d = P.variant == ProtocolVariant::Code ? e.length_shortest : euc;
    if (P.variant == ProtocolVariant::Paper) {
      EXPECT_GE(d, 1.5f);
      EXPECT_LT(d, 10.0f);
    }
    const Difficulty want = d < 3 ? Difficulty::Easy : d < 5 ? Difficulty::Medium : Difficulty::Hard;
    EXPECT_EQ(e.category->difficulty, want) << e.episode_id;
  }
  for (int c = 0; c < 6; ++c) EXPECT_LE(count[static_cast<std::size_t>(c)], 6);
  // A 10 x 8 m house has room for every category but the rarest; expect most filled.
  int filled = 0;
  for (int c = 0; c < 6; ++c) filled += count[static_cast<std::size_t>(c)] == 6;
  EXPECT_GE(filled, 4);
  // Deterministic.
  EpisodeGenerator again(b.grid, P, "x", 11);
  const auto eps2 = again.generate(quota, 3000);
  ASSERT_EQ(eps2.size(), eps.size());
  EXPECT_EQ(eps2.back().start_position, eps.back().start_position);
}
}  // namespace

TEST(EpisodeGen, PaperProtocolThresholds) { check_protocol(EpisodeProtocol::paper()); }
TEST(EpisodeGen, CodeProtocolThresholds) { check_protocol(EpisodeProtocol::code()); }

TEST(EpisodeGen, ClassifyBoundaries) {
  const auto paper = EpisodeProtocol::paper(), code = EpisodeProtocol::code();
  const float d40 = 40 * kPi / 180, d35 = 35 * kPi / 180;
  EXPECT_EQ(paper.classify(2.0f, 2.0f, d40)->path_type, PathType::Straight);
  EXPECT_EQ(code.classify(2.0f, 2.0f, d40)->path_type, PathType::Curved);
  EXPECT_EQ(code.classify(2.0f, 2.0f, d35)->path_type, PathType::Straight);
  EXPECT_EQ(paper.classify(2.0f, 2.0f, 45 * kPi / 180)->path_type, PathType::Curved);
  EXPECT_EQ(paper.classify(2.4f, 2.0f, 0)->path_type, PathType::Curved);  // ratio 1.2 is not < 1.2
  // Geodesic 3.5 but euclidean 2.5: medium by the code, easy by the paper.
  EXPECT_EQ(code.classify(3.5f, 2.5f, 0)->difficulty, Difficulty::Medium);
  EXPECT_EQ(paper.classify(3.5f, 2.5f, 0)->difficulty, Difficulty::Easy);
  EXPECT_EQ(code.classify(5.0f, 4.9f, 0)->difficulty, Difficulty::Hard);
  // Out of range.
  EXPECT_FALSE(paper.classify(1.4f, 1.4f, 0));
  EXPECT_FALSE(code.classify(10.5f, 8.0f, 0));
  EXPECT_FALSE(paper.classify(2.0f, 1.2f, 0));  // euclidean below 1.5: no paper category
  EXPECT_TRUE(code.classify(2.0f, 1.2f, 0));
  EXPECT_EQ(Category::from_index(4).name(), "curved_medium");
  EXPECT_THROW(EpisodeProtocol::from_name("nrns"), std::invalid_argument);
  EXPECT_EQ(scene_spec_for(scene_id_for("gen:val/12")), "gen:val/12");
  EXPECT_EQ(scene_spec_for("data/scene_datasets/gibson/Cantwell.glb"), "data/scene_datasets/gibson/Cantwell.glb");
}

TEST(EpisodeGen, VariantsFollowNrnsGenerationCode) {
  // NRNS generate_test_instances.py: ShortestPathFollower(success_distance = 0.05), 500-move drop,
  // second source = the pose recorded before the 10th step (after 9), kept only when straight,
  // goal = the pose recorded before the last move. The paper variant keeps the paper's wording.
  const auto paper = EpisodeProtocol::paper(), code = EpisodeProtocol::code();
  EXPECT_FLOAT_EQ(paper.follower.goal_radius, 0.05f);
  EXPECT_FLOAT_EQ(code.follower.goal_radius, 0.05f);
  EXPECT_EQ(paper.max_follower_actions, 500);
  EXPECT_EQ(code.max_follower_actions, 500);
  EXPECT_EQ(paper.second_episode_offset, 10);
  EXPECT_EQ(code.second_episode_offset, 9);
  EXPECT_FALSE(paper.second_episode_straight_only);
  EXPECT_TRUE(code.second_episode_straight_only);
  EXPECT_FALSE(paper.goal_pose_before_last_action);
  EXPECT_TRUE(code.goal_pose_before_last_action);
  EXPECT_FLOAT_EQ(paper.min_island_radius, 1.5f);
  EXPECT_FLOAT_EQ(paper.max_height_difference, 0.35f);
}

TEST(EpisodeGen, CodeVariantGeneratesWithTheSmallGoalRadius) {
  // The 0.05 m follower radius drops paths the follower cannot finish; enough must remain.
  Built b = build(small_house());
  std::array<int, 6> quota;
  quota.fill(3);
  EpisodeGenerator gen(b.grid, EpisodeProtocol::code(), "x", 5);
  const auto eps = gen.generate(quota, 2000);
  ASSERT_FALSE(eps.empty());
  const auto& st = gen.stats();
  EXPECT_GE(st.paths_followed, st.paths_dropped_long + st.paths_not_reached);
  for (const Episode& e : eps) {
    EXPECT_GE(e.follower_actions, 2) << e.episode_id;
    EXPECT_LE(e.follower_actions, 500) << e.episode_id;
  }
}

// When the follower's first 10 actions are all turns, the second episode of a
// path starts where the first does: the same start and goal with another
// heading. The protocol keeps them; drop_repeated_starts leaves them out.
TEST(EpisodeGen, RepeatedStartsAreCountedAndCanBeDropped) {
  Built b = build(small_house());
  std::array<int, 6> quota;
  quota.fill(20);
  auto repeats = [](const std::vector<Episode>& eps) {
    int n = 0;
    for (std::size_t i = 0; i < eps.size(); ++i)
      for (std::size_t k = 0; k < i; ++k)
        if (eps[i].start_position == eps[k].start_position && eps[i].goal_position == eps[k].goal_position) ++n;
    return n;
  };
  EpisodeProtocol P = EpisodeProtocol::paper();
  const auto kept = EpisodeGenerator(b.grid, P, "x", 7).generate(quota, 3000);
  P.drop_repeated_starts = true;
  const auto dropped = EpisodeGenerator(b.grid, P, "x", 7).generate(quota, 3000);
  EXPECT_GT(repeats(kept), 0) << "the protocol repeats some starts (about 9 % on real plans)";
  EXPECT_EQ(repeats(dropped), 0);
  EXPECT_FALSE(dropped.empty());
}
