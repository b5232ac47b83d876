// A pipeline: one instance of a graph (or of one deploy group of it) that runs
// one episode at a time in lockstep.
//
// Within a tick, actors fire in a fixed topological order of the delay-0
// connections (firing_order()); a connection with `delay: d` delivers at tick
// k + d what was written at tick k. Inputs hold their latest message across
// ticks. Results therefore depend only on the graph, the episode and its seed,
// never on threads, pipelines or processes.
//
// Across processes the same order is kept: after each actor's turn its group
// announces which outputs it wrote (fn_ActorDone), consumers wait for exactly
// those samples, and every group waits for every other at the end of a tick.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <utility>
#include <memory>
#include <string>
#include <vector>

#include "feudalnav/framework/actor.hpp"
#include "feudalnav/framework/graph.hpp"
#include "feudalnav/framework/replay.hpp"
#include "feudalnav/framework/resources.hpp"

namespace fn {

class DdsContext;
class RunAgreement;
class ChannelObserver;

/// The outcome of one episode.
struct EpisodeResult {
  EpisodeInfo episode;
  std::string status = "ok";  ///< "ok" or "failed"
  std::string error;          ///< why it failed
  std::string end_reason;     ///< what ended it ("max_ticks", or the actor's reason)
  std::uint32_t ticks = 0;
  std::string group;          ///< deploy group that produced this result ("" = whole graph)
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> texts;
  /// Per channel ("actor.port"): FNV-1a over the CDR bytes of every message
  /// written this episode, when digests are on. Equal digests = bit-identical.
  std::map<std::string, std::uint64_t> digests;
  std::map<std::string, std::uint64_t> message_counts;
  double wall_seconds = 0.0;
  /// One JSON object on one line.
  std::string to_json() const;
};

struct PipelineOptions {
  std::string group;                 ///< deploy group to run; "" = every actor
  std::string run_id;                ///< shared by the processes of a run
  bool digest = false;               ///< compute per-channel digests
  /// Report each actor's CPU seconds ("cpu_seconds.<actor>") and the
  /// episode thread's ("cpu_seconds.episode": actors + framework) in the result.
  bool profile = false;
  bool taps = false;                 ///< publish outputs on tap topics when a tap listens
  std::chrono::milliseconds peer_timeout{30000};
  /// See every local output (recordings, live views); never change results.
  std::vector<ChannelObserver*> observers;
  ReplaySpec replay;                 ///< actors replaced by a recording (none by default)
};

class Pipeline {
 public:
  /// Instantiates, parameterises, configures and wires the actors of
  /// `options.group`. `dds` may be null when the graph needs no DDS.
  Pipeline(const GraphSpec& graph, std::uint32_t index, Resources& resources, DdsContext* dds,
           PipelineOptions options);
  ~Pipeline();
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  /// Runs one episode to its end. Actor exceptions fail the episode (recorded
  /// in the result); PeerLost propagates.
  EpisodeResult run_episode(const EpisodeInfo& episode);
  /// Waits until every DDS writer of this pipeline sees its readers (so no
  /// first sample is lost); throws PeerLost after the timeout.
  void wait_for_readers(std::chrono::milliseconds timeout);
  std::uint32_t index() const { return index_; }
  /// Messages dropped by full queues, per channel, over the pipeline's life.
  std::map<std::string, std::uint64_t> dropped() const;
  /// In a deployed run: the ids of the episodes this pipeline will run, in
  /// order. DDS samples are then kept only for the current episode (up to 16
  /// ticks ahead) and the next one of the plan; others are dropped on arrival
  /// and counted in ignored(), so that a flood leaves memory flat.
  void set_episode_plan(std::vector<std::uint64_t> episode_ids);
  /// In a deployed run, once its processes have agreed: opens the pipeline's
  /// DDS readers (before, a process that is then refused would hold reliable
  /// readers on the run's topics that take nothing, and block the run's
  /// writers). A DDS sample or lockstep record is then accepted only from the
  /// process of the deploy group that writes it (others are dropped and
  /// counted in foreign()), and waits notice a process that has gone. Not
  /// owned; outlives the episodes. Call before run_episode().
  void join_run(RunAgreement* agreement);
  /// DDS samples dropped on arrival, per channel ("control" for lockstep
  /// records), over the pipeline's life. Not thread-safe with run_episode().
  std::map<std::string, std::uint64_t> ignored() const;
  /// Per DDS topic this pipeline writes: the seconds its writes waited for
  /// readers' full queues (a slow or stalled reader), and the readers matched
  /// then, named as stalled_readers does. Not thread-safe with run_episode().
  std::map<std::string, std::pair<double, std::string>> blocked_writes() const;
  /// DDS samples dropped on arrival because no process of the run wrote them
  /// (an outside participant on the run's topics), per channel ("control" for
  /// lockstep records), over the pipeline's life. Not thread-safe with run_episode().
  std::map<std::string, std::uint64_t> foreign() const;

  struct Impl;

 private:
  std::uint32_t index_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fn
