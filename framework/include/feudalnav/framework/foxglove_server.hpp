// A live Foxglove connection to a run: serves the Foxglove WebSocket protocol
// (subprotocol foxglove.websocket.v1) over WebServer (web_server.hpp).
//
// Every graph channel is advertised per pipeline, as /pK/ACTOR/PORT with the
// project's IDL as its schema (schema encoding omgidl, message encoding cdr,
// as in MCAP recordings); fn::Image channels are also offered as
// /pK/ACTOR/PORT/image, a foxglove::RawImage (rgb8, mono8 or 32FC1) that
// Foxglove's Image panel shows. Callers add channels of their own (drawn
// views: add_channel + publish). Nothing is serialised for a channel nobody
// subscribes to; a slow or vanished client loses messages (counted), and the
// run never waits for it.
//
// Client operations understood: subscribe, unsubscribe. Anything else, a
// malformed message, a subscription to an unknown channel or more than
// kMaxSubscriptions gets a status error; kMaxClientErrors errors close the
// connection.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "feudalnav/framework/channel_observer.hpp"
#include "feudalnav/framework/web_server.hpp"

namespace fn {

/// A graph channel to advertise: "actor.port" and its type.
struct FoxgloveSource {
  std::string channel;
  const MessageType* type;
};

class FoxgloveServer : public ChannelObserver {
 public:
  static constexpr int kMaxSubscriptions = 1024;
  static constexpr int kMaxClientErrors = 16;

  /// Serves `sources` for `pipelines` pipelines. `options.subprotocol` is set
  /// to foxglove.websocket.v1. Throws when it cannot bind.
  FoxgloveServer(WebServerOptions options, const std::string& name, const std::vector<FoxgloveSource>& sources,
                 int pipelines);
  ~FoxgloveServer() override;

  void on_message(std::uint32_t pipeline, const std::string& channel, const MessageType& type,
                  const std::shared_ptr<const void>& message) override;

  /// Adds and advertises a channel of the caller's (e.g. a drawn view as a
  /// foxglove::CompressedImage); returns its id for publish().
  std::uint32_t add_channel(const std::string& topic, const std::string& schema_name, const std::string& schema,
                            const std::string& encoding = "cdr", const std::string& schema_encoding = "omgidl");
  /// Whether any client subscribes to the channel now (skip drawing if not).
  bool subscribed(std::uint32_t channel) const;
  /// Sends `payload` (in the channel's encoding) to its subscribers.
  void publish(std::uint32_t channel, std::uint64_t time_ns, const std::string& payload);

  int port() const;
  std::string url() const;  ///< ws://HOST:PORT
  /// Messages not delivered because a client's queue was full.
  std::uint64_t dropped() const;
  /// Messages handed to clients.
  std::uint64_t sent() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The IDL of foxglove::RawImage and foxglove::CompressedImage (with foxglove::Time).
const std::string& foxglove_image_idl();

/// CDR (little-endian, with encapsulation header) of a foxglove::CompressedImage.
std::string foxglove_compressed_image(std::uint64_t time_ns, const std::string& frame_id, const std::string& format,
                                      const std::string& data);

}  // namespace fn
