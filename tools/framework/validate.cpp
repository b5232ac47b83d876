// `feudalnav validate GRAPH`: check a graph file without running it.
#include <algorithm>
#include <iostream>
#include <map>
#include <vector>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/framework/graph.hpp"
#include "feudalnav/framework/registry.hpp"

namespace fn::tools {
namespace {

int run_validate(const std::vector<std::string>& argv) {
  std::string graph;
  bool list = false;
  auto app = cli::make_app("validate",
                           "Checks a graph file against the actor classes (types, ports, parameters, clocks,\n"
                           "cycles, privileged channels, deploy groups) without running it. Exit 0 if valid,\n"
                           "1 with one line per problem (file:line:column: error: ... (fix: ...)) otherwise.");
  app->add_option("GRAPH", graph, "graph YAML file");
  app->add_flag("--list", list, "list the registered actor types and exit");
  return cli::run("validate", *app, argv, [&] {
    if (list) {
      // By the library that registered them, in the order of the floors, then alphabetically.
      auto& reg = ActorRegistry::instance();
      const std::vector<std::string> order = {"framework examples", "simulator", "agent", "baselines"};
      std::map<std::string, std::vector<std::string>> by_library;
      for (const auto& t : reg.types()) by_library[reg.find(t)->library].push_back(t);
      std::vector<std::string> libraries = order;
      for (const auto& [library, types] : by_library)
        if (std::find(order.begin(), order.end(), library) == order.end()) libraries.push_back(library);
      bool first = true;
      for (const auto& library : libraries) {
        if (!by_library.count(library)) continue;
        std::cout << (first ? "" : "\n") << "# " << library << "\n";
        first = false;
        for (const auto& t : by_library[library]) {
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
      }
      // Families are open-ended: one line each on how to name their types.
      for (const auto& f : reg.families())
        std::cout << "\n# " << f.library << "\n" << f.prefix << "...: " << f.summary << "\n";
      return 0;
    }
    if (graph.empty()) throw UsageError("missing argument GRAPH (see --help)");
    try {
      GraphSpec g = load_graph_file(graph);
      validate_graph(g);
      std::cout << graph << ": ok (" << counted(g.actors.size(), "actor") << ", " << counted(g.connections.size(), "connection")
                << ", mode " << g.mode << ", groups:";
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
