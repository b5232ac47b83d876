// A pipeline builds its actors (instantiate), wires their channels and runs
// episodes in lockstep. Each kind of channel is its own part, all fed through
// an output's sinks (OutputBase::add_sink): in-process hops (a mailbox push,
// here, delayed by `delay` ticks), DDS channels (dds_channel_writer.hpp,
// dds_channel_reader.hpp), the lockstep records (lockstep_control.hpp), taps
// (channel_tap.hpp) and the observers (digests, counts, recordings, views).
#include "feudalnav/framework/pipeline.hpp"

#include <time.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <set>
#include <sstream>
#include <thread>

#include "channel_tap.hpp"
#include "dds_channel_reader.hpp"
#include "dds_channel_writer.hpp"
#include "episode_window.hpp"
#include "lockstep_control.hpp"
#include "feudalnav/framework/cdr.hpp"
#include "feudalnav/framework/dds_transport.hpp"
#include "feudalnav/framework/messages.hpp"
#include "feudalnav/framework/channel_observer.hpp"
#include "feudalnav/framework/registry.hpp"
#include "feudalnav/framework/run_agreement.hpp"

namespace fn {

namespace {
/// CPU time of the calling thread: what an actor's firing cost, excluding
/// time spent waiting (for a core, a batch, or a peer).
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
}  // namespace

struct Pipeline::Impl {
  const GraphSpec& graph;
  std::uint32_t index;
  PipelineOptions options;
  DdsContext* dds;
  RunAgreement* agreement = nullptr;  ///< set for a deployed run

  struct Node {
    const ActorSpec* spec = nullptr;
    std::unique_ptr<Actor> actor;  // null for actors of other groups
    bool local = false;
    bool replayed = false;  // stands in for the actor with a recording
    std::shared_ptr<InputMailbox> trigger;  // the mailbox of its `on:` input, if any
    std::mt19937_64 rng;
  };
  std::vector<Node> nodes;  // graph order
  std::map<std::string, int> node_index;
  std::vector<int> order;
  bool distributed = false;  // some actor runs in another process

  // The channels over DDS: readers of those whose consumer is here (per
  // consumer, their indices), writers of those whose producer is here.
  std::vector<DdsChannelReader> dds_inputs;
  std::vector<std::vector<int>> dds_inputs_of;  // per node
  std::vector<DdsChannelWriter> dds_outputs;

  struct Pending {
    std::uint32_t due;
    std::shared_ptr<InputMailbox> mailbox;
    std::shared_ptr<const void> msg;
  };
  std::vector<Pending> pending;
  std::vector<std::shared_ptr<InputMailbox>> mailboxes;
  std::map<std::string, std::shared_ptr<InputMailbox>> mailbox_by_channel;

  // Lockstep records (every actor's turn at every tick), shared with the
  // other processes of a deployed run; the waitset wakes a wait on any DDS arrival.
  std::unique_ptr<LockstepControl> control;
  DdsEntity waitset;
  bool readers_open = false;
  EpisodeWindow window;  ///< which arriving samples are kept
  ArrivalCounts arrivals;  ///< what was dropped on arrival, and the episode's conflict
  WriteWait write_wait;   ///< what the pipeline's DDS writes share while they wait

  // Per-episode observation of outputs.
  std::map<std::string, std::uint64_t> digests, counts;

  Impl(const GraphSpec& g, std::uint32_t i, PipelineOptions o, DdsContext* d)
      : graph(g), index(i), options(std::move(o)), dds(d) {
    write_wait.peer_timeout = options.peer_timeout;
    write_wait.poll = [this] { poll(); };
  }

  bool is_local(const std::string& actor) const {
    return options.group.empty() || graph.group_of(actor) == options.group;
  }

  std::string topic_prefix() const {
    return "fn_" + topic_safe(options.run_id.empty() ? graph.name : options.run_id) + "_p" + std::to_string(index);
  }

