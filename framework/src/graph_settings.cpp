#include "feudalnav/framework/graph_settings.hpp"

#include "feudalnav/framework/yaml_reader.hpp"

namespace fn {

std::string set_actor_param(GraphSpec& graph, const std::string& key, ParamValue value) {
  const auto dot = key.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == key.size())
    return "'" + printable(key) + "' is not ACTOR.PARAM";
  ActorSpec* actor = nullptr;
  for (auto& a : graph.actors)
    if (a.name == key.substr(0, dot)) actor = &a;
  if (!actor) return "the graph " + graph.file + " has no actor '" + printable(key.substr(0, dot)) + "'";
  actor->params[key.substr(dot + 1)] = std::move(value);
  return "";
}

std::string apply_setting(GraphSpec& graph, const std::string& setting) {
  const auto eq = setting.find('=');
  if (eq == std::string::npos || setting.substr(0, eq).find('.') == std::string::npos)
    return "expects ACTOR.PARAM=VALUE, got '" + printable(setting) + "'";
  return set_actor_param(graph, setting.substr(0, eq),
                         param_value_from_text(setting.substr(eq + 1), SourceLocation::command_line("--set " + setting)));
}

}  // namespace fn
