// Parameter overrides applied to a loaded graph before validation (`run --set`,
// a bench config's `set:`), so that the validator checks them like any value.
#pragma once

#include <string>

#include "feudalnav/framework/graph.hpp"

namespace fn::tools {

/// Sets `actor`.`param` = `value`; throws UsageError when the graph has no such actor.
void set_param(GraphSpec& graph, const std::string& actor, const std::string& param, const ParamValue& value,
               const std::string& what);

/// Applies "ACTOR.PARAM=VALUE" (a list as "[a, b]"); throws UsageError when malformed.
void apply_override(GraphSpec& graph, const std::string& setting);

}  // namespace fn::tools
