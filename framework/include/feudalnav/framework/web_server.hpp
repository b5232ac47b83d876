// A small HTTP + WebSocket server on its own thread, for watching runs: the
// Foxglove connection (foxglove_server.hpp) and the monitor page. It is built
// to stay out of a run's way and to survive what clients send:
//   - it binds to localhost unless given another address (the caller prints it);
//   - a client's message larger than `max_message_bytes`, a malformed frame or
//     a protocol error closes that connection (websocketpp checks framing);
//   - sends never block the caller: each connection has a bound on the bytes
//     queued for it, past which messages to it are dropped and counted; a
//     client whose every message is dropped for `stall_seconds` (it reads
//     nothing) is closed, so that stalled clients cannot hold every slot;
//   - at most `max_connections` clients; more are refused with HTTP 503;
//   - requests must name this server by a loopback name or its bound address
//     in their Host header (a DNS-rebinding page names its own), and a page
//     of another origin may open a WebSocket only where options allow it;
//   - an exception in a handler closes that connection, never the server.
// websocketpp and asio stay inside web_server.cpp.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace fn {

struct WebServerOptions {
  std::string host = "127.0.0.1";  ///< "localhost" is 127.0.0.1; "0.0.0.0" = every interface
  int port = 0;                    ///< 0 = any free port (see WebServer::port())
  /// WebSocket subprotocol clients must ask for ("" = none required).
  std::string subprotocol;
  /// Accept WebSocket connections only from pages of this server's own origin
  /// (the monitor page), or from clients that send no Origin (tools).
  bool same_origin_only = false;
  /// Browser origins accepted besides (e.g. Foxglove's web app); a client
  /// that sends no Origin is not a browser page and is always accepted.
  std::vector<std::string> allowed_origins;
  std::size_t max_message_bytes = 64 * 1024;       ///< largest message a client may send
  std::size_t max_queued_bytes = 16u << 20;        ///< per connection, before dropping
  /// A client whose queue stays full this long, every message to it dropped,
  /// is closed (0 = never). A slow client that reads some is not.
  double stall_seconds = 30;
  int max_connections = 16;
};

/// A file served over HTTP GET (the monitor page and its script).
struct WebAsset {
  std::string content_type;
  std::string body;
};

class WebServer {
 public:
  using ConnectionId = std::uint64_t;
  struct Handlers {
    std::function<void(ConnectionId)> on_open;
    std::function<void(ConnectionId, const std::string& text)> on_text;
    std::function<void(ConnectionId, const std::string& bytes)> on_binary;
    std::function<void(ConnectionId)> on_close;
  };

  /// Binds and starts serving; throws std::runtime_error naming the address
  /// when it cannot bind (in use, not an address of this machine).
  WebServer(WebServerOptions options, Handlers handlers, std::map<std::string, WebAsset> assets = {});
  /// Closes every connection and stops the thread (stop()).
  ~WebServer();
  /// Closes every connection, giving clients up to a second to answer, and
  /// stops the thread; handlers are not called after it returns. Idempotent.
  void stop();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  /// The port bound (useful with port 0).
  int port() const;
  /// "http://HOST:PORT" (or ws://) as bound.
  std::string url(const std::string& scheme = "http") const;
  /// Queues a text or binary message to one connection; never blocks. Returns
  /// false (and counts a drop) when the connection's queue is full or it is gone.
  bool send_text(ConnectionId id, std::string text);
  bool send_binary(ConnectionId id, std::string bytes);
  /// Closes one connection, with a reason the client sees.
  void close(ConnectionId id, const std::string& reason);
  /// Messages dropped because a client's queue was full.
  std::uint64_t dropped() const;
  /// Connections open now.
  int connections() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fn
