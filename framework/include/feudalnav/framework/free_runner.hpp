// Free-running mode (a robot, not a benchmark): every actor on its own thread,
// firing at `clock.hz` on the wall clock or whenever its `clock.on` input
// receives a message; inputs are read as latest value (plus the bounded queue
// of what arrived since the last firing). The same actor code as lockstep.
// Results depend on timing here, by nature.
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <string>

#include "feudalnav/framework/actor.hpp"
#include "feudalnav/framework/graph.hpp"

namespace fn {

struct FreeRunResult {
  std::string status = "ok";  ///< "ok" or "failed"
  std::string error;
  std::string end_reason;     ///< "duration", or the reason an actor gave
  double wall_seconds = 0.0;
  std::map<std::string, std::uint64_t> firings;   ///< per actor
  std::map<std::string, std::uint64_t> received;  ///< per channel "a.x->b.y"
  std::map<std::string, std::uint64_t> dropped;   ///< per channel
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> texts;
};

/// Runs one episode of a free-running graph (in-process channels) until an
/// actor ends it or `duration` passes.
FreeRunResult run_free(const GraphSpec& graph, Resources& resources, const EpisodeInfo& episode,
                       std::chrono::milliseconds duration);

}  // namespace fn
