// Parsing graph YAML into a GraphSpec. Structure only: what the actor classes
// say about ports and parameters is checked in graph_validator.cpp.
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "feudalnav/framework/graph.hpp"
#include "feudalnav/framework/registry.hpp"
#include "feudalnav/framework/yaml_reader.hpp"

namespace fn {
namespace {

/// How many documents a YAML stream holds, counting no further than two, and
/// where the second starts. yaml-cpp's LoadAll loops for ever on some invalid
/// streams (a stream that starts with ",": yaml-cpp issue 1040), so the count
/// walks the parser's events itself with a bound.
struct DocumentCount {
  int documents = 0;
  YAML::Mark second = YAML::Mark::null_mark();
};

class DocumentCounter : public YAML::EventHandler {
 public:
  explicit DocumentCounter(DocumentCount& count) : count_(count) {}
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++count_.documents == 2) count_.second = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

 private:
  DocumentCount& count_;
};

DocumentCount count_documents(const std::string& text) {
  DocumentCount count;
  DocumentCounter counter(count);
  std::istringstream in(text);
  YAML::Parser parser(in);
  while (count.documents < 2 && parser.HandleNextDocument(counter)) {
  }
  return count;
}

/// Longest actor or port name a graph may use (names end up in DDS topic names and messages).
constexpr std::size_t kMaxNameLength = 128;
/// Largest graph file: far above any hand-written or generated graph (a 4096-actor graph is
/// ~0.4 MiB), small enough that yaml-cpp parses it in about a second.
constexpr std::uintmax_t kMaxGraphFileBytes = std::uintmax_t(1) << 20;
/// Most actors and connections (after fan-out) a graph may declare.
constexpr std::size_t kMaxActors = 4096;
constexpr std::size_t kMaxConnections = 16384;

/// How deep `extends:` may chain (a graph extending a graph extending ...).
constexpr std::size_t kMaxExtendsDepth = 8;

GraphSpec load_graph_file_in(const std::string& path, std::vector<std::string> chain);

class Loader {
 public:
  /// `chain`: the files whose `extends:` led here, outermost first (empty for a graph read directly).
  explicit Loader(std::string file, std::vector<std::string> chain = {})
      : file_(file), chain_(std::move(chain)), reader_(std::move(file)), diags_(reader_.diagnostics()) {}

  // The project's YAML reading (yaml_reader.hpp): places, errors, keys, parameter values.
  SourceLocation at(const YAML::Node& n) const { return reader_.at(n); }
  void error(const YAML::Node& n, std::string msg, std::string fix = "") { reader_.error(n, std::move(msg), std::move(fix)); }
  void check_keys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& what) {
    reader_.check_keys(map, allowed, what);
  }

  bool scalar_int(const YAML::Node& n, int& out, const std::string& what) {
    try {
      out = n.as<int>();
      return true;
    } catch (const YAML::Exception&) {
      error(n, what + " must be an integer, got '" + (n.IsScalar() ? n.Scalar() : std::string("a collection")) + "'");
      return false;
    }
  }

  ClockSpec clock(const YAML::Node& n) {
    ClockSpec c;
    c.where = at(n);
    if (!n.IsMap()) {
      error(n, "clock must be a map", "write e.g. `clock: {every: 2}` or `clock: {on: observation}`");
      return c;
    }
    check_keys(n, {"every", "offset", "on", "hz"}, "clock");
    c.written = true;
    if (n["every"] && scalar_int(n["every"], c.every, "clock.every") && c.every < 1)
      error(n["every"], "clock.every must be >= 1, got " + std::to_string(c.every));
    if (n["offset"] && scalar_int(n["offset"], c.offset, "clock.offset") && (c.offset < 0 || c.offset >= std::max(c.every, 1)))
      error(n["offset"], "clock.offset must be in [0, every)");
    if (n["on"]) c.on = n["on"].Scalar();
    if (n["hz"]) {
      try {
        c.hz = n["hz"].as<double>();
        // Free-running clocks sleep 1/hz between firings: keep that a sane duration either way.
        if (!(c.hz >= 1e-3 && c.hz <= 1e4)) error(n["hz"], "clock.hz must be in [0.001, 10000], got " + n["hz"].Scalar());
      } catch (const YAML::Exception&) {
        error(n["hz"], "clock.hz must be a number");
      }
    }
    if (n["on"] && n["every"]) error(n, "a clock has either `every` or `on`, not both");
    return c;
  }

