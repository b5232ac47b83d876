#include "feudalnav/eval/config.hpp"

#include "feudalnav/framework/graph.hpp"  // printable()
#include "feudalnav/framework/usage_error.hpp"
#include "feudalnav/framework/yaml_reader.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

namespace fn::eval {
namespace {

/// Every problem of one file, each at its place (the framework's YAML reading), and the
/// typed scalars a bench config holds.
struct Checker : YamlReader {
  using YamlReader::YamlReader;
  /// Unknown and repeated keys of a map are errors (a typo must not be silently ignored).
  void keys(const YAML::Node& map, const std::string& what, const std::set<std::string>& known) { check_keys(map, known, what); }
  bool scalar(const YAML::Node& n, const std::string& key, std::string& out) {
    if (!n.IsScalar()) {
      error(n, "'" + key + "' must be a string");
      return false;
    }
    out = n.as<std::string>();
    return true;
  }
  template <typename T>
  void number(const YAML::Node& n, const std::string& key, T& out, long long min, long long max) {
    long long v = 0;
    try {
      if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "");
      v = n.as<long long>();
    } catch (const YAML::Exception&) {
      error(n, "'" + key + "' must be an integer");
      return;
    }
    if (v < min || v > max) {
      error(n, "'" + key + "' is " + std::to_string(v) + ", outside [" + std::to_string(min) + ", " + std::to_string(max) + "]");
      return;
    }
    out = T(v);
  }
  void real(const YAML::Node& n, const std::string& key, double& out, double min, double max) {
    try {
      if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "");
      out = n.as<double>();
    } catch (const YAML::Exception&) {
      error(n, "'" + key + "' must be a number");
      return;
    }
    if (!(out >= min && out <= max)) error(n, "'" + key + "' is outside [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  }
};

std::string substitute(std::string text, const std::string& key, const std::string& value) {
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size()))
    text.replace(at, key.size(), value);
  return text;
}

/// The graph's own `name:`, read without validating the graph (bench loads it later).
std::string graph_name(const std::string& file) {
  try {
    const YAML::Node g = YAML::LoadFile(file);
    if (g.IsMap() && g["name"] && g["name"].IsScalar()) return g["name"].as<std::string>();
  } catch (const YAML::Exception&) {
  }
  return std::filesystem::path(file).stem().string();
}

void load_graph_entry(Checker& c, const YAML::Node& n, BenchConfig& cfg) {
  BenchGraph g;
  g.where = c.at(n);
  if (n.IsScalar()) {
    g.file = n.as<std::string>();
  } else if (n.IsMap()) {
    c.keys(n, "a graph entry", {"file", "name", "set"});
    if (!n["file"]) {
      c.error(n, "graph entry has no 'file'", "give the graph's YAML file: {file: graphs/x.yaml}");
      return;
    }
    c.scalar(n["file"], "file", g.file);
    if (n["name"]) c.scalar(n["name"], "name", g.name);
    if (const YAML::Node set = n["set"]) {
      if (!set.IsMap()) {
        c.error(set, "'set' must be a map of ACTOR.PARAM: VALUE");
      } else {
        c.check_unique_keys(set, "'set'");
        for (const auto& kv : set) {
          if (!kv.first.IsScalar()) continue;  // refused just above
          const std::string key = kv.first.as<std::string>();
          const auto dot = key.find('.');
          if (dot == std::string::npos || dot == 0 || dot + 1 == key.size())
            c.error(kv.first, "'set' key '" + key + "' is not ACTOR.PARAM", "e.g. sim.width: 320");
          else g.set.emplace_back(key, c.param_value(kv.second, "'" + key + "'"));
        }
      }
    }
  } else {
    c.error(n, "a graph entry must be a file name or a map with 'file'");
    return;
  }
  if (g.file.empty()) {
    c.error(n, "graph entry names an empty file", "give the graph's YAML file: graphs/feudalnav.yaml");
    return;
  }
  g.file = resolve_beside(g.file, c.file());
  std::error_code ec;
  if (!std::filesystem::is_regular_file(g.file, ec)) {
    c.error(n, "graph file '" + g.file + "' does not exist",
            "a path is taken beside this config when it exists there, else from the directory bench runs in");
    return;
  }
  if (g.name.empty()) g.name = graph_name(g.file);
  for (const auto& other : cfg.graphs)
    if (other.name == g.name)
      c.error(n, "two graphs are named '" + g.name + "'", "give one a distinct name: {file: ..., name: ...}");
  if (g.name.find_first_of("/\\\n\t\"") != std::string::npos)
    c.error(n, "graph name '" + printable(g.name) + "' may not hold '/', quotes or control characters");
  else if (g.name.size() > 64)  // it names the graph's output files
    c.error(n, "graph name '" + printable(g.name, 40) + "' is " + std::to_string(g.name.size()) +
                   " characters long, more than 64", "give it a shorter name: {file: ..., name: ...}");
  cfg.graphs.push_back(std::move(g));
}

}  // namespace

