// `--set ACTOR.PARAM=VALUE` on the command line: the framework's
// apply_setting (graph_settings.hpp), whose refusals are usage errors here.
#pragma once

#include <string>

#include "feudalnav/framework/graph.hpp"

namespace fn::tools {

/// Applies "ACTOR.PARAM=VALUE" (a list as "[a, b]"); throws UsageError when
/// malformed or naming an actor the graph does not have.
void apply_override(GraphSpec& graph, const std::string& setting);

}  // namespace fn::tools
