#include "feudalnav/eval/finished.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "feudalnav/framework/usage_error.hpp"
#include "feudalnav/sim/agent.hpp"

namespace fn::eval {
namespace {

/// Adds `m`'s graphs to `into`: benchmarks may differ in their graphs (and so their names and
/// model files) only; each must have run the same episodes with the same seeds, and a graph
/// name must mean the same graph in both.
void join(BenchManifest& into, const BenchManifest& m, const std::string& dir, const std::string& first_dir) {
  std::string diff;
  for (const auto& [k, v] : into.identity.items())
    if (k != "name" && k != "graphs" && k != "files" && (!m.identity.contains(k) || m.identity.at(k) != v))
      diff += (diff.empty() ? "" : ", ") + k;
  if (!diff.empty())
    throw std::runtime_error(dir + " is another benchmark than " + first_dir + " (differs in: " + diff +
                             "); only benchmarks of the same episodes and seed can be read together");
  if (&into == &m || into.identity.at("graphs") == m.identity.at("graphs")) return;
  for (const auto& g : m.identity.at("graphs")) {
    bool known = false;
    for (const auto& h : into.identity.at("graphs"))
      if (h.at("name") == g.at("name")) {
        if (h != g)
          throw std::runtime_error(dir + ": graph '" + g.at("name").get<std::string>() + "' is another graph than in " + first_dir +
                                   " (file, contents or settings differ)");
        known = true;
      }
    if (!known) into.identity["graphs"].push_back(g);
  }
  for (const auto& [path, hash] : m.identity.at("files").items()) into.identity["files"][path] = hash;
  if (into.name() != m.name() && into.name().find(" + " + m.name()) == std::string::npos)
    into.identity["name"] = into.name() + " + " + m.name();
  for (const auto& pair : m.compare)
    if (std::find(into.compare.begin(), into.compare.end(), pair) == into.compare.end()) into.compare.push_back(pair);
  for (const auto& g : m.seed_groups) {
    const auto same = std::find_if(into.seed_groups.begin(), into.seed_groups.end(), [&](const SeedGroup& h) { return h.name == g.name; });
    if (same == into.seed_groups.end()) into.seed_groups.push_back(g);
    else if (same->graphs != g.graphs)
      throw std::runtime_error(dir + ": seed group '" + g.name + "' has other graphs than in " + first_dir);
  }
}

}  // namespace

Finished read_finished(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw UsageError("give the bench output directories to read");
  Finished f;
  std::map<std::string, std::string> shard_dirs;  // "benchmark [shard i]" -> its directory
  std::vector<BenchRecord> all;
  for (const auto& dir : dirs) {
    BenchManifest m;
    if (!read_manifest(dir, m)) throw UsageError(dir + " is not a bench output directory (it has no bench.json)");
    if (f.directories == 0) f.manifest = m;
    join(f.manifest, m, dir, dirs[0]);
    const std::string key = m.name() + (m.shard.count > 1 ? " shard " + std::to_string(m.shard.index) : std::string());
    if (shard_dirs.count(key)) throw std::runtime_error(dir + " and " + shard_dirs[key] + " hold the same " + key);
    shard_dirs[key] = dir;
    const int total = 6 * m.per_category(), count = std::max(1, m.shard.count), first = m.shard.count > 1 ? m.shard.index : 0;
    f.expected += int(m.graphs().size()) * ((total - first + count - 1) / count);
    for (auto& [key, record] : latest_records(read_results(dir + "/results.jsonl", false))) all.push_back(record);
    ++f.directories;
  }
  f.records = std::move(all);
  return f;
}

double forward_share(const std::vector<BenchRecord>& records) {
  const double step = sim::AgentConfig{}.forward_step;
  double walked = 0, actions = 0;
  for (const auto& r : records) {
    if (r.status != "ok") continue;
    const auto p = r.numbers.find("path_length"), a = r.numbers.find("actions");
    if (p == r.numbers.end() || a == r.numbers.end()) continue;
    walked += p->second, actions += a->second;
  }
  return actions > 0 ? 100.0 * walked / step / actions : 0.0;
}

}  // namespace fn::eval
