#include "feudalnav/framework/foxglove_server.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <set>

#include "feudalnav/framework/cdr.hpp"
#include "feudalnav/framework/idl_schema.hpp"

namespace fn {

namespace {
using json = nlohmann::json;

constexpr char kSubprotocol[] = "foxglove.websocket.v1";

/// Little-endian CDR (XCDR1, kind CDR_LE) writer for the foxglove image types;
/// alignment counts from after the 4-byte encapsulation header.
struct CdrOut {
  std::string b = std::string("\x00\x01\x00\x00", 4);
  void align(std::size_t n) {
    while ((b.size() - 4) % n) b.push_back('\0');
  }
  void u32(std::uint32_t v) {
    align(4);
    for (int i = 0; i < 4; ++i) b.push_back(char(v >> (8 * i)));
  }
  void str(const std::string& s) {
    u32(std::uint32_t(s.size() + 1));
    b += s;
    b.push_back('\0');
  }
  void bytes(const void* p, std::size_t n) {
    u32(std::uint32_t(n));
    b.append(static_cast<const char*>(p), n);
  }
  void time(std::uint64_t ns) {
    u32(std::uint32_t(ns / 1000000000u));
    u32(std::uint32_t(ns % 1000000000u));
  }
};

std::uint64_t now_ns() {
  return std::uint64_t(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

std::string message_frame(std::uint32_t subscription, std::uint64_t time_ns, const std::string& payload) {
  std::string f(13, '\0');
  f[0] = 0x01;  // MessageData
  for (int i = 0; i < 4; ++i) f[1 + i] = char(subscription >> (8 * i));
  for (int i = 0; i < 8; ++i) f[5 + i] = char(time_ns >> (8 * i));
  return f + payload;
}

/// foxglove::RawImage of an image sample, or "" when its layout has no Foxglove encoding.
std::string raw_image(const MessageType& type, const void* sample, std::uint64_t time_ns, const std::string& frame) {
  int w, h, c, enc;
  const std::uint8_t* data;
  if (!type.as_image(sample, w, h, c, enc, data) || w <= 0 || h <= 0) return "";
  std::string encoding;
  std::size_t value = 1;
  if (enc == 0 && c == 3) encoding = "rgb8";
  else if (enc == 0 && c == 4) encoding = "rgba8";
  else if (enc == 0 && c == 1) encoding = "mono8";
  else if (enc == 1 && c == 1) encoding = "32FC1", value = 4;
  else return "";
  CdrOut o;
  o.time(time_ns);
  o.str(frame);
  o.u32(std::uint32_t(w));
  o.u32(std::uint32_t(h));
  o.str(encoding);
  o.u32(std::uint32_t(std::size_t(w) * std::size_t(c) * value));
  o.bytes(data, std::size_t(w) * std::size_t(h) * std::size_t(c) * value);
  return std::move(o.b);
}
}  // namespace

const std::string& foxglove_image_idl() {
  static const std::string idl = R"(module foxglove {
  struct Time {
    uint32 sec;
    uint32 nsec;
  };
  struct RawImage {
    Time timestamp;
    string frame_id;
    uint32 width;
    uint32 height;
    string encoding;
    uint32 step;
    sequence<uint8> data;
  };
  struct CompressedImage {
    Time timestamp;
    string frame_id;
    sequence<uint8> data;
    string format;
  };
};
)";
  return idl;
}

std::string foxglove_compressed_image(std::uint64_t time_ns, const std::string& frame_id, const std::string& format,
                                      const std::string& data) {
  CdrOut o;
  o.time(time_ns);
  o.str(frame_id);
  o.bytes(data.data(), data.size());
  o.str(format);
  return std::move(o.b);
}

struct FoxgloveServer::Impl {
  struct Channel {
    std::uint32_t id;
    std::string topic, encoding, schema_name, schema, schema_encoding;
  };
  struct Client {
    std::map<std::uint32_t, std::uint32_t> subscriptions;  // subscription id -> channel id
    int errors = 0;
  };

  std::string name;
  mutable std::mutex mutex;
  std::vector<Channel> channels;                                   // id = index + 1
  std::map<std::pair<std::uint32_t, std::string>, std::uint32_t> raw, image;  // (pipeline, "a.p") -> channel id
  std::map<WebServer::ConnectionId, Client> clients;
  std::map<std::uint32_t, std::set<std::pair<WebServer::ConnectionId, std::uint32_t>>> subscribers;  // channel -> (client, sub)
  std::atomic<std::uint64_t> sent{0};
  std::unique_ptr<WebServer> server;

  json advertisement(const Channel& c) const {
    return {{"id", c.id},
            {"topic", c.topic},
            {"encoding", c.encoding},
            {"schemaName", c.schema_name},
            {"schema", c.schema},
            {"schemaEncoding", c.schema_encoding}};
  }

