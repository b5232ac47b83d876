#include "feudalnav/eval/stats.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <stdexcept>

#include "scoring.hpp"

namespace fn::eval {

double mcnemar_exact_p(int a_only, int b_only) {
  const int n = a_only + b_only, k = std::min(a_only, b_only);
  if (n == 0) return 1.0;
  double tail = 0;  // P(X <= k), X ~ Binomial(n, 1/2), summed in log space
  for (int i = 0; i <= k; ++i)
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) - n * std::log(2.0));
  return std::min(1.0, 2 * tail);
}

std::vector<double> holm_adjusted(const std::vector<double>& p) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> out(p.size());
  double running = 0;
  for (std::size_t rank = 0; rank < order.size(); ++rank) {
    running = std::max(running, std::min(1.0, double(p.size() - rank) * p[order[rank]]));
    out[order[rank]] = running;
  }
  return out;
}

std::vector<int> cluster_indices(const std::vector<std::string>& labels) {
  std::map<std::string, int> index;
  std::vector<int> out;
  for (const auto& l : labels) out.push_back(index.emplace(l, int(index.size())).first->second);
  return out;
}

namespace {

/// Per cluster: the sum of a's values, of b's, and the count.
struct ClusterSums {
  std::vector<double> a, b;
  std::vector<int> n;
};

ClusterSums sums(const std::vector<double>& a, const std::vector<double>& b, const std::vector<int>& cluster) {
  if (a.size() != cluster.size() || (!b.empty() && b.size() != a.size()))
    throw std::invalid_argument("cluster bootstrap: values and clusters differ in length");
  const int k = cluster.empty() ? 0 : *std::max_element(cluster.begin(), cluster.end()) + 1;
  ClusterSums s{std::vector<double>(std::size_t(k)), std::vector<double>(std::size_t(k)), std::vector<int>(std::size_t(k))};
  for (std::size_t i = 0; i < a.size(); ++i) {
    s.a[std::size_t(cluster[i])] += a[i];
    if (!b.empty()) s.b[std::size_t(cluster[i])] += b[i];
    ++s.n[std::size_t(cluster[i])];
  }
  return s;
}

Interval bootstrap(const ClusterSums& s, bool difference, int resamples, std::uint64_t seed) {
  Interval out;
  const std::size_t k = s.n.size();
  const double total = std::accumulate(s.n.begin(), s.n.end(), 0.0);
  if (k == 0 || total == 0) return out;
  auto stat = [&](double sa, double sb, double n) { return 100.0 * (sa - (difference ? sb : 0.0)) / n; };
  out.value = stat(std::accumulate(s.a.begin(), s.a.end(), 0.0), std::accumulate(s.b.begin(), s.b.end(), 0.0), total);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, k - 1);
  std::vector<double> draws;
  draws.reserve(std::size_t(std::max(1, resamples)));
  for (int r = 0; r < resamples; ++r) {
    double sa = 0, sb = 0, n = 0;
    for (std::size_t j = 0; j < k; ++j) {
      const std::size_t c = pick(rng);
      sa += s.a[c], sb += s.b[c], n += s.n[c];
    }
    if (n > 0) draws.push_back(stat(sa, sb, n));
  }
  if (draws.empty()) return out;
  std::sort(draws.begin(), draws.end());
  auto at = [&](double q) { return draws[std::min(draws.size() - 1, std::size_t(q * double(draws.size())))]; };
  out.lo = at(0.025), out.hi = at(0.975);
  return out;
}

}  // namespace

Interval cluster_bootstrap(const std::vector<double>& values, const std::vector<int>& cluster, int resamples,
                           std::uint64_t seed) {
  return bootstrap(sums(values, {}, cluster), false, resamples, seed);
}

Interval cluster_bootstrap_difference(const std::vector<double>& a, const std::vector<double>& b,
                                      const std::vector<int>& cluster, int resamples, std::uint64_t seed) {
  return bootstrap(sums(a, b, cluster), true, resamples, seed);
}