BenchConfig load_bench_config(const std::string& path, int per_category) {
  Checker c(path);
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw GraphError({{{path, 0, 0}, "cannot read benchmark config", "check the path"}});
  } catch (const YAML::ParserException& e) {
    throw GraphError({{{path, e.mark.line + 1, e.mark.column + 1}, "YAML syntax: " + e.msg}});
  }
  if (!root.IsMap()) throw GraphError({{{path, 1, 1}, "a benchmark config is a YAML map", "see docs/BENCH.md"}});
  BenchConfig cfg;
  cfg.file = path;
  cfg.name = std::filesystem::path(path).stem().string();
  c.keys(root, "the benchmark config",
         {"name", "episodes", "seed", "threads", "pipelines", "out", "graphs", "maps", "intervals", "seed_groups", "compare"});
  if (root["name"]) c.scalar(root["name"], "name", cfg.name);
  if (const YAML::Node e = root["episodes"]) {
    if (e.IsScalar()) {
      cfg.episodes_dir = e.as<std::string>();
    } else if (e.IsMap()) {
      c.keys(e, "'episodes'", {"dir", "make", "per_category"});
      if (e["dir"]) c.scalar(e["dir"], "episodes.dir", cfg.episodes_dir);
      else c.error(e, "'episodes' has no 'dir'", "the directory `feudalnav gen-episodes --out` wrote");
      if (e["make"]) c.scalar(e["make"], "episodes.make", cfg.episodes_make);
      if (e["per_category"]) c.number(e["per_category"], "episodes.per_category", cfg.per_category, 1, 1000000);
    } else {
      c.error(e, "'episodes' must be a directory or a map {dir, make, per_category}");
    }
  } else {
    c.error(root, "no 'episodes'", "add episodes: {dir: data/episodes/test-14, per_category: 14}");
  }
  if (root["seed"]) c.number(root["seed"], "seed", cfg.seed, 0, (1ll << 62));
  if (root["threads"]) c.number(root["threads"], "threads", cfg.threads, 0, 1024);
  if (root["pipelines"]) c.number(root["pipelines"], "pipelines", cfg.pipelines, 0, 1024);
  if (root["out"]) c.scalar(root["out"], "out", cfg.out);
  else cfg.out = "results/" + cfg.name;
  if (const YAML::Node gs = root["graphs"]) {
    if (!gs.IsSequence() || gs.size() == 0) c.error(gs, "'graphs' must be a non-empty list");
    else for (const auto& g : gs) load_graph_entry(c, g, cfg);
  } else {
    c.error(root, "no 'graphs'", "add graphs: [graphs/baselines/oracle.yaml]");
  }
  if (const YAML::Node m = root["maps"]) {
    if (!m.IsMap()) {
      c.error(m, "'maps' must be a map {episodes, videos, pixels_per_meter, video_width, video_height}");
    } else {
      c.keys(m, "'maps'", {"episodes", "videos", "pixels_per_meter", "video_width", "video_height"});
      if (m["episodes"]) c.number(m["episodes"], "maps.episodes", cfg.map_episodes, 0, 1000000);
      if (m["videos"]) c.number(m["videos"], "maps.videos", cfg.video_episodes, 0, 1000000);
      if (m["pixels_per_meter"]) c.real(m["pixels_per_meter"], "maps.pixels_per_meter", cfg.pixels_per_meter, 1, 1000);
      if (m["video_width"]) c.number(m["video_width"], "maps.video_width", cfg.video_width, 16, 4096);
      if (m["video_height"]) c.number(m["video_height"], "maps.video_height", cfg.video_height, 16, 4096);
    }
  }
  if (const YAML::Node iv = root["intervals"]) {
    if (!iv.IsMap()) {
      c.error(iv, "'intervals' must be a map {bootstrap, seed}");
    } else {
      c.keys(iv, "'intervals'", {"bootstrap", "seed"});
      if (iv["bootstrap"]) c.number(iv["bootstrap"], "intervals.bootstrap", cfg.bootstrap_resamples, 100, 1000000);
      if (iv["seed"]) c.number(iv["seed"], "intervals.seed", cfg.bootstrap_seed, 0, (1ll << 62));
    }
  }
  if (const YAML::Node sg = root["seed_groups"]) {
    if (!sg.IsMap()) {
      c.error(sg, "'seed_groups' must be a map of group name to a list of graph names",
              "seed_groups: {feudalnav_seeds: [feudalnav_seed1, feudalnav_seed2]}");
    } else {
      for (const auto& entry : sg) {
        SeedGroup group;
        if (!entry.first.IsScalar() || entry.first.Scalar().empty() || entry.first.Scalar().size() > 64) {
          c.error(entry.first, "a seed group's name must be a word of 1 to 64 characters");
          continue;
        }
        group.name = entry.first.Scalar();
        if (std::any_of(cfg.seed_groups.begin(), cfg.seed_groups.end(), [&](const SeedGroup& g) { return g.name == group.name; }))
          c.error(entry.first, "seed group '" + printable(group.name) + "' is given twice");
        const YAML::Node list = entry.second;
        bool ok = list.IsSequence() && list.size() >= 2;
        for (const auto& g : list) ok = ok && g.IsScalar();
        if (!ok) {
          c.error(list, "seed group '" + printable(group.name) + "' must list at least two graph names",
                  "e.g. [feudalnav_seed1, feudalnav_seed2]");
          continue;
        }
        for (const auto& g : cfg.graphs)
          if (g.name == group.name) c.error(entry.first, "seed group '" + printable(group.name) + "' has a graph's name", "name the group otherwise");
        for (const auto& node : list) {
          const std::string name = node.Scalar();
          bool known = false;
          for (const auto& g : cfg.graphs) known |= g.name == name;
          if (!known) c.error(node, "seed group '" + printable(group.name) + "' names graph '" + printable(name) + "', which 'graphs' does not have");
          else if (std::find(group.graphs.begin(), group.graphs.end(), name) != group.graphs.end())
            c.error(node, "seed group '" + printable(group.name) + "' names graph '" + printable(name) + "' twice");
          else group.graphs.push_back(name);
        }
        cfg.seed_groups.push_back(group);
      }
    }
  }
  if (const YAML::Node cmp = root["compare"]) {
    if (!cmp.IsSequence()) {
      c.error(cmp, "'compare' must be a list of [A, B] graph-name pairs", "compare: [[feudalnav, feudal_depth_twin]]");
    } else {
      for (const auto& pair : cmp) {
        if (!pair.IsSequence() || pair.size() != 2 || !pair[0].IsScalar() || !pair[1].IsScalar()) {
          c.error(pair, "a 'compare' entry must be a pair of graph names [A, B]", "e.g. [feudalnav, feudal_depth_twin]");
          continue;
        }
        const std::string a = pair[0].as<std::string>(), b = pair[1].as<std::string>();
        bool known_a = false, known_b = false;
        for (const auto& g : cfg.graphs) known_a |= g.name == a, known_b |= g.name == b;
        for (const auto& g : cfg.seed_groups) known_a |= g.name == a, known_b |= g.name == b;
        if (!known_a || !known_b)
          c.error(pair, "'compare' names '" + printable(known_a ? b : a) + "', which is neither in 'graphs' nor in 'seed_groups'",
                  "use the graphs' names (a graph's name is its file's stem unless given)");
        else if (a == b) c.error(pair, "'compare' pairs graph '" + printable(a) + "' with itself");
        else cfg.compare.emplace_back(a, b);
      }
    }
  }
  if (!c.diagnostics().empty()) throw GraphError(c.diagnostics());
  if (per_category > 0) cfg.per_category = per_category;
  const std::string n = std::to_string(cfg.per_category);
  cfg.episodes_dir = resolve_beside(substitute(cfg.episodes_dir, "{n}", n), path);
  cfg.episodes_make = substitute(substitute(cfg.episodes_make, "{n}", n), "{dir}", cfg.episodes_dir);
  cfg.out = substitute(cfg.out, "{n}", n);
  return cfg;
}

