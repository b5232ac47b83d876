#include "feudalnav/framework/mcap_reader.hpp"

#include <zlib.h>
#include <zstd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>
#include <vector>

#include "mcap_records.hpp"

namespace fn {

namespace {
constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t(4) << 30;  // read into memory whole
constexpr std::uint64_t kMaxChunkBytes = std::uint64_t(256) << 20;  // our writer makes ~4 MB
// Chunks may decode to at most 64 times the file's size in all (at least 256
// MiB): a recording's images compress a few times, a decompression bomb
// thousands of times, and what is decoded is held in memory by replay.
constexpr std::uint64_t kMaxExpansion = 64, kMinDecodedBudget = std::uint64_t(256) << 20;

struct Schema {
  std::string name, encoding;
};
struct Channel {
  std::uint16_t schema = 0;
  std::string topic, encoding;
};

/// A bounds-checked cursor over one record's content.
class Cursor {
 public:
  Cursor(const std::uint8_t* p, std::size_t n, std::uint64_t base, const std::string& path)
      : p_(p), n_(n), base_(base), path_(path) {}
  template <class T>
  T u() {
    need(sizeof(T));
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) v |= std::uint64_t(p_[pos_ + i]) << (8 * i);
    pos_ += sizeof(T);
    return T(v);
  }
  std::string str() {
    const std::uint32_t len = u<std::uint32_t>();
    need(len);
    std::string s(reinterpret_cast<const char*>(p_ + pos_), len);
    pos_ += len;
    return s;
  }
  const std::uint8_t* take(std::uint64_t len) {
    need(len);
    const std::uint8_t* q = p_ + pos_;
    pos_ += len;
    return q;
  }
  std::size_t left() const { return n_ - pos_; }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error(path_ + ": " + why + " at byte " + std::to_string(base_ + pos_));
  }

 private:
  void need(std::uint64_t len) const {
    if (len > n_ - pos_) fail("record field runs past its record");
  }
  const std::uint8_t* p_;
  std::size_t n_, pos_ = 0;
  std::uint64_t base_;
  const std::string& path_;
};

class Reader {
 public:
  Reader(const std::string& path, const std::function<void(const McapMessageView&)>& cb, std::uint64_t file_bytes)
      : path_(path), cb_(cb), decoded_budget_(std::max(kMinDecodedBudget, kMaxExpansion * file_bytes)) {}

  /// Reads the records in [p, p + n); `base` is p's offset (in the file, or in the chunk).
  /// Returns the length read (n, or less where a record is cut short and `partial_ok`).
  std::size_t records(const std::uint8_t* p, std::size_t n, std::uint64_t base, bool in_chunk, bool partial_ok) {
    std::size_t pos = 0;
    while (pos < n) {
      if (n - pos < 9 || Cursor(p + pos + 1, 8, base + pos + 1, path_).u<std::uint64_t>() > n - pos - 9) {
        if (partial_ok) return pos;
        throw std::runtime_error(path_ + (in_chunk ? ": a chunk's record runs past the chunk at byte "
                                                   : ": ends in the middle of the record at byte ") +
                                 std::to_string(base + pos) +
                                 (in_chunk ? "" : " (cut short: was the writing run killed?)"));
      }
      const std::uint8_t op = p[pos];
      const std::uint64_t len = Cursor(p + pos + 1, 8, base + pos + 1, path_).u<std::uint64_t>();
      Cursor c(p + pos + 9, len, base + pos + 9, path_);
      if (!in_chunk && pos == 0 && base == 8 && op != mcap::kHeader) c.fail("the first record is not a header");
      switch (op) {
        case mcap::kSchema: schema(c); break;
        case mcap::kChannel: channel(c); break;
        case mcap::kMessage: message(c); break;
        case mcap::kChunk:
          if (in_chunk) c.fail("a chunk inside a chunk");
          chunk(c);
          break;
        case mcap::kFooter:
          if (in_chunk) c.fail("a footer inside a chunk");
          footer_ = true;
          return pos + 9 + len;
        default: break;  // indexes, statistics, attachments, metadata: not needed to read messages
      }
      pos += 9 + len;
    }
    return pos;
  }
  bool footer() const { return footer_; }
  std::uint64_t messages = 0, chunks = 0;

