// The layout of FeudalNav's weight files, read and written without libtorch
// (so that the parser can be fuzzed on its own, tests/fuzz/fuzz_weights.cpp).
//
// Layout (little-endian):
//   bytes 0-7    magic "FNWEIGHT"
//   bytes 8-11   format version (1)
//   bytes 12-15  header length H (at most kMaxHeaderBytes)
//   H bytes      JSON: {"meta": {...}, "tensors": [{"name", "dtype": "f32"|"i64",
//                "shape": [...], "offset", "bytes"}, ...]}
//   the rest     tensor data; each tensor's offset counts from here
//
// A model file carries no code: nothing in it is parsed by libtorch (whose
// TorchScript parser a 10 kB file can crash), and every size is checked
// against the file before anything is allocated.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fn::nets {

/// The largest weight file read (the paper's full ResNet-18 WayNet is about 45 MB).
constexpr std::size_t kMaxWeightFileBytes = std::size_t(512) << 20;
/// The largest JSON header (a ResNet-18 names about 120 tensors in 20 kB).
constexpr std::size_t kMaxHeaderBytes = std::size_t(1) << 20;
/// Bytes before the header: magic, version, header length.
constexpr std::size_t kWeightPrefixBytes = 16;

/// One tensor of a weight file, as its header declares it (checked).
struct WeightEntry {
  std::string name;
  bool is_float = true;             ///< float32, else int64
  std::vector<std::int64_t> shape;
  std::size_t offset = 0, bytes = 0;  ///< within the data, which follows the header
};

/// A weight file's header, checked against the file's size.
struct WeightHeader {
  nlohmann::json meta = nlohmann::json::object();
  std::vector<WeightEntry> entries;
  std::size_t data_start = 0;  ///< where the data begins in the file
};

/// True when `bytes` begin with the weight file's magic.
bool is_weight_file(const std::string& bytes);

/// Parses and checks a whole weight file held in `bytes`. Throws
/// std::runtime_error saying what is wrong (the caller adds the file's name):
/// not this format (a libtorch zip is named as such), another version, a
/// header that is too large, too deep, not JSON or not of the layout above,
/// a tensor whose bytes do not match its shape or reach past the data, a
/// name given twice or not printable.
WeightHeader parse_weight_file(const std::string& bytes);

/// The bytes of a weight file: `meta`, then `entries` with their data
/// (`data[i]` holds entry i's bytes); offsets are assigned here (64-aligned).
std::string write_weight_bytes(const nlohmann::json& meta, std::vector<WeightEntry> entries,
                               const std::vector<const void*>& data);

}  // namespace fn::nets