  void build(Resources& resources) {
    for (const auto& a : graph.actors) {
      Node n;
      n.spec = &a;
      n.local = is_local(a.name);
      if (!n.local) distributed = true;
      if (n.local) {
        // A stand-in has no parameters: the recording decides what it writes.
        const bool replayed = options.replay.actors.count(a.name) > 0;
        n.actor = instantiate(a, nullptr, !replayed);
        if (replayed) {
          n.actor = make_replay_actor(*n.actor, a.name, options.replay.recording);
          n.replayed = true;
        }
      }
      node_index[a.name] = int(nodes.size());
      nodes.push_back(std::move(n));
    }
    order = firing_order(graph);
    dds_inputs_of.resize(nodes.size());
    if (distributed && !dds) throw std::runtime_error("a deployed graph needs DDS");

    for (const auto& c : graph.connections) {
      Node& prod = nodes[node_index.at(c.from.actor)];
      Node& cons = nodes[node_index.at(c.to.actor)];
      const bool over_dds = c.transport == "dds" || prod.local != cons.local;
      if (!prod.local && !cons.local) continue;
      if (cons.replayed) continue;  // a stand-in reads nothing
      const std::string channel = c.from.str() + "->" + c.to.str();
      const std::string topic_name = topic_prefix() + "_" + topic_safe(c.from.actor + "_" + c.from.port + "_to_" +
                                                                         c.to.actor + "_" + c.to.port);
      std::shared_ptr<InputMailbox> box;
      if (cons.local) {
        box = std::make_shared<InputMailbox>();
        box->depth = c.depth;
        box->policy = c.policy;
        cons.actor->find_input(c.to.port)->bind(box);
        if (cons.spec->clock.on == c.to.port) cons.trigger = box;
        mailboxes.push_back(box);
        mailbox_by_channel[channel] = box;
      }
      if (!over_dds) {
        OutputBase* out = prod.actor->find_output(c.from.port);
        const int delay = c.delay;
        out->add_sink([this, box, delay](const std::shared_ptr<const void>& m) {
          if (delay == 0) box->push(m);
          else pending.push_back({window.tick + std::uint32_t(delay), box, m});
        });
        continue;
      }
      if (!dds) throw std::runtime_error("connection " + channel + " uses DDS but no DDS context was given");
      const MessageType* type = prod.local ? &prod.actor->find_output(c.from.port)->type()
                                           : &cons.actor->find_input(c.to.port)->type();
      const dds_entity_t topic = dds->topic(*type, topic_name);
      if (prod.local) {
        std::vector<std::string> readers;
        if (!cons.local) readers.push_back(graph.group_of(c.to.actor));
        dds_outputs.emplace_back(dds->writer(topic, c.qos), topic_name, 1, readers);
        const std::size_t w = dds_outputs.size() - 1;  // by index: dds_outputs still grows
        prod.actor->find_output(c.from.port)->add_sink(
            [this, w](const std::shared_ptr<const void>& m) { dds_outputs[w].write(m.get(), write_wait); });
      }
      if (cons.local) {
        // The producer's output index: from its class when it is remote.
        int output_index = -1;
        if (prod.local) {
          output_index = prod.actor->find_output(c.from.port)->index();
        } else {
          std::unique_ptr<Actor> probe = instantiate(*prod.spec, nullptr, false);
          output_index = probe->find_output(c.from.port)->index();
        }
        dds_inputs_of[node_index.at(c.to.actor)].push_back(int(dds_inputs.size()));
        dds_inputs.emplace_back(c, node_index.at(c.from.actor), output_index, graph.group_of(c.from.actor), *type,
                                topic, box);
      }
    }
    std::vector<bool> local;
    for (const auto& n : nodes) local.push_back(n.local);
    control = std::make_unique<LockstepControl>(graph, local);
    if (distributed) control->publish(*dds, topic_prefix() + "_control", options.group);
    // A deployed pipeline reads only once its run is agreed (Pipeline::join_run).
    if (options.group.empty()) open_readers();
    // Observers of every local output: digests, counts, taps, recording.
    for (auto& n : nodes) {
      if (!n.local) continue;
      for (OutputBase* out : n.actor->outputs()) {
        const std::string channel = n.spec->name + "." + out->name();
        const MessageType* type = &out->type();
        out->add_sink([this, channel, type](const std::shared_ptr<const void>& m) {
          ++counts[channel];
          if (options.digest) {
            const std::vector<std::uint8_t> bytes = to_cdr(*type, m.get());
            auto it = digests.find(channel);
            digests[channel] = fnv1a(bytes.data(), bytes.size(), it == digests.end() ? 1469598103934665603ull : it->second);
          }
          for (ChannelObserver* o : options.observers) o->on_message(index, channel, *type, m);
        });
        if (options.taps && dds)
          add_tap(*out, *dds, tap_topic(options.run_id.empty() ? graph.name : options.run_id, n.spec->name, out->name()));
      }
    }
    for (auto& n : nodes)
      if (n.local) n.actor->configure(resources);
  }

