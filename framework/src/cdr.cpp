#include "feudalnav/framework/cdr.hpp"

#include <dds/ddsi/ddsi_cdrstream.h>

#include <cstring>
#include <stdexcept>

namespace fn {

namespace {
constexpr std::uint32_t kXcdrVersion = 2;  // CDR_ENC_VERSION_2
}

std::vector<std::uint8_t> to_cdr(const MessageType& type, const void* sample) {
  dds_ostream_t os;
  dds_ostream_init(&os, 0, kXcdrVersion);
  dds_stream_write(&os, static_cast<const char*>(sample), type.descriptor->m_ops);
  std::vector<std::uint8_t> bytes(os.m_buffer, os.m_buffer + os.m_index);
  dds_ostream_fini(&os);
  return bytes;
}

std::shared_ptr<void> from_cdr(const MessageType& type, const std::uint8_t* data, std::size_t size) {
  if (size > 0xffffffffu) throw std::runtime_error(type.name + ": serialized sample larger than 4 GiB");
  // Every type starts with its stamp, so an empty buffer is never a sample (and
  // the normaliser must not be handed the null data() of an empty copy).
  if (size == 0) throw std::runtime_error(type.name + ": empty serialized sample");
  // The normaliser checks every length against the buffer and rejects what
  // does not fit; it works in place, so give it a private copy.
  std::vector<char> copy(data, data + size);
  std::uint32_t offset = 0;
  if (!dds_stream_normalize_data(copy.data(), &offset, static_cast<std::uint32_t>(size), false, kXcdrVersion,
                                 type.descriptor->m_ops))
    throw std::runtime_error(type.name + ": malformed serialized sample (" + std::to_string(size) + " bytes)");
  auto sample = make_message(type);
  dds_istream_t is;
  dds_istream_init(&is, static_cast<std::uint32_t>(size), copy.data(), kXcdrVersion);
  dds_stream_read(&is, static_cast<char*>(sample.get()), type.descriptor->m_ops);
  dds_istream_fini(&is);
  if (std::string why = type.validate(sample.get()); !why.empty())
    throw std::runtime_error(type.name + ": invalid sample: " + why);
  return sample;
}

std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t seed) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  std::uint64_t h = seed;
  for (std::size_t i = 0; i < size; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

}  // namespace fn
