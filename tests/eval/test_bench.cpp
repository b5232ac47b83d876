// The pieces of `feudalnav bench` that its CLI tests cannot pin down to the
// digit: interval values against published references, the results file's
// repair of a torn line, and the shard taken from scheduler variables.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "feudalnav/eval/config.hpp"
#include "feudalnav/eval/maps.hpp"
#include "feudalnav/eval/results.hpp"
#include "feudalnav/eval/shard.hpp"
#include "feudalnav/eval/stats.hpp"
#include "feudalnav/eval/table.hpp"
#include "feudalnav/framework/graph.hpp"
#include "feudalnav/framework/usage_error.hpp"

namespace fn::eval {
namespace {

// Wilson 95 % intervals as tabulated by Newcombe (1998), Table I, method 3.
TEST(BenchTable, WilsonMatchesPublishedValues) {
  const Interval a = wilson_interval(81, 263);
  EXPECT_NEAR(a.lo, 25.53, 0.01);
  EXPECT_NEAR(a.hi, 36.62, 0.01);
  const Interval b = wilson_interval(15, 148);
  EXPECT_NEAR(b.lo, 6.24, 0.01);
  EXPECT_NEAR(b.hi, 16.05, 0.01);
  const Interval c = wilson_interval(0, 20);
  EXPECT_DOUBLE_EQ(c.lo, 0.0);
  EXPECT_NEAR(c.hi, 16.11, 0.01);
  const Interval d = wilson_interval(1, 29);
  EXPECT_NEAR(d.lo, 0.61, 0.01);
  EXPECT_NEAR(d.hi, 17.18, 0.01);
  EXPECT_EQ(wilson_interval(0, 0).value, 0.0);  // an empty cell, not NaN
  // No success, or all: the bound at that end is exactly the estimate, for any n (rounding once
  // put 0 of 6's lower bound at 2.8e-15 %, above its 0 %).
  for (int n = 1; n <= 100; ++n) {
    EXPECT_EQ(wilson_interval(0, n).lo, 0.0) << n;
    EXPECT_EQ(wilson_interval(n, n).hi, 100.0) << n;
  }
}

TEST(BenchTable, BootstrapIsSeededAndBracketsTheMean) {
  std::vector<double> v;
  for (int i = 0; i < 40; ++i) v.push_back(i % 3 == 0 ? 0.0 : 0.5 + 0.01 * i);
  const Interval a = bootstrap_interval(v, 2000, 1), b = bootstrap_interval(v, 2000, 1), c = bootstrap_interval(v, 2000, 2);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_EQ(a.value, c.value);
  EXPECT_NE(a.lo, c.lo);  // another seed, other resamples
  EXPECT_LT(a.lo, a.value);
  EXPECT_GT(a.hi, a.value);
  // The standard error of this sample's mean is about 4.5 %: the 95 % interval spans roughly 4 of them.
  EXPECT_GT(a.hi - a.lo, 12.0);
  EXPECT_LT(a.hi - a.lo, 24.0);
  const Interval same = bootstrap_interval(std::vector<double>(10, 0.25), 500, 1);
  EXPECT_DOUBLE_EQ(same.lo, 25.0);
  EXPECT_DOUBLE_EQ(same.hi, 25.0);
}

TEST(BenchTable, CellsPoolTheirCategoriesAndLeaveFailuresUnscored) {
  std::vector<BenchRecord> records;
  auto add = [&](std::uint64_t e, const std::string& cat, double success, double spl, const std::string& status = "ok") {
    BenchRecord r;
    r.graph = "g";
    r.episode = e;
    r.category = cat;
    r.status = status;
    if (status == "ok") r.numbers = {{"success", success}, {"spl", spl}};
    records.push_back(r);
  };
  add(0, "straight_easy", 1, 0.8);
  add(1, "straight_hard", 0, 0);
  add(2, "curved_easy", 1, 0.4);
  add(3, "curved_easy", 0, 0, "failed");
  BenchTable t;
  fill_table(t, {{"g", "g.yaml"}}, records);
  ASSERT_EQ(t.rows.size(), 1u);
  const auto& cells = t.rows[0].cells;
  EXPECT_EQ(cells[0].episodes, 1);              // straight easy
  EXPECT_DOUBLE_EQ(cells[3].success.value, 50);  // straight avg: 1 of 2
  EXPECT_DOUBLE_EQ(cells[3].spl.value, 40);
  EXPECT_EQ(cells[4].episodes, 1);              // curved easy: the failure is not scored ...
  EXPECT_EQ(cells[4].failed, 1);                // ... but counted
  EXPECT_EQ(cells[8].episodes, 3);              // all
  EXPECT_EQ(cells[8].failed, 1);
}

class ResultsFile : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (std::filesystem::temp_directory_path() / ("bench_results_" + std::to_string(::getpid()) + ".jsonl")).string();
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::string path_;
};

TEST_F(ResultsFile, RoundTripsEveryFieldExactly) {
  BenchRecord r;
  r.graph = "a \"quoted\" name";
  r.episode = 17;
  r.category = "curved_hard";
  r.seed = 18446744073709551557ull;
  r.numbers = {{"spl", 0.1 + 0.2}, {"success", 1}};
  r.texts = {{"note", "x\ny"}};
  {
    ResultsAppender out(path_);
    out.append(r);
  }
  const auto back = read_results(path_, false);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].graph, r.graph);
  EXPECT_EQ(back[0].seed, r.seed);
  EXPECT_EQ(back[0].numbers.at("spl"), 0.1 + 0.2);  // bit for bit
  EXPECT_EQ(back[0].texts.at("note"), "x\ny");
}

