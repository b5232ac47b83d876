#include "cli/graph_override.hpp"

#include <sstream>

#include "cli/cli.hpp"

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
  ParamValue v;
  v.where = SourceLocation("--set " + setting, 0, 0);
  if (!value.empty() && value.front() == '[' && value.back() == ']') {
    v.is_list = true;
    std::stringstream items(value.substr(1, value.size() - 2));
    for (std::string item; std::getline(items, item, ',');) {
      item.erase(0, item.find_first_not_of(' '));
      item.erase(item.find_last_not_of(' ') + 1);
      if (!item.empty()) v.list.push_back(item);
    }
  } else {
    v.scalar = value;
  }
  set_param(graph, actor, key, v, "--set " + setting);
}

}  // namespace fn::tools
