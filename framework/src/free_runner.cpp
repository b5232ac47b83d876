#include "feudalnav/framework/free_runner.hpp"

#include <atomic>
#include <mutex>
#include <thread>

#include "feudalnav/framework/cdr.hpp"
#include "feudalnav/framework/registry.hpp"

namespace fn {

FreeRunResult run_free(const GraphSpec& graph, Resources& resources, const EpisodeInfo& episode,
                       std::chrono::milliseconds duration) {
  validate_graph(graph);
  if (graph.mode != "free_running")
    throw GraphError({{{graph.file, 0, 0}, "graph is not in free-running mode", "set mode: free_running"}});
  for (const auto& c : graph.connections)
    if (c.transport == "dds" || graph.group_of(c.from.actor) != graph.group_of(c.to.actor))
      throw GraphError({{c.where, "free-running mode runs in-process channels only (for now)", "use transport: inproc"}});

  struct Node {
    const ActorSpec* spec;
    std::unique_ptr<Actor> actor;
    std::shared_ptr<InputMailbox> trigger;  // for `on:` clocks
    std::uint64_t firings = 0;
  };
  std::vector<Node> nodes;
  std::map<std::string, Actor*> by_name;
  for (const auto& a : graph.actors) {
    Node n{&a, instantiate(a), nullptr, 0};
    by_name[a.name] = n.actor.get();
    nodes.push_back(std::move(n));
  }
  std::map<std::string, std::shared_ptr<InputMailbox>> boxes;
  for (const auto& c : graph.connections) {
    auto box = std::make_shared<InputMailbox>();
    box->depth = c.depth;
    box->policy = c.policy;
    by_name[c.to.actor]->find_input(c.to.port)->bind(box);
    by_name[c.from.actor]->find_output(c.from.port)->add_sink([box](const std::shared_ptr<const void>& m) { box->push(m); });
    boxes[c.from.str() + "->" + c.to.str()] = box;
    for (auto& n : nodes)
      if (n.spec->name == c.to.actor && n.spec->clock.on == c.to.port) n.trigger = box;
  }
  for (auto& n : nodes) n.actor->configure(resources);
  for (auto& n : nodes) n.actor->reset(episode);

  FreeRunResult result;
  std::mutex result_mutex;
  std::atomic<bool> stop{false};
  const auto t0 = std::chrono::steady_clock::now();
  const auto deadline = t0 + duration;
  auto finish = [&](const std::string& reason, const std::string& error) {
    std::lock_guard<std::mutex> lock(result_mutex);
    if (result.end_reason.empty()) result.end_reason = reason;
    if (!error.empty() && result.error.empty()) result.status = "failed", result.error = error;
    stop = true;
  };

  std::vector<std::thread> threads;
  for (auto& node : nodes) {
    threads.emplace_back([&, n = &node] {
      std::mt19937_64 rng(episode.seed ^ fnv1a(n->spec->name.data(), n->spec->name.size()));
      const auto period = n->spec->clock.hz > 0 ? std::chrono::duration<double>(1.0 / n->spec->clock.hz)
                                                 : std::chrono::duration<double>(0);
      auto next = std::chrono::steady_clock::now();
      while (!stop) {
        if (n->trigger) {
          std::unique_lock<std::mutex> lock(n->trigger->mutex);
          n->trigger->space_or_data.wait_for(lock, std::chrono::milliseconds(20),
                                             [&] { return !n->trigger->queue.empty() || stop.load(); });
          if (n->trigger->queue.empty()) {
            if (std::chrono::steady_clock::now() > deadline) finish("duration", "");
            continue;
          }
        } else {
          next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
          std::this_thread::sleep_until(std::min(next, deadline));
        }
        if (stop) break;
        if (std::chrono::steady_clock::now() >= deadline) {
          finish("duration", "");
          break;
        }
        for (InputBase* in : n->actor->inputs()) in->begin_firing();
        n->actor->current_stamp.episode = episode.id;
        n->actor->current_stamp.tick = std::uint32_t(n->firings);
        FireContext ctx(episode, std::uint32_t(n->firings), rng);
        try {
          n->actor->fire(ctx);
        } catch (const std::exception& e) {
          finish("failed", "actor '" + n->spec->name + "' (" + n->spec->type + ") failed: " + e.what());
          break;
        }
        ++n->firings;
        {
          std::lock_guard<std::mutex> lock(result_mutex);
          for (const auto& [k, v] : ctx.numbers()) result.numbers[k] = v;
          for (const auto& [k, v] : ctx.texts()) result.texts[k] = v;
        }
        if (ctx.end_requested()) finish(ctx.end_reason(), "");
      }
      // Wake writers blocked on a full queue so that every thread can finish.
      for (auto& [name, box] : boxes) {
        std::lock_guard<std::mutex> lock(box->mutex);
        box->closing = true;
        box->space_or_data.notify_all();
      }
    });
  }
  for (auto& t : threads) t.join();
  for (auto& n : nodes) {
    result.firings[n.spec->name] = n.firings;
    n.actor->close();
  }
  for (auto& [name, box] : boxes) {
    result.received[name] = box->received;
    result.dropped[name] = box->dropped;
  }
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace fn
