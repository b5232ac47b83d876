// Agreement of the processes of one deployed run, before its first episode.
// Each process announces a fresh nonce, its deploy group and every setting
// that changes results (the graph, the episode list, the seed, the pipeline
// count, ...), and waits until every other group has announced the same
// settings and has read its claim (the claim lists the nonces it has read). A process whose settings differ is refused with the setting and
// both values; a second process for a group (a second run started with the
// same --run-id) is refused too, so two runs are never mixed.
//
// Topic: fn_<run>_announce, type fn::RunAnnounce (framework.idl), reliable,
// transient-local, keep-last 1 per nonce, so that a process starting late
// still sees every earlier claim.
//
// After the agreement, the claims are also who is who and who is alive:
// - each group is the DDS participant whose writer published its claim, and a
//   pipeline accepts data and lockstep records only from the writers of that
//   participant (writes_for);
// - the claim's writer has automatic liveliness with a 3 s lease, kept up by
//   DDS itself, so a killed, hung or cut-off process is noticed within the
//   lease (check_peers), and no sample written by anyone else can hide it.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "feudalnav/framework/actor.hpp"
#include "feudalnav/framework/graph.hpp"

// Cyclone's types, declared here so this header does not need <dds/dds.h>.
struct dds_liveliness_changed_status;
struct dds_builtintopic_guid;

namespace fn {

class DdsContext;  // dds_transport.hpp

/// Thrown when the processes of a run disagree or a run id is taken.
struct RunRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Settings that change a run's results, as (name, value), in the order they
/// are compared: the first difference is the one reported.
using RunSettings = std::vector<std::pair<std::string, std::string>>;

/// Digest (16 hex digits) of what a graph computes: mode, max_ticks,
/// plugins, actors with their types, parameters (as given, `--set` applied;
/// a parameter naming a file adds the file's contents, so different model
/// weights under one name differ) and clocks, connections with delay, queue
/// and QoS, and the deploy groups. Not the file name or source positions.
std::string graph_digest(const GraphSpec& graph);

/// Digest (16 hex digits) of an episode list: ids, seeds and specs in order.
std::string episodes_digest(const std::vector<EpisodeInfo>& episodes);

/// One process's side of the agreement.
class RunAgreement {
 public:
  /// Publishes this process's claim on `group` (one of `groups`) of `run_id`.
  RunAgreement(DdsContext& dds, std::string run_id, std::string group, std::vector<std::string> groups,
               RunSettings settings);
  ~RunAgreement();
  RunAgreement(const RunAgreement&) = delete;
  RunAgreement& operator=(const RunAgreement&) = delete;

  /// Blocks until every other group has announced the same settings. Throws
  /// RunRefused on a difference or a second process for a group, PeerLost
  /// (dds_transport.hpp) when a group has not announced within `timeout`.
  void agree(std::chrono::milliseconds timeout);

  std::uint64_t nonce() const { return nonce_; }

  /// After agree(): throws PeerLost (dds_transport.hpp) when the process of an
  /// agreed group has gone: its claim is no longer alive (its liveliness
  /// lapsed, or it deleted its writer on exit) for longer than a short grace,
  /// which lets samples it wrote before exiting arrive; or when a claim is
  /// copied by another participant, naming both participants. Thread-safe.
  void check_peers();

  /// After agree(): whether the writer `publication` (a sample's
  /// publication_handle), matched by `reader`, belongs to the process that
  /// runs `group` in this run. Thread-safe; answers are cached per writer.
  bool writes_for(const std::string& group, std::int32_t reader, std::uint64_t publication);

  /// After agree(): the group whose process is `participant`, or "".
  /// Thread-safe.
  std::string group_of_participant(const ::dds_builtintopic_guid& participant);

  /// After agree(): whether a reader of the process that runs `group` matches
  /// `writer` (a dds_entity_t of this process). Thread-safe.
  bool matched_by(const std::string& group, std::int32_t writer);

  /// How long a claim's writer may be silent before DDS declares it not alive.
  static constexpr std::chrono::milliseconds kLease{3000};