  // Parsed by hand, not with std::regex: libstdc++'s regex recurses per
  // character and overflows the stack on a long line (issue 11).
  static std::string trimmed(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  }
  /// A user's text in a message, cut to a readable length.
  static std::string shortened(const std::string& s) {
    return s.size() <= 80 ? s : s.substr(0, 60) + "... (" + std::to_string(s.size()) + " characters)";
  }

  bool port_ref(const YAML::Node& node, const std::string& text, PortRef& out) {
    const std::string t = trimmed(text);
    const std::size_t dot = t.find('.');
    const auto identifier = [](const std::string& s) {
      if (s.empty() || s.size() > kMaxNameLength || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
      return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
    };
    if (dot == std::string::npos || !identifier(t.substr(0, dot)) || !identifier(t.substr(dot + 1))) {
      error(node, "'" + shortened(text) + "' is not a port reference",
            "write actor.port, e.g. sim.observation (names of letters, digits and _, at most " +
                std::to_string(kMaxNameLength) + " characters)");
      return false;
    }
    out.actor = t.substr(0, dot), out.port = t.substr(dot + 1), out.where = at(node);
    return true;
  }

  void connection(const YAML::Node& n, GraphSpec& g) {
    std::vector<ConnectionSpec> made;
    ConnectionSpec base;
    base.where = at(n);
    base.transport = g.transport;
    std::string from_text;
    std::vector<std::string> to_texts;
    if (n.IsScalar()) {
      const std::string s = n.Scalar();
      const std::size_t arrow = s.find("->");
      if (arrow == std::string::npos) {
        error(n, "connection '" + shortened(s) + "' has no '->'", "write `producer.port -> consumer.port` or `a.x -> [b.y, c.z]`");
        return;
      }
      from_text = s.substr(0, arrow);
      const std::string rhs = trimmed(s.substr(arrow + 2));
      if (!rhs.empty() && rhs.front() == '[') {
        if (rhs.back() != ']') {
          error(n, "unclosed '[' in connection '" + shortened(s) + "'", "close the list with ']'");
          return;
        }
        std::stringstream ss(rhs.substr(1, rhs.size() - 2));
        for (std::string item; std::getline(ss, item, ',');) to_texts.push_back(item);
      } else {
        to_texts.push_back(rhs);
      }
    } else if (n.IsMap()) {
      check_keys(n, {"from", "to", "delay", "transport", "depth", "policy", "qos"}, "connection");
      if (!n["from"] || !n["to"]) {
        error(n, "connection needs `from` and `to`", "write {from: a.x, to: b.y}");
        return;
      }
      from_text = n["from"].Scalar();
      if (n["to"].IsSequence())
        for (const auto& t : n["to"]) to_texts.push_back(t.Scalar());
      else
        to_texts.push_back(n["to"].Scalar());
      if (n["delay"] && scalar_int(n["delay"], base.delay, "delay") && base.delay < 0)
        error(n["delay"], "delay must be >= 0");
      if (n["transport"]) {
        base.transport = n["transport"].Scalar();
        if (base.transport != "inproc" && base.transport != "dds")
          error(n["transport"], "unknown transport '" + base.transport + "'", "use inproc or dds");
      }
      if (n["depth"]) {
        int d = 0;
        if (scalar_int(n["depth"], d, "depth") && d < 1) error(n["depth"], "depth must be >= 1");
        base.depth = std::size_t(std::max(d, 1));
      }
      if (n["policy"]) {
        const std::string p = n["policy"].Scalar();
        if (p == "drop_oldest") base.policy = QueuePolicy::DropOldest;
        else if (p == "block") base.policy = QueuePolicy::Block;
        else error(n["policy"], "unknown queue policy '" + p + "'", "use drop_oldest or block");
      }
      if (const YAML::Node q = n["qos"]) {
        if (!q.IsMap()) {
          error(q, "qos must be a map", "write qos: {reliability: reliable, history: keep_last, depth: 8}");
        } else {
          check_keys(q, {"reliability", "history", "depth"}, "qos");
          if (q["reliability"]) {
            const std::string r = q["reliability"].Scalar();
            if (r == "reliable") base.qos.reliable = true;
            else if (r == "best_effort") base.qos.reliable = false;
            else error(q["reliability"], "unknown reliability '" + r + "'", "use reliable or best_effort");
          }
          if (q["history"]) {
            const std::string h = q["history"].Scalar();
            if (h == "keep_all") base.qos.keep_all = true;
            else if (h == "keep_last") base.qos.keep_all = false;
            else error(q["history"], "unknown history '" + h + "'", "use keep_all or keep_last");
          }
          if (q["depth"] && scalar_int(q["depth"], base.qos.history_depth, "qos.depth") && base.qos.history_depth < 1)
            error(q["depth"], "qos.depth must be >= 1");
        }
      }
    } else {
      error(n, "a connection is a string `a.x -> b.y` or a map {from: a.x, to: b.y}");
      return;
    }
    if (!port_ref(n, from_text, base.from)) return;
    if (to_texts.empty()) error(n, "connection from " + from_text + " goes nowhere", "name at least one consumer port");
    for (const auto& t : to_texts) {
      ConnectionSpec c = base;
      if (port_ref(n, t, c.to)) g.connections.push_back(c);
    }
  }

  /// Reads the graph `node` names (relative to this file's folder) into `g`. False when it cannot.
  bool extend(const YAML::Node& node, GraphSpec& g) {
    if (!node.IsScalar() || node.Scalar().empty()) {
      error(node, "extends must name a graph file", "write e.g. `extends: ../feudalnav.yaml` (relative to this file)");
      return false;
    }
    std::filesystem::path base = node.Scalar();
    if (base.is_relative()) base = std::filesystem::path(file_).parent_path() / base;
    const std::string path = base.lexically_normal().string();
    std::vector<std::string> chain = chain_;
    chain.push_back(file_);
    std::error_code ec;
    const auto same = [&](const std::string& f) {
      return f == path || std::filesystem::equivalent(f, path, ec);
    };
    if (std::any_of(chain.begin(), chain.end(), same)) {
      std::string loop;
      for (const auto& f : chain) loop += f + " -> ";
      error(node, "extends " + path + ", which is already being read: the graphs extend each other in a loop (" + loop + path + ")",
            "make one of them a graph written out in full");
      return false;
    }
    if (chain.size() >= kMaxExtendsDepth) {
      error(node, "extends " + path + ": more than " + std::to_string(kMaxExtendsDepth) + " graphs deep",
            "extend a graph closer to the one written out in full");
      return false;
    }
    try {
      g = load_graph_file_in(path, chain);
    } catch (const GraphError& e) {
      diags_.insert(diags_.end(), e.diagnostics().begin(), e.diagnostics().end());
      error(node, "the graph this one extends (" + path + ") has the problems above", "fix them there");
      return false;
    }
    return true;
  }

  /// "actor.param" into its two names; false (with an error at `n`) when it is not one.
  bool actor_dot_param(const YAML::Node& n, const GraphSpec& g, std::string& actor, std::string& param, const char* what) {
    const std::string t = trimmed(n.Scalar());
    const std::size_t dot = t.find('.');
    if (!n.IsScalar() || dot == std::string::npos || dot == 0 || dot + 1 == t.size()) {
      error(n, std::string(what) + " takes ACTOR.PARAM, got '" + shortened(n.IsScalar() ? n.Scalar() : "a collection") + "'",
            "write e.g. `mlm.model`");
      return false;
    }
    actor = t.substr(0, dot), param = t.substr(dot + 1);
    if (!g.find_actor(actor)) {
      error(n, std::string(what) + ": the graph it extends has no actor '" + printable(actor) + "'", "use one of: " + actor_names(g));
      return false;
    }
    return true;
  }
  static std::string actor_names(const GraphSpec& g) {
    std::string list;
    for (const auto& a : g.actors) list += (list.empty() ? "" : ", ") + a.name;
    return list;
  }
  ActorSpec& actor_named(GraphSpec& g, const std::string& name) {
    return *std::find_if(g.actors.begin(), g.actors.end(), [&](const ActorSpec& a) { return a.name == name; });
  }

  /// What a graph that extends another changes of it, before its own `actors:` and `connect:`:
  /// `remove` (actors, with every connection to or from them), `disconnect` (connections),
  /// `unset` and `set` (parameters).
  void edit(const YAML::Node& root, GraphSpec& g) {
    if (const YAML::Node r = root["remove"]) {
      if (!r.IsSequence()) error(r, "remove must list actor names", "write remove: [hlm]");
      else
        for (const auto& e : r) {
          const std::string name = e.IsScalar() ? e.Scalar() : std::string();
          if (!g.find_actor(name)) {
            error(e, "remove: the graph it extends has no actor '" + printable(name) + "'", "use one of: " + actor_names(g));
            continue;
          }
          g.actors.erase(std::find_if(g.actors.begin(), g.actors.end(), [&](const ActorSpec& a) { return a.name == name; }));
          g.connections.erase(std::remove_if(g.connections.begin(), g.connections.end(),
                                             [&](const ConnectionSpec& c) { return c.from.actor == name || c.to.actor == name; }),
                              g.connections.end());
          for (auto& [group, members] : g.deploy) members.erase(std::remove(members.begin(), members.end(), name), members.end());
        }
    }
    if (const YAML::Node d = root["disconnect"]) {
      if (!d.IsSequence()) error(d, "disconnect must list connections", "write disconnect: [sim.rgb -> mlm.rgb]");
      else
        for (const auto& e : d) {
          GraphSpec one;
          connection(e, one);
          for (const ConnectionSpec& c : one.connections) {
            const auto it = std::find_if(g.connections.begin(), g.connections.end(), [&](const ConnectionSpec& b) {
              return b.from.str() == c.from.str() && b.to.str() == c.to.str();
            });
            if (it == g.connections.end())
              error(e, "disconnect: the graph it extends has no connection " + c.from.str() + " -> " + c.to.str(),
                    "`feudalnav graph FILE` draws the connections it has");
            else
              g.connections.erase(it);
          }
        }
    }
    if (const YAML::Node u = root["unset"]) {
      if (!u.IsSequence()) error(u, "unset must list parameters", "write unset: [worker.stop_rule]");
      else
        for (const auto& e : u) {
          std::string actor, param;
          if (!actor_dot_param(e, g, actor, param, "unset")) continue;
          if (!actor_named(g, actor).params.erase(param))
            error(e, "unset: actor '" + actor + "' of the graph it extends has no parameter '" + printable(param) + "'",
                  "`feudalnav validate --list` lists each type's parameters");
        }
    }
    if (const YAML::Node st = root["set"]) {
      if (!st.IsMap()) {
        error(st, "set must map ACTOR.PARAM to values", "write set: {mlm.model: models/other.pt}");
        return;
      }
      reader_.check_unique_keys(st, "set");
      for (auto it = st.begin(); it != st.end(); ++it) {
        std::string actor, param;
        if (!it->first.IsScalar() || !actor_dot_param(it->first, g, actor, param, "set")) continue;
        ParamValue v = reader_.param_value(it->second, "set " + printable(it->first.Scalar()));
        v.where = at(it->first);
        actor_named(g, actor).params[param] = v;
      }
    }
  }

  GraphSpec parse(const std::string& text) {
    GraphSpec g;
    g.file = file_;
    if (text.size() > kMaxGraphFileBytes) {
      diags_.push_back({{file_, 0, 0}, "larger than a graph file may be (1 MiB)", "split the graph, or check the path"});
      throw GraphError(diags_);
    }
    YAML::Node root;
    try {
      root = YAML::Load(text);
      const DocumentCount count = root.IsMap() ? count_documents(text) : DocumentCount{};
      if (count.documents > 1) {
        const YAML::Mark& m = count.second;  // an empty document has no mark: point at the file
        diags_.push_back({{file_, m.line >= 0 ? m.line + 1 : 1, m.column >= 0 ? m.column + 1 : 1},
                          "a graph file holds one YAML document, this one has more",
                          "remove the `---` and what follows, or put each graph in its own file"});
        throw GraphError(diags_);
      }
    } catch (const YAML::ParserException& e) {
      diags_.push_back({{file_, e.mark.line + 1, e.mark.column + 1}, "YAML syntax: " + e.msg,
                        "check the indentation, colons and brackets at and just before this line"});
      throw GraphError(diags_);
    }
    if (!root.IsMap()) {
      diags_.push_back({{file_, 1, 1}, "a graph file must be a YAML map", "start with `name:` and `actors:`"});
      throw GraphError(diags_);
    }
    check_keys(root, {"name", "mode", "max_ticks", "transport", "actors", "connect", "deploy", "plugins", "security",
                      "extends", "set", "unset", "remove", "disconnect"},
               "graph");
    const bool extending = bool(root["extends"]);
    if (extending) {
      if (!extend(root["extends"], g)) throw GraphError(diags_);
    } else {
      for (const char* key : {"set", "unset", "remove", "disconnect"})
        if (root[key]) error(root[key], std::string("`") + key + "` changes the graph named by `extends`, and this graph extends none",
                             "add `extends: base.yaml` (a path relative to this file), or write the graph out in full");
    }
    g.file = file_;
    g.sources.insert(g.sources.begin(), file_);
    if (root["name"] || !extending) g.name = root["name"] ? root["name"].Scalar() : std::string("graph");
    if (root["mode"]) {
      g.mode = root["mode"].Scalar();
      if (g.mode != "lockstep" && g.mode != "free_running")
        error(root["mode"], "unknown mode '" + g.mode + "'", "use lockstep or free_running");
    }
    if (root["max_ticks"] && scalar_int(root["max_ticks"], g.max_ticks, "max_ticks") && g.max_ticks < 1)
      error(root["max_ticks"], "max_ticks must be >= 1");
    if (root["transport"]) {
      g.transport = root["transport"].Scalar();
      if (g.transport != "inproc" && g.transport != "dds")
        error(root["transport"], "unknown transport '" + g.transport + "'", "use inproc or dds");
    }
    if (const YAML::Node p = root["plugins"]) {
      if (!p.IsSequence()) error(p, "plugins must be a list of shared libraries");
      else
        for (const auto& e : p) g.plugins.push_back(e.Scalar()), g.plugins_where.push_back(at(e));
    }
    if (extending) edit(root, g);
    const YAML::Node actors = root["actors"];
    if (extending && !actors) {
      // The base's actors, as edited above.
    } else if (!actors || !actors.IsMap() || actors.size() == 0) {
      error(actors ? actors : root, "the graph has no actors", "add an `actors:` map of name: {type: ...}");
    } else if (actors.size() > kMaxActors) {
      error(actors, "the graph declares " + std::to_string(actors.size()) + " actors, more than " +
                        std::to_string(kMaxActors), "split it into graphs of at most " + std::to_string(kMaxActors) + " actors");
    } else {
      std::set<std::string> names;
      for (auto it = actors.begin(); it != actors.end(); ++it) {
        ActorSpec a;
        a.name = it->first.Scalar();
        a.where = at(it->first);
        if (!names.insert(a.name).second) {
          error(it->first, "duplicate actor name '" + a.name + "'", "give each actor a unique name");
          continue;
        }
        // An actor of the graph this one extends, given again: replaced whole, in its place
        // (so firing-order ties stay as the base has them); its connections stay.
        const auto inherited = std::find_if(g.actors.begin(), g.actors.end(), [&](const ActorSpec& b) { return b.name == a.name; });
        const YAML::Node body = it->second;
        if (!body.IsMap()) {
          error(body, "actor '" + a.name + "' must be a map", "write " + a.name + ": {type: SomeType}");
          continue;
        }
        check_keys(body, {"type", "params", "clock", "agent"}, "actor '" + a.name + "'");
        if (!body["type"]) {
          error(body, "actor '" + a.name + "' has no type", "add `type: <ActorType>` (see `feudalnav validate --list`)");
          continue;
        }
        a.type = body["type"].Scalar();
        a.type_where = at(body["type"]);
        if (const YAML::Node ps = body["params"]) {
          if (!ps.IsMap()) error(ps, "params of '" + a.name + "' must be a map");
          else
            for (auto p = ps.begin(); p != ps.end(); ++p) {
              const std::string key = p->first.Scalar();
              if (a.params.count(key)) error(p->first, "duplicate parameter '" + key + "'", "remove one");
              ParamValue v = reader_.param_value(p->second, "parameter '" + printable(key) + "'");
              v.where = at(p->first);
              a.params[key] = v;
            }
        }
        if (body["clock"]) a.clock = clock(body["clock"]);
        else a.clock.where = a.where;
        if (body["agent"]) {
          try {
            a.agent = body["agent"].as<bool>();
          } catch (const YAML::Exception&) {
            error(body["agent"], "agent must be true or false");
          }
        }
        if (inherited != g.actors.end()) *inherited = std::move(a);
        else g.actors.push_back(std::move(a));
      }
    }
    if (const YAML::Node c = root["connect"]) {
      if (!c.IsSequence()) error(c, "connect must be a list", "write connect: [- a.x -> b.y]");
      else
        for (const auto& e : c) connection(e, g);
      if (g.connections.size() > kMaxConnections)
        error(c, "the graph declares " + std::to_string(g.connections.size()) + " connections, more than " +
                     std::to_string(kMaxConnections), "split the graph");
    }
    if (const YAML::Node d = root["deploy"]) {
      g.deploy.clear();  // a graph that extends another and gives `deploy:` gives all of it
      g.deploy_where = at(d);
      if (!d.IsMap()) {
        error(d, "deploy must map group names to lists of actors", "write deploy: {planner: [hlm, mlm]}");
      } else {
        for (auto it = d.begin(); it != d.end(); ++it) {
          const std::string group = it->first.Scalar();
          if (const std::string problem = identity_name_problem(group); !problem.empty()) {
            error(it->first, "deploy group name '" + printable(group) + "' " + problem,
                  "name it with letters, digits, _ and - (e.g. planner)");
            continue;
          }
          // A named copy: `it->second` lives in a temporary that a range-for would outlive.
          const YAML::Node members = it->second;
          if (!members.IsSequence()) {
            error(members, "deploy group '" + group + "' must list actors", "write " + group + ": [a, b]");
            continue;
          }
          for (const auto& a : members) g.deploy[group].push_back(a.Scalar());
        }
      }
    }
    if (const YAML::Node sec = root["security"]) {
      if (!sec.IsScalar() || sec.Scalar().empty()) {
        error(sec, "security must name a DDS Security directory", "write security: secure/ (made by `feudalnav security init`)");
      } else {
        std::filesystem::path dir = sec.Scalar();
        if (dir.is_relative() && !g.file.empty()) dir = std::filesystem::path(g.file).parent_path() / dir;
        g.security_dir = dir.lexically_normal().string();
      }
    }
    if (!diags_.empty()) throw GraphError(diags_);
    resolve_paths(g);
    return g;
  }

 private:
  /// Parameter values written in this file that name a file or directory beside it (or several,
  /// separated by commas) are made relative to the working directory, so that a graph runs from
  /// anywhere; a value that names nothing beside the file stays as written. The graph is read
  /// before the actor types are known, so any value may be a path: a word that is not one names
  /// no file and stays.
  void resolve_paths(GraphSpec& g) const {
    for (ActorSpec& a : g.actors)
      for (auto& [key, v] : a.params) {
        if (v.where.file != file_ || v.where.on_command_line) continue;
        // Each comma-separated part on its own (an episode list names several
        // directories); anything that is not a file beside the graph stays.
        const auto resolve_parts = [&](const std::string& text) {
          std::string out;
          for (std::size_t start = 0;;) {
            const std::size_t comma = text.find(',', start);
            out += resolve_beside(text.substr(start, comma == std::string::npos ? comma : comma - start), file_);
            if (comma == std::string::npos) return out;
            out += ',';
            start = comma + 1;
          }
        };
        if (v.is_list)
          for (auto& item : v.list) item = resolve_beside(item, file_);
        else
          v.scalar = resolve_parts(v.scalar);
      }
  }

  std::string file_;
  std::vector<std::string> chain_;
  YamlReader reader_;
  std::vector<Diagnostic>& diags_;  ///< the reader's
};

}  // namespace

