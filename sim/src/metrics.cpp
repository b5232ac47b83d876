// Episode metrics and their per-category tables.
#include "feudalnav/sim/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace fn::sim {

float path_length(const std::vector<Eigen::Vector3f>& p) {
  double s = 0;
  for (std::size_t k = 1; k < p.size(); ++k) s += (p[k] - p[k - 1]).norm();
  return static_cast<float>(s);
}

EpisodeMetrics score_episode(bool called_stop, int num_actions, float distance_to_goal, float path_length,
                             float shortest_length, const MetricsConfig& cfg) {
  EpisodeMetrics m;
  m.num_actions = num_actions;
  m.shortest_length = shortest_length;
  m.path_length = path_length;
  m.distance_to_goal = distance_to_goal;
  m.success = called_stop && num_actions <= cfg.max_actions && std::isfinite(distance_to_goal) &&
              distance_to_goal <= cfg.success_distance;
  const float l = shortest_length;
  if (m.success) m.spl = l > 0 ? l / std::max(l, path_length) : 1.0f;
  return m;
}

EpisodeMetrics compute_metrics(const EpisodeRun& run, const MetricsConfig& cfg) {
  const Eigen::Vector3f end = run.positions.empty() ? Eigen::Vector3f(Eigen::Vector3f::Constant(NAN)) : run.positions.back();
  return score_episode(run.called_stop, run.num_actions, (end - run.goal_position).norm(), path_length(run.positions),
                       run.shortest_length, cfg);
}

void MetricsTable::add(const Category& c, const EpisodeMetrics& m) { per_[static_cast<std::size_t>(c.index())].push_back(m); }

namespace {
MetricsTable::Cell reduce(const std::vector<const EpisodeMetrics*>& ms) {
  MetricsTable::Cell c;
  c.episodes = ms.size();
  if (ms.empty()) return c;
  for (const EpisodeMetrics* m : ms) {
    c.success += m->success ? 1.0 : 0.0;
    c.spl += m->spl;
    c.distance_to_goal += m->distance_to_goal;
    c.path_length += m->path_length;
  }
  const double n = static_cast<double>(ms.size());
  c.success /= n;
  c.spl /= n;
  c.distance_to_goal /= n;
  c.path_length /= n;
  return c;
}
}  // namespace

MetricsTable::Cell MetricsTable::category(const Category& c) const {
  std::vector<const EpisodeMetrics*> ms;
  for (const auto& m : per_[static_cast<std::size_t>(c.index())]) ms.push_back(&m);
  return reduce(ms);
}

MetricsTable::Cell MetricsTable::average(PathType t) const {
  Cell out;
  int k = 0;
  for (int d = 0; d < 3; ++d) {
    const Cell c = category(Category{t, static_cast<Difficulty>(d)});
    if (c.episodes == 0) continue;
    out.episodes += c.episodes;
    out.success += c.success;
    out.spl += c.spl;
    out.distance_to_goal += c.distance_to_goal;
    out.path_length += c.path_length;
    ++k;
  }
  if (k > 0) {
    out.success /= k;
    out.spl /= k;
    out.distance_to_goal /= k;
    out.path_length /= k;
  }
  return out;
}

MetricsTable::Cell MetricsTable::overall() const {
  std::vector<const EpisodeMetrics*> ms;
  for (const auto& v : per_)
    for (const auto& m : v) ms.push_back(&m);
  return reduce(ms);
}

std::string MetricsTable::markdown(const std::string& label) const {
  auto fmt = [](const Cell& c) {
    if (c.episodes == 0) return std::string("- / -");
    char b[64];
    std::snprintf(b, sizeof b, "%.2f / %.2f", 100 * c.success, 100 * c.spl);
    return std::string(b);
  };
  std::ostringstream o;
  o << "| model | Straight Easy | Straight Medium | Straight Hard | Straight Avg | Curved Easy | Curved Medium | "
       "Curved Hard | Curved Avg |\n";
  o << "|---|---|---|---|---|---|---|---|---|\n";
  o << "| " << label;
  for (PathType t : {PathType::Straight, PathType::Curved}) {
    for (int d = 0; d < 3; ++d) o << " | " << fmt(category(Category{t, static_cast<Difficulty>(d)}));
    o << " | " << fmt(average(t));
  }
  o << " |\n";
  return o.str();
}

std::string MetricsTable::csv() const {
  std::ostringstream o;
  o << "category,episodes,success,spl,distance_to_goal,path_length\n";
  auto line = [&](const std::string& name, const Cell& c) {
    char b[160];
    std::snprintf(b, sizeof b, "%s,%zu,%.4f,%.4f,%.4f,%.4f\n", name.c_str(), c.episodes, c.success, c.spl,
                  c.distance_to_goal, c.path_length);
    o << b;
  };
  for (const Category& c : all_categories()) line(c.name(), category(c));
  line("straight_avg", average(PathType::Straight));
  line("curved_avg", average(PathType::Curved));
  line("overall", overall());
  return o.str();
}

}  // namespace fn::sim
