// What the live-view servers take from clients (web_server.hpp,
// foxglove_server.hpp): a hostile or broken client gets an error or a closed
// connection, never a crash, a stalled sender or a changed run. The client
// here is a raw socket speaking WebSocket by hand, so that it can send what
// no well-behaved library would.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "feudalnav/framework/executor.hpp"
#include "feudalnav/framework/foxglove_server.hpp"
#include "feudalnav/framework/graph.hpp"
#include "feudalnav/framework/messages.hpp"
#include "feudalnav/framework/web_server.hpp"

namespace {

/// A WebSocket client on a raw TCP socket.
class RawClient {
 public:
  explicit RawClient(int port) : port_(port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(std::uint16_t(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~RawClient() { ::close(fd_); }
  bool connected() const { return connected_; }

  /// Sends the opening handshake; returns the HTTP status line of the answer.
  std::string handshake(const std::string& subprotocol = "foxglove.websocket.v1", const std::string& origin = "",
                        std::string host = "") {
    if (host.empty()) host = "127.0.0.1:" + std::to_string(port_);
    std::string req = "GET / HTTP/1.1\r\nHost: " + host + "\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                      "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n";
    if (!origin.empty()) req += "Origin: " + origin + "\r\n";
    if (!subprotocol.empty()) req += "Sec-WebSocket-Protocol: " + subprotocol + "\r\n";
    raw(req + "\r\n");
    return answer();
  }
  /// The HTTP status line of the server's answer to a handshake sent before.
  std::string answer() {
    while (buf_.find("\r\n\r\n") == std::string::npos)
      if (!fill()) break;
    const auto end = buf_.find("\r\n\r\n");
    const std::string head = buf_.substr(0, buf_.find("\r\n"));
    buf_ = end == std::string::npos ? "" : buf_.substr(end + 4);
    return head;
  }
  void raw(const std::string& bytes) { (void)!::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL); }
  /// A client frame (masked, as clients must send), or an unmasked one when `mask` is false.
  void frame(int opcode, const std::string& payload, bool mask = true) {
    std::string f(1, char(0x80 | opcode));
    const std::size_t n = payload.size();
    const char m = mask ? char(0x80) : 0;
    if (n < 126) f += char(m | char(n));
    else if (n < 65536) f += char(m | 126), f += char(n >> 8), f += char(n & 0xff);
    else {
      f += char(m | 127);
      for (int i = 7; i >= 0; --i) f += char((n >> (8 * i)) & 0xff);
    }
    const char key[4] = {0x12, 0x34, 0x56, 0x78};
    if (mask) f.append(key, 4);
    for (std::size_t i = 0; i < n; ++i) f += mask ? char(payload[i] ^ key[i % 4]) : payload[i];
    raw(f);
  }
  void text(const std::string& s) { frame(1, s); }
  /// The next server frame as (opcode, payload); opcode -1 when the connection closed or timed out.
  std::pair<int, std::string> next(int timeout_ms = 3000) {
    for (;;) {
      if (buf_.size() >= 2) {
        const int op = buf_[0] & 0x0f;
        std::size_t n = std::uint8_t(buf_[1]) & 0x7f, at = 2;
        if (n == 126 && buf_.size() >= 4) n = std::size_t(std::uint8_t(buf_[2])) << 8 | std::uint8_t(buf_[3]), at = 4;
        else if (n == 127 && buf_.size() >= 10) {
          n = 0;
          for (int i = 0; i < 8; ++i) n = n << 8 | std::uint8_t(buf_[2 + i]);
          at = 10;
        }
        if ((n < 126 || at > 2) && buf_.size() >= at + n) {
          std::string p = buf_.substr(at, n);
          buf_.erase(0, at + n);
          return {op, p};
        }
      }
      if (!fill(timeout_ms)) return {-1, ""};
    }
  }
  /// Reads frames until the server closes the connection (true) or `ms` pass.
  bool closed_within(int ms) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    while (std::chrono::steady_clock::now() < end) {
      const auto [op, p] = next(100);
      if (op == 8) return true;
      if (op == -1 && eof_) return true;
    }
    return false;
  }
  /// The next text frame whose payload contains `what`, or "".
  std::string text_with(const std::string& what, int ms = 3000) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    while (std::chrono::steady_clock::now() < end) {
      const auto [op, p] = next(200);
      if (op == 1 && p.find(what) != std::string::npos) return p;
      if (op == -1 && eof_) return "";
    }
    return "";
  }

