#include "feudalnav/eval/manifest.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace fn::eval {
namespace {

/// FNV-1a of a file's bytes: an edited graph or retrained model must not resume into old results.
std::string file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::uint64_t h = 1469598103934665603ull;
  std::vector<char> block(1 << 16);
  while (in) {
    in.read(block.data(), std::streamsize(block.size()));
    for (std::streamsize i = 0; i < in.gcount(); ++i) h = (h ^ std::uint8_t(block[std::size_t(i)])) * 1099511628211ull;
  }
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string value_text(const ParamValue& v) {
  if (!v.is_list) return v.scalar;
  std::string s = "[";
  for (std::size_t i = 0; i < v.list.size(); ++i) s += (i ? ", " : "") + v.list[i];
  return s + "]";
}

}  // namespace

std::vector<std::pair<std::string, std::string>> BenchManifest::graphs() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& g : identity.at("graphs")) out.emplace_back(g.at("name"), g.at("file"));
  return out;
}

const std::string& this_build() {
  static const std::string hash = [] {
    try {
      return file_hash("/proc/self/exe");
    } catch (const std::exception&) {
      return std::string("unknown");
    }
  }();
  return hash;
}

std::vector<std::string> named_files(const GraphSpec& graph) {
  std::vector<std::string> out;
  for (const ActorSpec& a : graph.actors)
    for (const auto& [name, value] : a.params) {
      const std::vector<std::string> values = value.is_list ? value.list : std::vector<std::string>{value.scalar};
      for (const std::string& v : values) {
        std::error_code ec;
        if (!v.empty() && std::filesystem::is_regular_file(v, ec) &&
            std::find(out.begin(), out.end(), v) == out.end())
          out.push_back(v);
      }
    }
  return out;
}

BenchManifest make_manifest(const BenchConfig& config, const std::vector<GraphSpec>& graphs, const Shard& shard,
                            const std::string& episodes_digest) {
  BenchManifest m;
  m.shard = shard;
  auto& id = m.identity;
  id["name"] = config.name;
  id["episodes"] = config.episodes_dir;
  id["episodes_digest"] = episodes_digest;
  id["per_category"] = config.per_category;
  id["seed"] = config.seed;
  id["bootstrap"] = {{"resamples", config.bootstrap_resamples}, {"seed", config.bootstrap_seed}};
  id["graphs"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < config.graphs.size(); ++i) {
    const auto& g = config.graphs[i];
    nlohmann::ordered_json set = nlohmann::ordered_json::object();
    for (const auto& [k, v] : g.set) set[k] = value_text(v);
    // A graph that extends others is all of its files: an edit of its base is an edit of it.
    std::string hash = file_hash(g.file);
    if (i < graphs.size())
      for (std::size_t s = 1; s < graphs[i].sources.size(); ++s) hash += "+" + file_hash(graphs[i].sources[s]);
    id["graphs"].push_back({{"name", g.name}, {"file", g.file}, {"hash", hash}, {"set", set}});
  }
  // Every file a graph's parameters name (model weights above all), by content.
  std::map<std::string, std::string> files;
  for (const GraphSpec& g : graphs)
    for (const std::string& v : named_files(g))
      if (!files.count(v)) files[v] = file_hash(v);  // once per file
  id["files"] = nlohmann::ordered_json::object();
  for (const auto& [path, hash] : files) id["files"][path] = hash;
  m.compare = config.compare;
  m.seed_groups = config.seed_groups;
  for (std::size_t i = 0; i < graphs.size() && i < config.graphs.size(); ++i)
    if (!ground_truth_readers(graphs[i]).empty()) m.ground_truth_graphs.push_back(config.graphs[i].name);
  return m;
}

bool read_manifest(const std::string& dir, BenchManifest& out) {
  const std::string path = dir + "/bench.json";
  std::ifstream in(path);
  if (!in) return false;
  try {
    const auto j = nlohmann::ordered_json::parse(in);
    out.identity = j.at("identity");
    out.shard.index = j.at("shard").at("index");
    out.shard.count = j.at("shard").at("count");
    out.shard.source = path;
    out.compare.clear();
    out.ground_truth_graphs.clear();
    out.has_report = j.contains("report");
    if (out.has_report && j["report"].contains("compare"))
      for (const auto& pair : j["report"]["compare"]) out.compare.emplace_back(pair.at(0), pair.at(1));
    out.seed_groups.clear();
    if (out.has_report && j["report"].contains("seed_groups"))
      for (const auto& g : j["report"]["seed_groups"])
        out.seed_groups.push_back(SeedGroup{g.at("name"), g.at("graphs").get<std::vector<std::string>>()});
    if (out.has_report && j["report"].contains("ground_truth"))
      for (const auto& g : j["report"]["ground_truth"]) out.ground_truth_graphs.push_back(g);
    out.builds.clear();
    if (j.contains("builds"))
      for (const auto& b : j.at("builds")) out.builds.push_back(b.get<std::string>());
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not a bench manifest (" + e.what() + ")");
  }
  return true;
}

void write_manifest(const std::string& dir, const BenchManifest& m) {
  nlohmann::ordered_json j;
  j["identity"] = m.identity;
  j["shard"] = {{"index", m.shard.index}, {"count", m.shard.count}};
  j["report"]["compare"] = nlohmann::ordered_json::array();
  for (const auto& [a, b] : m.compare) j["report"]["compare"].push_back({a, b});
  if (!m.seed_groups.empty()) {  // absent when there are none, as bench.json was before seed groups
    j["report"]["seed_groups"] = nlohmann::ordered_json::array();
    for (const auto& g : m.seed_groups) j["report"]["seed_groups"].push_back({{"name", g.name}, {"graphs", g.graphs}});
  }
  j["report"]["ground_truth"] = m.ground_truth_graphs;
  if (!m.builds.empty()) j["builds"] = m.builds;
  const std::string path = dir + "/bench.json", tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out << j.dump(2) << "\n";
  }
  std::filesystem::rename(tmp, path);  // never a half-written manifest
}

std::string identity_additions(const BenchManifest& before, const BenchManifest& after) {
  std::string out;
  for (const auto& [k, v] : after.identity.items())
    if (!before.identity.contains(k)) out += (out.empty() ? "" : ", ") + k;
  return out;
}

std::string identity_difference(const BenchManifest& a, const BenchManifest& b) {
  std::string out;
  for (const auto& [k, v] : a.identity.items())
    if (!b.identity.contains(k) || b.identity.at(k) != v) out += (out.empty() ? "" : ", ") + k;
  for (const auto& [k, v] : b.identity.items())
    if (!a.identity.contains(k)) out += (out.empty() ? "" : ", ") + k;
  return out;
}

}  // namespace fn::eval
