// `feudalnav validate GRAPH`: check a graph file without running it.
#include <iostream>

#include "args.hpp"
#include "command.hpp"
#include "feudalnav/framework/graph.hpp"
#include "feudalnav/framework/registry.hpp"

namespace fn::tools {
namespace {

int run_validate(const std::vector<std::string>& argv) {
  return guarded("validate", [&] {
    Args args("feudalnav validate GRAPH [--list]",
              "Checks a graph file against the actor classes (types, ports, parameters, clocks,\n"
              "cycles, privileged channels, deploy groups) without running it. Exit 0 if valid,\n"
              "1 with one line per problem (file:line:column: error: ... (fix: ...)) otherwise.");
    args.positional("GRAPH", "graph YAML file", true).flag("list", "list the registered actor types and exit");
    if (!args.parse(argv)) return 0;
    if (args.flag_set("list")) {
      auto& reg = ActorRegistry::instance();
      for (const auto& t : reg.types()) {
        auto actor = reg.find(t)->make();
        std::cout << t << ": " << reg.find(t)->summary << "\n";
        for (auto* p : actor->inputs())
          std::cout << "    in  " << p->name() << " : " << p->type().name << (p->required() ? "" : " (optional)") << "\n";
        for (auto* p : actor->outputs())
          std::cout << "    out " << p->name() << " : " << p->type().name << (p->privileged() ? " (privileged)" : "") << "\n";
        for (auto* p : actor->params())
          std::cout << "    param " << p->name() << " : " << p->type_name()
                    << (p->required() ? " (required)" : " = " + p->default_text()) << "  " << p->help() << "\n";
      }
      return 0;
    }
    if (!args.has("GRAPH")) throw UsageError("missing argument GRAPH (see --help)");
    try {
      GraphSpec g = load_graph_file(args.get("GRAPH"));
      validate_graph(g);
      std::cout << args.get("GRAPH") << ": ok (" << g.actors.size() << " actors, " << g.connections.size()
                << " connections, mode " << g.mode << ", groups:";
      for (const auto& grp : g.groups()) std::cout << " " << grp;
      std::cout << ")\n";
      return 0;
    } catch (const GraphError& e) {
      std::cerr << e.what() << "\n";
      return 1;
    }
  });
}

}  // namespace
FEUDALNAV_COMMAND("validate", "check a graph file before running it", run_validate);
}  // namespace fn::tools
