// A graph file, parsed: which actors, on which clocks, wired how, deployed
// where. Loading checks the file's structure; validate_graph() then checks it
// against the actor classes (types, ports, parameters, cycles, privileges)
// before anything runs. Every problem names file:line:column and a fix.
//
//   name: demo
//   mode: lockstep            # or free_running
//   max_ticks: 500
//   transport: inproc         # default for connections; or dds
//   actors:
//     source: {type: Counter, clock: {every: 1}, params: {start: 3}}
//     sink:   {type: Printer, clock: {on: value}}
//   connect:
//     - source.count -> sink.value
//     - {from: sink.echo, to: source.feedback, delay: 1, transport: dds, depth: 4, policy: drop_oldest,
//        qos: {reliability: reliable, history: keep_last, depth: 8}}
//   deploy: {left: [source], right: [sink]}
//   plugins: [libmy_actors.so]
//
// A graph can extend another and change what differs (docs/FRAMEWORK.md, "Graphs that extend
// another"); every key above then applies over the base's:
//
//   extends: ../feudalnav.yaml         # relative to this file
//   name: glimpse
//   set: {mlm.steer_confidence: 0.3}   # ACTOR.PARAM: value, added or replaced
//   unset: [worker.stop_rule]          # parameters back to the type's default
//   remove: [hlm]                      # actors, with every connection to or from them
//   disconnect: [sim.rgb -> mlm.rgb]   # connections
//   actors: {mlm: {type: DepthWaypoint, clock: {every: 2}}}   # added, or replaced whole in place
//   connect: [sim.depth -> mlm.depth]  # added
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "feudalnav/framework/diagnostic.hpp"
#include "feudalnav/framework/param.hpp"
#include "feudalnav/framework/port.hpp"

namespace fn {

/// When an actor fires. Lockstep: every `every` ticks starting at `offset`, or
/// `on` an input (whenever it received a message this tick). Free-running: at
/// `hz` on the wall clock (or on an input).
struct ClockSpec {
  int every = 1;
  int offset = 0;
  std::string on;
  double hz = 0.0;
  SourceLocation where;
  bool written = false;  ///< false: the actor type's own clock applies, if it declares one (ActorClass::clock)
};

/// DDS QoS of a channel.
struct QosSpec {
  bool reliable = true;
  bool keep_all = true;
  int history_depth = 1;
  bool ignore_local = false;  ///< a reader that ignores writers of its own participant
};

struct PortRef {
  std::string actor, port;
  SourceLocation where;
  std::string str() const { return actor + "." + port; }
};

struct ConnectionSpec {
  PortRef from, to;
  int delay = 0;                   ///< ticks between write and delivery (breaks cycles)
  std::string transport;           ///< "inproc" or "dds"
  std::size_t depth = 8;           ///< consumer queue length
  QueuePolicy policy = QueuePolicy::DropOldest;
  QosSpec qos;
  SourceLocation where;
};

struct ActorSpec {
  std::string name, type;
  std::map<std::string, ParamValue> params;
  ClockSpec clock;
  std::optional<bool> agent;  ///< overrides the class's is_agent()
  SourceLocation where, type_where;
};

struct GraphSpec {
  std::string name;
  std::string file;
  /// The files the graph was read from: `file` first, then each graph it extends, in turn.
  std::vector<std::string> sources;
  std::string mode = "lockstep";  ///< "lockstep" or "free_running"
  int max_ticks = 1000;
  std::string transport = "inproc";
  std::vector<ActorSpec> actors;
  std::vector<ConnectionSpec> connections;
  std::map<std::string, std::vector<std::string>> deploy;  ///< group -> actor names
  std::vector<std::string> plugins;
  std::vector<SourceLocation> plugins_where;  ///< where each plugin is named, for its load error
  SourceLocation deploy_where;
  /// `security:` of the graph file: the DDS Security directory of a deployment
  /// (dds_security.hpp), resolved against the graph file's folder; "" = none.
  std::string security_dir;

  const ActorSpec* find_actor(const std::string& name) const;
  /// The deploy group of an actor; actors in no group belong to "main".
  std::string group_of(const std::string& actor) const;
  /// All group names ("main" included when some actor is in no group).
  std::vector<std::string> groups() const;
};

/// Parses a graph file; throws GraphError (with every structural problem found).
GraphSpec load_graph_file(const std::string& path);
/// Parses graph text; `file` names it in diagnostics.
GraphSpec parse_graph(const std::string& text, const std::string& file);

/// Why `name` cannot name a deploy group or a security identity, or "" when it
/// can. Such names become file names (`DIR/<name>.key`), certificate subjects
/// and topic names, so they are 1-64 letters, digits, '_' and '-', not
/// starting with '-' (no path, no quote, no space, no control character).
std::string identity_name_problem(const std::string& name);

/// `text` for a message: printable ASCII as it is, anything else as \xNN,
/// cut to `limit` characters (so a hostile name cannot reorder or hide text).
std::string printable(const std::string& text, std::size_t limit = 80);

class Actor;
/// An instance of `spec`'s actor type, named, with the graph's parameters assigned (unless
/// `assign_params` is false): the one way the validator, the pipeline and the free runner
/// build an actor. A problem (unknown type or parameter, a bad value) is appended to
/// `problems`, or thrown as GraphError when `problems` is null; an unknown type gives null.
std::unique_ptr<Actor> instantiate(const ActorSpec& spec, std::vector<Diagnostic>* problems = nullptr,
                                   bool assign_params = true);

/// Checks the graph against the registered actor classes; throws GraphError
/// listing every problem. Loads the graph's plugins first.
void validate_graph(const GraphSpec& graph);

/// The actors of `graph` that read ground truth, directly or through what
/// other actors compute from it, privileged sinks (judges) left out: empty
/// for an agent that sees only what its camera sees. Unknown actor types are
/// skipped (validate_graph reports them).
std::vector<std::string> ground_truth_readers(const GraphSpec& graph);

/// Actor indices in firing order within a tick: a topological order of the
/// delay-0 connections, ties broken by declaration order. Throws GraphError on
/// a cycle with no delay.
std::vector<int> firing_order(const GraphSpec& graph);

/// Graphviz DOT text of the graph (actors, clocks, channels, groups).
std::string to_dot(const GraphSpec& graph);

}  // namespace fn
