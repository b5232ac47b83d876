// Checks a parsed graph against the actor classes before anything runs.
#include <algorithm>
#include <iomanip>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "feudalnav/framework/graph.hpp"
#include "feudalnav/framework/registry.hpp"

namespace fn {
namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

/// "did you mean X?" or the list of choices.
std::string suggest(const std::string& wrong, const std::vector<std::string>& choices) {
  std::string best;
  std::size_t best_d = 1000;
  for (const auto& c : choices)
    if (std::size_t d = edit_distance(wrong, c); d < best_d) best_d = d, best = c;
  if (!best.empty() && best_d <= std::max<std::size_t>(2, wrong.size() / 3)) return "did you mean '" + best + "'?";
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  return choices.empty() ? "" : "choose one of: " + list;
}

template <class P>
std::vector<std::string> names_of(const std::vector<P*>& ports) {
  std::vector<std::string> out;
  for (auto* p : ports) out.push_back(p->name());
  return out;
}

/// How an actor comes to read ground truth: the channel it reads, the
/// privileged channel that is computed from, and the actor in between.
struct Taint {
  bool direct = false;       ///< it reads a privileged channel itself
  std::string channel;       ///< the channel it reads ("acc.sum")
  std::string source;        ///< the privileged channel at the start ("sim.ground_truth")
  std::string through;       ///< the actor whose output it reads
  SourceLocation where;      ///< the connection
};

/// Every actor that reads ground truth, directly or through other actors
/// (a fixed point over the connections, delays included). A privileged sink
/// (a judge) reads it and passes none on.
std::map<std::string, Taint> ground_truth_taint(const GraphSpec& g,
                                                const std::map<std::string, std::unique_ptr<Actor>>& instances) {
  std::map<std::string, Taint> taint;
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& c : g.connections) {
      const auto from = instances.find(c.from.actor), to = instances.find(c.to.actor);
      if (from == instances.end() || to == instances.end() || taint.count(c.to.actor)) continue;
      const OutputBase* out = from->second->find_output(c.from.port);
      if (!out) continue;
      Taint t;
      t.channel = c.from.str(), t.through = c.from.actor, t.where = c.where;
      if (out->privileged()) {
        t.direct = true, t.source = c.from.str();
      } else if (const auto up = taint.find(c.from.actor); up != taint.end() && !from->second->is_privileged_sink()) {
        t.source = up->second.source;
      } else {
        continue;
      }
      taint[c.to.actor] = t;
      changed = true;
    }
  }
  return taint;
}

}  // namespace

/// How to mend a family's type that could not be made.
static std::string family_fix(const std::string& type) {
  const ActorFamily* f = ActorRegistry::instance().family_of(type);
  return f ? f->summary : "";
}

std::unique_ptr<Actor> instantiate(const ActorSpec& a, std::vector<Diagnostic>* problems, bool assign_params) {
  std::vector<Diagnostic> local;
  std::vector<Diagnostic>& diags = problems ? *problems : local;
  const std::size_t before = diags.size();
  auto& registry = ActorRegistry::instance();
  const ActorClass* cls = nullptr;
  try {
    cls = registry.resolve(a.type, a.type_where.file);
  } catch (const std::exception& e) {  // a family's type that cannot be made: its own words
    diags.push_back({a.type_where, "actor '" + a.name + "': " + e.what(), family_fix(a.type)});
    if (!problems) throw GraphError(local);
    return nullptr;
  }
  if (!cls) {
    diags.push_back({a.type_where, "unknown actor type '" + a.type + "'",
                     a.type.rfind("python:", 0) == 0 ? "this feudalnav was built without Python actors (cmake -DFEUDALNAV_BUILD_PYTHON=ON, needs pybind11-dev)"
                                                     : suggest(a.type, registry.types())});
    if (!problems) throw GraphError(local);
    return nullptr;
  }
  std::unique_ptr<Actor> actor = cls->make();
  actor->set_name(a.name);
  if (assign_params)
    for (const auto& [key, value] : a.params) {
      ParamBase* p = actor->find_param(key);
      if (!p) {
        diags.push_back({value.where, "actor '" + a.name + "' (" + a.type + ") has no parameter '" + key + "'",
                         suggest(key, names_of(actor->params()))});
        continue;
      }
      if (std::string e = p->assign(value); !e.empty())
        diags.push_back({value.where, "parameter '" + key + "' of '" + a.name + "': " + e,
                         std::string(std::string("aeiou").find(p->type_name()[0]) != std::string::npos ? "give an " : "give a ") +
                             p->type_name() + (p->help().empty() ? "" : ": " + p->help())});
    }
  if (!problems && diags.size() > before) throw GraphError(local);
  return actor;
}

