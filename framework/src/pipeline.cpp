#include "feudalnav/framework/pipeline.hpp"

#include <time.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <set>
#include <sstream>
#include <thread>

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


namespace {

using TickKey = std::pair<std::uint64_t, std::uint32_t>;  // (episode, tick)

struct DoneRecord {
  std::uint64_t bits = 0;
  bool end = false, failed = false;
  std::string error;
};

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

  // A connection whose consumer is local, delivered over DDS.
  struct DdsIn {
    const ConnectionSpec* spec;
    int producer, output_index;
    std::string producer_group;  ///< the deploy group whose process writes this channel
    const MessageType* type;
    dds_entity_t topic = 0;  ///< its reader is made by open_readers()
    DdsEntity reader;          ///< owned; its read condition goes with it
    dds_entity_t readcond = 0;
    std::shared_ptr<InputMailbox> mailbox;
    std::map<TickKey, std::shared_ptr<const void>> received;
    std::map<TickKey, std::string> rejected;
    std::set<std::uint32_t> consumed;  ///< ticks of the current episode already delivered
    std::string name() const { return spec->from.str() + " -> " + spec->to.str(); }
  };
  std::vector<DdsIn> dds_inputs;
  std::vector<std::vector<int>> dds_inputs_of;  // per node
  struct DdsOut {
    DdsEntity writer;
    int expected_readers;
    std::string name;
    /// The deploy groups whose processes read it (none: this process's own reader).
    std::vector<std::string> reader_groups;
  };
  std::vector<DdsOut> dds_outputs;

  struct Pending {
    std::uint32_t due;
    std::shared_ptr<InputMailbox> mailbox;
    std::shared_ptr<const void> msg;
  };
  std::vector<Pending> pending;
  std::vector<std::shared_ptr<InputMailbox>> mailboxes;
  std::map<std::string, std::shared_ptr<InputMailbox>> mailbox_by_channel;

  // Lockstep control.
  // Owned here: the control reader and the waitset; the control writer by its dds_outputs entry;
  // the read condition by its reader. Tap writers live as long as the participant.
  dds_entity_t control_writer = 0, control_cond = 0;
  DdsEntity control_reader, waitset;
  bool readers_open = false;
  std::map<int, std::map<std::uint32_t, DoneRecord>> done;  // node -> tick -> record (current episode)
  std::map<std::uint64_t, std::vector<std::shared_ptr<void>>> future_control;  // by episode
  std::uint64_t current_episode = 0;
  bool in_episode = false;
  /// Episode ids this pipeline runs, in order (set by the executor of a deployed
  /// run), and the index of the next one to start: DDS samples are kept only for
  /// the current episode and that next one, so a flood of others cannot pile up.
  std::vector<std::uint64_t> plan;
  std::size_t plan_next = 0;
  /// Samples dropped on arrival, per channel: for episodes this pipeline does not
  /// run next, or ticks far ahead of its own.
  std::map<std::string, std::uint64_t> ignored;
  /// Samples dropped on arrival because no process of the run wrote them, per channel.
  std::map<std::string, std::uint64_t> foreign;
  /// A second sample for a tick already delivered in this episode: fails it.
  std::string conflict;
  /// Time this episode's DDS writes have taken (blocked by full reader queues).
  std::chrono::steady_clock::duration blocked_in_episode{};

  // Per-episode observation of outputs.
  std::map<std::string, std::uint64_t> digests, counts;
  std::uint32_t tick = 0;