TableStatistics table_statistics(const std::vector<std::string>& graphs, const std::vector<BenchRecord>& records,
                                 const std::vector<std::string>& house_of,
                                 const std::vector<std::pair<std::string, std::string>>& compare, int resamples,
                                 std::uint64_t seed, const std::vector<SeedGroup>& groups) {
  const auto is_group = [&](const std::string& name) { return is_seed_group(groups, name); };
  // Scored records by graph, sorted by episode: one order however the run went.
  std::map<std::string, std::map<std::uint64_t, const BenchRecord*>> scored;
  for (const auto& r : records)
    if (r.status == "ok") scored[r.graph][r.episode] = &r;
  auto house = [&](std::uint64_t e) { return e < house_of.size() ? house_of[std::size_t(e)] : std::string(); };
  TableStatistics out;
  bool houses_known = !house_of.empty();
  for (const auto& [g, episodes] : scored)
    for (const auto& [e, r] : episodes) houses_known = houses_known && !house(e).empty();
  if (houses_known) {
    std::vector<std::string> all(house_of.begin(), house_of.end());
    std::sort(all.begin(), all.end());
    out.houses = int(std::unique(all.begin(), all.end()) - all.begin());
    for (const auto& g : graphs) {
      HouseSuccess h;
      h.graph = g;
      for (const char* scope : {"straight", "curved", "all"}) {
        std::vector<double> values;
        std::vector<std::string> labels;
        for (const auto& [e, r] : scored[g])
          if (in_scope(scope, r->category)) values.push_back(success_of(*r)), labels.push_back(house(e));
        const Interval i = cluster_bootstrap(values, cluster_indices(labels), resamples, seed);
        (std::string(scope) == "straight" ? h.straight : std::string(scope) == "curved" ? h.curved : h.all) = i;
      }
      out.by_house.push_back(h);
    }
  }
  std::vector<double> p;
  for (const auto& [a, b] : compare) {
    if (is_group(a) || is_group(b)) continue;  // seed_group_estimates'
    for (const char* scope : {"straight", "curved", "all"}) {
      PairedComparison c;
      c.a = a, c.b = b, c.scope = scope;
      std::vector<double> va, vb;
      std::vector<std::string> labels;
      for (const auto& [e, ra] : scored[a]) {
        const auto rb = scored[b].find(e);
        if (rb == scored[b].end() || !in_scope(scope, ra->category)) continue;
        const double sa = success_of(*ra), sb = success_of(*rb->second);
        va.push_back(sa), vb.push_back(sb), labels.push_back(house(e));
        c.a_only += sa > sb, c.b_only += sb > sa;
      }
      c.episodes = int(va.size());
      if (houses_known) {
        c.difference = cluster_bootstrap_difference(va, vb, cluster_indices(labels), resamples, seed);
      } else if (c.episodes > 0) {
        c.difference.value = 100.0 * (c.a_only - c.b_only) / c.episodes;
      }
      c.p = mcnemar_exact_p(c.a_only, c.b_only);
      p.push_back(c.p);
      out.comparisons.push_back(c);
    }
  }
  out.seed_groups = seed_group_estimates(groups, records, house_of, compare, resamples, seed);
  std::vector<SeedGroupEstimate*> group_comparisons;
  for (auto& g : out.seed_groups)
    if (!g.other.empty()) group_comparisons.push_back(&g), p.push_back(g.p);
  const std::vector<double> adjusted = holm_adjusted(p);  // one family: every comparison the table claims
  for (std::size_t i = 0; i < out.comparisons.size(); ++i) out.comparisons[i].p_holm = adjusted[i];
  for (std::size_t i = 0; i < group_comparisons.size(); ++i)
    group_comparisons[i]->p_holm = adjusted[out.comparisons.size() + i];
  return out;
}

}  // namespace fn::eval
