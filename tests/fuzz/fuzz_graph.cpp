// libFuzzer target: the graph loader and validator on arbitrary YAML text.
// Every input must end in a parsed graph or a GraphError / runtime_error with a
// message, never a crash, a hang or unbounded memory. Validation runs against
// the framework's example actors (their registrations are linked in).
#include <cstdint>
#include <stdexcept>
#include <string>

#include "feudalnav/framework/graph.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    fn::GraphSpec graph = fn::parse_graph(text, "fuzz.yaml");
    // A graph may name plugins (shared libraries) to load; an input must not make
    // the fuzzer dlopen whatever path a mutation produced.
    graph.plugins.clear();
    fn::validate_graph(graph);
    (void)fn::firing_order(graph);
    (void)fn::to_dot(graph);
  } catch (const std::runtime_error&) {
    // A refused graph: GraphError or another error with a message. Expected.
  }
  return 0;
}
