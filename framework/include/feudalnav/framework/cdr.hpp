// CDR bytes of a message, as Cyclone itself serialises it: the canonical form
// used for digests (bit-identity checks), record files and replay.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "feudalnav/framework/message.hpp"

namespace fn {

/// Serialises `sample` of `type` to XCDR2 little-endian bytes.
std::vector<std::uint8_t> to_cdr(const MessageType& type, const void* sample);

/// Parses bytes produced by to_cdr into a new sample. The bytes are untrusted:
/// they are checked by Cyclone's normaliser (lengths within the buffer) and then
/// by the type's validator. Throws std::runtime_error saying what is wrong.
std::shared_ptr<void> from_cdr(const MessageType& type, const std::uint8_t* data, std::size_t size);

/// 64-bit FNV-1a over bytes; chained with `seed` so digests of a stream compose.
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t seed = 1469598103934665603ull);

}  // namespace fn
