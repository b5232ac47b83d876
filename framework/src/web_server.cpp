#include "feudalnav/framework/web_server.hpp"

#define ASIO_STANDALONE
#define _WEBSOCKETPP_CPP11_STL_
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

namespace fn {

namespace {
using Server = websocketpp::server<websocketpp::config::asio>;
using Handle = websocketpp::connection_hdl;

std::string bind_address(const std::string& host) { return host == "localhost" ? "127.0.0.1" : host; }
}  // namespace

struct WebServer::Impl {
  struct Connection {
    Handle handle;
    std::atomic<std::size_t> queued{0};  // posted to the server thread, not yet handed to websocketpp
    // On the server thread only: since when every message to it has been dropped (a stalled client).
    bool full = false;
    std::chrono::steady_clock::time_point full_since;
  };

  WebServerOptions options;
  Handlers handlers;
  std::map<std::string, WebAsset> assets;
  Server server;
  std::thread thread;
  std::atomic<bool> running{false};
  int port = 0;
  mutable std::mutex mutex;
  std::map<ConnectionId, std::shared_ptr<Connection>> by_id;
  std::map<Handle, ConnectionId, std::owner_less<Handle>> by_handle;
  std::set<Handle, std::owner_less<Handle>> pending;  // handshakes accepted, not yet open
  ConnectionId next_id = 1;
  std::atomic<std::uint64_t> dropped{0};

  /// Whether the Host header names this server: a loopback name or the bound
  /// address, with the bound port. A DNS-rebinding page sends its own name.
  bool host_is_ours(const std::string& host) const {
    const std::string p = ":" + std::to_string(port);
    for (const std::string& name : {std::string("127.0.0.1"), std::string("localhost"), std::string("[::1]"), options.host})
      if (host == name + p) return true;
    return options.host == "0.0.0.0";  // serving every interface: any name that reaches it (printed as such)
  }

  bool validate(Handle h) {
    Server::connection_ptr con = server.get_con_from_hdl(h);
    if (!host_is_ours(con->get_request_header("Host"))) {
      con->set_status(websocketpp::http::status_code::forbidden);
      con->set_body("this server answers only to its own address\n");
      return false;
    }
    const std::string origin = con->get_origin();
    const bool own = origin == "http://" + con->get_request_header("Host");
    const bool allowed =
        std::find(options.allowed_origins.begin(), options.allowed_origins.end(), origin) != options.allowed_origins.end();
    if (!origin.empty() && !(options.same_origin_only && own) && !allowed) {
      con->set_status(websocketpp::http::status_code::forbidden);
      con->set_body("connections are not accepted from pages of " + origin + "\n");
      return false;
    }
    if (!options.subprotocol.empty()) {
      const auto& asked = con->get_requested_subprotocols();
      if (std::find(asked.begin(), asked.end(), options.subprotocol) == asked.end()) {
        con->set_status(websocketpp::http::status_code::bad_request);
        con->set_body("this server speaks the WebSocket subprotocol " + options.subprotocol + "\n");
        return false;
      }
      con->select_subprotocol(options.subprotocol);
    }
    // Handshakes accepted but not yet open count against the limit too, so a
    // burst of them cannot pass it.
    std::lock_guard<std::mutex> lock(mutex);
    if (int(by_id.size() + pending.size()) >= options.max_connections) {
      con->set_status(websocketpp::http::status_code::service_unavailable);
      con->set_body("too many connections (at most " + std::to_string(options.max_connections) + ")\n");
      return false;
    }
    pending.insert(h);
    return true;
  }

  /// A handshake accepted by validate() that never opened.
  void failed(Handle h) {
    std::lock_guard<std::mutex> lock(mutex);
    pending.erase(h);
  }

