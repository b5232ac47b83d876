// Recording a run's channels to an MCAP file and reading it back (rosbag-style).
//
// A recording is MCAP (mcap_writer.hpp): one MCAP channel per graph channel
// ("actor.port"), its schema the project's OMG IDL (schema encoding
// `omgidl`, schema name the IDL type, e.g. "fn::Image"), each message the CDR
// bytes the run already has (message encoding `cdr`: XCDR2 little-endian
// behind the 4-byte encapsulation header), log time the wall clock when it
// was written. Foxglove, the `mcap` CLI and ROS 2 tools read it.
//
// Recordings made before MCAP (magic "FNREC1\n": u32-length-prefixed
// channel, type name and CDR bytes per record) are still read, never written.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "feudalnav/framework/channel_observer.hpp"
#include "feudalnav/framework/message.hpp"

namespace fn {

class McapWriter;

class Recorder : public ChannelObserver {
 public:
  /// Creates `path` (MCAP); throws std::runtime_error naming the file.
  explicit Recorder(const std::string& path);
  /// Writes the summary and footer (close()).
  ~Recorder() override;
  /// Appends one message (thread-safe). Chunks reach the file as they fill,
  /// and at least once a second, so a killed run loses at most the last second.
  void write(const std::string& channel, const MessageType& type, const void* message);
  void on_message(std::uint32_t pipeline, const std::string& channel, const MessageType& type,
                  const std::shared_ptr<const void>& message) override;
  /// Writes what is buffered, the summary and the footer; throws on a write error.
  void close();
  std::uint64_t records() const;

 private:
  std::string path_;
  mutable std::mutex mutex_;
  std::unique_ptr<McapWriter> mcap_;
  std::map<std::string, std::uint16_t> schemas_;   // type name -> schema id
  std::map<std::string, std::uint16_t> channels_;  // channel -> channel id
  std::uint64_t records_ = 0;
};

struct RecordedMessage {
  std::string channel;
  const MessageType* type;
  std::shared_ptr<void> message;
};

/// Reads a whole recording (MCAP, or the older FNREC1 format). Throws
/// std::runtime_error naming the file and the byte offset of the first
/// problem (truncation, unknown type, invalid sample).
std::vector<RecordedMessage> read_recording(const std::string& path);

}  // namespace fn
