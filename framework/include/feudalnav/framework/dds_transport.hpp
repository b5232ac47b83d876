// The DDS side of channels: one Cyclone participant per process, a topic per
// channel, and liveness of the other processes of a deployed graph.
//
// Topic names (each part made DDS-safe by topic_safe):
//   fn_<run>_p<pipeline>_<from>_<port>_to_<to>_<port>   one per data connection
//   fn_<run>_p<pipeline>_control                        lockstep control
//   fn_<run>_heartbeat                                  liveness
//   fn_<run>_announce                                   run agreement (run_agreement.hpp)
//   fn_tap_<run>_<actor>_<port>                         taps
// `run` is the run id shared by every process of one run (default: the graph
// name); <pipeline> is the pipeline index an episode runs on, which depends on
// the pipeline count (default: the machine's cores), so every process of a
// run must be given the same --pipelines.
#pragma once

#include <dds/dds.h>

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "feudalnav/framework/graph.hpp"
#include "feudalnav/framework/message.hpp"

namespace fn {

/// Thrown when a peer process of a deployed graph stops answering.
struct PeerLost : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The error for deploy groups (`missing`, comma-separated) of `run_id` that no
/// process has come up for within `timeout`.
PeerLost groups_not_seen(const std::string& missing, const std::string& run_id, std::chrono::milliseconds timeout);

/// Makes a string safe for a DDS topic name.
std::string topic_safe(const std::string& s);

/// A process's DDS participant and topics.
class DdsContext {
 public:
  explicit DdsContext(int domain = 0);
  ~DdsContext();
  DdsContext(const DdsContext&) = delete;
  DdsContext& operator=(const DdsContext&) = delete;

  dds_entity_t participant() const { return participant_; }
  /// The topic `name` of `type`, created once.
  dds_entity_t topic(const MessageType& type, const std::string& name);
  dds_entity_t topic(const dds_topic_descriptor_t* desc, const std::string& name);
  /// A writer or reader with the channel's QoS.
  dds_entity_t writer(dds_entity_t topic, const QosSpec& qos);
  dds_entity_t reader(dds_entity_t topic, const QosSpec& qos);

 private:
  dds_entity_t participant_;
  std::mutex mutex_;
  std::map<std::string, dds_entity_t> topics_;
};

/// Takes every available sample from `reader` into fresh messages of `type`.
/// Samples failing the type's validator are not returned: each is counted in
/// `rejected` and described in `last_rejection`.
struct TakenSample {
  std::shared_ptr<void> message;
  bool valid = true;
  std::string why;  ///< for invalid samples
};
std::vector<TakenSample> take_all(dds_entity_t reader, const MessageType& type);

/// Publishes this process's heartbeat and watches the other groups'.
class Liveness {
 public:
  /// `groups`: every group of the run; `self`: ours. Starts a heartbeat thread.
  Liveness(DdsContext& dds, std::string run_id, std::string self, std::vector<std::string> groups,
           std::chrono::milliseconds period = std::chrono::milliseconds(250),
           std::chrono::milliseconds lease = std::chrono::milliseconds(3000));
  ~Liveness();
  /// Blocks until every other group has been heard from; throws PeerLost after `timeout`.
  void wait_for_peers(std::chrono::milliseconds timeout);
  /// Throws PeerLost if a group that was heard has been silent for longer than the lease.
  void check() const;

 private:
  void poll() const;
  void beat();
  DdsContext& dds_;
  std::string run_id_, self_;
  std::vector<std::string> groups_;
  std::chrono::milliseconds period_, lease_;
  dds_entity_t writer_ = 0, reader_ = 0;
  mutable std::mutex mutex_;
  mutable std::map<std::string, std::chrono::steady_clock::time_point> last_heard_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace fn
