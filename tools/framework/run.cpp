// `feudalnav run GRAPH`: run episodes of a graph, in one process or as one
// deploy group of a multi-process run; results stream to a JSON-lines file.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "cli/graph_override.hpp"
#include "monitor/live_endpoint.hpp"
#ifdef FEUDALNAV_WITH_SIM
#include "monitor/page.hpp"
#include "monitor/views.hpp"
#endif
#include "feudalnav/framework/executor.hpp"
#include "feudalnav/framework/free_runner.hpp"

namespace fn::tools {
namespace {

/// The command's options. What the executor takes is bound straight into
/// `exec`; the rest is the command's own.
struct RunOptions {
  ExecutorOptions exec;
  std::string graph, episodes_file, out = "results.jsonl", replace;
  int episodes = 4;
  std::uint64_t seed = 1;
  double peer_timeout = 30, duration = 5;
  std::vector<std::string> sets;
  bool quiet = false;
  std::string foxglove, monitor;  ///< [HOST:]PORT to serve a live view on
};

/// Deployed runs move frames of megabytes over UDP: with the kernel's default
/// cap on socket receive buffers (about 200 KB on Debian) every frame loses
/// fragments and waits for their repair, many times slower (docs/FRAMEWORK.md).
void warn_small_socket_buffers() {
  std::ifstream in("/proc/sys/net/core/rmem_max");
  long bytes = 0;
  if (!(in >> bytes) || bytes >= 4 * 1024 * 1024 || std::getenv("CYCLONEDDS_URI")) return;
  std::cerr << "note: net.core.rmem_max is " << bytes / 1024
            << " KB: DDS channels carrying images will be slow; raise it on each host with "
               "`sysctl -w net.core.rmem_max=8388608` (docs/FRAMEWORK.md, \"Socket buffers\")\n";
}

std::vector<EpisodeInfo> episodes_from(const RunOptions& o) {
  if (o.episodes_file.empty()) return make_episodes(o.episodes, o.seed);
  // A directory opens as a stream that reads nothing; a pipe (<(...)) is a fine file.
  if (std::filesystem::is_directory(o.episodes_file))
    throw std::runtime_error("episodes file " + o.episodes_file + " is a directory");
  std::ifstream in(o.episodes_file);
  if (!in) throw std::runtime_error("cannot open episodes file " + o.episodes_file);
  std::vector<std::string> specs;
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();  // CRLF files too
    if (!line.empty() && line[0] != '#') specs.push_back(line);
  }
  if (specs.empty()) throw std::runtime_error("episodes file " + o.episodes_file + " names no episodes (one spec a line)");
  std::vector<EpisodeInfo> eps = make_episodes(int(specs.size()), o.seed);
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
  RunOptions o;
  auto app = cli::make_app("run",
                           "Runs episodes of a graph. Lockstep graphs run K pipelines over N threads; each\n"
                           "episode's result is written as one JSON line as soon as it completes. With --group,\n"
                           "runs only that deploy group: start one process per group with the same --run-id.\n"
                           "Free-running graphs run one episode for --duration seconds.\n"
                           "Exit status: 0 when every episode ran (whatever the agent scored), 1 when any episode\n"
                           "failed with an error or the run aborted, 2 for a usage error.");
  app->add_option("GRAPH", o.graph, "graph YAML file")->required();
  cli::episodes(*app, o.episodes);
  app->add_option("--episodes-file", o.episodes_file, "one episode spec per line (overrides --episodes)");
  cli::seed(*app, o.seed);
  cli::threads(*app, o.exec.threads);
  cli::pipelines(*app, o.exec.pipelines);
  app->add_option("--group", o.exec.group, "deploy group to run in this process");
  app->add_option("--run-id", o.exec.run_id, "shared by the processes of one run (default: graph name)");
  app->add_option("--security", o.exec.security_dir,
                  "DDS Security directory (from `feudalnav security init`) for a deployed run; overrides the "
                  "graph's `security:` key");
  cli::out(*app, o.out, "results file (JSON lines)");
  app->add_option("--record", o.exec.record_path, "record every channel of the run to this MCAP file (read by Foxglove, the mcap CLI, ROS 2 tools, --replay)");
  app->add_option("--replay", o.exec.replay_path, "replay this recording (MCAP, or the FNREC1 format of earlier versions) in place of the --replace actors");
  app->add_option("--replace", o.replace, "comma-separated actors to stand in for with --replay");
  cli::number(*app, "--peer-timeout", o.peer_timeout, "seconds to wait for peer processes");
  cli::number(*app, "--duration", o.duration, "free-running: seconds to run");
  cli::domain(*app, o.exec.dds_domain);
  cli::sets(*app, o.sets);
  app->add_flag("--digest", o.exec.digest, "add per-channel digests of all messages (bit-identity checks)");
  app->add_flag("--profile", o.exec.profile, "report each actor's CPU seconds per episode (cpu_seconds.<actor>) and the whole episode's (cpu_seconds.episode)");
  app->add_option("--foxglove", o.foxglove,
                  "serve the run live to Foxglove (WebSocket protocol) on [HOST:]PORT; HOST defaults to localhost")
      ->type_name("[HOST:]PORT");
#ifdef FEUDALNAV_WITH_SIM
  app->add_option("--monitor", o.monitor,
                  "serve the monitor page (observation, waypoint, goal, map, top-down, success) on [HOST:]PORT")
      ->type_name("[HOST:]PORT");
#endif
  app->add_flag("--tap", o.exec.taps, "publish every channel for `feudalnav tap` (written only while a tap listens)");
  cli::quiet(*app, o.quiet);
  return cli::run("run", *app, argv, [&] {
    GraphSpec g;
    try {
      g = load_graph_file(o.graph);
      for (const auto& s : o.sets) apply_override(g, s);
      validate_graph(g);
    } catch (const GraphError& e) {
      std::cerr << e.what() << "\n";
      // A bad --set value is a mistake on the command line, like any bad option.
      for (const auto& d : e.diagnostics())
        if (d.where.on_command_line) return 2;
      return 1;
    }
    if (!o.exec.group.empty()) {
      const std::vector<std::string> groups = g.groups();
      if (std::find(groups.begin(), groups.end(), o.exec.group) == groups.end()) {
        std::string list;
        for (const auto& name : groups) list += (list.empty() ? "" : ", ") + name;
        throw UsageError("--group " + o.exec.group + ": " + o.graph + " has no such deploy group (it has: " + list + ")");
      }
    }
    if (g.mode != "free_running" && app->count("--duration"))
      throw UsageError("--duration is for free-running graphs: " + o.graph +
                       " is lockstep, its episodes end by their own rules or max_ticks (use --episodes, --set)");
    if (g.mode == "free_running") {
      // What run_free takes is the graph, the seed and --duration; every other option would be ignored.
      for (const char* lockstep_only :
           {"--episodes", "--episodes-file", "--out", "--pipelines", "--threads", "--group", "--run-id", "--security",
            "--record", "--replay", "--replace", "--tap", "--digest", "--profile", "--foxglove", "--monitor",
            "--peer-timeout", "--domain"})
        if (const CLI::Option* opt = app->get_option_no_throw(lockstep_only); opt && opt->count())
          throw UsageError(std::string(lockstep_only) + " is for lockstep graphs: " + o.graph +
                           " is free-running, one run of --duration seconds");
      Resources res;
      const auto r = run_free(g, res, EpisodeInfo{0, o.seed, "", 0},
                              std::chrono::milliseconds(int(o.duration * 1000)));
      std::cout << "free-running " << r.wall_seconds << " s, ended: " << r.end_reason << "\n";
      for (const auto& [a, n] : r.firings) std::cout << "  " << a << ": " << n << " firings (" << n / r.wall_seconds << " Hz)\n";
      for (const auto& [c, n] : r.dropped) std::cout << "  " << c << ": " << r.received.at(c) << " received, " << n << " dropped\n";
      if (r.status != "ok") std::cerr << "failed: " << r.error << "\n";
      return r.status == "ok" ? 0 : 1;
    }
    ExecutorOptions& eo = o.exec;
    std::stringstream names(o.replace);
    for (std::string a; std::getline(names, a, ',');)
      if (!a.empty()) eo.replay_actors.push_back(a);
    if (eo.replay_actors.empty() != eo.replay_path.empty()) throw UsageError("--replay and --replace go together");
    eo.run_settings = {{"seed", std::to_string(o.seed)}};
    eo.peer_timeout = std::chrono::milliseconds(int(o.peer_timeout * 1000));
    const std::vector<EpisodeInfo> episodes = episodes_from(o);
    if (!eo.group.empty()) warn_small_socket_buffers();
    // Live views: observers of the run that never change it.
    std::shared_ptr<FoxgloveServer> foxglove;
    const int pipelines = Executor::planned_pipelines(eo);
    if (!o.foxglove.empty()) {
      const WebServerOptions wo = parse_endpoint(o.foxglove, "--foxglove");
      foxglove = std::make_shared<FoxgloveServer>(wo, g.name, graph_channels(g, eo.group), pipelines);
      announce_server("foxglove", wo, foxglove->url());
      eo.observers.push_back(foxglove);
    }
#ifdef FEUDALNAV_WITH_SIM
    std::shared_ptr<LiveViews> views;
    std::unique_ptr<MonitorPage> monitor;
    if (!o.monitor.empty() || foxglove) {
      views = std::make_shared<LiveViews>(g, pipelines, episodes.size(), LiveViews::Keying::kPipeline);
      eo.observers.push_back(views);
      if (foxglove) connect_views_to_foxglove(*views, foxglove, pipelines);
      std::map<std::uint64_t, std::size_t> index;
      for (const EpisodeInfo& e : episodes)
        if (!e.spec.empty()) try {
            index[e.id] = std::size_t(std::stoull(e.spec));
          } catch (const std::exception&) {
            // not an index: the simulator fails that episode, naming the spec
          }
      views->set_episode_index(std::move(index));
      if (!o.monitor.empty()) {
        const WebServerOptions wo = parse_endpoint(o.monitor, "--monitor");
        monitor = std::make_unique<MonitorPage>(wo, *views);
        announce_server("monitor", wo, monitor->url());
      }
    }
#endif
    Executor ex(g, eo);
    std::ofstream out(o.out, std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write results file " + o.out);
    std::size_t done = 0, failed = 0;
    const bool quiet = o.quiet;
    std::cerr << "running " << counted(episodes.size(), "episode") << " of " << g.name << " on "
              << counted(std::size_t(ex.pipelines()), "pipeline") << ", " << counted(std::size_t(ex.threads()), "thread")
              << (eo.group.empty() ? "" : ", group " + eo.group) << "\n";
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
#ifdef FEUDALNAV_WITH_SIM
    if (views) views->stop();  // its last views drawn, before the servers it feeds go
#endif
    print_summary(all);
    for (const auto& [channel, n] : ex.ignored())
      std::cerr << "ignored " << n << " DDS sample(s) on " << channel
                << " (for episodes this process does not run next, or ticks far ahead: another writer on the run's topics?)\n";
    for (const auto& [channel, n] : ex.foreign())
      std::cerr << "ignored " << n << " DDS sample(s) on " << channel
                << " written by a participant that is not the run's process for that channel (an outside writer)\n";
    for (const auto& [topic, blocked] : ex.blocked_writes())
      if (blocked.first >= 1.0)  // a slow reader costs the run this much, said even when it ends well
        std::cerr << "writes on DDS topic " << topic << " waited " << std::fixed << std::setprecision(1) << blocked.first
                  << std::defaultfloat << " s in all for readers that take samples slowly (" << blocked.second
                  << "): a reliable keep-all channel waits for every reader; watch a run with `feudalnav tap` (best "
                     "effort, never slows it), or keep outside participants out with DDS Security\n";
    std::cerr << counted(done, "episode") << " (" << failed << " failed) in " << secs << " s; results in " << o.out << "\n";
    if (foxglove)
      std::cerr << "foxglove: " << foxglove->sent() << " messages sent, " << foxglove->dropped()
                << " dropped (clients too slow)\n";
#ifdef FEUDALNAV_WITH_SIM
    if (monitor && monitor->dropped() > 0)
      std::cerr << "monitor: " << monitor->dropped() << " view messages dropped (a page too slow to take them)\n";
#endif
    if (!ex.aborted().empty()) {
      std::cerr << "run aborted: " << ex.aborted() << std::endl;
      out.close();
      // Results are on disk; skip DDS's graceful teardown, which lingers for
      // acknowledgements that a dead peer will never send.
      std::_Exit(1);
    }
    // An episode that failed (an error, not a navigation failure) fails the run, so scripts and CI can tell.
    return failed == 0 ? 0 : 1;
  });
}

}  // namespace
FEUDALNAV_COMMAND("run", "run episodes of a graph (one process, or one deploy group)", run_run);
}  // namespace fn::tools
