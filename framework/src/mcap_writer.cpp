#include "feudalnav/framework/mcap_writer.hpp"

#include <zlib.h>
#include <zstd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <algorithm>
#include <stdexcept>
#include <tuple>

#include "mcap_records.hpp"

namespace fn {

namespace {
double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
std::uint32_t crc32_of(std::uint32_t crc, const std::uint8_t* p, std::size_t n) {
  return std::uint32_t(::crc32(crc, p, static_cast<uInt>(n)));
}
}  // namespace

McapWriter::McapWriter(const std::string& path, McapWriterOptions options) : path_(path), options_(options) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw std::runtime_error("cannot write recording " + path + ": " + std::strerror(errno));
  put(std::vector<std::uint8_t>(mcap::kMagic, mcap::kMagic + 8));
  mcap::Fields header;
  header.str("").str(options_.library);  // profile: none (our own IDL types)
  put(mcap::record(mcap::kHeader, header));
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (...) {
  }
  if (file_) std::fclose(file_);
}

void McapWriter::put(const std::vector<std::uint8_t>& bytes) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size())
    throw std::runtime_error("write error on recording " + path_ + ": " + std::strerror(errno));
  data_crc_ = crc32_of(data_crc_, bytes.data(), bytes.size());
  if (in_summary_) summary_crc_ = crc32_of(summary_crc_, bytes.data(), bytes.size());
  offset_ += bytes.size();
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  const std::uint16_t id = next_schema_++;
  mcap::Fields f;
  f.u(id).str(name).str(encoding).str(data);
  const auto rec = mcap::record(mcap::kSchema, f);
  // In the data section before any message that uses it (so that a file cut
  // short still has it), and again in the summary.
  put(rec);
  schemas_.insert(schemas_.end(), rec.begin(), rec.end());
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, const std::string& topic,
                                      const std::string& message_encoding,
                                      const std::map<std::string, std::string>& metadata) {
  const std::uint16_t id = next_channel_++;
  mcap::Fields f;
  f.u(id).u(schema_id).str(topic).str(message_encoding).str_map(metadata);
  const auto rec = mcap::record(mcap::kChannel, f);
  put(rec);
  channels_.insert(channels_.end(), rec.begin(), rec.end());
  channel_counts_[id] = 0;
  return id;
}

void McapWriter::write(std::uint16_t channel_id, std::uint64_t log_time, std::uint64_t publish_time,
                       const std::uint8_t* data, std::size_t size) {
  if (closed_) throw std::runtime_error("recording " + path_ + " is closed");
  if (chunk_.empty()) {
    chunk_opened_ = steady_seconds();
    chunk_start_ = chunk_end_ = log_time;
  }
  chunk_index_[channel_id].push_back({log_time, chunk_.size()});
  mcap::Fields f;
  f.u(channel_id).u(sequence_[channel_id]++).u(log_time).u(publish_time).bytes(data, size);
  const auto rec = mcap::record(mcap::kMessage, f);
  chunk_.insert(chunk_.end(), rec.begin(), rec.end());
  chunk_start_ = std::min(chunk_start_, log_time);
  chunk_end_ = std::max(chunk_end_, log_time);
  start_time_ = message_count_ == 0 ? log_time : std::min(start_time_, log_time);
  end_time_ = std::max(end_time_, log_time);
  ++message_count_;
  ++channel_counts_[channel_id];
  if (chunk_.size() >= options_.chunk_bytes ||
      (options_.chunk_seconds > 0 && steady_seconds() - chunk_opened_ >= options_.chunk_seconds))
    flush_chunk();
}

