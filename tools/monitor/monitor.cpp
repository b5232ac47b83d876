// `feudalnav monitor GRAPH`: the monitor page (page.hpp) beside a run
// started with `--tap`, in another process: it reads the tap topics of the
// channels it draws, and never writes anything to the run.
#include <chrono>
#include <csignal>
#include <iostream>
#include <thread>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/framework/dds_security.hpp"
#include "feudalnav/framework/dds_transport.hpp"
#include "feudalnav/framework/registry.hpp"
#include "cli/graph_override.hpp"
#include "monitor/live_endpoint.hpp"
#include "monitor/page.hpp"
#include "monitor/views.hpp"

namespace fn::tools {
namespace {

volatile std::sig_atomic_t g_stop = 0;

int run_monitor(const std::vector<std::string>& argv) {
  std::string graph, listen = "8080", run_id_arg, security, identity;
  std::vector<std::string> sets;
  int panes = 2, domain = 0;
  double max_secs = 0, fps = 4;
  auto app = cli::make_app("monitor",
                           "Serves the monitor page for a run started with `feudalnav run GRAPH --tap`: per episode\n"
                           "in progress, the observation with the worker grid and the waypoint, the goal, the memory\n"
                           "proxy map and the top-down map with the trajectory; the run's running success and SPL.\n"
                           "Read-only: the run's results do not change. (In the run's own process: run --monitor.)");
  app->add_option("GRAPH", graph, "the graph file the run was started with")->required();
  app->add_option("--listen", listen, "[HOST:]PORT to serve the page on (HOST defaults to localhost)")
      ->default_str("8080");
  app->add_option("--run-id", run_id_arg, "run id of the run (default: graph name)");
  cli::integer(*app, "--panes", panes, "episodes shown at once (the run's pipelines)");
  cli::number(*app, "--fps", fps, "views drawn per second at most");
  cli::number(*app, "--duration", max_secs, "stop after this many seconds (0 = until Ctrl-C)");
  cli::sets(*app, sets);
  cli::domain(*app, domain);
  app->add_option("--security", security, "DDS Security directory of a secure run (with --as)");
  app->add_option("--as", identity, "the identity to read as: an observer of `security init --observer`");
  return cli::run("monitor", *app, argv, [&] {
    GraphSpec g = load_graph_file(graph);
    for (const auto& s : sets) apply_override(g, s);
    validate_graph(g);
    if (panes < 1 || panes > 64) throw UsageError("--panes must be in 1..64");
    if (security.empty() != identity.empty()) throw UsageError("--security and --as go together");
    const WebServerOptions wo = parse_endpoint(listen, "--listen");
    LiveViews views(g, panes, 0, LiveViews::Keying::kEpisode, fps);
    if (views.channels().empty()) throw UsageError("graph " + graph + " has no ImageGoalSim: nothing to show");
    MonitorPage page(wo, views);
    announce_server("monitor", wo, page.url());

    dds_qos_t* qos = security.empty() ? nullptr : security_qos(security, identity);
    DdsContext dds(domain, qos);
    if (qos) dds_delete_qos(qos);
    const std::string run_id = run_id_arg.empty() ? g.name : run_id_arg;
    QosSpec q;
    q.reliable = false;
    q.keep_all = false;
    q.history_depth = 1;
    struct Tap {
      std::string channel;
      const MessageType* type;
      dds_entity_t reader;
    };
    std::vector<Tap> taps;
    for (const FoxgloveSource& s : graph_channels(g, "")) {
      const auto& wanted = views.channels();
      if (std::find(wanted.begin(), wanted.end(), s.channel) == wanted.end()) continue;
      const auto dot = s.channel.find('.');
      const std::string topic = tap_topic(run_id, s.channel.substr(0, dot), s.channel.substr(dot + 1));
      taps.push_back({s.channel, s.type, dds.reader(dds.topic(*s.type, topic), q)});
    }
    std::cerr << "monitor: reading " << taps.size() << " tap topics of run '" << run_id
              << "' (started with --tap?); Ctrl-C to stop\n";
    std::signal(SIGINT, [](int) { g_stop = 1; });
    std::signal(SIGTERM, [](int) { g_stop = 1; });
    const auto t0 = std::chrono::steady_clock::now();
    std::uint64_t rejected = 0;
    while (!g_stop) {
      for (const Tap& t : taps)
        for (auto& s : take_all(t.reader, *t.type)) {
          if (!s.valid) {
            ++rejected;
            continue;
          }
          views.on_message(0, t.channel, *t.type, s.message);
        }
      if (max_secs > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > max_secs) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (rejected) std::cerr << "monitor: " << rejected << " invalid tap samples ignored\n";
    return 0;
  });
}

}  // namespace
FEUDALNAV_COMMAND("monitor", "serve the monitor page for a run started with --tap", run_monitor);
}  // namespace fn::tools