std::vector<std::pair<std::string, std::string>> parse_compare(const std::vector<std::string>& values,
                                                               const std::vector<BenchGraph>& graphs,
                                                               const std::vector<SeedGroup>& groups) {
  std::vector<std::pair<std::string, std::string>> out;
  std::string names;
  for (const auto& g : graphs) names += (names.empty() ? "" : ", ") + g.name;
  for (const auto& g : groups) names += (names.empty() ? "" : ", ") + g.name + " (seed group)";
  for (const auto& v : values) {
    const auto comma = v.find(',');
    if (comma == std::string::npos || comma == 0 || comma + 1 == v.size() || v.find(',', comma + 1) != std::string::npos)
      throw UsageError("--compare " + printable(v) + ": give two graph names as A,B");
    const std::string a = v.substr(0, comma), b = v.substr(comma + 1);
    for (const auto& name : {a, b}) {
      bool known = false;
      for (const auto& g : graphs) known |= g.name == name;
      for (const auto& g : groups) known |= g.name == name;
      if (!known) throw UsageError("--compare " + printable(v) + ": no graph or seed group named '" + printable(name) + "' (there are: " + names + ")");
    }
    if (a == b) throw UsageError("--compare " + printable(v) + ": a graph compared with itself");
    out.emplace_back(a, b);
  }
  return out;
}

