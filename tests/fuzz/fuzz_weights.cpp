// libFuzzer target: the weight-file parser (nets/src/weight_format.hpp),
// which every model and checkpoint passes before a tensor is made. An input
// is a whole file's bytes; a refusal is a std::runtime_error.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "weight_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const fn::nets::WeightHeader h = fn::nets::parse_weight_file(bytes);
    // What the loader then reads must lie inside the input.
    for (const auto& e : h.entries)
      if (h.data_start + e.offset + e.bytes > bytes.size()) __builtin_trap();
  } catch (const std::runtime_error&) {
    // Refused with a message. Expected.
  }
  return 0;
}
