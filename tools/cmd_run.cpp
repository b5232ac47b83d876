// `feudalnav run GRAPH`: run episodes of a graph, in one process or as one
// deploy group of a multi-process run; results stream to a JSON-lines file.
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <fstream>
#include <iostream>
#include <sstream>

#include "args.hpp"
#include "command.hpp"
#include "graph_override.hpp"
#include "feudalnav/framework/executor.hpp"
#include "feudalnav/framework/free_runner.hpp"

namespace fn::tools {
namespace {

std::vector<EpisodeInfo> episodes_from(const Args& args) {
  const std::uint64_t seed = std::uint64_t(args.get_int("seed"));
  if (!args.has("episodes-file")) return make_episodes(args.get_int("episodes"), seed);
  std::ifstream in(args.get("episodes-file"));
  if (!in) throw std::runtime_error("cannot open episodes file " + args.get("episodes-file"));
  std::vector<std::string> specs;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') specs.push_back(line);
  std::vector<EpisodeInfo> eps = make_episodes(int(specs.size()), seed);
  for (std::size_t i = 0; i < specs.size(); ++i) eps[i].spec = specs[i];
  return eps;
}

/// Means of every number the actors reported, per "category" text when the
/// episodes have one (the judge's), and over all episodes.
void print_summary(const std::vector<EpisodeResult>& results) {
  std::map<std::string, std::map<std::string, std::pair<double, int>>> by_group;  // group -> key -> (sum, n)
  for (const auto& r : results) {
    if (r.status != "ok") continue;
    auto c = r.texts.find("category");
    for (const auto& group : {std::string("all"), c == r.texts.end() ? std::string() : c->second}) {
      if (group.empty()) continue;
      for (const auto& [k, v] : r.numbers) {
        auto& cell = by_group[group][k];
        cell.first += v;
        ++cell.second;
      }
    }
  }
  if (by_group.empty()) return;
  std::set<std::string> keys;
  for (const auto& [g, m] : by_group)
    for (const auto& [k, v] : m) keys.insert(k);
  std::cout << "\n| episodes |";
  for (const auto& k : keys) std::cout << " " << k << " |";
  std::cout << "\n|---|";
  for (std::size_t i = 0; i < keys.size(); ++i) std::cout << "---|";
  std::cout << "\n";
  for (const auto& [g, m] : by_group) {
    int n = 0;
    for (const auto& [k, v] : m) n = std::max(n, v.second);
    std::cout << "| " << g << " (" << n << ") |";
    for (const auto& k : keys) {
      auto it = m.find(k);
      char buf[32];
      if (it == m.end()) std::snprintf(buf, sizeof buf, " ");
      else std::snprintf(buf, sizeof buf, "%.3f", it->second.first / it->second.second);
      std::cout << " " << buf << " |";
    }
    std::cout << "\n";
  }
}

int run_run(const std::vector<std::string>& argv) {
  return guarded("run", [&] {
    Args args("feudalnav run GRAPH [options]",
              "Runs episodes of a graph. Lockstep graphs run K pipelines over N threads; each\n"
              "episode's result is written as one JSON line as soon as it completes. With --group,\n"
              "runs only that deploy group: start one process per group with the same --run-id.\n"
              "Free-running graphs run one episode for --duration seconds.");
    args.positional("GRAPH", "graph YAML file")
        .option("episodes", "number of episodes", "4")
        .option("episodes-file", "one episode spec per line (overrides --episodes)")
        .option("seed", "run seed: fixes every episode's seed", "1")
        .option("threads", "worker threads (0 = cores)", "0")
        .option("pipelines", "graph instances (0 = threads)", "0")
        .option("group", "deploy group to run in this process")
        .option("run-id", "shared by the processes of one run (default: graph name)")
        .option("out", "results file (JSON lines)", "results.jsonl")
        .option("record", "record every channel of the run to this file")
        .option("replay", "replay this recording in place of the --replace actors")
        .option("replace", "comma-separated actors to stand in for with --replay")
        .option("peer-timeout", "seconds to wait for peer processes", "30")
        .option("duration", "free-running: seconds to run", "5")
        .option("domain", "DDS domain id", "0")
        .repeated("set", "override a parameter: ACTOR.PARAM=VALUE (lists as [a, b])")
        .flag("digest", "add per-channel digests of all messages (bit-identity checks)")
        .flag("tap", "publish every channel for `feudalnav tap` (written only while a tap listens)")
        .flag("quiet", "no per-episode progress lines");
    if (!args.parse(argv)) return 0;
    GraphSpec g;
    try {
      g = load_graph_file(args.get("GRAPH"));
      for (const auto& s : args.get_all("set")) apply_override(g, s);
      validate_graph(g);
    } catch (const GraphError& e) {
      std::cerr << e.what() << "\n";
      return 1;
    }
    if (g.mode == "free_running") {
      Resources res;
      const auto r = run_free(g, res, EpisodeInfo{0, std::uint64_t(args.get_int("seed")), "", 0},
                              std::chrono::milliseconds(int(args.get_double("duration") * 1000)));
      std::cout << "free-running " << r.wall_seconds << " s, ended: " << r.end_reason << "\n";
      for (const auto& [a, n] : r.firings) std::cout << "  " << a << ": " << n << " firings (" << n / r.wall_seconds << " Hz)\n";
      for (const auto& [c, n] : r.dropped) std::cout << "  " << c << ": " << r.received.at(c) << " received, " << n << " dropped\n";
      if (r.status != "ok") std::cerr << "failed: " << r.error << "\n";
      return r.status == "ok" ? 0 : 1;
    }
    ExecutorOptions o;
    o.threads = args.get_int("threads");
    o.pipelines = args.get_int("pipelines");
    o.group = args.get("group");
    o.run_id = args.get("run-id");
    o.digest = args.flag_set("digest");
    o.taps = args.flag_set("tap");
    o.record_path = args.get("record");
    o.replay_path = args.get("replay");
    if (args.has("replace")) {
      std::stringstream names(args.get("replace"));
      for (std::string a; std::getline(names, a, ',');)
        if (!a.empty()) o.replay_actors.push_back(a);
    }
    if (o.replay_actors.empty() != o.replay_path.empty()) throw UsageError("--replay and --replace go together");
    o.dds_domain = args.get_int("domain");
    o.peer_timeout = std::chrono::milliseconds(int(args.get_double("peer-timeout") * 1000));
    const std::vector<EpisodeInfo> episodes = episodes_from(args);
    Executor ex(g, o);
    std::ofstream out(args.get("out"), std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write results file " + args.get("out"));
    std::size_t done = 0, failed = 0;
    const bool quiet = args.flag_set("quiet");
    std::cerr << "running " << episodes.size() << " episodes of " << g.name << " on " << ex.pipelines()
              << " pipelines, " << ex.threads() << " threads" << (o.group.empty() ? "" : ", group " + o.group) << "\n";
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<EpisodeResult> all;
    ex.run(episodes, [&](const EpisodeResult& r) {
      all.push_back(r);
      out << r.to_json() << "\n";
      out.flush();  // finished results are never lost
      ++done;
      if (r.status != "ok") ++failed;
      if (!quiet)
        std::cerr << "[" << done << "/" << episodes.size() << "] episode " << r.episode.id << " " << r.status << " after "
                  << r.ticks << " ticks (" << r.end_reason << ")" << (r.error.empty() ? "" : ": " + r.error) << "\n";
    });
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    print_summary(all);
    std::cerr << done << " episodes (" << failed << " failed) in " << secs << " s; results in " << args.get("out") << "\n";
    if (!ex.aborted().empty()) {
      std::cerr << "run aborted: " << ex.aborted() << std::endl;
      out.close();
      // Results are on disk; skip DDS's graceful teardown, which lingers for
      // acknowledgements that a dead peer will never send.
      std::_Exit(1);
    }
    return 0;
  });
}

}  // namespace
FEUDALNAV_COMMAND("run", "run episodes of a graph (one process, or one deploy group)", run_run);
}  // namespace fn::tools