  Impl(const GraphSpec& g, std::uint32_t i, PipelineOptions o, DdsContext* d)
      : graph(g), index(i), options(std::move(o)), dds(d) {}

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
          else pending.push_back({tick + std::uint32_t(delay), box, m});
        });
        continue;
      }
      if (!dds) throw std::runtime_error("connection " + channel + " uses DDS but no DDS context was given");
      const MessageType* type = prod.local ? &prod.actor->find_output(c.from.port)->type()
                                           : &cons.actor->find_input(c.to.port)->type();
      const dds_entity_t topic = dds->topic(*type, topic_name);
      if (prod.local) {
        dds_entity_t w = dds->writer(topic, c.qos);
        std::vector<std::string> readers;
        if (!cons.local) readers.push_back(graph.group_of(c.to.actor));
        dds_outputs.push_back({DdsEntity(w), 1, topic_name, readers});
        prod.actor->find_output(c.from.port)->add_sink(
            [this, w, topic_name](const std::shared_ptr<const void>& m) { write(w, m.get(), topic_name); });
      }
      if (cons.local) {
        DdsIn in;
        in.spec = &c;
        in.producer = node_index.at(c.from.actor);
        in.producer_group = graph.group_of(c.from.actor);
        in.type = type;
        in.mailbox = box;
        in.topic = topic;
        // The producer's output index: from its class when it is remote.
        in.output_index = -1;
        if (prod.local) {
          in.output_index = prod.actor->find_output(c.from.port)->index();
        } else {
          std::unique_ptr<Actor> probe = instantiate(*prod.spec, nullptr, false);
          in.output_index = probe->find_output(c.from.port)->index();
        }
        dds_inputs_of[node_index.at(c.to.actor)].push_back(int(dds_inputs.size()));
        dds_inputs.push_back(std::move(in));
      }
    }
    if (distributed) {
      const dds_entity_t t = dds->topic(message_type<fn_ActorDone>(), topic_prefix() + "_control");
      control_writer = dds->writer(t, QosSpec{}, dds->publisher(options.group));  // reliable, keep-all
      // Matched by every other group's reader (not by this process's own).
      std::vector<std::string> others;
      for (const auto& g : graph.groups())
        if (g != options.group) others.push_back(g);
      dds_outputs.push_back({DdsEntity(control_writer), int(others.size()), topic_prefix() + "_control", others});
    }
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
        if (options.taps && dds) {
          QosSpec q;
          q.reliable = false;
          q.keep_all = false;
          q.history_depth = 1;
          const std::string tname = "fn_tap_" + topic_safe(options.run_id.empty() ? graph.name : options.run_id) + "_" +
                                    topic_safe(n.spec->name) + "_" + topic_safe(out->name());
          const dds_entity_t w = dds->writer(dds->topic(*type, tname), q);
          // Written only while a tap listens: an untapped run pays nothing,
          // and a tap reads shared messages without touching the run's data.
          out->add_sink([w](const std::shared_ptr<const void>& m) {
            dds_publication_matched_status_t st;
            if (dds_get_publication_matched_status(w, &st) == DDS_RETCODE_OK && st.current_count > 0) dds_write(w, m.get());
          });
        }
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
    for (auto& in : dds_inputs) {
      in.reader.reset(dds->reader(in.topic, in.spec->qos));
      in.readcond = dds_create_readcondition(in.reader.get(), DDS_ANY_STATE);
      dds_waitset_attach(waitset.get(), in.readcond, 0);
    }
    if (distributed) {
      QosSpec q;  // reliable, keep-all
      // Not its own records: a reader of this process on a topic it writes can
      // fill, and a write that then times out has already gone to the other
      // processes, so that writing it again would duplicate it there.
      q.ignore_local = true;
      control_reader.reset(dds->reader(dds->topic(message_type<fn_ActorDone>(), topic_prefix() + "_control"), q,
                                       dds->subscriber("*")));  // every group's records
      control_cond = dds_create_readcondition(control_reader.get(), DDS_ANY_STATE);
      dds_waitset_attach(waitset.get(), control_cond, 0);
    }
  }

  // --- DDS polling -------------------------------------------------------
  /// How far ahead of this pipeline's tick a peer can be in lockstep, with room to spare.
  static constexpr std::uint32_t kMaxTicksAhead = 16;

  /// Whether a sample stamped `st` can be for this pipeline: its current episode
  /// near its tick, or the next episode of its plan near its start.
  bool wanted(const fn_Stamp& st) const {
    if (in_episode && st.episode == current_episode) return st.tick <= tick + kMaxTicksAhead;
    if (plan.empty()) return !in_episode || st.episode > current_episode;  // no plan: any later episode
    return plan_next < plan.size() && st.episode == plan[plan_next] && st.tick <= kMaxTicksAhead;
  }

  void poll() {
    for (auto& in : dds_inputs) {
      for (auto& s : take_all(in.reader.get(), *in.type)) {
        if (agreement && !agreement->writes_for(in.producer_group, in.reader.get(), s.publication)) {
          ++foreign[in.name()];
          continue;
        }
        const fn_Stamp st = stamp_of(s.message.get());
        if (in_episode && st.episode < current_episode) continue;  // a finished episode's: late, harmless
        if (!wanted(st)) {
          ++ignored[in.name()];
          continue;
        }
        const TickKey key{st.episode, st.tick};
        if (!s.valid) {
          in.rejected[key] = s.why;
          continue;
        }
        const bool delivered = in_episode && st.episode == current_episode && in.consumed.count(st.tick);
        if (delivered || in.received.count(key)) {
          const std::string why = "a second sample for episode " + std::to_string(st.episode) + ", tick " +
                                  std::to_string(st.tick) + " on DDS channel " + in.name() +
                                  " (another writer on the run's topic?)";
          if (delivered) {
            if (conflict.empty()) conflict = why;
          } else {
            in.received.erase(key);
            in.rejected[key] = why;
          }
          continue;
        }
        in.received[key] = std::move(s.message);
      }
    }
    if (control_reader) {
      for (auto& s : take_all(control_reader.get(), message_type<fn_ActorDone>())) {
        if (!s.valid) continue;
        const auto* d = static_cast<const fn_ActorDone*>(s.message.get());
        // A record counts only from the process of the actor's own group.
        if (agreement && (!d->actor || !node_index.count(d->actor) ||
                          !agreement->writes_for(graph.group_of(d->actor), control_reader.get(), s.publication))) {
          ++foreign["control"];
          continue;
        }
        if (in_episode && d->stamp.episode < current_episode) continue;
        if (!wanted(d->stamp)) {
          ++ignored["control"];
          continue;
        }
        if (!in_episode || d->stamp.episode > current_episode) {
          future_control[d->stamp.episode].push_back(s.message);
          continue;
        }
        apply_control(d);
      }
    }
  }

  void apply_control(const fn_ActorDone* d) {
    auto it = node_index.find(d->actor ? d->actor : "");
    if (it == node_index.end() || nodes[it->second].local) return;  // junk, or a record for one of ours
    if (done[it->second].count(d->stamp.tick)) {
      // Its process announced this (actor, tick) already: the lockstep cannot tell which to believe.
      if (conflict.empty())
        conflict = "a second lockstep record for actor '" + nodes[it->second].spec->name + "' in episode " +
                   std::to_string(d->stamp.episode) + ", tick " + std::to_string(d->stamp.tick) + " on DDS topic " +
                   topic_prefix() + "_control";
      return;
    }
    DoneRecord r;
    r.bits = d->outputs_written;
    r.end = d->end_episode;
    r.failed = d->failed;
    r.error = d->error ? d->error : "";
    done[it->second][d->stamp.tick] = r;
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
      wait([&] { return done[p].count(t) > 0; },
           "actor '" + nodes[p].spec->name + "' of deploy group '" + graph.group_of(nodes[p].spec->name) + "' at tick " +
               std::to_string(t) +
               ": its process is alive but sent nothing (stuck, or its DDS writes blocked by a reader that takes no "
               "samples: see that process's error)");
    }
    auto it = done[p].find(t);
    return it == done[p].end() ? 0 : it->second.bits;
  }

  void gather_dds_inputs(int node, std::uint32_t k) {
    if (!conflict.empty()) throw std::runtime_error(conflict);
    for (int i : dds_inputs_of[node]) {
      DdsIn& in = dds_inputs[i];
      if (int(k) - in.spec->delay < 0) continue;
      const std::uint32_t source = k - std::uint32_t(in.spec->delay);
      if (!(written_bits(in.producer, source) & (1ull << in.output_index))) continue;
      const TickKey key{current_episode, source};
      wait([&] { return in.received.count(key) > 0 || in.rejected.count(key) > 0; },
           "channel " + in.spec->from.str() + " at tick " + std::to_string(source));
      if (auto r = in.rejected.find(key); r != in.rejected.end())
        throw std::runtime_error("rejected a sample on DDS channel " + in.spec->from.str() + " -> " + in.spec->to.str() +
                                 ": " + r->second);
      in.mailbox->push(in.received[key]);
      in.received.erase(key);
      in.consumed.insert(source);
    }
  }

  /// A reliable write that waits while a reader's queue is full, but notices a
  /// dead peer, and gives up once writes have been blocked for the peer timeout
  /// in one episode: a reader that never takes its samples (an outside program,
  /// a stuck process) fails the run, named, instead of stalling or crawling it.
  /// (Cyclone lets such a writer through now and then, after a wait, so every
  /// write's time is summed; an episode's unblocked writes take milliseconds.)
  void write(dds_entity_t writer, const void* sample, const std::string& topic) {
    for (;;) {
      const auto attempt = std::chrono::steady_clock::now();
      const dds_return_t rc = dds_write(writer, sample);
      const auto took = std::chrono::steady_clock::now() - attempt;
      blocked_in_episode += took;
      if (took > std::chrono::milliseconds(2)) {  // an unblocked write takes microseconds
        BlockedWrites& b = blocked_writes[topic];
        b.seconds += std::chrono::duration<double>(took).count();
        if (b.readers.empty() || took > std::chrono::milliseconds(50)) b.readers = stalled_readers(writer);
      }
      if (rc != DDS_RETCODE_OK && rc != DDS_RETCODE_TIMEOUT)
        throw std::runtime_error("DDS write on " + topic + " failed: " + dds_strretcode(rc));
      if (blocked_in_episode > options.peer_timeout)
        throw PeerLost("writing on DDS topic " + topic + " has been blocked for " +
                       std::to_string(options.peer_timeout.count() / 1000) +
                       " s in this episode by a reader that takes no samples (" + stalled_readers(writer) + ")");
      if (rc == DDS_RETCODE_OK) return;
      if (agreement) agreement->check_peers();
      // The full queue may be this process's own reader (the control topic's
      // echo, filled by a burst from elsewhere): only this thread takes from it.
      poll();
    }
  }

  /// The readers matched to `writer`, by participant and, in a deployed run,
  /// whose they are: a group's process, or a participant outside the run.
  std::string stalled_readers(dds_entity_t writer) const {
    dds_instance_handle_t handles[16];
    const dds_return_t n = dds_get_matched_subscriptions(writer, handles, 16);
    if (n <= 0) return "no reader matched now";
    std::string out = std::to_string(n) + " matched reader(s):";
    for (int i = 0; i < std::min<int>(n, 16); ++i) {
      dds_builtintopic_endpoint_t* ep = dds_get_matched_subscription_data(writer, handles[i]);
      if (!ep) continue;
      std::string whose;
      if (agreement) {
        const std::string group = agreement->group_of_participant(ep->participant_key);
        whose = group.empty() ? " (not a process of this run)" : " (deploy group '" + group + "')";
      }
      out += std::string(i ? "," : "") + " participant " + guid_text(ep->participant_key) + whose;
      dds_builtintopic_free_endpoint(ep);
    }
    return out;
  }

  /// Time writes on a topic waited for readers' queues, and who read it then.
  struct BlockedWrites {
    double seconds = 0;
    std::string readers;
  };
  std::map<std::string, BlockedWrites> blocked_writes;

  void announce(int node, std::uint32_t k, std::uint64_t bits, bool end, bool failed, const std::string& error) {
    if (!control_writer) return;
    fn_ActorDone d{};
    d.stamp.episode = current_episode;
    d.stamp.tick = k;
    d.actor = const_cast<char*>(nodes[node].spec->name.c_str());
    d.outputs_written = bits;
    d.end_episode = end;
    d.failed = failed;
    d.error = const_cast<char*>(error.c_str());
    write(control_writer, &d, topic_prefix() + "_control");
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
    current_episode = ep.id;
    in_episode = true;
    conflict.clear();
    blocked_in_episode = {};
    if (auto at = std::find(plan.begin(), plan.end(), ep.id); at != plan.end())
      plan_next = std::size_t(at - plan.begin()) + 1;
    done.clear();
    digests.clear();
    counts.clear();
    pending.clear();
    for (auto& b : mailboxes) b->clear();
    for (auto& in : dds_inputs) {
      in.consumed.clear();
      for (auto it = in.received.begin(); it != in.received.end();)
        it = it->first.first < ep.id ? in.received.erase(it) : std::next(it);
      for (auto it = in.rejected.begin(); it != in.rejected.end();)
        it = it->first.first < ep.id ? in.rejected.erase(it) : std::next(it);
    }
    if (auto f = future_control.find(ep.id); f != future_control.end()) {
      for (auto& m : f->second) apply_control(static_cast<const fn_ActorDone*>(m.get()));
      future_control.erase(f);
    }
    for (auto it = future_control.begin(); it != future_control.end();)
      it = it->first < ep.id ? future_control.erase(it) : std::next(it);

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
      tick = k;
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
        done[i][k] = DoneRecord{bits, end_here, !why.empty(), why};
        end = end || end_here;
        announce(i, k, bits, end_here, !why.empty(), why);
      }
      failed = failed || failed_this_tick;
      if (distributed) {
        // End-of-tick barrier: every remote actor has had its turn.
        for (std::size_t i = 0; i < nodes.size(); ++i) {
          if (nodes[i].local) continue;
          const int node = int(i);
          wait([&] { return done[node].count(k) > 0; },
               "actor '" + nodes[i].spec->name + "' (group " + graph.group_of(nodes[i].spec->name) + ") to finish tick " +
                   std::to_string(k));
          const DoneRecord& r = done[node][k];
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
    in_episode = false;
    if (!conflict.empty() && !failed) {
      failed = true;
      error = conflict;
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
  for (const auto& out : impl_->dds_outputs) {
    for (;;) {
      // In a deployed run, the readers of the agreed processes themselves: an
      // outsider's reader must not stand in for a peer's, whose first samples
      // would then be lost.
      bool ready = true;
      if (impl_->agreement && !out.reader_groups.empty()) {
        for (const auto& g : out.reader_groups) ready = ready && impl_->agreement->matched_by(g, out.writer.get());
      } else {
        dds_publication_matched_status_t st;
        ready = dds_get_publication_matched_status(out.writer.get(), &st) == DDS_RETCODE_OK &&
                int(st.current_count) >= out.expected_readers;
      }
      if (ready) break;
      if (std::chrono::steady_clock::now() > deadline)
        throw PeerLost("no reader appeared for DDS topic " + out.name + " within " +
                       std::to_string(timeout.count() / 1000) + " s: is every deploy group running?");
      if (impl_->agreement) impl_->agreement->check_peers();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
}

void Pipeline::set_episode_plan(std::vector<std::uint64_t> episode_ids) {
  impl_->plan = std::move(episode_ids);
  impl_->plan_next = 0;
}

void Pipeline::join_run(RunAgreement* agreement) {
  impl_->agreement = agreement;
  impl_->open_readers();
}

std::map<std::string, std::uint64_t> Pipeline::foreign() const { return impl_->foreign; }

std::map<std::string, std::pair<double, std::string>> Pipeline::blocked_writes() const {
  std::map<std::string, std::pair<double, std::string>> out;
  for (const auto& [topic, b] : impl_->blocked_writes) out[topic] = {b.seconds, b.readers};
  return out;
}

std::map<std::string, std::uint64_t> Pipeline::ignored() const {
  return impl_->ignored;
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