  void http(Handle h) {
    Server::connection_ptr con = server.get_con_from_hdl(h);
    con->append_header("X-Content-Type-Options", "nosniff");
    if (!host_is_ours(con->get_request_header("Host"))) {
      con->set_status(websocketpp::http::status_code::forbidden);
      con->set_body("this server answers only to its own address\n");
      return;
    }
    std::string resource = con->get_resource();
    resource = resource.substr(0, resource.find('?'));
    const auto it = assets.find(resource);
    con->append_header("Cache-Control", "no-store");
    if (con->get_request().get_method() != "GET" || it == assets.end()) {
      con->set_status(websocketpp::http::status_code::not_found);
      con->set_body("not found\n");
      return;
    }
    con->append_header("Content-Type", it->second.content_type);
    // The page may load only its own script and images, and talk only to this server.
    con->append_header("Content-Security-Policy",
                       "default-src 'self'; img-src 'self' blob: data:; style-src 'self' 'unsafe-inline'; "
                       "connect-src 'self' ws://" + con->get_request_header("Host"));
    con->set_status(websocketpp::http::status_code::ok);
    con->set_body(it->second.body);
  }

  void open(Handle h) {
    ConnectionId id;
    {
      std::lock_guard<std::mutex> lock(mutex);
      id = next_id++;
      pending.erase(h);
      auto c = std::make_shared<Connection>();
      c->handle = h;
      by_id[id] = c;
      by_handle[h] = id;
    }
    guarded(h, [&] {
      if (handlers.on_open) handlers.on_open(id);
    });
  }

  /// Runs a handler; an exception closes that connection only (websocketpp
  /// would let it end the server's thread, and serving for every client).
  template <class F>
  void guarded(Handle h, F&& f) {
    try {
      f();
    } catch (const std::exception&) {
      std::error_code ec;
      server.close(h, websocketpp::close::status::internal_endpoint_error, "server error", ec);
    }
  }

  void closed(Handle h) {
    ConnectionId id = 0;
    {
      std::lock_guard<std::mutex> lock(mutex);
      const auto it = by_handle.find(h);
      if (it == by_handle.end()) return;
      id = it->second;
      by_id.erase(id);
      by_handle.erase(it);
    }
    try {
      if (handlers.on_close) handlers.on_close(id);
    } catch (const std::exception&) {
    }
  }

  void message(Handle h, Server::message_ptr m) {
    ConnectionId id = 0;
    {
      std::lock_guard<std::mutex> lock(mutex);
      const auto it = by_handle.find(h);
      if (it == by_handle.end()) return;
      id = it->second;
    }
    guarded(h, [&] {
      if (m->get_opcode() == websocketpp::frame::opcode::text) {
        if (handlers.on_text) handlers.on_text(id, m->get_payload());
      } else if (handlers.on_binary) {
        handlers.on_binary(id, m->get_payload());
      }
    });
  }