TEST_F(ResultsFile, DropsATornLastLineAndCutsIt) {
  BenchRecord r;
  r.graph = "g";
  r.category = "straight_easy";
  {
    ResultsAppender out(path_);
    out.append(r);
  }
  const auto whole = std::filesystem::file_size(path_);
  std::ofstream(path_, std::ios::app) << "{\"graph\":\"g\",\"epis";
  EXPECT_EQ(read_results(path_, false).size(), 1u);
  EXPECT_GT(std::filesystem::file_size(path_), whole);  // reading alone leaves the file as it is
  EXPECT_EQ(read_results(path_, true).size(), 1u);
  EXPECT_EQ(std::filesystem::file_size(path_), whole);
}

TEST_F(ResultsFile, ABrokenMiddleLineIsAnErrorNamingIt) {
  std::ofstream(path_) << "{\"graph\":\"g\"}\nnot json\n";
  try {
    read_results(path_, true);
    FAIL() << "accepted a broken line";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path_ + ":1: not a bench result"), std::string::npos) << e.what();
  }
}

// Exact McNemar: two-sided binomial tail on the discordant pairs.
TEST(BenchStats, McNemarExactMatchesTheBinomialTail) {
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(0, 5), 2.0 / 32);        // 2 * P(X <= 0), X ~ B(5, 1/2)
  EXPECT_NEAR(mcnemar_exact_p(9, 1), 2.0 * 11 / 1024, 1e-12);  // 2 * P(X <= 1), X ~ B(10, 1/2)
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(3, 3), 1.0);
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(0, 0), 1.0);
  EXPECT_LT(mcnemar_exact_p(115, 60), 0.001);  // the learned table's Stacked FeudalNav vs the twin
}

TEST(BenchStats, HolmMultipliesByTheHypothesesLeftAndStaysMonotone) {
  const std::vector<double> adjusted = holm_adjusted({0.01, 0.04, 0.03});
  ASSERT_EQ(adjusted.size(), 3u);
  EXPECT_DOUBLE_EQ(adjusted[0], 0.03);  // smallest x 3
  EXPECT_DOUBLE_EQ(adjusted[2], 0.06);  // next x 2
  EXPECT_DOUBLE_EQ(adjusted[1], 0.06);  // 0.04 x 1, raised to stay monotone
  EXPECT_DOUBLE_EQ(holm_adjusted({0.5, 0.9})[1], 1.0);
}