 private:
  bool fill(int timeout_ms = 3000) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return false;
    char b[65536];
    const ssize_t n = ::recv(fd_, b, sizeof b, 0);
    if (n <= 0) {
      eof_ = true;
      return false;
    }
    buf_.append(b, std::size_t(n));
    return true;
  }
  int port_;
  int fd_ = -1;
  bool connected_ = false, eof_ = false;
  std::string buf_;
};

std::unique_ptr<fn::FoxgloveServer> foxglove(fn::WebServerOptions o = {}) {
  return std::make_unique<fn::FoxgloveServer>(o, "test", std::vector<fn::FoxgloveSource>{{"cam.frame", &fn::message_type<fn_Image>()}}, 1);
}

TEST(WebServer, BindsToLocalhostByDefaultAndNamesAnAddressItCannotUse) {
  auto s = foxglove();
  EXPECT_EQ(s->url().rfind("ws://127.0.0.1:", 0), 0u) << s->url();
  fn::WebServerOptions bad;
  bad.host = "not-an-address";
  try {
    foxglove(bad);
    FAIL() << "bound to a host that is not an address";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not-an-address"), std::string::npos) << e.what();
  }
  fn::WebServerOptions taken;
  taken.port = s->port();
  EXPECT_THROW(foxglove(taken), std::runtime_error);
  // On IPv6 loopback the URL puts the address in brackets, as a browser needs it.
  fn::WebServerOptions v6;
  v6.host = "::1";
  try {
    auto s6 = foxglove(v6);
    EXPECT_EQ(s6->url(), "ws://[::1]:" + std::to_string(s6->port()));
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).find("cannot serve") == std::string::npos) throw;  // no IPv6 here: nothing to check
  }
}

TEST(WebServer, AClientWithoutTheSubprotocolIsRefused) {
  auto s = foxglove();
  RawClient c(s->port());
  EXPECT_NE(c.handshake("").find("400"), std::string::npos);
}

// The monitor page's socket: a page of another site (a browser tab the user
// happens to have open) may not read the run.
TEST(WebServer, PagesOfOtherOriginsAreRefusedWhenSameOriginOnly) {
  fn::WebServerOptions o;
  o.same_origin_only = true;
  fn::WebServer s(o, {});
  const std::string self = "127.0.0.1:" + std::to_string(s.port());
  RawClient evil(s.port()), rebound(s.port()), own(s.port()), tool(s.port());
  EXPECT_NE(evil.handshake("", "http://evil.example").find("403"), std::string::npos);
  // DNS rebinding: the attacker's name resolves to 127.0.0.1, so Origin and Host agree, on its name.
  EXPECT_NE(rebound.handshake("", "http://evil.example:" + std::to_string(s.port()), "evil.example:" + std::to_string(s.port()))
                .find("403"),
            std::string::npos);
  EXPECT_NE(own.handshake("", "http://" + self).find("101"), std::string::npos);
  EXPECT_NE(tool.handshake("").find("101"), std::string::npos);  // no Origin: not a browser
}

TEST(FoxgloveServer, BrowserPagesConnectOnlyFromFoxglovesOwnApp) {
  auto s = foxglove();
  RawClient page(s->port()), app(s->port()), desktop(s->port());
  EXPECT_NE(page.handshake("foxglove.websocket.v1", "https://evil.example").find("403"), std::string::npos);
  EXPECT_NE(app.handshake("foxglove.websocket.v1", "https://app.foxglove.dev").find("101"), std::string::npos);
  EXPECT_NE(desktop.handshake("foxglove.websocket.v1").find("101"), std::string::npos);
}

