// plan_reuse: which finished episodes of an earlier bench output this run may take.
#include "feudalnav/eval/reuse.hpp"

#include <map>
#include <stdexcept>

#include "feudalnav/eval/episodes.hpp"

namespace fn::eval {

namespace fs = std::filesystem;

fs::path trajectory_path(const fs::path& out, const std::string& graph, std::uint64_t episode,
                         const std::string& category) {
  return out / "trajectories" / graph / ("episode-" + std::to_string(episode) + "-" + category + ".txt");
}

namespace {

/// The identity entry of graph `name`, or nullptr.
const nlohmann::ordered_json* graph_entry(const BenchManifest& m, const std::string& name) {
  for (const auto& g : m.identity.at("graphs"))
    if (g.at("name") == name) return &g;
  return nullptr;
}

/// Why the earlier run's graph `name` would not give this run's results ("" = it would).
std::string graph_differs(const BenchManifest& before, const BenchManifest& now, const std::string& name,
                          const GraphSpec& graph) {
  const auto* a = graph_entry(before, name);
  const auto* b = graph_entry(now, name);
  if (!a || !b) return "not in both";
  if (a->at("hash") != b->at("hash")) return "its graph files differ";
  if (a->at("set") != b->at("set")) return "its overrides differ";
  const auto& files_before = before.identity.contains("files") ? before.identity.at("files") : nlohmann::ordered_json();
  for (const std::string& f : named_files(graph)) {
    if (!files_before.contains(f)) return "it did not name " + f;
    if (files_before.at(f) != now.identity.at("files").at(f)) return f + " differs";
  }
  return "";
}

}  // namespace

ReusePlan plan_reuse(const std::string& dir, const BenchManifest& manifest, const std::vector<GraphSpec>& graphs,
                     const std::vector<sim::Episode>& episodes, const std::vector<std::uint64_t>& seeds,
                     const std::function<bool(std::uint64_t)>& owns, const fs::path& out) {
  BenchManifest before;
  if (!read_manifest(dir, before)) throw std::runtime_error("--reuse " + dir + ": no bench.json (not a bench output)");
  if (before.seed() != manifest.seed())
    throw std::runtime_error("--reuse " + dir + ": it ran with seed " + std::to_string(before.seed()) + ", this run " +
                             std::to_string(manifest.seed()) + ": its episodes had other seeds, nothing can be reused");
  ReusePlan plan;
  const int per_category = before.per_category();
  if (std::size_t(6) * std::size_t(per_category) > episodes.size() ||
      episode_set_digest(episodes, per_category) != before.identity.at("episodes_digest").get<std::string>()) {
    plan.not_taken.push_back("every graph (its " + std::to_string(6 * per_category) +
                             " episodes are not this set's first ones)");
    return plan;
  }
  plan.episodes = 6 * per_category;
  const auto names = manifest.graphs();
  std::map<std::string, std::size_t> graph_index;
  for (std::size_t i = 0; i < names.size() && i < graphs.size(); ++i) {
    const std::string& name = names[i].first;
    if (!graph_entry(before, name)) continue;  // a graph new to this run
    const std::string why = graph_differs(before, manifest, name, graphs[i]);
    if (why.empty()) {
      graph_index[name] = i;
      plan.graphs.push_back(name);
    } else {
      plan.not_taken.push_back(name + " (" + why + ")");
    }
  }
  for (const auto& [key, r] : latest_records(read_results(dir + "/results.jsonl", false))) {
    const auto& [graph, episode] = key;
    if (r.status != "ok" || !graph_index.count(graph) || episode >= std::uint64_t(plan.episodes) ||
        episode >= seeds.size() || !owns(episode) || r.seed != seeds[std::size_t(episode)])
      continue;
    plan.records.push_back(r);
    const fs::path from = trajectory_path(dir, graph, episode, r.category);
    std::error_code ec;
    if (fs::is_regular_file(from, ec)) plan.trajectories.emplace_back(from, trajectory_path(out, graph, episode, r.category));
  }
  return plan;
}

}  // namespace fn::eval
