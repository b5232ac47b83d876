#include "cli/graph_override.hpp"

#include "cli/cli.hpp"
#include "feudalnav/framework/graph_settings.hpp"

namespace fn::tools {

void apply_override(GraphSpec& graph, const std::string& setting) {
  if (const std::string why = apply_setting(graph, setting); !why.empty()) throw UsageError("--set " + why);
}

}  // namespace fn::tools