  /// Makes the DDS readers of the pipeline's inputs and lockstep records.
  void open_readers() {
    if (readers_open) return;
    readers_open = true;
    if (!dds || (!distributed && dds_inputs.empty())) return;
    waitset.reset(dds_create_waitset(dds->participant()));
    for (auto& in : dds_inputs) in.open(*dds, waitset.get());
    if (distributed) control->open(*dds, waitset.get());
  }

  /// Takes every DDS sample and lockstep record that has arrived.
  void poll() {
    for (auto& in : dds_inputs) in.take(agreement, window, arrivals);
    control->take(agreement, window, arrivals);
  }

  void wait(const std::function<bool()>& ready, const std::string& what) {
    const auto start = std::chrono::steady_clock::now();
    poll();
    while (!ready()) {
      dds_waitset_wait(waitset.get(), nullptr, 0, DDS_MSECS(20));
      poll();
      if (agreement) agreement->check_peers();
      if (std::chrono::steady_clock::now() - start > options.peer_timeout)
        throw PeerLost("pipeline " + std::to_string(index) + " waited " +
                       std::to_string(options.peer_timeout.count() / 1000) + " s for " + what);
    }
  }

  /// Which outputs of node `p` were written at tick `t` (waits for a remote announcement).
  std::uint64_t written_bits(int p, std::uint32_t t) {
    if (!nodes[p].local) {
      // Its process is alive (check_peers), so it is stuck or its writes are blocked.
      wait([&] { return control->find(p, t) != nullptr; },
           "actor '" + nodes[p].spec->name + "' of deploy group '" + graph.group_of(nodes[p].spec->name) + "' at tick " +
               std::to_string(t) +
               ": its process is alive but sent nothing (stuck, or its DDS writes blocked by a reader that takes no "
               "samples: see that process's error)");
    }
    const DoneRecord* r = control->find(p, t);
    return r ? r->bits : 0;
  }

  void gather_dds_inputs(int node, std::uint32_t k) {
    if (!arrivals.conflict.empty()) throw std::runtime_error(arrivals.conflict);
    for (int i : dds_inputs_of[node]) {
      DdsChannelReader& in = dds_inputs[i];
      if (int(k) - in.spec().delay < 0) continue;
      const std::uint32_t source = k - std::uint32_t(in.spec().delay);
      if (!(written_bits(in.producer(), source) & (1ull << in.output_index()))) continue;
      const TickKey key{window.current_episode, source};
      wait([&] { return in.arrived(key); }, "channel " + in.spec().from.str() + " at tick " + std::to_string(source));
      in.deliver(key);
    }
  }

  bool scheduled(const Node& n, std::uint32_t k) const {
    if (n.replayed) return true;  // writes whatever was recorded at each tick
    const ClockSpec& c = n.spec->clock;
    if (!c.on.empty()) return n.trigger && n.trigger->fresh;
    return int(k) >= c.offset && (int(k) - c.offset) % c.every == 0;
  }

