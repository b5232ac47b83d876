// `feudalnav graph GRAPH`: the graph as Graphviz DOT (and PNG with graphviz).
#include <sys/wait.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/framework/graph.hpp"

namespace fn::tools {
namespace {

int run_graph(const std::vector<std::string>& argv) {
  std::string graph, png;
  auto app = cli::make_app("graph",
                           "Prints the graph as Graphviz DOT: actors with their clocks, channels (dashed blue =\n"
                           "DDS), deploy groups as clusters. With --png, renders it with graphviz's `dot`.");
  app->add_option("GRAPH", graph, "graph YAML file")->required();
  app->add_option("--png", png, "also write a PNG picture here (needs `dot`)");
  return cli::run("graph", *app, argv, [&] {
    GraphSpec g;
    try {
      g = load_graph_file(graph);
      validate_graph(g);
    } catch (const GraphError& e) {
      std::cerr << e.what() << "\n";
      return 1;
    }
    const std::string dot = to_dot(g);
    std::cout << dot;
    if (!png.empty()) {
      const std::filesystem::path parent = std::filesystem::path(png).parent_path();
      if (!parent.empty() && !std::filesystem::is_directory(parent))
        throw std::runtime_error("--png " + png + ": no directory " + parent.string());
      std::string quoted = "'";  // the path as one shell word, whatever it holds
      for (char c : png) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
      const std::string cmd = "dot -Tpng -o " + quoted + "'";
      // A dot that is missing closes the pipe early: that must end in our message, not SIGPIPE.
      const auto previous = std::signal(SIGPIPE, SIG_IGN);
      FILE* p = popen(cmd.c_str(), "w");
      if (!p) {
        std::signal(SIGPIPE, previous);
        throw std::runtime_error("cannot run graphviz `dot`");
      }
      std::fwrite(dot.data(), 1, dot.size(), p);
      const int status = pclose(p);
      std::signal(SIGPIPE, previous);
      if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
        throw std::runtime_error("graphviz `dot` is not installed (apt-get install graphviz)");
      if (status != 0) throw std::runtime_error("graphviz `dot` failed writing " + png);
      std::cerr << "wrote " << png << "\n";
    }
    return 0;
  });
}

}  // namespace
FEUDALNAV_COMMAND("graph", "print a graph as DOT / render it to PNG", run_graph);
}  // namespace fn::tools
