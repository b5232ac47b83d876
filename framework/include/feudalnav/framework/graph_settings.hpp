// Parameter settings over a loaded graph, before validation: `run --set
// ACTOR.PARAM=VALUE`, a bench config's `set:` and Python's
// Graph.load(set=...) all go through here, so the validator then checks each
// value like one written in the graph file.
#pragma once

#include <string>

#include "feudalnav/framework/graph.hpp"

namespace fn {

/// Sets parameter PARAM of actor ACTOR, `key` being "ACTOR.PARAM", to
/// `value`. Returns why it cannot ("'k' is not ACTOR.PARAM", "the graph F has
/// no actor 'a'"), or "" once set. Names are escaped for printing.
std::string set_actor_param(GraphSpec& graph, const std::string& key, ParamValue value);

/// "ACTOR.PARAM=VALUE" as written after `--set`: VALUE is read by
/// param_value_from_text (`[a, b]` a list) at SourceLocation "--set SETTING".
/// Returns why it cannot apply, or "" once set.
std::string apply_setting(GraphSpec& graph, const std::string& setting);

}  // namespace fn
