#include "monitor/live_endpoint.hpp"

#include <iostream>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/framework/registry.hpp"

namespace fn::tools {

WebServerOptions parse_endpoint(const std::string& text, const std::string& option) {
  WebServerOptions o;
  std::string port = text;
  if (!text.empty() && text[0] == '[') {  // [IPv6]:PORT, as in a URL
    const auto close = text.find("]:");
    if (close == std::string::npos || close == 1)
      throw UsageError(option + " expects [IPV6]:PORT for an IPv6 address, got '" + text + "'");
    o.host = text.substr(1, close - 1);
    port = text.substr(close + 2);
  } else if (const auto colon = text.rfind(':'); colon != std::string::npos) {
    o.host = text.substr(0, colon);
    port = text.substr(colon + 1);
    if (o.host.find(':') != std::string::npos)
      throw UsageError(option + " expects an IPv6 address in brackets, as in [::1]:PORT, got '" + text + "'");
    if (o.host.empty()) throw UsageError(option + " expects [HOST:]PORT, got '" + text + "'");
  }
  std::size_t used = 0;
  int p = -1;
  try {
    p = std::stoi(port, &used);
  } catch (const std::exception&) {
  }
  if (port.empty() || used != port.size() || p < 0 || p > 65535)
    throw UsageError(option + " expects [HOST:]PORT with a port in 0..65535, got '" + text + "'");
  o.port = p;
  return o;
}

void announce_server(const std::string& what, const WebServerOptions& options, const std::string& url) {
  std::cerr << what << ": " << url << "\n";
  const bool loopback = options.host == "localhost" || options.host.rfind("127.", 0) == 0 || options.host == "::1";
  if (!loopback)
    std::cerr << what << ": WARNING: bound to " << options.host
              << ", reachable from other machines; it serves the run's channels to anyone who connects\n";
}

std::vector<FoxgloveSource> graph_channels(const GraphSpec& graph, const std::string& group) {
  std::vector<FoxgloveSource> out;
  for (const ActorSpec& a : graph.actors) {
    if (!group.empty() && graph.group_of(a.name) != group) continue;
    const auto* entry = ActorRegistry::instance().find(a.type);
    if (!entry) continue;
    auto probe = entry->make();
    for (OutputBase* o : probe->outputs()) out.push_back({a.name + "." + o->name(), &o->type()});
  }
  return out;
}

}  // namespace fn::tools
