// A pipeline's DDS reader for one channel whose producer runs in another
// process (or on a `transport: dds` connection): samples are kept by (episode,
// tick) until the consumer's turn, then delivered to its mailbox. Samples from
// writers outside the run, for episodes the pipeline does not run next, or
// second samples for a tick are dropped and counted. Private to the framework.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>

#include "episode_window.hpp"
#include "feudalnav/framework/dds_transport.hpp"
#include "feudalnav/framework/graph.hpp"
#include "feudalnav/framework/port.hpp"

namespace fn {

class RunAgreement;

using TickKey = std::pair<std::uint64_t, std::uint32_t>;  ///< (episode, tick)

class DdsChannelReader {
 public:
  /// The channel `spec`, whose producer's output has index `output_index` and
  /// is written by the process of `producer_group`, delivered into `mailbox`.
  DdsChannelReader(const ConnectionSpec& spec, int producer, int output_index, std::string producer_group,
                   const MessageType& type, dds_entity_t topic, std::shared_ptr<InputMailbox> mailbox);

  /// Creates the reader and attaches its read condition to `waitset`.
  void open(DdsContext& dds, dds_entity_t waitset);

  /// Takes every sample that has arrived into the pipeline's keep.
  void take(RunAgreement* agreement, const EpisodeWindow& window, ArrivalCounts& counts);

  /// Whether the sample for `key` has arrived (or was rejected).
  bool arrived(const TickKey& key) const { return received_.count(key) > 0 || rejected_.count(key) > 0; }

  /// Delivers the sample for `key` to the mailbox; throws when it was rejected.
  void deliver(const TickKey& key);

  /// A new episode: forgets what was delivered and every earlier episode's samples.
  void begin_episode(std::uint64_t episode);

  const ConnectionSpec& spec() const { return *spec_; }
  int producer() const { return producer_; }
  int output_index() const { return output_index_; }
  /// "camera.frame -> consumer.frame".
  std::string name() const { return spec_->from.str() + " -> " + spec_->to.str(); }

 private:
  const ConnectionSpec* spec_;
  int producer_, output_index_;
  std::string producer_group_;
  const MessageType* type_;
  dds_entity_t topic_;
  DdsEntity reader_;  ///< its read condition goes with it
  std::shared_ptr<InputMailbox> mailbox_;
  std::map<TickKey, std::shared_ptr<const void>> received_;
  std::map<TickKey, std::string> rejected_;
  std::set<std::uint32_t> consumed_;  ///< ticks of the current episode already delivered
};

}  // namespace fn
