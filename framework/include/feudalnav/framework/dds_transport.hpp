// The DDS side of channels: one Cyclone participant per process and a topic
// per channel. Liveness and the identity of a run's processes are the run
// agreement's (run_agreement.hpp).
//
// Topic names (each part made DDS-safe by topic_safe; docs/FRAMEWORK.md has
// their types and QoS):
//   fn_<run>_p<pipeline>_<from>_<port>_to_<to>_<port>   one per data connection
//   fn_<run>_p<pipeline>_control                        lockstep control
//   fn_<run>_announce                                   run agreement and liveliness
//   fn_tap_<run>_<actor>_<port>                         taps
// `run` is the run id shared by every process of one run (default: the graph
// name); <pipeline> is the pipeline index an episode runs on: episode i of the
// run's list runs on pipeline i mod the pipeline count, which the agreement
// makes the same in every process.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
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

/// A participant's GUID (16 bytes) in hex, as Cyclone's tools print it.
std::string guid_text(const dds_guid_t& guid);

/// Makes a string safe for a DDS topic name.
std::string topic_safe(const std::string& s);

/// The tap topic of output `actor`.`port` in run `run`: fn_tap_<run>_<actor>_<port>.
std::string tap_topic(const std::string& run, const std::string& actor, const std::string& port);

/// Owns one DDS entity (a reader, a writer, a condition, a waitset): deletes it, and the
/// entities below it, when it goes. Move-only; 0 is none.
class DdsEntity {
 public:
  DdsEntity() = default;
  /// Takes `entity` (a negative return code of a dds_create_* call is kept as none).
  explicit DdsEntity(dds_entity_t entity) : entity_(entity > 0 ? entity : 0) {}
  DdsEntity(DdsEntity&& other) noexcept : entity_(other.entity_) { other.entity_ = 0; }
  DdsEntity& operator=(DdsEntity&& other) noexcept {
    if (this != &other) reset(other.release());
    return *this;
  }
  DdsEntity(const DdsEntity&) = delete;
  DdsEntity& operator=(const DdsEntity&) = delete;
  ~DdsEntity() { reset(); }

  dds_entity_t get() const { return entity_; }
  explicit operator bool() const { return entity_ > 0; }
  /// Deletes the entity held, then holds `entity`.
  void reset(dds_entity_t entity = 0) {
    if (entity_ > 0) dds_delete(entity_);
    entity_ = entity > 0 ? entity : 0;
  }
  dds_entity_t release() {
    const dds_entity_t e = entity_;
    entity_ = 0;
    return e;
  }

 private:
  dds_entity_t entity_ = 0;
};

/// A process's DDS participant and topics.
class DdsContext {
 public:
  /// A participant on `domain`; `qos` (may be null) carries its properties,
  /// such as DDS Security's (security.hpp).
  explicit DdsContext(int domain = 0, const dds_qos_t* qos = nullptr);
  ~DdsContext();
  DdsContext(const DdsContext&) = delete;
  DdsContext& operator=(const DdsContext&) = delete;

  dds_entity_t participant() const { return participant_; }
  /// The topic `name` of `type`, created once.
  dds_entity_t topic(const MessageType& type, const std::string& name);
  dds_entity_t topic(const dds_topic_descriptor_t* desc, const std::string& name);
  /// A writer or reader with the channel's QoS, under `parent` (a publisher
  /// or subscriber below; 0: the participant, in the default partition).
  dds_entity_t writer(dds_entity_t topic, const QosSpec& qos, dds_entity_t parent = 0);
  dds_entity_t reader(dds_entity_t topic, const QosSpec& qos, dds_entity_t parent = 0);
  /// A publisher (writers in DDS partition `partition`) or a subscriber
  /// (readers in the partitions `partition` matches, "*": all, the default
  /// one too), made once per partition. A run's claims and lockstep records
  /// are written in the partition of the writer's deploy group, which DDS
  /// Security grants to that group's certificate alone.
  dds_entity_t publisher(const std::string& partition);
  dds_entity_t subscriber(const std::string& partition);

 private:
  int domain_;
  dds_entity_t participant_;
  std::mutex mutex_;
  std::map<std::string, dds_entity_t> topics_, publishers_, subscribers_;
  dds_entity_t partition_entity(std::map<std::string, dds_entity_t>& made, const std::string& partition, bool publisher);
};

/// Takes every available sample from `reader` into fresh messages of `type`.
/// Samples failing the type's validator are not returned: each is counted in
/// `rejected` and described in `last_rejection`.
struct TakenSample {
  std::shared_ptr<void> message;
  bool valid = true;
  std::string why;                       ///< for invalid samples
  dds_instance_handle_t publication = 0;  ///< the writer, as the reader knows it
};
std::vector<TakenSample> take_all(dds_entity_t reader, const MessageType& type);

}  // namespace fn
