// The lockstep records of a pipeline: after each actor's turn at a tick, which
// of its outputs it wrote, and whether it ended or failed the episode. Local
// actors' records are kept here; in a deployed run each is also published on
// the run's control topic (fn::ActorDone), and the other processes' records
// are read from it, so that a consumer waits for exactly the samples written
// and every process waits for every other at the end of a tick. Private to the
// framework.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dds_channel_writer.hpp"
#include "episode_window.hpp"
#include "feudalnav/framework/graph.hpp"

namespace fn {

class RunAgreement;

/// One actor's turn at one tick.
struct DoneRecord {
  std::uint64_t bits = 0;  ///< outputs written, by index
  bool end = false, failed = false;
  std::string error;
};

class LockstepControl {
 public:
  /// Records for the actors of `graph`, by their index in it; `local[i]`
  /// says whether actor i runs in this process.
  LockstepControl(const GraphSpec& graph, std::vector<bool> local);

  /// A deployed run: publishes this process's records on `topic` (reliable,
  /// keep-all, in the DDS partition of `group`), read by every other group.
  void publish(DdsContext& dds, const std::string& topic, const std::string& group);
  /// Opens the reader of the other processes' records, attached to `waitset`.
  void open(DdsContext& dds, dds_entity_t waitset);

  /// Takes the records that have arrived: the current episode's are kept,
  /// the next ones' held until it begins, others dropped and counted.
  void take(RunAgreement* agreement, const EpisodeWindow& window, ArrivalCounts& counts);

  /// A new episode: forgets the last one's records and applies those that
  /// came early for this one.
  void begin_episode(std::uint64_t episode, ArrivalCounts& counts);

  /// Keeps a local actor's record and, in a deployed run, publishes it.
  void record(int actor, std::uint64_t episode, std::uint32_t tick, DoneRecord r, WriteWait& wait);

  /// Actor `actor`'s record at `tick`, if it has arrived.
  const DoneRecord* find(int actor, std::uint32_t tick) const;

  bool deployed() const { return writer_ != nullptr; }
  DdsChannelWriter* writer() { return writer_.get(); }
  const std::string& topic() const { return topic_; }

 private:
  /// Keeps another process's record; a second one for an (actor, tick) is a conflict.
  void apply(const fn_ActorDone& d, ArrivalCounts& counts);

  const GraphSpec& graph_;
  std::vector<bool> local_;
  std::map<std::string, int> index_;
  std::string topic_;
  std::unique_ptr<DdsChannelWriter> writer_;
  DdsEntity reader_;  ///< its read condition goes with it
  std::map<int, std::map<std::uint32_t, DoneRecord>> done_;  ///< actor -> tick -> record (current episode)
  std::map<std::uint64_t, std::vector<std::shared_ptr<void>>> early_;  ///< records for later episodes
};

}  // namespace fn