GraphSpec parse_graph(const std::string& text, const std::string& file) { return Loader(file).parse(text); }

std::string identity_name_problem(const std::string& name) {
  if (name.empty()) return "is empty";
  if (name.size() > 64) return "is " + std::to_string(name.size()) + " characters long, more than 64";
  if (name[0] == '-') return "starts with '-' (it would read as an option)";
  for (const char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-')
      return "holds '" + printable(std::string(1, c)) + "': only letters, digits, _ and - (it names files and certificates)";
  return "";
}

std::string printable(const std::string& text, std::size_t limit) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (out.size() >= limit) return out + "...";
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += char(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  return out;
}

GraphSpec load_graph_file(const std::string& path) {
  GraphSpec g = load_graph_file_in(path, {});
  // An actor without `clock:` fires on its type's own clock when the type declares one (a Python
  // class may). A type that cannot be made is left to the validator, which says why.
  for (auto& a : g.actors) {
    if (a.clock.written) continue;
    const ActorClass* cls = nullptr;
    try {
      cls = ActorRegistry::instance().resolve(a.type, a.type_where.file);
    } catch (const std::exception&) {
      continue;
    }
    if (!cls || !cls->clock) continue;
    a.clock.every = cls->clock->every, a.clock.offset = cls->clock->offset;
    a.clock.on = cls->clock->on, a.clock.hz = cls->clock->hz;
  }
  return g;
}

namespace {
GraphSpec load_graph_file_in(const std::string& path, std::vector<std::string> chain) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw GraphError({{{path, 0, 0}, "not a regular file", "a graph is read from a YAML file, not a device, pipe or directory"}});
  if (std::filesystem::exists(status) && std::filesystem::file_size(path, ec) > kMaxGraphFileBytes)
    throw GraphError({{{path, 0, 0}, "larger than a graph file may be (1 MiB)", "split the graph, or check the path"}});
  std::ifstream in(path);
  if (!in) throw GraphError({{{path, 0, 0}, "cannot open graph file", "check the path"}});
  std::stringstream ss;
  ss << in.rdbuf();
  return Loader(path, std::move(chain)).parse(ss.str());
}
}  // namespace

const ActorSpec* GraphSpec::find_actor(const std::string& n) const {
  for (const auto& a : actors)
    if (a.name == n) return &a;
  return nullptr;
}

std::string GraphSpec::group_of(const std::string& actor) const {
  for (const auto& [g, members] : deploy)
    for (const auto& m : members)
      if (m == actor) return g;
  return "main";
}

std::vector<std::string> GraphSpec::groups() const {
  std::vector<std::string> out;
  for (const auto& [g, m] : deploy) out.push_back(g);
  for (const auto& a : actors)
    if (group_of(a.name) == "main") {
      if (std::find(out.begin(), out.end(), "main") == out.end()) out.push_back("main");
      break;
    }
  return out;
}

}  // namespace fn
