// What `run --foxglove`, `run --monitor` and `feudalnav monitor` share: the
// [HOST:]PORT they serve on, and the channels of a graph with their types.
#pragma once

#include <string>
#include <vector>

#include "feudalnav/framework/foxglove_server.hpp"
#include "feudalnav/framework/graph.hpp"
#include "feudalnav/framework/web_server.hpp"

namespace fn::tools {

/// Parses "PORT" (localhost) or "HOST:PORT"; throws UsageError on anything else.
WebServerOptions parse_endpoint(const std::string& text, const std::string& option);

/// Prints where a server listens, and a warning when it is reachable from
/// other machines (bound to anything but loopback).
void announce_server(const std::string& what, const WebServerOptions& options, const std::string& url);

/// Every output of the graph's actors that run in `group` ("" = all), as "actor.port" and its type.
std::vector<FoxgloveSource> graph_channels(const GraphSpec& graph, const std::string& group);

}  // namespace fn::tools
