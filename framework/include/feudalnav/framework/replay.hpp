// Replaying a recording (recorder.hpp) into a graph, rosbag-style: chosen
// actors are replaced by stand-ins that write, at each tick, exactly what the
// recorded actor wrote at that tick of that episode. The rest of the graph
// runs for real, e.g. an agent re-run on recorded observations.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "feudalnav/framework/actor.hpp"

namespace fn {

/// A recording indexed for replay: channel -> (episode, tick) -> messages.
class ReplayIndex {
 public:
  /// Loads and validates a recording file (throws naming the file on error).
  static std::shared_ptr<const ReplayIndex> load(const std::string& path);
  /// Messages written on `channel` ("actor.port") at (episode, tick), oldest first.
  const std::vector<std::shared_ptr<const void>>* at(const std::string& channel, std::uint64_t episode,
                                                      std::uint32_t tick) const;
  /// The last tick recorded for `episode` on any channel of `actor`, or -1.
  long last_tick(const std::string& actor, std::uint64_t episode) const;
  /// Channels recorded for an actor.
  std::set<std::string> channels_of(const std::string& actor) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::map<std::string, std::map<std::pair<std::uint64_t, std::uint32_t>, std::vector<std::shared_ptr<const void>>>>
      messages_;
  std::map<std::string, std::map<std::uint64_t, std::uint32_t>> last_tick_;  // actor -> episode -> tick
};

/// What to replay: which actors to stand in for, from which recording.
struct ReplaySpec {
  std::shared_ptr<const ReplayIndex> recording;
  std::set<std::string> actors;
};

/// A stand-in with the same outputs as `original` (ports, types, privileges)
/// that writes the recorded messages and ends the episode when the recording
/// of that actor ends. Throws if the recording holds nothing of the actor.
std::unique_ptr<Actor> make_replay_actor(const Actor& original, const std::string& name,
                                         std::shared_ptr<const ReplayIndex> recording);

}  // namespace fn