// Episodes that cluster (each house all-or-nothing) give a much wider interval
// than the same successes spread evenly over the houses; the same seed gives the same interval.
TEST(BenchStats, TheHouseBootstrapWidensWithClustering) {
  std::vector<double> clustered, even;
  std::vector<int> house;
  for (int h = 0; h < 14; ++h)
    for (int e = 0; e < 40; ++e) {
      house.push_back(h);
      clustered.push_back(h % 2 ? 1.0 : 0.0);
      even.push_back(e % 2 ? 1.0 : 0.0);
    }
  const Interval c = cluster_bootstrap(clustered, house, 2000, 1), v = cluster_bootstrap(even, house, 2000, 1);
  EXPECT_DOUBLE_EQ(c.value, 50.0);
  EXPECT_DOUBLE_EQ(v.value, 50.0);
  EXPECT_DOUBLE_EQ(v.lo, 50.0);  // every house at 50 %: nothing to resample
  EXPECT_DOUBLE_EQ(v.hi, 50.0);
  EXPECT_LT(c.lo, 30.0);
  EXPECT_GT(c.hi, 70.0);
  const Interval again = cluster_bootstrap(clustered, house, 2000, 1);
  EXPECT_EQ(again.lo, c.lo);
  EXPECT_EQ(again.hi, c.hi);
  const Interval d = cluster_bootstrap_difference(clustered, even, house, 2000, 1);
  EXPECT_DOUBLE_EQ(d.value, 0.0);
  EXPECT_LT(d.lo, -20.0);
  EXPECT_GT(d.hi, 20.0);
}

// A table's comparisons: paired on the episodes both graphs scored (a failed
// episode leaves the pair), with the discordant counts and Holm over all of them.
TEST(BenchStats, ComparisonsPairEpisodesAndCorrectForEveryTest) {
  std::vector<BenchRecord> records;
  std::vector<std::string> houses;
  for (std::uint64_t e = 0; e < 60; ++e) {
    houses.push_back("house" + std::to_string(e % 6));
    const std::string category = e % 2 ? "curved_easy" : "straight_easy";
    for (const char* g : {"a", "b"}) {
      BenchRecord r;
      r.graph = g, r.episode = e, r.category = category;
      const bool a = std::string(g) == "a";
      r.numbers["success"] = a ? (e % 3 != 0) : (e % 3 == 2);  // a solves 40, b 20, b's all within a's
      r.numbers["spl"] = 0;
      if (!a && e == 59) r.status = "failed";
      records.push_back(r);
    }
  }
  const TableStatistics st = table_statistics({"a", "b"}, records, houses, {{"a", "b"}}, 500, 1);
  EXPECT_EQ(st.houses, 6);
  ASSERT_EQ(st.comparisons.size(), 3u);
  const PairedComparison& all = st.comparisons[2];
  EXPECT_EQ(all.scope, "all");
  EXPECT_EQ(all.episodes, 59);
  EXPECT_EQ(all.b_only, 0);
  EXPECT_EQ(all.a_only, 20);
  EXPECT_DOUBLE_EQ(all.p, mcnemar_exact_p(20, 0));
  EXPECT_LE(all.p, all.p_holm);
  // a's 20 extra successes all lie in 2 of the 6 houses: McNemar holds, the house bootstrap does not.
  EXPECT_EQ(comparison_verdict(all, true), "a better by McNemar (Holm), not by the house bootstrap");
  EXPECT_EQ(comparison_verdict(all, false), "a better");
  EXPECT_EQ(st.comparisons[0].scope, "straight");
  EXPECT_EQ(st.comparisons[0].episodes + st.comparisons[1].episodes, 59);
  // Without the houses: no house bootstrap, the same tests.
  const TableStatistics none = table_statistics({"a", "b"}, records, {}, {{"a", "b"}}, 500, 1);
  EXPECT_EQ(none.houses, 0);
  EXPECT_TRUE(none.by_house.empty());
  EXPECT_DOUBLE_EQ(none.comparisons[2].p_holm, all.p_holm);
}

