#include "monitor/page.hpp"

#include <map>
#include <mutex>
#include <set>

extern const char feudalnav_monitor_html[];  // tools/monitor/index.html
extern const char feudalnav_monitor_js[];    // tools/monitor/monitor.js

namespace fn::tools {

struct MonitorPage::Impl {
  std::mutex mutex;
  std::unique_ptr<WebServer> server;  // reset by ~MonitorPage; the views may still call in
  std::set<WebServer::ConnectionId> clients;
  std::map<std::pair<int, int>, std::string> latest;  // (pane, view) -> its last message, for pages that join late
  std::string status;
  LiveViews* views = nullptr;

  std::vector<WebServer::ConnectionId> all() {
    std::lock_guard<std::mutex> lock(mutex);
    return {clients.begin(), clients.end()};
  }
};

MonitorPage::MonitorPage(WebServerOptions options, LiveViews& views)
    : impl_(std::make_shared<Impl>()) {
  std::weak_ptr<Impl> weak = impl_;
  impl_->views = &views;
  WebServer::Handlers h;
  h.on_open = [weak](WebServer::ConnectionId id) {
    if (auto d = weak.lock()) {
      std::lock_guard<std::mutex> lock(d->mutex);
      d->clients.insert(id);
      // A page that joins mid-episode gets the goal (sent once per episode) and the rest at once.
      if (d->server)
        for (const auto& [key, msg] : d->latest) d->server->send_binary(id, msg);
      if (d->server && !d->status.empty()) d->server->send_text(id, d->status);
    }
  };
  h.on_close = [weak](WebServer::ConnectionId id) {
    if (auto d = weak.lock()) {
      std::lock_guard<std::mutex> lock(d->mutex);
      d->clients.erase(id);
    }
  };
  // The page only listens: a client that sends anything is not the page.
  auto refuse = [weak](WebServer::ConnectionId id, const std::string&) {
    if (auto d = weak.lock()) {
      std::lock_guard<std::mutex> lock(d->mutex);
      if (d->server) d->server->close(id, "the monitor takes no messages");
    }
  };
  h.on_text = refuse;
  h.on_binary = refuse;
  options.same_origin_only = true;
  std::map<std::string, WebAsset> assets = {{"/", {"text/html; charset=utf-8", feudalnav_monitor_html}},
                                            {"/index.html", {"text/html; charset=utf-8", feudalnav_monitor_html}},
                                            {"/monitor.js", {"text/javascript; charset=utf-8", feudalnav_monitor_js}}};
  impl_->server = std::make_unique<WebServer>(std::move(options), std::move(h), std::move(assets));
  views.add_view_listener([weak](int pane, int view, std::uint64_t episode, const std::string& jpeg) {
    auto d = weak.lock();
    if (!d) return;
    std::string msg(10, '\0');
    msg[0] = char(pane);
    msg[1] = char(view);
    for (int i = 0; i < 8; ++i) msg[2 + i] = char(episode >> (8 * i));
    msg += jpeg;
    std::lock_guard<std::mutex> lock(d->mutex);
    if (!d->server) return;
    for (auto c : d->clients) d->server->send_binary(c, msg);
    d->latest[{pane, view}] = std::move(msg);
  }, [](int, int) {
    // Always drawn: a page that opens later gets the latest of each view at once.
    return true;
  });
  views.add_status_listener([weak](const std::string& json) {
    auto d = weak.lock();
    if (!d) return;
    std::lock_guard<std::mutex> lock(d->mutex);
    if (!d->server) return;
    for (auto c : d->clients) d->server->send_text(c, json);
    d->status = json;
  });
}

MonitorPage::~MonitorPage() {
  std::unique_ptr<WebServer> server;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    server = std::move(impl_->server);
  }
  if (server) server->stop();  // outside the lock: its handlers take it
}

std::string MonitorPage::url() const { return impl_->server->url("http") + "/"; }
std::uint64_t MonitorPage::dropped() const { return impl_->server->dropped(); }

}  // namespace fn::tools