 private:
  void schema(Cursor& c) {
    const auto id = c.u<std::uint16_t>();
    if (id == 0) c.fail("schema id 0 (reserved)");
    Schema s{c.str(), c.str()};
    schemas_[id] = std::move(s);
  }
  void channel(Cursor& c) {
    const auto id = c.u<std::uint16_t>();
    Channel ch;
    ch.schema = c.u<std::uint16_t>();
    ch.topic = c.str();
    ch.encoding = c.str();
    if (ch.schema != 0 && !schemas_.count(ch.schema))
      c.fail("channel '" + ch.topic + "' names schema " + std::to_string(ch.schema) + ", which no record before it defines");
    channels_[id] = std::move(ch);
  }
  void message(Cursor& c) {
    const auto id = c.u<std::uint16_t>();
    const auto it = channels_.find(id);
    if (it == channels_.end()) c.fail("message on channel " + std::to_string(id) + ", which no record before it defines");
    const auto seq = c.u<std::uint32_t>();
    const auto log_time = c.u<std::uint64_t>();
    const auto publish_time = c.u<std::uint64_t>();
    const std::size_t size = c.left();
    const std::uint8_t* data = c.take(size);
    static const Schema kNone;
    const Schema& s = it->second.schema ? schemas_.at(it->second.schema) : kNone;
    cb_(McapMessageView{it->second.topic, it->second.encoding, s.name, s.encoding, log_time, publish_time, seq, data, size});
    ++messages;
  }
  void chunk(Cursor& c) {
    c.u<std::uint64_t>();  // message start time
    c.u<std::uint64_t>();  // message end time
    const auto size = c.u<std::uint64_t>();
    const auto crc = c.u<std::uint32_t>();
    const std::string compression = c.str();
    const auto stored = c.u<std::uint64_t>();
    const std::uint8_t* bytes = c.take(stored);
    if (size > kMaxChunkBytes) c.fail("chunk of " + std::to_string(size) + " bytes (more than 256 MiB)");
    decoded_ += size;
    if (decoded_ > decoded_budget_)
      c.fail("chunks that decode to more than " + std::to_string(decoded_budget_ >> 20) + " MiB in all (" +
             std::to_string(kMaxExpansion) + " times the file's size, at least 256 MiB): a decompression bomb?");
    std::vector<std::uint8_t> plain;
    const std::uint8_t* records_p = bytes;
    if (compression == "zstd") {
      // The frame must say the size the chunk claims before anything is allocated for it.
      if (ZSTD_getFrameContentSize(bytes, stored) != size) c.fail("chunk whose zstd frame disagrees with its size");
      plain.resize(size);
      const std::size_t got = ZSTD_decompress(plain.data(), plain.size(), bytes, stored);
      if (ZSTD_isError(got) || got != size) c.fail("chunk does not decompress to its stated size");
      records_p = plain.data();
    } else if (compression.empty()) {
      if (stored != size) c.fail("uncompressed chunk whose size disagrees with its records");
    } else {
      c.fail("chunk compressed with '" + compression + "' (this reader knows zstd and none)");
    }
    if (crc != 0 && std::uint32_t(::crc32(0, records_p, static_cast<uInt>(size))) != crc) c.fail("chunk CRC mismatch");
    records(records_p, size, 0, true, false);
    ++chunks;
  }

  const std::string& path_;
  const std::function<void(const McapMessageView&)>& cb_;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  bool footer_ = false;
  std::uint64_t decoded_ = 0;
  const std::uint64_t decoded_budget_;
};

std::vector<std::uint8_t> read_whole(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw std::runtime_error("cannot open recording " + path + ": no such file");
  if (!std::filesystem::is_regular_file(status))
    throw std::runtime_error(path + ": not a regular file (a recording is read from a file, not a device, pipe or directory)");
  if (std::filesystem::file_size(path, ec) > kMaxFileBytes)
    throw std::runtime_error(path + ": larger than a recording may be (" + std::to_string(kMaxFileBytes >> 30) + " GiB)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open recording " + path);
  std::vector<std::uint8_t> data(std::size_t(std::filesystem::file_size(path, ec)));
  in.read(reinterpret_cast<char*>(data.data()), std::streamsize(data.size()));
  data.resize(std::size_t(in.gcount()));
  return data;
}
}  // namespace

bool is_mcap_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;  // a FIFO or device would block the read
  std::ifstream in(path, std::ios::binary);
  char m[8] = {};
  return in.read(m, 8) && std::equal(m, m + 8, reinterpret_cast<const char*>(mcap::kMagic));
}

McapReadSummary read_mcap(const std::string& path, const std::function<void(const McapMessageView&)>& on_message,
                          bool allow_truncated) {
  const std::vector<std::uint8_t> data = read_whole(path);
  if (data.size() < 8 || !std::equal(data.begin(), data.begin() + 8, mcap::kMagic))
    throw std::runtime_error(data.empty() ? path + ": is empty (a recording that was never written, or cut to nothing)"
                                          : path + ": not an MCAP file (bad magic)");
  Reader reader(path, on_message, data.size());
  McapReadSummary summary;
  const std::size_t end = 8 + reader.records(data.data() + 8, data.size() - 8, 8, false, allow_truncated);
  summary.messages = reader.messages;
  summary.chunks = reader.chunks;
  if (!reader.footer()) {
    summary.complete = false;
    summary.truncation = path + ": ends at byte " + std::to_string(end) +
                         " without its footer (the writer was stopped before it closed the file)";
    if (!allow_truncated) throw std::runtime_error(summary.truncation);
  } else if (data.size() - end != 8 || !std::equal(data.end() - 8, data.end(), mcap::kMagic)) {
    throw std::runtime_error(path + ": the footer is not followed by the closing magic");
  }
  return summary;
}

}  // namespace fn