  EpisodeResult run(const EpisodeInfo& ep) {
    EpisodeResult result;
    result.episode = ep;
    result.group = options.group;
    const auto t0 = std::chrono::steady_clock::now();
    const double episode_cpu0 = options.profile ? thread_cpu_seconds() : 0.0;
    window.current_episode = ep.id;
    window.in_episode = true;
    arrivals.conflict.clear();
    write_wait.blocked_in_episode = {};
    if (auto at = std::find(window.plan.begin(), window.plan.end(), ep.id); at != window.plan.end())
      window.plan_next = std::size_t(at - window.plan.begin()) + 1;
    digests.clear();
    counts.clear();
    pending.clear();
    for (auto& b : mailboxes) b->clear();
    for (auto& in : dds_inputs) in.begin_episode(ep.id);
    control->begin_episode(ep.id, arrivals);

    bool failed = false;
    std::string error;
    std::string end_reason;
    for (auto& n : nodes) {
      if (!n.local) continue;
      std::seed_seq seq{std::uint32_t(ep.seed), std::uint32_t(ep.seed >> 32),
                        std::uint32_t(fnv1a(n.spec->name.data(), n.spec->name.size()))};
      n.rng.seed(seq);
      try {
        n.actor->reset(ep);
      } catch (const std::exception& e) {
        failed = true;
        error = "actor '" + n.spec->name + "' (" + n.spec->type + ") failed in reset: " + e.what();
      }
    }
    std::uint32_t k = 0;
    bool end = false;
    for (; !end && !failed && k < std::uint32_t(graph.max_ticks); ++k) {
      window.tick = k;
      for (auto it = pending.begin(); it != pending.end();) {
        if (it->due == k) {
          it->mailbox->push(std::move(it->msg));
          it = pending.erase(it);
        } else {
          ++it;
        }
      }
      bool failed_this_tick = false;
      for (int i : order) {
        Node& n = nodes[i];
        if (!n.local) continue;
        std::uint64_t bits = 0;
        bool end_here = false;
        std::string why;
        if (!failed_this_tick) {
          try {
            gather_dds_inputs(i, k);
            if (scheduled(n, k)) {
              for (InputBase* in : n.actor->inputs()) in->begin_firing();
              n.actor->current_stamp.episode = ep.id;
              n.actor->current_stamp.tick = k;
              n.actor->outputs_written = 0;
              FireContext ctx(ep, k, n.rng);
              const double cpu0 = options.profile ? thread_cpu_seconds() : 0.0;
              n.actor->fire(ctx);
              if (options.profile) result.numbers["cpu_seconds." + n.spec->name] += thread_cpu_seconds() - cpu0;
              bits = n.actor->outputs_written;
              for (const auto& [key, v] : ctx.numbers()) result.numbers[key] = v;
              for (const auto& [key, v] : ctx.texts()) result.texts[key] = v;
              if (ctx.end_requested()) {
                end_here = true;
                if (end_reason.empty()) end_reason = ctx.end_reason();
              }
            }
          } catch (const PeerLost&) {
            throw;
          } catch (const std::exception& e) {
            failed_this_tick = true;
            why = "actor '" + n.spec->name + "' (" + n.spec->type + ") failed at tick " + std::to_string(k) + ": " + e.what();
            if (error.empty()) error = why;
          }
        }
        control->record(i, ep.id, k, DoneRecord{bits, end_here, !why.empty(), why}, write_wait);
        end = end || end_here;
      }
      failed = failed || failed_this_tick;
      if (distributed) {
        // End-of-tick barrier: every remote actor has had its turn.
        for (std::size_t i = 0; i < nodes.size(); ++i) {
          if (nodes[i].local) continue;
          const int node = int(i);
          wait([&] { return control->find(node, k) != nullptr; },
               "actor '" + nodes[i].spec->name + "' (group " + graph.group_of(nodes[i].spec->name) + ") to finish tick " +
                   std::to_string(k));
          const DoneRecord& r = *control->find(node, k);
          if (r.end) {
            end = true;
            if (end_reason.empty()) end_reason = "ended by " + nodes[i].spec->name;
          }
          if (r.failed) {
            failed = true;
            if (error.empty()) error = r.error;
          }
        }
      }
      for (auto& b : mailboxes) b->fresh = false;
    }
    if (distributed) poll();  // a conflicting sample or record that came with the last tick's
    window.in_episode = false;
    if (!arrivals.conflict.empty() && !failed) {
      failed = true;
      error = arrivals.conflict;
    }
    result.ticks = k;
    if (failed) {
      result.status = "failed";
      result.error = error;
    }
    result.end_reason = end_reason.empty() ? (failed ? "failed" : "max_ticks") : end_reason;
    result.digests = digests;
    result.message_counts = counts;
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (options.profile) result.numbers["cpu_seconds.episode"] = thread_cpu_seconds() - episode_cpu0;
    return result;
  }
};

Pipeline::Pipeline(const GraphSpec& graph, std::uint32_t index, Resources& resources, DdsContext* dds,
                   PipelineOptions options)
    : index_(index), impl_(std::make_unique<Impl>(graph, index, std::move(options), dds)) {
  impl_->build(resources);
}

Pipeline::~Pipeline() {
  for (auto& b : impl_->mailboxes) {
    std::lock_guard<std::mutex> lock(b->mutex);
    b->closing = true;
    b->space_or_data.notify_all();
  }
  for (auto& n : impl_->nodes)
    if (n.local) {
      try {
        n.actor->close();
      } catch (...) {
      }
    }
  // The DDS readers, writers and waitset go with impl_ (DdsEntity).
}

EpisodeResult Pipeline::run_episode(const EpisodeInfo& episode) {
  EpisodeInfo ep = episode;
  ep.pipeline = index_;
  return impl_->run(ep);
}

void Pipeline::wait_for_readers(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::vector<const DdsChannelWriter*> writers;
  for (const auto& w : impl_->dds_outputs) writers.push_back(&w);
  if (const DdsChannelWriter* w = impl_->control->writer()) writers.push_back(w);
  for (const DdsChannelWriter* w : writers) {
    while (!w->readers_ready(impl_->agreement)) {
      if (std::chrono::steady_clock::now() > deadline)
        throw PeerLost("no reader appeared for DDS topic " + w->topic() + " within " +
                       std::to_string(timeout.count() / 1000) + " s: is every deploy group running?");
      if (impl_->agreement) impl_->agreement->check_peers();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
}

void Pipeline::set_episode_plan(std::vector<std::uint64_t> episode_ids) {
  impl_->window.plan = std::move(episode_ids);
  impl_->window.plan_next = 0;
}

void Pipeline::join_run(RunAgreement* agreement) {
  impl_->agreement = agreement;
  impl_->write_wait.agreement = agreement;
  impl_->open_readers();
}

std::map<std::string, std::uint64_t> Pipeline::foreign() const { return impl_->arrivals.foreign; }

std::map<std::string, std::pair<double, std::string>> Pipeline::blocked_writes() const {
  std::map<std::string, std::pair<double, std::string>> out;
  for (const DdsChannelWriter& w : impl_->dds_outputs)
    if (w.blocked_seconds() > 0) out[w.topic()] = {w.blocked_seconds(), w.blocked_readers()};
  if (const DdsChannelWriter* w = impl_->control->writer(); w && w->blocked_seconds() > 0)
    out[w->topic()] = {w->blocked_seconds(), w->blocked_readers()};
  return out;
}

std::map<std::string, std::uint64_t> Pipeline::ignored() const {
  return impl_->arrivals.ignored;
}

std::map<std::string, std::uint64_t> Pipeline::dropped() const {
  std::map<std::string, std::uint64_t> out;
  for (const auto& [channel, box] : impl_->mailbox_by_channel) {
    std::lock_guard<std::mutex> lock(box->mutex);
    out[channel] = box->dropped;
  }
  return out;
}

}  // namespace fn
