// The monitor page: `run --monitor [HOST:]PORT` and `feudalnav monitor`.
// Serves one page (tools/monitor/index.html, monitor.js, embedded in the
// binary) and a WebSocket on the same port that pushes the LiveViews: each
// drawn view as a binary message [u8 pane][u8 view][u64 episode][JPEG] and
// the status JSON as text. Only pages of its own origin may connect.
#pragma once

#include <memory>
#include <string>

#include "feudalnav/framework/web_server.hpp"
#include "monitor/views.hpp"

namespace fn::tools {

class MonitorPage {
 public:
  /// Serves `views` (which it listens to from now on) on `options`.
  MonitorPage(WebServerOptions options, LiveViews& views);
  ~MonitorPage();
  std::string url() const;  ///< http://HOST:PORT/
  /// View messages not sent because a page was too slow to take them.
  std::uint64_t dropped() const;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

}  // namespace fn::tools
