// Which DDS samples a pipeline keeps, and what it counts of the rest: shared
// by its channel readers (dds_channel_reader.hpp) and its lockstep control
// records (lockstep_control.hpp). Private to the framework.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "framework.h"  // fn_Stamp

namespace fn {

/// The episode a pipeline is in and the one it runs next.
struct EpisodeWindow {
  /// How far ahead of the pipeline's tick a peer can be in lockstep, with room to spare.
  static constexpr std::uint32_t kMaxTicksAhead = 16;

  bool in_episode = false;
  std::uint64_t current_episode = 0;
  std::uint32_t tick = 0;
  /// Episode ids the pipeline runs, in order (set by the executor of a
  /// deployed run), and the index of the next one to start: samples are kept
  /// only for the current episode and that next one, so a flood of others
  /// cannot pile up.
  std::vector<std::uint64_t> plan;
  std::size_t plan_next = 0;

  /// A finished episode's sample: late, harmless, dropped uncounted.
  bool late(const fn_Stamp& st) const { return in_episode && st.episode < current_episode; }

  /// Whether a sample stamped `st` can be for this pipeline: its current
  /// episode near its tick, or the next episode of its plan near its start.
  bool wanted(const fn_Stamp& st) const {
    if (in_episode && st.episode == current_episode) return st.tick <= tick + kMaxTicksAhead;
    if (plan.empty()) return !in_episode || st.episode > current_episode;  // no plan: any later episode
    return plan_next < plan.size() && st.episode == plan[plan_next] && st.tick <= kMaxTicksAhead;
  }
};

/// What a pipeline dropped on arrival, per channel ("control" for lockstep
/// records), and the first conflict of the episode.
struct ArrivalCounts {
  /// For episodes the pipeline does not run next, or ticks far ahead of its own.
  std::map<std::string, std::uint64_t> ignored;
  /// Written by no process of the run.
  std::map<std::string, std::uint64_t> foreign;
  /// A second sample or record for a tick: fails the episode.
  std::string conflict;
  void conflict_once(const std::string& why) {
    if (conflict.empty()) conflict = why;
  }
};

}  // namespace fn