  std::uint32_t add(const std::string& topic, const std::string& schema_name, const std::string& schema,
                    const std::string& encoding, const std::string& schema_encoding) {
    const auto id = std::uint32_t(channels.size() + 1);
    channels.push_back({id, topic, encoding, schema_name, schema, schema_encoding});
    return id;
  }

  void status(WebServer::ConnectionId id, int level, const std::string& message) {
    // Client text may be cut mid-character: replace what is not UTF-8 rather than throw.
    server->send_text(id, json{{"op", "status"}, {"level", level}, {"message", message}}.dump(
                              -1, ' ', false, json::error_handler_t::replace));
  }

  void client_error(WebServer::ConnectionId id, const std::string& message) {
    bool close = false;
    {
      std::lock_guard<std::mutex> lock(mutex);
      auto it = clients.find(id);
      if (it != clients.end()) close = ++it->second.errors >= kMaxClientErrors;
    }
    status(id, 2, message);
    if (close) server->close(id, "too many errors");
  }

  void opened(WebServer::ConnectionId id) {
    // serverInfo, then advertise, under the lock: a channel added meanwhile
    // (add_channel) is advertised to this client after both, never before.
    std::lock_guard<std::mutex> lock(mutex);
    clients[id];
    json adv = {{"op", "advertise"}, {"channels", json::array()}};
    for (const Channel& c : channels) adv["channels"].push_back(advertisement(c));
    server->send_text(id, json{{"op", "serverInfo"},
                               {"name", name},
                               {"capabilities", json::array()},
                               {"supportedEncodings", json::array({"cdr"})},
                               {"metadata", json::object()},
                               {"sessionId", std::to_string(now_ns())}}
                              .dump(-1, ' ', false, json::error_handler_t::replace));
    server->send_text(id, adv.dump(-1, ' ', false, json::error_handler_t::replace));
  }

  void closed(WebServer::ConnectionId id) {
    std::lock_guard<std::mutex> lock(mutex);
    const auto it = clients.find(id);
    if (it == clients.end()) return;
    for (const auto& [sub, ch] : it->second.subscriptions) subscribers[ch].erase({id, sub});
    clients.erase(it);
  }

  void text(WebServer::ConnectionId id, const std::string& text) {
    const json m = json::parse(text, nullptr, false);
    if (m.is_discarded() || !m.is_object() || !m.contains("op") || !m["op"].is_string())
      return client_error(id, "malformed message: expected a JSON object with a string \"op\"");
    const std::string op = m["op"];
    if (op == "subscribe") return subscribe(id, m);
    if (op == "unsubscribe") return unsubscribe(id, m);
    client_error(id, "unsupported operation '" + op.substr(0, 64) + "' (this server takes subscribe and unsubscribe)");
  }

  void subscribe(WebServer::ConnectionId id, const json& m) {
    if (!m.contains("subscriptions") || !m["subscriptions"].is_array())
      return client_error(id, "subscribe: expected an array \"subscriptions\"");
    std::vector<std::string> errors;
    bool flood = false;
    {
      std::lock_guard<std::mutex> lock(mutex);
      Client& c = clients[id];
      for (const json& s : m["subscriptions"]) {
        if (!s.is_object() || !s.contains("id") || !s.contains("channelId") || !s["id"].is_number_unsigned() ||
            !s["channelId"].is_number_unsigned()) {
          errors.push_back("subscribe: each subscription needs unsigned \"id\" and \"channelId\"");
          continue;
        }
        const std::uint64_t sub = s["id"], ch = s["channelId"];
        if (sub > 0xffffffffu || ch == 0 || ch > channels.size()) {
          errors.push_back("subscribe: no channel " + std::to_string(ch));
          continue;
        }
        if (c.subscriptions.count(std::uint32_t(sub))) {
          errors.push_back("subscribe: subscription id " + std::to_string(sub) + " is in use");
          continue;
        }
        if (int(c.subscriptions.size()) >= kMaxSubscriptions) {
          flood = true;
          break;
        }
        c.subscriptions[std::uint32_t(sub)] = std::uint32_t(ch);
        subscribers[std::uint32_t(ch)].insert({id, std::uint32_t(sub)});
      }
    }
    for (const auto& e : errors) client_error(id, e);
    if (flood) {
      status(id, 2, "more than " + std::to_string(kMaxSubscriptions) + " subscriptions; closing");
      server->close(id, "too many subscriptions");
    }
  }

  void unsubscribe(WebServer::ConnectionId id, const json& m) {
    if (!m.contains("subscriptionIds") || !m["subscriptionIds"].is_array())
      return client_error(id, "unsubscribe: expected an array \"subscriptionIds\"");
    std::lock_guard<std::mutex> lock(mutex);
    Client& c = clients[id];
    for (const json& s : m["subscriptionIds"]) {
      if (!s.is_number_unsigned()) continue;
      const auto it = c.subscriptions.find(std::uint32_t(s.get<std::uint64_t>()));
      if (it == c.subscriptions.end()) continue;
      subscribers[it->second].erase({id, it->first});
      c.subscriptions.erase(it);
    }
  }