 private:
  /// Writes this process's claim, listing the nonces it has heard (and
  /// refusal_, once refused).
  void publish_claim();
  /// Reads every claim so far into heard_ and acked_, and writes this claim
  /// again when heard_ grew; throws RunRefused on a conflict.
  void read_claims();
  /// Why a claim may not stand, naming the participants, or "": it is written
  /// by another participant than the one it is bound to (a copy), or it binds
  /// an agreed group to another participant than its owner.
  std::string claim_conflict(const std::string& group, const std::array<unsigned char, 16>& bound,
                             std::uint64_t publication);
  /// Why a claim for `group` may not stand because of where it was written, or
  /// "": its writer's DDS partition is not the group's name.
  std::string partition_conflict(const std::string& group, std::uint64_t publication);
  /// The participant of a writer on the announce topic, as discovery reports it
  /// (and its partitions into partition_of_).
  std::optional<std::array<unsigned char, 16>> writer_participant(std::uint64_t publication);
  /// Before a refusal is thrown: lets the other processes read this claim first.
  void linger_for_peers();
  /// After agree(), at most every 200 ms: throws PeerLost when a claim is
  /// written by another participant than the one it is bound to (a copy).
  void watch_claims();

  DdsContext& dds_;
  std::string run_id_, group_;
  std::vector<std::string> groups_;
  RunSettings settings_;
  std::string settings_text_;
  std::string refusal_;  ///< why this process was refused, once it was; written into its claim
  std::uint64_t nonce_;
  std::int32_t writer_ = 0, reader_ = 0;  // dds_entity_t
  std::array<unsigned char, 16> self_{};  ///< this process's participant GUID
  std::map<std::uint64_t, std::array<unsigned char, 16>> participant_of_;  ///< claim writer -> its participant
  std::map<std::uint64_t, std::string> partition_of_;  ///< claim writer -> its DDS partitions, comma-separated
  std::chrono::steady_clock::time_point last_watch_{};
  std::map<std::string, std::uint64_t> heard_;  ///< group -> nonce of its process
  std::size_t published_heard_ = 0;  ///< heard_.size() when this claim was last written
  std::set<std::string> acked_;  ///< groups whose process lists this process's nonce
  /// When every group was first heard and acknowledged; the agreement stands kSettle later.
  std::optional<std::chrono::steady_clock::time_point> settled_since_;
  static constexpr std::chrono::milliseconds kSettle{500};
  std::map<std::string, std::array<unsigned char, 16>> owner_;  ///< group -> GUID of its participant
  std::map<std::string, std::uint64_t> claim_writer_;  ///< group -> its claim's writer, as reader_ knows it
  std::mutex mutex_;  ///< guards writer_group_ and gone_since_, for the pipelines' threads
  std::map<std::pair<std::int32_t, std::uint64_t>, std::string> writer_group_;  ///< (reader, writer) -> group, "" if none
  std::map<std::string, std::chrono::steady_clock::time_point> gone_since_;
  /// Agreed groups whose process was refused after all (its claim says why),
  /// found by watch_claims; check_peers reports them at once.
  std::map<std::string, std::string> peer_refused_;
  /// Writers on the announce topic that DDS reports alive (true) or not (false),
  /// set from DDS's liveliness-changed listener; its own lock, never held over a DDS call.
  std::mutex liveliness_mutex_;
  std::map<std::uint64_t, bool> writer_alive_;
  /// The reader's topic filter: keeps at most kMaxClaims nonces (counting in
  /// flooded_ the claims dropped past them). Called by DDS, any thread.
  static bool admit(const void* sample, void* self);
  std::int32_t reader_topic_ = 0;  // dds_entity_t
  std::mutex admitted_mutex_;  ///< guards admitted_ and flooded_
  std::set<std::uint64_t> admitted_;
  std::uint64_t flooded_ = 0;
  static void on_liveliness_changed(std::int32_t reader, const ::dds_liveliness_changed_status status, void* self);
};

}  // namespace fn
