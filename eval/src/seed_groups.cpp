// Seed groups (stats.hpp): a recipe trained with several seeds, reported as the
// mean over its seeds with an interval that resamples houses and seeds alike, so
// that a claim about the recipe does not rest on one lucky seed.
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <stdexcept>

#include "feudalnav/eval/stats.hpp"
#include "scoring.hpp"

namespace fn::eval {
namespace {

/// One side of an estimate: its graphs' successes per cluster, on the common episodes.
struct Side {
  std::vector<std::vector<double>> sums;  ///< [graph][cluster]: successes
};

/// Mean success (%) over the graphs of `side` in `draw` (indices into its graphs), on the
/// clusters counted `times` times each (total episodes `n`).
double mean_success(const Side& side, const std::vector<std::size_t>& draw, const std::vector<int>& times, double n) {
  double total = 0;
  for (std::size_t g : draw)
    for (std::size_t c = 0; c < times.size(); ++c) total += times[c] * side.sums[g][c];
  return 100.0 * total / (n * double(draw.size()));
}

double sample_sd(const std::vector<double>& v) {
  if (v.size() < 2) return 0;
  const double m = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
  double ss = 0;
  for (double x : v) ss += (x - m) * (x - m);
  return std::sqrt(ss / double(v.size() - 1));
}

class Estimator {
 public:
  Estimator(const std::vector<BenchRecord>& records, const std::vector<std::string>& house_of, int resamples,
            std::uint64_t seed)
      : house_of_(house_of), resamples_(resamples), seed_(seed) {
    for (const auto& r : records)
      if (r.status == "ok") scored_[r.graph][r.episode] = &r;
  }

  /// A's graphs against B's (B empty: A's success alone) in `scope`.
  SeedGroupEstimate estimate(const std::string& a_name, const std::vector<std::string>& a,
                             const std::string& b_name, const std::vector<std::string>& b, const std::string& scope) {
    SeedGroupEstimate out;
    out.group = a_name, out.other = b_name, out.scope = scope;
    // The episodes every graph scored, in episode order, and their clusters.
    std::vector<std::uint64_t> episodes;
    if (scored_.count(a.front()))
      for (const auto& [e, r] : scored_[a.front()]) {
        if (!in_scope(scope, r->category)) continue;
        bool everywhere = true;
        for (const auto* side : {&a, &b})
          for (const auto& g : *side) everywhere = everywhere && scored_[g].count(e);
        if (everywhere) episodes.push_back(e);
      }
    out.episodes = int(episodes.size());
    if (episodes.empty()) return out;
    const bool houses = houses_known(episodes);  // else each episode is its own cluster
    std::vector<std::string> labels;
    for (std::uint64_t e : episodes) labels.push_back(houses ? house_of_[std::size_t(e)] : std::to_string(e));
    const std::vector<int> cluster = cluster_indices(labels);
    const std::size_t k = std::size_t(*std::max_element(cluster.begin(), cluster.end()) + 1);
    const auto side_of = [&](const std::vector<std::string>& graphs) {
      Side s;
      for (const auto& g : graphs) {
        s.sums.emplace_back(k, 0.0);
        for (std::size_t i = 0; i < episodes.size(); ++i)
          s.sums.back()[std::size_t(cluster[i])] += success_of(*scored_[g][episodes[i]]);
      }
      return s;
    };
    const Side sa = side_of(a), sb = side_of(b);
    std::vector<int> once(k, 0);
    for (int c : cluster) ++once[std::size_t(c)];  // times[c] weights sums; counts come from `once`
    const double n = double(episodes.size());
    std::vector<int> all_clusters(k, 1);
    std::vector<std::size_t> all_b(b.size());
    std::iota(all_b.begin(), all_b.end(), 0);
    const double b_mean = b.empty() ? 0.0 : mean_success(sb, all_b, all_clusters, n);
    for (std::size_t g = 0; g < a.size(); ++g) out.per_seed.push_back(mean_success(sa, {g}, all_clusters, n) - b_mean);
    out.mean.value = std::accumulate(out.per_seed.begin(), out.per_seed.end(), 0.0) / double(a.size());
    out.sd = sample_sd(out.per_seed);
    // The bootstrap: clusters, then each side's seeds, with replacement.
    std::mt19937_64 rng(seed_);
    std::uniform_int_distribution<std::size_t> pick_cluster(0, k - 1), pick_a(0, a.size() - 1),
        pick_b(0, b.empty() ? 0 : b.size() - 1);
    std::vector<double> draws;
    std::vector<int> times(k);
    std::vector<std::size_t> da(a.size()), db(b.size());
    for (int r = 0; r < resamples_; ++r) {
      std::fill(times.begin(), times.end(), 0);
      double drawn = 0;
      for (std::size_t j = 0; j < k; ++j) {
        const std::size_t c = pick_cluster(rng);
        ++times[c], drawn += once[c];
      }
      for (auto& g : da) g = pick_a(rng);
      for (auto& g : db) g = pick_b(rng);
      if (drawn == 0) continue;
      draws.push_back(mean_success(sa, da, times, drawn) - (b.empty() ? 0.0 : mean_success(sb, db, times, drawn)));
    }
    if (draws.empty()) return out;
    std::sort(draws.begin(), draws.end());
    const auto at = [&](double q) { return draws[std::min(draws.size() - 1, std::size_t(q * double(draws.size())))]; };
    out.mean.lo = at(0.025), out.mean.hi = at(0.975);
    if (!b.empty()) {
      const double below = double(std::count_if(draws.begin(), draws.end(), [](double d) { return d <= 0; }));
      const double above = double(std::count_if(draws.begin(), draws.end(), [](double d) { return d >= 0; }));
      // Monte Carlo p with the observed difference counted as a draw: never 0, at least 2 / (R + 1).
      out.p = std::min(1.0, 2.0 * (std::min(below, above) + 1) / (double(draws.size()) + 1));
    }
    out.p_holm = out.p;
    return out;
  }