// An operation name cut in the middle of a UTF-8 character once made the
// server's error reply throw, which ended serving for every client.
TEST(FoxgloveServer, ANameThatIsNotUtf8WhenCutDoesNotStopTheServer) {
  auto s = foxglove();
  RawClient c(s->port());
  c.handshake();
  c.text("{\"op\":\"" + std::string(63, 'a') + "\xc3\xa9\"}");
  EXPECT_NE(c.text_with("unsupported operation"), "");
  RawClient later(s->port());
  EXPECT_NE(later.handshake().find("101"), std::string::npos);
  EXPECT_NE(later.text_with("\"serverInfo\""), "");
}

TEST(WebServer, MalformedFramesAndOversizedMessagesCloseOnlyThatConnection) {
  auto s = foxglove();
  {
    RawClient c(s->port());
    EXPECT_NE(c.handshake().find("101"), std::string::npos);
    c.frame(1, "{\"op\":\"subscribe\"}", false);  // unmasked: a protocol error from a client
    EXPECT_TRUE(c.closed_within(3000));
  }
  {
    RawClient c(s->port());
    c.handshake();
    c.frame(3, "reserved opcode");
    EXPECT_TRUE(c.closed_within(3000));
  }
  {
    RawClient c(s->port());
    c.handshake();
    c.text(std::string(200 * 1024, 'x'));  // over max_message_bytes (64 KiB)
    EXPECT_TRUE(c.closed_within(3000));
  }
  {
    RawClient c(s->port());
    c.raw("this is not HTTP\r\n\r\n");
    EXPECT_TRUE(c.closed_within(3000));
  }
  // The server still serves.
  RawClient ok(s->port());
  EXPECT_NE(ok.handshake().find("101"), std::string::npos);
  EXPECT_NE(ok.text_with("\"serverInfo\""), "");
}

TEST(FoxgloveServer, UnknownOperationsAndBadJsonGetErrorsThenTheDoor) {
  auto s = foxglove();
  RawClient c(s->port());
  c.handshake();
  ASSERT_NE(c.text_with("\"advertise\""), "");
  c.text("{\"op\":\"publish\",\"x\":1}");
  EXPECT_NE(c.text_with("unsupported operation 'publish'"), "");
  c.text("not json {");
  EXPECT_NE(c.text_with("malformed message"), "");
  c.text("{\"op\":\"subscribe\",\"subscriptions\":[{\"id\":1,\"channelId\":999}]}");
  EXPECT_NE(c.text_with("no channel 999"), "");
  for (int i = 0; i < fn::FoxgloveServer::kMaxClientErrors; ++i) c.text("[]");
  EXPECT_TRUE(c.closed_within(3000));
}

TEST(FoxgloveServer, AFloodOfSubscriptionsClosesTheConnection) {
  auto s = foxglove();
  RawClient c(s->port());
  c.handshake();
  // Sent in batches under the message limit: the count, not the size, is what is refused.
  for (int id = 0; id < fn::FoxgloveServer::kMaxSubscriptions + 10;) {
    std::string batch;
    for (int k = 0; k < 200 && id < fn::FoxgloveServer::kMaxSubscriptions + 10; ++k, ++id)
      batch += (k ? "," : "") + std::string("{\"id\":") + std::to_string(id) + ",\"channelId\":1}";
    c.text("{\"op\":\"subscribe\",\"subscriptions\":[" + batch + "]}");
  }
  EXPECT_NE(c.text_with("more than " + std::to_string(fn::FoxgloveServer::kMaxSubscriptions) + " subscriptions"), "");
  EXPECT_TRUE(c.closed_within(3000));
}

TEST(WebServer, ABurstOfHandshakesCannotPassTheLimit) {
  fn::WebServerOptions o;
  o.max_connections = 3;
  fn::WebServer s(o, {});
  std::vector<std::unique_ptr<RawClient>> clients;
  for (int i = 0; i < 12; ++i) clients.push_back(std::make_unique<RawClient>(s.port()));
  // Every request goes out before any answer is read.
  const std::string req = "GET / HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(s.port()) +
                          "\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                          "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n";
  for (auto& c : clients) c->raw(req);
  int opened = 0, refused = 0;
  for (auto& c : clients) {
    const std::string status = c->answer();
    opened += status.find("101") != std::string::npos;
    refused += status.find("503") != std::string::npos;
  }
  EXPECT_EQ(opened, 3);
  EXPECT_EQ(refused, 9);
}

