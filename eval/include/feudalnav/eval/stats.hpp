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

struct TableStatistics {
  int houses = 0;  ///< houses the episodes lie in; 0 = not known (no house bootstrap)
  std::vector<HouseSuccess> by_house;
  std::vector<PairedComparison> comparisons;
};

/// The statistics of a table: per graph (in `graphs` order) success by the
/// house bootstrap, and each pair of `compare` in the three scopes.
/// `house_of[e]` names episode e's house (its scene), or is empty when not
/// known. Records are the latest of each (graph, episode); failed ones are
/// left out, and a comparison uses the episodes both graphs scored.
TableStatistics table_statistics(const std::vector<std::string>& graphs, const std::vector<BenchRecord>& records,
                                 const std::vector<std::string>& house_of,
                                 const std::vector<std::pair<std::string, std::string>>& compare, int resamples,
                                 std::uint64_t seed);

}  // namespace fn::eval