std::vector<std::string> ground_truth_readers(const GraphSpec& g) {
  std::map<std::string, std::unique_ptr<Actor>> instances;
  for (const auto& a : g.actors)
    if (ActorRegistry::instance().resolve(a.type, a.type_where.file)) instances[a.name] = instantiate(a, nullptr, false);
  std::vector<std::string> out;
  for (const auto& [actor, t] : ground_truth_taint(g, instances))
    if (!instances.at(actor)->is_privileged_sink()) out.push_back(actor);
  return out;
}

void validate_graph(const GraphSpec& g) {
  std::vector<Diagnostic> diags;
  auto& registry = ActorRegistry::instance();
  for (std::size_t i = 0; i < g.plugins.size(); ++i) {
    try {
      registry.load_plugin(g.plugins[i]);
    } catch (const std::exception& e) {
      // A graph built in code may name plugins without locations.
      const SourceLocation where = i < g.plugins_where.size() ? g.plugins_where[i] : SourceLocation{g.file, 0, 0};
      diags.push_back({where, e.what(), "a name without '/' is searched on the library path (LD_LIBRARY_PATH), a path is taken from the current directory"});
    }
  }

  // Instantiate each actor once to learn its ports and parameters.
  std::map<std::string, std::unique_ptr<Actor>> instances;
  for (const auto& a : g.actors) {
    std::unique_ptr<Actor> actor = instantiate(a, &diags);
    if (!actor) continue;
    for (auto* p : actor->params())
      if (p->required() && !a.params.count(p->name()))
        diags.push_back({a.where, "actor '" + a.name + "' needs parameter '" + p->name() + "'",
                         "add params: {" + p->name() + ": <" + p->type_name() + ">}"});
    if (!a.clock.on.empty() && !actor->find_input(a.clock.on))
      diags.push_back({a.clock.where, "clock of '" + a.name + "' is `on: " + a.clock.on + "` but it has no such input",
                       suggest(a.clock.on, names_of(actor->inputs()))});
    // A clock key of the other mode would be dropped without a word: refuse it.
    if (g.mode != "free_running" && a.clock.hz > 0)
      diags.push_back({a.clock.where, "clock of '" + a.name + "' has `hz`, which only a free-running graph uses",
                       "count ticks with clock: {every: N}, or set mode: free_running"});
    if (g.mode == "free_running" && (a.clock.every != 1 || a.clock.offset != 0))
      diags.push_back({a.clock.where, "clock of '" + a.name + "' has `every`/`offset`, which count the ticks of a lockstep graph",
                       "give a free-running actor clock: {hz: <rate>} or clock: {on: <input>}"});
    if (g.mode == "free_running" && a.clock.hz <= 0 && a.clock.on.empty())
      diags.push_back({a.clock.where, "actor '" + a.name + "' has no rate for free-running mode",
                       "add clock: {hz: 10} or clock: {on: <input>}"});
    instances[a.name] = std::move(actor);
  }

  std::vector<std::string> actor_names;  // for "did you mean" suggestions
  for (const auto& a : g.actors) actor_names.push_back(a.name);

  // Connections: endpoints exist, directions and types agree, one producer per input.
  std::map<std::string, const ConnectionSpec*> input_sources;
  for (const auto& c : g.connections) {
    const ActorSpec* from = g.find_actor(c.from.actor);
    const ActorSpec* to = g.find_actor(c.to.actor);
    if (!from) diags.push_back({c.where, "connection from unknown actor '" + c.from.actor + "'", suggest(c.from.actor, actor_names)});
    if (!to) diags.push_back({c.where, "connection to unknown actor '" + c.to.actor + "'", suggest(c.to.actor, actor_names)});
    if (!from || !to || !instances.count(from->name) || !instances.count(to->name)) continue;
    Actor& producer = *instances[from->name];
    Actor& consumer = *instances[to->name];
    OutputBase* out = producer.find_output(c.from.port);
    InputBase* in = consumer.find_input(c.to.port);
    if (!out) {
      std::string fix = producer.find_input(c.from.port) ? "'" + c.from.port + "' is an input; connect outputs to inputs"
                                                         : suggest(c.from.port, names_of(producer.outputs()));
      diags.push_back({c.where, "'" + from->name + "' (" + from->type + ") has no output '" + c.from.port + "'", fix});
    }
    if (!in) {
      std::string fix = consumer.find_output(c.to.port) ? "'" + c.to.port + "' is an output; connect outputs to inputs"
                                                        : suggest(c.to.port, names_of(consumer.inputs()));
      diags.push_back({c.where, "'" + to->name + "' (" + to->type + ") has no input '" + c.to.port + "'", fix});
    }
    if (!out || !in) continue;
    if (out->type().name != in->type().name)
      diags.push_back({c.where, "type mismatch: " + c.from.str() + " writes " + out->type().name + " but " + c.to.str() +
                                    " reads " + in->type().name,
                       "connect ports of the same message type"});
    if (auto [it, fresh] = input_sources.emplace(c.to.str(), &c); !fresh)
      diags.push_back({c.where, "input " + c.to.str() + " is already fed by " + it->second->from.str() + " (line " +
                                    std::to_string(it->second->where.line) + ")",
                       "an input has one producer; add another input port"});
    const bool agent = consumer.is_agent() || to->agent.value_or(false);
    if (out->privileged() && agent)
      diags.push_back({c.where, "agent actor '" + to->name + "' reads privileged channel " + c.from.str(),
                       "ground truth may go only to non-agent actors such as a judge"});
    if (g.mode == "lockstep" && c.policy == QueuePolicy::Block)
      diags.push_back({c.where, "policy: block is for free-running mode; lockstep queues drain at every firing",
                       "use policy: drop_oldest, or mode: free_running"});
    const bool crosses = g.group_of(from->name) != g.group_of(to->name);
    if (g.mode == "lockstep" && (crosses || c.transport == "dds") && !c.qos.reliable)
      diags.push_back({c.where, "lockstep channel " + c.from.str() + " over DDS must be reliable",
                       "use qos: {reliability: reliable}, or mode: free_running"});
    if (g.mode == "free_running" && c.delay > 0)
      diags.push_back({c.where, "delay has no meaning in free-running mode", "remove `delay:`"});
  }
  // `agent: false` cannot switch off the audit of an actor whose type is part of the agent.
  for (const auto& a : g.actors)
    if (const auto it = instances.find(a.name); it != instances.end() && a.agent == false && it->second->is_agent())
      diags.push_back({a.where, "actor '" + a.name + "' is a " + a.type + ", part of the agent: `agent: false` cannot switch "
                                "off its ground-truth audit", "remove `agent: false`"});
  // Privilege follows the data: what an actor computes from a privileged
  // channel is privileged too, unless it is a privileged sink (a judge).
  for (const auto& [actor, origin] : ground_truth_taint(g, instances)) {
    const ActorSpec* spec = g.find_actor(actor);
    if (!spec || !(instances.at(actor)->is_agent() || spec->agent.value_or(false)) || origin.direct) continue;
    diags.push_back({origin.where, "agent actor '" + actor + "' reads " + origin.channel + ", computed from privileged channel " +
                                       origin.source + " (through " + origin.through + ")",
                     "ground truth may go only to a judge; what is computed from it is ground truth too"});
  }
  // An input some connection names counts as connected even when that
  // connection's producer had its own error: report the cause, not its echo.
  std::set<std::string> named_inputs;
  for (const auto& c : g.connections) named_inputs.insert(c.to.str());
  for (const auto& a : g.actors) {
    auto it = instances.find(a.name);
    if (it == instances.end()) continue;
    for (auto* in : it->second->inputs())
      if (in->required() && !named_inputs.count(a.name + "." + in->name()))
        diags.push_back({a.where, "required input " + a.name + "." + in->name() + " (" + in->type().name + ") is not connected",
                         "add a connection `<producer>.<port> -> " + a.name + "." + in->name() + "`"});
  }

  // Deploy groups: known actors, each in at most one group.
  std::map<std::string, std::string> placed;
  for (const auto& [group, members] : g.deploy) {
    for (const auto& m : members) {
      if (!g.find_actor(m)) {
        diags.push_back({g.deploy_where, "deploy group '" + group + "' names unknown actor '" + m + "'", suggest(m, actor_names)});
      } else if (auto [it, fresh] = placed.emplace(m, group); !fresh) {
        diags.push_back({g.deploy_where, "actor '" + m + "' is in deploy groups '" + it->second + "' and '" + group + "'",
                         "put each actor in one group"});
      }
    }
  }

  if (diags.empty() && g.mode == "lockstep") {
    try {
      firing_order(g);
    } catch (const GraphError& e) {
      for (const auto& d : e.diagnostics()) diags.push_back(d);
    }
  }
  if (!diags.empty()) throw GraphError(diags);
}

