// Writing MCAP files (https://mcap.dev/spec), the container that Foxglove and
// ROS 2 bags read: schemas, channels and timestamped messages, in
// zstd-compressed chunks, each followed by its message indexes, then a
// summary (schemas, channels, statistics, chunk indexes) and a footer, so that
// readers can seek. Chunks are written as they fill (and at least once a
// second), so a killed writer leaves a file that readers recover up to its
// last whole chunk. Not thread-safe: the Recorder serialises its callers.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace fn {

struct McapWriterOptions {
  /// A chunk is written once its records reach this many bytes uncompressed ...
  std::size_t chunk_bytes = 4u << 20;
  /// ... or this many seconds after its first message (0 = size alone).
  double chunk_seconds = 1.0;
  int zstd_level = 1;              ///< fast: recording must not slow a run much
  std::string library = "feudalnav";
};

class McapWriter {
 public:
  /// Creates `path` and writes the magic and header; throws std::runtime_error naming the file.
  explicit McapWriter(const std::string& path, McapWriterOptions options = {});
  /// Closes the file (close()) if not yet closed; errors are swallowed here.
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// Adds a schema (e.g. name "fn::Image", encoding "omgidl", data the IDL text); returns its id (1, 2, ...).
  std::uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  /// Adds a channel on `schema_id` (e.g. topic "sim.rgb", message encoding "cdr"); returns its id (1, 2, ...).
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  /// Appends a message; log_time and publish_time are nanoseconds since the epoch.
  void write(std::uint16_t channel_id, std::uint64_t log_time, std::uint64_t publish_time, const std::uint8_t* data,
             std::size_t size);
  /// Writes the open chunk, the summary and the footer. Throws on a write error.
  void close();

  std::uint64_t messages() const { return message_count_; }
  std::uint64_t chunks() const { return chunk_indexes_.size(); }
  const std::string& path() const { return path_; }

 private:
  struct ChunkIndex {
    std::uint64_t start_time, end_time, offset, length, index_length, compressed, uncompressed;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
  };
  void flush_chunk();
  void put(const std::vector<std::uint8_t>& bytes);  // to the file, CRC and offset kept

  std::string path_;
  McapWriterOptions options_;
  std::FILE* file_ = nullptr;
  std::uint64_t offset_ = 0;         // bytes written so far
  std::uint32_t data_crc_ = 0;       // CRC-32 of the data section so far
  bool in_summary_ = false;          // writing the summary: summary_crc_ runs too
  std::uint32_t summary_crc_ = 0;
  std::vector<std::uint8_t> schemas_, channels_;  // their records again, for the summary
  std::uint16_t next_schema_ = 1, next_channel_ = 1;
  std::map<std::uint16_t, std::uint32_t> sequence_;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  // The open chunk.
  std::vector<std::uint8_t> chunk_;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;  // channel -> (time, offset)
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  double chunk_opened_ = 0;  // steady clock seconds
  std::vector<ChunkIndex> chunk_indexes_;
  std::uint64_t message_count_ = 0, start_time_ = 0, end_time_ = 0;
  bool closed_ = false;
};

}  // namespace fn