 private:
  /// Houses are known for every one of `episodes`.
  bool houses_known(const std::vector<std::uint64_t>& episodes) const {
    for (std::uint64_t e : episodes)
      if (e >= house_of_.size() || house_of_[std::size_t(e)].empty()) return false;
    return true;
  }

  std::map<std::string, std::map<std::uint64_t, const BenchRecord*>> scored_;
  const std::vector<std::string>& house_of_;
  int resamples_;
  std::uint64_t seed_;
};

}  // namespace

bool is_seed_group(const std::vector<SeedGroup>& groups, const std::string& name) {
  return std::any_of(groups.begin(), groups.end(), [&](const SeedGroup& g) { return g.name == name; });
}

std::vector<SeedGroupEstimate> seed_group_estimates(const std::vector<SeedGroup>& groups,
                                                    const std::vector<BenchRecord>& records,
                                                    const std::vector<std::string>& house_of,
                                                    const std::vector<std::pair<std::string, std::string>>& compare,
                                                    int resamples, std::uint64_t seed) {
  std::vector<SeedGroupEstimate> out;
  if (groups.empty()) return out;
  const auto members = [&](const std::string& name) -> std::vector<std::string> {
    for (const auto& g : groups)
      if (g.name == name) return g.graphs;
    return {name};  // a plain graph: a side of one
  };
  const auto is_group = [&](const std::string& name) { return is_seed_group(groups, name); };
  for (const auto& g : groups)
    if (g.graphs.size() < 2) throw std::invalid_argument("seed group '" + g.name + "' has fewer than two graphs");
  Estimator estimator(records, house_of, resamples, seed);
  for (const auto& g : groups)
    for (const char* scope : {"straight", "curved", "all"}) out.push_back(estimator.estimate(g.name, g.graphs, "", {}, scope));
  for (auto [a, b] : compare) {
    if (!is_group(a) && !is_group(b)) continue;
    if (!is_group(a)) std::swap(a, b);  // the group is side A: its seeds are the per-seed figures
    for (const char* scope : {"straight", "curved", "all"}) out.push_back(estimator.estimate(a, members(a), b, members(b), scope));
  }
  return out;
}

}  // namespace fn::eval