std::vector<int> firing_order(const GraphSpec& g) {
  const int n = int(g.actors.size());
  std::map<std::string, int> index;
  for (int i = 0; i < n; ++i) index[g.actors[i].name] = i;
  std::vector<std::vector<int>> succ(n);
  std::vector<int> indegree(n, 0);
  for (const auto& c : g.connections) {
    if (c.delay > 0 || !index.count(c.from.actor) || !index.count(c.to.actor)) continue;
    const int a = index[c.from.actor], b = index[c.to.actor];
    succ[a].push_back(b);
    ++indegree[b];
  }
  // Kahn's algorithm, always taking the earliest-declared ready actor: the
  // order is a pure function of the file.
  std::vector<int> order;
  std::set<int> ready;
  for (int i = 0; i < n; ++i)
    if (indegree[i] == 0) ready.insert(i);
  while (!ready.empty()) {
    const int a = *ready.begin();
    ready.erase(ready.begin());
    order.push_back(a);
    for (int b : succ[a])
      if (--indegree[b] == 0) ready.insert(b);
  }
  if (int(order.size()) != n) {
    std::string members;
    SourceLocation where{g.file, 0, 0};
    for (int i = 0; i < n; ++i)
      if (indegree[i] > 0) members += (members.empty() ? "" : ", ") + g.actors[i].name;
    for (const auto& c : g.connections)
      if (c.delay == 0 && index.count(c.to.actor) && indegree[index[c.to.actor]] > 0) {
        where = c.where;
        break;
      }
    throw GraphError({{where, "cycle with no delay through actors: " + members,
                       "add `delay: 1` to one connection of the loop (e.g. the action going back to the simulator)"}});
  }
  return order;
}

