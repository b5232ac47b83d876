// libFuzzer target: the NRNS episode reader (gzip JSON). An input that starts
// with the gzip magic is read as it is (the decompressor and its bounds); any
// other input is taken as JSON and gzipped first, so that mutations reach the
// JSON parser and the episode checks instead of dying at the CRC.
#include <zlib.h>

#include <cstdint>
#include <stdexcept>
#include <string>

#include "feudalnav/sim/episodes.hpp"

namespace {

std::string gzip(const std::uint8_t* data, std::size_t size) {
  z_stream z{};
  if (deflateInit2(&z, 1, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) throw std::runtime_error("deflateInit2");
  std::string out(deflateBound(&z, size) + 32, '\0');
  z.next_in = const_cast<Bytef*>(data);
  z.avail_in = static_cast<uInt>(size);
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool gzipped = size >= 2 && data[0] == 0x1f && data[1] == 0x8b;
  const std::string bytes = gzipped ? std::string(reinterpret_cast<const char*>(data), size) : gzip(data, size);
  try {
    (void)fn::sim::parse_episodes(bytes, "fuzz.json.gz");
  } catch (const std::runtime_error&) {
    // Refused with a message (EpisodeFormatError). Expected.
  }
  return 0;
}
