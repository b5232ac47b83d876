// The simulator, judge and baselines as actors of a graph: episodes run end to
// end, the oracle succeeds, an agent cannot read ground truth, and a seed fixes
// the run whatever the thread count.
#include <cmath>
#include <filesystem>
#include <sstream>

#include "agent_test_support.hpp"

namespace {

using fn::test::episode_file;

fn::GraphSpec graph(const std::string& yaml) { return fn::test::graph_on_test_episodes(yaml); }

const char* kOracle = R"(
name: oracle_test
max_ticks: 510
actors:
  sim:    {type: ImageGoalSim}
  oracle: {type: ShortestPathOracle}
  judge:  {type: ImageGoalJudge}
connect:
  - sim.ground_truth -> [oracle.ground_truth, judge.ground_truth]
  - {from: oracle.action, to: sim.action, delay: 1}
)";

const char* kExplorer = R"(
name: explorer_test
max_ticks: 510
actors:
  sim:      {type: ImageGoalSim}
  explorer: {type: DepthExplorer, params: {stop_after: 60}}
  judge:    {type: ImageGoalJudge}
connect:
  - sim.depth -> explorer.depth
  - sim.ground_truth -> judge.ground_truth
  - {from: explorer.action, to: sim.action, delay: 1}
)";

std::vector<fn::EpisodeResult> run(const fn::GraphSpec& g, int threads, int n = 4) {
  return fn::test::run_graph(g, threads, n);
}

TEST(BaselineGraphs, TheOracleReachesEveryGoalWithFullSpl) {
  const auto results = run(graph(kOracle), 2);
  ASSERT_EQ(results.size(), 4u);
  for (const auto& r : results) {
    ASSERT_EQ(r.status, "ok") << r.error;
    EXPECT_EQ(r.end_reason, "stop");
    EXPECT_EQ(r.numbers.at("success"), 1.0) << r.to_json();
    EXPECT_GT(r.numbers.at("spl"), 0.9);
    EXPECT_LE(r.numbers.at("distance_to_goal"), 1.0);
    EXPECT_EQ(r.numbers.at("success_distance"), 1.0);  // the judge's default, which the failure table reads
    // The oracle walks straight to its goal: its closest approach is where it stopped or nearer.
    EXPECT_LE(r.numbers.at("closest_to_goal"), r.numbers.at("distance_to_goal"));
    EXPECT_GE(r.numbers.at("closest_to_goal"), 0.0);
    EXPECT_NE(r.texts.at("category"), "unknown");
  }
}

TEST(BaselineGraphs, TheExplorerIsScoredAndASeedFixesItsRun) {
  const auto g = graph(kExplorer);
  const auto one = run(g, 1), two = run(g, 2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(one[i].status, "ok") << one[i].error;
    EXPECT_EQ(one[i].ticks, 62u);  // 60 moves, a stop, and the tick that scores it
    EXPECT_EQ(one[i].digests, two[i].digests);
    EXPECT_EQ(one[i].numbers, two[i].numbers);
    EXPECT_GE(one[i].numbers.at("path_length"), 0.0);
  }
}

// The judge's closest approach is the least distance to the goal over every pose of the
// episode (TrajectoryLog records the same poses): what tells "came near and did not stop"
// from "never came near" among the failures.
TEST(BaselineGraphs, TheJudgeReportsTheClosestApproachOverTheEpisode) {
  auto g = fn::parse_graph(R"(
name: explorer_closest
max_ticks: 510
actors:
  sim:      {type: ImageGoalSim}
  explorer: {type: DepthExplorer, params: {stop_after: 120}}
  judge:    {type: ImageGoalJudge}
  log:      {type: TrajectoryLog}
connect:
  - sim.depth -> explorer.depth
  - sim.ground_truth -> [judge.ground_truth, log.ground_truth]
  - {from: explorer.action, to: sim.action, delay: 1}
)", "explorer_closest.yaml");
  const auto results = run(fn::test::graph_on_test_episodes(g), 2);
  const auto episodes = fn::sim::read_episodes(episode_file());
  ASSERT_EQ(results.size(), 4u);
  int nearer_than_the_end = 0;
  for (const auto& r : results) {
    ASSERT_EQ(r.status, "ok") << r.error;
    const Eigen::Vector3f goal = episodes.at(std::size_t(r.episode.id)).goal_position;
    double closest = 1e9;
    std::stringstream poses(r.texts.at("trajectory"));
    for (std::string pose; std::getline(poses, pose, ';');) {
      std::istringstream in(pose);
      double x, y, z;
      in >> x >> y >> z;
      closest = std::min(closest, std::hypot(x - goal.x(), y - goal.y(), z - goal.z()));
    }
    EXPECT_NEAR(r.numbers.at("closest_to_goal"), closest, 2e-3) << r.to_json();  // poses are logged to 0.1 mm
    EXPECT_LE(r.numbers.at("closest_to_goal"), r.numbers.at("distance_to_goal") + 1e-9);
    nearer_than_the_end += r.numbers.at("closest_to_goal") < r.numbers.at("distance_to_goal") - 0.05;
  }
  EXPECT_GT(nearer_than_the_end, 0) << "no episode passed nearer than it ended: the test shows nothing";
}

TEST(BaselineGraphs, AnAgentMayNotReadGroundTruth) {
  auto g = fn::parse_graph(R"(
name: cheat
actors:
  sim:   {type: ImageGoalSim}
  agent: {type: ShortestPathOracle, agent: true}
connect:
  - sim.ground_truth -> agent.ground_truth
  - {from: agent.action, to: sim.action, delay: 1}
)", "cheat.yaml");
  try {
    fn::validate_graph(g);
    FAIL() << "an agent reading ground truth was accepted";
  } catch (const fn::GraphError& e) {
    EXPECT_NE(std::string(e.what()).find("agent actor 'agent' reads privileged channel sim.ground_truth"),
              std::string::npos) << e.what();
  }
}

TEST(BaselineGraphs, StaleEpisodesFailTheirEpisodeWithAClearError) {
  auto g = graph(kOracle);
  // An episode whose start is outside the house: as from another scene version.
  auto eps = fn::sim::read_episodes(episode_file());
  eps.resize(1);
  eps[0].start_position = Eigen::Vector3f(500, 0, 500);
  const std::string bad = ::testing::TempDir() + "/stale_" + std::to_string(getpid()) + ".json.gz";
  fn::sim::write_episodes(bad, eps);
  for (auto& a : g.actors)
    if (a.type == "ImageGoalSim") a.params["episodes"].scalar = bad;
  const auto r = run(g, 1, 1);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].status, "failed");
  EXPECT_NE(r[0].error.find("cannot be reached from the start"), std::string::npos) << r[0].error;
  std::filesystem::remove(bad);
}

}  // namespace