TEST(WebServer, ConnectionsBeyondTheLimitAreRefused) {
  fn::WebServerOptions o;
  o.max_connections = 2;
  auto s = foxglove(o);
  RawClient a(s->port()), b(s->port()), c(s->port());
  EXPECT_NE(a.handshake().find("101"), std::string::npos);
  EXPECT_NE(b.handshake().find("101"), std::string::npos);
  EXPECT_NE(c.handshake().find("503"), std::string::npos);
}

// Clients that stop reading must not hold the connection slots for ever.
TEST(WebServer, AClientThatReadsNothingIsClosedAndOneThatReadsIsNot) {
  fn::WebServerOptions o;
  o.max_queued_bytes = 64 << 10;
  o.stall_seconds = 0.5;
  std::mutex m;
  std::vector<fn::WebServer::ConnectionId> ids;
  fn::WebServer::Handlers h;
  h.on_open = [&](fn::WebServer::ConnectionId id) {
    std::lock_guard<std::mutex> lock(m);
    ids.push_back(id);
  };
  fn::WebServer s(o, h);
  RawClient deaf(s.port()), reader(s.port());
  ASSERT_NE(deaf.handshake("").find("101"), std::string::npos);
  ASSERT_NE(reader.handshake("").find("101"), std::string::npos);
  for (int i = 0; i < 200 && s.connections() < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(s.connections(), 2);
  std::vector<fn::WebServer::ConnectionId> both;
  {
    std::lock_guard<std::mutex> lock(m);
    both = ids;
  }
  const std::string payload(32 << 10, 'x');
  std::size_t read = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (s.connections() > 1 && std::chrono::steady_clock::now() < end) {
    for (const auto id : both) s.send_binary(id, payload);
    for (auto f = reader.next(1); f.first != -1; f = reader.next(1)) read += f.second.size();
  }
  EXPECT_EQ(s.connections(), 1) << "the client that reads nothing still holds its slot";
  EXPECT_GT(s.dropped(), 0u);
  // The one left is the reader, and it is still served.
  EXPECT_TRUE(s.send_binary(both[1], "still here"));
  bool got = false;
  for (int i = 0; i < 200 && !got; ++i) {
    const auto f = reader.next(20);
    got = f.first == 2 && f.second == "still here";
  }
  EXPECT_TRUE(got);
  EXPECT_GT(read, payload.size());
}

// A client that subscribes and never reads: the run neither waits nor changes.
TEST(FoxgloveServer, AClientThatNeverReadsNeitherBlocksNorChangesTheRun) {
  const fn::GraphSpec g = fn::parse_graph(R"(
name: fox
max_ticks: 400
actors:
  camera:   {type: FrameSource, params: {width: 160, height: 120, channels: 3, end_at: 200}}
  consumer: {type: FrameSink}
connect:
  - camera.frame -> consumer.frame
)", "fox.yaml");
  fn::ExecutorOptions o;
  o.threads = 1;
  o.digest = true;
  std::vector<fn::EpisodeResult> plain;
  {
    fn::Executor ex(g, o);
    plain = ex.run(fn::make_episodes(2, 5));
  }
  fn::WebServerOptions wo;
  wo.max_queued_bytes = 256 << 10;
  auto s = std::make_shared<fn::FoxgloveServer>(
      wo, "fox", std::vector<fn::FoxgloveSource>{{"camera.frame", &fn::message_type<fn_Image>()}}, 1);
  RawClient c(s->port());
  c.handshake();
  c.text("{\"op\":\"subscribe\",\"subscriptions\":[{\"id\":1,\"channelId\":1},{\"id\":2,\"channelId\":2}]}");
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  o.observers.push_back(s);
  fn::Executor ex(g, o);
  const auto watched = ex.run(fn::make_episodes(2, 5));  // 400 frames of 58 KB, twice: far over the 256 KB queue
  ASSERT_EQ(watched.size(), plain.size());
  for (std::size_t i = 0; i < plain.size(); ++i) EXPECT_EQ(watched[i].digests, plain[i].digests);
  EXPECT_GT(s->dropped(), 0u);
}

}  // namespace