TEST(BenchStats, SeedGroupsReportTheMeanOverSeedsAndTheirSpread) {
  // 60 episodes in 6 houses, straight and curved alternating. Seeds s1, s2, s3 of one recipe solve
  // 40, 60 and 80 % (e % 5 below 2, 3, 4); three copies of one seed (c1, c2, c3) solve 60 %; the
  // twin t solves 20 %, within every seed's successes, and every house has episodes only the seeds solve.
  std::vector<BenchRecord> records;
  std::vector<std::string> houses;
  const std::map<std::string, int> solves_below = {{"s1", 2}, {"s2", 3}, {"s3", 4}, {"c1", 3}, {"c2", 3}, {"c3", 3}, {"t", 1}};
  for (std::uint64_t e = 0; e < 60; ++e) {
    houses.push_back("house" + std::to_string(e % 6));
    for (const auto& [g, below] : solves_below) {
      BenchRecord r;
      r.graph = g, r.episode = e, r.category = e % 2 ? "curved_easy" : "straight_easy";
      r.numbers["success"] = int(e % 5) < below;
      if (g == "s3" && e == 59) r.status = "failed";  // not scored: the group's episodes are those all three scored
      records.push_back(r);
    }
  }
  const std::vector<SeedGroup> groups = {{"seeds", {"s1", "s2", "s3"}}, {"copies", {"c1", "c2", "c3"}}};
  const TableStatistics st = table_statistics({"s1", "s2", "s3", "c1", "c2", "c3", "t"}, records, houses,
                                              {{"t", "s1"}, {"t", "seeds"}}, 2000, 1, groups);
  ASSERT_EQ(st.seed_groups.size(), 9u);  // two groups' success in three scopes, then one comparison in three
  const SeedGroupEstimate& seeds = st.seed_groups[2], &copies = st.seed_groups[5], &versus = st.seed_groups[8];
  EXPECT_EQ(seeds.group, "seeds");
  EXPECT_EQ(seeds.scope, "all");
  EXPECT_EQ(seeds.episodes, 59);
  ASSERT_EQ(seeds.per_seed.size(), 3u);
  EXPECT_NEAR(seeds.per_seed[0], 100.0 * 24 / 59, 1e-9);  // e % 5 < 2 on episodes 0..58
  EXPECT_NEAR(seeds.mean.value, (seeds.per_seed[0] + seeds.per_seed[1] + seeds.per_seed[2]) / 3, 1e-9);
  EXPECT_NEAR(seeds.sd, 20.0, 0.5);
  EXPECT_LT(seeds.mean.lo, seeds.mean.value);
  EXPECT_GT(seeds.mean.hi, seeds.mean.value);
  // Copies of one seed have no spread: their interval is the houses' alone, narrower than the seeds'.
  EXPECT_EQ(copies.sd, 0.0);
  EXPECT_LT(copies.mean.hi - copies.mean.lo, seeds.mean.hi - seeds.mean.lo);
  // A group named on side B is put on side A; every seed beats the twin in every house.
  EXPECT_EQ(versus.group, "seeds");
  EXPECT_EQ(versus.other, "t");
  EXPECT_NEAR(versus.mean.value, seeds.mean.value - 100.0 * 12 / 59, 1e-9);
  EXPECT_GT(versus.mean.lo, 0.0);
  EXPECT_DOUBLE_EQ(versus.p, 2.0 / 2001);  // no draw at or below 0: the least p 2000 draws can give
  EXPECT_EQ(seed_group_verdict(versus), "seeds better");
  EXPECT_EQ(st.seed_groups[0].p, 1.0);  // a group's own success makes no claim
  // Holm runs over the graphs' 3 comparisons and the group's 3 together.
  std::vector<double> p;
  for (const auto& c : st.comparisons) p.push_back(c.p);
  for (std::size_t i = 6; i < 9; ++i) p.push_back(st.seed_groups[i].p);
  const std::vector<double> holm = holm_adjusted(p);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(st.comparisons[i].p_holm, holm[i]);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(st.seed_groups[6 + i].p_holm, holm[3 + i]);
  // The same inputs and seed give the same intervals.
  const TableStatistics again = table_statistics({"s1", "s2", "s3", "c1", "c2", "c3", "t"}, records, houses,
                                                 {{"t", "s1"}, {"t", "seeds"}}, 2000, 1, groups);
  EXPECT_EQ(again.seed_groups[2].mean.lo, seeds.mean.lo);
  EXPECT_EQ(again.seed_groups[8].mean.hi, versus.mean.hi);
}

