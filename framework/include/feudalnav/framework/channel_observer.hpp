// Watching a run's channels without taking part in it: a recording, a live
// Foxglove connection, the monitor page. An observer sees every message that
// an actor of this process writes, on the thread of the pipeline that ran the
// actor, right after the write. It must be quick and thread-safe, must not
// block (queue and drop instead), and must never change the message, which
// the run's actors share: observing never changes a run's results.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "feudalnav/framework/message.hpp"

namespace fn {

class ChannelObserver {
 public:
  virtual ~ChannelObserver() = default;
  /// `pipeline`: the writing pipeline's index (0..K-1); `channel`: "actor.port".
  virtual void on_message(std::uint32_t pipeline, const std::string& channel, const MessageType& type,
                          const std::shared_ptr<const void>& message) = 0;
};

}  // namespace fn
