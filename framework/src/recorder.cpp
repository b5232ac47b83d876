#include "feudalnav/framework/recorder.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <filesystem>
#include <iterator>
#include <stdexcept>

#include "feudalnav/framework/cdr.hpp"
#include "feudalnav/framework/idl_schema.hpp"
#include "feudalnav/framework/mcap_reader.hpp"
#include "feudalnav/framework/mcap_writer.hpp"
#include "mcap_records.hpp"

namespace fn {

namespace {
const char kMagic[] = "FNREC1\n";
/// Largest recording read_recording accepts (it is read into memory whole).
constexpr std::uintmax_t kMaxRecordingBytes = std::uintmax_t(4) << 30;

}  // namespace

Recorder::Recorder(const std::string& path) : path_(path), mcap_(std::make_unique<McapWriter>(path)) {}

Recorder::~Recorder() {
  try {
    close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "feudalnav: %s\n", e.what());
  }
}

void Recorder::write(const std::string& channel, const MessageType& type, const void* message) {
  std::vector<std::uint8_t> bytes(mcap::kCdrHeader, mcap::kCdrHeader + 4);
  const std::vector<std::uint8_t> body = to_cdr(type, message);
  bytes.insert(bytes.end(), body.begin(), body.end());
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  const auto ns = std::uint64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(now).count());
  std::lock_guard<std::mutex> lock(mutex_);
  auto ch = channels_.find(channel);
  if (ch == channels_.end()) {
    auto sc = schemas_.find(type.name);
    if (sc == schemas_.end()) sc = schemas_.emplace(type.name, mcap_->add_schema(type.name, "omgidl", idl_schema_text())).first;
    ch = channels_.emplace(channel, mcap_->add_channel(sc->second, channel, "cdr")).first;
  }
  mcap_->write(ch->second, ns, ns, bytes.data(), bytes.size());
  ++records_;
}

void Recorder::on_message(std::uint32_t, const std::string& channel, const MessageType& type,
                          const std::shared_ptr<const void>& message) {
  write(channel, type, message.get());
}

void Recorder::close() {
  std::lock_guard<std::mutex> lock(mutex_);
  mcap_->close();
}

std::uint64_t Recorder::records() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return records_;
}

namespace {
std::vector<RecordedMessage> read_mcap_recording(const std::string& path) {
  std::vector<RecordedMessage> out;
  read_mcap(path, [&](const McapMessageView& m) {
    auto fail = [&](const std::string& why) {
      throw std::runtime_error(path + ": message " + std::to_string(m.sequence) + " on '" + m.topic + "': " + why);
    };
    if (m.message_encoding != "cdr") fail("message encoding '" + m.message_encoding + "' (a recording holds cdr)");
    RecordedMessage r;
    r.channel = m.topic;
    r.type = find_message_type(m.schema_name);
    if (!r.type) fail("unknown message type '" + m.schema_name + "'");
    if (m.size < 4 || !std::equal(m.data, m.data + 2, mcap::kCdrHeader))
      fail("not XCDR2 little-endian (encapsulation header)");
    try {
      r.message = from_cdr(*r.type, m.data + 4, m.size - 4);
    } catch (const std::exception& e) {
      fail(e.what());
    }
    out.push_back(std::move(r));
  });
  return out;
}
}  // namespace

std::vector<RecordedMessage> read_recording(const std::string& path) {
  if (is_mcap_file(path)) return read_mcap_recording(path);
  // The FNREC1 format of earlier versions.
  // A device or FIFO would be read for ever; the whole file is read into memory.
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw std::runtime_error(path + ": not a regular file (a recording is read from a file, not a device, pipe or directory)");
  if (std::filesystem::exists(status) && std::filesystem::file_size(path, ec) > kMaxRecordingBytes)
    throw std::runtime_error(path + ": larger than a recording may be (" + std::to_string(kMaxRecordingBytes >> 30) + " GiB)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open recording " + path);
  const std::vector<std::uint8_t> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t magic_len = sizeof kMagic - 1;
  if (data.size() < magic_len || std::memcmp(data.data(), kMagic, magic_len) != 0)
    throw std::runtime_error(data.empty() ? path + ": is empty (a recording that was never written, or cut to nothing)"
                                          : path + ": not a FeudalNav recording (bad magic)");
  std::size_t pos = magic_len;
  auto fail = [&](const std::string& why) {
    throw std::runtime_error(path + ": " + why + " at byte " + std::to_string(pos));
  };
  auto get_u32 = [&]() {
    if (data.size() - pos < 4) fail("truncated record");
    const std::uint32_t v = std::uint32_t(data[pos]) | std::uint32_t(data[pos + 1]) << 8 |
                            std::uint32_t(data[pos + 2]) << 16 | std::uint32_t(data[pos + 3]) << 24;
    pos += 4;
    return v;
  };
  auto get_bytes = [&](std::uint32_t n) {
    if (data.size() - pos < n) fail("truncated record (needs " + std::to_string(n) + " bytes)");
    const std::uint8_t* p = data.data() + pos;
    pos += n;
    return p;
  };
  std::vector<RecordedMessage> out;
  while (pos < data.size()) {
    RecordedMessage r;
    std::uint32_t n = get_u32();
    const std::uint8_t* p = get_bytes(n);
    r.channel.assign(reinterpret_cast<const char*>(p), n);
    n = get_u32();
    p = get_bytes(n);
    const std::string type_name(reinterpret_cast<const char*>(p), n);
    r.type = find_message_type(type_name);
    if (!r.type) fail("unknown message type '" + type_name + "'");
    n = get_u32();
    p = get_bytes(n);
    try {
      r.message = from_cdr(*r.type, p, n);
    } catch (const std::exception& e) {
      fail(e.what());
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace fn
