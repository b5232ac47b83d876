// Agreement of the processes of one deployed run, before its first episode.
// Each process announces a fresh nonce, its deploy group and every setting
// that changes results (the graph, the episode list, the seed, the pipeline
// count, ...), and waits until every other group has announced the same
// settings. A process whose settings differ is refused with the setting and
// both values; a second process for a group (a second run started with the
// same --run-id) is refused too, so two runs are never mixed.
//
// Topic: fn_<run>_announce, type fn::RunAnnounce (framework.idl), reliable,
// transient-local, keep-last 1 per nonce, so that a process starting late
// still sees every earlier claim.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "feudalnav/framework/actor.hpp"
#include "feudalnav/framework/graph.hpp"

namespace fn {

class DdsContext;  // dds_transport.hpp

/// Thrown when the processes of a run disagree or a run id is taken.
struct RunRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Settings that change a run's results, as (name, value), in the order they
/// are compared: the first difference is the one reported.
using RunSettings = std::vector<std::pair<std::string, std::string>>;

/// Digest (16 hex digits) of what a graph computes: mode, actors with their
/// types, parameters and clocks, connections with delay, queue and QoS, and
/// the deploy groups. Not the file name or source positions.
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

 private:
  /// Reads every claim so far into heard_; throws RunRefused on a conflict.
  void read_claims();

  DdsContext& dds_;
  std::string run_id_, group_;
  std::vector<std::string> groups_;
  RunSettings settings_;
  std::string settings_text_;
  std::uint64_t nonce_;
  std::int32_t writer_ = 0, reader_ = 0;  // dds_entity_t
  std::map<std::string, std::uint64_t> heard_;  ///< group -> nonce of its process
};

}  // namespace fn
