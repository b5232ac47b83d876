#include "cli/graph_override.hpp"

#include "cli/cli.hpp"
#include "feudalnav/framework/yaml_reader.hpp"

namespace fn::tools {

void set_param(GraphSpec& graph, const std::string& actor, const std::string& param, const ParamValue& value,
               const std::string& what) {
  for (auto& a : graph.actors) {
    if (a.name != actor) continue;
    a.params[param] = value;
    return;
  }
  throw UsageError(what + ": the graph " + graph.file + " has no actor '" + actor + "'");
}

void apply_override(GraphSpec& graph, const std::string& setting) {
  const auto eq = setting.find('='), dot = setting.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq)
    throw UsageError("--set expects ACTOR.PARAM=VALUE, got '" + setting + "'");
  const std::string actor = setting.substr(0, dot), key = setting.substr(dot + 1, eq - dot - 1);
  const std::string value = setting.substr(eq + 1);
  set_param(graph, actor, key, param_value_from_text(value, SourceLocation::command_line("--set " + setting)), "--set " + setting);
}

}  // namespace fn::tools
