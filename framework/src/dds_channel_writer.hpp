// A pipeline's DDS writer for one topic (a channel to another process, or its
// lockstep control records): reliable writes that wait while a reader's queue
// is full, and fail the run, naming the readers, once a reader keeps them
// waiting too long. Private to the framework.
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "feudalnav/framework/dds_transport.hpp"

namespace fn {

class RunAgreement;

/// What the writes of one pipeline share while they wait.
struct WriteWait {
  RunAgreement* agreement = nullptr;  ///< set once a deployed run has agreed
  std::chrono::milliseconds peer_timeout{30000};
  /// Time this episode's writes have taken, over all topics.
  std::chrono::steady_clock::duration blocked_in_episode{};
  /// Takes what has arrived: the full queue may be this process's own reader.
  std::function<void()> poll;
};

class DdsChannelWriter {
 public:
  /// Owns `writer` on `topic`; `reader_groups` are the deploy groups whose
  /// processes read it (none: `expected_readers` readers of any process).
  DdsChannelWriter(dds_entity_t writer, std::string topic, int expected_readers, std::vector<std::string> reader_groups);

  /// A reliable write that waits while a reader's queue is full, but notices
  /// a dead peer, and gives up (PeerLost) once the episode's writes have been
  /// blocked for the peer timeout: a reader that never takes its samples (an
  /// outside program, a stuck process) fails the run, named, instead of
  /// stalling or crawling it. Cyclone lets such a writer through now and then,
  /// after a wait, so every write's time is summed; an episode's unblocked
  /// writes take milliseconds.
  void write(const void* sample, WriteWait& wait);

  /// Whether the readers this writer needs are matched (in a deployed run,
  /// those of the agreed processes themselves: an outsider's reader must not
  /// stand in for a peer's, whose first samples would then be lost).
  bool readers_ready(RunAgreement* agreement) const;

  dds_entity_t entity() const { return writer_.get(); }
  const std::string& topic() const { return topic_; }
  /// Seconds writes waited for readers, and the readers matched then.
  double blocked_seconds() const { return blocked_seconds_; }
  const std::string& blocked_readers() const { return blocked_readers_; }

 private:
  /// The readers matched now, by participant and, in a deployed run, whose
  /// they are: a group's process, or a participant outside the run.
  std::string stalled_readers(RunAgreement* agreement) const;

  DdsEntity writer_;
  std::string topic_;
  int expected_readers_;
  std::vector<std::string> reader_groups_;
  double blocked_seconds_ = 0;
  std::string blocked_readers_;
};

}  // namespace fn