  bool send(ConnectionId id, std::string payload, websocketpp::frame::opcode::value op) {
    std::shared_ptr<Connection> c;
    {
      std::lock_guard<std::mutex> lock(mutex);
      const auto it = by_id.find(id);
      if (it != by_id.end()) c = it->second;
    }
    const std::size_t n = payload.size();
    if (!c || c->queued.load() + n > options.max_queued_bytes) {
      ++dropped;
      return false;
    }
    c->queued += n;
    asio::post(server.get_io_service(), [this, c, p = std::move(payload), op] {
      c->queued -= p.size();
      std::error_code ec;
      Server::connection_ptr con = server.get_con_from_hdl(c->handle, ec);
      if (ec || con->get_state() != websocketpp::session::state::open) return;
      // A slow client: what websocketpp holds for it already is the bound.
      if (con->get_buffered_amount() + p.size() > options.max_queued_bytes) {
        ++dropped;
        const auto now = std::chrono::steady_clock::now();
        if (!c->full) {
          c->full = true;
          c->full_since = now;
        } else if (options.stall_seconds > 0 &&
                   now - c->full_since > std::chrono::duration<double>(options.stall_seconds)) {
          // It has read nothing for that long: free its slot for a client that reads. (websocketpp
          // ends the connection when the close handshake times out, the client being deaf.)
          c->full = false;
          server.close(c->handle, websocketpp::close::status::policy_violation, "too slow: reads nothing", ec);
        }
        return;
      }
      c->full = false;
      server.send(c->handle, p, op, ec);
    });
    return true;
  }
};

WebServer::WebServer(WebServerOptions options, Handlers handlers, std::map<std::string, WebAsset> assets)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.options = std::move(options);
  d.handlers = std::move(handlers);
  d.assets = std::move(assets);
  d.server.clear_access_channels(websocketpp::log::alevel::all);
  d.server.clear_error_channels(websocketpp::log::elevel::all);
  d.server.init_asio();
  d.server.set_reuse_addr(true);
  d.server.set_max_message_size(d.options.max_message_bytes);
  d.server.set_max_http_body_size(d.options.max_message_bytes);
  d.server.set_validate_handler([&d](Handle h) { return d.validate(h); });
  d.server.set_http_handler([&d](Handle h) { d.http(h); });
  d.server.set_open_handler([&d](Handle h) { d.open(h); });
  d.server.set_close_handler([&d](Handle h) { d.closed(h); });
  d.server.set_fail_handler([&d](Handle h) { d.failed(h); });
  d.server.set_message_handler([&d](Handle h, Server::message_ptr m) { d.message(h, m); });
  const std::string where = d.options.host + ":" + std::to_string(d.options.port);
  std::error_code ec;
  const asio::ip::address address = asio::ip::make_address(bind_address(d.options.host), ec);
  if (ec) throw std::runtime_error("cannot serve on " + where + ": '" + d.options.host + "' is not an IP address");
  d.server.listen(asio::ip::tcp::endpoint(address, static_cast<unsigned short>(d.options.port)), ec);
  if (ec) throw std::runtime_error("cannot serve on " + where + ": " + ec.message());
  d.port = d.server.get_local_endpoint(ec).port();
  d.server.start_accept(ec);
  if (ec) throw std::runtime_error("cannot serve on " + where + ": " + ec.message());
  d.running = true;
  d.thread = std::thread([&d] {
    try {
      d.server.run();
    } catch (...) {
      // An exception escaping a handler ends serving, never the run.
    }
    d.running = false;
  });
}

WebServer::~WebServer() { stop(); }

void WebServer::stop() {
  Impl& d = *impl_;
  if (!d.thread.joinable()) return;
  asio::post(d.server.get_io_service(), [&d] {
    std::error_code ec;
    d.server.stop_listening(ec);
    std::vector<Handle> open;
    {
      std::lock_guard<std::mutex> lock(d.mutex);
      for (const auto& [id, c] : d.by_id) open.push_back(c->handle);
    }
    for (const Handle& h : open) d.server.close(h, websocketpp::close::status::going_away, "server stopping", ec);
  });
  // Give clients a moment to answer the close handshake, then stop regardless.
  for (int i = 0; i < 100 && d.running; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  d.server.stop();
  if (d.thread.joinable()) d.thread.join();
}

int WebServer::port() const { return impl_->port; }

std::string WebServer::url(const std::string& scheme) const {
  std::string host = impl_->options.host == "0.0.0.0" ? "127.0.0.1" : impl_->options.host == "::" ? "::1" : impl_->options.host;
  if (host.find(':') != std::string::npos) host = "[" + host + "]";  // an IPv6 address in a URL
  return scheme + "://" + host + ":" + std::to_string(impl_->port);
}

bool WebServer::send_text(ConnectionId id, std::string text) {
  return impl_->send(id, std::move(text), websocketpp::frame::opcode::text);
}

bool WebServer::send_binary(ConnectionId id, std::string bytes) {
  return impl_->send(id, std::move(bytes), websocketpp::frame::opcode::binary);
}

void WebServer::close(ConnectionId id, const std::string& reason) {
  std::shared_ptr<Impl::Connection> c;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    const auto it = impl_->by_id.find(id);
    if (it == impl_->by_id.end()) return;
    c = it->second;
  }
  asio::post(impl_->server.get_io_service(), [this, c, reason] {
    std::error_code ec;
    impl_->server.close(c->handle, websocketpp::close::status::policy_violation, reason.substr(0, 120), ec);
  });
}

std::uint64_t WebServer::dropped() const { return impl_->dropped.load(); }

int WebServer::connections() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return int(impl_->by_id.size());
}

}  // namespace fn