namespace {
/// A rate as a person writes it: 10, 2.5, 0.001 (no trailing zeros).
std::string format_hz(double hz) {
  std::ostringstream out;
  out << std::setprecision(6) << hz;
  return out.str();
}
}  // namespace

std::string to_dot(const GraphSpec& g) {
  std::string s = "digraph \"" + g.name + "\" {\n  rankdir=LR;\n  node [shape=box, style=rounded, fontname=Helvetica];\n";
  std::map<std::string, std::vector<const ActorSpec*>> by_group;
  for (const auto& a : g.actors) by_group[g.group_of(a.name)].push_back(&a);
  const bool grouped = !g.deploy.empty();
  for (const auto& [group, actors] : by_group) {
    if (grouped) s += "  subgraph \"cluster_" + group + "\" {\n    label=\"group: " + group + "\";\n";
    for (const auto* a : actors) {
      std::string clock = !a->clock.on.empty() ? "on " + a->clock.on
                          : a->clock.hz > 0    ? format_hz(a->clock.hz) + " Hz"
                                               : "every " + std::to_string(a->clock.every);
      s += std::string(grouped ? "    " : "  ") + "\"" + a->name + "\" [label=\"" + a->name + "\\n" + a->type + "\\n(" +
           clock + ")\"];\n";
    }
    if (grouped) s += "  }\n";
  }
  for (const auto& c : g.connections) {
    std::string label = c.from.port + " -> " + c.to.port;
    if (c.delay) label += " (delay " + std::to_string(c.delay) + ")";
    const bool dds = c.transport == "dds" || g.group_of(c.from.actor) != g.group_of(c.to.actor);
    s += "  \"" + c.from.actor + "\" -> \"" + c.to.actor + "\" [label=\"" + label + "\"" +
         (dds ? ", style=dashed, color=blue" : "") + (c.delay ? ", constraint=false" : "") + "];\n";
  }
  return s + "}\n";
}

}  // namespace fn
