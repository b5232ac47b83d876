// Actors: the units of a graph. An actor declares typed ports and parameters
// as members (port.hpp, param.hpp) and implements a lifecycle:
//
//   configure(resources)  once per pipeline, after parameters are set
//   reset(episode)        at the start of every episode
//   fire(context)         on its clock (every N ticks, or on an input)
//   close()               once, at shutdown
//
// An actor never sees threads, transports or other pipelines. Randomness comes
// from context.rng(), seeded from the episode seed and the actor's name, so
// that a seed fixes a run whatever the placement.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "feudalnav/framework/param.hpp"
#include "feudalnav/framework/port.hpp"
#include "feudalnav/framework/resources.hpp"

namespace fn {

/// What an episode is: an id, a seed, and an opaque spec that the graph's
/// actors interpret (a scene and start pose for a simulator, say).
struct EpisodeInfo {
  std::uint64_t id = 0;
  std::uint64_t seed = 0;
  std::string spec;
  std::uint32_t pipeline = 0;
};

/// Handed to fire(): logical time, episode control, results, randomness.
class FireContext {
 public:
  FireContext(const EpisodeInfo& episode, std::uint32_t tick, std::mt19937_64& rng)
      : episode_(episode), tick_(tick), rng_(rng) {}
  std::uint32_t tick() const { return tick_; }
  const EpisodeInfo& episode() const { return episode_; }
  std::mt19937_64& rng() { return rng_; }
  /// Ends the episode after the current tick (every actor scheduled for this tick still fires).
  void end_episode(std::string reason = "done") {
    end_requested_ = true;
    end_reason_ = std::move(reason);
  }
  /// Records a named result of the episode (written to the results file).
  void report(const std::string& key, double value) { numbers_[key] = value; }
  void report(const std::string& key, const std::string& value) { texts_[key] = value; }

  bool end_requested() const { return end_requested_; }
  const std::string& end_reason() const { return end_reason_; }
  const std::map<std::string, double>& numbers() const { return numbers_; }
  const std::map<std::string, std::string>& texts() const { return texts_; }

 private:
  const EpisodeInfo& episode_;
  std::uint32_t tick_;
  std::mt19937_64& rng_;
  bool end_requested_ = false;
  std::string end_reason_;
  std::map<std::string, double> numbers_;
  std::map<std::string, std::string> texts_;
};

class Actor {
 public:
  Actor() = default;
  virtual ~Actor() = default;
  Actor(const Actor&) = delete;
  Actor& operator=(const Actor&) = delete;

  /// Called once per pipeline after parameters are assigned; load models here
  /// (through `resources`, so pipelines share them). Throw to refuse.
  virtual void configure(Resources& resources) { (void)resources; }
  /// Called at the start of each episode.
  virtual void reset(const EpisodeInfo& episode) { (void)episode; }
  /// Called on the actor's clock. Throwing fails the episode (not the run).
  virtual void fire(FireContext& context) = 0;
  /// Called once at shutdown.
  virtual void close() {}

  /// True if this actor is part of the agent: it may not read privileged
  /// channels, nor anything computed from one (a graph's `agent: true` marks
  /// any actor so; `agent: false` cannot unmark an agent type).
  virtual bool is_agent() const { return false; }
  /// True for a privileged sink: an actor that may read ground truth and
  /// whose outputs carry none of it (a judge scores episodes; nothing it writes
  /// steers the agent). Any other actor's outputs computed from a privileged
  /// input are privileged too.
  virtual bool is_privileged_sink() const { return false; }

  const std::vector<InputBase*>& inputs() const { return inputs_; }
  const std::vector<OutputBase*>& outputs() const { return outputs_; }
  const std::vector<ParamBase*>& params() const { return params_; }
  InputBase* find_input(const std::string& name) const;
  OutputBase* find_output(const std::string& name) const;
  ParamBase* find_param(const std::string& name) const;

  /// Instance name in the graph (set by the pipeline).
  const std::string& name() const { return name_; }
  void set_name(std::string n) { name_ = std::move(n); }

  // Framework internals: registration by members and the stamp of writes.
  void add_input(InputBase* p) { inputs_.push_back(p); }
  void add_output(OutputBase* p) { outputs_.push_back(p); }
  void add_param(ParamBase* p) { params_.push_back(p); }
  fn_Stamp current_stamp{};
  std::uint64_t outputs_written = 0;  ///< bit per output written during the current firing

 private:
  std::string name_;
  std::vector<InputBase*> inputs_;
  std::vector<OutputBase*> outputs_;
  std::vector<ParamBase*> params_;
};

}  // namespace fn
