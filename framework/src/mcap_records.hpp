// MCAP's record opcodes and little-endian field encoding, shared by the
// writer and the reader (internal to the framework).
#pragma once

#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace fn::mcap {

inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

/// CDR encapsulation header of every message body: XCDR2, little-endian,
/// final types (RTPS CDR2_LE), as Cyclone serialises them (cdr.hpp).
inline constexpr std::uint8_t kCdrHeader[4] = {0x00, 0x07, 0x00, 0x00};

/// Appends fields to a byte buffer, little-endian.
struct Fields {
  std::vector<std::uint8_t> b;
  template <class T>
  Fields& u(T v) {
    for (std::size_t i = 0; i < sizeof(T); ++i) b.push_back(std::uint8_t(std::uint64_t(v) >> (8 * i)));
    return *this;
  }
  Fields& bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const std::uint8_t*>(p);
    b.insert(b.end(), c, c + n);
    return *this;
  }
  Fields& str(const std::string& s) { return u(std::uint32_t(s.size())).bytes(s.data(), s.size()); }
  Fields& str_map(const std::map<std::string, std::string>& m) {
    Fields inner;
    for (const auto& [k, v] : m) inner.str(k).str(v);
    return u(std::uint32_t(inner.b.size())).bytes(inner.b.data(), inner.b.size());
  }
};

/// A whole record: opcode, u64 length, content.
inline std::vector<std::uint8_t> record(Opcode op, const Fields& content) {
  Fields r;
  r.u(std::uint8_t(op)).u(std::uint64_t(content.b.size())).bytes(content.b.data(), content.b.size());
  return std::move(r.b);
}

}  // namespace fn::mcap