TEST(BenchConfig, SeedGroupsFromTheCommandLine) {
  std::vector<BenchGraph> graphs(3);
  graphs[0].name = "a", graphs[1].name = "b", graphs[2].name = "c";
  const auto g = parse_seed_groups({"ab=a,b"}, graphs);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].graphs, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(parse_compare({"ab,c"}, graphs, g).at(0), (std::pair<std::string, std::string>{"ab", "c"}));
  const auto refused = [&](const std::string& v, const std::string& says) {
    try {
      parse_seed_groups({v}, graphs);
      ADD_FAILURE() << v << " was accepted";
    } catch (const fn::UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  refused("ab=a", "at least two graphs");
  refused("ab=a,a", "graph 'a' twice");
  refused("ab=a,z", "no graph named 'z'");
  refused("a=b,c", "is a graph's name");
  refused("=a,b", "give NAME=GRAPH,GRAPH");
  refused("ab=a,,b", "no graph named ''");
  EXPECT_THROW(parse_compare({"ab,c"}, graphs), fn::UsageError);  // without the group, its name is unknown
}

TEST(BenchShard, FromFlagSlurmAndKubernetes) {
  std::map<std::string, std::string> env;
  auto get = [&](const char* n) -> const char* {
    auto it = env.find(n);
    return it == env.end() ? nullptr : it->second.c_str();
  };
  EXPECT_EQ(resolve_shard("", 0, get).count, 1);
  const Shard flag = resolve_shard("2/5", 0, get);
  EXPECT_EQ(flag.index, 2);
  EXPECT_EQ(flag.count, 5);
  EXPECT_TRUE(flag.owns(7));
  EXPECT_FALSE(flag.owns(8));
  env = {{"SLURM_ARRAY_TASK_ID", "11"}, {"SLURM_ARRAY_TASK_MIN", "10"}, {"SLURM_ARRAY_TASK_COUNT", "4"}};
  const Shard slurm = resolve_shard("", 0, get);
  EXPECT_EQ(slurm.index, 1);
  EXPECT_EQ(slurm.count, 4);
  EXPECT_EQ(resolve_shard("0/2", 0, get).count, 2);  // the flag wins over the environment
  env = {{"JOB_COMPLETION_INDEX", "3"}};
  EXPECT_THROW(resolve_shard("", 0, get), UsageError);  // Kubernetes gives no count
  EXPECT_EQ(resolve_shard("", 4, get).index, 3);
  env["FEUDALNAV_SHARD_COUNT"] = "8";
  EXPECT_EQ(resolve_shard("", 0, get).count, 8);
  EXPECT_THROW(resolve_shard("", 3, get), UsageError);  // index 3 of 3
  env.clear();
  EXPECT_THROW(resolve_shard("1", 0, get), UsageError);
  EXPECT_THROW(resolve_shard("a/b", 0, get), UsageError);
  EXPECT_THROW(resolve_shard("", 2, get), UsageError);  // a count without an index
}

}  // namespace
}  // namespace fn::eval

namespace {
fn::GraphSpec oracle_graph(const std::string& sim_params) {
  return fn::parse_graph("name: oracle\nmax_ticks: 10\nactors:\n"
                         "  sim: {type: ImageGoalSim, params: {episodes: data/episodes/test" + sim_params + "}}\n"
                         "  oracle: {type: ShortestPathOracle}\n  judge: {type: ImageGoalJudge}\n"
                         "connect:\n  - sim.ground_truth -> [oracle.ground_truth, judge.ground_truth]\n"
                         "  - {from: oracle.action, to: sim.action, delay: 1}\n",
                         "oracle.yaml");
}
}  // namespace

// Bench's maps and videos and the monitor page's top-down view are drawn on the grid
// the graph's simulator judged on, so they read its walkable and floor_band.
TEST(BenchMaps, TheGridConfigIsTheSimulatorsOwn) {
  const auto plain = fn::eval::sim_grid_config(oracle_graph(""));
  EXPECT_EQ(plain.surface, fn::sim::NavGridConfig{}.surface);
  EXPECT_EQ(plain.floor_band, fn::sim::NavGridConfig{}.floor_band);
  const auto own = fn::eval::sim_grid_config(oracle_graph(", walkable: recast, floor_band: 0.4"));
  EXPECT_EQ(own.surface, fn::sim::WalkableSurface::Recast);
  EXPECT_FLOAT_EQ(own.floor_band, 0.4f);
  EXPECT_TRUE(own.band_every_storey);
}