std::vector<SeedGroup> parse_seed_groups(const std::vector<std::string>& values, const std::vector<BenchGraph>& graphs) {
  std::vector<SeedGroup> out;
  std::string names;
  for (const auto& g : graphs) names += (names.empty() ? "" : ", ") + g.name;
  for (const auto& v : values) {
    const std::string what = "--seed-group " + printable(v);
    const auto eq = v.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError(what + ": give NAME=GRAPH,GRAPH[,...]");
    SeedGroup g;
    g.name = v.substr(0, eq);
    std::string rest = v.substr(eq + 1);
    for (std::size_t start = 0; start <= rest.size();) {
      const std::size_t comma = std::min(rest.find(',', start), rest.size());
      const std::string name = rest.substr(start, comma - start);
      bool known = false;
      for (const auto& b : graphs) known |= b.name == name;
      if (!known) throw UsageError(what + ": no graph named '" + printable(name) + "' (the graphs: " + names + ")");
      if (std::find(g.graphs.begin(), g.graphs.end(), name) != g.graphs.end()) throw UsageError(what + ": graph '" + printable(name) + "' twice");
      g.graphs.push_back(name);
      start = comma + 1;
    }
    if (g.graphs.size() < 2) throw UsageError(what + ": a seed group needs at least two graphs");
    for (const auto& b : graphs)
      if (b.name == g.name) throw UsageError(what + ": '" + printable(g.name) + "' is a graph's name; name the group otherwise");
    for (const auto& o : out)
      if (o.name == g.name) throw UsageError(what + ": seed group '" + printable(g.name) + "' given twice");
    out.push_back(g);
  }
  return out;
}

}  // namespace fn::eval
