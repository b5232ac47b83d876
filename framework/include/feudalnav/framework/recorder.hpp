// Recording a run's channels to a file and reading it back (rosbag-style).
//
// File layout: the magic "FNREC1\n", then records of
//   u32 channel length, channel ("actor.port"), u32 type-name length, type name,
//   u32 CDR length, CDR bytes (the message, stamp included).
// All integers little-endian. Readers check every length against the file.
#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "feudalnav/framework/message.hpp"

namespace fn {

class Recorder {
 public:
  /// Opens `path` for writing; throws std::runtime_error naming the file.
  explicit Recorder(const std::string& path);
  /// Appends one message (thread-safe; flushed per record so a crash loses nothing written).
  void write(const std::string& channel, const MessageType& type, const void* message);
  std::uint64_t records() const;

 private:
  std::string path_;
  mutable std::mutex mutex_;
  std::ofstream out_;
  std::uint64_t records_ = 0;
};

struct RecordedMessage {
  std::string channel;
  const MessageType* type;
  std::shared_ptr<void> message;
};

/// Reads a whole recording. Throws std::runtime_error naming the file and the
/// byte offset of the first problem (truncation, unknown type, invalid sample).
std::vector<RecordedMessage> read_recording(const std::string& path);

}  // namespace fn