void McapWriter::flush_chunk() {
  if (chunk_.empty()) return;
  std::vector<std::uint8_t> compressed(ZSTD_compressBound(chunk_.size()));
  const std::size_t n = ZSTD_compress(compressed.data(), compressed.size(), chunk_.data(), chunk_.size(),
                                      options_.zstd_level);
  if (ZSTD_isError(n)) throw std::runtime_error("recording " + path_ + ": zstd: " + ZSTD_getErrorName(n));
  compressed.resize(n);
  ChunkIndex ci{};
  ci.start_time = chunk_start_;
  ci.end_time = chunk_end_;
  ci.offset = offset_;
  ci.compressed = n;
  ci.uncompressed = chunk_.size();
  mcap::Fields f;
  f.u(chunk_start_).u(chunk_end_).u(std::uint64_t(chunk_.size())).u(crc32_of(0, chunk_.data(), chunk_.size()));
  f.str("zstd").u(std::uint64_t(n)).bytes(compressed.data(), n);
  const auto rec = mcap::record(mcap::kChunk, f);
  put(rec);
  ci.length = rec.size();
  const std::uint64_t index_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    mcap::Fields mi;
    mi.u(channel).u(std::uint32_t(entries.size() * 16));
    for (const auto& [time, off] : entries) mi.u(time).u(off);
    ci.index_offsets[channel] = offset_;
    put(mcap::record(mcap::kMessageIndex, mi));
  }
  ci.index_length = offset_ - index_start;
  // A killed run keeps every chunk written so far.
  if (std::fflush(file_) != 0) throw std::runtime_error("write error on recording " + path_ + ": " + std::strerror(errno));
  chunk_indexes_.push_back(std::move(ci));
  chunk_.clear();
  chunk_index_.clear();
}

void McapWriter::close() {
  if (closed_ || !file_) return;
  closed_ = true;
  flush_chunk();
  mcap::Fields data_end;
  data_end.u(data_crc_);
  put(mcap::record(mcap::kDataEnd, data_end));

  // Summary: schemas, channels, statistics, chunk indexes; each group's
  // position goes in a summary offset record.
  const std::uint64_t summary_start = offset_;
  in_summary_ = true;
  summary_crc_ = 0;
  std::vector<std::tuple<std::uint8_t, std::uint64_t, std::uint64_t>> groups;
  auto group = [&](std::uint8_t op, const std::vector<std::uint8_t>& bytes) {
    if (bytes.empty()) return;
    groups.emplace_back(op, offset_, bytes.size());
    put(bytes);
  };
  group(mcap::kSchema, schemas_);
  group(mcap::kChannel, channels_);
  mcap::Fields st;
  st.u(message_count_).u(std::uint16_t(next_schema_ - 1)).u(std::uint32_t(next_channel_ - 1));
  st.u(std::uint32_t(0)).u(std::uint32_t(0)).u(std::uint32_t(chunk_indexes_.size()));
  st.u(start_time_).u(end_time_);
  mcap::Fields counts;
  for (const auto& [id, c] : channel_counts_) counts.u(id).u(c);
  st.u(std::uint32_t(counts.b.size())).bytes(counts.b.data(), counts.b.size());
  group(mcap::kStatistics, mcap::record(mcap::kStatistics, st));
  std::vector<std::uint8_t> indexes;
  for (const ChunkIndex& ci : chunk_indexes_) {
    mcap::Fields f;
    f.u(ci.start_time).u(ci.end_time).u(ci.offset).u(ci.length);
    mcap::Fields offsets;
    for (const auto& [id, off] : ci.index_offsets) offsets.u(id).u(off);
    f.u(std::uint32_t(offsets.b.size())).bytes(offsets.b.data(), offsets.b.size());
    f.u(ci.index_length).str("zstd").u(ci.compressed).u(ci.uncompressed);
    const auto rec = mcap::record(mcap::kChunkIndex, f);
    indexes.insert(indexes.end(), rec.begin(), rec.end());
  }
  group(mcap::kChunkIndex, indexes);
  const std::uint64_t summary_offset_start = offset_;
  for (const auto& [op, start, length] : groups) {
    mcap::Fields so;
    so.u(op).u(start).u(length);
    put(mcap::record(mcap::kSummaryOffset, so));
  }
  // The footer's CRC covers the summary and the footer's own fields before it.
  mcap::Fields footer;
  footer.u(std::uint8_t(mcap::kFooter)).u(std::uint64_t(20)).u(summary_start).u(summary_offset_start);
  const std::uint32_t crc = crc32_of(summary_crc_, footer.b.data(), footer.b.size());
  footer.u(crc).bytes(mcap::kMagic, 8);
  in_summary_ = false;
  put(footer.b);
  if (std::fflush(file_) != 0) throw std::runtime_error("write error on recording " + path_ + ": " + std::strerror(errno));
}

}  // namespace fn
