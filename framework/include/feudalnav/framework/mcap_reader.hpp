// Reading MCAP files (mcap_writer.hpp): every message in file order, with its
// channel and schema. For recordings of our own and for tests; the reader
// treats the file as untrusted (every length is checked, chunk sizes are
// bounded) and names the file and byte offset of the first problem.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace fn {

/// One message as read, valid only during the callback.
struct McapMessageView {
  const std::string& topic;
  const std::string& message_encoding;
  const std::string& schema_name;      ///< "" when the channel has no schema
  const std::string& schema_encoding;
  std::uint64_t log_time;
  std::uint64_t publish_time;
  std::uint32_t sequence;
  const std::uint8_t* data;
  std::size_t size;
};

struct McapReadSummary {
  std::uint64_t messages = 0;
  std::uint64_t chunks = 0;
  /// False when the file ends before its footer (a writer that was killed):
  /// then `truncation` says where, and the messages of every whole chunk
  /// before that point were delivered.
  bool complete = true;
  std::string truncation;
};

/// Calls `on_message` for each message of the MCAP file `path`. Throws
/// std::runtime_error naming the file and offset on a malformed file, and on
/// a truncated one unless `allow_truncated`.
McapReadSummary read_mcap(const std::string& path, const std::function<void(const McapMessageView&)>& on_message,
                          bool allow_truncated = false);

/// Whether the file at `path` starts with MCAP's magic.
bool is_mcap_file(const std::string& path);

}  // namespace fn
