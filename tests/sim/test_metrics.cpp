// Success, SPL, distance to goal, and the per-category table.
#include <gtest/gtest.h>

#include "feudalnav/sim/metrics.hpp"

using namespace fn::sim;

namespace {
EpisodeRun run(bool stop, int actions, Eigen::Vector3f end, float shortest, float travelled_x) {
  EpisodeRun r;
  r.positions = {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(travelled_x, 0, 0), end};
  r.called_stop = stop;
  r.num_actions = actions;
  r.goal_position = Eigen::Vector3f(5, 0, 0);
  r.shortest_length = shortest;
  return r;
}
}  // namespace

TEST(Metrics, SuccessAndSpl) {
  // Stopped 0.5 m from the goal after travelling 5 + 0.5 m; shortest 5 m.
  EpisodeMetrics m = compute_metrics(run(true, 40, {4.5f, 0, 0}, 5.0f, 5.0f));
  EXPECT_TRUE(m.success);
  EXPECT_NEAR(m.distance_to_goal, 0.5f, 1e-6f);
  EXPECT_NEAR(m.path_length, 5.5f, 1e-5f);
  EXPECT_NEAR(m.spl, 5.0f / 5.5f, 1e-6f);
  // Exactly 1.0 m counts; beyond does not.
  EXPECT_TRUE(compute_metrics(run(true, 40, {4.0f, 0, 0}, 5.0f, 4.0f)).success);
  EXPECT_FALSE(compute_metrics(run(true, 40, {3.9f, 0, 0}, 5.0f, 3.9f)).success);
  // No stop, or over the action limit: failure, SPL 0.
  EXPECT_FALSE(compute_metrics(run(false, 500, {5, 0, 0}, 5.0f, 5.0f)).success);
  EXPECT_FALSE(compute_metrics(run(true, 501, {5, 0, 0}, 5.0f, 5.0f)).success);
  EXPECT_EQ(compute_metrics(run(false, 500, {5, 0, 0}, 5.0f, 5.0f)).spl, 0.0f);
  // A path shorter than the geodesic (cut within 1 m) caps SPL at 1.
  EXPECT_NEAR(compute_metrics(run(true, 10, {4.5f, 0, 0}, 5.0f, 4.5f)).spl, 1.0f, 1e-6f);
}

// The rules on a reduced outcome, as the judge actor calls them.
TEST(Metrics, ScoreEpisodeFromOutcome) {
  const EpisodeMetrics m = score_episode(true, 40, 0.5f, 5.5f, 5.0f);
  EXPECT_TRUE(m.success);
  EXPECT_NEAR(m.spl, 5.0f / 5.5f, 1e-6f);
  EXPECT_FALSE(score_episode(true, 40, 1.01f, 5.5f, 5.0f).success);
  EXPECT_FALSE(score_episode(false, 40, 0.5f, 5.5f, 5.0f).success);
  // A zero-length episode stopped on the spot: SPL 1, not 0/0.
  const EpisodeMetrics z = score_episode(true, 1, 0.0f, 0.0f, 0.0f);
  EXPECT_TRUE(z.success);
  EXPECT_EQ(z.spl, 1.0f);
}

TEST(Metrics, TableLayoutAndAverages) {
  MetricsTable t;
  const Category se{PathType::Straight, Difficulty::Easy}, sm{PathType::Straight, Difficulty::Medium},
      ch{PathType::Curved, Difficulty::Hard};
  EpisodeMetrics ok;
  ok.success = true;
  ok.spl = 0.5f;
  EpisodeMetrics bad;
  t.add(se, ok);
  t.add(se, bad);
  t.add(sm, ok);
  t.add(ch, bad);
  EXPECT_NEAR(t.category(se).success, 0.5, 1e-9);
  EXPECT_NEAR(t.category(se).spl, 0.25, 1e-9);
  // Straight avg = mean of easy (0.5) and medium (1.0); hard has no episodes.
  EXPECT_NEAR(t.average(PathType::Straight).success, 0.75, 1e-9);
  EXPECT_NEAR(t.overall().success, 0.5, 1e-9);
  const std::string md = t.markdown("FeudalNav");
  EXPECT_NE(md.find("| model | Straight Easy | Straight Medium | Straight Hard | Straight Avg | Curved Easy"), std::string::npos);
  EXPECT_NE(md.find("| FeudalNav | 50.00 / 25.00 | 100.00 / 50.00 | - / - | 75.00 / 37.50 |"), std::string::npos) << md;
  const std::string csv = t.csv();
  EXPECT_NE(csv.find("category,episodes,success,spl"), std::string::npos);
  EXPECT_NE(csv.find("straight_easy,2,0.5000,0.2500"), std::string::npos) << csv;
  EXPECT_NE(csv.find("curved_hard,1,0.0000"), std::string::npos) << csv;
}
