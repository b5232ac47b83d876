// `feudalnav tap GRAPH CHANNEL`: watch a channel of a running graph from
// another process. The run publishes a tap topic per output (`run --tap`),
// written only while a tap listens; the tap never writes anything back.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <iostream>
#include <thread>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/framework/cdr.hpp"
#include "feudalnav/framework/dds_security.hpp"
#include "feudalnav/framework/dds_transport.hpp"
#include "feudalnav/framework/registry.hpp"

namespace fn::tools {
namespace {

void save_png(const MessageType& type, const void* msg, const std::string& dir, const fn_Stamp& st,
              const std::string& channel) {
  int w, h, c, enc;
  const std::uint8_t* data;
  if (!type.as_image(msg, w, h, c, enc, data) || w == 0 || h == 0) return;
  cv::Mat out;
  if (enc == 0 && (c == 1 || c == 3 || c == 4)) {
    cv::Mat m(h, w, CV_8UC(c), const_cast<std::uint8_t*>(data));
    if (c == 3) cv::cvtColor(m, out, cv::COLOR_RGB2BGR);
    else if (c == 4) cv::cvtColor(m, out, cv::COLOR_RGBA2BGRA);
    else out = m;
  } else if (enc == 1 && c == 1) {
    // Depth in metres -> 16-bit millimetres, the usual depth PNG.
    cv::Mat m(h, w, CV_32FC1, const_cast<std::uint8_t*>(data));
    m.convertTo(out, CV_16UC1, 1000.0);
  } else {
    return;
  }
  char name[256];
  std::snprintf(name, sizeof name, "%s/%s_e%llu_t%06u.png", dir.c_str(), channel.c_str(),
                static_cast<unsigned long long>(st.episode), st.tick);
  cv::imwrite(name, out);
}

int run_tap(const std::vector<std::string>& argv) {
  std::string graph, channel, run_id_arg, save, security, identity;
  int max_count = 0, domain = 0;
  double max_secs = 0;
  auto app = cli::make_app("tap",
                           "Shows live messages of one channel of a running graph (started with `feudalnav run\n"
                           "GRAPH --tap`): stamp, rate, size and a summary per message. Read-only: tapping never\n"
                           "changes the run's results.");
  app->add_option("GRAPH", graph, "the graph file the run was started with")->required();
  app->add_option("CHANNEL", channel, "actor.port of an output")->required();
  app->add_option("--run-id", run_id_arg, "run id of the run (default: graph name)");
  cli::integer(*app, "--count", max_count, "stop after this many messages (0 = no limit)");
  cli::number(*app, "--duration", max_secs, "stop after this many seconds (0 = no limit)");
  app->add_option("--save", save, "write image payloads as PNG into this directory");
  cli::domain(*app, domain);
  app->add_option("--security", security, "DDS Security directory of a secure run (with --as)");
  app->add_option("--as", identity, "the identity to tap as: an observer of `security init --observer`");
  return cli::run("tap", *app, argv, [&] {
    GraphSpec g = load_graph_file(graph);
    validate_graph(g);
    const auto dot = channel.find('.');
    if (dot == std::string::npos) throw UsageError("CHANNEL must be actor.port, got '" + channel + "'");
    const ActorSpec* a = g.find_actor(channel.substr(0, dot));
    if (!a) throw UsageError("graph has no actor '" + channel.substr(0, dot) + "'");
    auto probe = ActorRegistry::instance().find(a->type)->make();
    OutputBase* out = probe->find_output(channel.substr(dot + 1));
    if (!out) throw UsageError("actor '" + a->name + "' has no output '" + channel.substr(dot + 1) + "'");
    const MessageType& type = out->type();
    const std::string run_id = run_id_arg.empty() ? g.name : run_id_arg;
    if (security.empty() != identity.empty()) throw UsageError("--security and --as go together");
    dds_qos_t* qos = security.empty() ? nullptr : security_qos(security, identity);
    DdsContext dds(domain, qos);
    if (qos) dds_delete_qos(qos);
    QosSpec q;
    q.reliable = false;
    q.keep_all = false;
    q.history_depth = 1;
    const std::string topic = tap_topic(run_id, a->name, out->name());
    const dds_entity_t reader = dds.reader(dds.topic(type, topic), q);
    if (!save.empty()) std::filesystem::create_directories(save);
    std::cerr << "tapping " << channel << " (" << type.name << ") of run '" << run_id << "'; Ctrl-C to stop\n";
    const auto t0 = std::chrono::steady_clock::now();
    std::deque<std::chrono::steady_clock::time_point> recent;
    int count = 0, rejected = 0;
    for (;;) {
      for (auto& s : take_all(reader, type)) {
        const auto now = std::chrono::steady_clock::now();
        const fn_Stamp st = stamp_of(s.message.get());
        if (!s.valid) {
          ++rejected;
          std::cout << "rejected sample (episode " << st.episode << ", tick " << st.tick << "): " << s.why << "\n";
          continue;
        }
        recent.push_back(now);
        while (!recent.empty() && now - recent.front() > std::chrono::seconds(1)) recent.pop_front();
        const std::size_t size = to_cdr(type, s.message.get()).size();
        std::printf("episode %llu tick %u  %5.1f Hz  %8zu B  %s\n", static_cast<unsigned long long>(st.episode), st.tick,
                    double(recent.size()), size, type.summary(s.message.get()).c_str());
        std::fflush(stdout);
        if (!save.empty()) save_png(type, s.message.get(), save, st, topic_safe(channel));
        ++count;  // counted with or without --count: --duration's verdict needs it too
        if (max_count > 0 && count >= max_count) return 0;
      }
      if (max_secs > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > max_secs)
        return count > 0 ? 0 : (std::cerr << "no messages on " << channel << " (is the run started with --tap?)\n", 1);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
}

}  // namespace
FEUDALNAV_COMMAND("tap", "watch a channel of a running graph live", run_tap);
}  // namespace fn::tools