  /// The (client, subscription) pairs of a channel now.
  std::vector<std::pair<WebServer::ConnectionId, std::uint32_t>> of(std::uint32_t channel) const {
    std::lock_guard<std::mutex> lock(mutex);
    const auto it = subscribers.find(channel);
    if (it == subscribers.end()) return {};
    return {it->second.begin(), it->second.end()};
  }

  void send(std::uint32_t channel, std::uint64_t time_ns, const std::string& payload) {
    for (const auto& [client, sub] : of(channel))
      if (server->send_binary(client, message_frame(sub, time_ns, payload))) ++sent;
  }
};

FoxgloveServer::FoxgloveServer(WebServerOptions options, const std::string& name,
                               const std::vector<FoxgloveSource>& sources, int pipelines)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.name = name;
  const std::string idl = idl_schema_text();
  for (int p = 0; p < pipelines; ++p)
    for (const FoxgloveSource& s : sources) {
      std::string topic = "/p" + std::to_string(p) + "/" + s.channel;
      std::replace(topic.begin(), topic.end(), '.', '/');
      d.raw[{std::uint32_t(p), s.channel}] = d.add(topic, s.type->name, idl, "cdr", "omgidl");
      if (s.type->as_image != &detail::not_an_image)
        d.image[{std::uint32_t(p), s.channel}] =
            d.add(topic + "/image", "foxglove::RawImage", foxglove_image_idl(), "cdr", "omgidl");
    }
  options.subprotocol = kSubprotocol;
  // Browser pages may connect only from Foxglove's web app; Foxglove's desktop
  // app and other tools send no Origin (or file://).
  for (const char* o : {"https://app.foxglove.dev", "https://studio.foxglove.dev", "file://"})
    options.allowed_origins.push_back(o);
  WebServer::Handlers h;
  h.on_open = [&d](WebServer::ConnectionId id) { d.opened(id); };
  h.on_close = [&d](WebServer::ConnectionId id) { d.closed(id); };
  h.on_text = [&d](WebServer::ConnectionId id, const std::string& t) { d.text(id, t); };
  h.on_binary = [&d](WebServer::ConnectionId id, const std::string&) {
    d.client_error(id, "binary client messages are not supported (no client publishing)");
  };
  d.server = std::make_unique<WebServer>(std::move(options), std::move(h));
}

FoxgloveServer::~FoxgloveServer() {
  impl_->server->stop();  // no handler runs after this, so none sees the server go
  impl_->server.reset();
}

void FoxgloveServer::on_message(std::uint32_t pipeline, const std::string& channel, const MessageType& type,
                                const std::shared_ptr<const void>& message) {
  Impl& d = *impl_;
  const std::pair<std::uint32_t, std::string> key{pipeline, channel};
  const auto raw = d.raw.find(key);
  if (raw == d.raw.end()) return;
  const std::uint64_t t = now_ns();
  if (subscribed(raw->second)) {
    std::string payload("\x00\x07\x00\x00", 4);  // XCDR2 little-endian, as in MCAP
    const std::vector<std::uint8_t> body = to_cdr(type, message.get());
    payload.append(body.begin(), body.end());
    d.send(raw->second, t, payload);
  }
  const auto image = d.image.find(key);
  if (image != d.image.end() && subscribed(image->second)) {
    const std::string payload = raw_image(type, message.get(), t, channel);
    if (!payload.empty()) d.send(image->second, t, payload);
  }
}

std::uint32_t FoxgloveServer::add_channel(const std::string& topic, const std::string& schema_name,
                                          const std::string& schema, const std::string& encoding,
                                          const std::string& schema_encoding) {
  Impl& d = *impl_;
  std::uint32_t id;
  json adv = {{"op", "advertise"}, {"channels", json::array()}};
  std::vector<WebServer::ConnectionId> clients;
  {
    std::lock_guard<std::mutex> lock(d.mutex);
    id = d.add(topic, schema_name, schema, encoding, schema_encoding);
    adv["channels"].push_back(d.advertisement(d.channels.back()));
    for (const auto& [c, _] : d.clients) clients.push_back(c);
  }
  for (auto c : clients) d.server->send_text(c, adv.dump(-1, ' ', false, json::error_handler_t::replace));
  return id;
}

bool FoxgloveServer::subscribed(std::uint32_t channel) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const auto it = impl_->subscribers.find(channel);
  return it != impl_->subscribers.end() && !it->second.empty();
}

void FoxgloveServer::publish(std::uint32_t channel, std::uint64_t time_ns, const std::string& payload) {
  impl_->send(channel, time_ns, payload);
}

int FoxgloveServer::port() const { return impl_->server->port(); }
std::string FoxgloveServer::url() const { return impl_->server->url("ws"); }
std::uint64_t FoxgloveServer::dropped() const { return impl_->server->dropped(); }
std::uint64_t FoxgloveServer::sent() const { return impl_->sent.load(); }

}  // namespace fn
