// The statistics a benchmark's claims rest on, beyond each cell's interval.
// Episodes cluster in houses (a graph's success differs a lot from house to
// house), so intervals are also given by a bootstrap over houses (cluster
// bootstrap: houses are drawn with replacement, each with all its episodes).
// Two graphs are compared on the same episodes: the exact McNemar test on the
// discordant episodes, the house bootstrap of the difference, and Holm's
// correction over every comparison a table makes.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "feudalnav/eval/results.hpp"

namespace fn::eval {

struct Interval {
  double value = 0, lo = 0, hi = 0;  ///< in %
};

/// Two-sided exact McNemar p-value: `a_only` episodes only the first graph
/// solved, `b_only` only the second (binomial, p = 1/2, on their sum).
double mcnemar_exact_p(int a_only, int b_only);

/// Holm's step-down adjustment of `p` (each multiplied by the number of
/// hypotheses not yet rejected, kept monotone, capped at 1), in their order.
std::vector<double> holm_adjusted(const std::vector<double>& p);

/// Percentile bootstrap (95 %, in %) of the mean of `values` (in [0, 1]) over
/// clusters: `resamples` draws of as many clusters as there are, with
/// replacement, each bringing all its values. `cluster[i]` is value i's
/// cluster (0 .. clusters-1). The same inputs and seed give the same interval.
Interval cluster_bootstrap(const std::vector<double>& values, const std::vector<int>& cluster, int resamples,
                           std::uint64_t seed);

/// The same for the paired difference mean(a) - mean(b), in points.
Interval cluster_bootstrap_difference(const std::vector<double>& a, const std::vector<double>& b,
                                      const std::vector<int>& cluster, int resamples, std::uint64_t seed);

/// Cluster indices (0 ..) for labels, in order of first appearance.
std::vector<int> cluster_indices(const std::vector<std::string>& labels);

/// Two graphs on the episodes both scored, in one scope.
struct PairedComparison {
  std::string a, b;           ///< graph names: the claim is "a is better than b"
  std::string scope;          ///< "straight", "curved" or "all"
  int episodes = 0;           ///< scored for both
  int a_only = 0, b_only = 0; ///< episodes only a solved, only b solved
  Interval difference;        ///< success of a minus b, points; lo/hi by the house bootstrap (0 without houses)
  double p = 1;               ///< exact McNemar, two-sided
  double p_holm = 1;          ///< Holm-adjusted over every comparison of the table
};

/// Success by the house bootstrap of one graph: straight, curved, all.
struct HouseSuccess {
  std::string graph;
  Interval straight, curved, all;
};

/// Graphs that are one recipe trained with several seeds (a config's `seed_groups`, results'
/// `--seed-group`): their spread is the training seed's, beside the episodes' intervals.
struct SeedGroup {
  std::string name;
  std::vector<std::string> graphs;  ///< at least two
};

/// Whether `name` is one of `groups`' names (a comparison's side may be a graph or a group).
bool is_seed_group(const std::vector<SeedGroup>& groups, const std::string& name);

/// A seed group's success over its seeds, or its difference to a graph or another seed group, in
/// one scope, on the episodes every graph involved scored. The interval draws houses with
/// replacement (each with all its episodes; episodes alone when houses are not known) and,
/// independently, each side's seeds with replacement, so it holds both the episodes' and the
/// training seed's variation.
struct SeedGroupEstimate {
  std::string group;             ///< side A, a seed group
  std::string other;             ///< "" for the group's own success; else side B, a graph or a seed group
  std::string scope;             ///< "straight", "curved" or "all"
  int episodes = 0;              ///< scored by every graph involved
  std::vector<double> per_seed;  ///< each of A's graphs: its success, or minus B's mean success (%, points)
  Interval mean;                 ///< the mean over A's seeds (minus B's); lo/hi by the bootstrap over houses and seeds
  double sd = 0;                 ///< the sample standard deviation of per_seed
  double p = 1;                  ///< differences only: two-sided bootstrap p, 2 (k + 1) / (R + 1) for k of R draws on the far side of 0
  double p_holm = 1;             ///< that p with Holm's correction over every comparison of the table
};

struct TableStatistics {
  int houses = 0;  ///< houses the episodes lie in; 0 = not known (no house bootstrap)
  std::vector<HouseSuccess> by_house;
  std::vector<PairedComparison> comparisons;  ///< the pairs of graphs
  /// Each seed group's success (other ""), in groups' order and the three scopes, then the
  /// comparisons that name a seed group.
  std::vector<SeedGroupEstimate> seed_groups;
};

/// The seed groups' estimates of a table (see SeedGroupEstimate): each group's success, then each
/// pair of `compare` that names a group on either side (a group on side B only is put on side A,
/// so that the per-seed figures are a group's). p_holm is left at p: table_statistics corrects it
/// together with the graphs' comparisons.
std::vector<SeedGroupEstimate> seed_group_estimates(const std::vector<SeedGroup>& groups,
                                                    const std::vector<BenchRecord>& records,
                                                    const std::vector<std::string>& house_of,
                                                    const std::vector<std::pair<std::string, std::string>>& compare,
                                                    int resamples, std::uint64_t seed);

/// The statistics of a table: per graph (in `graphs` order) success by the
/// house bootstrap, and each pair of `compare` in the three scopes; with
/// `groups`, their estimates (seed_group_estimates), and Holm's correction runs
/// over the graphs' and the groups' comparisons together.
/// `house_of[e]` names episode e's house (its scene), or is empty when not
/// known. Records are the latest of each (graph, episode); failed ones are
/// left out, and a comparison uses the episodes both graphs scored.
TableStatistics table_statistics(const std::vector<std::string>& graphs, const std::vector<BenchRecord>& records,
                                 const std::vector<std::string>& house_of,
                                 const std::vector<std::pair<std::string, std::string>>& compare, int resamples,
                                 std::uint64_t seed, const std::vector<SeedGroup>& groups = {});

}  // namespace fn::eval
