#include "feudalnav/framework/recorder.hpp"

#include <cstring>
#include <filesystem>
#include <iterator>
#include <stdexcept>

#include "feudalnav/framework/cdr.hpp"

namespace fn {

namespace {
const char kMagic[] = "FNREC1\n";
/// Largest recording read_recording accepts (it is read into memory whole).
constexpr std::uintmax_t kMaxRecordingBytes = std::uintmax_t(4) << 30;

void put_u32(std::ofstream& o, std::uint32_t v) {
  const unsigned char b[4] = {static_cast<unsigned char>(v), static_cast<unsigned char>(v >> 8),
                              static_cast<unsigned char>(v >> 16), static_cast<unsigned char>(v >> 24)};
  o.write(reinterpret_cast<const char*>(b), 4);
}
}  // namespace

Recorder::Recorder(const std::string& path) : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error("cannot write recording " + path);
  out_.write(kMagic, sizeof kMagic - 1);
}

void Recorder::write(const std::string& channel, const MessageType& type, const void* message) {
  const std::vector<std::uint8_t> bytes = to_cdr(type, message);
  std::lock_guard<std::mutex> lock(mutex_);
  put_u32(out_, std::uint32_t(channel.size()));
  out_.write(channel.data(), std::streamsize(channel.size()));
  put_u32(out_, std::uint32_t(type.name.size()));
  out_.write(type.name.data(), std::streamsize(type.name.size()));
  put_u32(out_, std::uint32_t(bytes.size()));
  out_.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  out_.flush();
  if (!out_) throw std::runtime_error("write error on recording " + path_);
  ++records_;
}

std::uint64_t Recorder::records() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return records_;
}

std::vector<RecordedMessage> read_recording(const std::string& path) {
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
    throw std::runtime_error(path + ": not a FeudalNav recording (bad magic)");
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
